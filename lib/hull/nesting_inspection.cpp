// silclip — the nesting inspector (see nesting_inspection.h): the orchestration. The check
// (hull/nesting_check) gives the verdict, the crossing edges and, for an outer hull, the
// original's vertex sides; the remaining sides are exact winding numbers (hull/exact_side);
// the regions are hull/violation_regions, the distances hull/one_sided_distance.
#include "hull/nesting_inspection.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <utility>

#include "core/input_error.h"
#include "geom/parallel_for.h"
#include "hull/exact_side.h"
#include "hull/nesting_mesh.h"
#include "hull/one_sided_distance.h"
#include "hull/violation_regions.h"
#include "mesh/mesh_measures.h"
#include "mesh/self_intersections.h"

namespace silclip {

using namespace nesting;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

ParallelOptions loop_options(const InspectionOptions& o, std::size_t per_worker) {
  return chunked_options(o.threads, o.cancel, per_worker);
}

// Strictly on the `want` side of closed mesh m (not on its surface), exactly.
bool strictly_on(const Mesh& m, const double* q, Want want, std::uint64_t seed) {
  if (contact(m, q) != kNone) return false;
  return strictly(classify(m, q, nullptr, seed), want);
}

// Per vertex of x: 1 when strictly on the `want` side of m.
std::vector<std::uint8_t> vertex_sides(const RawMesh& x, const Mesh& m, Want want, const InspectionOptions& o) {
  std::vector<std::uint8_t> side(x.vertex_count(), 0);
  parallel_for(side.size(), loop_options(o, 1024), [&](std::size_t v) {
    side[v] = strictly_on(m, &x.positions[3 * v], want, o.seed + v) ? 1 : 0;
  });
  return side;
}

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return static_cast<std::uint64_t>(std::min(a, b)) << 32 | std::max(a, b);
}

const double* vertex(const RawMesh& m, std::uint32_t v) { return &m.positions[3 * std::size_t{v}]; }

}  // namespace

NestingInspection inspect_nesting(const RawMesh& original, const RawMesh& hull, HullSide side,
                                  const InspectionOptions& options) {
  const Clock::time_point t_start = Clock::now();
  validate(original, "original");
  validate(hull, "hull");
  if (original.face_count() == 0) throw InputError("original: the mesh has no faces");
  if (hull.face_count() == 0) throw InputError("hull: the mesh has no faces");
  if (!is_closed(original)) throw InputError("original: the nesting inspector needs a closed mesh");
  if (!is_closed(hull)) throw InputError("hull: the nesting inspector needs a closed mesh");
  NestingInspection r;
  r.side = side;
  const bool outer = side == HullSide::kOuter;
  const std::size_t nv = original.vertex_count(), nf = original.face_count();
  r.diagonal = bounding_box(original).diagonal();

  // ---- the independent check ----
  Clock::time_point t0 = Clock::now();
  NestingOptions no;
  no.threads = options.threads;
  no.cancel = options.cancel;
  no.seed = options.seed;
  NestingDetail detail;
  r.report = outer ? check_enclosure(hull, original, no, &detail) : check_enclosure(original, hull, no, &detail);
  r.steps.check_s = seconds_since(t0);

  // ---- sides of the vertices, exactly ----
  t0 = Clock::now();
  const Mesh hull_mesh(hull, options.threads, options.cancel);
  std::unique_ptr<Mesh> original_mesh;  // built when needed
  auto original_index = [&]() -> const Mesh& {
    if (!original_mesh) original_mesh = std::make_unique<Mesh>(original, options.threads, options.cancel);
    return *original_mesh;
  };
  // Wrong side of the hull for the original: outside an outer hull, inside an inner one; wrong
  // side of the original for the hull: inside it (outer), outside it (inner).
  const Want original_want = outer ? Want::kOutside : Want::kInside;
  const Want hull_want = outer ? Want::kInside : Want::kOutside;
  // The sides the check did not decide are asked only of a pair it found not nested: a vertex
  // strictly inside the other mesh's solid has a neighbourhood there, whose points just outside
  // its own surface lie inside that solid, so the pair would not be nested.
  const bool nested = r.report.nested();
  if (outer) {
    r.original_wrong_side.resize(nv);
    for (std::size_t v = 0; v < nv; ++v)
      r.original_wrong_side[v] = detail.vertex_side[v] == NestingDetail::kOutside ? 1 : 0;
    r.hull_wrong_side = nested ? std::vector<std::uint8_t>(hull.vertex_count(), 0)
                               : vertex_sides(hull, original_index(), hull_want, options);
  } else {
    r.original_wrong_side =
        nested ? std::vector<std::uint8_t>(nv, 0) : vertex_sides(original, hull_mesh, original_want, options);
    r.hull_wrong_side.resize(hull.vertex_count());
    for (std::size_t v = 0; v < hull.vertex_count(); ++v)
      r.hull_wrong_side[v] = detail.vertex_side[v] == NestingDetail::kOutside ? 1 : 0;
  }
  for (std::uint8_t s : r.original_wrong_side) r.vertices_wrong_side += s;
  for (std::uint8_t s : r.hull_wrong_side) r.hull_vertices_wrong_side += s;
  r.edges_crossing = detail.inner_crossings.size() + detail.outer_crossings.size();
  r.steps.sides_s = seconds_since(t0);

  // ---- distances (the gap map and how loose) ----
  t0 = Clock::now();
  const SurfaceDistance to_hull(hull, options.threads, options.cancel);
  const SurfaceDistance to_original(original, options.threads, options.cancel);
  r.original_vertex_distance.assign(nv, 0.0);
  to_hull.distances(original.positions.data(), nv, r.original_vertex_distance.data(), options.threads,
                    options.cancel);
  OneSidedDistance loose =
      one_sided_distance(hull, to_original, options.samples_per_face, options.seed, options.threads, options.cancel);
  r.max_gap = loose.max;
  r.mean_gap = loose.mean;
  std::copy(loose.max_point, loose.max_point + 3, r.max_gap_point);
  r.hull_vertex_distance = std::move(loose.vertex_distance);
  if (r.diagonal > 0) {
    r.max_gap_rel = r.max_gap / r.diagonal;
    r.mean_gap_rel = r.mean_gap / r.diagonal;
  }
  r.steps.distances_s = seconds_since(t0);

  // ---- violation regions ----
  t0 = Clock::now();
  // The original's crossing edges (b for an outer hull, c for an inner one) and the hull's (c,
  // b) with the face of the original each crosses.
  const std::vector<NestingReport::Edge>& original_edges = outer ? detail.inner_crossings : detail.outer_crossings;
  const std::vector<NestingReport::Edge>& hull_edges = outer ? detail.outer_crossings : detail.inner_crossings;
  std::vector<std::uint8_t> flagged(nf, 0);
  std::vector<ExcursionCandidate> candidates;
  std::vector<std::uint8_t> vertex_attached(nv, 0);
  for (std::size_t f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = original.triangles[3 * f + static_cast<std::size_t>(c)];
      if (!r.original_wrong_side[v]) continue;
      flagged[f] = 1;
      if (vertex_attached[v]) continue;
      vertex_attached[v] = 1;
      ExcursionCandidate e;
      e.face = static_cast<std::uint32_t>(f);
      e.distance = r.original_vertex_distance[v];
      std::copy(vertex(original, v), vertex(original, v) + 3, e.point);
      candidates.push_back(e);
    }
  // Every flagged face first: the clusters, and in each the largest excursion of its wrong-side
  // vertices, below which no other candidate can raise it (so its exact side is not asked).
  std::vector<std::uint32_t> original_edge_face(original_edges.size());  // each edge's lowest face
  if (!original_edges.empty()) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> crossing;  // (edge, lowest face)
    for (const auto& e : original_edges)
      crossing.push_back({edge_key(static_cast<std::uint32_t>(e.a), static_cast<std::uint32_t>(e.b)),
                          std::numeric_limits<std::uint32_t>::max()});
    std::sort(crossing.begin(), crossing.end());
    for (std::size_t f = 0; f < nf; ++f)
      for (int c = 0; c < 3; ++c) {
        const std::uint64_t key =
            edge_key(original.triangles[3 * f + static_cast<std::size_t>(c)], original.triangles[3 * f + (c + 1) % 3]);
        const auto it = std::lower_bound(crossing.begin(), crossing.end(), std::make_pair(key, std::uint32_t{0}));
        if (it == crossing.end() || it->first != key) continue;
        flagged[f] = 1;
        it->second = std::min(it->second, static_cast<std::uint32_t>(f));
      }
    for (std::size_t i = 0; i < original_edges.size(); ++i) {
      const std::uint64_t key = edge_key(static_cast<std::uint32_t>(original_edges[i].a),
                                         static_cast<std::uint32_t>(original_edges[i].b));
      original_edge_face[i] =
          std::lower_bound(crossing.begin(), crossing.end(), std::make_pair(key, std::uint32_t{0}))->second;
    }
  }
  // A hull edge's face of the original: the one it crosses, or where the check named none (a
  // crossing found by the winding numbers along the edge), the nearest to its midpoint.
  std::vector<std::uint32_t> hull_edge_face(hull_edges.size(), 0);
  for (std::size_t i = 0; i < hull_edges.size(); ++i) {
    const auto& e = hull_edges[i];
    if (e.face >= 0 && static_cast<std::size_t>(e.face) < nf) {
      hull_edge_face[i] = static_cast<std::uint32_t>(e.face);
    } else {
      const double* a = vertex(hull, static_cast<std::uint32_t>(e.a));
      const double* b = vertex(hull, static_cast<std::uint32_t>(e.b));
      const double m[3] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
      double p[3];
      to_original.distance(m, p, &hull_edge_face[i]);
    }
    flagged[hull_edge_face[i]] = 1;
  }
  std::size_t clusters = 0;
  const std::vector<std::int32_t> cluster = face_clusters(original, flagged, &clusters);
  std::vector<double> floor(clusters, 0.0);
  for (const ExcursionCandidate& c : candidates) {
    double& x = floor[static_cast<std::size_t>(cluster[c.face])];
    x = std::max(x, c.distance);
  }
  auto floor_of = [&](std::uint32_t face) {
    return face < nf && cluster[face] >= 0 ? floor[static_cast<std::size_t>(cluster[face])] : 0.0;
  };

  // Seven interior points of a crossing edge. On an edge of the original, those strictly on the
  // wrong side of the hull are candidates. On an edge of the hull, those strictly on its wrong
  // side of the original stand for the original's surface above them: their nearest point on
  // the original is a candidate when it is itself strictly on the wrong side of the hull. Every
  // candidate is a point of the original with its distance from the hull's surface; with none,
  // the edge's midpoint at distance 0 marks the crossing.
  auto edge_candidates = [&](const RawMesh& own, const NestingReport::Edge& e, std::uint32_t face, bool own_is_hull,
                             std::uint64_t seed) {
    const double* a = vertex(own, static_cast<std::uint32_t>(e.a));
    const double* b = vertex(own, static_cast<std::uint32_t>(e.b));
    ExcursionCandidate best;
    best.face = face;
    best.distance = -1;
    const double at_least = floor_of(face);
    for (int k = 1; k <= 7; ++k) {
      const double t = k / 8.0;
      double q[3], p[3];
      for (int i = 0; i < 3; ++i) q[i] = a[i] + t * (b[i] - a[i]);
      const std::uint64_t s = seed + static_cast<std::uint64_t>(k);
      if (own_is_hull) to_original.distance(q, p);
      const double* x = own_is_hull ? p : q;
      const double d = to_hull.distance(x);
      if (d <= at_least || d <= best.distance) continue;
      if (own_is_hull && !strictly_on(*original_mesh, q, hull_want, s)) continue;
      if (!strictly_on(hull_mesh, x, original_want, s)) continue;
      best.distance = d;
      std::copy(x, x + 3, best.point);
    }
    if (best.distance < 0) {
      best.distance = 0;
      for (int i = 0; i < 3; ++i) best.point[i] = 0.5 * (a[i] + b[i]);
    }
    return best;
  };
  if (!original_edges.empty()) {
    std::vector<ExcursionCandidate> found(original_edges.size());
    parallel_for(original_edges.size(), loop_options(options, 16), [&](std::size_t i) {
      found[i] = edge_candidates(original, original_edges[i], original_edge_face[i], false, options.seed + 8 * i);
    });
    candidates.insert(candidates.end(), found.begin(), found.end());
  }
  if (!hull_edges.empty()) {
    original_index();
    std::vector<ExcursionCandidate> found(hull_edges.size());
    parallel_for(hull_edges.size(), loop_options(options, 16), [&](std::size_t i) {
      const auto& e = hull_edges[i];
      found[i] = edge_candidates(hull, e, hull_edge_face[i], true, options.seed + 8 * i);
    });
    candidates.insert(candidates.end(), found.begin(), found.end());
  }
  // Samples of every flagged face found, exactly, on the wrong side.
  {
    std::vector<std::uint32_t> list;
    for (std::size_t f = 0; f < nf; ++f)
      if (flagged[f]) list.push_back(static_cast<std::uint32_t>(f));
    const int per_face = 1 + std::max(0, options.samples_per_face);
    std::vector<ExcursionCandidate> found(list.size());
    std::vector<std::uint8_t> any(list.size(), 0);
    parallel_for(list.size(), loop_options(options, 64), [&](std::size_t i) {
      const std::uint32_t f = list[i];
      const std::uint32_t* t = &original.triangles[3 * std::size_t{f}];
      const double at_least = floor_of(f);
      for (int s = 0; s < per_face; ++s) {
        double q[3];
        face_sample(vertex(original, t[0]), vertex(original, t[1]), vertex(original, t[2]), options.seed, f, s, q);
        const double d = to_hull.distance(q);
        if (d <= at_least || (any[i] && d <= found[i].distance)) continue;
        if (!strictly_on(hull_mesh, q, original_want, options.seed + 8 * std::uint64_t{f} + static_cast<std::uint64_t>(s)))
          continue;
        any[i] = 1;
        found[i].face = f;
        found[i].distance = d;
        std::copy(q, q + 3, found[i].point);
      }
    });
    for (std::size_t i = 0; i < list.size(); ++i)
      if (any[i]) candidates.push_back(found[i]);
  }
  r.regions = violation_regions(original, flagged, candidates, r.diagonal, &r.face_region);
  for (const ViolationRegion& g : r.regions) r.max_excursion = std::max(r.max_excursion, g.max_excursion);
  r.max_excursion_rel = r.diagonal > 0 ? r.max_excursion / r.diagonal : 0;
  r.steps.regions_s = seconds_since(t0);

  // ---- the hull's self-intersections ----
  t0 = Clock::now();
  if (options.self_intersections) {
    const std::size_t cap = std::clamp<std::size_t>(options.max_self_intersections, 1, SIZE_MAX - 1);
    const std::vector<FacePair> pairs = find_self_intersections(hull.positions.data(), hull.vertex_count(),
                                                                hull.triangles.data(), hull.face_count(), cap + 1,
                                                                options.cancel);
    r.self_intersections_capped = pairs.size() > cap;
    r.self_intersections = std::min(pairs.size(), cap);
  }
  r.steps.self_intersections_s = seconds_since(t0);

  r.hull_volume = signed_volume(hull);
  r.original_volume = signed_volume(original);
  r.volume_ratio = r.original_volume != 0 ? r.hull_volume / r.original_volume : 0;
  r.time_s = seconds_since(t_start);
  return r;
}

}  // namespace silclip
