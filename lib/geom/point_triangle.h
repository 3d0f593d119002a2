// silclip — the nearest point of a triangle to a point, and their distance.
//
// What: Ericson, "Real-Time Collision Detection" (2005), §5.1.5: p is classified against the
// Voronoi regions of the corners, then of the edges, then of the face, each by signs of dot
// products (d1..d6) and of the barycentric areas (va, vb, vc).
// Robustness (the two places that need it: the closest-point parametrisation of the bake,
// Cignoni et al. 1998, and the rounding tolerances of the nesting check): a divisor that is zero
// gives the region's corner; the face region's barycentrics are clamped into the triangle; a
// triangle whose area is rounding noise (|ab × ac|² <= 1e-14 |ab|² |ac|², or not finite), where
// the face region's division means nothing, is treated as the union of its three edges, and
// the nearest of them is taken (the first on a tie).
// Inputs: finite coordinates; any triangle, degenerate ones included. Nothing is allocated.
// Inline: both run inside inner loops (Embree's point-query callback, the hierarchy's search).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

namespace silclip {

// The point of triangle (a, b, c) nearest to p, as barycentrics: point = a + u·(b − a) +
// v·(c − a), u, v >= 0, u + v <= 1 (Embree's convention).
inline void closest_point_on_triangle(const double p[3], const double a[3], const double b[3],
                                      const double c[3], double& u, double& v);

// The squared distance from q to triangle (A, B, C), computed in coordinates relative to q
// (corners minus q first), so that it keeps its relative precision far from the origin and for
// q close to the triangle; u, v (when not null) receive the nearest point's barycentrics as
// above.
inline double point_triangle_distance2(const double A[3], const double B[3], const double C[3],
                                       const double q[3], double* u = nullptr, double* v = nullptr);

// ---- definitions ----------------------------------------------------------------------------
namespace point_triangle_detail {  // helpers of the two below

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline void sub3(const double* a, const double* b, double* r) {
  r[0] = a[0] - b[0], r[1] = a[1] - b[1], r[2] = a[2] - b[2];
}

// Nearest point of the segment a + t·(b − a), t in [0, 1], to p: returns t.
inline double closest_on_segment(const double* p, const double* a, const double* b) {
  double ab[3], ap[3];
  sub3(b, a, ab);
  sub3(p, a, ap);
  const double len2 = dot3(ab, ab);
  if (!(len2 > 0)) return 0;
  return std::min(1.0, std::max(0.0, dot3(ap, ab) / len2));
}

}  // namespace point_triangle_detail

inline void closest_point_on_triangle(const double p[3], const double a[3], const double b[3],
                                      const double c[3], double& u, double& v) {
  double ab[3], ac[3], ap[3], bp[3], cp[3];
  point_triangle_detail::sub3(b, a, ab);
  point_triangle_detail::sub3(c, a, ac);
  point_triangle_detail::sub3(p, a, ap);
  const double d1 = point_triangle_detail::dot3(ab, ap), d2 = point_triangle_detail::dot3(ac, ap);
  if (d1 <= 0 && d2 <= 0) {  // region of a
    u = 0, v = 0;
    return;
  }
  point_triangle_detail::sub3(p, b, bp);
  const double d3 = point_triangle_detail::dot3(ab, bp), d4 = point_triangle_detail::dot3(ac, bp);
  if (d3 >= 0 && d4 <= d3) {  // region of b
    u = 1, v = 0;
    return;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {  // region of edge ab
    const double den = d1 - d3;
    u = den > 0 ? d1 / den : 0, v = 0;
    return;
  }
  point_triangle_detail::sub3(p, c, cp);
  const double d5 = point_triangle_detail::dot3(ab, cp), d6 = point_triangle_detail::dot3(ac, cp);
  if (d6 >= 0 && d5 <= d6) {  // region of c
    u = 0, v = 1;
    return;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {  // region of edge ac
    const double den = d2 - d6;
    u = 0, v = den > 0 ? d2 / den : 0;
    return;
  }
  const double va = d3 * d6 - d5 * d4;
  const double e4 = d4 - d3, e5 = d5 - d6;
  if (va <= 0 && e4 >= 0 && e5 >= 0) {  // region of edge bc
    const double den = e4 + e5;
    const double t = den > 0 ? e4 / den : 0;
    u = 1 - t, v = t;
    return;
  }
  // Face region. va + vb + vc = |ab × ac|², independent of p: compare it with |ab|²·|ac|² to
  // tell a real triangle from a sliver whose area is rounding noise.
  const double denom = va + vb + vc;
  if (denom > 1e-14 * point_triangle_detail::dot3(ab, ab) * point_triangle_detail::dot3(ac, ac) && std::isfinite(denom)) {
    u = vb / denom, v = vc / denom;
    u = std::max(0.0, u), v = std::max(0.0, v);
    const double s = u + v;
    if (s > 1) u /= s, v /= s;
    return;
  }
  // Degenerate: the nearest of the three edges.
  double best = std::numeric_limits<double>::infinity();
  const double* ends[3][2] = {{a, b}, {a, c}, {b, c}};
  for (int e = 0; e < 3; ++e) {
    const double t = point_triangle_detail::closest_on_segment(p, ends[e][0], ends[e][1]);
    double q[3], d[3];
    for (int k = 0; k < 3; ++k) q[k] = ends[e][0][k] + t * (ends[e][1][k] - ends[e][0][k]);
    point_triangle_detail::sub3(q, p, d);
    const double d2e = point_triangle_detail::dot3(d, d);
    if (d2e < best || e == 0) {
      best = d2e;
      if (e == 0) u = t, v = 0;
      if (e == 1) u = 0, v = t;
      if (e == 2) u = 1 - t, v = t;
    }
  }
}

inline double point_triangle_distance2(const double A[3], const double B[3], const double C[3],
                                       const double q[3], double* u_out, double* v_out) {
  const double a[3] = {A[0] - q[0], A[1] - q[1], A[2] - q[2]};
  const double b[3] = {B[0] - q[0], B[1] - q[1], B[2] - q[2]};
  const double c[3] = {C[0] - q[0], C[1] - q[1], C[2] - q[2]};
  const double origin[3] = {0, 0, 0};
  double u, v;
  closest_point_on_triangle(origin, a, b, c, u, v);
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double x = a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]);
    s += x * x;
  }
  if (u_out) *u_out = u;
  if (v_out) *v_out = v;
  return s;
}

}  // namespace silclip
