// silclip — vertex normals of a triangle mesh (used by the renderer and the baker).
#pragma once
#include <cstddef>
#include <cstdint>

namespace silclip {

// Area-weighted vertex normals: each face adds its unnormalised normal (the cross product of
// two edges, whose length is twice its area) to its three corners; the sums are normalised.
// A vertex on no face, or whose faces cancel, gets (0, 0, 0).
//   positions  3 * vertex_count doubles
//   triangles  3 * face_count indices, counter-clockwise from outside
//   normals    out: 3 * vertex_count floats
void area_weighted_vertex_normals(const double* positions, std::size_t vertex_count,
                                  const std::uint32_t* triangles, std::size_t face_count,
                                  float* normals);

}  // namespace silclip
