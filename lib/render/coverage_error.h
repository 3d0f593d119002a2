// silclip — how far a rendered silhouette is from the original's, in pixels (no GL: plain
// RGBA images, as read back from an offscreen target). The measure of the paper's claim that
// clipping makes the coarse mesh's outline the original's (§1, §6): the pixels whose coverage
// (alpha > 0) differs from the original's, divided by the original silhouette's length in
// pixels, so that the figure does not grow with the image size. Below 1: on average less than
// one pixel off along the outline.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silclip {

// Pixels of the coverage (alpha > 0) with a 4-neighbour outside it or outside the image: the
// outline's length in pixels, near enough.
std::size_t silhouette_length_px(const std::vector<std::uint8_t>& rgba, int width, int height);

// Pixels covered in one image and not in the other (same size, RGBA).
std::size_t coverage_mismatch_px(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

}  // namespace silclip
