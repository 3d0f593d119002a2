// Tests of the forest build's queue and its parallel parts (lib/silhouette/forest_builder.cpp,
// join_heap.h): the two-level queue (per root a heap of its candidates) gives the forest of one
// heap of every candidate, node for node, with fewer candidates held; the forest is the same
// for any thread count; the result holds every node once, none merged away.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "mesh/builtin_models.h"
#include "mesh/load_mesh.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "test_support.h"

using namespace silclip;

namespace {

// Two forests equal node for node, and their flattened streams equal byte for byte.
void expect_same_forest(const SilhouetteMesh& m, const SilhouetteForest& a, const SilhouetteForest& b,
                        const std::string& what) {
  EXPECT_EQ(a.node_edges, b.node_edges) << what;
  EXPECT_EQ(a.node_children, b.node_children) << what;
  EXPECT_EQ(a.node_axis, b.node_axis) << what;
  EXPECT_EQ(a.roots, b.roots) << what;
  EXPECT_EQ(a.chunk_roots, b.chunk_roots) << what;
  const FlatForest fa = flatten_forest(m, a, 1), fb = flatten_forest(m, b, 1);
  ASSERT_EQ(fa.stream.size(), fb.stream.size()) << what;
  EXPECT_EQ(0, std::memcmp(fa.stream.data(), fb.stream.data(), fa.stream.size() * sizeof(StreamUnit))) << what;
  EXPECT_EQ(fa.edge_vertices, fb.edge_vertices) << what;
}

struct Case {
  std::string name;
  SilhouetteMesh mesh;
  ForestBuildOptions options;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  auto add = [&](const std::string& name, const RawMesh& raw, ForestBuildOptions o = {}) {
    c.push_back({name, make_silhouette_mesh(raw), o});
  };
  add("knot", make_builtin_model("builtin:knot?along=256&around=16"));
  add("holes3", make_builtin_model("builtin:holes3?level=2"));
  // Coplanar faces: many candidates with exactly equal cost changes, ordered by the roots' ids.
  add("gridded cube", silclip_test::gridded_cube(12));
  ForestBuildOptions paper;
  paper.k_e = 4.0 / 3.0;
  add("sphere, the paper's ratio", make_icosphere(4), paper);
  ForestBuildOptions merged;
  merged.estimate = ConeEstimate::MergedCones;
  add("sphere, merged cones", make_icosphere(3), merged);
  ForestBuildOptions sampled;
  sampled.probability = ProbabilityModel::SampledViews;
  add("knot, sampled views", make_builtin_model("builtin:knot?along=128&around=8"), sampled);
  ForestBuildOptions chunks;
  chunks.spatial_chunks = 8;
  add("knot, 8 chunks", make_builtin_model("builtin:knot?along=256&around=16"), chunks);
  return c;
}

TEST(ForestBuild, TheTwoLevelQueueGivesTheForestOfOneHeapOfEveryCandidate) {
  for (const Case& c : cases()) {
    ForestBuildOptions one = c.options;
    one.one_heap = true;
    ForestBuildStats s2, s1;
    const SilhouetteForest two_level = build_silhouette_forest(c.mesh, c.options, &s2);
    const SilhouetteForest one_heap = build_silhouette_forest(c.mesh, one, &s1);
    expect_same_forest(c.mesh, two_level, one_heap, c.name);
    EXPECT_EQ(s2.heap_pushes, s1.heap_pushes) << c.name;  // the same candidates queued
    EXPECT_EQ(s2.parents, s1.parents) << c.name;
    EXPECT_EQ(s2.merges, s1.merges) << c.name;
    EXPECT_EQ(s2.predicted_cost, s1.predicted_cost) << c.name;
    EXPECT_GT(s2.parents + s2.adoptions + s2.merges, 100u) << c.name;  // the case does build a forest
  }
}

// The bunny (closed holes: flat fans with tied costs) as well, when the shared models are there.
TEST(ForestBuild, TheTwoLevelQueueGivesTheBunnysForestOfOneHeap) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  LoadOptions lo;
  lo.close_holes = true;
  lo.require_closed = true;
  const SilhouetteMesh m = make_silhouette_mesh(load_mesh(bunny, lo).mesh);
  ForestBuildOptions one;
  one.one_heap = true;
  expect_same_forest(m, build_silhouette_forest(m), build_silhouette_forest(m, one), "bunny");
}

// A root's candidates go stale together when it changes; the two-level queue drops them with
// its heap, so it holds far fewer entries than one heap that keeps every candidate until popped.
TEST(ForestBuild, TheTwoLevelQueueHoldsFewerCandidatesThanOneHeap) {
  const SilhouetteMesh m = make_silhouette_mesh(make_builtin_model("builtin:holes3?level=3"));
  ForestBuildOptions one;
  one.one_heap = true;
  ForestBuildStats s2, s1;
  build_silhouette_forest(m, {}, &s2);
  build_silhouette_forest(m, one, &s1);
  const double two_level_bytes = 12.0 * static_cast<double>(s2.queued_peak) + 20.0 * static_cast<double>(s2.heap_peak);
  const double one_heap_bytes = 20.0 * static_cast<double>(s1.heap_peak);
  EXPECT_LT(two_level_bytes, 0.75 * one_heap_bytes) << s2.queued_peak << " queued, " << s2.heap_peak << " heads; one heap "
                                                    << s1.heap_peak;
  EXPECT_LT(s2.stale_pops, s1.stale_pops);
  EXPECT_LE(s2.heap_peak, m.edge_count() + s2.parents + s2.adoptions + s2.merges + 1);  // at most one head per root and join
}

TEST(ForestBuild, TheSameForestOnAnyThreadCount) {
  for (const Case& c : cases()) {
    ForestBuildOptions o = c.options;
    o.threads = 1;
    const SilhouetteForest one = build_silhouette_forest(c.mesh, o);
    for (unsigned threads : {2u, 3u, 0u}) {
      o.threads = threads;
      expect_same_forest(c.mesh, one, build_silhouette_forest(c.mesh, o), c.name + ", " + std::to_string(threads) + " threads");
    }
  }
}

// Every node of the result is a root or the child of one node, reached once from the roots;
// every edge lies in exactly one node; no node is empty (nodes merged away are not kept).
TEST(ForestBuild, EveryNodeIsReachedOnceAndEveryEdgeLiesInOneNode) {
  for (const Case& c : cases()) {
    const SilhouetteForest f = build_silhouette_forest(c.mesh, c.options);
    const std::size_t nn = f.node_edges.size();
    ASSERT_EQ(f.node_children.size(), nn) << c.name;
    ASSERT_EQ(f.node_axis.size(), 3 * nn) << c.name;
    std::vector<int> reached(nn, 0), edge_seen(c.mesh.edge_count(), 0);
    std::vector<std::uint32_t> stack(f.roots.begin(), f.roots.end());
    while (!stack.empty()) {
      const std::uint32_t n = stack.back();
      stack.pop_back();
      ASSERT_LT(n, nn) << c.name;
      ++reached[n];
      EXPECT_FALSE(f.node_edges[n].empty() && f.node_children[n].empty()) << c.name << ": node " << n << " is empty";
      for (std::uint32_t e : f.node_edges[n]) ++edge_seen[e];
      stack.insert(stack.end(), f.node_children[n].begin(), f.node_children[n].end());
    }
    for (std::size_t n = 0; n < nn; ++n) ASSERT_EQ(reached[n], 1) << c.name << ": node " << n;
    for (std::size_t e = 0; e < edge_seen.size(); ++e) ASSERT_EQ(edge_seen[e], 1) << c.name << ": edge " << e;
  }
}

}  // namespace
