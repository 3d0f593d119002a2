// Tests for geom/robust_predicates, geom/triangle_triangle and mesh/self_intersections.
//
// Exactness is tested on configurations built from small integers, then mapped by transforms
// that are exact in double arithmetic (power-of-two scales, translations by about 1e6, axis
// permutations, mirrors), so the real geometry — and therefore the right answer — is the same
// after the map. Random configurations are checked against an independent oracle: the
// separating-axis theorem evaluated in 128-bit integer arithmetic.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "geom/robust_predicates.h"
#include "geom/triangle_triangle.h"
#include "core/input_error.h"
#include "mesh/self_intersections.h"

namespace {

using silclip::FacePair;
using V3 = std::array<double, 3>;
using Tri = std::array<V3, 3>;

// ---- exact transforms ----------------------------------------------------------------------

struct Transform {
  double scale = 1;    // a power of two
  V3 offset{0, 0, 0};  // added after scaling
  std::array<int, 3> axes{0, 1, 2};
  std::array<double, 3> sign{1, 1, 1};

  V3 operator()(const V3& p) const {
    V3 q;
    for (int k = 0; k < 3; ++k) {
      q[k] = sign[k] * p[axes[k]] * scale + offset[k];
      // The map must be exact, or the test would change the geometry it checks.
      const long double exact = static_cast<long double>(sign[k] * p[axes[k]]) * scale + offset[k];
      EXPECT_EQ(static_cast<long double>(q[k]), exact) << "inexact transform of " << p[axes[k]];
    }
    return q;
  }
  std::string name() const {
    std::ostringstream s;
    s << "scale " << scale << " offset " << offset[0] << " axes " << axes[0] << axes[1] << axes[2]
      << " signs " << sign[0] << sign[1] << sign[2];
    return s.str();
  }
};

// Scales near 1e-6 and 1e6, translations by 1e6, every axis order, a mirror.
std::vector<Transform> exact_transforms() {
  const double kMicro = std::ldexp(1.0, -20), kMega = std::ldexp(1.0, 20);
  std::vector<Transform> base = {
      {1, {0, 0, 0}}, {kMicro, {0, 0, 0}}, {kMega, {0, 0, 0}}, {1, {1e6, -1e6, 1e6}}};
  std::vector<Transform> all;
  const std::array<std::array<int, 3>, 6> perms = {
      {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {1, 0, 2}, {0, 2, 1}, {2, 1, 0}}};
  for (const Transform& b : base)
    for (const auto& perm : perms)
      for (int mirror = 0; mirror < 2; ++mirror) {
        Transform t = b;
        t.axes = perm;
        if (mirror) t.sign = {-1, 1, 1};
        all.push_back(t);
      }
  return all;
}

Tri apply(const Transform& t, const Tri& a) { return {t(a[0]), t(a[1]), t(a[2])}; }

// The 6 corner orders of a triangle (3 rotations, both orientations).
Tri corner_order(const Tri& a, int k) {
  const int r = k % 3;
  Tri t = {a[r], a[(r + 1) % 3], a[(r + 2) % 3]};
  if (k >= 3) std::swap(t[1], t[2]);
  return t;
}

bool intersect(const Tri& p, const Tri& q) {
  return silclip::triangles_intersect(p[0].data(), p[1].data(), p[2].data(), q[0].data(),
                                      q[1].data(), q[2].data());
}

// triangles_intersect(p, q) == expected under every exact transform, corner order and swap.
void expect_pair(const Tri& p, const Tri& q, bool expected, const std::string& what) {
  int failures = 0;
  std::string first;
  for (const Transform& t : exact_transforms()) {
    const Tri tp = apply(t, p), tq = apply(t, q);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const Tri a = corner_order(tp, i), b = corner_order(tq, j);
        for (int swap = 0; swap < 2; ++swap) {
          const bool got = swap ? intersect(b, a) : intersect(a, b);
          if (got != expected && failures++ == 0)
            first = t.name() + " orders " + std::to_string(i) + "," + std::to_string(j) +
                    (swap ? " swapped" : "");
        }
      }
  }
  EXPECT_EQ(failures, 0) << what << ": expected " << expected << ", first failure under " << first;
}

// ---- predicates ----------------------------------------------------------------------------

TEST(RobustPredicates, Orient3dSignConvention) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
  const double above[3] = {0.25, 0.25, 1}, below[3] = {0.25, 0.25, -1}, on[3] = {5, -7, 0};
  // a b c is counter-clockwise seen from +z; its normal (b-a) x (c-a) is +z.
  EXPECT_EQ(silclip::orient3d(a, b, c, above), 1);
  EXPECT_EQ(silclip::orient3d(a, b, c, below), -1);
  EXPECT_EQ(silclip::orient3d(a, b, c, on), 0);
  EXPECT_EQ(silclip::orient3d(a, c, b, above), -1);  // odd permutation flips
  EXPECT_EQ(silclip::orient3d(b, c, a, above), 1);   // even permutation keeps
  // A face of a tetrahedron listed counter-clockwise from outside: the opposite corner is
  // inside, so negative; a point beyond the face is positive ("outside the plane").
  const double t0[3] = {0, 0, 0}, t1[3] = {0, 1, 0}, t2[3] = {1, 0, 0}, apex[3] = {0, 0, 1};
  const double beyond[3] = {0.2, 0.2, -0.5};
  EXPECT_EQ(silclip::orient3d(t0, t1, t2, apex), -1);
  EXPECT_EQ(silclip::orient3d(t0, t1, t2, beyond), 1);
}

TEST(RobustPredicates, ExactAtOneUlp) {
  // Points on the plane z = x + y with coordinates near 1e6 and bits down to 2^-20: the
  // sums are exact, so the four points are exactly coplanar; one ulp off is not.
  const double u = std::ldexp(1.0, -20);
  const double a[3] = {1e6 + 3 * u, 7e5 + 5 * u, 1e6 + 3 * u + 7e5 + 5 * u};
  const double b[3] = {1e6 + 1001 * u, 7e5 + 17 * u, 1e6 + 1001 * u + 7e5 + 17 * u};
  const double c[3] = {1e6 + 9 * u, 7e5 + 2049 * u, 1e6 + 9 * u + 7e5 + 2049 * u};
  const double z = 1e6 + 333 * u + 7e5 + 777 * u;
  double d[3] = {1e6 + 333 * u, 7e5 + 777 * u, z};
  const int up = silclip::orient3d(a, b, c, std::array<double, 3>{0, 0, 1e7}.data());
  ASSERT_NE(up, 0);
  EXPECT_EQ(silclip::orient3d(a, b, c, d), 0);
  d[2] = std::nextafter(z, 1e300);
  EXPECT_EQ(silclip::orient3d(a, b, c, d), up);
  d[2] = std::nextafter(z, -1e300);
  EXPECT_EQ(silclip::orient3d(a, b, c, d), -up);

  // orient2d on the line y = 3x, and collinear3d on a line through 1e6.
  const double p[2] = {1e6 + u, 3e6 + 3 * u}, q[2] = {-5 + 7 * u, -15 + 21 * u};
  double r[2] = {0.5 + 9 * u, 1.5 + 27 * u};
  EXPECT_EQ(silclip::orient2d(p, q, r), 0);
  r[1] = std::nextafter(r[1], 1e300);
  EXPECT_NE(silclip::orient2d(p, q, r), 0);
  EXPECT_EQ(silclip::orient2d(p, q, r), -silclip::orient2d(q, p, r));
  const double l0[3] = {1e6, 1e6, 1e6}, l1[3] = {1e6 + u, 1e6 + 2 * u, 1e6 + 3 * u};
  double l2[3] = {1e6 - 5 * u, 1e6 - 10 * u, 1e6 - 15 * u};
  EXPECT_TRUE(silclip::collinear3d(l0, l1, l2));
  EXPECT_TRUE(silclip::collinear3d(l0, l0, l2));
  l2[2] = std::nextafter(l2[2], 0.0);
  EXPECT_FALSE(silclip::collinear3d(l0, l1, l2));
}

TEST(RobustPredicates, ProjectedOrientationIsNormalComponent) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-4, 4);
  for (int trial = 0; trial < 2000; ++trial) {
    double p[3][3];
    for (auto& v : p)
      for (double& x : v) x = coord(rng);
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(silclip::orient2d_projected(p[0], p[1], p[2], k), (n[k] > 0) - (n[k] < 0));
    ASSERT_EQ(silclip::collinear3d(p[0], p[1], p[2]), n[0] == 0 && n[1] == 0 && n[2] == 0);
  }
}

// ---- triangle–triangle, hand-made cases ------------------------------------------------------

const Tri kBase = {{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}}};  // in z = 0, legs along x and y

TEST(TrianglesIntersect, Separated) {
  expect_pair(kBase, {{{0, 0, 1}, {4, 0, 1}, {0, 4, 1}}}, false, "parallel planes");
  expect_pair(kBase, {{{3, 3, -1}, {3, 3, 1}, {5, 5, 0}}}, false, "crossing planes, apart");
  expect_pair(kBase, {{{1, 1, 1.0 / 1024}, {3, 3, 3}, {0, 3, 3}}}, false, "vertex just above");
}

TEST(TrianglesIntersect, PiercingAndEdgeThroughFace) {
  expect_pair(kBase, {{{1, 1, -1}, {1, 1, 1}, {-3, 5, 0}}}, true, "edge through the interior");
  expect_pair(kBase, {{{1, 1, -2}, {2, 1, 3}, {1, 2, 3}}}, true, "piercing, corner below");
  expect_pair(kBase, {{{1, 1, 0}, {2, 1, 0}, {1, 1, 3}}}, true, "edge lying on the face");
  expect_pair(kBase, {{{2, 1, 1}, {2, -1, -1}, {2, -3, 5}}}, true, "edge crossing an edge");
}

TEST(TrianglesIntersect, TouchingAtAPoint) {
  expect_pair(kBase, {{{1, 1, 0}, {3, 3, 3}, {0, 3, 3}}}, true, "vertex on the interior");
  expect_pair(kBase, {{{4, 0, 0}, {5, 1, 2}, {6, 0, 1}}}, true, "vertex on a vertex");
  expect_pair(kBase, {{{2, 0, 0}, {2, -1, 1}, {3, -1, 2}}}, true, "vertex on an edge");
}

TEST(TrianglesIntersect, Coplanar) {
  expect_pair(kBase, {{{1, 1, 0}, {5, 1, 0}, {1, 5, 0}}}, true, "overlapping");
  expect_pair(kBase, {{{3, 3, 0}, {6, 3, 0}, {3, 6, 0}}}, false, "disjoint");
  expect_pair(kBase, {{{3, 2, 0}, {5, 2, 0}, {3, 4, 0}}}, false, "disjoint across the hypotenuse");
  expect_pair(kBase, {{{4, 0, 0}, {0, 4, 0}, {4, 4, 0}}}, true, "sharing an edge");
  expect_pair(kBase, {{{4, 0, 0}, {6, 0, 0}, {5, -3, 0}}}, true,
              "sharing a vertex, edges collinear");
  expect_pair(kBase, {{{2, 2, 0}, {4, 4, 0}, {2, 4, 0}}}, true, "vertex on the hypotenuse");
  expect_pair(kBase, {{{1, 1, 0}, {2, 1, 0}, {1, 2, 0}}}, true, "one inside the other");
  expect_pair(kBase, {{{-1, -1, 0}, {9, -1, 0}, {-1, 9, 0}}}, true, "one around the other");
  expect_pair(kBase, {{{2, 2 + 1.0 / 1024, 0}, {4, 4, 0}, {2, 4, 0}}}, false,
              "just off the hypotenuse");
}

TEST(TrianglesIntersect, HardCases) {
  // A sliver 1000 long and 2^-10 high; a vertical edge through its apex, then 2^-30 beyond.
  const double h = 1.0 / 1024, e = std::ldexp(1.0, -30);
  const Tri sliver = {{{0, 0, 0}, {1000, 0, 0}, {500, h, 0}}};
  expect_pair(sliver, {{{500, h, -1}, {500, h, 1}, {500, 5, 0}}}, true, "edge through the apex");
  expect_pair(sliver, {{{500, h + e, -1}, {500, h + e, 1}, {500, 5, 0}}}, false,
              "edge past the apex");
  expect_pair(sliver, {{{500, h - e, -1}, {500, h - e, 1}, {500, 5, 0}}}, true, "edge just inside");
  // Coplanar slivers meeting at a hair.
  expect_pair(sliver, {{{500, h, 0}, {1000, 2 * h, 0}, {0, 2 * h, 0}}}, true,
              "coplanar slivers, apex on edge");
  expect_pair(sliver, {{{500, h + e, 0}, {1000, 2 * h, 0}, {0, 2 * h, 0}}}, false,
              "coplanar slivers apart");

  // A tilted plane x + 2y + 3z = 6 and a vertex exactly on it, inside, then 2^-30 off it.
  const Tri tilted = {{{6, 0, 0}, {0, 3, 0}, {0, 0, 2}}};
  expect_pair(tilted, {{{1, 1, 1}, {3, 3, 3}, {2, 4, 3}}}, true, "vertex on a tilted plane");
  expect_pair(tilted, {{{1, 1, 1 + e}, {3, 3, 3}, {2, 4, 3}}}, false, "vertex just off it");
  expect_pair(tilted, {{{1, 1, 1 - e}, {3, 3, 3}, {2, 4, 3}}}, true, "vertex just through it");
  // Coplanar in the tilted plane (exercises the projection choice).
  expect_pair(tilted, {{{1, 1, 1}, {4, 1, 0}, {-3, 3, 1}}}, true, "coplanar in the tilted plane");
  expect_pair(tilted, {{{6, 3, -2}, {9, 0, -1}, {3, 6, -3}}}, false, "coplanar, apart (z < 0)");
}

TEST(TrianglesIntersect, DegenerateTriangles) {
  const Tri segment = {{{-1, 1, 0}, {1, 1, 0}, {3, 1, 0}}};  // collinear corners
  expect_pair(kBase, segment, true, "segment across the face");
  expect_pair(kBase, {{{5, 1, 0}, {6, 1, 0}, {7, 1, 0}}}, false, "segment beside the face");
  expect_pair(kBase, {{{1, 1, -1}, {1, 1, 1}, {1, 1, 3}}}, true, "vertical segment through it");
  expect_pair(kBase, {{{1, 1, 1}, {1, 1, 2}, {1, 1, 3}}}, false, "vertical segment above");
  expect_pair(kBase, {{{1, 1, 0}, {1, 1, 0}, {1, 1, 0}}}, true, "a point inside");
  expect_pair(kBase, {{{4, 4, 0}, {4, 4, 0}, {4, 4, 0}}}, false, "a point outside");
  expect_pair(segment, {{{1, 0, 0}, {1, 2, 0}, {1, 5, 0}}}, true, "two crossing segments");
  expect_pair(segment, {{{1, 0, 1}, {1, 2, 1}, {1, 5, 1}}}, false, "two skew segments");
  expect_pair(segment, {{{2, 1, 0}, {9, 1, 0}, {5, 1, 0}}}, true, "collinear overlapping");
  expect_pair(segment, {{{4, 1, 0}, {9, 1, 0}, {5, 1, 0}}}, false, "collinear apart");
  const Tri point = {{{3, 1, 0}, {3, 1, 0}, {3, 1, 0}}};
  expect_pair(point, point, true, "the same point twice");
  expect_pair(point, {{{3, 1, 1}, {3, 1, 1}, {3, 1, 1}}}, false, "two points");
  expect_pair(point, segment, true, "a point on a segment's end");
}

// ---- an independent oracle: separating axes in integer arithmetic ----------------------------

using I128 = __int128;
struct IV {
  I128 x, y, z;
};
IV sub(const IV& a, const IV& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
IV cross(const IV& a, const IV& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
I128 dot(const IV& a, const IV& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
bool is_zero(const IV& a) { return a.x == 0 && a.y == 0 && a.z == 0; }

// Two convex planar polygons (corners in order) meet iff no axis separates them; the candidates
// are the facet normals of their Minkowski difference: both normals, the cross products of edge
// pairs, and each normal crossed with the edges (coplanar and parallel cases). Complete when at
// most one of the two is degenerate (a segment or a point: its normal is zero).
bool sat_meet(const std::vector<IV>& a, const std::vector<IV>& b) {
  std::vector<IV> ea, eb;
  for (size_t i = 0; i < a.size(); ++i) ea.push_back(sub(a[(i + 1) % a.size()], a[i]));
  for (size_t i = 0; i < b.size(); ++i) eb.push_back(sub(b[(i + 1) % b.size()], b[i]));
  const IV na = cross(ea[0], ea[1]), nb = cross(eb[0], eb[1]);
  std::vector<IV> axes = {na, nb};
  for (const IV& u : ea)
    for (const IV& v : eb) axes.push_back(cross(u, v));
  for (const IV& u : ea) axes.push_back(cross(na, u)), axes.push_back(cross(nb, u));
  for (const IV& v : eb) axes.push_back(cross(nb, v)), axes.push_back(cross(na, v));
  for (const IV& axis : axes) {
    if (is_zero(axis)) continue;
    I128 alo = dot(axis, a[0]), ahi = alo, blo = dot(axis, b[0]), bhi = blo;
    for (const IV& p : a) alo = std::min(alo, dot(axis, p)), ahi = std::max(ahi, dot(axis, p));
    for (const IV& p : b) blo = std::min(blo, dot(axis, p)), bhi = std::max(bhi, dot(axis, p));
    if (ahi < blo || bhi < alo) return false;
  }
  return true;
}

using Int3 = std::array<int, 3>;
IV iv(const Int3& p, I128 scale = 1) { return {p[0] * scale, p[1] * scale, p[2] * scale}; }
V3 v3(const Int3& p) { return {double(p[0]), double(p[1]), double(p[2])}; }
bool int_collinear(const Int3& a, const Int3& b, const Int3& c) {
  return is_zero(cross(sub(iv(b), iv(a)), sub(iv(c), iv(a))));
}

// Random corners in [-3, 3]^3: small enough that contacts, shared planes and collinear edges
// are frequent. `flat` puts every corner in one plane (z = 0 or the tilted x + y = z).
struct Sampler {
  std::mt19937 rng{12345};
  std::uniform_int_distribution<int> coord{-3, 3};
  Int3 point(int flat) {
    for (;;) {
      Int3 p = {coord(rng), coord(rng), coord(rng)};
      if (flat == 1) p[2] = 0;
      if (flat == 2) p[2] = p[0] + p[1];
      if (std::abs(p[2]) <= 3) return p;  // the oracle's bounds assume [-3, 3]
    }
  }
};

bool mesh_intersect(const std::array<Int3, 3>& p, const std::array<uint32_t, 3>& pi,
                    const std::array<Int3, 3>& q, const std::array<uint32_t, 3>& qi,
                    const Transform& t) {
  const V3 a = t(v3(p[0])), b = t(v3(p[1])), c = t(v3(p[2]));
  const V3 d = t(v3(q[0])), e = t(v3(q[1])), f = t(v3(q[2]));
  return silclip::mesh_triangles_intersect(a.data(), b.data(), c.data(), pi.data(), d.data(),
                                           e.data(), f.data(), qi.data());
}

TEST(TrianglesIntersect, AgreesWithSeparatingAxesOnRandomIntegerTriangles) {
  Sampler s;
  const std::vector<Transform> transforms = exact_transforms();
  int checked = 0, meeting = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const int flat = trial % 3;
    std::array<Int3, 6> c;
    for (Int3& p : c) p = s.point(flat);
    if (trial % 5 == 0) c[3] = c[0];   // a shared corner position
    if (trial % 11 == 0) c[2] = c[1];  // a degenerate triangle
    if (int_collinear(c[0], c[1], c[2]) && int_collinear(c[3], c[4], c[5])) continue;
    const bool expected = sat_meet({iv(c[0]), iv(c[1]), iv(c[2])}, {iv(c[3]), iv(c[4]), iv(c[5])});
    ++checked;
    meeting += expected;
    for (size_t k = 0; k < transforms.size(); k += 5) {
      const Transform& t = transforms[k];
      const Tri p = {t(v3(c[0])), t(v3(c[1])), t(v3(c[2]))};
      const Tri q = {t(v3(c[3])), t(v3(c[4])), t(v3(c[5]))};
      ASSERT_EQ(intersect(p, q), expected) << "trial " << trial << " under " << t.name();
      ASSERT_EQ(intersect(q, p), expected) << "trial " << trial << " swapped";
      // Mesh-aware with no shared index is the plain test.
      ASSERT_EQ(mesh_intersect({c[0], c[1], c[2]}, {0, 1, 2}, {c[3], c[4], c[5]}, {3, 4, 5}, t),
                expected);
    }
  }
  EXPECT_GT(checked, 3000);
  EXPECT_GT(meeting, checked / 10);
  EXPECT_LT(meeting, checked - checked / 10);
}

// Shared corners: the faces must meet outside the shared vertex or edge. Oracle: cut the shared
// part off the first face — keep its points whose barycentric weight off the shared corners is
// at least t = 2^-20 — and test the rest with separating axes, in coordinates scaled by 2^20.
// With corners in [-3, 3]^3 every vertex of the intersection polygon has coordinates with a
// denominator of at most 1296, so if the faces meet outside the shared part, a vertex of their
// intersection has that weight at least 1/(6 * 1296) (vertex) or 1/(72 * 1296) (edge) > t.
TEST(MeshTrianglesIntersect, AgreesWithCutOracleOnRandomSharedCorners) {
  Sampler s;
  const I128 kScale = I128(1) << 20;
  const std::vector<Transform> transforms = exact_transforms();
  int checked[3] = {0, 0, 0}, meeting[3] = {0, 0, 0};
  for (int trial = 0; trial < 12000; ++trial) {
    const int flat = trial % 3;
    const int shared = 1 + trial % 2;
    // Shared vertex: p = (s, a, b), q = (s, c, d), s with index 10. Shared edge: p = (u, v, w),
    // q = (u, v, x), u and v with indices 10 and 11.
    std::array<Int3, 3> p, q;
    for (Int3& c : p) c = s.point(flat);
    for (Int3& c : q) c = s.point(flat);
    q[0] = p[0];
    if (shared == 2) q[1] = p[1];
    if (trial % 7 == 0) q[2] = p[2];   // the far corners coincide (distinct indices)
    if (trial % 13 == 0) p[2] = p[1];  // a degenerate face
    // The oracle cuts p, which must then be a true triangle; q may be degenerate.
    const bool p_flat = int_collinear(p[0], p[1], p[2]), q_flat = int_collinear(q[0], q[1], q[2]);
    if (p_flat && q_flat) continue;
    std::array<uint32_t, 3> pi = {10, 11, 12};
    std::array<uint32_t, 3> qi = {10, shared == 2 ? 11u : 21u, 22};
    if (p_flat) std::swap(p, q), std::swap(pi, qi);
    // The first face without the part near the shared corners, scaled by 2^20.
    auto offset = [&](const Int3& from, const Int3& to) {
      const IV f = iv(from, kScale);
      return IV{f.x + to[0] - from[0], f.y + to[1] - from[1], f.z + to[2] - from[2]};
    };
    const std::vector<IV> cut =
        shared == 1 ? std::vector<IV>{offset(p[0], p[1]), iv(p[1], kScale), iv(p[2], kScale),
                                      offset(p[0], p[2])}
                    : std::vector<IV>{offset(p[0], p[2]), offset(p[1], p[2]), iv(p[2], kScale)};
    const bool expected = sat_meet(cut, {iv(q[0], kScale), iv(q[1], kScale), iv(q[2], kScale)});
    ++checked[shared];
    meeting[shared] += expected;
    for (size_t k = 0; k < transforms.size(); k += 7) {
      const Transform& t = transforms[k];
      ASSERT_EQ(mesh_intersect(p, pi, q, qi, t), expected)
          << "trial " << trial << " shared " << shared << " under " << t.name();
      ASSERT_EQ(mesh_intersect(q, qi, p, pi, t), expected) << "trial " << trial << " swapped";
      // Corner order within each face does not matter.
      ASSERT_EQ(mesh_intersect({p[2], p[0], p[1]}, {pi[2], pi[0], pi[1]}, {q[1], q[2], q[0]},
                               {qi[1], qi[2], qi[0]}, t),
                expected)
          << "trial " << trial << " rotated";
    }
  }
  for (int k = 1; k <= 2; ++k) {
    EXPECT_GT(checked[k], 2000) << k;
    EXPECT_GT(meeting[k], checked[k] / 20) << k;
    EXPECT_LT(meeting[k], checked[k] - checked[k] / 20) << k;
  }
}

// ---- mesh-aware, hand-made cases --------------------------------------------------------------

struct Soup {
  std::vector<double> positions;
  std::vector<uint32_t> triangles;
  uint32_t add(const V3& p) {
    positions.insert(positions.end(), p.begin(), p.end());
    return uint32_t(positions.size() / 3 - 1);
  }
  void face(uint32_t a, uint32_t b, uint32_t c) { triangles.insert(triangles.end(), {a, b, c}); }
  size_t vertices() const { return positions.size() / 3; }
  size_t faces() const { return triangles.size() / 3; }
  bool pair(size_t f, size_t g) const {
    return silclip::mesh_triangles_intersect(positions.data(), &triangles[3 * f],
                                             &triangles[3 * g]);
  }
  std::vector<FacePair> find(size_t max_pairs = SIZE_MAX) const {
    return silclip::find_self_intersections(positions.data(), vertices(), triangles.data(), faces(),
                                            max_pairs);
  }
};

// mesh_triangles_intersect of faces f and g over the points `pts` == expected, under every exact
// transform, every rotation of f's corners, and both face orders.
void expect_faces(const std::vector<V3>& pts, std::array<uint32_t, 3> f, std::array<uint32_t, 3> g,
                  bool expected, const std::string& what) {
  int failures = 0;
  for (const Transform& t : exact_transforms()) {
    Soup m;
    for (const V3& p : pts) m.add(t(p));
    for (int r = 0; r < 3; ++r) {
      const std::array<uint32_t, 3> fr = {f[r], f[(r + 1) % 3], f[(r + 2) % 3]};
      m.triangles.clear();
      m.face(fr[0], fr[1], fr[2]);
      m.face(g[0], g[1], g[2]);
      failures += m.pair(0, 1) != expected;
      failures += m.pair(1, 0) != expected;
    }
  }
  EXPECT_EQ(failures, 0) << what;
}

TEST(MeshTrianglesIntersect, SharedEdge) {
  // Edge 0-1 along x; 2 above it in z = 0; 3 varies.
  const std::vector<V3> base = {{0, 0, 0}, {4, 0, 0}, {1, 3, 0}};
  auto with = [&](const V3& p) {
    std::vector<V3> v = base;
    v.push_back(p);
    return v;
  };
  expect_faces(with({2, -3, 0}), {0, 1, 2}, {1, 0, 3}, false, "flat neighbours");
  expect_faces(with({2, 2, 0}), {0, 1, 2}, {1, 0, 3}, true, "folded onto each other");
  expect_faces(with({7, 1, 0}), {0, 1, 2}, {1, 0, 3}, true, "folded, far corner outside");
  expect_faces(with({2, 2, 1.0 / 1024}), {0, 1, 2}, {1, 0, 3}, false, "nearly folded");
  expect_faces(with({2, 1, 5}), {0, 1, 2}, {1, 0, 3}, false, "any dihedral angle");
  expect_faces(with({1, 3, 0}), {0, 1, 2}, {1, 0, 3}, true, "far corners coincide");
  expect_faces(with({6, 0, 0}), {0, 1, 2}, {1, 0, 3}, false, "degenerate neighbour on the line");
  // Both degenerate on one line: overlap beyond the edge only if both stick out one end.
  expect_faces({{0, 0, 0}, {4, 0, 0}, {6, 0, 0}, {5, 0, 0}}, {0, 1, 2}, {1, 0, 3}, true,
               "two segments past one end");
  expect_faces({{0, 0, 0}, {4, 0, 0}, {6, 0, 0}, {-1, 0, 0}}, {0, 1, 2}, {1, 0, 3}, false,
               "two segments past opposite ends");
  // The shared edge itself of zero length: two segments from one point.
  expect_faces({{0, 0, 0}, {0, 0, 0}, {4, 0, 0}, {2, 0, 0}}, {0, 1, 2}, {1, 0, 3}, true,
               "zero-length edge, segments one way");
  expect_faces({{0, 0, 0}, {0, 0, 0}, {4, 0, 0}, {-2, 0, 0}}, {0, 1, 2}, {1, 0, 3}, false,
               "zero-length edge, segments both ways");
  expect_faces({{0, 0, 0}, {0, 0, 0}, {4, 0, 0}, {2, 1, 0}}, {0, 1, 2}, {1, 0, 3}, false,
               "zero-length edge, segments apart");
}

TEST(MeshTrianglesIntersect, SharedVertex) {
  // Vertex 0 shared; face (0, 1, 2) in z = 0 with legs along x and y.
  const std::vector<V3> base = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  auto with = [&](const V3& p, const V3& q) {
    std::vector<V3> v = base;
    v.push_back(p);
    v.push_back(q);
    return v;
  };
  expect_faces(with({-1, 0, 1}, {0, -1, 1}), {0, 1, 2}, {0, 3, 4}, false, "touching at s only");
  expect_faces(with({1, 1, -1}, {1, 1, 1}), {0, 1, 2}, {0, 3, 4}, true, "pierces from s");
  expect_faces(with({2, 2, -2}, {2, 2, 2}), {0, 1, 2}, {0, 3, 4}, true, "reaches the far edge");
  expect_faces(with({3, 3, -2}, {3, 3, 2}), {0, 1, 2}, {0, 3, 4}, true, "passes the far edge");
  expect_faces(with({1, 3, 0}, {3, 1, 0}), {0, 1, 2}, {0, 3, 4}, true, "coplanar, nested fans");
  expect_faces(with({-1, 4, 0}, {-4, 1, 0}), {0, 1, 2}, {0, 3, 4}, false, "coplanar, apart");
  expect_faces(with({-4, 0, 0}, {0, -4, 0}), {0, 1, 2}, {0, 3, 4}, false, "coplanar, opposite");
  expect_faces(with({0, 5, 0}, {-3, 3, 0}), {0, 1, 2}, {0, 3, 4}, true, "coplanar, edges overlap");
  expect_faces(with({4, 0, 0}, {3, -3, 0}), {0, 1, 2}, {0, 3, 4}, true,
               "corner positions coincide");
  expect_faces(with({1, 1, 1}, {-1, 2, 1}), {0, 1, 2}, {0, 3, 4}, false, "above, grazing s");
  // Degenerate faces: a segment from s.
  expect_faces(with({2, 0, 0}, {5, 0, 0}), {0, 1, 2}, {0, 3, 4}, true, "segment along a leg");
  expect_faces(with({2, 1, 0}, {6, 3, 0}), {0, 1, 2}, {0, 3, 4}, true, "segment into the face");
  expect_faces(with({-2, -1, 0}, {-6, -3, 0}), {0, 1, 2}, {0, 3, 4}, false, "segment away");
  expect_faces(with({-1, 2, 0}, {-2, 4, 0}), {0, 1, 2}, {0, 3, 4}, false, "segment past one leg");
  expect_faces(with({2, -1, 0}, {4, -2, 0}), {0, 1, 2}, {0, 3, 4}, false, "segment past the other");
  expect_faces(with({1, 1, 1}, {2, 2, 2}), {0, 1, 2}, {0, 3, 4}, false, "segment above the face");
  expect_faces({{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {-2, -1, 0}, {2, 1, 0}}, {0, 1, 2}, {3, 0, 4},
               true, "segment through s into the face");
  expect_faces({{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {-2, -1, 1}, {2, 1, -1}}, {0, 1, 2}, {3, 0, 4},
               false, "segment through s, crossing the plane");
  expect_faces({{0, 0, 0}, {4, 0, 0}, {8, 0, 0}, {2, 0, 0}, {-3, 0, 0}}, {0, 1, 2}, {3, 0, 4}, true,
               "two collinear segments sharing a direction");
  expect_faces({{0, 0, 0}, {4, 0, 0}, {8, 0, 0}, {-2, 0, 0}, {-3, 0, 0}}, {0, 1, 2}, {3, 0, 4},
               false, "two collinear segments back to back");
}

TEST(MeshTrianglesIntersect, RepeatedAndDuplicatedFaces) {
  Soup m;
  for (const V3& p : std::vector<V3>{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 1, 3}}) m.add(p);
  m.face(0, 1, 2);
  m.face(0, 1, 2);  // duplicate
  m.face(0, 2, 1);  // back to back
  m.face(0, 0, 1);  // repeated index: the segment [0, 1], the first face's edge
  m.face(0, 1, 3);  // a true neighbour
  EXPECT_TRUE(m.pair(0, 1));
  EXPECT_TRUE(m.pair(0, 2));
  EXPECT_FALSE(m.pair(0, 3));
  EXPECT_FALSE(m.pair(0, 4));
  EXPECT_FALSE(m.pair(3, 4));
}

// ---- whole meshes ------------------------------------------------------------------------------

// The convex hull faces of points in convex position, counter-clockwise from outside.
Soup convex_polyhedron(const std::vector<V3>& pts) {
  Soup m;
  for (const V3& p : pts) m.add(p);
  const size_t n = pts.size();
  for (uint32_t a = 0; a < n; ++a)
    for (uint32_t b = a + 1; b < n; ++b)
      for (uint32_t c = b + 1; c < n; ++c) {
        int pos = 0, neg = 0;
        for (uint32_t d = 0; d < n; ++d) {
          const int o =
              silclip::orient3d(pts[a].data(), pts[b].data(), pts[c].data(), pts[d].data());
          pos += o > 0, neg += o < 0;
        }
        if (pos == 0) m.face(a, b, c);
        if (neg == 0) m.face(a, c, b);
      }
  return m;
}

Soup octahedron() {
  return convex_polyhedron({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}});
}

Soup icosahedron() {
  const double g = (1 + std::sqrt(5.0)) / 2;
  std::vector<V3> pts;
  for (double s : {-1.0, 1.0})
    for (double t : {-g, g}) {
      pts.push_back({0, s, t});
      pts.push_back({s, t, 0});
      pts.push_back({t, 0, s});
    }
  return convex_polyhedron(pts);
}

// Each face split into four, new vertices pushed onto the unit sphere.
Soup subdivide_on_sphere(const Soup& in) {
  Soup out;
  out.positions = in.positions;
  for (size_t v = 0; v < out.vertices(); ++v) {
    double* p = &out.positions[3 * v];
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int k = 0; k < 3; ++k) p[k] /= l;
  }
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint;
  auto mid = [&](uint32_t a, uint32_t b) {
    const auto key = std::minmax(a, b);
    auto it = midpoint.find(key);
    if (it != midpoint.end()) return it->second;
    V3 p;
    for (int k = 0; k < 3; ++k) p[k] = out.positions[3 * a + k] + out.positions[3 * b + k];
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& x : p) x /= l;
    return midpoint[key] = out.add(p);
  };
  for (size_t f = 0; f < in.faces(); ++f) {
    const uint32_t a = in.triangles[3 * f], b = in.triangles[3 * f + 1],
                   c = in.triangles[3 * f + 2];
    const uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    out.face(a, ab, ca);
    out.face(ab, b, bc);
    out.face(ca, bc, c);
    out.face(ab, bc, ca);
  }
  return out;
}

std::vector<FacePair> brute_force(const Soup& m, size_t max_pairs = SIZE_MAX) {
  std::vector<FacePair> out;
  for (size_t f = 0; f < m.faces() && out.size() < max_pairs; ++f)
    for (size_t g = f + 1; g < m.faces() && out.size() < max_pairs; ++g)
      if (m.pair(f, g)) out.emplace_back(uint32_t(f), uint32_t(g));
  return out;
}

TEST(SelfIntersections, FlatGridHasNone) {
  for (int tilted = 0; tilted < 2; ++tilted) {
    Soup m;
    const int n = 12;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.add({double(i), double(j), tilted ? double(i + 2 * j) : 0.0});
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
        if ((i + j) % 2)
          m.face(a, b, d), m.face(a, d, c);
        else
          m.face(a, b, c), m.face(b, d, c);
      }
    EXPECT_TRUE(m.find().empty()) << "tilted " << tilted;
    // A fold: one more face over an existing edge, on the same side, in the same plane.
    m.face(0, 1, uint32_t(n + 2));
    const std::vector<FacePair> found = m.find();
    EXPECT_FALSE(found.empty());
    EXPECT_EQ(found, brute_force(m));
  }
}

TEST(SelfIntersections, ClosedPolyhedraHaveNone) {
  const Soup oct = octahedron(), ico = icosahedron();
  ASSERT_EQ(oct.faces(), 8u);
  ASSERT_EQ(ico.faces(), 20u);
  EXPECT_TRUE(oct.find().empty());
  EXPECT_TRUE(ico.find().empty());
  const Soup sphere = subdivide_on_sphere(subdivide_on_sphere(subdivide_on_sphere(
      subdivide_on_sphere(subdivide_on_sphere(ico)))));  // 20480 faces: tree and threads
  ASSERT_EQ(sphere.faces(), 20480u);
  EXPECT_EQ(silclip::count_self_intersections(sphere.positions.data(), sphere.vertices(),
                                              sphere.triangles.data(), sphere.faces()),
            0u);
}

TEST(SelfIntersections, OctahedronWithVertexPushedThrough) {
  Soup m = octahedron();
  // Push +z through the opposite side, off-centre: the four faces around it now cross the lower
  // four. (Straight down to (0, 0, -2) they would enclose the lower four without crossing.)
  for (size_t v = 0; v < m.vertices(); ++v)
    if (m.positions[3 * v + 2] == 1) {
      m.positions[3 * v] = 0.75;
      m.positions[3 * v + 1] = 0.125;
      m.positions[3 * v + 2] = -0.75;
    }
  const std::vector<FacePair> found = m.find();
  EXPECT_FALSE(found.empty());
  EXPECT_EQ(found, brute_force(m));
  EXPECT_TRUE(std::is_sorted(found.begin(), found.end()));
}

// Faces over a pool of shared vertices, so that every sharing case occurs. Non-integer soups:
// small faces around pool vertices, every `long_every`-th reaching to another pool vertex.
Soup random_soup(std::mt19937& rng, int vertices, int faces, bool integer, double size,
                 int long_every = 3) {
  Soup m;
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> grid(-4, 4);
  for (int v = 0; v < vertices; ++v)
    m.add(integer ? V3{double(grid(rng)), double(grid(rng)), double(grid(rng))}
                  : V3{unit(rng), unit(rng), unit(rng)});
  std::uniform_int_distribution<uint32_t> pick(0, uint32_t(vertices - 1));
  for (int f = 0; f < faces; ++f) {
    const uint32_t a = pick(rng);
    if (integer) {
      m.face(a, pick(rng), pick(rng));
      continue;
    }
    // A small face: one pool vertex plus two fresh corners near it, sometimes a pool neighbour.
    V3 p, q;
    for (int k = 0; k < 3; ++k) {
      p[k] = m.positions[3 * a + k] + size * (unit(rng) - 0.5);
      q[k] = m.positions[3 * a + k] + size * (unit(rng) - 0.5);
    }
    m.face(a, m.add(p), f % long_every == 0 ? pick(rng) : m.add(q));
  }
  return m;
}

TEST(SelfIntersections, AgreesWithBruteForce) {
  std::mt19937 rng(99);
  for (int round = 0; round < 6; ++round) {
    const bool integer = round % 2 == 0;
    const Soup m = random_soup(rng, integer ? 60 : 40, 300, integer, 0.3);
    const std::vector<FacePair> expected = brute_force(m);
    EXPECT_EQ(m.find(), expected) << "round " << round;
    ASSERT_GT(expected.size(), 5u);
    EXPECT_EQ(m.find(5), std::vector<FacePair>(expected.begin(), expected.begin() + 5));
    EXPECT_TRUE(m.find(0).empty());
  }
}

TEST(SelfIntersections, AgreesWithBruteForceOnAThreadedRun) {
  std::mt19937 rng(5);
  const Soup m = random_soup(rng, 3000, 10000, false, 0.04, 40);
  // Brute force with a box prefilter: all pairs, exact test where the boxes touch.
  std::vector<std::array<double, 6>> box(m.faces());
  for (size_t f = 0; f < m.faces(); ++f) {
    box[f] = {1e9, 1e9, 1e9, -1e9, -1e9, -1e9};
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) {
        const double x = m.positions[3 * m.triangles[3 * f + c] + k];
        box[f][k] = std::min(box[f][k], x);
        box[f][3 + k] = std::max(box[f][3 + k], x);
      }
  }
  std::vector<FacePair> expected;
  for (size_t f = 0; f < m.faces(); ++f)
    for (size_t g = f + 1; g < m.faces(); ++g) {
      bool touch = true;
      for (int k = 0; k < 3 && touch; ++k)
        touch = box[f][k] <= box[g][3 + k] && box[g][k] <= box[f][3 + k];
      if (touch && m.pair(f, g)) expected.emplace_back(uint32_t(f), uint32_t(g));
    }
  ASSERT_GT(expected.size(), 100u);
  EXPECT_EQ(m.find(), expected);
  const size_t some = expected.size() / 3;
  EXPECT_EQ(m.find(some), std::vector<FacePair>(expected.begin(), expected.begin() + some));
}

// Counting stores no pair and stops at its cap: min(all pairs, cap), the same on every run.
TEST(SelfIntersections, CountsUpToItsCapWithoutStoringPairs) {
  std::mt19937 rng(5);
  const Soup m = random_soup(rng, 3000, 10000, false, 0.04, 40);
  const size_t all = m.find().size();
  ASSERT_GT(all, 100u);
  auto count = [&](size_t cap) {
    return silclip::count_self_intersections(m.positions.data(), m.vertices(), m.triangles.data(), m.faces(), cap);
  };
  EXPECT_EQ(count(SIZE_MAX), all);
  EXPECT_EQ(count(all), all);
  EXPECT_EQ(count(all + 1), all);
  EXPECT_EQ(count(all - 1), all - 1);
  EXPECT_EQ(count(all / 3), all / 3);
  EXPECT_EQ(count(1), 1u);
  EXPECT_EQ(count(0), 0u);
}

TEST(SelfIntersections, OneHugeFaceAmongManyTinyOnes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  Soup m;
  m.face(m.add({-10, -10, 0.5}), m.add({30, -10, 0.5}), m.add({-10, 30, 0.5}));
  for (int f = 0; f < 40000; ++f) {
    // One tiny face per cell of a 200 x 200 grid, at a random height: they never meet.
    const V3 c = {(f % 200) * 5e-3, (f / 200) * 5e-3, unit(rng)};
    const double s = 1e-3;
    m.face(m.add(c), m.add({c[0] + s, c[1], c[2] + s * (unit(rng) - 0.5)}),
           m.add({c[0], c[1] + s, c[2] + s * (unit(rng) - 0.5)}));
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<FacePair> found = m.find();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  size_t expected = 0;
  for (size_t g = 1; g < m.faces(); ++g) expected += m.pair(0, g);
  ASSERT_GT(expected, 0u);
  EXPECT_EQ(found.size(), expected);  // tiny faces are apart from each other
  for (const FacePair& p : found) EXPECT_EQ(p.first, 0u);
  EXPECT_LT(seconds, 1.0);
}

TEST(SelfIntersections, RejectsBadInput) {
  Soup m = octahedron();
  m.triangles[5] = 99;
  EXPECT_THROW(m.find(), silclip::InputError);
  m = octahedron();
  m.positions[4] = std::nan("");
  EXPECT_THROW(m.find(), silclip::InputError);
}

}  // namespace
