// silclip — fans: each contour drawn as a fan of triangles about its centroid (paper §6).
//
// Sander et al. §6 draw every contour loop v_0 … v_{n-1} as the triangles (c, v_i, v_{i+1})
// (indices mod n) about a point c, counting +1 in the stencil where a triangle is front-facing
// and -1 where it is back-facing; the sum at a pixel is the winding number of the projected
// contour about it, whatever c is. c is the loop's 3D centroid: the mean of its vertices.
//
// Output is GL-ready: 9 floats per triangle (c, v_i, v_{i+1}), positions relative to `origin`,
// subtracted in double before the one rounding to float, so a model far from the origin keeps
// its precision (pass the centre the view matrix is relative to).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "stencil/contours.h"

namespace silclip {

struct Fans {
  std::vector<float> triangles;                      // 9 floats per triangle, loop by loop
  std::vector<std::uint32_t> loop_first_triangle{0};  // loops()+1 entries: loop k's triangles
                                                     // are [loop_first_triangle[k], [k+1])
  std::vector<double> centroids;                     // 3 per loop, absolute (not relative to origin)

  std::size_t triangle_count() const { return triangles.size() / 9; }
  std::size_t loops() const { return loop_first_triangle.empty() ? 0 : loop_first_triangle.size() - 1; }
};

// positions: 3 doubles per mesh vertex (every id in `contours` must index it); origin: 3 doubles.
// One triangle per contour edge, in the contours' order.
Fans build_fans(const Contours& contours, const double* positions, const double origin[3]);

}  // namespace silclip
