// silclip — reading and writing images through OpenImageIO (GL-free: the renderer reads pixels
// back and hands them here).
//
// OpenImageIO lives in a plugin (libsilclip_oiio.so, lib/io/plugin) loaded on the first call,
// because linking it costs every process ~0.4 s of start-up (see the plugin's header comment).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace silclip {

// Writes a w x h RGBA image, 8 bits per channel, rows top first (flip glReadPixels output
// before calling). The format follows the extension (.png, .jpg, .tif, .exr, ... — anything
// OpenImageIO writes; formats without alpha get RGB). PNG goes through libpng at zlib level 9
// with adaptive filtering, RGB when every alpha is 255 (io/png_encode.h). Written atomically
// (core/atomic_file.h): a failure leaves no partial file. Throws InputError with one line.
void write_image_rgba8(const std::string& path, int w, int h, const std::uint8_t* rgba_top_row_first);
// The same, staged in `set` (renamed into place by set.commit(), with the set's other files).
class AtomicFileSet;
void stage_image_rgba8(AtomicFileSet& set, const std::string& path, int w, int h, const std::uint8_t* rgba_top_row_first);

struct ImageRGBA8 {
  int width = 0, height = 0;
  int file_channels = 0;             // channels in the file (1..4); pixels are always RGBA
  std::vector<std::uint8_t> pixels;  // rows top first
};

// Reads any image OpenImageIO reads, as RGBA8. Throws InputError with one line.
ImageRGBA8 read_image_rgba8(const std::string& path);

}  // namespace silclip
