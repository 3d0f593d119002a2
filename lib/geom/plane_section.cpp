#include "geom/plane_section.h"

#include <cmath>

#include "geom/robust_predicates.h"

namespace silclip {
namespace {

void sub(const double* p, const double* q, double* r) {
  for (int k = 0; k < 3; ++k) r[k] = p[k] - q[k];
}
void cross(const double* u, const double* v, double* r) {
  r[0] = u[1] * v[2] - u[2] * v[1];
  r[1] = u[2] * v[0] - u[0] * v[2];
  r[2] = u[0] * v[1] - u[1] * v[0];
}
double dot(const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
void normalise(double* v) {
  const double l = std::sqrt(dot(v, v));
  if (l > 0)
    for (int k = 0; k < 3; ++k) v[k] /= l;
}

}  // namespace

void SectionPlane::normal(double n[3]) const {
  double u[3], v[3];
  sub(b, a, u);
  sub(c, a, v);
  cross(u, v, n);
  normalise(n);
}

SectionPlane axis_plane(int axis, double value) {
  SectionPlane p;
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  for (double* q : {p.a, p.b, p.c}) q[0] = q[1] = q[2] = 0.0;
  p.a[axis] = p.b[axis] = p.c[axis] = value;
  p.b[i] = 1.0;
  p.c[j] = 1.0;  // (b − a) × (c − a) = e_i × e_j = +e_axis
  return p;
}

SectionPlane point_normal_plane(const double point[3], const double normal[3]) {
  double n[3] = {normal[0], normal[1], normal[2]};
  normalise(n);
  // e1: perpendicular to n, from the axis n is least aligned with.
  int m = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(n[k]) < std::fabs(n[m])) m = k;
  double axis[3] = {0, 0, 0}, e1[3], e2[3];
  axis[m] = 1.0;
  cross(axis, n, e1);
  normalise(e1);
  cross(n, e1, e2);
  // Points a unit apart at the scale of the point, so the rounding is relative to it.
  const double s = std::max(1.0, std::max(std::fabs(point[0]), std::max(std::fabs(point[1]), std::fabs(point[2]))));
  SectionPlane p;
  for (int k = 0; k < 3; ++k) {
    p.a[k] = point[k];
    p.b[k] = point[k] + s * e1[k];
    p.c[k] = point[k] + s * e2[k];
  }
  return p;
}

void plane_basis(const SectionPlane& plane, double e1[3], double e2[3]) {
  double n[3];
  plane.normal(n);
  sub(plane.b, plane.a, e1);
  normalise(e1);
  cross(n, e1, e2);
  normalise(e2);
}

PlaneSection section_by_plane(const double* positions, std::size_t vertex_count, const std::uint32_t* triangles,
                              std::size_t face_count, const SectionPlane& plane) {
  PlaneSection out;
  // The side of each vertex: +1 (positive or on the plane) or -1, and whether it is on it.
  std::vector<std::int8_t> side(vertex_count);
  std::vector<std::uint8_t> on(vertex_count);
  std::vector<double> dist(vertex_count);
  double n[3];
  plane.normal(n);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const double* p = positions + 3 * v;
    // orient3d(a, b, c, d) > 0: d on the side the normal (b − a) × (c − a) points to.
    const int o = orient3d(plane.a, plane.b, plane.c, p);
    on[v] = o == 0;
    side[v] = o < 0 ? -1 : 1;
    double d[3];
    sub(p, plane.a, d);
    dist[v] = dot(d, n);
  }
  // The crossing of edge (p, q) with sides of opposite sign, from the edge alone.
  auto crossing = [&](std::uint32_t p, std::uint32_t q, double* x) {
    if (p > q) std::swap(p, q);
    const double* P = positions + 3 * p;
    const double* Q = positions + 3 * q;
    if (on[p]) {
      for (int k = 0; k < 3; ++k) x[k] = P[k];
      return;
    }
    if (on[q]) {
      for (int k = 0; k < 3; ++k) x[k] = Q[k];
      return;
    }
    double dp = dist[p], dq = dist[q];
    // The rounded distances may disagree with the exact sides near the plane: keep t in [0, 1].
    if (side[p] > 0 && dp < 0) dp = 0;
    if (side[p] < 0 && dp > 0) dp = 0;
    if (side[q] > 0 && dq < 0) dq = 0;
    if (side[q] < 0 && dq > 0) dq = 0;
    const double den = dp - dq;
    const double t = den != 0.0 ? std::min(1.0, std::max(0.0, dp / den)) : 0.5;
    for (int k = 0; k < 3; ++k) x[k] = P[k] + t * (Q[k] - P[k]);
  };
  for (std::size_t f = 0; f < face_count; ++f) {
    const std::uint32_t* t = triangles + 3 * f;
    const int s0 = side[t[0]], s1 = side[t[1]], s2 = side[t[2]];
    if (s0 == s1 && s1 == s2) continue;
    // The corner alone on its side: k with side[t[k]] != the other two.
    int k = s0 == s1 ? 2 : s0 == s2 ? 1 : 0;
    const std::uint32_t lone = t[k], next = t[(k + 1) % 3], prev = t[(k + 2) % 3];
    double x0[3], x1[3];
    crossing(lone, next, x0);
    crossing(prev, lone, x1);
    if (x0[0] == x1[0] && x0[1] == x1[1] && x0[2] == x1[2]) continue;
    // One sense for every face: from edge (lone, next) to edge (prev, lone) when the lone
    // corner is negative, reversed when it is positive.
    if (side[lone] > 0) {
      for (int j = 0; j < 3; ++j) std::swap(x0[j], x1[j]);
    }
    out.segments.insert(out.segments.end(), {x0[0], x0[1], x0[2], x1[0], x1[1], x1[2]});
    out.faces.push_back(static_cast<std::uint32_t>(f));
  }
  return out;
}

}  // namespace silclip
