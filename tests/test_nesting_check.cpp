// Tests for geom/winding_number and hull/nesting_check.
//
// Every verdict is checked at the file's own units and after maps that move the geometry far
// from the origin and change its scale (translate by 1e6, scale by 1e-4 and 1e4): the checker's
// decisions are exact or relative, so the verdicts must not change. Configurations that are
// degenerate on purpose (an edge through a reflex edge or a vertex of the other mesh, endpoints
// exactly on its faces) are built from dyadic coordinates and mapped only by exact maps (powers
// of two, translation by 2^20), since rounding would move them off their degeneracy.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "geom/robust_predicates.h"
#include "geom/winding_number.h"
#include "hull/nesting_check.h"
#include "mesh/builtin_models.h"
#include "mesh/raw_mesh.h"

namespace {

using silclip::check_enclosure;
using silclip::NestingOptions;
using silclip::NestingReport;
using silclip::RawMesh;
using V3 = std::array<double, 3>;

// ---- meshes ---------------------------------------------------------------------------------

struct Map {
  double scale = 1;
  V3 offset{0, 0, 0};
  V3 operator()(const V3& p) const {
    return {p[0] * scale + offset[0], p[1] * scale + offset[1], p[2] * scale + offset[2]};
  }
  std::string name() const {
    return "scale " + std::to_string(scale) + " offset " + std::to_string(offset[0]);
  }
};

// The maps the check's verdicts must not depend on: rounding changes the coordinates by up to
// 1e-6 of the model's size.
std::vector<Map> maps() {
  const V3 far{1e6, -1e6, 1e6};
  return {{1, {0, 0, 0}}, {1, far}, {1e-4, far}, {1e4, far}, {1e-4, {0, 0, 0}}, {1e4, {0, 0, 0}}};
}
// Maps that are exact on dyadic coordinates.
std::vector<Map> exact_maps() {
  const double big = std::ldexp(1.0, 20);
  const V3 far{big, -big, big};
  return {{1, {0, 0, 0}}, {1, far}, {std::ldexp(1.0, -14), far}, {std::ldexp(1.0, 13), far}};
}

RawMesh mapped(const RawMesh& m, const Map& map) {
  RawMesh out = m;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const V3 p = map({m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]});
    for (int k = 0; k < 3; ++k) out.positions[3 * v + k] = p[k];
  }
  return out;
}

RawMesh scaled(const RawMesh& m, double s) { return mapped(m, Map{s, {0, 0, 0}}); }

V3 position(const RawMesh& m, std::uint32_t v) {
  return {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
}

std::uint32_t add_vertex(RawMesh& m, const V3& p) {
  m.positions.insert(m.positions.end(), p.begin(), p.end());
  return static_cast<std::uint32_t>(m.vertex_count() - 1);
}

// Adds triangle (a, b, c), turned over if its normal points against `outward`.
void add_triangle(RawMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, const V3& outward) {
  const V3 A = position(m, a), B = position(m, b), C = position(m, c);
  const V3 u{B[0] - A[0], B[1] - A[1], B[2] - A[2]}, w{C[0] - A[0], C[1] - A[1], C[2] - A[2]};
  const V3 n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  if (n[0] * outward[0] + n[1] * outward[1] + n[2] * outward[2] < 0) std::swap(b, c);
  m.triangles.insert(m.triangles.end(), {a, b, c});
}

// The box [lo, hi] (per axis) in 12 triangles. Vertex x + 2y + 4z (bits: 0 low, 1 high). The
// top face's diagonal runs from (lo, lo) to (hi, hi). With `dent`, the top face is replaced by
// a fan of four triangles from the point `dent` to the top corners.
RawMesh make_cuboid(const V3& lo, const V3& hi, const V3* dent = nullptr) {
  RawMesh m;
  for (int i = 0; i < 8; ++i)
    add_vertex(m, {i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]});
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, V3 out) {
    add_triangle(m, a, b, c, out);
    add_triangle(m, a, c, d, out);
  };
  quad(0, 2, 3, 1, {0, 0, -1});
  quad(0, 1, 5, 4, {0, -1, 0});
  quad(2, 6, 7, 3, {0, 1, 0});
  quad(0, 4, 6, 2, {-1, 0, 0});
  quad(1, 3, 7, 5, {1, 0, 0});
  if (!dent) {
    quad(4, 5, 7, 6, {0, 0, 1});
  } else {
    const std::uint32_t d = add_vertex(m, *dent);
    add_triangle(m, d, 4, 5, {0, 0, 1});
    add_triangle(m, d, 5, 7, {0, 0, 1});
    add_triangle(m, d, 7, 6, {0, 0, 1});
    add_triangle(m, d, 6, 4, {0, 0, 1});
  }
  return m;
}

// The cube [lo, hi]^3: make_cuboid.
RawMesh make_box(double lo, double hi, const V3* dent = nullptr) { return make_cuboid({lo, lo, lo}, {hi, hi, hi}, dent); }

RawMesh make_tetrahedron(const V3& a, const V3& b, const V3& c, const V3& d) {
  RawMesh m;
  for (const V3& p : {a, b, c, d}) add_vertex(m, p);
  const V3 centre{(a[0] + b[0] + c[0] + d[0]) / 4, (a[1] + b[1] + c[1] + d[1]) / 4,
                  (a[2] + b[2] + c[2] + d[2]) / 4};
  const std::uint32_t faces[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  for (const auto& f : faces) {
    V3 out{};
    for (int k = 0; k < 3; ++k)
      out[k] = (m.positions[3 * f[0] + k] + m.positions[3 * f[1] + k] + m.positions[3 * f[2] + k]) / 3 -
               centre[k];
    add_triangle(m, f[0], f[1], f[2], out);
  }
  return m;
}

RawMesh sphere(int level = 2) { return silclip::make_icosphere(level); }

double winding(const RawMesh& m, const V3& q, bool* near = nullptr) {
  return silclip::winding_number(m.positions.data(), m.triangles.data(), m.face_count(), q.data(),
                                 near);
}

using Winding = NestingOptions::Winding;
const Winding kModes[] = {Winding::kGeneralized, Winding::kExact};
std::string mode_name(Winding w) { return w == Winding::kExact ? "exact winding" : "generalised winding"; }

// body(map, o) for every map and winding mode, o being `options` with that mode; traced by both.
template <class Body>
void for_each_map_and_mode(NestingOptions options, Body&& body) {
  for (const Winding mode : kModes)
    for (const Map& map : maps()) {
      SCOPED_TRACE(map.name() + ", " + mode_name(mode));
      options.winding = mode;
      body(map, static_cast<const NestingOptions&>(options));
    }
}

NestingOptions points_only_vertices(Winding w = Winding::kAuto) {
  NestingOptions o;
  o.test_face_centroids = false;
  o.winding = w;
  return o;
}

// ---- winding numbers ------------------------------------------------------------------------

TEST(WindingNumber, CubeInsideOutsideAndOnAFaceAtAnyScale) {
  for (const Map& map : maps()) {
    SCOPED_TRACE(map.name());
    const RawMesh cube = mapped(make_box(-1, 1), map);
    bool near = false;
    EXPECT_NEAR(winding(cube, map({0.1, 0.2, -0.3}), &near), 1.0, 1e-9);
    EXPECT_FALSE(near);
    EXPECT_NEAR(winding(cube, map({3, 0.2, -0.3}), &near), 0.0, 1e-9);
    EXPECT_NEAR(winding(cube, map({0.999, 0.5, 0.5}), &near), 1.0, 1e-6);
    EXPECT_NEAR(winding(cube, map({1.001, 0.5, 0.5}), &near), 0.0, 1e-6);
    EXPECT_FALSE(near);
    // Exactly on the face x = +1 (the mapped coordinate of vertex 1), off its diagonal.
    V3 on = map({1, 0.3, -0.6});
    on[0] = cube.positions[3 * 1];
    EXPECT_NEAR(winding(cube, on, &near), 0.5, 1e-9);
    EXPECT_TRUE(near);
    // On the top face, and at a corner (interior solid angle 1/8 of the sphere).
    near = false;
    V3 top = map({-0.25, 0.5, 1});
    top[2] = cube.positions[3 * 7 + 2];
    EXPECT_NEAR(winding(cube, top, &near), 0.5, 1e-9);
    EXPECT_TRUE(near);
    near = false;
    EXPECT_NEAR(winding(cube, position(cube, 7), &near), 0.125, 1e-9);
    EXPECT_TRUE(near);
  }
}

TEST(WindingNumber, SphereHierarchyMatchesBruteForceAtAnyScale) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (const Map& map : maps()) {
    SCOPED_TRACE(map.name());
    const RawMesh s = mapped(sphere(3), map);
    std::vector<double> q;
    std::vector<double> expected;
    for (int i = 0; i < 1000; ++i) {
      const V3 p{u(rng), u(rng), u(rng)};
      const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      if (r > 0.95 && r < 1.05) continue;  // the tessellation lies between 0.98 and 1
      const V3 m = map(p);
      q.insert(q.end(), m.begin(), m.end());
      expected.push_back(r < 1 ? 1.0 : 0.0);
    }
    const std::size_t n = expected.size();
    std::vector<double> tree(n), brute(n), serial(n);
    std::vector<std::uint8_t> near(n);
    silclip::WindingNumberOptions o;
    silclip::winding_numbers(s.positions.data(), s.triangles.data(), s.face_count(), q.data(), n,
                             tree.data(), near.data(), o);
    o.hierarchical = false;
    silclip::winding_numbers(s.positions.data(), s.triangles.data(), s.face_count(), q.data(), n,
                             brute.data(), nullptr, o);
    o.hierarchical = true;
    o.threads = 1;
    silclip::winding_numbers(s.positions.data(), s.triangles.data(), s.face_count(), q.data(), n,
                             serial.data(), nullptr, o);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_NEAR(tree[i], expected[i], 1e-9) << i;
      ASSERT_NEAR(brute[i], expected[i], 1e-9) << i;
      ASSERT_EQ(tree[i], serial[i]) << "thread count changed the result";
      ASSERT_EQ(near[i], 0);
    }
    // Points on the surface: vertices are flagged and see their interior solid angle (< 1/2
    // at the convex corners of an icosphere), face points 1/2.
    std::vector<std::uint8_t> near_v(s.vertex_count());
    std::vector<double> wv(s.vertex_count());
    silclip::winding_numbers(s.positions.data(), s.triangles.data(), s.face_count(),
                             s.positions.data(), s.vertex_count(), wv.data(), near_v.data());
    for (std::size_t v = 0; v < s.vertex_count(); ++v) {
      ASSERT_EQ(near_v[v], 1);
      ASSERT_GT(wv[v], 0.45);
      ASSERT_LT(wv[v], 0.5);
    }
  }
}

// ---- nesting -------------------------------------------------------------------------------

TEST(NestingCheck, CubeEnclosesASmallerCube) {
  for (const Map& map : maps()) {
    SCOPED_TRACE(map.name());
    const RawMesh big = mapped(make_box(-1, 1), map), small = mapped(make_box(-0.5, 0.25), map);
    const NestingReport r = check_enclosure(big, small);
    EXPECT_TRUE(r.nested()) << r.message();
    EXPECT_TRUE(r.outer_closed);
    EXPECT_TRUE(r.inner_closed);
    EXPECT_TRUE(r.exact_winding);  // the default for a closed outer mesh
    EXPECT_EQ(r.points_tested, 8u + 12u);
    EXPECT_EQ(r.edges_tested, 18u);
    EXPECT_EQ(r.outer_edges_tested, 18u);
    EXPECT_GE(r.min_winding, 1 - 1e-9);
    const NestingReport back = check_enclosure(small, big);
    EXPECT_FALSE(back.nested());
    EXPECT_EQ(back.points_outside, back.points_tested);
    EXPECT_EQ(back.first_outside.vertex, 0);
    EXPECT_NE(back.message().find("not nested: inner vertex 0"), std::string::npos) << back.message();
  }
}

TEST(NestingCheck, ScaledSpheres) {
  const RawMesh unit = sphere(3);
  for_each_map_and_mode({}, [&](const Map& map, const NestingOptions& o) {
    const RawMesh s = mapped(unit, map);
    const RawMesh larger = mapped(scaled(unit, 1.01), map), smaller = mapped(scaled(unit, 0.99), map);
    const NestingReport in = check_enclosure(larger, s, o);
    EXPECT_EQ(in.exact_winding, o.winding == Winding::kExact);
    EXPECT_TRUE(in.nested()) << in.message();
    EXPECT_EQ(in.points_on_surface, 0u);
    EXPECT_EQ(in.edges_tested, 3 * unit.face_count() / 2);
    const NestingReport out = check_enclosure(smaller, s, o);
    EXPECT_FALSE(out.nested());
    EXPECT_EQ(out.points_outside, out.points_tested);  // every vertex and centroid
    EXPECT_EQ(out.first_outside.vertex, 0);
    // The inner-hull form: the original encloses a smaller copy.
    EXPECT_TRUE(check_enclosure(s, smaller, o).nested());
  });
}

TEST(NestingCheck, SphereEnclosesItself) {
  NestingOptions three_samples;
  three_samples.samples_per_face = 3;
  for_each_map_and_mode(three_samples, [&](const Map& map, const NestingOptions& o) {
    const RawMesh s = mapped(sphere(2), map);
    const NestingReport r = check_enclosure(s, s, o);
    EXPECT_TRUE(r.nested()) << r.message();
    EXPECT_EQ(r.points_tested, s.vertex_count() + 4 * s.face_count());
    EXPECT_GE(r.points_on_surface, s.vertex_count());  // every vertex, exactly
    EXPECT_GE(r.min_winding, 0.5);
    EXPECT_EQ(r.unresolved, 0u);
  });
}

// Moves vertex v of `inner` (a copy of the convex `outer`) away from `centre` by the relative
// amount `rel`, then by whole ulps until it is provably outside: strictly beyond the plane of
// one of the faces of `outer` around v, which for a convex mesh means outside it.
void poke_out(RawMesh& inner, const RawMesh& outer, std::uint32_t v, const V3& centre, double rel) {
  double* p = &inner.positions[3 * v];
  int axis = 0;
  for (int k = 0; k < 3; ++k) {
    p[k] = centre[k] + (p[k] - centre[k]) * (1 + rel);
    if (std::fabs(p[k] - centre[k]) > std::fabs(p[axis] - centre[axis])) axis = k;
  }
  auto outside = [&] {
    for (std::size_t f = 0; f < outer.face_count(); ++f) {
      const std::uint32_t* t = &outer.triangles[3 * f];
      if (t[0] != v && t[1] != v && t[2] != v) continue;
      if (silclip::orient3d(&outer.positions[3 * t[0]], &outer.positions[3 * t[1]],
                            &outer.positions[3 * t[2]], p) > 0)
        return true;
    }
    return false;
  };
  int steps = 0;
  while (!outside()) {
    p[axis] = std::nextafter(p[axis], p[axis] > centre[axis] ? INFINITY : -INFINITY);
    ASSERT_LT(++steps, 1000);
  }
}

TEST(NestingCheck, OneProtrudingVertexIsCaughtDownToTheLastBit) {
  for (const Winding mode : kModes)
  for (const Map& map : maps()) {
    for (const double rel : {0.1, 1e-6, 1e-12}) {
      SCOPED_TRACE(map.name() + " poke " + std::to_string(rel) + ", " + mode_name(mode));
      const RawMesh outer = mapped(sphere(2), map);
      RawMesh inner = outer;
      poke_out(inner, outer, 5, map({0, 0, 0}), rel);
      NestingOptions o;
      o.winding = mode;
      const NestingReport r = check_enclosure(outer, inner, o);
      EXPECT_FALSE(r.nested());
      EXPECT_GE(r.points_outside, 1u);
      EXPECT_EQ(r.first_outside.vertex, 5) << r.message();
      // The same with only the edges: the edges from the poked vertex leave the outer mesh.
      NestingOptions edges_only;
      edges_only.test_vertices = false;
      edges_only.test_face_centroids = false;
      const NestingReport e = check_enclosure(outer, inner, edges_only);
      EXPECT_GE(e.edges_crossing, 1u) << e.message();
    }
  }
}

// A cube whose top face dips in a cone down to (0, 0, -0.5): its interior near the middle is
// only below the cone z = -0.5 + 1.5 max(|x|, |y|).
const V3 kDent{0, 0, -0.5};

// A thin spike from x = -0.8 to x = 0.8 at height about 0.45: in the box dented by kDent, its
// vertices are below the cone (inside), its long edges pass above the dip (outside) and back.
RawMesh make_spike() { return make_tetrahedron({-0.8, 0, 0.5}, {0.8, 0, 0.5}, {0.8, 0.05, 0.45}, {0.8, 0, 0.4}); }

TEST(NestingCheck, EdgeThatLeavesAndComesBackIsCaught) {
  for (const Map& map : maps()) {
    SCOPED_TRACE(map.name());
    const RawMesh outer = mapped(make_box(-1, 1, &kDent), map);
    const RawMesh spike = mapped(make_spike(), map);
    for (const Winding mode : kModes) {
      const NestingReport c = check_enclosure(outer, spike, points_only_vertices(mode));
      EXPECT_EQ(c.points_outside, 0u) << mode_name(mode);
      EXPECT_EQ(c.edges_crossing, 3u) << mode_name(mode);
    }
    const NestingReport r = check_enclosure(outer, spike, points_only_vertices());
    EXPECT_EQ(r.points_outside, 0u);
    EXPECT_EQ(r.edges_crossing, 3u) << r.message();
    EXPECT_EQ(r.first_crossing.a, 0);
    EXPECT_FALSE(r.nested());
    EXPECT_NE(r.message().find("inner edge 0-1 leaves"), std::string::npos) << r.message();
    // Something genuinely inside the dented cube is nested.
    const RawMesh block =
        mapped(make_tetrahedron({-0.5, -0.5, -0.9}, {0.5, -0.5, -0.9}, {0, 0.5, -0.9}, {0, 0, -0.6}), map);
    const NestingReport ok = check_enclosure(outer, block);
    EXPECT_TRUE(ok.nested()) << ok.message();
  }
}

TEST(NestingCheck, OuterSurfaceDippingIntoAFaceIsCaught) {
  // The outer cube's top dips to z = 0.99 at (0.4, -0.3), inside one top triangle of the inner
  // cube, away from its edges and vertices: only the outer edges into the dip show it.
  const V3 dip{0.4, -0.3, 0.99};
  for (const Map& map : maps()) {
    SCOPED_TRACE(map.name());
    const RawMesh outer = mapped(make_box(-1.1, 1.1, &dip), map), inner = mapped(make_box(-1, 1), map);
    const NestingReport r = check_enclosure(outer, inner, points_only_vertices());
    EXPECT_EQ(r.points_outside, 0u);
    EXPECT_EQ(r.edges_crossing, 0u);
    EXPECT_EQ(r.outer_edges_crossing, 4u) << r.message();
    EXPECT_FALSE(r.nested());
    EXPECT_NE(r.message().find("outer edge"), std::string::npos) << r.message();
    NestingOptions no_outer_edges = points_only_vertices();
    no_outer_edges.test_outer_edges = false;
    EXPECT_TRUE(check_enclosure(outer, inner, no_outer_edges).nested());
  }
}

TEST(NestingCheck, TouchingThroughAReflexEdgeOrVertexIsNotACrossing) {
  for (const Map& map : exact_maps()) {
    SCOPED_TRACE(map.name());
    const RawMesh outer = mapped(make_box(-1, 1, &kDent), map);
    // Edge (0.25, 0.75, 0.25)-(0.75, 0.25, 0.25) passes through (0.5, 0.5, 0.25), the midpoint of
    // the reflex edge from the dent to the corner (1, 1, 1), below the cone on both sides.
    const RawMesh through_edge = mapped(make_tetrahedron({0.25, 0.75, 0.25}, {0.75, 0.25, 0.25},
                                                         {0.5, 0.5, -0.25}, {0.375, 0.375, -0.25}),
                                        map);
    const NestingReport e = check_enclosure(outer, through_edge);
    EXPECT_TRUE(e.nested()) << e.message();
    EXPECT_EQ(e.unresolved, 0u);
    // Edge (-0.5, 0, -0.75)-(0.5, 0, -0.25) passes through the dent vertex itself.
    const RawMesh through_vertex = mapped(make_tetrahedron({-0.5, 0, -0.75}, {0.5, 0, -0.25},
                                                           {0, 0.25, -0.875}, {0, -0.25, -0.875}),
                                          map);
    const NestingReport v = check_enclosure(outer, through_vertex);
    EXPECT_TRUE(v.nested()) << v.message();
    EXPECT_EQ(v.unresolved, 0u);
  }
}

TEST(NestingCheck, EdgeBetweenTwoSurfacePointsAcrossANotchIsCaught) {
  for (const Map& map : exact_maps()) {
    SCOPED_TRACE(map.name());
    const RawMesh outer = mapped(make_box(-1, 1, &kDent), map);
    // (0.5, 0, 0.25) and (-0.5, 0, 0.25) lie exactly on opposite walls of the dip; the edge
    // between them runs above it. Every other edge of the tetrahedron is inside.
    const RawMesh bridge = mapped(
        make_tetrahedron({0.5, 0, 0.25}, {-0.5, 0, 0.25}, {0, 0.5, -0.75}, {0, -0.5, -0.75}), map);
    const NestingReport r = check_enclosure(outer, bridge, points_only_vertices());
    EXPECT_EQ(r.points_outside, 0u);
    EXPECT_EQ(r.points_on_surface, 2u);
    EXPECT_EQ(r.edges_crossing, 1u) << r.message();
    EXPECT_EQ(r.first_crossing.a, 0);
    EXPECT_EQ(r.first_crossing.b, 1);
  }
}

// A prism along x whose cross-section is the triangle (y0, z0), (y1, z1), (y2, z2); its three
// long sides are ladders between lines parallel to x, with vertices at the given x values
// (the first -1, the last 1) on each line. Points on two lines parallel to x are exactly
// coplanar whatever their coordinates, also after any scaling and translation.
RawMesh make_prism(const std::array<std::vector<double>, 3>& xs) {
  const double y[3] = {-0.38406488549618317, -0.382360959651036, -0.5};
  const double z[3] = {0, 0.030670665212649946, 0.015};
  RawMesh m;
  std::array<std::vector<std::uint32_t>, 3> line;
  for (int l = 0; l < 3; ++l)
    for (double x : xs[l]) line[l].push_back(add_vertex(m, {x, y[l], z[l]}));
  const V3 centre{0, (y[0] + y[1] + y[2]) / 3, (z[0] + z[1] + z[2]) / 3};
  auto out_of = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const V3 A = position(m, a), B = position(m, b), C = position(m, c);
    return V3{0, (A[1] + B[1] + C[1]) / 3 - centre[1], (A[2] + B[2] + C[2]) / 3 - centre[2]};
  };
  for (int l = 0; l < 3; ++l) {  // the side between line l and line l + 1
    const auto &a = line[l], &b = line[(l + 1) % 3];
    std::size_t i = 0, j = 0;
    while (i + 1 < a.size() || j + 1 < b.size()) {
      const bool step_a = j + 1 == b.size() ||
                          (i + 1 < a.size() && xs[l][i + 1] <= xs[(l + 1) % 3][j + 1]);
      const std::uint32_t c = step_a ? a[i + 1] : b[j + 1];
      add_triangle(m, a[i], b[j], c, out_of(a[i], b[j], c));
      (step_a ? i : j)++;
    }
  }
  add_triangle(m, line[0].front(), line[1].front(), line[2].front(), {-1, 0, 0});
  add_triangle(m, line[0].back(), line[1].back(), line[2].back(), {1, 0, 0});
  return m;
}

TEST(NestingCheck, CoplanarFacesOverLongSliversAreOnTheSurface) {
  // The same prism twice: the outer one's slanted side is a fan of long slivers (one line has
  // only its two ends), the inner one's a ladder of 40 fair triangles. Every sample on the
  // inner side lies in the slivers' plane up to its own rounding, about half of them on the
  // outside; a 3D distance to a sliver is too poorly conditioned to see that they are within
  // that rounding (about 10% of the samples were reported outside before the in-plane test).
  std::vector<double> fine, ends{-1, 1};
  for (int i = 0; i <= 20; ++i) fine.push_back(-1 + 0.1 * i);
  fine.back() = 1;
  NestingOptions twenty_samples;
  twenty_samples.samples_per_face = 20;
  for_each_map_and_mode(twenty_samples, [&](const Map& map, const NestingOptions& o) {
    const RawMesh outer = mapped(make_prism({fine, ends, ends}), map);
    const RawMesh inner = mapped(make_prism({fine, fine, ends}), map);
    const NestingReport r = check_enclosure(outer, inner, o);
    EXPECT_TRUE(r.nested()) << r.message();
    EXPECT_GE(r.points_on_surface, inner.vertex_count());
    EXPECT_EQ(r.unresolved, 0u);
    const NestingReport back = check_enclosure(inner, outer, o);
    EXPECT_TRUE(back.nested()) << back.message();
  });
}

TEST(NestingCheck, ReportDoesNotDependOnThreads) {
  const RawMesh outer = make_box(-1, 1, &kDent);
  const RawMesh spike = make_spike();
  NestingOptions one;
  one.threads = 1;
  one.samples_per_face = 50;
  NestingOptions many = one;
  many.threads = 8;
  const NestingReport a = check_enclosure(outer, spike, one), b = check_enclosure(outer, spike, many);
  EXPECT_EQ(a.message(), b.message());
  EXPECT_EQ(a.points_outside, b.points_outside);
  EXPECT_GT(a.points_outside, 0u);
  EXPECT_EQ(a.first_outside.face, b.first_outside.face);
  EXPECT_EQ(a.first_outside.sample, b.first_outside.sample);
}

TEST(NestingCheck, OpenOuterMeshIsReported) {
  RawMesh open = make_box(-1, 1);
  open.triangles.resize(open.triangles.size() - 6);  // drop the top face
  const NestingReport r = check_enclosure(open, make_box(-0.5, 0.5));
  EXPECT_FALSE(r.outer_closed);
  EXPECT_TRUE(r.inner_closed);
  EXPECT_FALSE(r.exact_winding);
  // Five faces of a cube: winding number 5/6 at its centre, inside by the positive rule.
  EXPECT_EQ(r.points_outside, 0u);
}


// ---- self-intersecting meshes ---------------------------------------------------------------

// Both meshes in one (the second's vertices renumbered): two closed shells that may overlap.
RawMesh joined(const RawMesh& a, const RawMesh& b) {
  RawMesh m = a;
  const auto base = static_cast<std::uint32_t>(a.vertex_count());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (std::uint32_t i : b.triangles) m.triangles.push_back(base + i);
  return m;
}

// Two overlapping boxes in one mesh: A = [-2, 1] x [-1, 1] x [-1, 1] and
// B = [-1, 2] x [-1.5, 1.5] x [-0.75, 0.75]. Winding number 2 in their overlap
// [-1, 1] x [-1, 1] x [-0.75, 0.75], 1 in the rest of the union; every face of one box that
// lies inside the other is crossed from winding 2 to winding 1, still inside.
RawMesh two_boxes() {
  return joined(make_cuboid({-2, -1, -1}, {1, 1, 1}), make_cuboid({-1, -1.5, -0.75}, {2, 1.5, 0.75}));
}

using SelfIntersection = NestingOptions::SelfIntersection;

TEST(NestingCheck, SelfIntersectingOuterEnclosesABoxAcrossItsOverlap) {
  // A box through the overlap: its x = -1.5 end in A only, its x = 1.5 end in B only, so its
  // long edges cross B's face x = -1 (winding 1 to 2) and A's face x = 1 (2 to 1). The
  // dyadic box meets A's diagonal y = z on x = 1 exactly (a passage through an edge of outer);
  // the other is in general position and sees every map.
  const RawMesh dyadic = make_cuboid({-1.5, -0.5, -0.5}, {1.5, 0.5, 0.5});
  const RawMesh general = make_cuboid({-1.37, -0.43, -0.31}, {1.41, 0.29, 0.53});
  NestingOptions o;
  o.samples_per_face = 8;
  for (const bool exact_case : {true, false})
  for (const Map& map : exact_case ? exact_maps() : maps()) {
    SCOPED_TRACE(map.name() + (exact_case ? ", dyadic" : ", general"));
    const RawMesh outer = mapped(two_boxes(), map), inner = mapped(exact_case ? dyadic : general, map);
    const NestingReport r = check_enclosure(outer, inner, o);
    EXPECT_TRUE(r.nested()) << r.message();
    EXPECT_TRUE(r.outer_self_intersecting);
    EXPECT_GT(r.edges_rejudged, 0u);
    EXPECT_GT(r.outer_edges_rejudged, 0u);  // A's face diagonal on x = 1 runs through the box
    EXPECT_EQ(r.unresolved, 0u);
    // Declared self-intersecting: the same verdict without asking.
    NestingOptions declared = o;
    declared.self_intersection = SelfIntersection::kSelfIntersecting;
    EXPECT_TRUE(check_enclosure(outer, inner, declared).nested());
    // The local tests alone, exact for embedded meshes only, see the crossings of the buried faces.
    NestingOptions local = o;
    local.self_intersection = SelfIntersection::kEmbedded;
    const NestingReport l = check_enclosure(outer, inner, local);
    EXPECT_FALSE(l.nested());
    EXPECT_EQ(l.points_outside, 0u);
    EXPECT_GT(l.edges_crossing, 0u);
    EXPECT_FALSE(l.outer_self_intersecting);
    EXPECT_EQ(l.edges_rejudged, 0u);
  }
}

TEST(NestingCheck, SelfIntersectingOuterStillCatchesWhatLeavesTheUnion) {
  for (const Map& map : maps()) {
    SCOPED_TRACE(map.name());
    const RawMesh outer = mapped(two_boxes(), map);
    // The box of the previous test raised to z = 0.9: its corners at x = 1.5 are in neither box.
    const RawMesh high = mapped(make_cuboid({-1.5, -0.5, -0.5}, {1.5, 0.5, 0.9}), map);
    const NestingReport r = check_enclosure(outer, high);
    EXPECT_FALSE(r.nested());
    EXPECT_GE(r.points_outside, 2u) << r.message();
    NestingOptions edges_only;
    edges_only.test_vertices = false;
    edges_only.test_face_centroids = false;
    const NestingReport e = check_enclosure(outer, high, edges_only);
    EXPECT_FALSE(e.nested());
    EXPECT_GE(e.edges_crossing, 1u) << e.message();
    EXPECT_TRUE(e.outer_self_intersecting);
    // Every vertex inside, one edge outside: from (0.9, 0, 0.95) in A only to (1.9, 0, 0.7) in B
    // only, over the notch x > 1, z > 0.75 of the union. The other edges cross faces of A or B
    // from winding 1 to 2 or 2 to 1 (flagged by the local tests, cleared by the winding numbers).
    const RawMesh over = mapped(
        make_tetrahedron({0.9, 0, 0.95}, {1.9, 0, 0.7}, {0.9, 0.2, 0.7}, {0.9, -0.2, 0.7}), map);
    const NestingReport t = check_enclosure(outer, over, points_only_vertices());
    EXPECT_FALSE(t.nested());
    EXPECT_EQ(t.points_outside, 0u);
    EXPECT_EQ(t.edges_crossing, 1u) << t.message();
    EXPECT_EQ(t.first_crossing.a, 0);
    EXPECT_EQ(t.first_crossing.b, 1);
    EXPECT_EQ(t.edges_rejudged, 5u);
    EXPECT_EQ(t.unresolved, 0u);
  }
}

TEST(NestingCheck, SelfIntersectingInnerInsideAnEmbeddedOuter) {
  // Inner: A' = [-2, 0.5] x [-1, 1]^2, touching the outer box [-2, 2] x [-1, 1]^2 along five of
  // its faces (coplanar contacts everywhere), and B' = [-0.5, 2] x [-0.5, 0.5]^2 through A''s
  // face x = 0.5, touching the outer box's face x = 2.
  const RawMesh outer = make_cuboid({-2, -1, -1}, {2, 1, 1});
  const RawMesh inner =
      joined(make_cuboid({-2, -1, -1}, {0.5, 1, 1}), make_cuboid({-0.5, -0.5, -0.5}, {2, 0.5, 0.5}));
  for (const Map& map : exact_maps())
  for (const SelfIntersection mode : {SelfIntersection::kDetect, SelfIntersection::kSelfIntersecting}) {
    SCOPED_TRACE(map.name() + (mode == SelfIntersection::kDetect ? ", detect" : ", declared"));
    NestingOptions o;
    o.samples_per_face = 4;
    o.self_intersection = mode;
    const NestingReport r = check_enclosure(mapped(outer, map), mapped(inner, map), o);
    EXPECT_TRUE(r.nested()) << r.message();
    EXPECT_EQ(r.unresolved, 0u);
  }
  // Not weakened: the dip of OuterSurfaceDippingIntoAFaceIsCaught into a self-intersecting
  // inner (the cube of that test with a box through its bottom) is still caught by the outer
  // edges into the dip alone.
  const V3 dip{0.4, -0.3, 0.99};
  for (const Map& map : maps()) {
    SCOPED_TRACE(map.name() + ", dip");
    const RawMesh dipped = mapped(make_box(-1.1, 1.1, &dip), map);
    const RawMesh crossed =
        mapped(joined(make_box(-1, 1), make_cuboid({-0.5, -0.5, -1.05}, {0.5, 0.5, 0.5})), map);
    const NestingReport r = check_enclosure(dipped, crossed, points_only_vertices());
    EXPECT_EQ(r.points_outside, 0u);
    EXPECT_EQ(r.edges_crossing, 0u);
    EXPECT_EQ(r.outer_edges_crossing, 4u) << r.message();
    EXPECT_TRUE(r.inner_self_intersecting);
    EXPECT_EQ(r.outer_edges_rejudged, 4u);
    EXPECT_FALSE(r.nested());
  }
}

TEST(NestingCheck, WindingNumbersAlongEdgesAgreeWithTheLocalTestsOnEmbeddedMeshes) {
  // Declaring embedded meshes self-intersecting judges every flagged edge again by winding
  // numbers: the verdicts of the local tests must stand.
  NestingOptions declared = points_only_vertices();
  declared.self_intersection = SelfIntersection::kSelfIntersecting;
  for (const Map& map : maps()) {
    SCOPED_TRACE(map.name());
    const RawMesh dented = mapped(make_box(-1, 1, &kDent), map);
    const RawMesh spike = mapped(make_spike(), map);
    const NestingReport s = check_enclosure(dented, spike, declared);
    EXPECT_EQ(s.edges_crossing, 3u) << s.message();
    EXPECT_EQ(s.edges_rejudged, 3u);
    EXPECT_EQ(s.first_crossing.a, 0);
    const V3 dip{0.4, -0.3, 0.99};
    const NestingReport d = check_enclosure(mapped(make_box(-1.1, 1.1, &dip), map),
                                            mapped(make_box(-1, 1), map), declared);
    EXPECT_EQ(d.outer_edges_crossing, 4u) << d.message();
    EXPECT_EQ(d.outer_edges_rejudged, 4u);
    // Detected: embedded, so nothing is judged again, and a nested pair never asks.
    const NestingReport n = check_enclosure(dented, spike, points_only_vertices());
    EXPECT_FALSE(n.outer_self_intersecting);
    EXPECT_EQ(n.edges_rejudged, 0u);
    EXPECT_EQ(n.edges_crossing, 3u);
  }
  for (const Map& map : exact_maps()) {
    SCOPED_TRACE(map.name() + ", notch");
    const RawMesh outer = mapped(make_box(-1, 1, &kDent), map);
    const RawMesh bridge = mapped(
        make_tetrahedron({0.5, 0, 0.25}, {-0.5, 0, 0.25}, {0, 0.5, -0.75}, {0, -0.5, -0.75}), map);
    const NestingReport r = check_enclosure(outer, bridge, declared);
    EXPECT_EQ(r.edges_crossing, 1u) << r.message();
    EXPECT_EQ(r.first_crossing.a, 0);
    EXPECT_EQ(r.first_crossing.b, 1);
    NestingOptions all = declared;
    all.test_face_centroids = true;
    const RawMesh through_edge = mapped(make_tetrahedron({0.25, 0.75, 0.25}, {0.75, 0.25, 0.25},
                                                         {0.5, 0.5, -0.25}, {0.375, 0.375, -0.25}),
                                        map);
    EXPECT_TRUE(check_enclosure(outer, through_edge, all).nested());
  }
}

}  // namespace
