// Tests of lib/silhouette/forest_traversal_trace: the recorded traversal is the extraction's —
// on many random, orbiting and adversarial views of several models, both cost ratios, its
// visits, edges tested and edges found equal extract_silhouette's counters and output (edge
// for edge, in order), and every node of the forest is either visited and tested or inside the
// subtree of exactly one culled visit.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "mesh/builtin_models.h"
#include "mesh/load_mesh.h"
#include "silhouette/adversarial_views.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/forest_traversal_trace.h"
#include "silhouette/random_views.h"
#include "test_support.h"

using namespace silclip;

namespace {

struct Seen {
  std::size_t views = 0, front = 0, back = 0, found = 0;
};

// One view: the trace against the extraction and against the forest's own counts.
void expect_trace_is_extraction(const FlatForest& f, const float eye[3], std::vector<std::uint64_t>& out, Seen& seen,
                                std::size_t view) {
  ExtractionStats st;
  const std::size_t n = extract_silhouette(f, eye, out.data(), &st);
  const ForestTraversalTrace t = trace_forest_traversal(f, eye);
  ASSERT_EQ(t.visits.size(), st.tested_nodes) << "view " << view;
  ASSERT_EQ(t.edges_tested, st.tested_edges) << "view " << view;
  ASSERT_EQ(t.found.size(), n) << "view " << view;
  ASSERT_TRUE(std::equal(t.found.begin(), t.found.end(), out.begin())) << "view " << view << ": another edge or order";
  // Every node is tested by a visit or skipped by exactly one culled visit; so is every edge.
  std::size_t nodes = 0, edges = 0, front = 0, back = 0, tested = 0, tested_edges = 0;
  std::uint32_t last_unit = 0;
  for (std::size_t i = 0; i < t.visits.size(); ++i) {
    const TraceVisit& v = t.visits[i];
    if (i > 0) {
      ASSERT_GT(v.unit, last_unit) << "the walk reads forward only";
    }
    last_unit = v.unit;
    ASSERT_LT(v.unit, f.stream.size());
    if (v.verdict == TraceVerdict::Tested) {
      ++tested, ++nodes;
      edges += v.edges_tested;
      tested_edges += v.edges_tested;
      EXPECT_EQ(v.edges_tested, f.node_at(v.unit).edge_count);
      EXPECT_EQ(v.skipped_nodes, 0u);
      EXPECT_LE(v.found_begin + v.found_count, t.found.size());
    } else {
      EXPECT_TRUE(v.has_cones) << "a node without cones is never culled";
      EXPECT_EQ(v.edges_tested, 0u);
      EXPECT_EQ(v.found_count, 0u);
      EXPECT_GE(v.skipped_nodes, 1u);
      nodes += v.skipped_nodes;
      edges += v.skipped_edges;
      (v.verdict == TraceVerdict::FrontCulled ? front : back)++;
      // The next visit starts where the skip lands.
      if (i + 1 < t.visits.size()) {
        EXPECT_EQ(t.visits[i + 1].unit, f.node_at(v.unit).skip);
      }
    }
  }
  EXPECT_EQ(nodes, f.nodes) << "view " << view;
  EXPECT_EQ(edges, f.edges) << "view " << view;
  EXPECT_EQ(tested_edges, t.edges_tested);
  EXPECT_EQ(front, t.front_culled);
  EXPECT_EQ(back, t.back_culled);
  EXPECT_EQ(tested, t.tested);
  // A tested visit's found edges are its own: their endpoints are those of one of its edges.
  for (const TraceVisit& v : t.visits) {
    const StreamNode& node = f.node_at(v.unit);
    for (std::uint32_t k = 0; k < v.found_count; ++k) {
      const std::uint64_t e = t.found[v.found_begin + k];
      bool own = false;
      for (std::uint32_t j = 0; j < node.edge_count && !own; ++j) {
        const std::uint32_t a = f.edge_vertices[2 * (node.first_edge + j)], b = f.edge_vertices[2 * (node.first_edge + j) + 1];
        own = e == pack_directed_edge(a, b) || e == pack_directed_edge(b, a);
      }
      EXPECT_TRUE(own) << "view " << view << ": a found edge not among node " << v.unit << "'s edges";
    }
  }
  seen.views++, seen.front += front, seen.back += back, seen.found += n;
}

// Random views at 3R and at 1.2R, an orbit, and adversarial eyes (on face planes, on cone
// boundaries, at apexes), for the forest built with edge cost k_e.
Seen expect_traces(const RawMesh& raw, std::size_t views, double k_e) {
  const SilhouetteMesh m = make_silhouette_mesh(raw);
  ForestBuildOptions options;
  options.k_e = k_e;
  const FlatForest f = flatten_forest(m, build_silhouette_forest(m, options));
  std::vector<double> eyes = random_view_eyes(m.centre, m.radius, views, 3);
  const std::vector<double> near = random_view_eyes(m.centre, m.radius, views / 4, 4, 1.2);
  const std::vector<double> orbit = orbit_view_eyes(m.centre, m.radius, views / 4, 5);
  const std::vector<double> hard = adversarial_view_eyes(m, f, views, 6);
  for (const auto* more : {&near, &orbit, &hard}) eyes.insert(eyes.end(), more->begin(), more->end());
  std::vector<std::uint64_t> out(m.edge_count() + 1);
  Seen seen;
  for (std::size_t i = 0; i < eyes.size() / 3; ++i) {
    float e[3];
    eye_to_local(m, &eyes[3 * i], e);
    expect_trace_is_extraction(f, e, out, seen, i);
    if (::testing::Test::HasFatalFailure()) return seen;
  }
  return seen;
}

constexpr double kPaperEdgeCost = 3.0;

TEST(ForestTraversalTrace, EqualsTheExtractionOnSpheres) {
  for (int level : {2, 4}) {
    for (double k_e : {ForestBuildOptions{}.k_e, kPaperEdgeCost}) {
      const Seen s = expect_traces(make_icosphere(level), 400, k_e);
      EXPECT_GT(s.found, 0u);
      // The trace must show both kinds of cull, or it teaches nothing.
      EXPECT_GT(s.front, 0u) << "level " << level << ", k_e " << k_e;
      EXPECT_GT(s.back, 0u) << "level " << level << ", k_e " << k_e;
    }
  }
}

TEST(ForestTraversalTrace, EqualsTheExtractionOnACoplanarCube) {
  expect_traces(silclip_test::gridded_cube(16), 400, ForestBuildOptions{}.k_e);
  expect_traces(silclip_test::gridded_cube(16), 400, kPaperEdgeCost);
}

TEST(ForestTraversalTrace, EqualsTheExtractionOnTheKnot) {
  const Seen s = expect_traces(make_builtin_model("builtin:knot"), 200, ForestBuildOptions{}.k_e);
  EXPECT_GT(s.front + s.back, 0u);
}

TEST(ForestTraversalTrace, EqualsTheExtractionOnTheBunny) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  LoadOptions lo;
  lo.close_holes = true;
  lo.require_closed = true;
  const RawMesh mesh = load_mesh(bunny, lo).mesh;
  expect_traces(mesh, 300, ForestBuildOptions{}.k_e);
  expect_traces(mesh, 100, kPaperEdgeCost);
}

// An eye at the centre of a sphere sees every face from behind; far outside on an axis, the
// roots' front cones hold it or they are tested: the trace is the extraction either way.
TEST(ForestTraversalTrace, InsideAndFarAway) {
  const SilhouetteMesh m = make_silhouette_mesh(make_icosphere(3));
  const FlatForest f = flatten_forest(m, build_silhouette_forest(m, ForestBuildOptions{}));
  std::vector<std::uint64_t> out(m.edge_count() + 1);
  Seen seen;
  const float centre[3] = {0, 0, 0}, far[3] = {0, 0, 1e6f};
  expect_trace_is_extraction(f, centre, out, seen, 0);
  const ForestTraversalTrace inside = trace_forest_traversal(f, centre);
  EXPECT_TRUE(inside.found.empty());
  expect_trace_is_extraction(f, far, out, seen, 1);
}

}  // namespace
