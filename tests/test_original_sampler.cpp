// Tests of OriginalSampler (paper §4): normal shooting along ±n and the closest-point
// parametrisation, checked against brute force over every triangle, on spheres whose faceting is
// measured, far from the origin, and on degenerate input.
#include "bake/original_sampler.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "mesh/builtin_models.h"

namespace {

using silclip::OriginalSampler;
using silclip::RawMesh;
using silclip::SampleHit;

constexpr std::uint32_t kNone = 0xffffffffu;

using V3 = glm::dvec3;  // GLM's vector algebra (a project dependency)
using glm::cross;
using glm::dot;
double norm(V3 a) { return glm::length(a); }
V3 unit(V3 a) { return glm::normalize(a); }

V3 vertex(const RawMesh& m, std::uint32_t v) {
  return {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
}
V3 corner(const RawMesh& m, std::size_t f, int k) { return vertex(m, m.triangles[3 * f + k]); }
V3 position(const SampleHit& h) { return {h.position[0], h.position[1], h.position[2]}; }
V3 on_face(const RawMesh& m, const SampleHit& h) {
  const V3 a = corner(m, h.face, 0), b = corner(m, h.face, 1), c = corner(m, h.face, 2);
  return a + double(h.u) * (b - a) + double(h.v) * (c - a);
}

V3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    const V3 d{g(rng), g(rng), g(rng)};
    if (norm(d) > 1e-3) return unit(d);
  }
}

void push(std::vector<float>& a, V3 p) {
  a.push_back(static_cast<float>(p.x));
  a.push_back(static_cast<float>(p.y));
  a.push_back(static_cast<float>(p.z));
}
V3 at(const std::vector<float>& a, std::size_t i) { return {a[3 * i], a[3 * i + 1], a[3 * i + 2]}; }

// Distance from p to the segment ab.
double segment_distance(V3 p, V3 a, V3 b) {
  const V3 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * ab));
}

// Distance from p to triangle abc, by a method other than the sampler's: the foot of the
// perpendicular when it falls inside (sign test of three sub-triangles), else the nearest edge.
double triangle_distance(V3 p, V3 a, V3 b, V3 c) {
  const V3 n = cross(b - a, c - a);
  const double nn = dot(n, n);
  double d = std::min({segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
  if (nn > 1e-24) {
    const V3 foot = p - (dot(p - a, n) / nn) * n;
    if (dot(cross(b - a, foot - a), n) >= 0 && dot(cross(c - b, foot - b), n) >= 0 &&
        dot(cross(a - c, foot - c), n) >= 0)
      d = std::min(d, std::fabs(dot(p - a, n)) / std::sqrt(nn));
  }
  return d;
}

double brute_closest(const RawMesh& m, V3 p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const std::uint32_t* t = &m.triangles[3 * f];
    if (t[0] >= m.vertex_count() || t[1] >= m.vertex_count() || t[2] >= m.vertex_count()) continue;
    best = std::min(best, triangle_distance(p, corner(m, f, 0), corner(m, f, 1), corner(m, f, 2)));
  }
  return best;
}

// Smallest |t| over the line p + t·d (d unit) meeting the mesh, |t| ≤ limit (Möller–Trumbore in double).
double brute_line(const RawMesh& m, V3 p, V3 d, double limit) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const V3 a = corner(m, f, 0), e1 = corner(m, f, 1) - a, e2 = corner(m, f, 2) - a;
    const V3 h = cross(d, e2);
    const double det = dot(e1, h);
    if (std::fabs(det) < 1e-300) continue;
    const V3 s = p - a;
    const double u = dot(s, h) / det;
    const V3 q = cross(s, e1);
    const double v = dot(d, q) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    const double t = dot(e2, q) / det;
    if (std::fabs(t) <= limit) best = std::min(best, std::fabs(t));
  }
  return best;
}

// The hit lies on its face: valid barycentrics, the position is the one they give, and the face's
// plane contains it.
void expect_on_face(const RawMesh& m, const SampleHit& h, double tol) {
  ASSERT_LT(h.face, m.face_count());
  EXPECT_GE(h.u, -1e-6f);
  EXPECT_GE(h.v, -1e-6f);
  EXPECT_LE(h.u + h.v, 1 + 1e-6f);
  const V3 q = position(h);
  EXPECT_LT(norm(q - on_face(m, h)), tol);
  const V3 a = corner(m, h.face, 0);
  const V3 n = unit(cross(corner(m, h.face, 1) - a, corner(m, h.face, 2) - a));
  EXPECT_LT(std::fabs(dot(q - a, n)), tol);
}

// 1 − the smallest distance from the origin to a face's plane: how far the faceted unit sphere
// comes inside the true one.
double faceting_depth(const RawMesh& m) {
  double h = 1;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const V3 a = corner(m, f, 0);
    h = std::min(h, std::fabs(dot(a, unit(cross(corner(m, f, 1) - a, corner(m, f, 2) - a)))));
  }
  return 1 - h;
}

RawMesh translated(RawMesh m, V3 t) {
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    m.positions[3 * i] += t.x;
    m.positions[3 * i + 1] += t.y;
    m.positions[3 * i + 2] += t.z;
  }
  return m;
}

// The cube [-1, 1]³, 12 faces, counter-clockwise from outside.
RawMesh cube() {
  RawMesh m;
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) m.positions.push_back((i >> k) & 1 ? 1.0 : -1.0);
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads)
    for (std::uint32_t t : {q[0], q[1], q[2], q[0], q[2], q[3]}) m.triangles.push_back(t);
  return m;
}

TEST(OriginalSampler, ShootsRadiallyOntoAFineSphere) {
  const RawMesh sphere = silclip::make_icosphere(5);
  const double depth = faceting_depth(sphere);
  ASSERT_GT(depth, 1e-5);
  ASSERT_LT(depth, 1e-3);
  OriginalSampler sampler(sphere);
  EXPECT_NEAR(sampler.bounding_diagonal(), 2 * std::sqrt(3.0), 0.05);

  std::mt19937_64 rng(1);
  std::vector<float> points, directions;
  const std::size_t n = 5000;
  for (std::size_t i = 0; i < n; ++i) {
    const V3 d = random_unit(rng);
    push(points, 1.05 * d);
    push(directions, (i % 2 ? -0.3 : 2.0) * d);  // outward and inward, not unit
  }
  std::vector<SampleHit> hits(n);
  sampler.shoot(points.data(), directions.data(), n, 0.2f, hits.data());
  for (std::size_t i = 0; i < n; ++i) {
    const SampleHit& h = hits[i];
    SCOPED_TRACE(i);
    ASSERT_EQ(h.fallback, 0);
    expect_on_face(sphere, h, 1e-6);
    const V3 p = at(points, i), q = position(h);
    EXPECT_GE(norm(q), 1 - depth - 1e-6);
    EXPECT_LE(norm(q), 1 + 1e-6);
    EXPECT_LT(norm(cross(q - p, unit(p))), 1e-5);  // on the radial line
    EXPECT_GT(dot(q, p), 0);                       // the near side
    EXPECT_NEAR(h.distance, norm(p - q), 1e-6);
    EXPECT_NEAR(h.distance, 0.05, depth + 1e-6);
  }
}

TEST(OriginalSampler, FallsBackToTheClosestPointBeyondTheLimit) {
  const RawMesh sphere = silclip::make_icosphere(4);
  OriginalSampler sampler(sphere);
  std::mt19937_64 rng(2);
  std::vector<float> points, directions;
  const std::size_t n = 1000;
  for (std::size_t i = 0; i < n; ++i) {
    const V3 d = random_unit(rng);
    push(points, 1.5 * d);
    push(directions, d);
  }
  std::vector<SampleHit> shot(n), near(n), closest(n);
  sampler.shoot(points.data(), directions.data(), n, 0.1f, shot.data());
  sampler.shoot(points.data(), directions.data(), n, 0.6f, near.data());
  sampler.closest(points.data(), n, closest.data());
  for (std::size_t i = 0; i < n; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(shot[i].fallback, 1);
    EXPECT_EQ(near[i].fallback, 0);
    EXPECT_EQ(closest[i].fallback, 0);
    EXPECT_EQ(shot[i].face, closest[i].face);
    EXPECT_EQ(shot[i].distance, closest[i].distance);
    EXPECT_LT(norm(position(shot[i]) - position(closest[i])), 1e-7);
    EXPECT_NEAR(shot[i].distance, brute_closest(sphere, at(points, i)), 1e-6);
    EXPECT_NEAR(shot[i].distance, 0.5, 1e-2);
  }
}

TEST(OriginalSampler, ClosestAgreesWithBruteForce) {
  const RawMesh sphere = silclip::make_icosphere(2);
  OriginalSampler sampler(sphere);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(0, 1);
  std::vector<float> points;
  const std::size_t n = 2000;
  for (std::size_t i = 0; i < n; ++i) {
    double r;
    if (i % 4 == 0) r = 0.9 * uni(rng);              // inside
    else if (i % 4 == 1) r = 2 + 18 * uni(rng);      // far
    else r = 0.95 + 0.1 * uni(rng);                  // near, both sides
    push(points, r * random_unit(rng));
  }
  std::vector<SampleHit> hits(n);
  sampler.closest(points.data(), n, hits.data());
  for (std::size_t i = 0; i < n; ++i) {
    SCOPED_TRACE(i);
    const V3 p = at(points, i);
    const double d = brute_closest(sphere, p);
    EXPECT_NEAR(hits[i].distance, d, 1e-5 * d + 1e-9);
    EXPECT_NEAR(norm(position(hits[i]) - p), d, 1e-5 * d + 1e-6);
    expect_on_face(sphere, hits[i], 1e-6);
  }
  // One scalene triangle: every Voronoi region (three vertices, three edges, the face) is the answer
  // for some of the points, with no neighbour to mask a wrong one.
  RawMesh tri;
  tri.positions = {0.1, -0.2, 0.0, 1.3, 0.1, 0.2, 0.4, 0.9, -0.3};
  tri.triangles = {0, 1, 2};
  OriginalSampler one(tri);
  std::uniform_real_distribution<double> box(-1, 2);
  std::vector<float> q;
  for (std::size_t i = 0; i < n; ++i) push(q, {box(rng), box(rng), box(rng)});
  sampler.closest(q.data(), 0, hits.data());  // an empty batch is fine
  one.closest(q.data(), n, hits.data());
  for (std::size_t i = 0; i < n; ++i) {
    SCOPED_TRACE(i);
    const double d = brute_closest(tri, at(q, i));
    EXPECT_NEAR(hits[i].distance, d, 1e-5 * d + 1e-9);
    expect_on_face(tri, hits[i], 1e-6);
  }
}

TEST(OriginalSampler, ShootsAlongBothPlusAndMinusTheNormal) {
  const RawMesh sphere = silclip::make_icosphere(4);
  OriginalSampler sampler(sphere);
  // Inside, pointing at the far side (+n reaches x ≈ −1 at t ≈ 1.6), and outside pointing away
  // from the sphere: the near side is found along −n in both.
  const std::vector<float> points = {0.6f, 0, 0, 0.6f, 0, 0, 1.3f, 0, 0};
  const std::vector<float> directions = {-1, 0, 0, 1, 0, 0, 1, 0, 0};
  std::vector<SampleHit> hits(3);
  sampler.shoot(points.data(), directions.data(), 3, 10.0f, hits.data());
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(hits[i].fallback, 0);
    EXPECT_GT(hits[i].position[0], 0.99f);
    EXPECT_NEAR(hits[i].distance, std::fabs(points[3 * i] - 1), 1e-3);
  }
  // Random lines from inside and near the sphere: the smallest |t| of a brute-force line test.
  const RawMesh coarse = silclip::make_icosphere(3);
  OriginalSampler coarse_sampler(coarse);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> uni(0, 1);
  std::vector<float> p, d;
  const std::size_t n = 1000;
  for (std::size_t i = 0; i < n; ++i) {
    push(p, (0.1 + 1.1 * uni(rng)) * random_unit(rng));
    push(d, random_unit(rng));
  }
  std::vector<SampleHit> out(n);
  const float limit = 1.5f;
  coarse_sampler.shoot(p.data(), d.data(), n, limit, out.data());
  std::size_t found = 0;
  for (std::size_t i = 0; i < n; ++i) {
    SCOPED_TRACE(i);
    const double t = brute_line(coarse, at(p, i), unit(at(d, i)), limit);
    if (std::isfinite(t) && t < limit - 1e-4) {
      ++found;
      EXPECT_EQ(out[i].fallback, 0);
      EXPECT_NEAR(out[i].distance, t, 1e-5);
      expect_on_face(coarse, out[i], 1e-6);
    } else if (!std::isfinite(t)) {
      EXPECT_EQ(out[i].fallback, 1);
    }
  }
  EXPECT_GT(found, n / 2);
}

TEST(OriginalSampler, TranslationByTenThousandKeepsTheResults) {
  const RawMesh sphere = silclip::make_icosphere(3);
  const V3 offset{1e4, -1e4, 1e4};
  const RawMesh far = translated(sphere, offset);
  OriginalSampler here(sphere), there(far);
  EXPECT_NEAR(here.bounding_diagonal(), there.bounding_diagonal(), 1e-9);

  // Absolute float points near 1e4 and the same points relative to the offset (exact in float).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(0, 1);
  std::vector<float> abs_points, rel_points, directions;
  const std::size_t n = 2000;
  for (std::size_t i = 0; i < n; ++i) {
    const V3 d = random_unit(rng);
    const V3 r = (0.8 + 0.5 * uni(rng)) * d;
    push(abs_points, r + offset);
    const V3 a = at(abs_points, i);
    push(rel_points, a - offset);
    ASSERT_EQ(double(rel_points[3 * i]), a.x - offset.x);
    push(directions, d);
  }
  std::vector<SampleHit> h_shoot(n), t_shoot(n), h_closest(n), t_closest(n);
  here.shoot(rel_points.data(), directions.data(), n, 1.0f, h_shoot.data());
  there.shoot(abs_points.data(), directions.data(), n, 1.0f, t_shoot.data());
  here.closest(rel_points.data(), n, h_closest.data());
  there.closest(abs_points.data(), n, t_closest.data());
  for (const auto* pair : {&h_shoot, &h_closest}) {
    const std::vector<SampleHit>& h = *pair;
    const std::vector<SampleHit>& t = pair == &h_shoot ? t_shoot : t_closest;
    for (std::size_t i = 0; i < n; ++i) {
      SCOPED_TRACE(i);
      EXPECT_EQ(h[i].fallback, t[i].fallback);
      EXPECT_NEAR(t[i].distance, h[i].distance, 1e-5 * h[i].distance + 1e-6);
      // The same point of the surface: same face and barycentrics, or (on an edge) the same place.
      const V3 qh = on_face(sphere, h[i]), qt = on_face(sphere, t[i]);
      EXPECT_LT(norm(qh - qt), 1e-5);
      if (h[i].face == t[i].face) {
        EXPECT_NEAR(h[i].u, t[i].u, 1e-5);
        EXPECT_NEAR(h[i].v, t[i].v, 1e-5);
      }
      // Absolute positions are floats near 1e4: within their rounding (ulp 2^-10).
      EXPECT_LT(norm(position(t[i]) - offset - qh), 1.5e-3);
    }
  }
}

TEST(OriginalSampler, PointsOnTheSurfaceAreAtDistanceZero) {
  // A sphere whose vertices are floats, and a cube whose face points are floats exactly on it.
  RawMesh sphere = silclip::make_icosphere(3);
  for (double& x : sphere.positions) x = static_cast<float>(x);
  OriginalSampler s(sphere);
  std::vector<float> points(sphere.positions.begin(), sphere.positions.end()), directions;
  const std::size_t nv = sphere.vertex_count();
  for (std::size_t i = 0; i < nv; ++i) push(directions, at(points, i));
  std::vector<SampleHit> shot(nv), closest(nv);
  s.closest(points.data(), nv, closest.data());
  s.shoot(points.data(), directions.data(), nv, 0.1f, shot.data());
  for (std::size_t i = 0; i < nv; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(closest[i].distance, 0.0f);
    EXPECT_LE(shot[i].distance, 1e-7f);
    EXPECT_LT(norm(position(shot[i]) - at(points, i)), 1e-7);
  }

  const RawMesh box = cube();
  OriginalSampler b(box);
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<float> uni(-1, 1);
  std::vector<float> p, d;
  const std::size_t n = 600;
  for (std::size_t i = 0; i < n; ++i) {
    float x[3] = {uni(rng), uni(rng), uni(rng)};
    x[i % 3] = (i / 3) % 2 ? 1.0f : -1.0f;
    p.insert(p.end(), x, x + 3);
    push(d, random_unit(rng));
  }
  std::vector<SampleHit> bs(n), bc(n);
  b.shoot(p.data(), d.data(), n, 0.5f, bs.data());
  b.closest(p.data(), n, bc.data());
  for (std::size_t i = 0; i < n; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(bc[i].distance, 0.0f);
    EXPECT_EQ(bs[i].distance, 0.0f);
    EXPECT_EQ(bs[i].fallback, 0);
  }
}

TEST(OriginalSampler, ZeroOrNonFiniteDirectionUsesTheClosestPoint) {
  const RawMesh sphere = silclip::make_icosphere(3);
  OriginalSampler s(sphere);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> points = {0.2f, 0.3f, 1.4f, 0.5f, -0.1f, 0.2f, 0.0f, 0.0f, 2.0f};
  const std::vector<float> directions = {0, 0, 0, nan, 1, 0, 1e-30f, 0, 0};
  std::vector<SampleHit> shot(3), closest(3);
  s.shoot(points.data(), directions.data(), 3, 1.0f, shot.data());
  s.closest(points.data(), 3, closest.data());
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(shot[i].fallback, 1);
    EXPECT_EQ(shot[i].face, closest[i].face);
    EXPECT_EQ(shot[i].distance, closest[i].distance);
  }
  // A tiny but non-zero direction is a direction: (0, 0, 2) along x misses, so it falls back too,
  // while the same point shot along z finds the pole by normal shooting.
  EXPECT_EQ(shot[2].fallback, 1);
  const float up[3] = {0, 0, 1e-30f};
  SampleHit pole;
  s.shoot(points.data() + 6, up, 1, 1.5f, &pole);
  EXPECT_EQ(pole.fallback, 0);
  EXPECT_NEAR(pole.distance, 1.0f, 1e-2f);
}

TEST(OriginalSampler, DegenerateFacesNeverCrash) {
  RawMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0,    // a proper triangle
                 0, 0, 1, 1, 0, 1, 2, 0, 1,    // collinear
                 3, 3, 3,                       // one point
                 0, 2, 0, 0, 2, 0.5};
  m.triangles = {0, 1, 2, 3, 4, 5, 6, 6, 6, 7, 8, 7, 4, 3, 5};
  OriginalSampler s(m);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(-1, 4);
  std::vector<float> p, d;
  const std::size_t n = 2000;
  for (std::size_t i = 0; i < n; ++i) {
    push(p, {uni(rng), uni(rng), uni(rng)});
    push(d, random_unit(rng));
  }
  std::vector<SampleHit> shot(n), closest(n);
  s.shoot(p.data(), d.data(), n, 2.0f, shot.data());
  s.closest(p.data(), n, closest.data());
  for (std::size_t i = 0; i < n; ++i) {
    SCOPED_TRACE(i);
    const double b = brute_closest(m, at(p, i));
    EXPECT_NEAR(closest[i].distance, b, 1e-5 * b + 1e-9);
    EXPECT_NEAR(norm(position(closest[i]) - at(p, i)), b, 1e-5 * b + 1e-6);
    ASSERT_LT(shot[i].face, m.face_count());
    EXPECT_TRUE(std::isfinite(shot[i].distance));
    EXPECT_LT(norm(position(shot[i]) - on_face(m, shot[i])), 1e-6);
    if (shot[i].fallback == 0) {
      EXPECT_EQ(shot[i].face, 0u);  // only the proper triangle can be hit
    }
  }

  // A face whose index is out of range is never reported.
  RawMesh bad = m;
  bad.triangles.insert(bad.triangles.end(), {0, 1, 99});
  OriginalSampler sb(bad);
  sb.closest(p.data(), n, closest.data());
  for (std::size_t i = 0; i < n; ++i) ASSERT_LT(closest[i].face, m.face_count());
}

TEST(OriginalSampler, EmptyMeshAnswersNone) {
  OriginalSampler s{RawMesh{}};
  EXPECT_EQ(s.bounding_diagonal(), 0.0);
  const float p[3] = {1, 2, 3}, d[3] = {0, 0, 1};
  SampleHit shot, closest;
  s.shoot(p, d, 1, 1.0f, &shot);
  s.closest(p, 1, &closest);
  EXPECT_EQ(shot.face, kNone);
  EXPECT_EQ(shot.fallback, 1);
  EXPECT_EQ(closest.face, kNone);
  EXPECT_TRUE(std::isinf(closest.distance));
  EXPECT_EQ(closest.position[2], 3.0f);
}

}  // namespace
