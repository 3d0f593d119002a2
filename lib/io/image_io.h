// silclip — writing images (OpenImageIO). GL-free: the renderer reads pixels back and hands
// them here.
#pragma once
#include <cstdint>
#include <string>

namespace silclip {

// Writes a w x h RGBA image, 8 bits per channel, rows top first (flip glReadPixels output
// before calling). The format follows the extension (.png, .jpg, .tif, .exr, ... — anything
// OpenImageIO writes; formats without alpha get RGB). Written atomically
// (io/atomic_file.h): a failure leaves no partial file. Throws InputError with one line.
void write_image_rgba8(const std::string& path, int w, int h, const std::uint8_t* rgba_top_row_first);

}  // namespace silclip
