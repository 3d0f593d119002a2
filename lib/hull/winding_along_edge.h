// silclip — winding numbers along an edge: the nesting check's judgement of the edges its
// local tests flag when a mesh intersects itself (hull/nesting_check.h, "Self-intersecting
// meshes").
//
// What: the edge is cut at every passage through a face of the judged mesh (and, for part (c)
// with a self-intersecting `outer`, of its own mesh), each with a parameter t along the edge and
// a bound on its error, one passage per point of space (features named by their corner
// positions); the end pieces are decided by the exact side of the perturbed endpoints
// (exact_side.h), every other piece by the exact winding number of its rounded midpoint where
// no face comes within 128 ulps of it; a piece lying in a face is on the surface; pieces whose
// bounds overlap, or with a face too near, are undecided (counted as reaching the wanted side
// and in `unresolved`). In part (c) a piece strictly inside the judged mesh is excused when the
// winding number of `own` just outside its wedge there is >= 1 (buried in its own solid).
// Inputs: closed meshes. Internal to the nesting check (namespace nesting).
#pragma once
#include <cstdint>

#include "hull/edge_crossing.h"
#include "hull/exact_side.h"
#include "hull/nesting_mesh.h"

namespace silclip::nesting {

// Does some part of the edge (p, r) lie strictly on the `want` side of the closed mesh m?
// own (or null): the edge is edge (ia, ib) of the closed mesh `own`, and a piece strictly
// inside m counts only where the surface of `own` bounds its solid. seed: for the exact rays.
EdgeResult judge_by_winding(const Mesh& m, const double* p, const double* r, Want want,
                            std::uint64_t seed, const Mesh* own, std::uint32_t ia,
                            std::uint32_t ib);

}  // namespace silclip::nesting
