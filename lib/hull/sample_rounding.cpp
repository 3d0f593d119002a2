// silclip — a sample within its own rounding of the surface (see sample_rounding.h).
#include "hull/sample_rounding.h"

#include <cmath>

#include "geom/point_triangle.h"

namespace silclip::nesting {

// Is the sample q, computed on the face (A, B, C) of the other mesh with rounding error below
// `tolerance`, within that rounding of m's surface? For a face of m in the plane of (A, B, C)
// (exactly: orient3d == 0 at A, B and C, so the exact sample is in that plane) only the
// in-plane distance matters: q's projection must be inside the face or within the tolerance of
// it, measured per edge in a coordinate plane, which stays well conditioned for slivers, where a
// 3D point-to-plane distance would not. Other faces: the distance from q to the triangle.
bool within_rounding(const Mesh& m, const double* q, double tolerance, const double* A,
                     const double* B, const double* C) {
  const double lo[3] = {q[0] - tolerance, q[1] - tolerance, q[2] - tolerance};
  const double hi[3] = {q[0] + tolerance, q[1] + tolerance, q[2] + tolerance};
  bool found = false;
  m.hierarchy.query_box(lo, hi, [&](std::uint32_t f) {
    if (m.degenerate[f]) return true;
    const std::uint32_t* t = m.face(f);
    const double *P = m.p(t[0]), *Q = m.p(t[1]), *R = m.p(t[2]);
    if (m.side(f, A) == 0 && m.side(f, B) == 0 && m.side(f, C) == 0) {
      const double u[3] = {Q[0] - P[0], Q[1] - P[1], Q[2] - P[2]};
      const double w[3] = {R[0] - P[0], R[1] - P[1], R[2] - P[2]};
      const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (std::fabs(n[k]) > std::fabs(n[axis])) axis = k;
      const int x = (axis + 1) % 3, y = (axis + 2) % 3;
      const double sign = n[axis] > 0 ? 1 : -1;
      const double* e[4] = {P, Q, R, P};
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) {
        const double d0x = e[k][x] - q[x], d0y = e[k][y] - q[y];
        const double d1x = e[k + 1][x] - q[x], d1y = e[k + 1][y] - q[y];
        const double cross = sign * (d0x * d1y - d0y * d1x);  // > 0: q on the inner side
        inside = cross >= -tolerance * std::hypot(d1x - d0x, d1y - d0y);
      }
      found = inside;
    } else {
      found = point_triangle_distance2(P, Q, R, q) <= tolerance * tolerance;
    }
    return !found;
  });
  return found;
}

}  // namespace silclip::nesting
