// silclip — exact orientation predicates over plain doubles.
//
// Each function returns the sign of a polynomial in its inputs exactly, as if evaluated in
// infinite precision: no epsilon, no tolerance, and the answers of different calls are mutually
// consistent (the geometry code above may rely on case analyses that are only sound for exact
// signs). Implemented in one translation unit with CGAL's filtered predicates (Epick): a
// floating-point evaluation with a static error bound decides almost every call in a few
// nanoseconds without allocating; only near-degenerate inputs fall back to exact arithmetic,
// which may allocate. Inputs must be finite (no NaN, no infinity).
#pragma once
#include <cmath>

namespace silclip {

// Sign (+1, 0, -1) of det[b-a; c-a; d-a] = ((b-a) x (c-a)) . (d-a).
// +1: d lies strictly on the side the normal (b-a) x (c-a) points to, i.e. seen from d the
//     triangle a, b, c turns counter-clockwise. For a face a, b, c that is counter-clockwise seen
//     from outside (the mesh convention), +1 means d is strictly outside the face's plane and a
//     constraint "d on or outside the plane of face abc" reads orient3d(a, b, c, d) >= 0.
//  0: the four points are coplanar (also when a, b, c are collinear or any two coincide).
// This is the sign of CGAL::orientation and the opposite of Shewchuk's orient3d.
inline int orient3d(const double a[3], const double b[3], const double c[3], const double d[3]);

// The exact evaluation behind orient3d's filter (CGAL's filtered Epick predicate): the same sign,
// for the calls the static filter below cannot decide.
int orient3d_exact(const double a[3], const double b[3], const double c[3], const double d[3]);

namespace detail {

// Shewchuk's stage-A static filter of orient3d (J. R. Shewchuk, "Adaptive precision
// floating-point arithmetic and fast robust geometric predicates", 1997): with u = b - a,
// v = c - a, w = d - a rounded, det = ux (vy wz - vz wy) + uy (vz wx - vx wz) + uz (vx wy - vy wx)
// evaluated in that order is off by less than (7 + 56 eps) eps times its permanent (the same
// expression with every product and difference replaced by the sum of absolute values), so a
// larger |det| has the right sign. 0: undecided (also where tiny or huge values could underflow
// or overflow the bound). Inline: a few nanoseconds, against ~30 ns for CGAL's interval filter;
// the hull calls it tens of millions of times.
constexpr double kOrient3dErrBoundA = (7.0 + 56.0 * 0x1p-53) * 0x1p-53;

inline int orient3d_filter(double ux, double uy, double uz, double m1, double m2, double m3, double m4,
                           double m5, double m6) {
  const double det = ux * (m1 - m2) + uy * (m3 - m4) + uz * (m5 - m6);
  const double permanent = std::fabs(ux) * (std::fabs(m1) + std::fabs(m2)) +
                           std::fabs(uy) * (std::fabs(m3) + std::fabs(m4)) +
                           std::fabs(uz) * (std::fabs(m5) + std::fabs(m6));
  if (permanent > 1e-280 && permanent < 1e280) {
    const double bound = kOrient3dErrBoundA * permanent;
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return 0;
}

}  // namespace detail

inline int orient3d(const double a[3], const double b[3], const double c[3], const double d[3]) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
  const int s = detail::orient3d_filter(ux, uy, uz, vy * wz, vz * wy, vz * wx, vx * wz, vx * wy, vy * wx);
  return s != 0 ? s : orient3d_exact(a, b, c, d);
}

// orient3d(a, b, c, d) for one plane a b c and many points d, with the plane's part of the
// filter computed once. side(d) evaluates exactly the stage-A filter of orient3d(a, d, b, c)
// (the same rounded operations in the same order, with u = d - a as the outer factor and the
// 2×2 minors of b - a, c - a kept), whose sign is that of orient3d(a, b, c, d): the rows
// (w, u, v) are an even permutation of (u, v, w). So the same error bound holds, and what the
// filter cannot decide goes to orient3d_exact(a, b, c, d). The points must outlive the object.
struct Orient3dPlane {
  const double *a = nullptr, *b = nullptr, *c = nullptr;
  double m[6] = {0, 0, 0, 0, 0, 0};  // the products of orient3d(a, d, b, c)'s minors: m1..m6
  Orient3dPlane() = default;
  Orient3dPlane(const double a_[3], const double b_[3], const double c_[3]) : a(a_), b(b_), c(c_) {
    const double vx = b[0] - a[0], vy = b[1] - a[1], vz = b[2] - a[2];
    const double wx = c[0] - a[0], wy = c[1] - a[1], wz = c[2] - a[2];
    m[0] = vy * wz, m[1] = vz * wy, m[2] = vz * wx, m[3] = vx * wz, m[4] = vx * wy, m[5] = vy * wx;
  }
  int side(const double d[3]) const {
    const int s = detail::orient3d_filter(d[0] - a[0], d[1] - a[1], d[2] - a[2], m[0], m[1], m[2], m[3], m[4], m[5]);
    return s != 0 ? s : orient3d_exact(a, b, c, d);
  }
};

// Sign of (b-a) x (c-a) in the plane: +1 when a, b, c turn counter-clockwise (c left of the
// directed line a->b), 0 when collinear (or coincident), -1 when clockwise.
int orient2d(const double a[2], const double b[2], const double c[2]);

// orient2d of the projections of the 3D points a, b, c onto the coordinate plane that drops
// `axis` (0, 1 or 2), with the remaining coordinates taken cyclically (axis+1, axis+2): this is
// exactly the sign of component `axis` of the normal (b-a) x (c-a).
int orient2d_projected(const double a[3], const double b[3], const double c[3], int axis);

// An axis whose projection (as in orient2d_projected) is one-to-one on the plane of triangle
// a b c, and *orientation, its orient2d_projected there (nonzero); -1 (and 0) when a, b, c are
// collinear. The approximate normal ranks the axes, largest component first; the exact
// predicate decides.
int projection_axis(const double a[3], const double b[3], const double c[3], int* orientation = nullptr);

// True when a, b, c lie on one line (also when two or all three coincide).
bool collinear3d(const double a[3], const double b[3], const double c[3]);

}  // namespace silclip
