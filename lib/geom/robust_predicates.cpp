// silclip — exact orientation predicates (see robust_predicates.h).
//
// The only translation unit that includes CGAL. Its exact fallback uses GMP (Mpzf): about
// 0.5 us an orient3d on exactly coplanar points with full mantissas, against ~4 us with CGAL's
// header-only MP_Float (CGAL_DISABLE_GMP). The fallback only runs where the floating-point
// filters cannot decide, but flat regions (holes3's plate, a cube split into coplanar
// triangles, the hull's flat neighbourhoods) hit it constantly, so GMP is linked (libgmp-dev,
// through CGAL::CGAL).
#include "geom/robust_predicates.h"

#include <algorithm>
#include <cmath>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace silclip {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Point3 = Kernel::Point_3;

inline Point3 point3(const double p[3]) { return Point3(p[0], p[1], p[2]); }

}  // namespace

int orient3d_exact(const double a[3], const double b[3], const double c[3], const double d[3]) {
  return static_cast<int>(CGAL::orientation(point3(a), point3(b), point3(c), point3(d)));
}

// Shewchuk's stage-A static filter for the 2D orientation (ccwerrboundA = (3 + 16 eps) eps):
// +1 / -1 when the floating-point determinant is certainly right, 0 when it cannot say (the
// caller then asks CGAL). The coplanar cases of triangle_triangle call this constantly on flat
// regions (fandisk, the hull's flat patches).
static inline int orient2d_filter(double ax, double ay, double bx, double by, double cx, double cy, bool& decided) {
  const double left = (bx - ax) * (cy - ay), right = (by - ay) * (cx - ax);
  const double det = left - right;
  const double sum = std::fabs(left) + std::fabs(right);
  constexpr double kErrBoundA = (3.0 + 16.0 * 0x1p-53) * 0x1p-53;
  decided = sum > 1e-280 && sum < 1e280 && std::fabs(det) > kErrBoundA * sum;
  return det > 0 ? 1 : -1;
}

int orient2d(const double a[2], const double b[2], const double c[2]) {
  bool decided = false;
  const int sign = orient2d_filter(a[0], a[1], b[0], b[1], c[0], c[1], decided);
  if (decided) return sign;
  return static_cast<int>(
      CGAL::orientation(Point2(a[0], a[1]), Point2(b[0], b[1]), Point2(c[0], c[1])));
}

int orient2d_projected(const double a[3], const double b[3], const double c[3], int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  bool decided = false;
  const int sign = orient2d_filter(a[u], a[v], b[u], b[v], c[u], c[v], decided);
  if (decided) return sign;
  return static_cast<int>(
      CGAL::orientation(Point2(a[u], a[v]), Point2(b[u], b[v]), Point2(c[u], c[v])));
}

int projection_axis(const double a[3], const double b[3], const double c[3], int* orientation) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {std::fabs(u[1] * v[2] - u[2] * v[1]), std::fabs(u[2] * v[0] - u[0] * v[2]),
                       std::fabs(u[0] * v[1] - u[1] * v[0])};
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int i, int j) { return n[i] > n[j]; });
  for (int k : order)
    if (const int o = orient2d_projected(a, b, c, k); o != 0) {
      if (orientation) *orientation = o;
      return k;
    }
  if (orientation) *orientation = 0;
  return -1;
}

bool collinear3d(const double a[3], const double b[3], const double c[3]) {
  // Not collinear as soon as one coordinate projection is certainly not.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    bool decided = false;
    orient2d_filter(a[u], a[v], b[u], b[v], c[u], c[v], decided);
    if (decided) return false;
  }
  return CGAL::collinear(point3(a), point3(b), point3(c));
}

}  // namespace silclip
