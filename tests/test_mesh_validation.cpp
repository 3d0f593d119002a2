// Cleaning, topology, hole closing and the load pipeline: every count that
// `silclip info` reports, and every refusal, on small meshes built here and on the shared ones.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "mesh/builtin_models.h"
#include "mesh/clean_mesh.h"
#include "mesh/close_holes.h"
#include "core/input_error.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_measures.h"
#include "mesh/mesh_topology.h"
#include "mesh/split_vertices.h"
#include "mesh/tri_mesh.h"
#include "mesh/write_mesh.h"
#include "test_support.h"

using namespace silclip;
using silclip_test::message_of;

namespace {

// The octahedron: 6 vertices, 8 outward faces, volume 4/3.
RawMesh octahedron() {
  RawMesh m;
  m.positions = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  m.triangles = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  return m;
}

std::string save(const RawMesh& m, const std::string& dir, const std::string& name) {
  const std::string p = silclip_test::temp_dir(dir) + "/" + name;
  write_mesh_file(p, m);
  return p;
}

}  // namespace

TEST(Topology, OctahedronIsClosedOrientedGenusZero) {
  const TopologyReport t = analyze_topology(octahedron());
  EXPECT_EQ(t.vertices, 6u);
  EXPECT_EQ(t.edges, 12u);
  EXPECT_TRUE(t.closed());
  EXPECT_TRUE(t.oriented());
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.genus, 0);
  EXPECT_NEAR(signed_volume(octahedron()), 4.0 / 3.0, 1e-12);
}

TEST(Topology, OpenMeshReportsItsBoundaryLoop) {
  RawMesh m = octahedron();
  m.triangles.resize(3 * 4);  // the upper half: one loop of 4 edges around the equator
  const TopologyReport t = analyze_topology(m);
  EXPECT_FALSE(t.closed());
  ASSERT_EQ(t.boundary_loops.size(), 1u);
  EXPECT_EQ(t.boundary_loops[0].size(), 4u);
  EXPECT_EQ(t.genus, 0);  // a disc
}

TEST(Topology, NonManifoldEdgeAndVertexAndOrientationAreFound) {
  // Three faces on one edge.
  RawMesh fin;
  fin.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
  fin.triangles = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  TopologyReport t = analyze_topology(fin);
  EXPECT_EQ(t.non_manifold_edges, 1u);
  EXPECT_NE(t.first_non_manifold_edge.find("shared by 3 faces"), std::string::npos);

  // Two tetrahedra touching at one vertex (a bowtie vertex).
  RawMesh bow = octahedron();
  bow.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1};
  bow.triangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 0, 5, 4, 0, 4, 6, 0, 6, 5, 4, 5, 6};
  t = analyze_topology(bow);
  EXPECT_TRUE(t.edge_manifold());
  EXPECT_TRUE(t.oriented());
  EXPECT_EQ(t.non_manifold_vertices, 1u);
  EXPECT_EQ(t.components, 1u);
  // Split, it is two closed tetrahedra.
  EXPECT_EQ(split_nonmanifold_vertices(bow), 1u);
  t = analyze_topology(bow);
  EXPECT_TRUE(t.manifold());
  EXPECT_TRUE(t.closed());
  EXPECT_EQ(t.components, 2u);

  // One face of the octahedron turned over.
  RawMesh flipped = octahedron();
  std::swap(flipped.triangles[1], flipped.triangles[2]);
  t = analyze_topology(flipped);
  EXPECT_EQ(t.misoriented_edges, 3u);
}

TEST(Clean, UnreferencedWeldedAndZeroAreaAreCounted) {
  RawMesh m = octahedron();
  // An unreferenced vertex, a duplicate of vertex 0 used by one face, and a zero-area face.
  m.positions.insert(m.positions.end(), {5, 5, 5, 1, 0, 0, 0.5, 0, 0});
  m.triangles[0] = 7;                                 // face 0 uses the duplicate of vertex 0
  m.triangles.insert(m.triangles.end(), {0, 8, 1});  // collinear: (1,0,0), (0.5,0,0), (-1,0,0)
  const CleanReport r = clean_mesh(m);
  EXPECT_EQ(r.unreferenced_vertices_removed, 2u);  // (5,5,5), and (0.5,0,0) once its face is gone
  EXPECT_EQ(r.vertices_welded, 1u);
  EXPECT_EQ(r.degenerate_faces_removed, 1u);
  EXPECT_EQ(m.vertex_count(), 6u);
  EXPECT_EQ(m.face_count(), 8u);
  EXPECT_TRUE(analyze_topology(m).closed());
}

TEST(Clean, SliversAreKeptOnlyExactZeroAreaIsRemoved) {
  RawMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0.5, 1e-300, 0};
  m.triangles = {0, 1, 2};
  EXPECT_EQ(clean_mesh(m).degenerate_faces_removed, 0u);
}

TEST(Clean, EpsilonWeldIsRelativeToTheBoundingBox) {
  for (double scale : {1e-6, 1.0, 1e6}) {
    RawMesh m = octahedron();
    for (double& p : m.positions) p *= scale;
    m.positions.insert(m.positions.end(), {scale * (1 + 1e-9), 0, 0});
    m.triangles[0] = 6;
    RawMesh exact = m;
    EXPECT_EQ(clean_mesh(exact).vertices_welded, 0u) << scale;
    EXPECT_EQ(clean_mesh(m, CleanOptions{1e-6}).vertices_welded, 1u) << scale;
    EXPECT_TRUE(analyze_topology(m).closed()) << scale;
  }
}

TEST(Clean, NonFiniteAndOutOfRangeAreRejected) {
  RawMesh m = octahedron();
  m.positions[4] = std::nan("");
  EXPECT_NE(message_of([&] { clean_mesh(m); }).find("vertex 2 (counting from 1) has a non-finite"), std::string::npos);
  m = octahedron();
  m.positions[0] = HUGE_VAL;
  EXPECT_NE(message_of([&] { clean_mesh(m); }).find("non-finite"), std::string::npos);
  m = octahedron();
  m.triangles[5] = 99;
  EXPECT_NE(message_of([&] { clean_mesh(m); }).find("refers to vertex 100"), std::string::npos);
}

TEST(CloseHoles, FanClosesTheLoopWithConsistentOrientation) {
  RawMesh m = octahedron();
  m.triangles.resize(3 * 4);
  const TopologyReport before = analyze_topology(m);
  EXPECT_EQ(close_holes(m, before.boundary_loops), 4u);
  const TopologyReport after = analyze_topology(m);
  EXPECT_TRUE(after.closed());
  EXPECT_TRUE(after.oriented());
  EXPECT_TRUE(after.manifold());
  EXPECT_GT(signed_volume(m), 0);  // upper pyramid, closed by a flat fan: volume 2/3
  EXPECT_NEAR(signed_volume(m), 2.0 / 3.0, 1e-12);
}

TEST(LoadMesh, InsideOutMeshIsFlippedWithANotice) {
  RawMesh m = octahedron();
  flip_orientation(m);
  const LoadedMesh lm = load_mesh(save(m, "load_flip", "inside_out.obj"));
  EXPECT_TRUE(lm.report.flipped);
  EXPECT_NEAR(lm.report.volume, 4.0 / 3.0, 1e-12);
  ASSERT_FALSE(lm.report.notices.empty());
  EXPECT_NE(lm.report.notices[0].find("inside out"), std::string::npos);
}

TEST(LoadMesh, RefusalsNameTheProblemAndTheFix) {
  RawMesh open = octahedron();
  open.triangles.resize(3 * 4);
  const std::string p = save(open, "load_refuse", "open.obj");
  LoadOptions need_closed;
  need_closed.require_closed = true;
  const std::string msg = message_of([&] { load_mesh(p, need_closed); });
  EXPECT_NE(msg.find("open mesh: 1 boundary loop (4 edges); pass --close-holes"), std::string::npos) << msg;
  need_closed.close_holes = true;
  EXPECT_TRUE(load_mesh(p, need_closed).report.topology.closed());

  RawMesh bad = octahedron();
  std::swap(bad.triangles[1], bad.triangles[2]);
  EXPECT_NE(message_of([&] { load_mesh(save(bad, "load_refuse2", "bad.obj")); }).find("inconsistent orientation"),
            std::string::npos);
}

TEST(LoadMesh, TriMeshHasEveryFace) {
  const RawMesh m = octahedron();
  const TriMesh tm = to_trimesh(m);
  EXPECT_EQ(tm.n_faces(), 8u);
  EXPECT_EQ(tm.n_vertices(), 6u);
  const RawMesh back = from_trimesh(tm);
  EXPECT_EQ(back.triangles, m.triangles);
}

TEST(SharedModels, BunnyCountsMatchThePaper) {
  SILCLIP_REQUIRE_SHARED(path, "stanford-bunny.obj");
  const LoadedMesh open = load_mesh(path);
  EXPECT_EQ(open.report.topology.faces, 69451u);
  EXPECT_EQ(open.report.topology.boundary_loops.size(), 5u);
  EXPECT_EQ(open.report.topology.boundary_edges, 223u);
  EXPECT_EQ(open.report.clean.unreferenced_vertices_removed, 1113u);
  LoadOptions o;
  o.close_holes = true;
  o.require_closed = true;
  const LoadedMesh closed = load_mesh(path, o);
  EXPECT_EQ(closed.report.topology.faces, 69674u);
  EXPECT_TRUE(closed.report.topology.closed());
  EXPECT_TRUE(closed.report.topology.oriented());
  EXPECT_TRUE(closed.report.topology.manifold());
  EXPECT_EQ(closed.report.topology.genus, 0);
  EXPECT_GT(closed.report.volume, 0);
}

TEST(SharedModels, AllLoadAndAreManifold) {
  LoadOptions split;
  split.split_vertices = true;
  for (const char* rel : {"fandisk.obj", "cow.obj", "spot/spot_triangulated.obj"}) {
    const std::string p = silclip_test::shared_model(rel);
    if (p.empty()) GTEST_SKIP() << "SILCLIP_DATA_DIR unset";
    const LoadedMesh lm = load_mesh(p, split);
    EXPECT_TRUE(lm.report.topology.manifold()) << rel;
    EXPECT_TRUE(lm.report.topology.oriented()) << rel;
  }
  // The cow's horn touches its head at one vertex: refused as it is, manifold once split.
  const std::string cow = silclip_test::shared_model("cow.obj");
  EXPECT_NE(message_of([&] { load_mesh(cow); }).find("pass --split-vertices"), std::string::npos);
  EXPECT_EQ(load_mesh(cow, split).report.vertices_split, 1u);
  EXPECT_TRUE(load_mesh(cow, split).report.topology.closed());
  const std::string spot = silclip_test::shared_model("spot/spot_triangulated.obj");
  EXPECT_TRUE(load_mesh(spot).mesh.has_texcoords());
}
