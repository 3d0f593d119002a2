// silclip — picking a point of a triangle surface (geom/surface_pick.h).
#include "geom/surface_pick.h"

#include <algorithm>
#include <cmath>

#include "geom/point_triangle.h"

namespace silclip {

namespace {
inline void sub(const double* a, const double* b, double* r) { r[0] = a[0] - b[0], r[1] = a[1] - b[1], r[2] = a[2] - b[2]; }
inline double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline void cross(const double* a, const double* b, double* r) {
  r[0] = a[1] * b[2] - a[2] * b[1], r[1] = a[2] * b[0] - a[0] * b[2], r[2] = a[0] * b[1] - a[1] * b[0];
}
// Distance from p to segment [a, b].
double point_segment_distance(const double* p, const double* a, const double* b) {
  double ab[3], ap[3];
  sub(b, a, ab);
  sub(p, a, ap);
  const double l2 = dot(ab, ab);
  const double s = l2 > 0 ? std::clamp(dot(ap, ab) / l2, 0.0, 1.0) : 0.0;
  const double q[3] = {ap[0] - s * ab[0], ap[1] - s * ab[1], ap[2] - s * ab[2]};
  return std::sqrt(dot(q, q));
}
}  // namespace

bool ray_triangle(const double o[3], const double d[3], const double a[3], const double b[3], const double c[3],
                  double tolerance, double* t, double* u, double* v) {
  double e1[3], e2[3], ao[3], p[3], q[3];
  sub(b, a, e1);
  sub(c, a, e2);
  cross(d, e2, p);
  const double det = dot(e1, p);
  if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
  const double inv = 1.0 / det;
  sub(o, a, ao);  // relative to the triangle's corner a: o − a
  const double uu = dot(ao, p) * inv;
  if (uu < -tolerance || uu > 1.0 + tolerance) return false;
  cross(ao, e1, q);
  const double vv = dot(d, q) * inv;
  if (vv < -tolerance || uu + vv > 1.0 + tolerance) return false;
  *t = dot(e2, q) * inv;
  *u = uu, *v = vv;
  return std::isfinite(*t);
}

SurfacePicker::SurfacePicker(std::vector<double> positions, std::vector<std::uint32_t> triangles, unsigned threads,
                             const CancelFlag* cancel)
    : positions_(std::move(positions)), triangles_(std::move(triangles)) {
  FaceBvhOptions o;
  o.threads = threads;
  o.cancel = cancel;
  bvh_.build(positions_.data(), triangles_.data(), triangles_.size() / 3, o);
  double m = 0;
  for (double x : positions_) m = std::max(m, std::abs(x));
  pad_ = 8 * std::numeric_limits<double>::epsilon() * std::max(m, 1e-300);
}

SurfaceHit SurfacePicker::cast(const double origin[3], const double direction[3]) const {
  SurfaceHit best;
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(origin[k]) || !std::isfinite(direction[k])) return best;
  if (!(dot(direction, direction) > 0) || triangles_.empty()) return best;
  const double* P = positions_.data();
  const std::uint32_t* T = triangles_.data();
  bvh_.query_ray(origin, direction, 0.0, std::numeric_limits<double>::infinity(), pad_, [&](std::uint32_t f) {
    double t, u, v;
    if (ray_triangle(origin, direction, P + 3 * std::size_t{T[3 * f]}, P + 3 * std::size_t{T[3 * f + 1]},
                     P + 3 * std::size_t{T[3 * f + 2]}, 1e-12, &t, &u, &v) &&
        t > 0 && t < best.t) {
      best.face = f, best.t = t, best.u = u, best.v = v;
    }
  });
  if (best.hit()) {
    const double* a = P + 3 * std::size_t{T[3 * best.face]};
    const double* b = P + 3 * std::size_t{T[3 * best.face + 1]};
    const double* c = P + 3 * std::size_t{T[3 * best.face + 2]};
    for (int k = 0; k < 3; ++k) best.point[k] = a[k] + best.u * (b[k] - a[k]) + best.v * (c[k] - a[k]);
  }
  return best;
}

double SurfacePicker::distance(const double p[3], double nearest[3], std::uint32_t* face) const {
  if (triangles_.empty()) return std::numeric_limits<double>::infinity();
  const FaceBvh::Closest c = bvh_.closest(p, positions_.data(), triangles_.data());
  if (c.face == FaceBvh::Closest{}.face) return std::numeric_limits<double>::infinity();
  const double* P = positions_.data();
  const std::uint32_t* T = triangles_.data();
  const double* a = P + 3 * std::size_t{T[3 * c.face]};
  const double* b = P + 3 * std::size_t{T[3 * c.face + 1]};
  const double* cc = P + 3 * std::size_t{T[3 * c.face + 2]};
  double q[3];
  for (int k = 0; k < 3; ++k) q[k] = a[k] + c.u * (b[k] - a[k]) + c.v * (cc[k] - a[k]);
  if (nearest)
    for (int k = 0; k < 3; ++k) nearest[k] = q[k];
  if (face) *face = c.face;
  return std::sqrt(point_triangle_distance2(a, b, cc, p));
}

FaceFeatures SurfacePicker::features(std::uint32_t face, const double p[3]) const {
  FaceFeatures out;
  if (std::size_t{face} >= face_count()) return out;
  const std::uint32_t* f = &triangles_[3 * std::size_t{face}];
  out.vertex_distance = out.edge_distance = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double* a = &positions_[3 * std::size_t{f[k]}];
    const double* b = &positions_[3 * std::size_t{f[(k + 1) % 3]}];
    double ap[3];
    sub(p, a, ap);
    const double dv = std::sqrt(dot(ap, ap));
    if (dv < out.vertex_distance) out.vertex_distance = dv, out.vertex = f[k];
    const double de = point_segment_distance(p, a, b);
    if (de < out.edge_distance) out.edge_distance = de, out.edge[0] = f[k], out.edge[1] = f[(k + 1) % 3];
  }
  return out;
}

}  // namespace silclip
