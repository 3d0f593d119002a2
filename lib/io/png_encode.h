// silclip — PNG encoding in memory through libpng, at zlib's best compression.
//
// The maps a bake or an export writes are large and smooth: zlib level 9 with libpng's adaptive
// filtering (each row takes whichever of the five PNG filters leaves the smallest sum of
// absolute differences) makes them about 40% smaller than stb_image_write's encoder. An image
// whose alpha is 255 everywhere is written as RGB (colour type 2): a tangent-space normal map
// and an opaque colour map carry no alpha, and a constant channel still costs bytes.
#pragma once
#include <cstdint>
#include <string>

namespace silclip {

// The PNG file's bytes for a w x h RGBA8 image, rows top first; RGB when every alpha is 255.
// level: zlib's compression level, 0 (none) to 9 (the default: smallest, slowest; level 6 writes
// the export's maps 6-8 % larger in about a tenth of the time, docs/benchmarks.md).
// Throws InputError (one line) when the size is not positive, the level is outside 0..9 or
// libpng fails.
std::string encode_png_rgba8(int w, int h, const std::uint8_t* rgba_top_row_first, int level = 9);

// True when every pixel's alpha is 255 (the image encode_png_rgba8 writes as RGB).
bool rgba8_is_opaque(std::size_t pixels, const std::uint8_t* rgba);

}  // namespace silclip
