// silclip — placing the merged vertex of a progressive-hull collapse (Sander et al. 2000, §3).
//
// For the collapse of edge (a, b) into v, every face (p, q, r) of the neighbourhood before the
// collapse gives the constraint "v on or outside the plane of pqr"; the faces after the
// collapse are (v, q, r) for each surviving face around a or b, and the enclosed volume is
// linear in v. v minimises it over the feasible polytope, within a box of half-width
// `box_half_width` about the edge midpoint m. Everything is computed relative to m, so the
// result does not depend on where the model sits. The LP's point is then verified with the
// exact orient3d predicate against every constraint plane, in absolute coordinates (the
// rounding of m + x included); if rounding put it inside a plane the LP is solved again with
// its planes moved outward by a margin relative to the box (1e-10 h, growing tenfold), and the
// collapse is refused when that fails too.
#pragma once
#include <cstddef>

namespace silclip {

enum class PlacementStatus { kOk, kInfeasible, kBoxLimited, kRounding, kTooLarge };

struct Placement {
  PlacementStatus status = PlacementStatus::kInfeasible;
  double v[3] = {0, 0, 0};     // absolute position
  double volume_increase = 0;  // ≥ 0 up to rounding: the queue's priority
};

// Maximum faces in a neighbourhood (valence of a plus valence of b).
constexpr std::size_t kMaxPlacementFaces = 256;  // kLinearProgram3MaxConstraints

// old_faces: 9 doubles per face before the collapse (p, q, r, counter-clockwise from outside),
// absolute positions. new_faces: 6 doubles per face after the collapse (q, r): the face is
// (v, q, r). a, b: the edge's endpoints.
Placement place_hull_vertex(const double* old_faces, std::size_t old_count, const double* new_faces,
                            std::size_t new_count, const double a[3], const double b[3], double box_half_width);

}  // namespace silclip
