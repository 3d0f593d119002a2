// Tests of lib/silhouette and geom/gilbert_closest_point (paper §5): Gilbert's nearest point,
// the anchored cones' guarantee against the float face test, and the forest (and the flat
// clusters) returning exactly the brute-force set on random and adversarial views.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <utility>

#include "geom/gilbert_closest_point.h"
#include "mesh/builtin_models.h"
#include "core/input_error.h"
#include "mesh/load_mesh.h"
#include "silhouette/adversarial_views.h"
#include "silhouette/anchored_cones.h"
#include "silhouette/brute_force.h"
#include "silhouette/flat_clusters.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/random_views.h"
#include "test_support.h"

using namespace silclip;

namespace {

GilbertResult gilbert(const std::vector<double>& p) { return gilbert_closest_point(p.data(), p.size() / 3); }

// x is the nearest point of conv(points) iff x lies in it and p·x >= |x|² for every point.
void expect_nearest(const std::vector<double>& pts, const GilbertResult& g, double tol = 1e-9) {
  const double xx = g.x[0] * g.x[0] + g.x[1] * g.x[1] + g.x[2] * g.x[2];
  for (std::size_t i = 0; i < pts.size() / 3; ++i)
    EXPECT_GE(pts[3 * i] * g.x[0] + pts[3 * i + 1] * g.x[1] + pts[3 * i + 2] * g.x[2], xx - tol) << "point " << i;
}

TEST(Gilbert, SimpleHulls) {
  GilbertResult g = gilbert({0, 0, 2});
  EXPECT_DOUBLE_EQ(g.x[2], 2);
  g = gilbert({1, 0, 0, 0, 1, 0});
  EXPECT_NEAR(g.x[0], 0.5, 1e-15);
  EXPECT_NEAR(g.x[1], 0.5, 1e-15);
  // A triangle in the plane z = 1 around the z axis: the nearest point is (0, 0, 1).
  g = gilbert({1, 1, 1, 1, -1, 1, -1, 0, 1});
  EXPECT_FALSE(g.origin_inside);
  EXPECT_NEAR(g.x[0], 0, 1e-14);
  EXPECT_NEAR(g.x[1], 0, 1e-14);
  EXPECT_NEAR(g.x[2], 1, 1e-14);
  // The six axis directions surround the origin; so do two antipodal points.
  EXPECT_TRUE(gilbert({1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1}).origin_inside);
  EXPECT_TRUE(gilbert({0, 0, 1, 0, 0, -1}).origin_inside);
}

TEST(Gilbert, RandomCapsSatisfyTheNearestPointCondition) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    // Unit normals within a cap of random width about a random axis, some duplicated.
    const double spread = 0.05 + 1.5 * (trial % 10) / 10.0;
    std::vector<double> pts;
    for (int i = 0; i < 40; ++i) {
      double p[3] = {spread * u(gen), spread * u(gen), 1.0};
      const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + 1.0);
      for (double& x : p) pts.push_back(x / l);
      if (i % 7 == 0) pts.insert(pts.end(), pts.end() - 3, pts.end());
    }
    const GilbertResult g = gilbert(pts);
    ASSERT_FALSE(g.origin_inside);
    expect_nearest(pts, g);
  }
}

// The faces of an icosphere whose normals lie within `deg` degrees of +z.
std::vector<std::uint32_t> cap_faces(const SilhouetteMesh& m, double deg) {
  std::vector<std::uint32_t> f;
  for (std::size_t i = 0; i < m.face_count(); ++i)
    if (m.planes[4 * i + 2] > std::cos(deg * M_PI / 180)) f.push_back(static_cast<std::uint32_t>(i));
  return f;
}

void expect_cones_conservative(const SilhouetteMesh& m, const std::vector<std::uint32_t>& faces, int samples) {
  const AnchoredCones c = compute_anchored_cones(m.planes.data(), m.centroids.data(), faces.data(), faces.size());
  ASSERT_TRUE(c.valid);
  float apex_f[3], apex_b[3], axis[3];
  const double inv = 1 / std::cos(c.theta_stored);
  for (int k = 0; k < 3; ++k) {
    apex_f[k] = static_cast<float>(c.front_apex[k]);
    apex_b[k] = static_cast<float>(c.back_apex[k]);
    axis[k] = static_cast<float>(c.axis[k] * inv);
  }
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(0, 1);
  int in_front = 0, in_back = 0;
  for (int s = 0; s < samples; ++s) {
    // Eyes near the cones' boundaries: at the stored angle times (1 ± 1e-3 .. 1e-7), at all
    // distances, from both apexes.
    const bool front = s % 2 == 0;
    const double* apex = front ? c.front_apex : c.back_apex;
    const double sign = front ? 1 : -1;
    const double rel = std::pow(10.0, -7 + 4 * u(gen)) * (s % 4 < 2 ? -1 : 1);
    const double th = c.theta_stored * (1 + rel), phi = 2 * M_PI * u(gen), d = m.radius * std::pow(10.0, -4 + 6 * u(gen));
    double a[3] = {c.axis[0] * sign, c.axis[1] * sign, c.axis[2] * sign}, p1[3], p2[3];
    const double t[3] = {std::fabs(a[0]) < 0.6 ? 1.0 : 0.0, std::fabs(a[0]) < 0.6 ? 0.0 : 1.0, 0.0};
    p1[0] = a[1] * t[2] - a[2] * t[1], p1[1] = a[2] * t[0] - a[0] * t[2], p1[2] = a[0] * t[1] - a[1] * t[0];
    const double l = std::sqrt(p1[0] * p1[0] + p1[1] * p1[1] + p1[2] * p1[2]);
    for (double& x : p1) x /= l;
    p2[0] = a[1] * p1[2] - a[2] * p1[1], p2[1] = a[2] * p1[0] - a[0] * p1[2], p2[2] = a[0] * p1[1] - a[1] * p1[0];
    float eye[3];
    for (int k = 0; k < 3; ++k)
      eye[k] = static_cast<float>(apex[k] + d * (std::cos(th) * a[k] + std::sin(th) * (std::cos(phi) * p1[k] + std::sin(phi) * p2[k])));
    const bool f_in = in_anchored_cone(apex_f, axis, eye, 1.0f), b_in = in_anchored_cone(apex_b, axis, eye, -1.0f);
    in_front += f_in, in_back += b_in;
    for (std::uint32_t f : faces) {
      if (f_in) {
        ASSERT_TRUE(face_front(&m.planes[4 * f], eye)) << "front cone holds an eye that sees face " << f << " from behind";
      }
      if (b_in) {
        ASSERT_FALSE(face_front(&m.planes[4 * f], eye)) << "back cone holds an eye that sees face " << f;
      }
    }
  }
  // The test must exercise both cones, not only miss them.
  EXPECT_GT(in_front, samples / 10);
  EXPECT_GT(in_back, samples / 10);
}

TEST(AnchoredCones, ConservativeOnCurvedAndFlatClusters) {
  const SilhouetteMesh sphere = make_silhouette_mesh(make_icosphere(4));
  for (double deg : {3.0, 20.0, 60.0}) {
    SCOPED_TRACE(deg);
    expect_cones_conservative(sphere, cap_faces(sphere, deg), 4000);
  }
  // Coplanar: one side of the gridded cube (θ capped just below 90°).
  const SilhouetteMesh cube = make_silhouette_mesh(silclip_test::gridded_cube(12));
  std::vector<std::uint32_t> side;
  for (std::size_t i = 0; i < cube.face_count(); ++i)
    if (cube.planes[4 * i + 2] > 0.5f) side.push_back(static_cast<std::uint32_t>(i));
  ASSERT_EQ(side.size(), 2u * 12 * 12);
  const AnchoredCones c = compute_anchored_cones(cube.planes.data(), cube.centroids.data(), side.data(), side.size());
  ASSERT_TRUE(c.valid);
  EXPECT_GT(c.theta, M_PI / 2 - 2e-4);
  EXPECT_LT(c.theta, M_PI / 2);
  expect_cones_conservative(cube, side, 4000);
}

TEST(AnchoredCones, NoConeWhenNormalsSurroundTheOrigin) {
  const SilhouetteMesh sphere = make_silhouette_mesh(make_icosphere(2));
  std::vector<std::uint32_t> all(sphere.face_count());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  EXPECT_FALSE(compute_anchored_cones(sphere.planes.data(), sphere.centroids.data(), all.data(), all.size()).valid);
  // A hemisphere and a little more has no cone either (θ would be negative).
  EXPECT_FALSE(compute_anchored_cones(sphere.planes.data(), sphere.centroids.data(), cap_faces(sphere, 100).data(),
                                      cap_faces(sphere, 100).size())
                   .valid);
}

// Sorted copy of the first n entries.
std::vector<std::uint64_t> sorted(const std::vector<std::uint64_t>& v, std::size_t n) {
  std::vector<std::uint64_t> s(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
  std::sort(s.begin(), s.end());
  return s;
}

struct Checked {
  std::size_t views = 0, silhouette_edges = 0, tested_edges = 0;
};

// The paper's cost ratio k_a / k_e = 4/3, against the default 16: many small nodes in deep trees
// instead of fewer, larger clusters; both must be exact.
constexpr double kPaperEdgeCost = 3.0;

// Forest and flat clusters against brute force on `views` random views plus adversarial ones,
// the forest built with edge cost k_e.
Checked expect_exact_with(const RawMesh& raw, std::size_t views, std::size_t adversarial, double k_e) {
  const SilhouetteMesh m = make_silhouette_mesh(raw);
  ForestBuildOptions options;
  options.k_e = k_e;
  const FlatForest forest = flatten_forest(m, build_silhouette_forest(m, options));
  const FlatForest flat = flatten_forest(m, build_flat_clusters(m));
  BruteForceSilhouette brute(m);
  std::vector<double> eyes = random_view_eyes(m.centre, m.radius, views, 11);
  const std::vector<double> hard = adversarial_view_eyes(m, forest, adversarial, 5);
  eyes.insert(eyes.end(), hard.begin(), hard.end());
  std::vector<std::uint64_t> a(m.edge_count() + 1), b(m.edge_count() + 1), c(m.edge_count() + 1), d(m.edge_count() + 1);
  Checked r;
  for (std::size_t i = 0; i < eyes.size() / 3; ++i) {
    float e[3];
    eye_to_local(m, &eyes[3 * i], e);
    ExtractionStats st;
    const std::size_t na = extract_silhouette(forest, e, a.data(), &st);
    const std::size_t nb = brute.extract(e, b.data());
    const std::size_t nc = extract_silhouette(flat, e, c.data());
    // The per-edge baseline evaluates face_front() itself, scalar: it checks the SIMD face pass.
    const std::size_t nd = brute.extract_per_edge(e, d.data());
    const auto sb = sorted(b, nb);
    EXPECT_EQ(sorted(d, nd), sb) << "brute force's face pass differs from face_front() on view " << i;
    EXPECT_EQ(sorted(a, na), sb) << "forest differs from brute force on view " << i;
    EXPECT_EQ(sorted(c, nc), sb) << "flat clusters differ from brute force on view " << i;
    r.views++, r.silhouette_edges += nb, r.tested_edges += st.tested_edges;
  }
  return r;
}

// Both cost ratios; returns the paper ratio's counts (first) and the default's.
std::pair<Checked, Checked> expect_exact(const RawMesh& raw, std::size_t views, std::size_t adversarial) {
  const Checked paper = expect_exact_with(raw, views, adversarial, kPaperEdgeCost);
  return {paper, expect_exact_with(raw, views, adversarial, ForestBuildOptions{}.k_e)};
}

TEST(SilhouetteForest, ExactOnSphere) {
  const auto [paper, fast] = expect_exact(make_icosphere(4), 2000, 2000);
  EXPECT_GT(paper.silhouette_edges, 0u);
  // The forest must actually cull: far fewer edges tested than brute force's all; the default
  // ratio tests more edges than the paper's, in fewer nodes.
  EXPECT_LT(paper.tested_edges, paper.views * 7680 / 4);
  EXPECT_LT(fast.tested_edges, fast.views * 7680 / 2);
  EXPECT_GT(fast.tested_edges, paper.tested_edges);
}

TEST(SilhouetteForest, ExactOnCoplanarCube) { expect_exact(silclip_test::gridded_cube(24), 1000, 2000); }

TEST(SilhouetteForest, ExactOnScaledAndTranslatedSphere) {
  for (double scale : {1e-4, 1e4}) {
    RawMesh s = make_icosphere(3);
    for (double& x : s.positions) x *= scale;
    expect_exact(s, 500, 1000);
  }
  RawMesh t = make_icosphere(3);
  for (std::size_t i = 0; i < t.positions.size(); ++i) t.positions[i] += (i % 3 == 0 ? 3464.0 : 0.0);  // 1000 diagonals
  expect_exact(t, 500, 1000);
}

TEST(SilhouetteForest, ExactOnKnot) {
  const auto [paper, fast] = expect_exact(make_builtin_model("builtin:knot"), 300, 600);
  EXPECT_LT(paper.tested_edges, paper.silhouette_edges * 4);
  EXPECT_LT(fast.tested_edges, fast.views * 278784 / 5);
}

TEST(SilhouetteForest, DirectedEdgesFormClosedContours) {
  const SilhouetteMesh m = make_silhouette_mesh(make_icosphere(4));
  const FlatForest forest = flatten_forest(m, build_silhouette_forest(m));
  std::vector<std::uint64_t> out(m.edge_count() + 1);
  const std::vector<double> eyes = random_view_eyes(m.centre, m.radius, 50, 3);
  // Which face holds each directed edge, to check "left face front-facing, right face not".
  std::vector<std::pair<std::uint64_t, std::uint32_t>> holder;
  const RawMesh raw = make_icosphere(4);
  for (std::size_t f = 0; f < raw.face_count(); ++f)
    for (int c = 0; c < 3; ++c)
      holder.push_back({pack_directed_edge(raw.triangles[3 * f + c], raw.triangles[3 * f + (c + 1) % 3]),
                        static_cast<std::uint32_t>(f)});
  std::sort(holder.begin(), holder.end());
  auto face_of = [&](std::uint64_t d) {
    auto it = std::lower_bound(holder.begin(), holder.end(), std::make_pair(d, 0u));
    return it->second;
  };
  for (std::size_t v = 0; v < 50; ++v) {
    float e[3];
    eye_to_local(m, &eyes[3 * v], e);
    const std::size_t n = extract_silhouette(forest, e, out.data());
    ASSERT_GT(n, 0u);
    std::vector<int> degree(m.vertex_count, 0);
    for (std::size_t i = 0; i < n; ++i) {
      ++degree[directed_source(out[i])];
      --degree[directed_target(out[i])];
      const std::uint64_t reverse = pack_directed_edge(directed_target(out[i]), directed_source(out[i]));
      EXPECT_TRUE(face_front(&m.planes[4 * face_of(out[i])], e));
      EXPECT_FALSE(face_front(&m.planes[4 * face_of(reverse)], e));
    }
    // Every vertex has as many outgoing silhouette edges as incoming: the contours close.
    for (int d : degree) ASSERT_EQ(d, 0);
  }
}

TEST(SilhouetteForest, StreamHoldsEveryEdgeOnceAndNestsSubtrees) {
  const SilhouetteMesh m = make_silhouette_mesh(make_icosphere(4));
  const FlatForest f = flatten_forest(m, build_silhouette_forest(m));
  std::vector<int> seen(m.edge_count(), 0);
  std::size_t nodes = 0;
  // Walk every record: skips point forward, within the parent's range.
  std::vector<std::size_t> open_ends = {f.stream.size()};
  for (std::size_t u = 0; u < f.stream.size(); u = f.next_record(u)) {
    while (u >= open_ends.back()) open_ends.pop_back();
    const StreamNode& n = f.node_at(u);
    ASSERT_GT(n.skip, u);
    ASSERT_LE(n.skip, open_ends.back());
    open_ends.push_back(n.skip);
    for (std::uint32_t j = 0; j < n.edge_count; ++j) {
      const std::uint32_t s = f.edge_vertices[2 * (n.first_edge + j)], t = f.edge_vertices[2 * (n.first_edge + j) + 1];
      for (std::size_t e = 0; e < m.edge_count(); ++e)
        if (m.edge_vertices[2 * e] == s && m.edge_vertices[2 * e + 1] == t) ++seen[e];
    }
    ++nodes;
  }
  EXPECT_EQ(nodes, f.nodes);
  for (int s : seen) ASSERT_EQ(s, 1);
}

TEST(SilhouetteForest, BothConeEstimatesAreExact) {
  const SilhouetteMesh m = make_silhouette_mesh(make_icosphere(3));
  ForestBuildOptions o;
  o.estimate = ConeEstimate::MergedCones;
  const FlatForest f = flatten_forest(m, build_silhouette_forest(m, o));
  BruteForceSilhouette brute(m);
  std::vector<std::uint64_t> a(m.edge_count() + 1), b(m.edge_count() + 1);
  const std::vector<double> eyes = random_view_eyes(m.centre, m.radius, 300, 2);
  for (std::size_t i = 0; i < 300; ++i) {
    float e[3];
    eye_to_local(m, &eyes[3 * i], e);
    EXPECT_EQ(sorted(a, extract_silhouette(f, e, a.data())), sorted(b, brute.extract(e, b.data())));
  }
}

TEST(SilhouetteMesh, RefusesOpenMesh) {
  RawMesh m = make_icosphere(1);
  m.triangles.resize(m.triangles.size() - 3);
  EXPECT_THROW(make_silhouette_mesh(m), InputError);
}

TEST(RandomViews, OnTheThreeRadiusSphereAndSeeded) {
  const double c[3] = {1, 2, 3};
  const std::vector<double> a = random_view_eyes(c, 2.0, 100, 9), b = random_view_eyes(c, 2.0, 100, 9);
  EXPECT_EQ(a, b);
  for (std::size_t i = 0; i < 100; ++i) {
    const double d = std::sqrt(std::pow(a[3 * i] - 1, 2) + std::pow(a[3 * i + 1] - 2, 2) + std::pow(a[3 * i + 2] - 3, 2));
    EXPECT_NEAR(d, 6.0, 1e-12);
  }
  EXPECT_NE(a, random_view_eyes(c, 2.0, 100, 10));
}

TEST(RandomViews, AnOrbitIsOneTurnOfEqualStepsAt3R) {
  const double c[3] = {1, -2, 3};
  const std::size_t k = 360;
  const std::vector<double> e = orbit_view_eyes(c, 2.0, k, 5);
  ASSERT_EQ(e.size(), 3 * k);
  double normal[3] = {0, 0, 0};  // of the circle's plane, from the first two eyes
  const double* p0 = &e[0];
  const double* p1 = &e[3];
  const double a[3] = {p0[0] - c[0], p0[1] - c[1], p0[2] - c[2]}, b[3] = {p1[0] - c[0], p1[1] - c[1], p1[2] - c[2]};
  normal[0] = a[1] * b[2] - a[2] * b[1], normal[1] = a[2] * b[0] - a[0] * b[2], normal[2] = a[0] * b[1] - a[1] * b[0];
  for (std::size_t i = 0; i < k; ++i) {
    const double d[3] = {e[3 * i] - c[0], e[3 * i + 1] - c[1], e[3 * i + 2] - c[2]};
    EXPECT_NEAR(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 6.0, 1e-12);
    EXPECT_NEAR(d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2], 0.0, 1e-9) << "eye " << i << " off the circle";
    const double* q = &e[3 * ((i + 1) % k)];
    const double step = std::sqrt((q[0] - e[3 * i]) * (q[0] - e[3 * i]) + (q[1] - e[3 * i + 1]) * (q[1] - e[3 * i + 1]) +
                                  (q[2] - e[3 * i + 2]) * (q[2] - e[3 * i + 2]));
    EXPECT_NEAR(step, 2 * 6.0 * std::sin(M_PI / k), 1e-9);  // the chord of 1 degree, the last back to the first
  }
  EXPECT_NE(e, orbit_view_eyes(c, 2.0, k, 6));
}

TEST(SilhouetteForest, SharedModelsExact) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  SILCLIP_REQUIRE_SHARED(fandisk, "fandisk.obj");
  LoadOptions lo;
  lo.close_holes = true;
  lo.require_closed = true;
  expect_exact(load_mesh(bunny, lo).mesh, 300, 1000);
  expect_exact(load_mesh(fandisk, lo).mesh, 500, 2000);
}

// Spatial chunks (ForestBuildOptions::spatial_chunks): the forest of C chunks against brute
// force on random and adversarial views (its own adversarial views: its cones' boundaries).
void expect_exact_chunked(const RawMesh& raw, std::size_t chunks, std::size_t views, std::size_t adversarial) {
  const SilhouetteMesh m = make_silhouette_mesh(raw);
  ForestBuildOptions options;
  options.spatial_chunks = chunks;
  const FlatForest forest = flatten_forest(m, build_silhouette_forest(m, options));
  BruteForceSilhouette brute(m);
  std::vector<double> eyes = random_view_eyes(m.centre, m.radius, views, 13);
  const std::vector<double> hard = adversarial_view_eyes(m, forest, adversarial, 6);
  eyes.insert(eyes.end(), hard.begin(), hard.end());
  std::vector<std::uint64_t> a(m.edge_count() + 1), b(m.edge_count() + 1);
  std::size_t found = 0;
  for (std::size_t i = 0; i < eyes.size() / 3; ++i) {
    float e[3];
    eye_to_local(m, &eyes[3 * i], e);
    const std::size_t nb = brute.extract(e, b.data());
    ASSERT_EQ(sorted(a, extract_silhouette(forest, e, a.data())), sorted(b, nb))
        << chunks << " chunks: the forest differs from brute force on view " << i;
    found += nb;
  }
  EXPECT_GT(found, 0u);
}

TEST(SpatialChunks, ChunkedForestsAreExact) {
  for (std::size_t chunks : {2, 8, 64}) expect_exact_chunked(make_icosphere(4), chunks, 1000, 1500);
  expect_exact_chunked(silclip_test::gridded_cube(24), 16, 500, 1500);
  expect_exact_chunked(make_builtin_model("builtin:knot?along=600&around=32"), 32, 200, 400);
  expect_exact_chunked(make_builtin_model("builtin:holes3?level=4"), 64, 200, 400);
  // More chunks than edges: one edge each.
  expect_exact_chunked(make_icosphere(0), 1000, 300, 300);
}

TEST(SpatialChunks, SharedModelsExact) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  LoadOptions lo;
  lo.close_holes = true;
  lo.require_closed = true;
  expect_exact_chunked(load_mesh(bunny, lo).mesh, 32, 300, 1000);
}

// 0 and 1 chunk are the forest without the option, node for node.
TEST(SpatialChunks, OneChunkIsTheUnchunkedForest) {
  const SilhouetteMesh m = make_silhouette_mesh(make_builtin_model("builtin:knot?along=256&around=16"));
  const SilhouetteForest plain = build_silhouette_forest(m);
  for (std::size_t chunks : {0, 1}) {
    ForestBuildOptions o;
    o.spatial_chunks = chunks;
    const SilhouetteForest f = build_silhouette_forest(m, o);
    EXPECT_EQ(f.node_edges, plain.node_edges);
    EXPECT_EQ(f.node_children, plain.node_children);
    EXPECT_EQ(f.node_axis, plain.node_axis);
    EXPECT_EQ(f.roots, plain.roots);
    EXPECT_TRUE(f.chunk_roots.empty());
  }
}

// The chunks partition the edges into C runs whose sizes differ by at most one, each root's
// subtree lies in one chunk (its roots grouped by chunk_roots), and a chunk is a compact region:
// its edges' midpoints lie far closer to their mean than the model's do.
TEST(SpatialChunks, ChunksAreCompactRunsOfEqualSize) {
  const SilhouetteMesh m = make_silhouette_mesh(make_icosphere(5));
  constexpr std::size_t kChunks = 48;
  ForestBuildOptions o;
  o.spatial_chunks = kChunks;
  const SilhouetteForest f = build_silhouette_forest(m, o);
  ASSERT_EQ(f.chunk_roots.size(), kChunks + 1);
  EXPECT_EQ(f.chunk_roots.front(), 0u);
  EXPECT_EQ(f.chunk_roots.back(), f.roots.size());
  std::vector<int> seen(m.edge_count(), 0);
  std::vector<std::size_t> sizes;
  double spread = 0;
  for (std::size_t c = 0; c < kChunks; ++c) {
    ASSERT_LE(f.chunk_roots[c], f.chunk_roots[c + 1]);
    std::vector<std::uint32_t> edges, stack(f.roots.begin() + f.chunk_roots[c], f.roots.begin() + f.chunk_roots[c + 1]);
    while (!stack.empty()) {
      const std::uint32_t n = stack.back();
      stack.pop_back();
      edges.insert(edges.end(), f.node_edges[n].begin(), f.node_edges[n].end());
      stack.insert(stack.end(), f.node_children[n].begin(), f.node_children[n].end());
    }
    sizes.push_back(edges.size());
    double mean[3] = {0, 0, 0}, far = 0;
    auto mid = [&](std::uint32_t e, int k) {
      return 0.5 * (m.centroids[3 * std::size_t{m.edge_faces[2 * e]} + k] + m.centroids[3 * std::size_t{m.edge_faces[2 * e + 1]} + k]);
    };
    for (std::uint32_t e : edges) {
      ++seen[e];
      for (int k = 0; k < 3; ++k) mean[k] += mid(e, k) / static_cast<double>(edges.size());
    }
    for (std::uint32_t e : edges) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) d2 += (mid(e, k) - mean[k]) * (mid(e, k) - mean[k]);
      far = std::max(far, std::sqrt(d2));
    }
    spread = std::max(spread, far);
  }
  for (int s : seen) ASSERT_EQ(s, 1);
  const auto [lo, hi] = std::minmax_element(sizes.begin(), sizes.end());
  EXPECT_LE(*hi - *lo, 1u);
  // 48 chunks of a sphere's surface: pieces of about 1/48 of the area, a cap of that area has
  // radius 0.29 R; the boxes are not round, so allow twice that.
  EXPECT_LT(spread, 0.6 * m.radius);
}

}  // namespace

// The application cancels the forest of a model it no longer shows (core/cancellation.h): the
// greedy build and the cone computation both stop on the flag, and a flag never set changes
// nothing.
TEST(SilhouetteForest, ACancelledBuildThrowsAndAnUnsetFlagChangesNothing) {
  const SilhouetteMesh m = make_silhouette_mesh(make_icosphere(4));
  CancelFlag set{true}, never{false};
  ForestBuildOptions o;
  o.cancel = &set;
  EXPECT_THROW(build_silhouette_forest(m, o), Cancelled);
  const SilhouetteForest forest = build_silhouette_forest(m);
  EXPECT_THROW(flatten_forest(m, forest, 1, &set), Cancelled);
  EXPECT_THROW(flatten_forest(m, forest, 4, &set), Cancelled);
  o.cancel = &never;
  const SilhouetteForest same = build_silhouette_forest(m, o);
  EXPECT_EQ(same.node_edges, forest.node_edges);
  EXPECT_EQ(same.node_children, forest.node_children);
  EXPECT_EQ(same.roots, forest.roots);
  const FlatForest a = flatten_forest(m, forest), b = flatten_forest(m, forest, 0, &never);
  ASSERT_EQ(a.stream.size(), b.stream.size());
  EXPECT_EQ(0, std::memcmp(a.stream.data(), b.stream.data(), a.stream.size() * sizeof(StreamUnit)));
}
