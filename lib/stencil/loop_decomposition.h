// silclip — loop decomposition (paper §6): long contours split into short loops.
//
// A fan about the centroid of a long contour has long thin triangles, which rasterise slowly
// and cover many pixels twice. Sander et al. §6 split such loops: a loop v_0 … v_{n-1} longer
// than the limit becomes the two loops
//     v_0 … v_m            (closed by the chord v_m -> v_0)
//     v_m … v_{n-1}, v_0   (closed by the chord v_0 -> v_m),      m = n / 2,
// recursively, until every loop has at most max_loop_length edges. The two chords are the same
// segment in opposite directions, so they cancel in the winding number at every point that is
// not on them: the stencil is unchanged. Each split adds 2 edges; loops no longer than the limit
// are copied unchanged, in order, and the halves of a split loop follow each other.
#pragma once
#include <cstddef>

#include "stencil/contours.h"

namespace silclip {

// Throws std::invalid_argument when max_loop_length < 3 (a loop of 3 cannot be split further).
Contours decompose_loops(const Contours& contours, std::size_t max_loop_length);

// How many loops that split makes of one loop of `edges` edges (1 when max_loop_length < 3:
// no decomposition), without making them.
std::size_t loops_after_split(std::size_t edges, std::size_t max_loop_length);

}  // namespace silclip
