// Progressive hulls (paper §3): every level encloses the next finer one and the original (outer),
// or is enclosed by them (inner), checked by the independent nesting checker; on the built-in
// models, on hard cases built here, and at extreme scales and offsets.
#include <gtest/gtest.h>

#include <cmath>
#include <chrono>
#include <filesystem>
#include <thread>

#include "hull/nesting_check.h"
#include "hull/progressive_hull.h"
#include "mesh/builtin_models.h"
#include "core/cancellation.h"
#include "mesh/clean_mesh.h"
#include "core/input_error.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_measures.h"
#include "mesh/mesh_topology.h"
#include "mesh/self_intersections.h"
#include "test_support.h"

using namespace silclip;
using silclip_test::gridded_cube;

namespace {

std::size_t self_intersections(const RawMesh& m) {
  return count_self_intersections(m.positions.data(), m.vertex_count(), m.triangles.data(), m.face_count());
}

bool finite(const RawMesh& m) {
  for (double x : m.positions)
    if (!std::isfinite(x)) return false;
  return true;
}

// Checks `levels` evenly spaced levels of one direction: each encloses (outer) or is enclosed
// by (inner) the next finer level and the original, is closed and manifold, creates no
// intersection the original did not have, and its volume moves monotonically.
void expect_nested_sequence(ProgressiveHull& h, bool inner, int levels) {
  const RawMesh& original = h.original();
  const double v0 = signed_volume(original);
  const std::size_t base_pairs = self_intersections(original);
  const int last = inner ? h.min_level() : h.max_level();
  ASSERT_NE(last, 0) << "no collapse happened";
  RawMesh finer = original;
  double previous_volume = v0;
  for (int i = 1; i <= levels; ++i) {
    const int level = static_cast<int>(std::lround(static_cast<double>(last) * i / levels));
    h.set_level(level);
    const RawMesh coarse = h.mesh();
    ASSERT_TRUE(finite(coarse)) << "level " << level;
    const TopologyReport t = analyze_topology(coarse);
    EXPECT_TRUE(t.closed() && t.manifold() && t.oriented()) << "level " << level;
    const NestingReport to_finer = inner ? check_enclosure(finer, coarse) : check_enclosure(coarse, finer);
    EXPECT_TRUE(to_finer.nested()) << "level " << level << " vs the previous: " << to_finer.message();
    const NestingReport to_original = inner ? check_enclosure(original, coarse) : check_enclosure(coarse, original);
    EXPECT_TRUE(to_original.nested()) << "level " << level << " vs the original: " << to_original.message();
    EXPECT_LE(self_intersections(coarse), base_pairs) << "level " << level;
    const double v = signed_volume(coarse);
    if (inner) EXPECT_LE(v, previous_volume * (1 + 1e-12)) << "level " << level;
    else EXPECT_GE(v, previous_volume * (1 - 1e-12)) << "level " << level;
    previous_volume = v;
    finer = coarse;
  }
}

// The same mesh scaled by 1e-4 and 1e4 and moved by 1000 bounding-box diagonals: nested, no
// intersection, and the volume ratio at `target` faces within 1% of the unmoved one.
void expect_scale_and_offset_invariant(const RawMesh& base, std::size_t target) {
  HullOptions o;
  o.target_faces = target;
  ProgressiveHull ref = ProgressiveHull::build(base, o);
  ref.set_level(ref.max_level());
  const double ratio = signed_volume(ref.mesh()) / signed_volume(base);
  const double diagonal = bounding_box(base).diagonal();
  struct Case { double scale, offset; } cases[] = {{1e-4, 0}, {1e4, 0}, {1, 1000 * diagonal}};
  for (const auto& c : cases) {
    RawMesh m = base;
    for (double& x : m.positions) x = x * c.scale + c.offset;
    ProgressiveHull h = ProgressiveHull::build(m, o);
    h.set_level(h.max_level());
    const RawMesh coarse = h.mesh();
    ASSERT_TRUE(finite(coarse));
    EXPECT_LE(coarse.face_count(), target);
    EXPECT_NEAR(signed_volume(coarse) / signed_volume(m), ratio, 0.01 * ratio) << c.scale << " " << c.offset;
    EXPECT_EQ(self_intersections(coarse), 0u) << c.scale << " " << c.offset;
    const NestingReport r = check_enclosure(coarse, m);
    EXPECT_TRUE(r.nested()) << c.scale << " " << c.offset << ": " << r.message();
  }
}

ProgressiveHull build_both(const RawMesh& m, std::size_t target) {
  HullOptions o;
  o.target_faces = target;
  o.outer = o.inner = true;
  return ProgressiveHull::build(m, o);
}

// A bipyramid whose two apexes have the given valence.
RawMesh bipyramid(int valence, double height) {
  RawMesh m;
  m.positions = {0, 0, height, 0, 0, -height};
  for (int i = 0; i < valence; ++i) {
    const double a = 2 * M_PI * i / valence;
    m.positions.insert(m.positions.end(), {std::cos(a), std::sin(a), 0});
  }
  for (int i = 0; i < valence; ++i) {
    const std::uint32_t p = 2 + i, q = 2 + (i + 1) % valence;
    m.triangles.insert(m.triangles.end(), {0, p, q, 1, q, p});
  }
  return m;
}

}  // namespace

TEST(ProgressiveHull, SphereOuterAndInnerAreNestedAtEveryLevel) {
  ProgressiveHull h = build_both(make_icosphere(3), 40);
  EXPECT_LE(h.faces_at_level(h.max_level()), 44u);
  expect_nested_sequence(h, false, 8);
  expect_nested_sequence(h, true, 8);
}

TEST(ProgressiveHull, SmallKnotAndHoles3AreNested) {
  for (const RawMesh& m : {make_torus_knot(120, 12), make_holes3(2)}) {
    ProgressiveHull h = build_both(m, 300);
    expect_nested_sequence(h, false, 4);
    expect_nested_sequence(h, true, 4);
  }
}

TEST(ProgressiveHull, SteppingRecordByRecordMatchesAFreshWalk) {
  ProgressiveHull h = build_both(make_icosphere(2), 20);
  h.set_level(h.max_level());
  const RawMesh coarsest = h.mesh();
  h.set_level(h.min_level());
  h.set_level(0);
  const RawMesh back = h.mesh();
  EXPECT_EQ(back.positions, h.original().positions);
  EXPECT_EQ(back.triangles, h.original().triangles);
  h.set_level(h.max_level());
  EXPECT_EQ(h.mesh().positions, coarsest.positions);
  EXPECT_EQ(h.face_count(), h.faces_at_level(h.max_level()));
  // Save and load: the same sequence.
  const std::string path = silclip_test::temp_dir("hull_save") + "/sphere.phull";
  h.save(path);
  ProgressiveHull g = ProgressiveHull::load(path);
  EXPECT_EQ(g.max_level(), h.max_level());
  EXPECT_EQ(g.min_level(), h.min_level());
  g.set_level(g.max_level());
  EXPECT_EQ(g.mesh().positions, coarsest.positions);
  EXPECT_EQ(g.mesh().triangles, coarsest.triangles);
  // A truncated file is refused with an InputError, not a crash.
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  EXPECT_THROW(ProgressiveHull::load(path), InputError);
}

TEST(ProgressiveHull, JoiningTheOuterOnlyAndInnerOnlyBuildsGivesTheLevelsOfOneBuildOfBoth) {
  const RawMesh m = make_torus_knot(60, 8);
  const ProgressiveHull both = build_both(m, 100);
  HullOptions o;
  o.target_faces = 100;
  o.outer = true, o.inner = false;
  ProgressiveHull outer = ProgressiveHull::build(m, o);
  o.outer = false, o.inner = true;
  ProgressiveHull inner = ProgressiveHull::build(m, o);
  EXPECT_EQ(outer.min_level(), 0);
  EXPECT_EQ(inner.max_level(), 0);
  outer.set_level(outer.max_level() / 2);  // where each was left does not matter
  ProgressiveHull joined = ProgressiveHull::join(std::move(outer), std::move(inner));
  EXPECT_EQ(joined.level(), 0);
  EXPECT_EQ(joined.face_count(), m.face_count());
  ASSERT_EQ(joined.max_level(), both.max_level());
  ASSERT_EQ(joined.min_level(), both.min_level());
  ASSERT_GT(joined.max_level(), 0);
  ASSERT_LT(joined.min_level(), 0);
  EXPECT_EQ(joined.outer_stats().collapses, both.outer_stats().collapses);
  EXPECT_EQ(joined.inner_stats().collapses, both.inner_stats().collapses);
  ProgressiveHull walk = both;
  const int step = std::max(1, (joined.max_level() - joined.min_level()) / 12);
  for (int level = joined.min_level(); level <= joined.max_level(); level += step) {
    EXPECT_EQ(joined.faces_at_level(level), both.faces_at_level(level)) << level;
    joined.set_level(level);
    walk.set_level(level);
    const RawMesh a = joined.mesh(), b = walk.mesh();
    EXPECT_EQ(a.positions, b.positions) << "level " << level;
    EXPECT_EQ(a.triangles, b.triangles) << "level " << level;
  }
  // Two different originals are refused, not joined.
  o.outer = true, o.inner = false;
  ProgressiveHull other = ProgressiveHull::build(make_torus_knot(61, 8), o);
  o.outer = false, o.inner = true;
  EXPECT_THROW(ProgressiveHull::join(std::move(other), ProgressiveHull::build(m, o)), InputError);
}

TEST(ProgressiveHull, FlatCoplanarCubeIsNestedAndStaysACube) {
  const RawMesh cube = gridded_cube(16);  // 3,072 coplanar-in-sixes triangles
  ProgressiveHull h = build_both(cube, 12);
  expect_nested_sequence(h, false, 4);
  expect_nested_sequence(h, true, 4);
  h.set_level(h.max_level());
  // Every face plane is already optimal: the volume cannot grow.
  EXPECT_NEAR(signed_volume(h.mesh()), 1.0, 1e-9);
  const BoundingBox b = bounding_box(h.mesh());
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.min[k], 0.0, 1e-12);
    EXPECT_NEAR(b.max[k], 1.0, 1e-12);
  }
}

TEST(ProgressiveHull, ThinSlabNeedlesAndHighValence) {
  // Two parallel sheets 1e-3 apart, joined at the rim: a flattened sphere.
  RawMesh slab = make_icosphere(3);
  for (std::size_t v = 0; v < slab.vertex_count(); ++v) slab.positions[3 * v + 2] *= 5e-4;
  // Needles: a sphere stretched 1000x along one axis.
  RawMesh needle = make_icosphere(2);
  for (std::size_t v = 0; v < needle.vertex_count(); ++v) needle.positions[3 * v] *= 1000;
  for (const RawMesh* m : {&slab, &needle}) {
    ProgressiveHull h = build_both(*m, 40);
    expect_nested_sequence(h, false, 4);
    expect_nested_sequence(h, true, 4);
  }
  ProgressiveHull v = build_both(bipyramid(200, 0.5), 8);  // two vertices of valence 200
  expect_nested_sequence(v, false, 2);
  expect_nested_sequence(v, true, 2);
}

TEST(ProgressiveHull, ScaleAndOffsetDoNotChangeTheHull) {
  expect_scale_and_offset_invariant(make_icosphere(4), 500);  // 5,120 faces
}

TEST(ProgressiveHull, SharedModelsAt500AreNested) {
  for (const char* rel : {"stanford-bunny.obj", "fandisk.obj", "cow.obj", "spot/spot_triangulated.obj"}) {
    const std::string p = silclip_test::shared_model(rel);
    if (p.empty()) GTEST_SKIP() << "SILCLIP_DATA_DIR unset";
    LoadOptions lo;
    lo.close_holes = lo.split_vertices = lo.require_closed = true;
    const LoadedMesh lm = load_mesh(p, lo);
    // The shared cow intersects itself (its scan has 101 intersecting face pairs: the horn
    // passes into the head); enclosure is then judged by winding numbers along the crossing
    // edges (nesting_check.h), and it holds like everywhere else.
    if (self_intersections(lm.mesh) > 0) {
      EXPECT_STREQ(rel, "cow.obj") << "a shared model intersects itself";
    }
    HullOptions o;
    o.target_faces = 500;
    o.inner = true;
    ProgressiveHull h = ProgressiveHull::build(lm.mesh, o);
    for (bool inner : {false, true}) {
      h.set_level(h.level_for_faces(500, inner));
      const RawMesh coarse = h.mesh();
      const NestingReport r = inner ? check_enclosure(lm.mesh, coarse) : check_enclosure(coarse, lm.mesh);
      EXPECT_TRUE(r.nested()) << rel << (inner ? " inner: " : " outer: ") << r.message();
    }
  }
}

TEST(ProgressiveHull, BunnyAtExtremeScalesAndOffsetIsNestedWithTheSameTightness) {
  SILCLIP_REQUIRE_SHARED(path, "stanford-bunny.obj");
  LoadOptions lo;
  lo.close_holes = lo.require_closed = true;
  expect_scale_and_offset_invariant(load_mesh(path, lo).mesh, 500);
}

TEST(ProgressiveHull, QualityGuardsRefuseAndCountButKeepNesting) {
  const RawMesh m = make_icosphere(3);
  HullOptions free_options;
  free_options.target_faces = 60;
  ProgressiveHull free_hull = ProgressiveHull::build(m, free_options);
  EXPECT_EQ(free_hull.outer_stats().refused.valence, 0u);
  EXPECT_EQ(free_hull.outer_stats().refused.normal_change, 0u);

  HullOptions turned = free_options;
  turned.max_normal_change_deg = 5;
  ProgressiveHull t = ProgressiveHull::build(m, turned);
  EXPECT_GT(t.outer_stats().refused.normal_change, 0u);

  HullOptions guarded = free_options;
  guarded.max_valence = 7;
  ProgressiveHull h = ProgressiveHull::build(m, guarded);
  EXPECT_GT(h.outer_stats().refused.valence, 0u);
  h.set_level(h.max_level());
  const RawMesh coarse = h.mesh();
  EXPECT_TRUE(check_enclosure(coarse, m).nested());
  // No merged vertex above the valence limit.
  std::vector<int> valence(coarse.vertex_count(), 0);
  for (std::uint32_t v : coarse.triangles) ++valence[v];
  for (int d : valence) EXPECT_LE(d, 7);
}

// The application cancels the build of a model it no longer shows (core/cancellation.h): a flag
// already set stops it at once, one set while it runs stops it within a step, and one never set
// changes nothing.
TEST(ProgressiveHull, ACancelledBuildThrowsAndAnUnsetFlagChangesNothing) {
  const RawMesh small = make_icosphere(3);  // < 4096 edges: the first placements on one thread
  const RawMesh large = make_icosphere(6);  // 122,880 edges: on several
  for (const RawMesh* m : {&small, &large}) {
    CancelFlag flag{true};
    HullOptions o;
    o.target_faces = 100;
    o.outer = o.inner = true;
    o.cancel = &flag;
    EXPECT_THROW(ProgressiveHull::build(*m, o), Cancelled) << m->face_count() << " faces";
  }
  {
    CancelFlag flag{false};
    HullOptions o;
    o.target_faces = 100;
    o.outer = o.inner = true;
    o.cancel = &flag;
    std::thread stopper([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      flag = true;
    });
    // Uncancelled, this build takes seconds: the flag set after 50 ms must end it.
    EXPECT_THROW(ProgressiveHull::build(large, o), Cancelled);
    stopper.join();
  }
  CancelFlag never{false};
  HullOptions o;
  o.target_faces = 100;
  o.outer = o.inner = true;
  const ProgressiveHull a = ProgressiveHull::build(small, o);
  o.cancel = &never;
  const ProgressiveHull b = ProgressiveHull::build(small, o);
  ASSERT_EQ(a.max_level(), b.max_level());
  ASSERT_EQ(a.min_level(), b.min_level());
  EXPECT_EQ(a.faces_at_level(a.max_level()), b.faces_at_level(b.max_level()));
  EXPECT_EQ(a.faces_at_level(a.min_level()), b.faces_at_level(b.min_level()));
}
