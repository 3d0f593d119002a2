// silclip — the order of the coarse faces in the atlas (paper §4): neighbours on the surface
// become neighbours in the image.
//
// The atlas (bake/atlas_layout.h) places its cells along a 2D Hilbert curve, so consecutive
// slots are mostly adjacent in the image. Its mip levels beyond the exact ones average a tile
// with the tiles next to it; when those are the faces next to it on the surface, the average is
// of related colours and normals instead of unrelated ones (washed-out colour, seams). This file
// gives the slots that order: the faces sorted by the 3D Hilbert index of their centroids.
//
// Hilbert index. The centroids are quantised to a 2^10 grid per axis over the mesh's bounding
// box (its largest side, so the cells are cubes), and each grid point's position along the 3D
// Hilbert curve over 2^10 × 2^10 × 2^10 (30 bits) is its key; faces sort by key, ties by face
// index, so the order is deterministic. Consecutive keys are 6-neighbours in the grid, so the
// order walks the surface in small steps: unlike Morton (Z) order, the curve never jumps across
// the box between two halves of it. O(F log F).
#pragma once
#include <cstdint>
#include <vector>

#include "mesh/raw_mesh.h"

namespace silclip {

// The position of grid point (x, y, z) along the 3D Hilbert curve over a 2^bits cube (each
// coordinate < 2^bits, 1 <= bits <= 21): a permutation of 0 .. 2^(3·bits) − 1 in which
// consecutive indices are 6-neighbours.
std::uint64_t hilbert_index_3d(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits);

// order[slot] = face: the faces of `mesh` by the Hilbert index of their centroids (above), for
// build_atlas_layout. A permutation of 0 .. face_count − 1 (empty for no faces); a degenerate
// box (all centroids equal, non-finite coordinates) leaves those faces in index order.
std::vector<std::uint32_t> atlas_face_order(const RawMesh& mesh);

}  // namespace silclip
