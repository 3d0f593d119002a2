// Tests for hull/nesting_inspection (with hull/violation_regions and hull/one_sided_distance):
// verdicts, the wrong side per vertex, the violation regions and where they are, the distances
// against brute force, and the same answers at scales 1e-4 and 1e4 and 1e6 from the origin.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <limits>
#include <vector>

#include "core/input_error.h"
#include "geom/point_triangle.h"
#include "hull/nesting_check.h"
#include "hull/nesting_inspection.h"
#include "hull/one_sided_distance.h"
#include "hull/progressive_hull.h"
#include "mesh/builtin_models.h"
#include "mesh/mesh_measures.h"

namespace {

using silclip::HullSide;
using silclip::inspect_nesting;
using silclip::NestingInspection;
using silclip::RawMesh;

const RawMesh& sphere() {
  static const RawMesh m = silclip::make_icosphere(3);  // 1,280 faces on the unit sphere
  return m;
}
const RawMesh& outer_hull() {
  static const RawMesh h = silclip::outer_hull_mesh(sphere(), 200);
  return h;
}
const RawMesh& inner_hull() {
  static const RawMesh h = [] {
    silclip::HullOptions o;
    o.target_faces = 200;
    o.outer = false;
    o.inner = true;
    silclip::ProgressiveHull p = silclip::ProgressiveHull::build(sphere(), o);
    p.set_level(p.level_for_faces(200, true));
    return p.mesh();
  }();
  return h;
}

std::array<double, 3> centroid(const RawMesh& m) {
  std::array<double, 3> c{0, 0, 0};
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) c[k] += m.positions[3 * v + k];
  for (int k = 0; k < 3; ++k) c[k] /= static_cast<double>(m.vertex_count());
  return c;
}

RawMesh scaled_about_centroid(const RawMesh& m, double s) {
  RawMesh out = m;
  const auto c = centroid(m);
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) out.positions[3 * v + k] = c[k] + s * (m.positions[3 * v + k] - c[k]);
  return out;
}

// The hull's vertex farthest along +x, moved to 70 % of its distance from the centre: a dent.
RawMesh pushed_in(const RawMesh& hull, std::size_t* which) {
  RawMesh out = hull;
  std::size_t best = 0;
  for (std::size_t v = 1; v < hull.vertex_count(); ++v)
    if (hull.positions[3 * v] > hull.positions[3 * best]) best = v;
  for (int k = 0; k < 3; ++k) out.positions[3 * best + k] *= 0.7;
  *which = best;
  return out;
}

struct Map {
  double scale = 1, offset = 0;
};
RawMesh mapped(const RawMesh& m, const Map& map) {
  RawMesh out = m;
  for (std::size_t i = 0; i < out.positions.size(); ++i)
    out.positions[i] = out.positions[i] * map.scale + (i % 3 == 1 ? -map.offset : map.offset);
  return out;
}

double distance(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The distance from q to the surface of m over every face.
double brute_distance(const RawMesh& m, const double* q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const double* A = &m.positions[3 * std::size_t{m.triangles[3 * f]}];
    const double* B = &m.positions[3 * std::size_t{m.triangles[3 * f + 1]}];
    const double* C = &m.positions[3 * std::size_t{m.triangles[3 * f + 2]}];
    best = std::min(best, silclip::point_triangle_distance2(A, B, C, q));
  }
  return std::sqrt(best);
}

TEST(NestingInspection, ABuiltOuterHullIsNested) {
  const NestingInspection n = inspect_nesting(sphere(), outer_hull(), HullSide::kOuter);
  EXPECT_TRUE(n.nested()) << n.report.message();
  EXPECT_EQ(n.vertices_wrong_side, 0u);
  EXPECT_EQ(n.hull_vertices_wrong_side, 0u);
  EXPECT_EQ(n.edges_crossing, 0u);
  EXPECT_TRUE(n.regions.empty());
  EXPECT_EQ(n.max_excursion, 0);
  EXPECT_EQ(n.self_intersections, 0u);
  EXPECT_GT(n.max_gap, 0);
  EXPECT_GT(n.max_gap, n.mean_gap);
  EXPECT_GT(n.mean_gap, 0);
  EXPECT_LT(n.max_gap_rel, 0.1);
  EXPECT_GT(n.volume_ratio, 1);
  EXPECT_EQ(n.original_wrong_side.size(), sphere().vertex_count());
  EXPECT_EQ(n.hull_vertex_distance.size(), outer_hull().vertex_count());
  EXPECT_EQ(n.face_region.size(), sphere().face_count());
}

TEST(NestingInspection, ABuiltInnerHullIsNested) {
  const NestingInspection n = inspect_nesting(sphere(), inner_hull(), HullSide::kInner);
  EXPECT_TRUE(n.nested()) << n.report.message();
  EXPECT_EQ(n.vertices_wrong_side, 0u);
  EXPECT_TRUE(n.regions.empty());
  EXPECT_LT(n.volume_ratio, 1);
  EXPECT_GT(n.max_gap, 0);
}

TEST(NestingInspection, AShrunkHullHasRegionsWhereTheOriginalPokesOut) {
  const RawMesh shrunk = scaled_about_centroid(outer_hull(), 0.98);
  const NestingInspection n = inspect_nesting(sphere(), shrunk, HullSide::kOuter);
  EXPECT_FALSE(n.nested());
  ASSERT_FALSE(n.regions.empty());
  EXPECT_GT(n.vertices_wrong_side, 0u);
  EXPECT_GT(n.max_excursion, 0);
  EXPECT_LT(n.max_excursion, 0.05);  // at most the 2 % the hull was shrunk by, plus its gap
  for (std::size_t i = 1; i < n.regions.size(); ++i)  // largest first
    EXPECT_GE(n.regions[i - 1].max_excursion, n.regions[i].max_excursion);
  for (const auto& g : n.regions) {
    EXPECT_GT(g.faces.size(), 0u);
    EXPECT_GT(g.area, 0);
    EXPECT_NEAR(g.max_excursion_rel, g.max_excursion / n.diagonal, 1e-15);
    // Each region's point lies on the original, and is at its excursion from the hull.
    EXPECT_LT(brute_distance(sphere(), g.point), 1e-12);
    EXPECT_NEAR(brute_distance(shrunk, g.point), g.max_excursion, 1e-12);
  }
  // Every wrong-side vertex's faces are in a region.
  for (std::size_t f = 0; f < sphere().face_count(); ++f)
    for (int c = 0; c < 3; ++c)
      if (n.original_wrong_side[sphere().triangles[3 * f + c]]) {
        EXPECT_GE(n.face_region[f], 0);
      }
  double area = 0;
  for (const auto& g : n.regions) area += g.area;
  EXPECT_LE(area, silclip::surface_area(sphere()) * (1 + 1e-12));
}

TEST(NestingInspection, OneVertexPushedInsideMakesExactlyOneRegionThere) {
  std::size_t v = 0;
  const RawMesh dented = pushed_in(outer_hull(), &v);
  const NestingInspection n = inspect_nesting(sphere(), dented, HullSide::kOuter);
  EXPECT_FALSE(n.nested());
  ASSERT_EQ(n.regions.size(), 1u);
  // Where the dent is: the original's point sticking out farthest lies near the vertex's old
  // place (the unit sphere around it), and is as far from the dented hull as reported.
  const double* old_place = &outer_hull().positions[3 * v];
  EXPECT_LT(distance(n.regions[0].point, old_place), 0.3);
  EXPECT_GT(n.regions[0].max_excursion, 0.1);
  EXPECT_LT(brute_distance(sphere(), n.regions[0].point), 1e-12);
  EXPECT_NEAR(brute_distance(dented, n.regions[0].point), n.regions[0].max_excursion, 1e-12);
  EXPECT_EQ(n.hull_vertices_wrong_side, 1u);  // the pushed vertex, inside the sphere
  EXPECT_EQ(n.hull_wrong_side[v], 1u);
}

TEST(NestingInspection, AHullGivenAsTheOtherSideIsNotNested) {
  const NestingInspection inner_as_outer = inspect_nesting(sphere(), inner_hull(), HullSide::kOuter);
  EXPECT_FALSE(inner_as_outer.nested());
  EXPECT_GT(inner_as_outer.vertices_wrong_side, 0u);
  EXPECT_FALSE(inner_as_outer.regions.empty());
  const NestingInspection outer_as_inner = inspect_nesting(sphere(), outer_hull(), HullSide::kInner);
  EXPECT_FALSE(outer_as_inner.nested());
  EXPECT_GT(outer_as_inner.vertices_wrong_side, 0u);
  EXPECT_FALSE(outer_as_inner.regions.empty());
}

TEST(NestingInspection, AHullAwayFromTheOriginalIsNotNested) {
  RawMesh away = outer_hull();
  for (std::size_t v = 0; v < away.vertex_count(); ++v) away.positions[3 * v] += 10;
  const NestingInspection n = inspect_nesting(sphere(), away, HullSide::kOuter);
  EXPECT_FALSE(n.nested());
  EXPECT_EQ(n.vertices_wrong_side, sphere().vertex_count());
  ASSERT_EQ(n.regions.size(), 1u);
  EXPECT_EQ(n.regions[0].faces.size(), sphere().face_count());
  EXPECT_GT(n.max_excursion, 7);
}

TEST(NestingInspection, NothingDependsOnTheThreadCount) {
  const RawMesh shrunk = scaled_about_centroid(outer_hull(), 0.98);
  silclip::InspectionOptions one;
  one.threads = 1;
  const NestingInspection a = inspect_nesting(sphere(), shrunk, HullSide::kOuter, one);
  const NestingInspection b = inspect_nesting(sphere(), shrunk, HullSide::kOuter);
  EXPECT_EQ(a.report.message(), b.report.message());
  EXPECT_EQ(a.original_wrong_side, b.original_wrong_side);
  EXPECT_EQ(a.hull_wrong_side, b.hull_wrong_side);
  EXPECT_EQ(a.face_region, b.face_region);
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (std::size_t i = 0; i < a.regions.size(); ++i) {
    EXPECT_EQ(a.regions[i].max_excursion, b.regions[i].max_excursion);
    EXPECT_EQ(a.regions[i].area, b.regions[i].area);
  }
  EXPECT_EQ(a.max_gap, b.max_gap);
  EXPECT_EQ(a.mean_gap, b.mean_gap);
  EXPECT_EQ(a.hull_vertex_distance, b.hull_vertex_distance);
}

TEST(NestingInspection, TheDetailAgreesWithTheReport) {
  const RawMesh shrunk = scaled_about_centroid(outer_hull(), 0.98);
  silclip::NestingDetail d;
  const silclip::NestingReport with = silclip::check_enclosure(shrunk, sphere(), {}, &d);
  const silclip::NestingReport without = silclip::check_enclosure(shrunk, sphere());
  EXPECT_EQ(with.message(), without.message());
  ASSERT_EQ(d.vertex_side.size(), sphere().vertex_count());
  std::size_t outside = 0;
  for (std::uint8_t s : d.vertex_side) outside += s == silclip::NestingDetail::kOutside;
  EXPECT_LE(outside, with.points_outside);
  EXPECT_GT(outside, 0u);
  EXPECT_EQ(d.inner_crossings.size(), with.edges_crossing);
  EXPECT_EQ(d.outer_crossings.size(), with.outer_edges_crossing);
  if (!d.inner_crossings.empty()) {
    EXPECT_EQ(d.inner_crossings[0].a, with.first_crossing.a);
    EXPECT_EQ(d.inner_crossings[0].b, with.first_crossing.b);
  }
}

// The same verdicts, counts and relative figures at 1e-4 and 1e4 and 1e6 from the origin. A
// built hull touches the original (its vertices lie on the hull's faces), and mapping the
// coordinates rounds them by up to ~1e-10 of the model there, off the faces either way; so a
// built hull is built again from the mapped sphere (nested at every map), and the hulls compared
// figure by figure keep a margin of 1 % from the original away from their defects.
TEST(NestingInspection, ScaleAndOffsetChangeNothing) {
  const RawMesh loose_outer = scaled_about_centroid(outer_hull(), 1.01);
  const RawMesh loose_inner = scaled_about_centroid(inner_hull(), 0.99);
  std::size_t v = 0;
  const RawMesh dented = pushed_in(loose_outer, &v);
  const RawMesh shrunk = scaled_about_centroid(outer_hull(), 0.98);
  struct Case {
    const RawMesh* hull;
    HullSide side;
  } cases[] = {{&loose_outer, HullSide::kOuter}, {&shrunk, HullSide::kOuter}, {&dented, HullSide::kOuter},
               {&loose_inner, HullSide::kInner}, {&loose_inner, HullSide::kOuter}, {&loose_outer, HullSide::kInner}};
  const Map maps[] = {Map{1e-4, 0}, Map{1e4, 0}, Map{1, 1e6}, Map{1e-4, 1e6}, Map{1e4, 1e6}};
  for (const Case& c : cases) {
    const NestingInspection base = inspect_nesting(sphere(), *c.hull, c.side);
    for (const Map map : maps) {
      SCOPED_TRACE("scale " + std::to_string(map.scale) + " offset " + std::to_string(map.offset));
      const NestingInspection n = inspect_nesting(mapped(sphere(), map), mapped(*c.hull, map), c.side);
      // The map's own rounding of the coordinates, relative to the diagonal (~2 x scale), with
      // room for the few roundings of a distance: 2e-5 at scale 1e-4 at 1e6, 1e-9 at most else.
      const double tol = 1e-9 + 16 * DBL_EPSILON * (map.offset + map.scale) / (2 * map.scale);
      EXPECT_EQ(n.nested(), base.nested());
      EXPECT_EQ(n.vertices_wrong_side, base.vertices_wrong_side);
      EXPECT_EQ(n.hull_vertices_wrong_side, base.hull_vertices_wrong_side);
      ASSERT_EQ(n.regions.size(), base.regions.size());
      for (std::size_t i = 0; i < n.regions.size(); ++i) {
        EXPECT_EQ(n.regions[i].faces, base.regions[i].faces);
        EXPECT_NEAR(n.regions[i].max_excursion_rel, base.regions[i].max_excursion_rel, tol);
      }
      EXPECT_NEAR(n.max_gap_rel, base.max_gap_rel, tol);
      EXPECT_NEAR(n.mean_gap_rel, base.mean_gap_rel, tol);
      EXPECT_NEAR(n.volume_ratio, base.volume_ratio, 1e-6);
    }
  }
  EXPECT_EQ(inspect_nesting(sphere(), dented, HullSide::kOuter).regions.size(), 1u);
  for (const Map map : maps) {
    SCOPED_TRACE("built, scale " + std::to_string(map.scale) + " offset " + std::to_string(map.offset));
    const RawMesh o = mapped(sphere(), map);
    const NestingInspection outer = inspect_nesting(o, silclip::outer_hull_mesh(o, 200), HullSide::kOuter);
    EXPECT_TRUE(outer.nested()) << outer.report.message();
    EXPECT_EQ(outer.vertices_wrong_side, 0u);
    EXPECT_TRUE(outer.regions.empty());
  }
}

// The distance map against brute force (every face of the other mesh). The hierarchy's closest
// point and the brute force evaluate the same point–triangle distance, so they agree to the
// last bits where the nearest face is unique; asserted within 1e-12 of the diagonal (measured:
// 0 on these meshes).
TEST(NestingInspection, TheDistanceMapMatchesBruteForce) {
  const RawMesh original = silclip::make_icosphere(2);  // 320 faces
  const RawMesh hull = scaled_about_centroid(silclip::outer_hull_mesh(original, 60), 1.01);
  for (const Map map : {Map{1, 0}, Map{1e4, 1e6}}) {
    const RawMesh o = mapped(original, map), h = mapped(hull, map);
    const NestingInspection n = inspect_nesting(o, h, HullSide::kOuter);
    const double tol = 1e-12 * n.diagonal;
    double worst = 0;
    for (std::size_t v = 0; v < h.vertex_count(); ++v)
      worst = std::max(worst, std::fabs(n.hull_vertex_distance[v] - brute_distance(o, &h.positions[3 * v])));
    for (std::size_t v = 0; v < o.vertex_count(); ++v)
      worst = std::max(worst, std::fabs(n.original_vertex_distance[v] - brute_distance(h, &o.positions[3 * v])));
    EXPECT_LE(worst, tol);
    // max_gap is the largest over actual samples of the hull, so at most the true one-sided
    // distance, and close to a dense brute-force estimate of it (100 samples per face).
    double dense = 0;
    for (std::size_t f = 0; f < h.face_count(); ++f) {
      const double* A = &h.positions[3 * std::size_t{h.triangles[3 * f]}];
      const double* B = &h.positions[3 * std::size_t{h.triangles[3 * f + 1]}];
      const double* C = &h.positions[3 * std::size_t{h.triangles[3 * f + 2]}];
      for (int i = 0; i <= 13; ++i)
        for (int j = 0; i + j <= 13; ++j) {
          const double b = i / 13.0, c = j / 13.0;
          double q[3];
          for (int k = 0; k < 3; ++k) q[k] = A[k] + b * (B[k] - A[k]) + c * (C[k] - A[k]);
          dense = std::max(dense, brute_distance(o, q));
        }
    }
    EXPECT_LE(n.max_gap, dense * 1.02);
    EXPECT_GE(n.max_gap, dense * 0.9);
    double vmax = 0;
    for (double d : n.hull_vertex_distance) vmax = std::max(vmax, d);
    EXPECT_GE(n.max_gap, vmax);
    EXPECT_LT(n.mean_gap, n.max_gap);
  }
}

TEST(NestingInspection, SurfaceSamplesAreOnTheFace) {
  const double A[3] = {1e6, 0, 0}, B[3] = {1e6 + 1, 0, 0}, C[3] = {1e6, 1, 0};
  for (int s = 0; s < 6; ++s) {
    double q[3];
    silclip::face_sample(A, B, C, 7, 3, s, q);
    EXPECT_EQ(q[2], 0);
    EXPECT_GE(q[0] - 1e6 + 1e-9, 0);
    EXPECT_GE(q[1], 0);
    EXPECT_LE((q[0] - 1e6) + q[1], 1 + 1e-9);
  }
}

TEST(NestingInspection, AnOpenMeshIsRefused) {
  RawMesh open = outer_hull();
  open.triangles.resize(open.triangles.size() - 3);
  EXPECT_THROW(inspect_nesting(sphere(), open, HullSide::kOuter), silclip::InputError);
  EXPECT_THROW(inspect_nesting(open, sphere(), HullSide::kInner), silclip::InputError);
  EXPECT_THROW(inspect_nesting(sphere(), RawMesh{}, HullSide::kOuter), silclip::InputError);
}

}  // namespace
