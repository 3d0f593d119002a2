// silclip — the CPU reference of the stencil pass (paper §6): the winding number per pixel.
//
// The GL stencil pass draws the contour fans (fans.h) with the stencil op INCR_WRAP on
// front-facing and DECR_WRAP on back-facing triangles, so the stencil ends up holding the
// winding number of the projected contours (mod 256). This is the same computation on the CPU,
// with OpenGL's conventions, to test the GL pass and the contours against:
//   - mvp: column-major 4x4 floats (as glUniformMatrix4fv with transpose = false), applied in
//     double to the fans' float coordinates, giving clip coordinates (x, y, z, w);
//   - the near side: each triangle is clipped against the plane w = eps (eps = 1e-6 × the
//     triangle's largest |x|, |y| or |w|) before the perspective divide; z is not clipped, as
//     under GL_DEPTH_CLAMP, which the stencil pass should enable so that the winding does not
//     depend on the near and far planes (x and y need no clipping: coverage is computed per
//     pixel of the viewport);
//   - window coordinates x_w = (x/w + 1)·W/2, y_w = (y/w + 1)·H/2, row 0 at the bottom, pixel
//     (i, j) sampled at its centre (i + 0.5, j + 0.5);
//   - a triangle adds +1 at every pixel centre strictly inside it when it is counter-clockwise in
//     window coordinates (front-facing under glFrontFace(GL_CCW)), −1 when clockwise; zero-area
//     triangles add nothing.
// GL's fill rule (top-left) decides pixel centres exactly on an edge differently from
// "strictly inside", and GL rounds vertices to sub-pixel precision: `near_edge` marks the pixels
// whose centre is within edge_margin_px of any drawn triangle edge (after clipping, in window
// coordinates), the only pixels where a correct GL pass may differ from this reference.
//
// Cost: per triangle, its pixel bounding box (clamped to the viewport) row by row, each row's
// span found from the three edge functions and every pixel of it then tested with them in
// double; near_edge per edge over its margin capsule, row by row. No allocation besides the
// image.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silclip {

struct WindingImage {
  int width = 0, height = 0;
  std::vector<std::int32_t> winding;   // width*height, row-major from the bottom row (GL order);
                                       // the true sum (an 8-bit GL stencil holds it mod 256)
  std::vector<std::uint8_t> near_edge;  // width*height: 1 within the margin of a triangle edge

  std::int32_t at(int i, int j) const { return winding[static_cast<std::size_t>(j) * width + i]; }
  bool near(int i, int j) const { return near_edge[static_cast<std::size_t>(j) * width + i] != 0; }
};

// triangles: 9 floats per triangle (as Fans::triangles). Throws std::invalid_argument when width
// or height is <= 0 or > 16384, or edge_margin_px is negative or not finite. Triangles with a
// non-finite clip coordinate are skipped.
WindingImage rasterize_winding(const float* triangles, std::size_t triangle_count, const float mvp[16], int width,
                               int height, double edge_margin_px = 0.5);

// How every picture of winding numbers colours them (render --mode stencil, the viewport's
// stencil mode, the Stencil panel), one hue per value so neighbouring values stay apart:
// 1..4 blue, teal, green, yellow; -1..-4 red, orange, magenta, pink (beyond ±4 as ±4);
// 0 transparent (rgba 0, 0, 0, 0): the caller's background shows.
inline void winding_number_colour(int n, std::uint8_t* rgba) {
  static const std::uint8_t pos[4][3] = {{40, 90, 230}, {20, 180, 190}, {60, 190, 60}, {230, 210, 40}};
  static const std::uint8_t neg[4][3] = {{220, 50, 40}, {240, 140, 30}, {200, 40, 180}, {250, 150, 190}};
  if (n == 0) {
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
    return;
  }
  const std::uint8_t* c = n > 0 ? pos[(n < 4 ? n : 4) - 1] : neg[(-n < 4 ? -n : 4) - 1];
  rgba[0] = c[0], rgba[1] = c[1], rgba[2] = c[2], rgba[3] = 255;
}

}  // namespace silclip
