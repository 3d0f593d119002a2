// silclip — splitting non-manifold vertices.
//
// A vertex where two or more fans of faces meet only at that point (the shared cow's horn
// touches its head at one vertex) is given one copy per fan, so that the surface becomes a
// manifold whose copies coincide in space. Explicit and counted, unlike OpenMesh's silent
// duplication; only done when the user asks (--split-vertices).
#pragma once
#include <cstddef>

#include "mesh/raw_mesh.h"

namespace silclip {

// Returns the number of vertices added. Requires manifold, consistently oriented edges.
std::size_t split_nonmanifold_vertices(RawMesh& mesh);

}  // namespace silclip
