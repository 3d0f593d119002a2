// silclip — a guaranteed upper bound of the one-sided distance from one surface to another
// (the deviation of a progressive-hull level from the original, silhouette/silhouette_levels.h).
//
// What: max over every point x of `from` of dist(x, to), bounded above, by branch and bound on
// the faces of `from`. A cell is a sub-triangle T of a face, with its three corners and its
// centroid c evaluated through SurfaceDistance (one_sided_distance.h): the distance and the
// nearest point and face of `to`. These bounds hold over T, and the smallest is taken:
//   Lipschitz   dist(·, to) is 1-Lipschitz, so max_T d ≤ d(c) + max_corner |corner − c|;
//   convex      for any face t of `to`, dist(·, to) ≤ dist(·, t), which is convex (the distance
//               to a convex set), so its maximum over T is at a corner: max_T d ≤ max_corner
//               dist(corner, t); t ranges over the faces of `to` nearest to c and to the three
//               corners. For t nearest to c it is never looser than the Lipschitz bound
//               (dist(corner, t) ≤ |corner − c| + d(c)), and it is exact once one face of `to`
//               is nearest over all of T — where a hull level coincides with the original it is
//               0 at once, where the Lipschitz bound would need cells below the floor's size;
//   piecewise   where those samples have different nearest faces, T is cut into the convex
//               parts nearer to each sample's nearest point than to the others' (planes), and
//               each part is bounded as above against that sample's face, at its own vertices:
//               any cover of T by convex parts is valid, and this one follows where the nearest
//               face changes; when exactly two faces are nearest and they share an edge, T is
//               cut instead by the plane bisecting their dihedral angle (the reflection across
//               it swaps the two faces' half-planes, so each side is where its face is the
//               nearer): a cell across an edge of `to` is then bounded almost exactly.
// Every distance evaluated is a lower bound of the maximum. First the vertices and centroids
// of `from` give a lower bound L; then each face is refined on its own: the cell of largest
// bound is bisected across its longest edge (a split in 4 would keep a sliver's shape: long
// thin hull faces over flat stretches of the original need their long side cut) while its bound
// exceeds
//   max(L, the face's own best) · (1 + rel_tolerance) + floor,
// floor = 1e-6 × the diagonal of `from`'s bounding box (an absolute floor relative to the
// model's size, for surfaces that touch). Each face starts with a budget of 64 cells; the
// faces that used it up are refined again from the start with 8 times the budget, worst first
// and with L raised to the best distance found so far, round after round, while the cells of
// the whole call stay below 1024 × faces (at least 65,536). After that a face's bound is the
// largest bound of its cells left: still valid, only looser. Measured: 20–110 cells a face on
// the outer levels of holes3 and the bunny (docs/benchmarks.md, "Silhouette levels").
// Cells are given by barycentric corners that are dyadic fractions of the face (exact), the
// points computed as A + u(B − A) + v(C − A). The rounding margin added to `upper`,
// 64 ε (max |coordinate| of `from` + the diagonal of its box + upper), ε the double's machine
// epsilon, covers the rounding of those points, of the nearest points SurfaceDistance gives and
// of the distances (computed relative to the query point, exact to a few ulps of the distance
// and of the nearest face's size), so `upper` stays an upper bound in floating point far from
// the origin and at any scale, for a `to` whose faces are no larger than `from`'s box (an
// original and its hull: the hull encloses it).
// Parallel over faces (geom/parallel_for.h), each face's work depending on L and its own
// cells only, reduced in face order: the result is the same for any thread count.
#pragma once
#include <cstddef>

#include "core/cancellation.h"
#include "hull/one_sided_distance.h"
#include "mesh/raw_mesh.h"

namespace silclip {

struct DeviationBound {
  double upper = 0;        // ≥ max over every point x of `from` of dist(x, to): guaranteed
  double lower = 0;        // the largest distance actually found at a sample (≤ the true max)
  std::size_t cells = 0;   // sub-triangles evaluated
};

// `from` with finite coordinates and valid indices; `to` with at least one face (else upper
// and lower are +infinity). rel_tolerance ≥ 0 (a negative value counts as 0). threads = 0: all
// cores. cancel: throws Cancelled. A mesh without faces gives {0, 0, 0}.
DeviationBound deviation_bound(const RawMesh& from, const SurfaceDistance& to, double rel_tolerance,
                               unsigned threads, const CancelFlag* cancel);

}  // namespace silclip
