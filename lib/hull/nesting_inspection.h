// silclip — the nesting inspector: where a hull leaves the original, by how much, and where it
// is tight and where loose.
//
// For a hull made anywhere (this library at some level, another simplifier, a cage tool, a hand
// edit): an outer hull must enclose the original, an inner hull must be enclosed by it (the
// nesting silhouette clipping needs, Sander et al. 2000, §3). inspect_nesting gathers, for one
// hull:
//  - the independent check's report (hull/nesting_check.h): check_enclosure(hull, original) for
//    an outer hull, check_enclosure(original, hull) for an inner one — the verdict is its
//    nested();
//  - per vertex of the original, whether it is on the wrong side — strictly outside the outer
//    hull's solid, strictly inside the inner hull's — decided exactly (the check's own verdicts
//    for an outer hull; the exact winding number of hull/exact_side.h for an inner one), and per
//    vertex of the hull the same against the original (the hull's own wrong side); for a pair
//    the check finds nested these are all 0 without being asked (a vertex strictly inside the
//    other solid would make the pair not nested);
//  - the violation regions (hull/violation_regions.h): the original's faces on the wrong side
//    (a vertex on it, or crossed by an edge the check found crossing), connected through shared
//    edges, each with its face count, area and largest excursion, sorted largest first;
//  - the hull's self-intersecting face pairs (mesh/self_intersections.h), up to a cap;
//  - one-sided distances (hull/one_sided_distance.h): how loose — the largest and the
//    area-weighted mean distance from the hull's surface to the original's, by samples
//    (vertices, centroids and a few deterministic points per face) — and per-vertex distances
//    of both meshes to the other (the gap map); how wrong — the largest excursion;
//  - the volume ratio, hull / original (mesh/mesh_measures.h).
// Decisions of side are exact; distances are double-precision closest points computed relative
// to the query point (geom/point_triangle.h), so the figures scale with the geometry and do not
// change when both meshes are moved far from the origin. Relative figures are fractions of the
// original's bounding-box diagonal.
// Inputs: both meshes closed, oriented outward (load_mesh with require_closed); an open mesh is
// an InputError naming it ("original" or "hull"). A hull that does not overlap the original at
// all is simply not nested. Deterministic: nothing depends on the thread count.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/cancellation.h"
#include "hull/nesting_check.h"
#include "mesh/raw_mesh.h"

namespace silclip {

enum class HullSide { kOuter, kInner };

struct InspectionOptions {
  int samples_per_face = 3;  // deterministic samples per face besides its corners and centroid
  std::size_t max_self_intersections = 100000;  // the search stops there (count capped)
  bool self_intersections = true;               // search the hull's self-intersecting pairs
  unsigned threads = 0;                         // 0: all cores
  const CancelFlag* cancel = nullptr;           // set from another thread: throws Cancelled
  std::uint64_t seed = 1;                       // of the samples (and the check's rays)
};

// One connected cluster of the original's faces on the wrong side.
struct ViolationRegion {
  std::vector<std::uint32_t> faces;  // faces of the original, increasing
  double area = 0;
  // The largest distance from the hull's surface of the region's wrong-side points, and where
  // (a point of the original). The points: its vertices on the wrong side, sample points of its
  // faces (as the distances' samples) and seven points of each crossing edge of the original,
  // each found exactly on the wrong side, and for each crossing edge of the hull the original's
  // nearest points to seven points of that edge, those exactly on the wrong side. 0, with the
  // point at a crossing edge's midpoint, when none is (a sliver thinner than the samples'
  // spacing).
  double max_excursion = 0;
  double max_excursion_rel = 0;  // / the original's bounding-box diagonal
  double point[3] = {0, 0, 0};
};

struct NestingInspection {
  HullSide side = HullSide::kOuter;
  NestingReport report;  // the independent check
  bool nested() const { return report.nested(); }

  // Per vertex of the original: 1 on the wrong side of the hull (strictly), else 0.
  std::vector<std::uint8_t> original_wrong_side;
  std::size_t vertices_wrong_side = 0;
  // Per vertex of the hull: 1 on the wrong side of the original (an outer hull's vertex strictly
  // inside the original's solid, an inner hull's strictly outside it), else 0.
  std::vector<std::uint8_t> hull_wrong_side;
  std::size_t hull_vertices_wrong_side = 0;
  std::size_t edges_crossing = 0;  // edges of either mesh the check found crossing the other

  std::vector<ViolationRegion> regions;  // largest first: max excursion, then area
  std::vector<std::int32_t> face_region;  // per face of the original: its region, or -1
  double max_excursion = 0, max_excursion_rel = 0;  // over the regions

  std::size_t self_intersections = 0;  // the hull's intersecting face pairs
  bool self_intersections_capped = false;  // the search stopped at max_self_intersections

  // How loose: distances from the hull's surface samples to the original's surface.
  double max_gap = 0, mean_gap = 0, max_gap_rel = 0, mean_gap_rel = 0;
  double max_gap_point[3] = {0, 0, 0};  // on the hull
  std::vector<double> hull_vertex_distance;      // per hull vertex, to the original
  std::vector<double> original_vertex_distance;  // per original vertex, to the hull

  double hull_volume = 0, original_volume = 0, volume_ratio = 0;
  double diagonal = 0;  // of the original's bounding box

  struct Steps {
    double check_s = 0, sides_s = 0, regions_s = 0, distances_s = 0, self_intersections_s = 0;
  } steps;
  double time_s = 0;
};

// Inspects `hull` as the outer or inner hull of `original` (both closed; see above). Throws
// InputError for an open or empty mesh, a bad index or a coordinate that is not finite;
// Cancelled when options.cancel is set.
NestingInspection inspect_nesting(const RawMesh& original, const RawMesh& hull, HullSide side,
                                  const InspectionOptions& options = {});

}  // namespace silclip
