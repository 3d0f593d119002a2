// Tests of lib/silhouette/frustum_culling: the view frustum's planes, the per-node spheres, and
// the culled traversal returning exactly brute force's silhouette edges that meet the frustum
// (the same segment test on the same doubles) on close-ups, wide views, views looking away and
// the hard cases (an eye on a face plane, planes through vertices, tiny fields of view, a model
// far from the origin and a tiny one).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "core/input_error.h"
#include "mesh/builtin_models.h"
#include "mesh/load_mesh.h"
#include "silhouette/brute_force.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/frustum_culling.h"
#include "test_support.h"

using namespace silclip;

namespace {

// A model with its forest, the forest's bounds and brute force; chunks > 1: the forest of that
// many spatial chunks (ForestBuildOptions::spatial_chunks), with the chunk records in the bounds
// unless records is false.
struct Culled {
  RawMesh raw;
  SilhouetteMesh sm;
  FlatForest forest;
  FrustumBounds bounds;
  std::unique_ptr<BruteForceSilhouette> brute;
  std::vector<std::uint64_t> a, b;

  std::vector<std::uint32_t> chunk_roots;

  explicit Culled(RawMesh m, std::size_t chunks = 0, bool records = true) : raw(std::move(m)), sm(make_silhouette_mesh(raw)) {
    ForestBuildOptions o;
    o.spatial_chunks = chunks;
    const SilhouetteForest built = build_silhouette_forest(sm, o);
    chunk_roots = built.chunk_roots;
    forest = flatten_forest(sm, built);
    bounds = build_frustum_bounds(forest, raw, sm.centre, 0, records ? chunk_roots : std::vector<std::uint32_t>{});
    brute = std::make_unique<BruteForceSilhouette>(sm);
    a.resize(sm.edge_count() + 1);
    b.resize(sm.edge_count() + 1);
  }

  // The culled set, sorted.
  std::vector<std::uint64_t> culled(const ViewFrustum& f, const double eye[3], ExtractionStats* st = nullptr,
                                    FrustumCullStats* cs = nullptr) {
    float e[3];
    eye_to_local(sm, eye, e);
    const std::size_t n = extract_silhouette_in_frustum(forest, bounds, f, raw, sm.centre, e, a.data(), st, cs);
    std::vector<std::uint64_t> s(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n));
    std::sort(s.begin(), s.end());
    return s;
  }
  // Brute force's set filtered by the segment test, sorted; *whole: how many before the filter.
  std::vector<std::uint64_t> reference(const ViewFrustum& f, const double eye[3], std::size_t* whole = nullptr) {
    float e[3];
    eye_to_local(sm, eye, e);
    const std::size_t n = brute->extract(e, b.data());
    if (whole) *whole = n;
    std::vector<std::uint64_t> s;
    for (std::size_t i = 0; i < n; ++i) {
      double p[3], q[3];
      local_point(raw, sm.centre, directed_source(b[i]), p);
      local_point(raw, sm.centre, directed_target(b[i]), q);
      if (segment_in_frustum(f, p, q)) s.push_back(b[i]);
    }
    std::sort(s.begin(), s.end());
    return s;
  }
  // The whole silhouette by the unculled forest, sorted.
  std::vector<std::uint64_t> whole(const double eye[3]) {
    float e[3];
    eye_to_local(sm, eye, e);
    const std::size_t n = extract_silhouette(forest, e, a.data());
    std::vector<std::uint64_t> s(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n));
    std::sort(s.begin(), s.end());
    return s;
  }
};

void random_unit(std::mt19937_64& rng, double out[3]) {
  std::normal_distribution<double> g;
  double l = 0;
  do {
    for (int k = 0; k < 3; ++k) out[k] = g(rng);
    l = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
  } while (!(l > 1e-6));
  for (int k = 0; k < 3; ++k) out[k] /= l;
}

// A random up that is not along the view direction f (unit).
void random_up(std::mt19937_64& rng, const double f[3], double up[3]) {
  do random_unit(rng, up);
  while (std::fabs(f[0] * up[0] + f[1] * up[1] + f[2] * up[2]) > 0.99);
}

struct CloseUpTally {
  std::size_t views = 0, mismatches = 0, found = 0, whole = 0, tested_edges = 0, culled_nodes = 0, culled_chunks = 0;
};

// `views` close-ups: the eye at 1.5–4 R from the centre in a random direction, looking at a
// random vertex, vertical field of view 5–30°, aspect 0.5–2.5, random up.
CloseUpTally close_ups(Culled& c, std::size_t views, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> dist(1.5, 4.0), fov(5.0, 30.0), aspect(0.5, 2.5);
  std::uniform_int_distribution<std::size_t> vertex(0, c.raw.vertex_count() - 1);
  CloseUpTally t;
  for (std::size_t i = 0; i < views; ++i) {
    double u[3], eye[3], target[3], f[3], up[3];
    random_unit(rng, u);
    const double d = dist(rng) * c.sm.radius;
    const std::size_t v = vertex(rng);
    for (int k = 0; k < 3; ++k) {
      eye[k] = c.sm.centre[k] + d * u[k];
      target[k] = c.raw.positions[3 * v + k];
      f[k] = target[k] - eye[k];
    }
    const double fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (double& x : f) x /= fl;
    random_up(rng, f, up);
    const ViewFrustum fr = make_view_frustum(c.sm.centre, eye, target, up, fov(rng), aspect(rng));
    ExtractionStats st;
    FrustumCullStats cs;
    std::size_t whole = 0;
    const auto got = c.culled(fr, eye, &st, &cs);
    const auto ref = c.reference(fr, eye, &whole);
    if (got != ref) {
      ++t.mismatches;
      ADD_FAILURE() << "view " << i << ": culled " << got.size() << " edges, brute force in the frustum " << ref.size();
    }
    t.views++, t.found += got.size(), t.whole += whole, t.tested_edges += st.tested_edges, t.culled_nodes += cs.culled_nodes;
    t.culled_chunks += cs.culled_chunks;
  }
  return t;
}

// Every close-up is exact, and culling does something: fewer silhouette edges in the frustum
// than in the whole silhouette, subtrees culled.
void expect_exact_close_ups(Culled& c, std::size_t views, std::uint64_t seed) {
  const CloseUpTally t = close_ups(c, views, seed);
  EXPECT_EQ(t.mismatches, 0u);
  EXPECT_GT(t.found, 0u) << "some close-up must see silhouette edges";
  EXPECT_LT(t.found, t.whole) << "a close-up sees part of the silhouette";
  EXPECT_GT(t.culled_nodes, 0u) << "close-ups must cull subtrees";
}

TEST(ViewFrustum, PlanesBoundTheFieldOfView) {
  const double centre[3] = {1, 2, 3}, eye[3] = {1, 2, 13}, target[3] = {1, 2, 3}, up[3] = {0, 1, 0};
  const ViewFrustum f = make_view_frustum(centre, eye, target, up, 20.0, 2.0);
  for (const auto& pl : f.plane)
    EXPECT_NEAR(pl[0] * pl[0] + pl[1] * pl[1] + pl[2] * pl[2], 1.0, 1e-12) << "unit normals";
  auto inside = [&](double x, double y, double z) {  // local frame: relative to centre
    for (const auto& pl : f.plane)
      if (pl[0] * x + pl[1] * y + pl[2] * z + pl[3] < 0) return false;
    return true;
  };
  const double ty = std::tan(10.0 * M_PI / 180.0) * 10.0, tx = 2.0 * ty;  // half extents at the target, 10 away
  EXPECT_TRUE(inside(0, 0, 0));
  EXPECT_TRUE(inside(0.99 * tx, 0.99 * ty, 0));
  EXPECT_FALSE(inside(1.01 * tx, 0, 0));
  EXPECT_FALSE(inside(-1.01 * tx, 0, 0));
  EXPECT_FALSE(inside(0, 1.01 * ty, 0));
  EXPECT_FALSE(inside(0, -1.01 * ty, 0));
  EXPECT_TRUE(inside(0, 0, 9.999)) << "just in front of the eye";
  EXPECT_FALSE(inside(0, 0, 10.001)) << "behind the eye";
  EXPECT_TRUE(inside(0, 0, -1e6)) << "no far plane";
}

TEST(ViewFrustum, SegmentTestFindsCrossingsAndRejectsMisses) {
  const double centre[3] = {0, 0, 0}, eye[3] = {0, 0, 10}, target[3] = {0, 0, 0}, up[3] = {0, 1, 0};
  const ViewFrustum f = make_view_frustum(centre, eye, target, up, 20.0, 1.0);
  const double l[3] = {-5, 0, 0}, r[3] = {5, 0, 0}, in[3] = {0.1, 0, 0};
  EXPECT_TRUE(segment_in_frustum(f, l, r)) << "both endpoints outside, on opposite sides: it crosses";
  EXPECT_TRUE(segment_in_frustum(f, in, r));
  EXPECT_TRUE(segment_in_frustum(f, in, in));
  const double a[3] = {-5, 0, 0}, b[3] = {-5, 3, 0};
  EXPECT_FALSE(segment_in_frustum(f, a, b)) << "both outside the left plane";
  // Outside the left plane at one end and the top plane at the other, passing beside the
  // frustum's corner: no single plane rejects it, the clipped interval is empty.
  const double c[3] = {-3.0, 1.5, 0}, d[3] = {-1.5, 3.0, 0};
  EXPECT_FALSE(segment_in_frustum(f, c, d));
  const double back1[3] = {0, 0, 11}, back2[3] = {0.1, 0, 12};
  EXPECT_FALSE(segment_in_frustum(f, back1, back2)) << "behind the eye";
}

TEST(ViewFrustum, BadCamerasAreRefused) {
  const double c[3] = {0, 0, 0}, eye[3] = {0, 0, 5}, up[3] = {0, 1, 0}, along[3] = {0, 0, 2};
  EXPECT_THROW(make_view_frustum(c, eye, eye, up, 30, 1), InputError);
  EXPECT_THROW(make_view_frustum(c, eye, c, along, 30, 1), InputError);
  EXPECT_THROW(make_view_frustum(c, eye, c, up, 0, 1), InputError);
  EXPECT_THROW(make_view_frustum(c, eye, c, up, 180, 1), InputError);
  EXPECT_THROW(make_view_frustum(c, eye, c, up, std::nan(""), 1), InputError);
  EXPECT_THROW(make_view_frustum(c, eye, c, up, 30, 0), InputError);
  EXPECT_THROW(make_view_frustum(c, eye, c, up, 30, -1), InputError);
  EXPECT_THROW(make_view_frustum(c, eye, c, up, 30, INFINITY), InputError);
  const double bad[3] = {0, NAN, 5};
  EXPECT_THROW(make_view_frustum(c, bad, c, up, 30, 1), InputError);
}

TEST(FrustumBounds, EveryEndpointLiesInItsSpheresAndTheRecordsAreCopied) {
  Culled c(make_icosphere(4));
  const FlatForest& f = c.forest;
  ASSERT_EQ(c.bounds.nodes.size(), f.nodes);
  // Walk the stream: node ordinal i at unit u; its subtree's records end at its skip.
  std::vector<std::size_t> unit;
  for (std::size_t u = 0; u < f.stream.size(); u = f.next_record(u)) unit.push_back(u);
  ASSERT_EQ(unit.size(), f.nodes);
  std::size_t roots = 0;
  for (std::size_t i = 0; i < f.nodes; i += c.bounds.nodes[i].subtree_nodes) ++roots;
  EXPECT_EQ(roots, f.roots) << "the roots' subtrees cover the stream";
  for (std::size_t i = 0; i < f.nodes; ++i) {
    const std::size_t end = i + c.bounds.nodes[i].subtree_nodes;
    ASSERT_LE(end, f.nodes);
    EXPECT_EQ(end < f.nodes ? unit[end] : f.stream.size(), f.node_at(unit[i]).skip) << "node " << i;
    const float* s = c.bounds.nodes[i].sphere;
    double far = 0;
    for (std::size_t j = i; j < end; ++j) {
      const StreamNode& n = f.node_at(unit[j]);
      for (std::uint32_t l = n.first_edge; l < n.first_edge + n.edge_count; ++l)
        for (int e = 0; e < 2; ++e) {
          double p[3];
          local_point(c.raw, c.sm.centre, f.edge_vertices[2 * l + e], p);
          const double d = std::sqrt((p[0] - s[0]) * (p[0] - s[0]) + (p[1] - s[1]) * (p[1] - s[1]) + (p[2] - s[2]) * (p[2] - s[2]));
          far = std::max(far, d);
          EXPECT_LE(d, s[3]) << "node " << i;
        }
    }
    EXPECT_LE(s[3], far * 1.001 + 1e-12) << "the sphere is tight: node " << i;
    // The record's copy: its place, lanes and cones.
    const StreamNode& n = f.node_at(unit[i]);
    const FrustumNodeBounds& b = c.bounds.nodes[i];
    EXPECT_EQ(b.unit, unit[i]);
    EXPECT_EQ(b.first_edge, n.first_edge);
    EXPECT_EQ(b.edge_count, n.edge_count);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(b.front_apex[k], n.front_apex[k]);
      EXPECT_EQ(b.back_apex[k], n.back_apex[k]);
      EXPECT_EQ(b.scaled_axis[k], n.scaled_axis[k]);
    }
    // Its own edges' sphere, and each group's.
    auto within = [&](const float* sp, std::uint32_t lane) {
      for (int e = 0; e < 2; ++e) {
        double p[3];
        local_point(c.raw, c.sm.centre, f.edge_vertices[2 * lane + e], p);
        const double d = std::sqrt((p[0] - sp[0]) * (p[0] - sp[0]) + (p[1] - sp[1]) * (p[1] - sp[1]) + (p[2] - sp[2]) * (p[2] - sp[2]));
        EXPECT_LE(d, sp[3]) << "node " << i << ", lane " << lane;
      }
    };
    for (std::uint32_t l = n.first_edge; l < n.first_edge + n.edge_count; ++l) {
      within(c.bounds.nodes[i].own_sphere, l);
      within(&c.bounds.group_spheres[l / 4 * 4], l);
    }
    EXPECT_LE(std::sqrt(double{s[0]} * s[0] + double{s[1]} * s[1] + double{s[2]} * s[2]) + s[3], c.bounds.extent * (1 + 1e-12));
  }
}

TEST(FrustumCulling, CloseUpsOfTheSphereAreExact) {
  Culled c(make_icosphere(5));
  expect_exact_close_ups(c, 1500, 1);
}

TEST(FrustumCulling, CloseUpsOfTheKnotAreExact) {
  Culled c(make_builtin_model("builtin:knot"));
  expect_exact_close_ups(c, 1000, 2);
}

TEST(FrustumCulling, CloseUpsOfHoles3AreExact) {
  Culled c(make_builtin_model("builtin:holes3?level=4"));  // 47,104 faces: the full size adds time, not cases
  expect_exact_close_ups(c, 1000, 3);
}

TEST(FrustumCulling, CloseUpsOfTheClosedBunnyAreExact) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  LoadOptions lo;
  lo.close_holes = true;
  lo.require_closed = true;
  Culled c(load_mesh(bunny, lo).mesh);
  expect_exact_close_ups(c, 1000, 4);
}

// The whole bounding sphere in view (eye at 3R, 60° vertical, aspect >= 1: the sphere subtends
// 2·asin(1/3) = 39°): the culled set is the whole silhouette; looking away gives nothing.
// Also with spatial chunks, with and without chunk records (looking away, the chunk records are
// what is culled).
TEST(FrustumCulling, WideViewsGiveTheWholeSilhouetteAndLookingAwayNothing) {
  for (const auto& [chunks, records] : {std::pair<std::size_t, bool>{0, true}, {16, true}, {16, false}}) {
    SCOPED_TRACE(testing::Message() << chunks << " chunks, records " << records);
    Culled c(make_icosphere(5), chunks, records);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> aspect(1.0, 2.0);
    for (int i = 0; i < 200; ++i) {
      double u[3], eye[3], away[3], up[3], f[3];
      random_unit(rng, u);
      for (int k = 0; k < 3; ++k) {
        eye[k] = c.sm.centre[k] + 3 * c.sm.radius * u[k];
        away[k] = eye[k] + u[k];
        f[k] = -u[k];
      }
      random_up(rng, f, up);
      const ViewFrustum wide = make_view_frustum(c.sm.centre, eye, c.sm.centre, up, 60.0, aspect(rng));
      ExtractionStats st;
      const auto got = c.culled(wide, eye, &st);
      ASSERT_EQ(got, c.whole(eye)) << "view " << i;
      ASSERT_EQ(got, c.reference(wide, eye)) << "view " << i;
      // Looking away: every root's sphere is behind the near plane, so nothing is tested.
      const ViewFrustum back = make_view_frustum(c.sm.centre, eye, away, up, 60.0, aspect(rng));
      FrustumCullStats cs;
      const auto none = c.culled(back, eye, &st, &cs);
      EXPECT_TRUE(none.empty()) << "view " << i;
      EXPECT_EQ(st.tested_edges, 0u);
      EXPECT_EQ(cs.culled_nodes, c.forest.nodes);
      if (c.bounds.chunks.empty()) {
        EXPECT_EQ(cs.culled_subtrees, c.forest.roots);
      } else {
        EXPECT_EQ(cs.culled_chunks, c.bounds.chunks.size());
        EXPECT_EQ(cs.culled_subtrees, 0u);
      }
    }
  }
}

// The eye exactly on the planes of a cube's faces (the face test at exactly 0), looking at
// vertices of those faces; frustum planes moved to pass through vertices; tiny fields of view
// aimed at a vertex.
TEST(FrustumCulling, HardCasesAreExact) {
  for (std::size_t chunks : {0, 8}) {
    SCOPED_TRACE(testing::Message() << chunks << " spatial chunks");
    Culled c(silclip_test::gridded_cube(16), chunks);  // [0, 1]³, centre 0.5: exact in the local frame
    std::mt19937_64 rng(12);
    std::uniform_int_distribution<std::size_t> vertex(0, c.raw.vertex_count() - 1);
    std::uniform_real_distribution<double> fov(0.001, 40.0), fine(1e-4, 1e-2), aspect(0.5, 2.0);
    std::size_t views = 0, found = 0;
    auto check = [&](const ViewFrustum& f, const double eye[3], const char* what) {
      const auto got = c.culled(f, eye);
      EXPECT_EQ(got, c.reference(f, eye)) << what << ", view " << views;
      ++views, found += got.size();
    };
    for (int i = 0; i < 400; ++i) {
      // An eye on the plane z = 1 (the top face's), outside the cube, looking at a top vertex.
      const double eye[3] = {-0.5 - (i % 7) * 0.25, 0.125 * (i % 9), 1.0};
      std::size_t v = vertex(rng);
      while (c.raw.positions[3 * v + 2] != 1.0) v = vertex(rng);
      const double* t = &c.raw.positions[3 * v];
      const double up[3] = {0, 0, 1};
      check(make_view_frustum(c.sm.centre, eye, t, up, fov(rng), aspect(rng)), eye, "eye on a face plane");
      check(make_view_frustum(c.sm.centre, eye, t, up, fine(rng), aspect(rng)), eye, "eye on a face plane, tiny fov");
      // Each side plane moved to pass through a vertex: its value there rounds to about 0.
      ViewFrustum f = make_view_frustum(c.sm.centre, eye, t, up, fov(rng), aspect(rng));
      for (int k = 0; k < 4; ++k) {
        double p[3];
        local_point(c.raw, c.sm.centre, static_cast<std::uint32_t>(vertex(rng)), p);
        f.plane[k][3] = -(f.plane[k][0] * p[0] + f.plane[k][1] * p[1] + f.plane[k][2] * p[2]);
      }
      check(f, eye, "planes through vertices");
    }
    EXPECT_GT(found, 0u);
  }
}

// Pinholes (fields of view down to 1e-5°) aimed at vertices of a fine sphere: the frustum's
// planes pass within rounding of the vertex and its edges.
TEST(FrustumCulling, PinholesAimedAtVerticesAreExact) {
  for (std::size_t chunks : {0, 64}) {
    SCOPED_TRACE(testing::Message() << chunks << " spatial chunks");
    Culled c(make_icosphere(6), chunks);
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<std::size_t> vertex(0, c.raw.vertex_count() - 1);
    std::uniform_real_distribution<double> fov(1e-5, 0.05);
    std::size_t found = 0;
    for (int i = 0; i < 1000; ++i) {
      double u[3], eye[3], up[3], f[3];
      random_unit(rng, u);
      const std::size_t v = vertex(rng);
      const double* t = &c.raw.positions[3 * v];
      for (int k = 0; k < 3; ++k) eye[k] = c.sm.centre[k] + 2 * c.sm.radius * u[k], f[k] = t[k] - eye[k];
      random_up(rng, f, up);
      const ViewFrustum fr = make_view_frustum(c.sm.centre, eye, t, up, fov(rng), 1.0);
      const auto got = c.culled(fr, eye);
      ASSERT_EQ(got, c.reference(fr, eye)) << "view " << i;
      found += got.size();
    }
    EXPECT_GT(found, 0u) << "some pinhole must see a silhouette edge (near the vertex or behind it on the ray)";
  }
}

TEST(FrustumCulling, FarFromTheOriginAndTinyModelsAreExact) {
  RawMesh far = make_icosphere(4), tiny = make_icosphere(4);
  for (std::size_t i = 0; i < far.positions.size(); ++i) far.positions[i] += (i % 3 == 1 ? 1e6 : 0.5e6);
  for (double& x : tiny.positions) x *= 1e-6;
  for (RawMesh* m : {&far, &tiny})
    for (std::size_t chunks : {0, 16}) {
      Culled c(*m, chunks);
      expect_exact_close_ups(c, 1000, 7);
    }
  // An eye 1e17 radii away (planes' offsets beyond what the float sphere test takes): nothing
  // is culled by a sphere, every edge found is segment-tested, and the set is still exact.
  for (std::size_t chunks : {0, 16}) {
    Culled c(make_icosphere(4), chunks);
    std::mt19937_64 rng(8);
    std::size_t found = 0;
    for (int i = 0; i < 50; ++i) {
      double u[3], eye[3], up[3];
      random_unit(rng, u);
      for (int k = 0; k < 3; ++k) eye[k] = c.sm.centre[k] + 1e17 * c.sm.radius * u[k];
      random_up(rng, u, up);
      const ViewFrustum f = make_view_frustum(c.sm.centre, eye, c.sm.centre, up, 3e-15, 1.0);
      FrustumCullStats cs;
      const auto got = c.culled(f, eye, nullptr, &cs);
      ASSERT_EQ(got, c.reference(f, eye)) << "view " << i;
      EXPECT_EQ(cs.culled_nodes, 0u);
      found += got.size();
    }
    EXPECT_GT(found, 0u);
  }
}

// Spatial chunks: each chunk record's sphere holds every endpoint of its nodes' edges, the
// records cover the ordinals once in stream order, and chunk offsets that do not fit the
// forest's roots are refused.
TEST(FrustumChunks, RecordsHoldTheirNodesAndCoverTheForest) {
  Culled c(make_builtin_model("builtin:knot?along=600&around=32"), 32);
  ASSERT_EQ(c.bounds.chunks.size(), 32u);
  std::size_t next = 0;
  for (const FrustumChunkBounds& ch : c.bounds.chunks) {
    ASSERT_EQ(ch.first_node, next);
    ASSERT_GT(ch.nodes, 0u);
    next += ch.nodes;
    const double cc[3] = {ch.sphere[0], ch.sphere[1], ch.sphere[2]};
    for (std::size_t i = ch.first_node; i < next; ++i) {
      const FrustumNodeBounds& b = c.bounds.nodes[i];
      for (std::uint32_t l = b.first_edge; l < b.first_edge + b.edge_count; ++l)
        for (int s = 0; s < 2; ++s) {
          double p[3];
          local_point(c.raw, c.sm.centre, c.forest.edge_vertices[2 * l + s], p);
          const double d = std::sqrt((p[0] - cc[0]) * (p[0] - cc[0]) + (p[1] - cc[1]) * (p[1] - cc[1]) +
                                     (p[2] - cc[2]) * (p[2] - cc[2]));
          ASSERT_LE(d, ch.sphere[3]) << "chunk at ordinal " << ch.first_node;
        }
    }
    // A chunk is one region of the knot, far smaller than the whole.
    EXPECT_LT(ch.sphere[3], 0.6 * c.sm.radius);
  }
  EXPECT_EQ(next, c.forest.nodes);
  std::vector<std::uint32_t> bad = c.chunk_roots;
  bad.back() += 1;
  EXPECT_THROW(build_frustum_bounds(c.forest, c.raw, c.sm.centre, 0, bad), std::invalid_argument);
  bad = c.chunk_roots;
  std::swap(bad[1], bad[2]);
  EXPECT_THROW(build_frustum_bounds(c.forest, c.raw, c.sm.centre, 0, bad), std::invalid_argument);
  EXPECT_THROW(build_frustum_bounds(c.forest, c.raw, c.sm.centre, 0, {0}), std::invalid_argument);
}

// The chunked forests' close-ups: exact with and without chunk records, and whole chunks culled.
TEST(FrustumChunks, CloseUpsOfChunkedForestsAreExact) {
  for (std::size_t chunks : {8, 64}) {
    SCOPED_TRACE(testing::Message() << chunks << " spatial chunks");
    Culled c(make_icosphere(5), chunks);
    expect_exact_close_ups(c, 800, 21);
    EXPECT_GT(close_ups(c, 200, 22).culled_chunks, 0u) << "close-ups must cull whole chunks";
    Culled bare(make_icosphere(5), chunks, false);
    expect_exact_close_ups(bare, 800, 21);
  }
  Culled knot(make_builtin_model("builtin:knot?along=600&around=32"), 32);
  expect_exact_close_ups(knot, 800, 23);
  Culled holes(make_builtin_model("builtin:holes3?level=3"), 16);
  expect_exact_close_ups(holes, 800, 24);
}

TEST(FrustumChunks, CloseUpsOfTheChunkedClosedBunnyAreExact) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  LoadOptions lo;
  lo.close_holes = true;
  lo.require_closed = true;
  Culled c(load_mesh(bunny, lo).mesh, 32);
  expect_exact_close_ups(c, 1000, 4);
}

}  // namespace

// `silhouette --spatial-chunks C` as a user meets it: close-ups of the chunked forest checked
// against brute force, the forest without chunks timed beside it, and the plain statistics on
// the chunked forest; options that do not fit are refused with one line.
TEST(FrustumChunks, TheCommandMeasuresChunkedForests) {
  using silclip_test::run_silclip;
  const auto r = run_silclip("silhouette 'builtin:sphere?level=4' --close-up 0.2 --views 200 --spatial-chunks 8 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["forest"]["spatial_chunks"], 8);
  const auto& c = j["close_up"];
  EXPECT_EQ(c["mismatched_views"], 0);
  EXPECT_EQ(c["chunk_records"], 8);
  EXPECT_GT(c["culled_chunks_avg"].get<double>(), 0);
  EXPECT_GT(c["unchunked_whole_ns_per_view"].get<double>(), 0);
  EXPECT_GT(c["unchunked_nodes"].get<double>(), 0);
  const auto bare = run_silclip("silhouette 'builtin:sphere?level=4' --close-up 0.2 --views 100 --spatial-chunks 8 --no-chunk-records --json");
  ASSERT_EQ(bare.exit_code, 0) << bare.err;
  EXPECT_FALSE(nlohmann::json::parse(bare.out)["close_up"].contains("chunk_records"));
  const auto stats = run_silclip("silhouette 'builtin:sphere?level=4' --views 200 --adversarial 200 --spatial-chunks 16 --json");
  ASSERT_EQ(stats.exit_code, 0) << stats.err;
  const auto s = nlohmann::json::parse(stats.out);
  EXPECT_EQ(s["forest"]["spatial_chunks"], 16);
  EXPECT_EQ(s["mismatched_views"], 0);
  EXPECT_EQ(s["adversarial_mismatched"], 0);
  for (const char* bad : {"--spatial-chunks -1", "--spatial-chunks two", "--no-chunk-records",
                          "--eye 0,0,5 -o x.obj --spatial-chunks 4"}) {
    const auto b = run_silclip(std::string("silhouette builtin:sphere ") + bad);
    EXPECT_EQ(b.exit_code, 2) << bad;
    EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << bad << ": " << b.err;
  }
}
