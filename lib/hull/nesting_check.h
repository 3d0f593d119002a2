// silclip — does one closed mesh enclose another? The progressive hulls' nesting check.
//
// Silhouette clipping (Sander, Gu, Gortler, Hoppe, Snyder, SIGGRAPH 2000, §3) is only correct
// when every coarse outer hull encloses the finer meshes, M^0 ⊇ M^1 ⊇ … ⊇ M^n, and every inner
// hull is enclosed by the original. The hull builder guarantees it by construction; this check
// proves it afterwards without trusting the builder: nothing here is shared with lib/hull's
// placement or queue. For an outer hull call check_enclosure(hull, original); for an inner hull
// check_enclosure(original, hull).
//
// What "outer encloses inner" means here: the closed solid bounded by `outer` (points of
// winding number >= 1/2, the paper's positive winding rule) contains the closed solid bounded
// by `inner`; the surfaces may touch and share vertices, edges and faces, so points exactly on
// `outer` count as inside. The check has four parts:
//  (a) points: every vertex of `inner`, and sample points on each face of `inner` (the centroid,
//      plus samples_per_face seeded barycentric points), must have winding number of `outer`
//      >= 1/2 or lie on `outer` — decided exactly where it matters (near the surface);
//  (b) edges of `inner` against faces of `outer`: an edge that has points strictly outside
//      `outer` (it may pass out and back in between two endpoints inside) is crossing;
//  (c) edges of `outer` against faces of `inner`: an edge of `outer` with points strictly inside
//      `inner` (a dip between the vertices of one face of `inner`) is crossing;
//  (d) nested() = no point outside, no crossing in (b) or (c).
// Guarantees: every sign is an exact predicate; (a)–(c) together detect every configuration in
// which the two surfaces cross transversally or a vertex of `inner` is outside, which covers
// every non-nested pair of closed meshes in general position. Self-intersecting meshes (a face
// may then separate winding 2 from 1) have the edges that the local tests flag judged again by
// winding numbers along them (options.self_intersection). What cannot be decided exactly is
// counted conservatively as crossing and in `unresolved`. Open meshes fall back to the parts
// that need no closedness (also counted in `unresolved`). The case analysis of each part and why
// it is exact: docs/correctness.md, "The nesting check".
//
// Every decision is exact or relative to the geometry: the result does not change when both
// meshes are translated by 1e6 or scaled by 1e-4 … 1e4, beyond the rounding such a map does to
// the coordinates themselves. Work runs on `threads` worker threads; the report, first
// offenders included, does not depend on the thread count. The algorithms are one file each
// beside nesting_check.cpp (see there); the faces are searched through geom/face_bvh.h.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/cancellation.h"
#include "mesh/raw_mesh.h"

namespace silclip {

struct NestingOptions {
  bool test_vertices = true;        // (a) the vertices of inner
  bool test_face_centroids = true;  // (a) one sample at each face's centroid
  int samples_per_face = 0;         // (a) and that many random barycentric samples per face
  std::uint64_t seed = 1;           // of the random samples
  bool test_inner_edges = true;     // (b)
  bool test_outer_edges = true;     // (c)
  unsigned threads = 0;             // 0: all cores; never more than the machine's cores
  // Set from another thread: every stage stops between chunks of its work (geom/parallel_for)
  // and check_enclosure throws Cancelled. Null (every command-line use): never cancelled.
  const CancelFlag* cancel = nullptr;
  // Called on the calling thread at the end of each stage with the fraction done, in [0, 1] and
  // never decreasing: the outer mesh's hierarchy 0.1, (a) 0.4, (b) 0.7, (c) 1. Null: not called.
  std::function<void(double)> progress;
  // How (a) computes the winding number of `outer` at the points.
  //  kGeneralized: geom/winding_number.h (hierarchical); the points it flags near the surface
  //    are then decided exactly. Works for open meshes too.
  //  kExact: for a closed `outer`, every point as a flagged one: the exact winding number by the
  //    signed crossing count described in (a) — the same integer, with no floating-point sum,
  //    and faster at every size measured (docs/benchmarks.md, "The nesting check"). An open
  //    `outer` falls back to kGeneralized.
  //  kAuto: kExact for a closed `outer`, else kGeneralized.
  enum class Winding { kAuto, kGeneralized, kExact } winding = Winding::kAuto;
  // Whether the meshes may intersect themselves (see "Self-intersecting meshes" above).
  //  kDetect: asks find_self_intersections (mesh/self_intersections.h), and only when (b) or
  //    (c) flags an edge by the local tests — a nested embedded pair costs nothing more.
  //  kEmbedded: trusts the caller that neither mesh intersects itself: the local tests only.
  //  kSelfIntersecting: treats both as self-intersecting without asking (flagged edges are
  //    always judged again by winding numbers).
  enum class SelfIntersection { kDetect, kEmbedded, kSelfIntersecting } self_intersection =
      SelfIntersection::kDetect;
};

struct NestingReport {
  // (a) points of inner against outer.
  std::size_t points_tested = 0;
  std::size_t points_outside = 0;
  std::size_t points_on_surface = 0;  // exactly on outer (vertices) or within rounding (samples)
  std::size_t points_exact = 0;       // flagged near the surface and decided exactly
  // The smallest winding number of outer over the tested points, points on the surface counted
  // as 0.5 (so nested() implies min_winding >= 0.5); +infinity when no point was tested.
  double min_winding = std::numeric_limits<double>::infinity();
  // (b) distinct edges of inner against the faces of outer.
  std::size_t edges_tested = 0;
  std::size_t edges_crossing = 0;
  // (c) distinct edges of outer against the faces of inner.
  std::size_t outer_edges_tested = 0;
  std::size_t outer_edges_crossing = 0;
  // Decisions that could not be made exactly and were taken conservatively (a passage through
  // a non-manifold edge counted as crossing; a perturbed test skipped for an open mesh; a point
  // whose exact ray grazed in every direction tried).
  std::size_t unresolved = 0;
  bool outer_closed = false, inner_closed = false;
  bool exact_winding = false;  // (a) decided every point by its exact winding number
  // Found (or declared) self-intersecting; asked only when (b) or (c) flagged an edge by the
  // local tests (outer: for (b) or (c); inner: for (c)), false when not asked.
  bool outer_self_intersecting = false, inner_self_intersecting = false;
  // Edges the local tests flagged and that were judged again by winding numbers along them.
  std::size_t edges_rejudged = 0, outer_edges_rejudged = 0;

  // First offenders, the lowest index of each kind (vertices before face samples; edges by
  // their sorted vertex pair); index -1 when there is none.
  struct Point {
    std::int64_t vertex = -1;  // a vertex of inner, or
    std::int64_t face = -1;    // a sample on this face of inner,
    int sample = -1;           // 0 the centroid, k >= 1 the k-th random sample
    double position[3] = {0, 0, 0};
    double winding = 0;
  } first_outside;
  struct Edge {
    std::int64_t a = -1, b = -1;  // vertex indices of the edge (in its own mesh)
    std::int64_t face = -1;       // the face of the other mesh it crosses
  } first_crossing, first_outer_crossing;

  bool nested() const { return points_outside == 0 && edges_crossing == 0 && outer_edges_crossing == 0; }
  // One line: "nested (…figures…)" or what the first offender is and where.
  std::string message() const;
};

// Where the nesting fails, item by item, for callers that show it (hull/nesting_inspection.h);
// filled when check_enclosure is given one, at no extra work.
struct NestingDetail {
  enum Side : std::uint8_t { kInside = 0, kOutside = 1, kOn = 2 };
  // (a) per vertex of inner, the verdict counted in the report (empty unless
  // options.test_vertices): strictly inside outer's solid, strictly outside it, or on outer.
  std::vector<std::uint8_t> vertex_side;
  // (b) every crossing edge of inner and (c) every crossing edge of outer, in the order of their
  // sorted vertex pairs: the edge (a, b) in its own mesh and a face of the other mesh it crosses.
  std::vector<NestingReport::Edge> inner_crossings, outer_crossings;
};

// Does `outer` enclose `inner`? Both: positions x y z per vertex, triangles counter-clockwise
// seen from outside (RawMesh's other fields are ignored). Throws InputError when an index is
// out of range or a coordinate is not finite, Cancelled when options.cancel is set. `detail`
// (when not null) receives the per-item outcomes above; the report is the same either way.
NestingReport check_enclosure(const RawMesh& outer, const RawMesh& inner,
                              const NestingOptions& options = {}, NestingDetail* detail = nullptr);

}  // namespace silclip
