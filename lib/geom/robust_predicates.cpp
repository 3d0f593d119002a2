// silclip — exact orientation predicates (see robust_predicates.h).
//
// The only translation unit that includes CGAL. Its exact fallback uses GMP (Mpzf): about
// 0.5 us an orient3d on exactly coplanar points with full mantissas, against ~4 us with CGAL's
// header-only MP_Float (CGAL_DISABLE_GMP). The fallback only runs where the floating-point
// filters cannot decide, but flat regions (holes3's plate, a cube split into coplanar
// triangles, the hull's flat neighbourhoods) hit it constantly, so GMP is linked (libgmp-dev,
// through CGAL::CGAL).
#include "geom/robust_predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace silclip {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Point3 = Kernel::Point_3;

inline Point3 point3(const double p[3]) { return Point3(p[0], p[1], p[2]); }

}  // namespace

int orient3d(const double a[3], const double b[3], const double c[3], const double d[3]) {
  return static_cast<int>(CGAL::orientation(point3(a), point3(b), point3(c), point3(d)));
}

int orient2d(const double a[2], const double b[2], const double c[2]) {
  return static_cast<int>(
      CGAL::orientation(Point2(a[0], a[1]), Point2(b[0], b[1]), Point2(c[0], c[1])));
}

int orient2d_projected(const double a[3], const double b[3], const double c[3], int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  return static_cast<int>(
      CGAL::orientation(Point2(a[u], a[v]), Point2(b[u], b[v]), Point2(c[u], c[v])));
}

bool collinear3d(const double a[3], const double b[3], const double c[3]) {
  return CGAL::collinear(point3(a), point3(b), point3(c));
}

}  // namespace silclip
