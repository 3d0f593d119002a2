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
// Throws InputError (one line) when the size is not positive or libpng fails.
std::string encode_png_rgba8(int w, int h, const std::uint8_t* rgba_top_row_first);

// True when every pixel's alpha is 255 (the image encode_png_rgba8 writes as RGB).
bool rgba8_is_opaque(std::size_t pixels, const std::uint8_t* rgba);

}  // namespace silclip
