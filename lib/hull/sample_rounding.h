// silclip — is a computed sample within its own rounding of a mesh's surface? (the nesting
// check's face samples, hull/nesting_check.h part (a)).
//
// What: a face sample is computed, not given, so one found outside `m` by less than the
// rounding of its construction counts as on the surface. For a face of m lying exactly in the
// plane of the sample's own face (orient3d == 0 at its three corners) the distance is measured
// in that plane, per edge in a coordinate plane, which stays well conditioned for the long
// slivers a hull is made of; for other faces it is the distance from the sample to the triangle
// (geom/point_triangle.h). Internal to the nesting check (namespace nesting).
#pragma once

#include "hull/nesting_mesh.h"

namespace silclip::nesting {

// q: the sample, computed on the face (A, B, C) of the other mesh with rounding error below
// `tolerance`. True when some non-degenerate face of m is within that rounding of q.
bool within_rounding(const Mesh& m, const double* q, double tolerance, const double* A,
                     const double* B, const double* C);

}  // namespace silclip::nesting
