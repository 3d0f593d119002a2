// silclip — exact triangle intersection tests (see triangle_triangle.h).
//
// Coplanar cases are solved in 2D on the coordinate projection that drops an axis along which
// the common plane's normal is non-zero (checked exactly with orient2d_projected): that map is
// an affine bijection of the plane onto the coordinate plane, so it preserves every incidence
// and, up to one global sign, every orientation. Projected coordinates are copies of the input
// doubles, so the 2D predicates stay exact.
#include "geom/triangle_triangle.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "geom/robust_predicates.h"

namespace silclip {
namespace {

using Point = const double*;

bool same_point(Point a, Point b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

// ---- 2D, on the projection that drops one axis --------------------------------------------

struct Flat {
  double v[2];
};

Flat flat(Point p, int axis) { return {{p[(axis + 1) % 3], p[(axis + 2) % 3]}}; }

int orient(const Flat& a, const Flat& b, const Flat& c) { return orient2d(a.v, b.v, c.v); }

// c, known to be collinear with a and b, lies on the closed segment [a, b].
bool within(const Flat& a, const Flat& b, const Flat& c) {
  return std::min(a.v[0], b.v[0]) <= c.v[0] && c.v[0] <= std::max(a.v[0], b.v[0]) &&
         std::min(a.v[1], b.v[1]) <= c.v[1] && c.v[1] <= std::max(a.v[1], b.v[1]);
}

// Closed segments [a, b] and [c, d]; either may be a single point. Either they cross properly
// (each strictly separates the other's endpoints), or, if they meet at all, an endpoint of one
// lies on the other: with c, d strictly on one side of line ab they cannot meet, and with c on
// line ab but d off it, cd meets that line only at c.
bool segments_meet_2d(const Flat& a, const Flat& b, const Flat& c, const Flat& d) {
  const int abc = orient(a, b, c), abd = orient(a, b, d);
  const int cda = orient(c, d, a), cdb = orient(c, d, b);
  if (abc * abd < 0 && cda * cdb < 0) return true;
  return (abc == 0 && within(a, b, c)) || (abd == 0 && within(a, b, d)) ||
         (cda == 0 && within(c, d, a)) || (cdb == 0 && within(c, d, b));
}

// p in the closed triangle t, whose orientation `turn` is +1 or -1 (non-degenerate).
bool inside_2d(const Flat& p, const Flat t[3], int turn) {
  return orient(t[0], t[1], p) * turn >= 0 && orient(t[1], t[2], p) * turn >= 0 &&
         orient(t[2], t[0], p) * turn >= 0;
}

// Closed segment against a non-degenerate closed triangle: an endpoint inside, or else the
// segment must cross the boundary to get in.
bool segment_triangle_2d(const Flat& a, const Flat& b, const Flat t[3], int turn) {
  return inside_2d(a, t, turn) || inside_2d(b, t, turn) || segments_meet_2d(a, b, t[0], t[1]) ||
         segments_meet_2d(a, b, t[1], t[2]) || segments_meet_2d(a, b, t[2], t[0]);
}

// An axis whose projection is one-to-one on the plane of the non-degenerate triangle a b c
// (projection_axis).
int plane_axis(Point a, Point b, Point c) {
  const int axis = projection_axis(a, b, c);
  return axis < 0 ? 2 : axis;  // a b c collinear: callers never ask
}

// Points known to be coplanar: an axis whose projection is one-to-one on their affine hull, or
// -1 when they all coincide. A non-collinear triple spans the plane; otherwise they lie on a
// line, and any axis along which two of them differ must be kept.
int hull_axis(const Point* pts, int n) {
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k)
        if (!collinear3d(pts[i], pts[j], pts[k])) return plane_axis(pts[i], pts[j], pts[k]);
  for (int i = 1; i < n; ++i)
    for (int j = 0; j < 3; ++j)
      if (pts[i][j] != pts[0][j]) return (j + 1) % 3;
  return -1;
}

// ---- 3D ----------------------------------------------------------------------------------

// Closed segments [a, b] and [c, d] in space, either possibly a point.
bool segments_meet_3d(Point a, Point b, Point c, Point d) {
  if (orient3d(a, b, c, d) != 0) return false;
  const Point pts[4] = {a, b, c, d};
  const int axis = hull_axis(pts, 4);
  if (axis < 0) return true;  // all four coincide
  return segments_meet_2d(flat(a, axis), flat(b, axis), flat(c, axis), flat(d, axis));
}

// Closed segment [a, b] against the non-degenerate triangle t, given sa = orient3d(t, a) and
// sb = orient3d(t, b). `axis` caches plane_axis(t) once a coplanar case needs it (-1 before).
bool segment_crosses(Point a, Point b, int sa, int sb, const Point t[3], int& axis) {
  if (sa * sb > 0) return false;  // strictly on one side of t's plane
  if (sa == 0 && sb == 0) {       // in t's plane
    if (axis < 0) axis = plane_axis(t[0], t[1], t[2]);
    const Flat f[3] = {flat(t[0], axis), flat(t[1], axis), flat(t[2], axis)};
    return segment_triangle_2d(flat(a, axis), flat(b, axis), f, orient(f[0], f[1], f[2]));
  }
  // The segment meets the plane in exactly one point X (a != b since sa != sb). With X on line
  // ab, orient3d(a, b, ti, tj) = det(b - a, ti - X, tj - X), whose sign is the in-plane
  // orientation of X, ti, tj times the (non-zero) sign of (b - a) . n. So X is in the closed
  // triangle iff the three signs are never of both strict kinds; they cannot all vanish, as
  // the three edge lines of a triangle are not concurrent.
  const int e0 = orient3d(a, b, t[0], t[1]);
  const int e1 = orient3d(a, b, t[1], t[2]);
  if (e0 * e1 < 0) return false;
  const int e2 = orient3d(a, b, t[2], t[0]);
  return e0 * e2 >= 0 && e1 * e2 >= 0;
}

bool strictly_one_side(const int s[3]) { return s[0] * s[1] > 0 && s[0] * s[2] > 0; }
bool all_zero(const int s[3]) { return s[0] == 0 && s[1] == 0 && s[2] == 0; }

// Every edge of the degenerate triangle p (the union of its edges) against the triangle q.
bool edges_meet(const Point p[3], const Point q[3]) {
  for (int i = 0; i < 3; ++i)
    if (segment_triangle_intersect(p[i], p[(i + 1) % 3], q[0], q[1], q[2])) return true;
  return false;
}

// ---- faces sharing vertices ----------------------------------------------------------------

// c (distinct from s) lies on the ray from s through r, r != s.
bool on_ray(Point s, Point r, Point c) {
  if (same_point(s, c) || !collinear3d(s, r, c)) return false;
  // On the common line, any axis along which r differs from s orders the points.
  for (int j = 0; j < 3; ++j)
    if (r[j] != s[j]) return (r[j] > s[j]) == (c[j] > s[j]);
  return false;
}

// The ray from s through r (r != s) lies, near s, in the closed triangle s c d: r - s is in
// the triangle's tangent cone at s.
bool ray_in_corner(Point s, Point r, Point c, Point d) {
  if (!collinear3d(s, c, d)) {
    if (orient3d(s, c, d, r) != 0) return false;
    const int axis = plane_axis(s, c, d);
    const Flat fs = flat(s, axis), fr = flat(r, axis), fc = flat(c, axis), fd = flat(d, axis);
    const int turn = orient(fs, fc, fd);
    // With r - s = alpha (c - s) + beta (d - s): orient(s, c, r) = sign(beta) * turn and
    // orient(s, r, d) = sign(alpha) * turn; the cone is alpha, beta >= 0.
    return orient(fs, fc, fr) * turn >= 0 && orient(fs, fr, fd) * turn >= 0;
  }
  // s c d spans a segment (or is s alone): its corner at s is the union of the rays toward
  // c and d (those distinct from s).
  return on_ray(s, r, c) || on_ray(s, r, d);
}

// Faces s a b and s c d that share exactly the vertex s: do they meet outside s?
//
// Both non-degenerate: iff edge ab meets face scd or edge cd meets face sab. (If the convex
// intersection holds a point other than s, it has an extreme point y != s; y cannot be interior
// to both faces, and following which face feature carries y shows y is, or lies on, a or b or
// ab inside scd, or c or d or cd inside sab. Conversely ab and cd miss s.)
// One degenerate: two polytopes through s meet near s exactly as their tangent cones at s do,
// so they meet outside s iff the cones share a ray; a degenerate face's cone is the union of
// the rays toward its other corners.
bool meet_beyond_vertex(Point s, Point a, Point b, Point c, Point d) {
  const int sc = orient3d(s, a, b, c), sd = orient3d(s, a, b, d);
  if (sc == 0 && sd == 0 && collinear3d(s, a, b))
    return (!same_point(a, s) && ray_in_corner(s, a, c, d)) ||
           (!same_point(b, s) && ray_in_corner(s, b, c, d));
  // With c and d on the plane of the true triangle sab, face scd lies in that plane, and a, b
  // in scd's: the signs are known zeros (exactly zero signs are the slow ones to evaluate).
  const bool coplanar = sc == 0 && sd == 0;
  const int sa = coplanar ? 0 : orient3d(s, c, d, a), sb = coplanar ? 0 : orient3d(s, c, d, b);
  if (sa == 0 && sb == 0 && collinear3d(s, c, d))
    return (!same_point(c, s) && ray_in_corner(s, c, a, b)) ||
           (!same_point(d, s) && ray_in_corner(s, d, a, b));
  const Point p[3] = {s, a, b}, q[3] = {s, c, d};
  int p_axis = -1, q_axis = -1;
  return segment_crosses(c, d, sc, sd, p, p_axis) || segment_crosses(a, b, sa, sb, q, q_axis);
}

// Faces u v w and u v x that share exactly the edge uv: do they meet outside [u, v]?
bool meet_beyond_edge(Point u, Point v, Point w, Point x) {
  // Distinct planes (so both faces non-degenerate) meet in line uv, which meets face uvw in
  // [u, v] only.
  if (orient3d(u, v, w, x) != 0) return false;
  // u, v coincide: the faces are the segments [u, w] and [u, x], sharing only u.
  if (same_point(u, v)) return !same_point(w, u) && on_ray(u, w, x);
  const bool w_flat = collinear3d(u, v, w), x_flat = collinear3d(u, v, x);
  if (!w_flat && !x_flat) {
    // Coplanar: the faces overlap in area iff w and x lie on the same side of line uv.
    const int axis = plane_axis(u, v, w);
    const Flat fu = flat(u, axis), fv = flat(v, axis);
    return orient(fu, fv, flat(w, axis)) == orient(fu, fv, flat(x, axis));
  }
  // One face a segment on line uv, the other a true triangle: it meets that line in [u, v].
  if (w_flat != x_flat) return false;
  // Both segments on line uv: they overlap beyond [u, v] iff w and x stick out past one end.
  for (int j = 0; j < 3; ++j) {
    if (u[j] == v[j]) continue;
    const double lo = std::min(u[j], v[j]), hi = std::max(u[j], v[j]);
    return (w[j] > hi && x[j] > hi) || (w[j] < lo && x[j] < lo);
  }
  return false;
}

int find_index(const std::uint32_t v[3], std::uint32_t x) {
  for (int i = 0; i < 3; ++i)
    if (v[i] == x) return i;
  return -1;
}

}  // namespace

bool segment_triangle_intersect(const double a[3], const double b[3], const double t0[3],
                                const double t1[3], const double t2[3]) {
  const int sa = orient3d(t0, t1, t2, a), sb = orient3d(t0, t1, t2, b);
  if (sa * sb > 0) return false;
  if (sa == 0 && sb == 0 && collinear3d(t0, t1, t2))  // a degenerate t is the union of its edges
    return segments_meet_3d(a, b, t0, t1) || segments_meet_3d(a, b, t1, t2) ||
           segments_meet_3d(a, b, t2, t0);
  const Point t[3] = {t0, t1, t2};
  int axis = -1;
  return segment_crosses(a, b, sa, sb, t, axis);
}

bool triangles_intersect(const double p0[3], const double p1[3], const double p2[3],
                         const double q0[3], const double q1[3], const double q2[3]) {
  const Point p[3] = {p0, p1, p2}, q[3] = {q0, q1, q2};
  int dq[3], dp[3];  // plane sides of q's corners w.r.t. p, and of p's w.r.t. q
  for (int i = 0; i < 3; ++i) dq[i] = orient3d(p0, p1, p2, q[i]);
  if (strictly_one_side(dq)) return false;

  if (all_zero(dq)) {
    // A degenerate triangle is the union of its edges (and makes every orient3d against it
    // vanish, hence the test here only).
    if (collinear3d(p0, p1, p2)) return edges_meet(p, q);
    if (collinear3d(q0, q1, q2)) return edges_meet(q, p);
    // Coplanar, both non-degenerate (dp, known zero, is not evaluated). If they meet, an edge
    // of q meets p, or else no boundary point of q is in p, and p (connected, and meeting q)
    // lies inside q.
    const int axis = plane_axis(p0, p1, p2);
    const Flat fp[3] = {flat(p0, axis), flat(p1, axis), flat(p2, axis)};
    const Flat fq[3] = {flat(q0, axis), flat(q1, axis), flat(q2, axis)};
    const int turn_p = orient(fp[0], fp[1], fp[2]), turn_q = orient(fq[0], fq[1], fq[2]);
    for (int i = 0; i < 3; ++i)
      if (segment_triangle_2d(fq[i], fq[(i + 1) % 3], fp, turn_p)) return true;
    return inside_2d(fp[0], fq, turn_q);
  }

  for (int i = 0; i < 3; ++i) dp[i] = orient3d(q0, q1, q2, p[i]);
  if (strictly_one_side(dp)) return false;
  // p is a true triangle (some dq is not zero). All dp zero puts p in q's plane, which for a
  // true q would put q's corners in p's plane: so q is degenerate.
  if (all_zero(dp)) return edges_meet(q, p);

  // Distinct planes, both non-degenerate: some edge of one meets the other.
  int p_axis = -1, q_axis = -1;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (segment_crosses(q[i], q[j], dq[i], dq[j], p, p_axis)) return true;
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (segment_crosses(p[i], p[j], dp[i], dp[j], q, q_axis)) return true;
  }
  return false;
}

bool mesh_triangles_intersect(const double p0[3], const double p1[3], const double p2[3],
                              const std::uint32_t p_vertices[3], const double q0[3],
                              const double q1[3], const double q2[3],
                              const std::uint32_t q_vertices[3]) {
  const Point p[3] = {p0, p1, p2}, q[3] = {q0, q1, q2};
  std::uint32_t common[3];
  int k = 0;
  for (int i = 0; i < 3; ++i) {
    const std::uint32_t x = p_vertices[i];
    if (find_index(q_vertices, x) >= 0 && std::find(common, common + k, x) == common + k)
      common[k++] = x;
  }
  if (k == 0) return triangles_intersect(p0, p1, p2, q0, q1, q2);
  if (k == 3) return true;
  if (k == 1) {
    const int i = find_index(p_vertices, common[0]), j = find_index(q_vertices, common[0]);
    return meet_beyond_vertex(p[i], p[(i + 1) % 3], p[(i + 2) % 3], q[(j + 1) % 3], q[(j + 2) % 3]);
  }
  // k == 2. A face with no corner off the shared edge is that edge (a repeated index).
  const int pw = [&] {
    for (int i = 0; i < 3; ++i)
      if (p_vertices[i] != common[0] && p_vertices[i] != common[1]) return i;
    return -1;
  }();
  const int qx = [&] {
    for (int i = 0; i < 3; ++i)
      if (q_vertices[i] != common[0] && q_vertices[i] != common[1]) return i;
    return -1;
  }();
  if (pw < 0 || qx < 0) return false;
  return meet_beyond_edge(p[find_index(p_vertices, common[0])],
                          p[find_index(p_vertices, common[1])], p[pw], q[qx]);
}

bool mesh_triangles_intersect(const double* positions, const std::uint32_t f[3],
                              const std::uint32_t g[3]) {
  return mesh_triangles_intersect(
      positions + 3 * std::size_t(f[0]), positions + 3 * std::size_t(f[1]),
      positions + 3 * std::size_t(f[2]), f, positions + 3 * std::size_t(g[0]),
      positions + 3 * std::size_t(g[1]), positions + 3 * std::size_t(g[2]), g);
}

}  // namespace silclip
