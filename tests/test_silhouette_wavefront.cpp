// Tests of the forest's wavefront walk (flat_forest.h, silhouette_extraction.cpp): its
// breadth-first copy of the nodes mirrors the stream node for node, and the walk gives the
// stream walk's output edge for edge and in its order, with the same counts, which is brute
// force's set, on random and adversarial views, at both cost ratios and with spatial chunks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "mesh/builtin_models.h"
#include "mesh/load_mesh.h"
#include "silhouette/adversarial_views.h"
#include "silhouette/brute_force.h"
#include "silhouette/flat_clusters.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/random_views.h"
#include "test_support.h"

using namespace silclip;

namespace {

std::vector<std::uint64_t> sorted(const std::vector<std::uint64_t>& v, std::size_t n) {
  std::vector<std::uint64_t> s(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
  std::sort(s.begin(), s.end());
  return s;
}

// Both walks on `views` random and `adversarial` adversarial views: the same edges in the same
// order, the same counts, brute force's set. Returns the views' silhouette edges in all.
std::size_t expect_walks_agree(const SilhouetteMesh& m, const FlatForest& forest, std::size_t views,
                               std::size_t adversarial) {
  BruteForceSilhouette brute(m);
  std::vector<double> eyes = random_view_eyes(m.centre, m.radius, views, 17);
  const std::vector<double> hard = adversarial_view_eyes(m, forest, adversarial, 23);
  eyes.insert(eyes.end(), hard.begin(), hard.end());
  std::vector<std::uint64_t> a(m.edge_count() + 1), b(m.edge_count() + 1), c(m.edge_count() + 1);
  std::size_t found = 0;
  for (std::size_t i = 0; i < eyes.size() / 3; ++i) {
    float e[3];
    eye_to_local(m, &eyes[3 * i], e);
    ExtractionStats sd, sw;
    const std::size_t nd = extract_silhouette_depth_first(forest, e, a.data(), &sd);
    const std::size_t nw = extract_silhouette_wavefront(forest, e, b.data(), &sw);
    const std::size_t nb = brute.extract(e, c.data());
    const bool same = nw == nd && std::equal(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(nd), b.begin());
    EXPECT_TRUE(same) << "the wavefront's edges differ from the stream walk's (or their order) on view " << i;
    EXPECT_EQ(sw.tested_nodes, sd.tested_nodes) << "view " << i;
    EXPECT_EQ(sw.tested_edges, sd.tested_edges) << "view " << i;
    EXPECT_EQ(sw.silhouette_edges, nw);
    const bool exact = sorted(b, nw) == sorted(c, nb);
    EXPECT_TRUE(exact) << "the wavefront differs from brute force on view " << i;
    if (!same || !exact || sw.tested_nodes != sd.tested_nodes) return 0;  // one report, not one per view
    found += nb;
  }
  return found;
}

std::size_t expect_walks_agree(const RawMesh& raw, double k_e, std::size_t chunks, std::size_t views,
                               std::size_t adversarial) {
  const SilhouetteMesh m = make_silhouette_mesh(raw);
  ForestBuildOptions o;
  o.k_e = k_e;
  o.spatial_chunks = chunks;
  const FlatForest forest = flatten_forest(m, build_silhouette_forest(m, o));
  EXPECT_EQ(forest.wavefront.size(), forest.nodes);
  return expect_walks_agree(m, forest, views, adversarial);
}

}  // namespace

TEST(SilhouetteWavefront, MirrorsTheStreamNodeForNode) {
  const SilhouetteMesh m = make_silhouette_mesh(make_builtin_model("builtin:knot?along=300&around=24"));
  ForestBuildOptions o;
  o.k_e = 3.0;  // the paper's ratio: deep trees with many levels
  const FlatForest f = flatten_forest(m, build_silhouette_forest(m, o));
  ASSERT_EQ(f.wavefront.size(), f.nodes);
  ASSERT_GT(f.roots, 0u);
  // The stream's records and, for each, its children (i + 1, then each child's skip).
  std::vector<std::size_t> units;
  for (std::size_t u = 0; u < f.stream.size(); u = f.next_record(u)) units.push_back(u);
  ASSERT_EQ(units.size(), f.nodes);
  auto children_in_stream = [&](std::size_t u) {
    std::vector<std::size_t> c;
    for (std::size_t x = f.next_record(u); x < f.node_at(u).skip; x = f.node_at(x).skip) c.push_back(x);
    return c;
  };
  // The roots come first, in stream order.
  std::vector<std::size_t> roots;
  for (std::size_t u = 0; u < f.stream.size(); u = f.node_at(u).skip) roots.push_back(u);
  ASSERT_EQ(roots.size(), f.roots);
  for (std::size_t r = 0; r < f.roots; ++r) EXPECT_EQ(f.wavefront[r].unit, roots[r]) << "root " << r;
  // Every node once; its cones are its record's floats; its children are consecutive, after it,
  // and are its record's children in stream order; the levels follow each other.
  std::vector<int> seen(f.stream.size(), 0);
  std::uint32_t expected_first = static_cast<std::uint32_t>(f.roots);
  std::size_t max_children = 0;
  for (std::size_t i = 0; i < f.wavefront.size(); ++i) {
    const WavefrontNode& w = f.wavefront[i];
    ASSERT_LT(w.unit, f.stream.size());
    ASSERT_TRUE(std::binary_search(units.begin(), units.end(), w.unit)) << "node " << i << " is no record";
    ++seen[w.unit];
    const StreamNode& n = f.node_at(w.unit);
    EXPECT_EQ(std::memcmp(w.front_apex, n.front_apex, sizeof w.front_apex), 0) << "node " << i;
    EXPECT_EQ(std::memcmp(w.back_apex, n.back_apex, sizeof w.back_apex), 0) << "node " << i;
    EXPECT_EQ(std::memcmp(w.scaled_axis, n.scaled_axis, sizeof w.scaled_axis), 0) << "node " << i;
    EXPECT_EQ(w.first_child, expected_first) << "node " << i << ": children not right after the previous node's";
    expected_first += w.child_count;
    const std::vector<std::size_t> c = children_in_stream(w.unit);
    ASSERT_EQ(w.child_count, c.size()) << "node " << i;
    max_children = std::max(max_children, c.size());
    for (std::uint32_t k = 0; k < w.child_count; ++k) {
      ASSERT_GT(w.first_child + k, i);
      ASSERT_LT(w.first_child + k, f.wavefront.size());
      EXPECT_EQ(f.wavefront[w.first_child + k].unit, c[k]) << "node " << i << ", child " << k;
    }
  }
  EXPECT_EQ(expected_first, f.nodes);
  for (std::size_t u : units) EXPECT_EQ(seen[u], 1) << "record at unit " << u;
  EXPECT_GT(max_children, 1u);  // a real hierarchy, not chains alone
  EXPECT_GT(f.bytes(), f.stream.size() * sizeof(StreamUnit) + f.edge_vertices.size() * 4);
}

TEST(SilhouetteWavefront, SameEdgesAsTheStreamWalkOnSphereAndCoplanarCube) {
  for (double k_e : {0.25, 3.0}) {
    EXPECT_GT(expect_walks_agree(make_icosphere(4), k_e, 0, 800, 1500), 0u) << "k_e " << k_e;
    EXPECT_GT(expect_walks_agree(silclip_test::gridded_cube(16), k_e, 0, 400, 1000), 0u) << "k_e " << k_e;
  }
}

TEST(SilhouetteWavefront, SameEdgesAsTheStreamWalkOnKnotAndHoles3) {
  EXPECT_GT(expect_walks_agree(make_builtin_model("builtin:knot?along=600&around=32"), 0.25, 0, 300, 600), 0u);
  EXPECT_GT(expect_walks_agree(make_builtin_model("builtin:knot?along=600&around=32"), 3.0, 0, 200, 400), 0u);
  EXPECT_GT(expect_walks_agree(make_builtin_model("builtin:holes3?level=3"), 0.25, 0, 300, 600), 0u);
}

TEST(SilhouetteWavefront, SameEdgesWithSpatialChunksAndFlatClusters) {
  EXPECT_GT(expect_walks_agree(make_icosphere(4), 0.25, 16, 500, 800), 0u);
  EXPECT_GT(expect_walks_agree(make_builtin_model("builtin:holes3?level=3"), 0.25, 32, 200, 400), 0u);
  // Flat clusters: roots only, one level.
  const SilhouetteMesh m = make_silhouette_mesh(make_icosphere(4));
  const FlatForest clusters = flatten_forest(m, build_flat_clusters(m));
  EXPECT_EQ(clusters.roots, clusters.nodes);
  EXPECT_GT(expect_walks_agree(m, clusters, 300, 300), 0u);
}

TEST(SilhouetteWavefront, AForestWithoutItsWavefrontIsWalkedDepthFirst) {
  const SilhouetteMesh m = make_silhouette_mesh(make_icosphere(3));
  FlatForest f = flatten_forest(m, build_silhouette_forest(m));
  f.wavefront.clear();  // as a forest made without it
  EXPECT_GT(expect_walks_agree(m, f, 200, 200), 0u);
  // An empty forest (no nodes): nothing found, nothing tested.
  const FlatForest empty;
  float eye[3] = {3, 0, 0};
  std::uint64_t out[1];
  ExtractionStats st;
  EXPECT_EQ(extract_silhouette_wavefront(empty, eye, out, &st), 0u);
  EXPECT_EQ(st.tested_nodes, 0u);
  EXPECT_EQ(extract_silhouette(empty, eye, out, &st), 0u);
}

TEST(SilhouetteWavefront, ExtractSilhouetteWalksASmallStreamDepthFirst) {
  // The choice is by the stream's size: a small forest is walked depth first (whose result the
  // wavefront equals, above); the dispatch itself must give the same edges in either case.
  const SilhouetteMesh m = make_silhouette_mesh(make_icosphere(4));
  const FlatForest f = flatten_forest(m, build_silhouette_forest(m));
  ASSERT_LT(f.stream.size() * sizeof(StreamUnit), kWavefrontStreamBytes);
  std::vector<std::uint64_t> a(m.edge_count() + 1), b(m.edge_count() + 1);
  const std::vector<double> eyes = random_view_eyes(m.centre, m.radius, 20, 5);
  for (std::size_t i = 0; i < 20; ++i) {
    float e[3];
    eye_to_local(m, &eyes[3 * i], e);
    const std::size_t n = extract_silhouette(f, e, a.data());
    ASSERT_EQ(n, extract_silhouette_depth_first(f, e, b.data()));
    ASSERT_TRUE(std::equal(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n), b.begin()));
  }
}

TEST(SilhouetteWavefront, SharedModelsAgree) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  LoadOptions lo;
  lo.close_holes = true;
  lo.require_closed = true;
  const RawMesh raw = load_mesh(bunny, lo).mesh;
  EXPECT_GT(expect_walks_agree(raw, 0.25, 0, 200, 400), 0u);
  EXPECT_GT(expect_walks_agree(raw, 3.0, 0, 100, 200), 0u);
}
