// silclip — closing the boundary loops of an open mesh.
//
// Each loop is closed by a fan of triangles around one new vertex at the loop's centroid (moved
// along the loop's normal when the fan about the centroid would cut through the mesh or itself),
// oriented with the mesh: boundary half-edge a→b of a face gets the new face (b, a, c), so the
// edge is then used once in each direction. This is how the paper's bunny (69,674 faces) is
// made from the scanned one (69,451 faces, 5 loops, 223 boundary edges). New vertices take the
// mean colour of their loop; new corners get texture coordinates (0,0) and zero normals.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/raw_mesh.h"

namespace silclip {

// Returns the number of faces added (the total length of the loops).
std::size_t close_holes(RawMesh& mesh, const std::vector<std::vector<std::uint32_t>>& boundary_loops);

}  // namespace silclip
