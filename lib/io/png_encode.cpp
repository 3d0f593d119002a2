// silclip — PNG through libpng (see png_encode.h).
#include "io/png_encode.h"

#include <png.h>

#include <csetjmp>
#include <vector>

#include "core/input_error.h"

namespace silclip {

bool rgba8_is_opaque(std::size_t pixels, const std::uint8_t* rgba) {
  for (std::size_t i = 0; i < pixels; ++i)
    if (rgba[4 * i + 3] != 255) return false;
  return true;
}

namespace {

struct PngSink {
  std::string bytes;
  std::string error;
};

void append_bytes(png_structp png, png_bytep data, png_size_t size) {
  static_cast<PngSink*>(png_get_io_ptr(png))->bytes.append(reinterpret_cast<const char*>(data), size);
}
void no_flush(png_structp) {}
// libpng's errors longjmp back to encode(); its warnings are dropped (none concern the output).
void on_error(png_structp png, png_const_charp message) {
  static_cast<PngSink*>(png_get_error_ptr(png))->error = message ? message : "unknown error";
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// Everything that setjmp may unwind past lives in the caller: no C++ object with a destructor
// is created between setjmp and the end of this function.
bool encode(PngSink& sink, int w, int h, bool rgb, int level, std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  if (!png) return sink.error = "cannot create the encoder", false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return sink.error = "cannot create the encoder", false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &sink, append_bytes, no_flush);
  png_set_compression_level(png, level);
  png_set_compression_mem_level(png, 9);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_ALL_FILTERS);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), 8,
               rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
               PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string encode_png_rgba8(int w, int h, const std::uint8_t* rgba, int level) {
  if (w <= 0 || h <= 0 || !rgba)
    throw InputError("cannot encode an empty " + std::to_string(w) + "x" + std::to_string(h) + " PNG");
  if (level < 0 || level > 9)
    throw InputError("the PNG compression level is 0 to 9, got " + std::to_string(level));
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const bool rgb = rgba8_is_opaque(n, rgba);
  std::vector<std::uint8_t> packed;
  std::vector<png_bytep> rows(static_cast<std::size_t>(h));
  if (rgb) {
    packed.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) packed[3 * i + k] = rgba[4 * i + k];
    for (int y = 0; y < h; ++y) rows[y] = packed.data() + 3 * static_cast<std::size_t>(w) * y;
  } else {
    for (int y = 0; y < h; ++y)
      rows[y] = const_cast<png_bytep>(rgba) + 4 * static_cast<std::size_t>(w) * y;  // libpng only reads them
  }
  PngSink sink;
  if (!encode(sink, w, h, rgb, level, rows))
    throw InputError("cannot encode a " + std::to_string(w) + "x" + std::to_string(h) + " PNG (libpng: " +
                     sink.error + ")");
  return sink.bytes;
}

}  // namespace silclip
