#include "io/image_io.h"

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "io/atomic_file.h"
#include "mesh/input_error.h"

namespace silclip {
namespace {

std::string one_line(std::string s) {
  for (char& ch : s)
    if (ch == '\n' || ch == '\r') ch = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

void write_image_rgba8(const std::string& path, int w, int h, const std::uint8_t* rgba) {
  if (w <= 0 || h <= 0 || !rgba)
    throw InputError("cannot write " + path + ": the image is empty (" + std::to_string(w) + "x" +
                     std::to_string(h) + ")");
  const std::string ext = std::filesystem::path(path).extension().string();
  {
    // Ask for a writer before any file is made, so an unknown extension is a clean error.
    auto probe = OIIO::ImageOutput::create(path);
    if (!probe) {
      (void)OIIO::geterror();
      throw InputError("cannot write " + path + ": no image writer for the extension '" + ext +
                       "' (use .png)");
    }
  }
  write_file_atomically(path, [&](const std::string& tmp) {
    auto out = OIIO::ImageOutput::create(tmp);
    if (!out) throw std::runtime_error(one_line(OIIO::geterror()));
    const bool alpha = out->supports("alpha");
    const int channels = alpha ? 4 : 3;
    OIIO::ImageSpec spec(w, h, channels, OIIO::TypeDesc::UINT8);
    if (alpha) spec.alpha_channel = 3;
    if (!out->open(tmp, spec)) throw std::runtime_error(one_line(out->geterror()));
    // A 4-byte pixel stride lets the RGB formats skip alpha without a copy.
    const OIIO::stride_t xstride = 4, ystride = static_cast<OIIO::stride_t>(4) * w;
    if (!out->write_image(OIIO::TypeDesc::UINT8, rgba, xstride, ystride)) {
      std::string why = one_line(out->geterror());
      out->close();
      throw std::runtime_error(why);
    }
    if (!out->close()) throw std::runtime_error(one_line(out->geterror()));
    return true;
  });
}

}  // namespace silclip
