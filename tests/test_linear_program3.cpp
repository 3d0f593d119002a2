// Tests for geom/linear_program3: the progressive hull's vertex-placement LP (paper §3).
//
// Known optima (a cube's vertices and faces), infeasible and unbounded programs, degenerate ones
// (a flat neighbourhood, nearly parallel planes, zero and tiny normals, duplicates), random
// programs against a brute force over all triples of planes, and the scale / translation
// invariance the hull relies on.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "geom/linear_program3.h"

// Multiplies the number of random cases (compile with -DSILCLIP_LP3_STRESS=100 for a soak).
#ifndef SILCLIP_LP3_STRESS
#define SILCLIP_LP3_STRESS 1
#endif

namespace {

using silclip::LinearProgram3Options;
using silclip::LinearProgram3Status;
using silclip::linear_program3;
using V3 = std::array<double, 3>;

double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 mul(double s, const V3& a) { return {s * a[0], s * a[1], s * a[2]}; }
double norm(const V3& a) { return std::sqrt(dot(a, a)); }
V3 normalized(const V3& a) { return mul(1.0 / norm(a), a); }
double dist_inf(const V3& a, const V3& b) {
  return std::max({std::fabs(a[0] - b[0]), std::fabs(a[1] - b[1]), std::fabs(a[2] - b[2])});
}

// One program: constraints n . (v - p) >= 0, objective c, box (m, h).
struct Program {
  std::vector<double> normals, points;
  V3 c{0, 0, 0}, m{0, 0, 0};
  double h = 1;
  int count() const { return static_cast<int>(normals.size() / 3); }
  void add_constraint(const V3& n, const V3& p) {
    normals.insert(normals.end(), n.begin(), n.end());
    points.insert(points.end(), p.begin(), p.end());
  }
  V3 normal(int i) const { return {normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]}; }
  V3 point(int i) const { return {points[3 * i], points[3 * i + 1], points[3 * i + 2]}; }
};

struct Solution {
  LinearProgram3Status status = LinearProgram3Status::InvalidInput;
  V3 v{0, 0, 0};
  std::vector<unsigned char> tight;
};

Solution solve(const Program& p, const LinearProgram3Options* options = nullptr) {
  Solution s;
  s.tight.assign(p.count(), 7);
  s.status = linear_program3(p.count(), p.normals.data(), p.points.data(), p.c.data(),
                             p.m.data(), p.h, s.v.data(), s.tight.data(), options);
  return s;
}

// The worst violation of a constraint at v, in units of h (positive: v is inside a plane).
double worst_violation(const Program& p, const V3& v) {
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < p.count(); ++i) {
    const V3 n = p.normal(i);
    if (norm(n) == 0) continue;
    worst = std::max(worst, -dot(normalized(n), sub(v, p.point(i))) / p.h);
  }
  return worst;
}

bool all_finite(const V3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// ---- brute force: every vertex of P ∩ box(m, R·h) from three of its planes -----------------

struct BruteForce {
  bool feasible = false;
  double z = std::numeric_limits<double>::infinity();  // min ĉ . (v - m) / h
  std::vector<V3> optimal;  // vertices (relative to m, in units of h) within 1e-12 of z
};

BruteForce brute_force(const Program& p, double R, double feasibility) {
  struct P4 {
    long double a[3], b;
  };
  std::vector<P4> planes;
  for (int k = 0; k < 3; ++k) {
    P4 lo{{0, 0, 0}, -R}, hi{{0, 0, 0}, -R};
    lo.a[k] = 1;
    hi.a[k] = -1;
    planes.push_back(lo);
    planes.push_back(hi);
  }
  for (int i = 0; i < p.count(); ++i) {
    const V3 n = p.normal(i);
    if (norm(n) == 0) continue;
    const V3 a = normalized(n);
    const V3 d = mul(1.0 / p.h, sub(p.point(i), p.m));
    planes.push_back({{a[0], a[1], a[2]}, dot(a, d)});
  }
  const V3 c = norm(p.c) > 0 ? normalized(p.c) : V3{0, 0, 0};
  BruteForce out;
  std::vector<std::pair<double, V3>> vertices;
  const int n = static_cast<int>(planes.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        const long double* A = planes[i].a;
        const long double* B = planes[j].a;
        const long double* C = planes[k].a;
        // Cramer's rule: rows A, B, C; right-hand side the offsets.
        const long double bc[3] = {B[1] * C[2] - B[2] * C[1], B[2] * C[0] - B[0] * C[2],
                                   B[0] * C[1] - B[1] * C[0]};
        const long double ca[3] = {C[1] * A[2] - C[2] * A[1], C[2] * A[0] - C[0] * A[2],
                                   C[0] * A[1] - C[1] * A[0]};
        const long double ab[3] = {A[1] * B[2] - A[2] * B[1], A[2] * B[0] - A[0] * B[2],
                                   A[0] * B[1] - A[1] * B[0]};
        const long double det = A[0] * bc[0] + A[1] * bc[1] + A[2] * bc[2];
        if (std::fabs(static_cast<double>(det)) < 1e-9) continue;
        V3 x;
        for (int e = 0; e < 3; ++e)
          x[e] = static_cast<double>(
              (planes[i].b * bc[e] + planes[j].b * ca[e] + planes[k].b * ab[e]) / det);
        bool ok = true;
        for (const P4& q : planes) {
          const long double s = q.a[0] * x[0] + q.a[1] * x[1] + q.a[2] * x[2] - q.b;
          if (s < -feasibility) {
            ok = false;
            break;
          }
        }
        if (!ok) continue;
        out.feasible = true;
        const double z = dot(c, x);
        vertices.push_back({z, x});
        out.z = std::min(out.z, z);
      }
  for (const auto& [z, x] : vertices)
    if (z <= out.z + 1e-12) out.optimal.push_back(x);
  return out;
}

// ---- random programs ------------------------------------------------------------------------

V3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const V3 v{g(rng), g(rng), g(rng)};
    if (norm(v) > 1e-3) return normalized(v);
  }
}

// A vertex neighbourhood: normals within a cone about an axis, planes through points near m,
// and an objective that pushes inward (sometimes tilted, so the optimum may leave the box);
// for kind 1, anything at all (normals on the whole sphere: often infeasible); for kind 2 the
// tangent planes of a convex cap.
Program random_program(std::uint64_t seed, int kind) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  Program p;
  p.m = {u(rng) * 3, u(rng) * 3, u(rng) * 3};
  p.h = 0.5 + u01(rng);
  const int count = 3 + static_cast<int>(rng() % 18);
  const V3 axis = random_unit(rng);
  const double spread = kind == 1 ? 2.0 : 0.2 + 1.2 * u01(rng);
  for (int i = 0; i < count; ++i) {
    V3 n = add(axis, mul(spread * u01(rng), random_unit(rng)));
    if (kind == 1) n = random_unit(rng);
    n = mul(0.1 + 3 * u01(rng), n);  // unnormalised, as a cross product would be
    const V3 p0 = add(p.m, mul(0.6 * p.h, V3{u(rng), u(rng), u(rng)}));
    p.add_constraint(n, p0);
  }
  p.c = add(axis, mul(0.4 * u01(rng), random_unit(rng)));
  if (kind == 1) p.c = random_unit(rng);
  if (kind == 2) {
    // The tangent planes of a spherical cap about m (a convex vertex neighbourhood); the
    // optimum is near the cap, inside the box.
    p.normals.clear();
    p.points.clear();
    const double radius = p.h * (0.5 + 3 * u01(rng));
    const V3 centre = sub(p.m, mul(radius, axis));
    for (int i = 0; i < count; ++i) {
      const V3 n = normalized(add(axis, mul(0.9 * u01(rng), random_unit(rng))));
      p.add_constraint(mul(0.1 + u01(rng), n), add(centre, mul(radius, n)));
    }
    p.c = add(axis, mul(0.2 * u01(rng), random_unit(rng)));
  }
  return p;
}

// ---- known optima ---------------------------------------------------------------------------

// The cube centre + [-a, a]^3 as six constraints (normals pointing into the cube: v on or
// "outside" each face plane means inside the cube here).
Program cube_program(const V3& centre, double a) {
  Program p;
  for (int k = 0; k < 3; ++k)
    for (int s = -1; s <= 1; s += 2) {
      V3 n{0, 0, 0};
      n[k] = -s;
      V3 q = centre;
      q[k] += s * a;
      p.add_constraint(mul(2.5, n), q);
    }
  return p;
}

TEST(LinearProgram3, CubeVertexForEveryDiagonalObjective) {
  const V3 centre{0.1, 0.2, -0.1};
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      for (int sz = -1; sz <= 1; sz += 2) {
        Program p = cube_program(centre, 0.5);
        p.c = {sx * 1.0, sy * 0.7, sz * 1.3};
        const Solution s = solve(p);
        ASSERT_EQ(s.status, LinearProgram3Status::Optimal);
        const V3 expected{centre[0] - sx * 0.5, centre[1] - sy * 0.5, centre[2] - sz * 0.5};
        EXPECT_LT(dist_inf(s.v, expected), 1e-8) << sx << sy << sz;
        // The three planes through the vertex are tight, the other three not.
        int tight = 0;
        for (int i = 0; i < 6; ++i) {
          EXPECT_LE(s.tight[i], 1);
          tight += s.tight[i];
        }
        EXPECT_EQ(tight, 3);
      }
}

TEST(LinearProgram3, CubeFaceObjectiveGivesTheFacePointNearestM) {
  const V3 centre{0.1, 0.2, -0.1};
  for (int k = 0; k < 3; ++k)
    for (int s = -1; s <= 1; s += 2) {
      Program p = cube_program(centre, 0.5);
      p.c = {0, 0, 0};
      p.c[k] = s * 4.0;
      const Solution r = solve(p);
      ASSERT_EQ(r.status, LinearProgram3Status::Optimal);
      V3 expected{0, 0, 0};  // m = 0 lies within the face's extent on the other axes
      expected[k] = centre[k] - s * 0.5;
      EXPECT_LT(dist_inf(r.v, expected), 1e-8) << k << " " << s;
    }
}

TEST(LinearProgram3, ZeroObjectiveGivesTheFeasiblePointNearestM) {
  Program p = cube_program({0.8, 0.0, 0.0}, 0.5);  // m = 0 outside the cube [0.3, 1.3] x ...
  const Solution r = solve(p);
  ASSERT_EQ(r.status, LinearProgram3Status::Optimal);
  EXPECT_LT(dist_inf(r.v, {0.3, 0.0, 0.0}), 1e-9);
  // m feasible: v = m.
  Program q = cube_program({0.1, 0.0, 0.0}, 0.5);
  const Solution r2 = solve(q);
  ASSERT_EQ(r2.status, LinearProgram3Status::Optimal);
  EXPECT_LT(dist_inf(r2.v, {0, 0, 0}), 1e-15);
}

TEST(LinearProgram3, Infeasible) {
  Program p;
  p.add_constraint({1, 0, 0}, {0.5, 0, 0});   // x >= 0.5
  p.add_constraint({-1, 0, 0}, {0.2, 0, 0});  // x <= 0.2
  p.add_constraint({0, 1, 1}, {0, 0, 0});
  p.c = {1, 1, 1};
  Solution s = solve(p);
  EXPECT_EQ(s.status, LinearProgram3Status::Infeasible);
  EXPECT_EQ(s.v, p.m);
  for (unsigned char t : s.tight) EXPECT_EQ(t, 0);
  // A feasible polytope entirely outside the box is infeasible too (within the box).
  Program far;
  far.add_constraint({1, 0, 0}, {5, 0, 0});  // x >= 5, box half-width 1
  far.c = {1, 0, 0};
  EXPECT_EQ(solve(far).status, LinearProgram3Status::Infeasible);
  // ... also with zero objective.
  far.c = {0, 0, 0};
  EXPECT_EQ(solve(far).status, LinearProgram3Status::Infeasible);
  // Three faces of a thin wedge that closes before the box: x >= 0.3, -x + 0.01 z >= 0, z <= 1.
  Program wedge;
  wedge.add_constraint({1, 0, 0}, {0.3, 0, 0});
  wedge.add_constraint({-1, 0, 0.01}, {0, 0, 0});
  wedge.c = {0, 1, 0};
  EXPECT_EQ(solve(wedge).status, LinearProgram3Status::Infeasible);
}

TEST(LinearProgram3, UnboundedDirectionIsBoxLimited) {
  Program p;
  p.m = {10, 20, 30};
  p.h = 2;
  p.add_constraint({1, 0, 0}, {10, 20, 30});  // x >= m_x
  p.c = {-1, 0, 0};                            // wants x -> +infinity
  const Solution s = solve(p);
  EXPECT_EQ(s.status, LinearProgram3Status::BoxLimited);
  // The best point of the box nearest m: on the face x = m_x + h (up to the objective
  // tolerance: the near-optimal point nearest m lies tol·h inside the face).
  EXPECT_LT(dist_inf(s.v, {12, 20, 30}), 1e-8 * p.h);
  EXPECT_EQ(s.tight[0], 0);
  // No constraint at all, oblique objective: the box corner.
  Program q;
  q.c = {1, -2, 3};
  const Solution s2 = solve(q);
  EXPECT_EQ(s2.status, LinearProgram3Status::BoxLimited);
  EXPECT_LT(dist_inf(s2.v, {-1, 1, -1}), 1e-8);
  // An optimum just outside the box (a cone apex at 1.5 h, the cone reaching into the box)
  // is box-limited too.
  Program apex;
  const V3 tip{1.5, 0, 0};
  for (int i = 0; i < 5; ++i) {
    const double t = 2 * M_PI * i / 5;
    apex.add_constraint({-1, std::cos(t), std::sin(t)}, tip);
  }
  apex.c = {-1, 0, 0};
  EXPECT_EQ(solve(apex).status, LinearProgram3Status::BoxLimited);
  // The same cone pointing away from the box: nothing of it is in the box.
  for (int i = 0; i < 5; ++i) apex.normals[3 * i] = 1;
  apex.c = {1, 0, 0};
  EXPECT_EQ(solve(apex).status, LinearProgram3Status::Infeasible);
  // ... and Optimal at the apex once it is inside.
  Program apex2;
  const V3 tip2{0.9, 0.1, -0.2};
  for (int i = 0; i < 5; ++i) {
    const double t = 2 * M_PI * i / 5;
    apex2.add_constraint({1, std::cos(t), std::sin(t)}, tip2);
  }
  apex2.c = {1, 0, 0};
  const Solution s3 = solve(apex2);
  EXPECT_EQ(s3.status, LinearProgram3Status::Optimal);
  EXPECT_LT(dist_inf(s3.v, tip2), 1e-8);
  for (unsigned char t : s3.tight) EXPECT_EQ(t, 1);
}

// 20 copies of one plane (the faces of a flat neighbourhood, points scattered over the plane,
// normals of various lengths and tiny rounding-like perturbations), objective along the
// plane's normal: every point of the plane in the box is optimal; the answer is the one nearest
// m, whatever the order of the constraints.
Program flat_program(double perturbation, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Program p;
  p.m = {1.0, -2.0, 0.5};
  p.h = 0.25;
  const V3 n = normalized({1, 2, 3});
  const V3 base = add(p.m, mul(0.3 * p.h, n));  // the plane lies 0.3 h from m
  const V3 t1 = normalized({2, -1, 0}), t2 = normalized({3 * 1.0, 6.0, -5.0});
  for (int i = 0; i < 20; ++i) {
    const V3 q = add(base, add(mul(p.h * u(rng), t1), mul(p.h * u(rng), t2)));
    const V3 ni = add(n, mul(perturbation, V3{u(rng), u(rng), u(rng)}));
    p.add_constraint(mul(0.01 + std::fabs(u(rng)), ni), q);
  }
  p.c = mul(3.0, n);  // minimise n . v: down onto the plane
  return p;
}

TEST(LinearProgram3, FlatNeighbourhoodGivesTheOptimumNearestM) {
  for (double perturbation : {0.0, 1e-15, 1e-12}) {
    const Program p = flat_program(perturbation, 3);
    const V3 expected = add(p.m, mul(0.3 * p.h, normalized({1, 2, 3})));
    const Solution s = solve(p);
    ASSERT_EQ(s.status, LinearProgram3Status::Optimal) << perturbation;
    EXPECT_LT(dist_inf(s.v, expected), 1e-8 * p.h) << perturbation;
    // Bit-identical on a second call.
    const Solution again = solve(p);
    EXPECT_EQ(again.v, s.v);
    // The same (to rounding) for every order of the constraints.
    std::mt19937_64 rng(11);
    for (int shuffle = 0; shuffle < 50; ++shuffle) {
      std::vector<int> order(p.count());
      for (int i = 0; i < p.count(); ++i) order[i] = i;
      std::shuffle(order.begin(), order.end(), rng);
      Program q = p;
      q.normals.clear();
      q.points.clear();
      for (int i : order) q.add_constraint(p.normal(i), p.point(i));
      const Solution r = solve(q);
      ASSERT_EQ(r.status, LinearProgram3Status::Optimal);
      EXPECT_LT(dist_inf(r.v, s.v), 1e-9 * p.h) << perturbation << " shuffle " << shuffle;
    }
  }
}

TEST(LinearProgram3, FlatNeighbourhoodWithMOnThePlane) {
  // The usual hull case: m, the edge midpoint, lies on the common plane: v = m.
  Program p = flat_program(0.0, 5);
  const V3 n = normalized({1, 2, 3});
  p.m = add(p.m, mul(0.3 * p.h, n));
  const Solution s = solve(p);
  ASSERT_EQ(s.status, LinearProgram3Status::Optimal);
  EXPECT_LT(dist_inf(s.v, p.m), 1e-12 * p.h);
}

TEST(LinearProgram3, NearlyParallelPlanes) {
  // A V-shaped valley z >= theta x and z >= -theta x + d whose bottom (the exact optimum of
  // min z) lies at x = d / (2 theta).
  auto valley = [](double theta, double d) {
    Program p;
    p.add_constraint({-theta, 0, 1}, {0, 0, 0});
    p.add_constraint({theta, 0, 1}, {0, 0, d});
    p.c = {0, 0, 1};
    return p;
  };
  // Far outside the box with a real slope: refused as box-limited.
  const Solution far = solve(valley(1e-4, 1e-2));  // bottom at x = 50 h
  EXPECT_EQ(far.status, LinearProgram3Status::BoxLimited);
  EXPECT_TRUE(all_finite(far.v));
  // On the box face, up to the tie-break: the near-optimal points (within tol = 1e-9 of the
  // value) reach tol / theta = 1e-5 back from the face.
  EXPECT_LT(dist_inf(far.v, {1, 0, 1e-2 - 1e-4}), 2e-5);
  EXPECT_GT(far.v[0], 1 - 2e-5);
  // Inside the box: found.
  const Solution near = solve(valley(1e-2, 1e-2));  // bottom at x = 0.5 h
  EXPECT_EQ(near.status, LinearProgram3Status::Optimal);
  EXPECT_LT(dist_inf(near.v, {0.5, 0, 5e-3}), 1e-7);
  // Planes parallel to rounding: the bottom "at" x = 5 h is an artefact, the whole strip is
  // optimal within the tolerance: no spike, the point nearest m.
  const Solution flat = solve(valley(1e-13, 1e-12));
  EXPECT_EQ(flat.status, LinearProgram3Status::Optimal);
  EXPECT_LT(dist_inf(flat.v, {0, 0, 1e-12}), 1e-9);
  // Exactly parallel and distinct: the upper one wins.
  Program par;
  par.add_constraint({0, 0, 1}, {0, 0, 0.1});
  par.add_constraint({0, 0, 2}, {0.3, 0.3, 0.2});
  par.add_constraint({0, 0, 1e-3}, {0.3, 0.3, -0.2});
  par.c = {0, 0, 1};
  const Solution s = solve(par);
  EXPECT_EQ(s.status, LinearProgram3Status::Optimal);
  EXPECT_LT(dist_inf(s.v, {0, 0, 0.2}), 1e-12);
  EXPECT_EQ(s.tight[0], 0);
  EXPECT_EQ(s.tight[1], 1);
  // A thin slab: x >= 0 and x <= 1e-11 (opposite normals): feasible, v on it.
  Program slab;
  slab.add_constraint({1, 0, 0}, {0, 0, 0});
  slab.add_constraint({-1, 1e-14, 0}, {1e-11, 0, 0});
  slab.c = {1, 0.1, 0};
  const Solution s2 = solve(slab);
  EXPECT_NE(s2.status, LinearProgram3Status::Infeasible);
  EXPECT_LT(worst_violation(slab, s2.v), 1e-9);
}

TEST(LinearProgram3, TinyAndZeroNormals) {
  // A zero normal is no constraint; a tiny one counts in full.
  Program p = cube_program({0, 0, 0}, 0.5);
  p.add_constraint({0, 0, 0}, {100, 100, 100});
  p.add_constraint({1e-300, 0, 0}, {0.25, 0, 0});  // x >= 0.25
  p.add_constraint({0, 0, -1e-200}, {0, 0, 0.3});  // z <= 0.3
  p.c = {1, 1, -1};
  const Solution s = solve(p);
  ASSERT_EQ(s.status, LinearProgram3Status::Optimal);
  EXPECT_LT(dist_inf(s.v, {0.25, -0.5, 0.3}), 1e-8);
  EXPECT_EQ(s.tight[6], 0);
  EXPECT_EQ(s.tight[7], 1);
  EXPECT_EQ(s.tight[8], 1);
  // Huge normals too.
  Program q = cube_program({0, 0, 0}, 0.5);
  q.add_constraint({1e300, 0, 0}, {0.25, 0, 0});
  q.c = {1, 1, -1};
  const Solution s2 = solve(q);
  ASSERT_EQ(s2.status, LinearProgram3Status::Optimal);
  EXPECT_LT(dist_inf(s2.v, {0.25, -0.5, 0.5}), 1e-8);
}

TEST(LinearProgram3, InvalidInputsAndLimits) {
  Program p = cube_program({0, 0, 0}, 0.5);
  p.c = {1, 1, 1};
  double v[3] = {7, 7, 7};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // h <= 0, NaN in points / normals / c / m, infinite h.
  for (double h : {0.0, -1.0, nan, inf}) {
    EXPECT_EQ(linear_program3(6, p.normals.data(), p.points.data(), p.c.data(), p.m.data(), h, v),
              LinearProgram3Status::InvalidInput);
    EXPECT_EQ(V3({v[0], v[1], v[2]}), p.m);
  }
  {
    Program q = p;
    q.points[4] = nan;
    EXPECT_EQ(solve(q).status, LinearProgram3Status::InvalidInput);
    q = p;
    q.normals[2] = inf;
    EXPECT_EQ(solve(q).status, LinearProgram3Status::InvalidInput);
    q = p;
    q.c[1] = nan;
    EXPECT_EQ(solve(q).status, LinearProgram3Status::InvalidInput);
    q = p;
    q.m[0] = nan;
    const Solution s = solve(q);
    EXPECT_EQ(s.status, LinearProgram3Status::InvalidInput);
    EXPECT_TRUE(all_finite(s.v));
    // (p - m) / h overflows.
    q = p;
    q.points[0] = 1e308;
    q.m = {-1e308, 0, 0};
    EXPECT_EQ(solve(q).status, LinearProgram3Status::InvalidInput);
  }
  LinearProgram3Options bad;
  bad.feasibility_tolerance = -1;
  EXPECT_EQ(solve(p, &bad).status, LinearProgram3Status::InvalidInput);
  // Counts.
  EXPECT_EQ(linear_program3(-1, nullptr, nullptr, p.c.data(), p.m.data(), 1, v),
            LinearProgram3Status::InvalidInput);
  Program big;
  for (int i = 0; i < silclip::kLinearProgram3MaxConstraints + 1; ++i)
    big.add_constraint({0, 0, 1}, {0, 0, -1});
  big.c = {0, 0, 1};
  EXPECT_EQ(solve(big).status, LinearProgram3Status::TooManyConstraints);
  big.normals.resize(3 * silclip::kLinearProgram3MaxConstraints);
  big.points.resize(3 * silclip::kLinearProgram3MaxConstraints);
  const Solution s = solve(big);
  EXPECT_EQ(s.status, LinearProgram3Status::Optimal);
  EXPECT_LT(dist_inf(s.v, {0, 0, -1}), 1e-8);
  // No constraints, zero objective: v = m.
  Program none;
  none.m = {3, 4, 5};
  EXPECT_EQ(solve(none).status, LinearProgram3Status::Optimal);
  EXPECT_EQ(solve(none).v, none.m);
  EXPECT_STREQ(silclip::linear_program3_status_name(LinearProgram3Status::BoxLimited),
               "box_limited");
}

TEST(LinearProgram3, OutwardMarginLeavesVStrictlyOutside) {
  Program p = cube_program({0.1, 0.2, -0.1}, 0.5);
  p.c = {1, 0.7, 1.3};
  LinearProgram3Options o;
  o.outward_margin = 1e-9;
  const Solution s = solve(p, &o);
  ASSERT_EQ(s.status, LinearProgram3Status::Optimal);
  EXPECT_LT(worst_violation(p, s.v), -0.5e-9);
  EXPECT_LT(dist_inf(s.v, {-0.4, -0.3, -0.6}), 1e-8);
}

// The programs of the progressive hull itself: every edge collapse of a noisy UV sphere (outer:
// v outside every face around the edge; inner: the same on the reversed mesh), with c the
// gradient of the volume after the collapse. On a convex surface each outer program has an
// optimum near the edge; placing v there never lowers the volume; and the answer is the same
// after scaling and translating the mesh.
struct Mesh {
  std::vector<V3> p;
  std::vector<std::array<int, 3>> f;
};

Mesh noisy_sphere(bool reversed) {
  Mesh m;
  const int rings = 10, segments = 20;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments, r = 1 + 0.01 * u(rng);
      m.p.push_back({r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph),
                     r * std::cos(th)});
    }
  const int top = static_cast<int>(m.p.size());
  m.p.push_back({0, 0, 1});
  const int bottom = top + 1;
  m.p.push_back({0, 0, -1});
  auto id = [&](int i, int j) { return (i - 1) * segments + j % segments; };
  for (int j = 0; j < segments; ++j) {
    m.f.push_back({top, id(1, j), id(1, j + 1)});
    m.f.push_back({bottom, id(rings - 1, j + 1), id(rings - 1, j)});
  }
  for (int i = 1; i < rings - 1; ++i)
    for (int j = 0; j < segments; ++j) {
      m.f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  if (reversed)
    for (auto& t : m.f) std::swap(t[1], t[2]);
  return m;
}

V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The placement program of collapsing edge (a, b), with the mesh mapped by x -> s x + t; before
// and after (optional) receive the faces around the edge before the collapse and the two other
// corners of each face around v after it, relative to m.
Program collapse_program(const Mesh& mesh, int a, int b, double s, const V3& t,
                         std::vector<std::array<V3, 3>>* before,
                         std::vector<std::array<V3, 2>>* after) {
  auto pos = [&](int i) { return add(mul(s, mesh.p[i]), t); };
  Program p;
  p.m = mul(0.5, add(pos(a), pos(b)));
  double longest = 0;
  for (const auto& f : mesh.f) {
    const bool ha = f[0] == a || f[1] == a || f[2] == a, hb = f[0] == b || f[1] == b || f[2] == b;
    if (!ha && !hb) continue;
    const V3 p0 = pos(f[0]), p1 = pos(f[1]), p2 = pos(f[2]);
    // Normals from the (mapped) corners' differences, as a caller computes them.
    p.add_constraint(cross(sub(p1, p0), sub(p2, p0)), p0);
    longest = std::max({longest, norm(sub(p1, p0)), norm(sub(p2, p1)), norm(sub(p0, p2))});
    if (before) before->push_back({sub(p0, p.m), sub(p1, p.m), sub(p2, p.m)});
    if (ha && hb) continue;  // the two faces on the edge disappear
    int k = 0;
    while (f[k] != a && f[k] != b) ++k;
    const V3 q1 = sub(pos(f[(k + 1) % 3]), p.m), q2 = sub(pos(f[(k + 2) % 3]), p.m);
    // volume of (v, q1, q2) about m is (v - m) . (q1 x q2) / 6
    p.c = add(p.c, mul(1.0 / 6, cross(q1, q2)));
    if (after) after->push_back({q1, q2});
  }
  p.h = 2 * longest;
  return p;
}

TEST(LinearProgram3, EdgeCollapsesOfASphere) {
  for (bool reversed : {false, true}) {
    const Mesh mesh = noisy_sphere(reversed);
    std::vector<std::pair<int, int>> edges;
    for (const auto& f : mesh.f)
      for (int k = 0; k < 3; ++k)
        if (f[k] < f[(k + 1) % 3]) edges.push_back({f[k], f[(k + 1) % 3]});
    int optimal = 0;
    for (const auto& [a, b] : edges) {
      std::vector<std::array<V3, 3>> before;
      std::vector<std::array<V3, 2>> after;
      const Program p = collapse_program(mesh, a, b, 1.0, {0, 0, 0}, &before, &after);
      const Solution s = solve(p);
      ASSERT_NE(s.status, LinearProgram3Status::Infeasible) << a << " " << b;
      optimal += s.status == LinearProgram3Status::Optimal;
      EXPECT_LT(worst_violation(p, s.v), 1e-9) << a << " " << b;
      if (!reversed) {
        EXPECT_EQ(s.status, LinearProgram3Status::Optimal) << a << " " << b;
        double change = 0;
        const V3 v = sub(s.v, p.m);
        for (const auto& q : after) change += dot(v, cross(q[0], q[1])) / 6;
        for (const auto& q : before) change -= dot(q[0], cross(q[1], q[2])) / 6;
        EXPECT_GE(change, -1e-12) << a << " " << b;
      }
      for (double scale : {1e-4, 1e4}) {
        const V3 shift = mul(1e3 * p.h * scale, V3{0.3, -1.0, 0.6});
        const Program q = collapse_program(mesh, a, b, scale, shift, nullptr, nullptr);
        const Solution r = solve(q);
        EXPECT_EQ(r.status, s.status) << a << " " << b << " scale " << scale;
        const V3 x = mul(1.0 / p.h, sub(s.v, p.m)), y = mul(1.0 / q.h, sub(r.v, q.m));
        EXPECT_LT(dist_inf(x, y), 1e-8) << a << " " << b << " scale " << scale;
      }
    }
    EXPECT_GT(optimal, static_cast<int>(edges.size()) * 9 / 10) << reversed;
  }
}

// Random programs against the brute force. A case is judged only when the brute force is
// unambiguous: feasibility the same at tolerances 1e-12 and 1e-6, and the gap between the best
// values over B and over 2B either clearly zero or clearly more than the tolerance.
TEST(LinearProgram3, RandomProgramsAgreeWithBruteForce) {
  int judged = 0, optimal = 0, box_limited = 0, infeasible = 0;
  const int kSeeds = 600 * SILCLIP_LP3_STRESS;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const Program p = random_program(1000 + seed, seed % 3);
    const Solution s = solve(p);
    ASSERT_TRUE(all_finite(s.v)) << seed;
    const BruteForce strict = brute_force(p, 1.0, 1e-12), loose = brute_force(p, 1.0, 1e-6);
    if (strict.feasible != loose.feasible) continue;
    if (!strict.feasible) {
      EXPECT_EQ(s.status, LinearProgram3Status::Infeasible) << seed;
      ++judged, ++infeasible;
      continue;
    }
    const BruteForce wide = brute_force(p, 2.0, 1e-12);
    ASSERT_TRUE(wide.feasible);
    const double gap = strict.z - wide.z;
    if (gap > 1e-11 && gap < 1e-6) continue;
    ++judged;
    const V3 x = mul(1.0 / p.h, sub(s.v, p.m));
    const double z = dot(normalized(p.c), x);
    EXPECT_EQ(s.status, gap >= 1e-6 ? LinearProgram3Status::BoxLimited
                                    : LinearProgram3Status::Optimal)
        << seed << " gap " << gap;
    (gap >= 1e-6 ? box_limited : optimal) += 1;
    EXPECT_NEAR(z, strict.z, 1e-8) << seed;
    EXPECT_LT(worst_violation(p, s.v), 1e-9) << seed;
    EXPECT_LT(dist_inf(x, {0, 0, 0}), 1 + 1e-9) << seed;
    // v is the near-optimal point nearest m: no optimal vertex is nearer.
    for (const V3& y : strict.optimal) EXPECT_GE(norm(y), norm(x) - 1e-7) << seed;
    // Tight flags agree with the distances.
    for (int i = 0; i < p.count(); ++i) {
      const double d = dot(normalized(p.normal(i)), sub(s.v, p.point(i))) / p.h;
      if (d < 1e-9) {
        EXPECT_EQ(s.tight[i], 1) << seed << " " << i;
      } else if (d > 1e-7) {
        EXPECT_EQ(s.tight[i], 0) << seed << " " << i;
      }
    }
  }
  std::printf("judged %d of %d: optimal %d, box-limited %d, infeasible %d\n", judged, kSeeds,
              optimal, box_limited, infeasible);
  EXPECT_GT(judged, kSeeds * 9 / 10);
  EXPECT_GT(optimal, kSeeds / 4);
  EXPECT_GT(box_limited, kSeeds / 20);
  EXPECT_GT(infeasible, kSeeds / 20);
}

// The same program scaled by s (points, m, h by s; normals and c by s^2, as area-weighted
// normals are) and translated by 1e3 box widths gives the same (v - m) / h.
Program transformed(const Program& p, double s, const V3& offset) {
  Program q;
  q.h = p.h * s;
  q.m = add(mul(s, p.m), offset);
  q.c = mul(s * s, p.c);
  for (int i = 0; i < p.count(); ++i)
    q.add_constraint(mul(s * s, p.normal(i)), add(mul(s, p.point(i)), offset));
  return q;
}

TEST(LinearProgram3, ScaleAndTranslationInvariance) {
  std::vector<Program> programs;
  for (int seed = 0; seed < 200 * SILCLIP_LP3_STRESS; ++seed)
    programs.push_back(random_program(77 + seed, seed % 3));
  programs.push_back(flat_program(0.0, 1));
  programs.push_back(flat_program(1e-13, 2));
  {
    Program cube = cube_program({0.1, 0.2, -0.1}, 0.5);
    cube.c = {0, 0, 1};
    programs.push_back(cube);
  }
  int compared = 0;
  for (size_t k = 0; k < programs.size(); ++k) {
    const Program& p = programs[k];
    const Solution s = solve(p);
    const V3 x = mul(1.0 / p.h, sub(s.v, p.m));
    for (double scale : {1e-4, 1e4, 1.0}) {
      for (double shift : {0.0, 1e3}) {
        if (scale == 1.0 && shift == 0.0) continue;
        const V3 offset = mul(shift * p.h * scale, V3{1.0, -0.7, 0.3});
        const Program q = transformed(p, scale, offset);
        const Solution r = solve(q);
        ASSERT_TRUE(all_finite(r.v));
        EXPECT_EQ(r.status, s.status) << k << " scale " << scale << " shift " << shift;
        if (r.status != s.status || s.status == LinearProgram3Status::Infeasible) continue;
        const V3 y = mul(1.0 / q.h, sub(r.v, q.m));
        // Measured: at most 3e-12 over 4,000 programs (the rounding of the transformed inputs
        // through the conditioning of the vertex).
        EXPECT_LT(dist_inf(x, y), 1e-10)
            << k << " scale " << scale << " shift " << shift;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 500);
}

// Degenerate random inputs: duplicated planes, zero and tiny normals, coincident points, zero
// or tiny objectives, extreme scales. Never a NaN, never a crash, v within the box.
TEST(LinearProgram3, NoNaNOnDegenerateInputs) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 3000 * SILCLIP_LP3_STRESS; ++trial) {
    Program p;
    const double scale = std::pow(10.0, static_cast<int>(rng() % 17) - 8);
    p.h = scale * (0.1 + std::fabs(u(rng)));
    p.m = mul(scale * 10, V3{u(rng), u(rng), u(rng)});
    const int count = static_cast<int>(rng() % 30);
    std::vector<V3> base_normals = {random_unit(rng), random_unit(rng), random_unit(rng)};
    for (int i = 0; i < count; ++i) {
      V3 n = base_normals[rng() % 3];
      switch (rng() % 5) {
        case 0: n = {0, 0, 0}; break;
        case 1: n = mul(1e-200, n); break;
        case 2: n = add(n, mul(1e-14, random_unit(rng))); break;
        case 3: n = mul(-1.0, n); break;
        default: break;
      }
      V3 q = p.m;
      if (rng() % 2) q = add(q, mul(p.h * std::pow(10.0, -static_cast<int>(rng() % 14)),
                                    V3{u(rng), u(rng), u(rng)}));
      p.add_constraint(n, q);
      if (rng() % 4 == 0) p.add_constraint(n, q);  // duplicate
    }
    switch (rng() % 4) {
      case 0: p.c = {0, 0, 0}; break;
      case 1: p.c = mul(1e-250, base_normals[0]); break;
      case 2: p.c = base_normals[rng() % 3]; break;
      default: p.c = random_unit(rng); break;
    }
    if (p.count() > silclip::kLinearProgram3MaxConstraints) continue;
    const Solution s = solve(p);
    ASSERT_TRUE(all_finite(s.v)) << trial;
    ASSERT_TRUE(s.status == LinearProgram3Status::Optimal ||
                s.status == LinearProgram3Status::BoxLimited ||
                s.status == LinearProgram3Status::Infeasible)
        << trial << " " << silclip::linear_program3_status_name(s.status);
    if (s.status != LinearProgram3Status::Infeasible) {
      EXPECT_LE(dist_inf(s.v, p.m), p.h * (1 + 1e-9)) << trial;
      EXPECT_LT(worst_violation(p, s.v), 1e-9) << trial;
    }
    for (unsigned char t : s.tight) ASSERT_LE(t, 1);
  }
}

}  // namespace
