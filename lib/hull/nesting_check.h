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
// by `inner`. The surfaces may touch and share vertices, edges and faces — hull vertices lie on
// constraint planes and original vertices lie on hull faces all the time — so points exactly on
// `outer` count as inside. The check has four parts:
//  (a) points: every vertex of `inner`, and sample points on each face of `inner` (the centroid,
//      plus samples_per_face random barycentric points, deterministic in `seed`), must have
//      winding number of `outer` >= 1/2 or lie on `outer`. The generalised winding number
//      (geom/winding_number.h) decides every point it does not flag as near the surface (with
//      Winding::kExact, the default for a closed `outer`, no point: all are decided as the
//      flagged ones). A flagged point is decided exactly: on a face of `outer` by exact predicates
//      (orient3d == 0 and inside the closed triangle), else by the exact winding number — the
//      signed count of crossings of a segment from the point, in a random direction, to just
//      outside the box of `outer`, every sign an exact orient3d, a new direction when the
//      segment grazes an edge or corner. A face
//      sample is itself rounded (it is computed, not given), so a sample found outside by less
//      than the rounding of its own construction (16 ulps of its coordinates) is counted as on
//      the surface, and only then; when its face lies exactly in the plane of a face of
//      `outer` (orient3d == 0 at its three corners) that distance is measured in the plane,
//      which stays well conditioned for the long slivers a hull is made of.
//  (b) edges of `inner` against faces of `outer` (bounding-volume hierarchy, closed boxes): an
//      edge counts as crossing when it has points strictly outside `outer` although it may have
//      both endpoints inside — it passes out and back in. Decided exactly:
//      - endpoints strictly on opposite sides of a face's plane (orient3d) and the line through
//        the interior of the triangle (three orient3d of the same strict sign): crossing;
//      - an endpoint exactly on the plane: touching, no crossing by that face;
//      - the line through the relative interior of an edge of the face: crossing when, on
//        either side of the passage, the edge is strictly outside the wedge of the two faces at
//        that edge (convex wedge: above either plane; reflex: above both) — so an edge that
//        slides through a reflex edge of `outer` from inside to inside is not a crossing; at a
//        non-manifold edge of `outer` the passage is counted as crossing (conservative) and in
//        `unresolved`;
//      - the line through a vertex v of the face: the side of the point v + ε(r − v), ε → 0+,
//        for both endpoints r, by the exact winding number above with a symbolic perturbation;
//      - an endpoint p that lies on `outer`: the same for p + ε(r − p), so an edge that leaves
//        the surface outward from a shared vertex (across a notch of `outer`) is caught.
//  (c) edges of `outer` against faces of `inner` (test_outer_edges): an edge of `outer` that has
//      points strictly inside `inner` — the outer surface dips into the inner solid, which (a)
//      and (b) miss when the dip falls inside one face of `inner` between its vertices — the
//      same cases with the sides exchanged.
//  (d) nested() = no point outside, no crossing in (b) or (c).
// Completeness: (a)–(c) together detect every configuration in which the two surfaces cross
// transversally somewhere or a vertex of `inner` is outside, which covers every non-nested pair
// of closed meshes in general position; contacts that are degenerate in several ways at once
// (coplanar faces overlapping across a reflex edge, say) are left to the face samples.
// (b) and (c) as above are exact for embedded surfaces only: they read "the edge crosses a face
// of `outer`" as "it leaves the solid", true where each face separates winding 0 from 1.
// Self-intersecting meshes (the shared cow's horn runs into its head, and its hulls inherit
// that): a face can separate winding 2 from 1, both inside, and the surface of `outer` can run
// through the inside of its own solid. Then (options.self_intersection; by default asked of
// find_self_intersections, and only once (b) or (c) has flagged an edge) every edge that the
// local tests flag is judged again by the winding numbers along it. Edges they do not flag
// stay as they are: the local tests flag every passage that can change the winding number
// along an edge into the wanted side, so an unflagged edge has, off the surface, the winding
// number of its endpoints' neighbourhoods throughout (regions of negative winding number, from
// inside-out parts, are not considered):
//  - the edge is cut at every point where it passes through a face of the mesh judged
//    (`outer` in (b), `inner` in (c)) — endpoints strictly on opposite sides of the face's
//    plane and the line through the closed triangle, exact; the parameters t along the edge are
//    computed in double with a bound on their error, and passages through the same feature
//    (a face, an edge, a corner, named by its corner positions, so also where two faces of the
//    two meshes coincide) count once;
//  - the two end pieces are decided exactly: the winding number of p + ε(r − p), ε → 0+, by
//    the perturbed exact ray of (a); every other piece by the exact winding number of its
//    rounded midpoint, which stands for the piece when no face comes within 128 ulps of the
//    largest coordinate of it (far above the rounding of the midpoint and of that distance);
//    a piece lying in a face of the judged mesh (the edge in the face's plane and the midpoint
//    in the face, or on one of its edges) is on the surface;
//  - (b): the edge leaves the solid iff some piece has winding number of `outer` < 1/2.
//    (c): a piece with winding number of `inner` >= 1 (strictly inside it) is a dip, except
//    where `outer` self-intersects and its own surface there does not bound its solid: the edge
//    is then also cut where it passes through faces of `outer`, and the piece is excused when
//    the winding number of `outer` just outside its wedge at that piece (exactly, at a probe
//    point checked exactly to lie in the outer sector of the wedge, a quarter of the distance
//    from the midpoint to every other face of `outer`) is >= 1: buried inside `outer`'s own
//    solid, everything around it is enclosed.
//  Undecidable, counted as crossing and in `unresolved`: two consecutive passages through
//  different features whose parameters are not separated by their error bounds (a piece at the
//  rounding scale of the coordinates, such as an edge through a curve where faces intersect);
//  a midpoint within 128 ulps of a face it does not lie in; in (c), an outer edge that is not
//  manifold and consistently oriented, or is folded, or another face of `outer` (or another
//  edge of its two faces) within 4096 ulps of the midpoint. Both meshes must be closed for
//  this; where the judged mesh (or, in (c), a self-intersecting `outer`) is open, the local
//  verdict stands.
//  An embedded pair is judged by the local tests alone, exactly as before (detection runs only
//  when an edge is flagged, which for a nested embedded pair is never).
// The exact parts need closed meshes (every directed edge matched by its reverse); for an open
// `outer` the flagged points fall back to the on-face test and winding number >= 1/2, a passage
// through a corner counts as crossing and an endpoint on an edge or corner of `outer` is not
// followed (both counted in `unresolved`); likewise (c) for an open `inner`.
//
// Every decision is exact or relative to the geometry: the result does not change when both
// meshes are translated by 1e6 or scaled by 1e-4 … 1e4, beyond the rounding such a map does to
// the coordinates themselves. Work runs on `threads` worker threads; the report, first
// offenders included, does not depend on the thread count. The algorithms are one file each
// beside nesting_check.cpp (see there); the faces are searched through geom/face_bvh.h.
#pragma once
#include <cstddef>
#include <cstdint>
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
  // How (a) computes the winding number of `outer` at the points.
  //  kGeneralized: geom/winding_number.h (hierarchical); the points it flags near the surface
  //    are then decided exactly. Works for open meshes too.
  //  kExact: for a closed `outer`, every point as a flagged one: the exact winding number by the
  //    signed crossing count described in (a) — the same integer, with no floating-point sum,
  //    and faster at every size measured (see the numbers in nesting_check.cpp). An open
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
