// Silhouette levels from one progressive hull: the deviation bound (hull/deviation_bound.h),
// the ladder (silhouette/silhouette_levels.h) and the choice per view
// (silhouette/level_choice.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/cancellation.h"
#include "core/input_error.h"
#include "geom/point_triangle.h"
#include "hull/deviation_bound.h"
#include "hull/one_sided_distance.h"
#include "hull/progressive_hull.h"
#include "mesh/builtin_models.h"
#include "mesh/load_mesh.h"
#include "silhouette/brute_force.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/level_choice.h"
#include "silhouette/random_views.h"
#include "silhouette/silhouette_levels.h"
#include "silhouette/silhouette_mesh.h"
#include "test_support.h"

using namespace silclip;

namespace {

double box_diagonal(const RawMesh& m) {
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = m.positions[std::size_t(k)];
  for (std::size_t i = 0; i < m.vertex_count(); ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], m.positions[3 * i + std::size_t(k)]);
      hi[k] = std::max(hi[k], m.positions[3 * i + std::size_t(k)]);
    }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

// The largest distance found by dense sampling of `from`: its vertices, its edge midpoints and
// `per_face` seeded points on every face, each through SurfaceDistance.
double brute_force_max(const RawMesh& from, const SurfaceDistance& to, int per_face) {
  double worst = 0;
  for (std::size_t v = 0; v < from.vertex_count(); ++v) worst = std::max(worst, to.distance(&from.positions[3 * v]));
  for (std::size_t f = 0; f < from.face_count(); ++f) {
    const double* c[3];
    for (int j = 0; j < 3; ++j) c[j] = &from.positions[3 * std::size_t{from.triangles[3 * f + std::size_t(j)]}];
    for (int j = 0; j < 3; ++j) {
      double m[3];
      for (int k = 0; k < 3; ++k) m[k] = 0.5 * (c[j][k] + c[(j + 1) % 3][k]);
      worst = std::max(worst, to.distance(m));
    }
    for (int s = 0; s < per_face; ++s) {
      double q[3];
      face_sample(c[0], c[1], c[2], 7, f, s, q);
      worst = std::max(worst, to.distance(q));
    }
  }
  return worst;
}

RawMesh transformed(const RawMesh& m, double scale, double offset) {
  RawMesh r = m;
  for (double& x : r.positions) x = x * scale + offset;
  return r;
}

// An outer level of `original` with about `faces` faces.
RawMesh outer_level(ProgressiveHull& hull, std::size_t faces) {
  const int before = hull.level();
  hull.set_level(hull.level_for_faces(faces, false));
  RawMesh m = hull.mesh();
  hull.set_level(before);
  return m;
}

void expect_bound_holds(const RawMesh& level, const RawMesh& original, double tolerance, const std::string& what,
                        int per_face = 48) {
  const SurfaceDistance to(original, 0, nullptr);
  const DeviationBound b = deviation_bound(level, to, tolerance, 0, nullptr);
  const double brute = brute_force_max(level, to, per_face);
  const double small = 1e-5 * box_diagonal(level);
  EXPECT_GT(b.cells, level.face_count() - 1) << what;
  EXPECT_LE(b.lower, b.upper) << what;
  EXPECT_LE(brute, b.upper) << what << ": a sample farther than the bound";
  EXPECT_LE(b.upper, (1 + tolerance) * b.lower + small) << what << ": the bound is loose";
  EXPECT_GT(b.lower, 0.5 * brute) << what << ": the lower bound misses the samples";
}

}  // namespace

// ---- deviation_bound ------------------------------------------------------------------------

TEST(DeviationBound, IsATightUpperBoundOnBuiltinOuterLevels) {
  struct Case {
    std::string name;
    RawMesh mesh;
  };
  std::vector<Case> cases;
  cases.push_back({"sphere", make_icosphere(3)});
  cases.push_back({"knot", make_torus_knot(120, 12)});
  cases.push_back({"holes3", make_holes3(2)});
  for (Case& c : cases) {
    HullOptions o;
    o.target_faces = c.mesh.face_count() / 16;
    ProgressiveHull hull = ProgressiveHull::build(c.mesh, o);
    for (std::size_t div : {4, 16}) {
      const RawMesh level = outer_level(hull, c.mesh.face_count() / div);
      expect_bound_holds(level, c.mesh, 0.05, c.name + " at " + std::to_string(level.face_count()) + " faces");
    }
  }
}

TEST(DeviationBound, HoldsWhereTheLargestDistanceIsInsideAFace) {
  // A coarse polyhedron inscribed in a fine sphere: its corners touch the sphere, its faces
  // sink inside it, deepest at the face point nearest the centre (off the dyadic grid: the
  // corners are jittered). Analytically, over face f the largest distance is at least
  // min |y| over the sphere mesh − min |x| over f, whatever the sampling finds.
  RawMesh coarse = make_icosphere(1);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> jitter(-0.08, 0.08);
  for (std::size_t v = 0; v < coarse.vertex_count(); ++v) {
    double* p = &coarse.positions[3 * v];
    for (int k = 0; k < 3; ++k) p[k] += jitter(rng);
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int k = 0; k < 3; ++k) p[k] /= l;
  }
  const RawMesh fine = make_icosphere(5);
  const double origin[3] = {0, 0, 0};
  auto nearest_to_origin = [&](const RawMesh& m) {
    double best = 1e300;
    for (std::size_t f = 0; f < m.face_count(); ++f) {
      const double* c[3];
      for (int j = 0; j < 3; ++j) c[j] = &m.positions[3 * std::size_t{m.triangles[3 * f + std::size_t(j)]}];
      best = std::min(best, std::sqrt(point_triangle_distance2(c[0], c[1], c[2], origin)));
    }
    return best;
  };
  const double analytic = nearest_to_origin(fine) - nearest_to_origin(coarse);
  ASSERT_GT(analytic, 0.05);
  const SurfaceDistance to(fine, 0, nullptr);
  const double brute = brute_force_max(coarse, to, 256);
  for (double tolerance : {0.0, 0.05, 0.5, 2.0}) {
    const DeviationBound b = deviation_bound(coarse, to, tolerance, 0, nullptr);
    EXPECT_GE(b.upper, analytic) << tolerance;
    EXPECT_GE(b.upper, brute) << tolerance;
    EXPECT_LE(b.lower, b.upper) << tolerance;
    if (tolerance > 0) {
      EXPECT_LE(b.upper, (1 + tolerance) * b.lower + 1e-5 * box_diagonal(coarse)) << tolerance;
    }
  }
}

TEST(DeviationBound, FindsAHoleFarFromEveryCornerAndCentroid) {
  // `from` one triangle; `to` the same triangle finely split, without the pieces within 0.1 of
  // a point x off the dyadic grid: every vertex and the centroid of `from` lie on `to` (distance
  // 0, the first lower bound), the largest distance, about 0.1, is at x alone.
  RawMesh from;
  from.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  from.triangles = {0, 1, 2};
  const double x[3] = {0.61, 0.23, 0};
  RawMesh to;
  const int n = 64;
  auto vertex = [&](int i, int j) {
    to.positions.insert(to.positions.end(), {double(i) / n, double(j) / n, 0.0});
    return static_cast<std::uint32_t>(to.vertex_count() - 1);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j) {
      const int tri[2][3][2] = {{{i, j}, {i + 1, j}, {i, j + 1}}, {{i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
      for (int t = 0; t < (i + j + 1 < n ? 2 : 1); ++t) {
        double c[2] = {0, 0};
        for (int k = 0; k < 3; ++k) c[0] += tri[t][k][0] / 3.0 / n, c[1] += tri[t][k][1] / 3.0 / n;
        if (std::hypot(c[0] - x[0], c[1] - x[1]) < 0.1) continue;
        for (int k = 0; k < 3; ++k) to.triangles.push_back(vertex(tri[t][k][0], tri[t][k][1]));
      }
    }
  const SurfaceDistance distance(to, 0, nullptr);
  const double at_x = distance.distance(x);
  ASSERT_GT(at_x, 0.08);
  const double brute = brute_force_max(from, distance, 5000);
  for (double tolerance : {0.0, 0.05, 0.5}) {
    const DeviationBound b = deviation_bound(from, distance, tolerance, 0, nullptr);
    EXPECT_GE(b.upper, at_x) << tolerance;
    EXPECT_GE(b.upper, brute) << tolerance;
    EXPECT_GT(b.lower, at_x / (1 + tolerance) - 1e-5) << tolerance << ": the branch and bound missed the hole";
    if (tolerance > 0) {
      EXPECT_LE(b.upper, (1 + tolerance) * b.lower + 1e-5 * box_diagonal(from)) << tolerance;
    }
  }
}

TEST(DeviationBound, HoldsOverAValleyWhereTheMaximumIsAlongItsEdge) {
  // `to` two faces meeting in a valley along the y axis (z = |x| tan 30°), `from` a triangle
  // flat above it: the distance is largest, h cos 30°, on the line above the valley's edge,
  // which no sample need hit exactly, and every cell across it is bounded by the hinge cut.
  const double slope = std::tan(30 * M_PI / 180), h = 0.5;
  RawMesh to;
  to.positions = {0, -3, 0, 0, 3, 0, -3, 0, 3 * slope, 3, 0, 3 * slope};
  to.triangles = {0, 1, 2, 1, 0, 3};
  RawMesh from;
  from.positions = {-0.37, -0.41, h, 0.29, -0.33, h, 0.05, 0.47, h};
  from.triangles = {0, 1, 2};
  const SurfaceDistance distance(to, 0, nullptr);
  const double on_line[3] = {0, 0, h};
  const double largest = distance.distance(on_line);
  ASSERT_NEAR(largest, h * std::cos(30 * M_PI / 180), 1e-12);
  for (double tolerance : {0.0, 0.05, 0.5}) {
    const DeviationBound b = deviation_bound(from, distance, tolerance, 0, nullptr);
    EXPECT_GE(b.upper, largest) << tolerance;
    EXPECT_LE(b.lower, largest * (1 + 1e-12)) << tolerance;
    EXPECT_LE(b.upper, (1 + tolerance) * b.lower + 1e-5 * box_diagonal(from)) << tolerance;
  }
}

TEST(DeviationBound, ZeroForTheOriginalItselfAndSameForAnyThreadCount) {
  const RawMesh sphere = make_icosphere(3);
  const SurfaceDistance to(sphere, 0, nullptr);
  const DeviationBound self = deviation_bound(sphere, to, 0.05, 0, nullptr);
  EXPECT_LE(self.upper, 1e-5 * box_diagonal(sphere) + 1e-12);
  HullOptions o;
  o.target_faces = 80;
  ProgressiveHull hull = ProgressiveHull::build(sphere, o);
  const RawMesh level = outer_level(hull, 100);
  const DeviationBound one = deviation_bound(level, to, 0.05, 1, nullptr);
  const DeviationBound two = deviation_bound(level, to, 0.05, 2, nullptr);
  const DeviationBound all = deviation_bound(level, to, 0.05, 0, nullptr);
  EXPECT_EQ(one.upper, two.upper);
  EXPECT_EQ(one.lower, two.lower);
  EXPECT_EQ(one.cells, two.cells);
  EXPECT_EQ(one.upper, all.upper);
  EXPECT_EQ(one.cells, all.cells);
}

TEST(DeviationBound, ScalesWithAMeshFarFromTheOriginAndATinyOne) {
  const RawMesh knot = make_torus_knot(120, 12);
  HullOptions o;
  o.target_faces = 200;
  ProgressiveHull hull = ProgressiveHull::build(knot, o);
  const RawMesh level = outer_level(hull, 300);
  const SurfaceDistance to(knot, 0, nullptr);
  const DeviationBound base = deviation_bound(level, to, 0.05, 0, nullptr);
  ASSERT_GT(base.upper, 0);

  const RawMesh far_knot = transformed(knot, 1, 1e6), far_level = transformed(level, 1, 1e6);
  const SurfaceDistance to_far(far_knot, 0, nullptr);
  const DeviationBound far = deviation_bound(far_level, to_far, 0.05, 0, nullptr);
  EXPECT_LE(brute_force_max(far_level, to_far, 16), far.upper);
  EXPECT_NEAR(far.upper, base.upper, 0.06 * base.upper);
  EXPECT_NEAR(far.lower, base.lower, 0.06 * base.upper);

  const RawMesh tiny_knot = transformed(knot, 1e-6, 0), tiny_level = transformed(level, 1e-6, 0);
  const SurfaceDistance to_tiny(tiny_knot, 0, nullptr);
  const DeviationBound tiny = deviation_bound(tiny_level, to_tiny, 0.05, 0, nullptr);
  EXPECT_LE(brute_force_max(tiny_level, to_tiny, 16), tiny.upper);
  EXPECT_NEAR(tiny.upper, 1e-6 * base.upper, 0.06e-6 * base.upper);
}

TEST(DeviationBound, HoldsOnABunnyLevel) {
  const std::string path = silclip_test::shared_model("stanford-bunny.obj");
  if (path.empty()) GTEST_SKIP() << "SILCLIP_DATA_DIR unset or the bunny missing";
  LoadOptions lo;
  lo.close_holes = true;
  lo.require_closed = true;
  const RawMesh bunny = load_mesh(path, lo).mesh;
  HullOptions o;
  o.target_faces = 2000;
  ProgressiveHull hull = ProgressiveHull::build(bunny, o);
  const RawMesh level = outer_level(hull, 2000);
  expect_bound_holds(level, bunny, 0.05, "bunny at " + std::to_string(level.face_count()) + " faces", 24);
}

TEST(DeviationBound, EmptyMeshesAndCancellation) {
  const RawMesh sphere = make_icosphere(2);
  const SurfaceDistance to(sphere, 0, nullptr);
  const DeviationBound none = deviation_bound(RawMesh{}, to, 0.05, 0, nullptr);
  EXPECT_EQ(none.upper, 0);
  EXPECT_EQ(none.cells, 0u);
  const RawMesh empty;
  const SurfaceDistance to_nothing(empty, 0, nullptr);
  EXPECT_TRUE(std::isinf(deviation_bound(sphere, to_nothing, 0.05, 0, nullptr).upper));
  CancelFlag cancel{true};
  EXPECT_THROW(deviation_bound(sphere, to, 0.05, 0, &cancel), Cancelled);
}

// ---- the ladder -------------------------------------------------------------------------------

namespace {

std::vector<std::uint64_t> sorted_edges(std::vector<std::uint64_t> e, std::size_t n) {
  e.resize(n);
  std::sort(e.begin(), e.end());
  return e;
}

}  // namespace

TEST(SilhouetteLadder, LevelsDecreaseEnclosedByBoundsWithForestsThatMatchBruteForce) {
  const RawMesh holes = make_holes3(2);
  HullOptions o;
  o.target_faces = 100;
  ProgressiveHull hull = ProgressiveHull::build(holes, o);
  hull.set_level(3);
  SilhouetteLadderOptions lo;
  std::vector<double> reported;
  lo.progress = [&](double x) { reported.push_back(x); };
  const SilhouetteLadder ladder = build_silhouette_ladder(holes, hull, lo);
  EXPECT_EQ(hull.level(), 3) << "the hull's level is restored";
  ASSERT_GE(ladder.levels.size(), 4u);
  EXPECT_EQ(ladder.levels[0].hull_level, 0);
  EXPECT_EQ(ladder.levels[0].faces, holes.face_count());
  EXPECT_EQ(ladder.levels[0].deviation, 0);
  EXPECT_TRUE(ladder.levels[0].mesh.triangles.empty());
  EXPECT_TRUE(ladder.levels[0].forest.stream.empty());
  EXPECT_EQ(ladder.note, "");

  const SilhouetteMesh original_sm = make_silhouette_mesh(holes);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(ladder.centre[k], original_sm.centre[k]);
  EXPECT_EQ(ladder.radius, original_sm.radius);
  const FlatForest original_forest = flatten_forest(original_sm, build_silhouette_forest(original_sm));
  EXPECT_LE(ladder.forest_bytes(), original_forest.bytes());
  EXPECT_GT(ladder.forest_bytes(), 0u);

  const SurfaceDistance to(holes, 0, nullptr);
  const std::vector<double> devs = ladder.deviations();
  ASSERT_EQ(devs.size(), ladder.levels.size());
  for (std::size_t k = 1; k < ladder.levels.size(); ++k) {
    const SilhouetteLevel& l = ladder.levels[k];
    const SilhouetteLevel& prev = ladder.levels[k - 1];
    SCOPED_TRACE("level " + std::to_string(k));
    EXPECT_GT(l.hull_level, prev.hull_level);
    EXPECT_LT(l.faces, prev.faces);
    EXPECT_LE(static_cast<double>(l.faces), lo.face_ratio * static_cast<double>(prev.faces));
    EXPECT_EQ(l.faces, hull.faces_at_level(l.hull_level));
    EXPECT_EQ(l.mesh.face_count(), l.faces);
    EXPECT_EQ(l.silhouette_mesh.face_count(), l.faces);
    EXPECT_GE(l.deviation, 0);
    EXPECT_EQ(devs[k], l.deviation);
    EXPECT_LE(brute_force_max(l.mesh, to, 8), l.deviation);
    // Coarser levels enclose finer ones: their deviation from the original does not shrink
    // (beyond the bound's own tolerance).
    EXPECT_GE(l.deviation, prev.deviation / (1 + lo.deviation_tolerance) - 1e-9);
    EXPECT_GT(l.forest.nodes, 0u);
    EXPECT_EQ(l.forest.edges, l.silhouette_mesh.edge_count());

    BruteForceSilhouette brute(l.silhouette_mesh);
    const std::vector<double> eyes = random_view_eyes(ladder.centre, ladder.radius, 64, 11 + k);
    std::vector<std::uint64_t> a(l.silhouette_mesh.edge_count()), b(a.size());
    for (std::size_t v = 0; v < 64; ++v) {
      float eye[3];
      eye_to_local(l.silhouette_mesh, &eyes[3 * v], eye);
      const std::size_t na = extract_silhouette(l.forest, eye, a.data());
      const std::size_t nb = brute.extract(eye, b.data());
      ASSERT_EQ(sorted_edges(a, na), sorted_edges(b, nb)) << "view " << v;
    }
  }
  ASSERT_FALSE(reported.empty());
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_GE(reported.front(), 0);
  EXPECT_EQ(reported.back(), 1);
}

TEST(SilhouetteLadder, TheKnotsSequenceStoppingEarlyGivesAShorterLadderWithANote) {
  const RawMesh knot = make_torus_knot(120, 12);
  HullOptions o;  // as far as it goes
  ProgressiveHull hull = ProgressiveHull::build(knot, o);
  const std::size_t end = hull.faces_at_level(hull.max_level());
  SilhouetteLadderOptions lo;
  lo.coarsest_faces = 4;
  const SilhouetteLadder ladder = build_silhouette_ladder(knot, hull, lo);
  ASSERT_GT(end, 8u) << "the knot's outer sequence went too far for this test";
  // As far as asked, ratio 1/2 down to 4 faces would give this many levels:
  std::size_t asked = 1;
  for (std::size_t f = knot.face_count(); f / 2 >= 4; f /= 2) ++asked;
  EXPECT_LT(ladder.levels.size(), asked);
  EXPECT_GE(ladder.levels.back().faces, end);
  EXPECT_NE(ladder.note.find("the outer sequence stops at " + std::to_string(end) + " faces"), std::string::npos)
      << ladder.note;
  EXPECT_NE(ladder.note.find(std::to_string(ladder.levels.size()) + " levels"), std::string::npos) << ladder.note;
  EXPECT_EQ(ladder.note.find('\n'), std::string::npos);

  // Without a floor asked, the sequence's end is no shortfall.
  lo.coarsest_faces = 0;
  const SilhouetteLadder unbounded = build_silhouette_ladder(knot, hull, lo);
  EXPECT_EQ(unbounded.levels.size(), ladder.levels.size());
  EXPECT_EQ(unbounded.note, "");

  // The original alone: the floor is above the first step.
  lo.coarsest_faces = knot.face_count() - 1;
  const SilhouetteLadder alone = build_silhouette_ladder(knot, hull, lo);
  EXPECT_EQ(alone.levels.size(), 1u);
  EXPECT_NE(alone.note.find("the original alone"), std::string::npos) << alone.note;
  EXPECT_EQ(alone.forest_bytes(), 0u);
}

TEST(SilhouetteLadder, RefusesBadOptionsAndCancels) {
  const RawMesh sphere = make_icosphere(3);
  HullOptions o;
  o.target_faces = 80;
  ProgressiveHull hull = ProgressiveHull::build(sphere, o);
  for (double ratio : {0.0, 1.0, -0.5, std::nan("")}) {
    SilhouetteLadderOptions lo;
    lo.face_ratio = ratio;
    EXPECT_NE(silclip_test::message_of([&] { build_silhouette_ladder(sphere, hull, lo); }).find("face ratio"),
              std::string::npos);
  }
  SilhouetteLadderOptions bad_tolerance;
  bad_tolerance.deviation_tolerance = -1;
  EXPECT_NE(silclip_test::message_of([&] { build_silhouette_ladder(sphere, hull, bad_tolerance); }).find("tolerance"),
            std::string::npos);
  const RawMesh other = make_icosphere(2);
  EXPECT_NE(silclip_test::message_of([&] { build_silhouette_ladder(other, hull, {}); }).find("another mesh"),
            std::string::npos);

  hull.set_level(5);
  CancelFlag cancel{false};
  SilhouetteLadderOptions lo;
  lo.cancel = &cancel;
  lo.progress = [&](double x) {
    if (x > 0.3) cancel = true;
  };
  EXPECT_THROW(build_silhouette_ladder(sphere, hull, lo), Cancelled);
  EXPECT_EQ(hull.level(), 5) << "the hull's level is restored after a cancel";
}

// ---- projected_length_px ------------------------------------------------------------------------

namespace {

struct Camera {
  double eye[3], right[3], up[3], forward[3];
  double focal, width, height;
  // Pixel coordinates of p; false when behind the eye or off screen.
  bool project(const double p[3], double& x, double& y) const {
    double d[3] = {p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]};
    const double z = d[0] * forward[0] + d[1] * forward[1] + d[2] * forward[2];
    if (!(z > 0)) return false;
    x = focal * (d[0] * right[0] + d[1] * right[1] + d[2] * right[2]) / z;
    y = focal * (d[0] * up[0] + d[1] * up[1] + d[2] * up[2]) / z;
    return std::fabs(x) <= width / 2 && std::fabs(y) <= height / 2;
  }
};

void normalise(double v[3]) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int k = 0; k < 3; ++k) v[k] /= l;
}
void cross(const double a[3], const double b[3], double r[3]) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

Camera camera(const ViewForLevels& v, const double target[3], const double up_hint[3]) {
  Camera c;
  for (int k = 0; k < 3; ++k) c.eye[k] = v.eye[k], c.forward[k] = target[k] - v.eye[k];
  normalise(c.forward);
  cross(c.forward, up_hint, c.right);
  normalise(c.right);
  cross(c.right, c.forward, c.up);
  c.height = v.height;
  c.width = v.width;
  c.focal = 0.5 * v.height / std::tan(0.5 * v.fov_y_deg * M_PI / 180);
  return c;
}

}  // namespace

TEST(ProjectedLength, NoShortSegmentWithinReachProjectsLongerThanTheBound) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const double centre[3] = {0.3, -0.2, 0.1};
  std::size_t checked = 0;
  double largest_ratio = 0;
  for (int view = 0; view < 200; ++view) {
    ViewForLevels v;
    v.fov_y_deg = 10 + 80 * (0.5 + 0.5 * u(rng));
    v.width = 200 + static_cast<int>(900 * (0.5 + 0.5 * u(rng)));
    v.height = 200 + static_cast<int>(900 * (0.5 + 0.5 * u(rng)));
    const double reach = 0.5 + 0.5 * (0.5 + 0.5 * u(rng));
    double dir[3] = {u(rng), u(rng), u(rng)};
    normalise(dir);
    const double distance = reach * (1.05 + 5 * (0.5 + 0.5 * u(rng)));
    for (int k = 0; k < 3; ++k) v.eye[k] = centre[k] + distance * dir[k];
    // Looking at a point of the ball, not necessarily its centre.
    double target[3];
    for (int k = 0; k < 3; ++k) target[k] = centre[k] + 0.7 * reach * u(rng);
    const double up_hint[3] = {u(rng), u(rng), u(rng)};
    const Camera cam = camera(v, target, up_hint);
    const double length = 1e-3 * reach;
    const double bound = projected_length_px(v, centre, reach, length);
    ASSERT_TRUE(std::isfinite(bound));
    for (int s = 0; s < 2000; ++s) {
      double p[3], q[3], d[3] = {u(rng), u(rng), u(rng)};
      normalise(d);
      double r;
      do {
        for (int k = 0; k < 3; ++k) p[k] = u(rng);
        r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      } while (r > 1);
      for (int k = 0; k < 3; ++k) p[k] = centre[k] + reach * p[k], q[k] = p[k] + length * d[k];
      const double qr = std::sqrt((q[0] - centre[0]) * (q[0] - centre[0]) + (q[1] - centre[1]) * (q[1] - centre[1]) +
                                  (q[2] - centre[2]) * (q[2] - centre[2]));
      if (qr > reach) continue;
      double px, py, qx, qy;
      if (!cam.project(p, px, py) || !cam.project(q, qx, qy)) continue;
      const double projected = std::hypot(qx - px, qy - py);
      ++checked;
      largest_ratio = std::max(largest_ratio, projected / bound);
      ASSERT_LE(projected, bound * (1 + 1e-9)) << "view " << view << " sample " << s;
    }
  }
  EXPECT_GT(checked, 50000u);
  EXPECT_GT(largest_ratio, 0.2) << "the bound is far looser than any segment";
}

TEST(ProjectedLength, IsReachedAtTheNearestPointInTheScreensCorner) {
  // The ball's nearest point to the eye seen in the corner of the screen, a segment there
  // perpendicular to the ray, in the image's diagonal direction: the bound is attained.
  ViewForLevels v;
  v.width = 1600;
  v.height = 900;
  v.fov_y_deg = 50;
  const double centre[3] = {0, 0, 0}, reach = 1;
  v.eye[0] = 0, v.eye[1] = 0, v.eye[2] = 4;
  const double t = std::tan(0.5 * v.fov_y_deg * M_PI / 180), aspect = 1600.0 / 900;
  // Camera axes: forward rotated so that the ray to the ball's nearest point (0, 0, 3) leaves
  // through the corner (x, y) = (t·aspect, t) in the camera frame.
  const double corner[3] = {t * aspect, t, 1};  // direction in camera coordinates
  double c[3] = {corner[0], corner[1], corner[2]};
  normalise(c);
  // Build a frame whose forward f satisfies: ray (0, 0, −1) has camera coordinates c.
  // Take right = e1 rotated, via Rodrigues from c to the z axis.
  const double ray[3] = {0, 0, -1};
  // rotation R with R·ray_cam = ray_world where ray_cam = c: pick orthonormal basis.
  double a1[3] = {1, 0, 0}, a2[3];
  cross(c, a1, a2);
  normalise(a2);
  cross(a2, c, a1);  // a1 ⟂ c, a2 ⟂ c
  double b1[3] = {1, 0, 0}, b2[3];
  cross(ray, b1, b2);
  normalise(b2);
  cross(b2, ray, b1);
  // camera basis vectors (e_x, e_y, e_z) in world: e_j = Σ_i R_ij; R maps c→ray, a1→b1, a2→b2.
  Camera cam;
  for (int k = 0; k < 3; ++k) cam.eye[k] = v.eye[k];
  const double* from[3] = {c, a1, a2};
  const double* to[3] = {ray, b1, b2};
  double axes[3][3] = {};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) axes[j][k] += from[i][j] * to[i][k];
  for (int k = 0; k < 3; ++k) cam.right[k] = axes[0][k], cam.up[k] = axes[1][k], cam.forward[k] = axes[2][k];
  cam.width = v.width;
  cam.height = v.height;
  cam.focal = 0.5 * v.height / t;
  const double length = 1e-6;
  const double bound = projected_length_px(v, centre, reach, length);
  // The segment through (0, 0, 1) inside the ball, perpendicular to the ray: the corner moves
  // along the diagonal when it moves along the camera's (a1 image) direction projected.
  double best = 0;
  for (int i = 0; i < 360; ++i) {
    const double ang = i * M_PI / 180;
    double d[3];
    for (int k = 0; k < 3; ++k) d[k] = std::cos(ang) * b1[k] + std::sin(ang) * b2[k];
    double p[3] = {0, 0, 1 - 1e-9}, q[3];
    for (int k = 0; k < 3; ++k) q[k] = p[k] - 0.5 * length * d[k], p[k] += 0.5 * length * d[k];
    double px, py, qx, qy;
    // The corner itself is on the screen's edge: test the projection without the screen limit.
    Camera wide = cam;
    wide.width = wide.height = 1e9;
    ASSERT_TRUE(wide.project(p, px, py) && wide.project(q, qx, qy));
    best = std::max(best, std::hypot(qx - px, qy - py));
  }
  EXPECT_LE(best, bound * (1 + 1e-6));
  EXPECT_GE(best, 0.99 * bound);
  // Degenerate views.
  ViewForLevels inside;
  inside.eye[0] = 0.5, inside.eye[1] = 0, inside.eye[2] = 0;
  EXPECT_TRUE(std::isinf(projected_length_px(inside, centre, 1, 1e-3)));
}

// ---- LevelChooser ---------------------------------------------------------------------------------

TEST(LevelChooser, RefusesBadTolerances) {
  for (double tau : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity(), 1e9}) {
    const std::string m = silclip_test::message_of([&] { LevelChooser c(tau, 1000); });
    EXPECT_NE(m.find("tau"), std::string::npos) << tau << ": " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
  for (double interior : {0.1, std::nan(""), 2000.0, std::numeric_limits<double>::infinity()})
    EXPECT_NE(silclip_test::message_of([&] { LevelChooser c(0.5, interior); }).find("interior"), std::string::npos)
        << interior;
  for (double h : {-0.1, 1.0, std::nan("")})
    EXPECT_NE(silclip_test::message_of([&] { LevelChooser c(0.5, 4, h); }).find("hysteresis"), std::string::npos) << h;
  EXPECT_EQ(silclip_test::message_of([] { LevelChooser c(0.5, 4, 0.2); }), "<no InputError>");
}

namespace {

const std::vector<double> kDeviations = {0, 0.001, 0.004, 0.016, 0.064, 0.25};

ViewForLevels at_distance(double d) {
  ViewForLevels v;
  v.eye[0] = 0, v.eye[1] = 0, v.eye[2] = d;
  return v;
}

}  // namespace

TEST(LevelChooser, FarIsCoarseNearIsTheOriginalInsideIsNear) {
  const double centre[3] = {0, 0, 0};
  LevelChooser chooser;
  const LevelChoice far = chooser.choose(at_distance(1e5), centre, 1, kDeviations);
  EXPECT_EQ(far.silhouette, kDeviations.size() - 1);
  EXPECT_EQ(far.hull, kDeviations.size() - 1);
  EXPECT_FALSE(far.near);
  chooser.reset();
  const LevelChoice close = chooser.choose(at_distance(1.2), centre, 1, kDeviations);
  EXPECT_EQ(close.silhouette, 0u);
  EXPECT_FALSE(close.near);
  EXPECT_EQ(close.silhouette_error_px, 0);
  EXPECT_LE(close.hull_error_px, chooser.tau_interior_px());
  const LevelChoice inside = chooser.choose(at_distance(0.9), centre, 1, kDeviations);
  EXPECT_TRUE(inside.near);
  EXPECT_EQ(inside.silhouette, 0u);
  EXPECT_EQ(inside.hull, 0u);
  // A tiny τ gives the original whatever the distance.
  LevelChooser strict(1e-9, 1e-9, 0);
  EXPECT_EQ(strict.choose(at_distance(1e5), centre, 1, kDeviations).silhouette, 0u);
  // max_hull caps both.
  chooser.reset();
  const LevelChoice capped = chooser.choose(at_distance(1e5), centre, 1, kDeviations, 2);
  EXPECT_EQ(capped.hull, 2u);
  EXPECT_LE(capped.silhouette, capped.hull);
  // Empty ladder: the original.
  EXPECT_EQ(chooser.choose(at_distance(10), centre, 1, {}).silhouette, 0u);
}

TEST(LevelChooser, HullNeverFinerThanSilhouetteAndErrorsWithinTau) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const double centre[3] = {0.1, 0.2, 0.3};
  LevelChooser chooser(0.5, 4, 0.2);
  for (int i = 0; i < 5000; ++i) {
    ViewForLevels v;
    const double d = 1 + std::pow(10.0, 4 * u(rng) - 1);
    v.eye[0] = centre[0], v.eye[1] = centre[1], v.eye[2] = centre[2] + d;
    v.fov_y_deg = 20 + 60 * u(rng);
    v.width = 300 + static_cast<int>(1500 * u(rng));
    v.height = 300 + static_cast<int>(1000 * u(rng));
    const std::size_t max_hull = static_cast<std::size_t>(u(rng) * 7);
    const LevelChoice c = chooser.choose(v, centre, 1, kDeviations, max_hull);
    ASSERT_LE(c.silhouette, c.hull);
    ASSERT_LE(c.hull, std::min(max_hull, kDeviations.size() - 1));
    ASSERT_LE(c.silhouette_error_px, chooser.tau_px());
    ASSERT_LE(c.hull_error_px, chooser.tau_interior_px());
    ASSERT_EQ(c.silhouette_error_px, projected_length_px(v, centre, 1 + kDeviations[c.silhouette], kDeviations[c.silhouette]));
  }
}

namespace {

// Switches of the silhouette or hull level over a dolly; every choice's errors checked.
std::size_t dolly_switches(LevelChooser& chooser, const std::vector<double>& distances) {
  const double centre[3] = {0, 0, 0};
  std::size_t switches = 0;
  LevelChoice last;
  bool first = true;
  for (double d : distances) {
    const LevelChoice c = chooser.choose(at_distance(d), centre, 1, kDeviations);
    EXPECT_LE(c.silhouette_error_px, chooser.tau_px());
    EXPECT_LE(c.hull_error_px, chooser.tau_interior_px());
    if (!first && (c.silhouette != last.silhouette || c.hull != last.hull)) ++switches;
    first = false;
    last = c;
  }
  return switches;
}

}  // namespace

TEST(LevelChooser, HysteresisStopsFlickerAcrossAThreshold) {
  // The distance where level 3 reaches τ = 0.5 px: f·dev / ((d − R − dev)·cos²φ) = τ.
  const ViewForLevels v = at_distance(10);
  const double t = std::tan(0.5 * v.fov_y_deg * M_PI / 180);
  const double f = 0.5 * v.height / t, cos2 = 1 / (1 + t * t * 2);
  const double dev = kDeviations[3];
  const double threshold = 1 + dev + f * dev / (0.5 * cos2);
  // Jitter of ±3 % about it, as a hand on a slow dolly gives.
  std::vector<double> jitter;
  for (int i = 0; i < 400; ++i) jitter.push_back(threshold * (1 + 0.03 * std::sin(0.7 * i)));
  LevelChooser steady(0.5, 4, 0.2), flicker(0.5, 4, 0);
  const std::size_t with = dolly_switches(steady, jitter);
  const std::size_t without = dolly_switches(flicker, jitter);
  EXPECT_LE(with, 1u);
  EXPECT_GT(without, 50u) << "without hysteresis the jitter should flicker";

  // A slow dolly out to far and back, twice: each level boundary crossed once each way.
  std::vector<double> sweep;
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i <= 2000; ++i) sweep.push_back(1.01 * std::pow(1e5, i / 2000.0));
    for (int i = 2000; i >= 0; --i) sweep.push_back(1.01 * std::pow(1e5, i / 2000.0));
  }
  LevelChooser again(0.5, 4, 0.2);
  const std::size_t swept = dolly_switches(again, sweep);
  // 5 silhouette boundaries and 5 hull ones, each way, per pass (some may coincide).
  EXPECT_LE(swept, 2u * 2u * 10u);
  EXPECT_GE(swept, 2u * 2u * 5u);
}
