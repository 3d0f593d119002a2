// silclip — the nesting check (see nesting_check.h).
//
// The orchestration: the three parts (points, inner edges, outer edges), each run over the
// workers of geom/parallel_for into per-item results that are reduced in index order, so the
// report does not depend on scheduling; for self-intersecting meshes, the winding numbers along
// the edges the local tests flagged, which replace those edges' results before the reduction.
// The algorithms are one file each: nesting_mesh (the meshes and their face hierarchies),
// exact_side (a point on the surface, exact winding numbers by rays), edge_crossing (the exact
// local edge tests), sample_rounding (a sample within its rounding of the surface),
// winding_along_edge (the judgement of flagged edges), nesting_report (the message).
//
// Its time on holes3, the bunny and their hulls: docs/benchmarks.md, "The nesting check".
#include "hull/nesting_check.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <utility>
#include <vector>

#include "geom/parallel_for.h"
#include "geom/splitmix64.h"
#include "geom/winding_number.h"
#include "hull/edge_crossing.h"
#include "hull/exact_side.h"
#include "hull/nesting_mesh.h"
#include "hull/sample_rounding.h"
#include "hull/winding_along_edge.h"
#include "mesh/self_intersections.h"

namespace silclip {

using namespace nesting;

namespace {

// The loop's options for the check: options.threads and options.cancel, no more workers than
// one per `per_worker` items.
ParallelOptions parallel_options(const NestingOptions& options, std::size_t per_worker) {
  return chunked_options(options.threads, options.cancel, per_worker);
}

// Part (b) or (c): the edges of `e` against mesh m, by the local tests.
struct EdgePart {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // sorted, distinct
  std::vector<EdgeResult> results;                              // per edge
};

EdgePart test_edges(const RawMesh& e, const std::vector<std::int32_t>& contacts, const Mesh& m,
                    Want want, const NestingOptions& options) {
  EdgePart part;
  part.edges = unique_edges(e);
  const auto& edges = part.edges;
  part.results.resize(edges.size());
  parallel_for(edges.size(), parallel_options(options, 512), [&](std::size_t i) {
    const auto [a, b] = edges[i];
    part.results[i] = test_edge(m, &e.positions[3 * static_cast<std::size_t>(a)],
                                &e.positions[3 * static_cast<std::size_t>(b)], contacts[a],
                                contacts[b], want, options.seed + i);
  });
  return part;
}

// The counts and the first offender of a part, in edge order.
void reduce_edges(const EdgePart& part, std::size_t& tested, std::size_t& crossing,
                  NestingReport::Edge& first, std::size_t& unresolved,
                  std::vector<NestingReport::Edge>* all) {
  tested = part.edges.size();
  for (std::size_t i = 0; i < part.edges.size(); ++i) {
    unresolved += static_cast<std::size_t>(part.results[i].unresolved);
    if (!part.results[i].crossing) continue;
    const NestingReport::Edge e{part.edges[i].first, part.edges[i].second, part.results[i].face};
    if (all) all->push_back(e);
    if (crossing++ == 0) first = e;
  }
}

std::size_t flagged(const EdgePart& part) {
  std::size_t n = 0;
  for (const EdgeResult& r : part.results) n += r.crossing ? 1 : 0;
  return n;
}

std::vector<std::int32_t> contacts_with(const RawMesh& of, const Mesh& m, const NestingOptions& options) {
  std::vector<std::int32_t> c(of.vertex_count(), kNone);
  parallel_for(c.size(), parallel_options(options, 2048),
               [&](std::size_t v) { c[v] = contact(m, &of.positions[3 * v]); });
  return c;
}

// Judges the edges of `part` that the local tests flagged again by judge_by_winding.
std::size_t judge_flagged(EdgePart& part, const RawMesh& e, const Mesh& m, Want want,
                          const NestingOptions& options, const Mesh* own) {
  std::vector<std::size_t> which;
  for (std::size_t i = 0; i < part.results.size(); ++i)
    if (part.results[i].crossing) which.push_back(i);
  parallel_for(which.size(), parallel_options(options, 16), [&](std::size_t k) {
    const std::size_t i = which[k];
    const auto [a, b] = part.edges[i];
    part.results[i] = judge_by_winding(m, &e.positions[3 * static_cast<std::size_t>(a)],
                                       &e.positions[3 * static_cast<std::size_t>(b)], want,
                                       options.seed + i, own, a, b);
  });
  return which.size();
}

bool self_intersects(const RawMesh& m, const NestingOptions& options) {
  const NestingOptions::SelfIntersection mode = options.self_intersection;
  if (mode == NestingOptions::SelfIntersection::kEmbedded) return false;
  if (mode == NestingOptions::SelfIntersection::kSelfIntersecting) return true;
  return !find_self_intersections(m.positions.data(), m.vertex_count(), m.triangles.data(),
                                  m.face_count(), 1, options.cancel)
              .empty();
}

}  // namespace

NestingReport check_enclosure(const RawMesh& outer_mesh, const RawMesh& inner_mesh,
                              const NestingOptions& options, NestingDetail* detail) {
  if (detail) *detail = NestingDetail{};
  validate(outer_mesh, "outer");
  validate(inner_mesh, "inner");
  NestingReport report;
  throw_if_cancelled(options.cancel);
  const Mesh outer(outer_mesh, options.threads, options.cancel);
  auto report_progress = [&options](double f) {
    if (options.progress) options.progress(f);
  };
  report_progress(0.1);
  report.outer_closed = outer.closed;
  const std::size_t inner_vertices = inner_mesh.vertex_count();
  const std::size_t inner_faces = inner_mesh.face_count();
  const bool want_inner_contacts = options.test_vertices || options.test_inner_edges;
  const std::vector<std::int32_t> inner_contacts =
      want_inner_contacts ? contacts_with(inner_mesh, outer, options)
                          : std::vector<std::int32_t>(inner_vertices, kNone);

  // ---- (a) points ----
  const int per_face = (options.test_face_centroids ? 1 : 0) + std::max(0, options.samples_per_face);
  const std::size_t vertex_points = options.test_vertices ? inner_vertices : 0;
  const std::size_t n_points = vertex_points + inner_faces * static_cast<std::size_t>(per_face);
  std::vector<double> points(3 * n_points);
  std::vector<double> tolerance(n_points, 0.0);  // rounding of a sample's construction
  if (options.test_vertices)
    std::copy(inner_mesh.positions.begin(), inner_mesh.positions.end(), points.begin());
  for (std::size_t f = 0; f < inner_faces && per_face > 0; ++f) {
    const double* A = &inner_mesh.positions[3 * static_cast<std::size_t>(inner_mesh.triangles[3 * f])];
    const double* B = &inner_mesh.positions[3 * static_cast<std::size_t>(inner_mesh.triangles[3 * f + 1])];
    const double* C = &inner_mesh.positions[3 * static_cast<std::size_t>(inner_mesh.triangles[3 * f + 2])];
    double size = 0, magnitude = 0;
    for (int k = 0; k < 3; ++k) {
      size = std::max({size, std::fabs(B[k] - A[k]), std::fabs(C[k] - A[k])});
      magnitude = std::max({magnitude, std::fabs(A[k]), std::fabs(B[k]), std::fabs(C[k])});
    }
    std::uint64_t state = options.seed ^ (0xD1B54A32D192ED03ull * (f + 1));
    for (int s = 0; s < per_face; ++s) {
      double beta = 1.0 / 3, gamma = 1.0 / 3;
      if (s > 0 || !options.test_face_centroids) {  // uniform on the triangle
        const double r1 = std::sqrt(splitmix64_uniform01(state)), r2 = splitmix64_uniform01(state);
        beta = r1 * (1 - r2);
        gamma = r1 * r2;
      }
      const std::size_t i = vertex_points + f * static_cast<std::size_t>(per_face) + static_cast<std::size_t>(s);
      for (int k = 0; k < 3; ++k)
        points[3 * i + k] = A[k] + (beta * (B[k] - A[k]) + gamma * (C[k] - A[k]));
      // Rounding of the sample's construction, and of the distance to a long sliver of outer
      // (whose projection loses ~eps x its length / width): a sample that far from outer's surface
      // counts as on it. 1e-9 of the inner face's size is far below any violation that matters
      // (the vertices and every edge crossing are decided exactly), far above rounding.
      tolerance[i] = std::max(16 * DBL_EPSILON * (magnitude + size), 1e-9 * size);
    }
  }
  std::vector<double> winding(n_points, 0.0);
  std::vector<std::uint8_t> near(n_points, 1);  // exact winding numbers: every point "near"
  const bool exact_winding = outer.closed && options.winding != NestingOptions::Winding::kGeneralized;
  report.exact_winding = exact_winding;
  if (!exact_winding) {
    WindingNumberOptions wopt;
    wopt.threads = options.threads;
    wopt.cancel = options.cancel;
    winding_numbers(outer_mesh.positions.data(), outer_mesh.triangles.data(), outer.face_count,
                    points.data(), n_points, winding.data(), near.data(), wopt);
  }
  // Per point: 0 inside, 1 outside, 2 on the surface; 3 bit: decided exactly; unresolved bit.
  enum : std::uint8_t { kInside = 0, kOutside = 1, kOn = 2, kExact = 4, kUnresolved = 8 };
  std::vector<std::uint8_t> verdict(n_points);
  std::vector<double> used(n_points);  // the winding number the verdict rests on
  parallel_for(n_points, parallel_options(options, 1024), [&](std::size_t i) {
    const double* q = &points[3 * i];
    const bool is_vertex = i < vertex_points;
    std::uint8_t v = 0;
    double w = winding[i];
    if (is_vertex && inner_contacts[i] != kNone) {
      v = kOn;
    } else if (near[i] && outer.closed) {
      const Classification c = classify(outer, q, nullptr, options.seed + i);
      if (!c.resolved) {
        v = kUnresolved | (w >= 0.5 ? kInside : kOutside);
      } else if (c.on_surface) {
        v = kOn | kExact;
      } else {
        w = c.winding;
        v = kExact | (w >= 0.5 ? kInside : kOutside);
      }
    } else if (near[i] && contact(outer, q) != kNone) {  // an open outer
      v = kOn | kExact;
    } else {
      v = w >= 0.5 ? kInside : kOutside;
    }
    if ((v & 3) == kOutside && !is_vertex) {  // outside by less than its own rounding?
      const std::uint32_t* t =
          &inner_mesh.triangles[3 * ((i - vertex_points) / static_cast<std::size_t>(per_face))];
      if (within_rounding(outer, q, tolerance[i], &inner_mesh.positions[3 * std::size_t{t[0]}],
                          &inner_mesh.positions[3 * std::size_t{t[1]}],
                          &inner_mesh.positions[3 * std::size_t{t[2]}]))
        v = static_cast<std::uint8_t>((v & ~3) | kOn);
    }
    if ((v & 3) == kOn) w = 0.5;
    verdict[i] = v;
    used[i] = w;
  });
  report.points_tested = n_points;
  if (detail) {
    detail->vertex_side.resize(vertex_points);
    for (std::size_t i = 0; i < vertex_points; ++i) detail->vertex_side[i] = verdict[i] & 3;
  }
  for (std::size_t i = 0; i < n_points; ++i) {
    const std::uint8_t v = verdict[i];
    report.min_winding = std::min(report.min_winding, used[i]);
    if (v & kExact) ++report.points_exact;
    if (v & kUnresolved) ++report.unresolved;
    if ((v & 3) == kOn) ++report.points_on_surface;
    if ((v & 3) != kOutside) continue;
    if (report.points_outside++ > 0) continue;
    NestingReport::Point& first = report.first_outside;
    if (i < vertex_points) {
      first.vertex = static_cast<std::int64_t>(i);
    } else {
      first.face = static_cast<std::int64_t>((i - vertex_points) / static_cast<std::size_t>(per_face));
      first.sample = static_cast<int>((i - vertex_points) % static_cast<std::size_t>(per_face)) +
                     (options.test_face_centroids ? 0 : 1);
    }
    for (int k = 0; k < 3; ++k) first.position[k] = points[3 * i + k];
    first.winding = used[i];
  }
  points.clear();
  points.shrink_to_fit();
  report_progress(0.4);

  // ---- (b) edges of inner against outer ----
  // A self-intersecting outer is asked for (options.self_intersection) only when the local tests
  // flag an edge, so an embedded pair that is nested costs nothing more.
  int outer_self = -1;  // unknown
  auto outer_intersects = [&] {
    if (outer_self < 0) outer_self = self_intersects(outer_mesh, options) ? 1 : 0;
    return outer_self == 1;
  };
  if (options.test_inner_edges) {
    EdgePart part = test_edges(inner_mesh, inner_contacts, outer, Want::kOutside, options);
    if (outer.closed && flagged(part) > 0 && outer_intersects())
      report.edges_rejudged = judge_flagged(part, inner_mesh, outer, Want::kOutside, options, nullptr);
    reduce_edges(part, report.edges_tested, report.edges_crossing, report.first_crossing,
                 report.unresolved, detail ? &detail->inner_crossings : nullptr);
  }
  report_progress(0.7);

  // ---- (c) edges of outer against inner ----
  if (options.test_outer_edges) {
    const Mesh inner(inner_mesh, options.threads, options.cancel);
    report.inner_closed = inner.closed;
    const auto outer_contacts = contacts_with(outer_mesh, inner, options);
    EdgePart part = test_edges(outer_mesh, outer_contacts, inner, Want::kInside, options);
    if (inner.closed && flagged(part) > 0) {
      const bool own = outer.closed && outer_intersects();
      report.inner_self_intersecting = self_intersects(inner_mesh, options);
      if (own || report.inner_self_intersecting)
        report.outer_edges_rejudged =
            judge_flagged(part, outer_mesh, inner, Want::kInside, options, own ? &outer : nullptr);
    }
    reduce_edges(part, report.outer_edges_tested, report.outer_edges_crossing,
                 report.first_outer_crossing, report.unresolved,
                 detail ? &detail->outer_crossings : nullptr);
  } else {
    report.inner_closed = is_closed(inner_mesh);
  }
  report.outer_self_intersecting = outer_self == 1;
  report_progress(1.0);
  return report;
}

}  // namespace silclip
