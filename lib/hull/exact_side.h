// silclip — which side of a mesh a point is on, decided exactly (the nesting check's part (a),
// hull/nesting_check.h, and the perturbed endpoints of its edge tests).
//
// What: whether a point lies on the surface (orient3d == 0 against a face's plane and inside the
// closed triangle, by exact 2D orientations in a coordinate plane the face projects onto one to
// one), else its exact winding number: the signed count of crossings of a segment from the
// point, in a pseudo-random direction (splitmix64 from the seed), to just outside the box of all
// faces, every sign an exact orient3d; a new direction when the segment grazes an edge or
// corner or lies in a face's plane (32 tries, then unresolved). A symbolic perturbation: with r
// given, the point is X = v + ε(r − v), ε → 0+, and every zero sign at v is decided at r.
// Inputs: a closed mesh for the winding number (nesting_mesh.h); the on-surface test and
// contact() work on any mesh. Internal to the nesting check (namespace nesting).
#pragma once
#include <cstdint>

#include "hull/nesting_mesh.h"

namespace silclip::nesting {

// Is X (in face f's plane) in the closed triangle f? X = v, or v + ε(r − v) with r given.
// strict (when not null): in its relative interior. False for a degenerate face.
bool in_closed_face(const Mesh& m, std::uint32_t f, const double* v, const double* r,
                    bool* strict = nullptr);

struct Classification {
  bool resolved = true;
  bool on_surface = false;
  int winding = 0;  // exact, when resolved and not on the surface
};

// The side of X = v + ε(r − v) (or of v itself, r null) against closed mesh m: on the surface,
// or its exact winding number (0 outside the box of all faces); resolved = false when every
// direction tried grazed.
Classification classify(const Mesh& m, const double* v, const double* r, std::uint64_t seed);

enum class Want { kOutside, kInside };  // the side of m whose strict points an edge must not reach

// Strictly on the `want` side: resolved, not on the surface, and winding <= 0 (outside) or
// >= 1 (inside).
inline bool strictly(const Classification& c, Want want) {
  if (!c.resolved || c.on_surface) return false;
  return want == Want::kOutside ? c.winding <= 0 : c.winding >= 1;
}

// Where a vertex of one mesh touches the other: kNone, the one face in whose relative interior
// it lies, or kBoundary (on an edge or corner of the other mesh, or on several faces).
constexpr std::int32_t kNone = -1, kBoundary = -2;
std::int32_t contact(const Mesh& m, const double* v);

}  // namespace silclip::nesting
