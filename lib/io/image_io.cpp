#include "io/image_io.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <mutex>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/bounded_file.h"
#include "core/input_error.h"
#include "io/png_encode.h"

namespace silclip {
namespace {

struct OiioPlugin {
  int (*can_write)(const char*) = nullptr;
  int (*write_rgba8)(const char*, int, int, const unsigned char*, char*, int) = nullptr;
  int (*read_rgba8)(const char*, long long, int*, int*, int*, unsigned char**, char*, int) = nullptr;
  void (*release)(void*) = nullptr;
  std::string error;
};

// Candidates, in order: the path the build wrote it to, next to the executable's lib/ folder,
// and the loader's own search path.
const OiioPlugin& plugin() {
  static OiioPlugin p;
  static std::once_flag once;
  std::call_once(once, [] {
    std::vector<std::string> candidates;
#ifdef SILCLIP_OIIO_PLUGIN
    candidates.push_back(SILCLIP_OIIO_PLUGIN);
#endif
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back((exe.parent_path().parent_path() / "lib" / "libsilclip_oiio.so").string());
    candidates.push_back("libsilclip_oiio.so");
    void* handle = nullptr;
    for (const auto& c : candidates)
      if ((handle = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL))) break;
    if (!handle) {
      const char* why = dlerror();
      p.error = std::string("cannot load the image plugin libsilclip_oiio.so (") + (why ? why : "not found") +
                "); rebuild silclip";
      return;
    }
    p.can_write = reinterpret_cast<int (*)(const char*)>(dlsym(handle, "silclip_oiio_can_write"));
    p.write_rgba8 = reinterpret_cast<decltype(p.write_rgba8)>(dlsym(handle, "silclip_oiio_write_rgba8"));
    p.read_rgba8 = reinterpret_cast<decltype(p.read_rgba8)>(dlsym(handle, "silclip_oiio_read_rgba8_limited"));
    p.release = reinterpret_cast<void (*)(void*)>(dlsym(handle, "silclip_oiio_free"));
    if (!p.can_write || !p.write_rgba8 || !p.read_rgba8 || !p.release)
      p.error = "the image plugin libsilclip_oiio.so is incomplete; rebuild silclip";
  });
  if (!p.error.empty()) throw InputError(p.error);
  return p;
}

}  // namespace

namespace {

// Checks that `path` can be written as an image of w × h and returns the writer of its bytes.
std::function<bool(const std::string&)> image_writer(const std::string& path, int w, int h, const std::uint8_t* rgba) {
  if (w <= 0 || h <= 0 || !rgba)
    throw InputError("cannot write " + path + ": the image is empty (" + std::to_string(w) + "x" +
                     std::to_string(h) + ")");
  // PNG through libpng at its best compression (io/png_encode.h), RGB when opaque; the plugin
  // is not even loaded for it.
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png")
    return [w, h, rgba](const std::string& tmp) {
      const std::string png = encode_png_rgba8(w, h, rgba);
      std::FILE* f = std::fopen(tmp.c_str(), "wb");
      if (!f) throw std::runtime_error("cannot create the file");
      const bool ok = std::fwrite(png.data(), 1, png.size(), f) == png.size();
      if (std::fclose(f) != 0 || !ok) throw std::runtime_error("cannot write the file");
      return true;
    };
  const OiioPlugin& p = plugin();
  // Ask for a writer before any file is made, so an unknown extension is a clean error.
  if (!p.can_write(path.c_str()))
    throw InputError("cannot write " + path + ": no image writer for the extension '" +
                     std::filesystem::path(path).extension().string() + "' (use .png)");
  return [&p, w, h, rgba](const std::string& tmp) {
    char err[512] = {0};
    if (!p.write_rgba8(tmp.c_str(), w, h, rgba, err, sizeof err)) throw std::runtime_error(err);
    return true;
  };
}

}  // namespace

void write_image_rgba8(const std::string& path, int w, int h, const std::uint8_t* rgba) {
  write_file_atomically(path, image_writer(path, w, h, rgba));
}

void stage_image_rgba8(AtomicFileSet& set, const std::string& path, int w, int h, const std::uint8_t* rgba) {
  set.stage(path, image_writer(path, w, h, rgba));
}

ImageRGBA8 read_image_rgba8(const std::string& path) {
  // A regular file within the cap before OpenImageIO opens it: a FIFO would block its open, a
  // device feed it without end, a folder confuse it (core/bounded_file.h).
  check_regular_file(path, FileRole{"image", kMaxImageFileBytes});
  const OiioPlugin& p = plugin();
  ImageRGBA8 img;
  unsigned char* pixels = nullptr;
  char err[512] = {0};
  const int got = p.read_rgba8(path.c_str(), static_cast<long long>(kMaxImagePixels), &img.width, &img.height,
                               &img.file_channels, &pixels, err, sizeof err);
  if (got < 0)
    throw InputError(path + ": image is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                     " pixels, more than the " + std::to_string(kMaxImagePixels) + " an image may have; scale it down");
  if (got == 0) throw InputError(path + ": not a readable image (" + std::string(err) + ")");
  img.pixels.assign(pixels, pixels + static_cast<std::size_t>(img.width) * img.height * 4);
  p.release(pixels);
  return img;
}

}  // namespace silclip
