#include "mesh/mesh_measures.h"

#include <algorithm>
#include <cmath>

namespace silclip {

namespace {

// body(a, b, c) with the corner positions of every face of m, in face order.
template <class Body>
void for_each_face_corners(const RawMesh& m, Body&& body) {
  const double* p = m.positions.data();
  for (std::size_t f = 0; f < m.face_count(); ++f)
    body(p + 3 * m.triangles[3 * f], p + 3 * m.triangles[3 * f + 1], p + 3 * m.triangles[3 * f + 2]);
}

}  // namespace

double BoundingBox::diagonal() const {
  double s = 0;
  for (int k = 0; k < 3; ++k) s += (max[k] - min[k]) * (max[k] - min[k]);
  return std::sqrt(s);
}

BoundingBox bounding_box(const RawMesh& m) {
  BoundingBox b;
  if (m.vertex_count() == 0) return b;
  for (int k = 0; k < 3; ++k) b.min[k] = b.max[k] = m.positions[k];
  for (std::size_t v = 1; v < m.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) {
      b.min[k] = std::min(b.min[k], m.positions[3 * v + k]);
      b.max[k] = std::max(b.max[k], m.positions[3 * v + k]);
    }
  return b;
}

double signed_volume(const RawMesh& m) {
  const auto o = bounding_box(m).centre();
  double six_v = 0;
  for_each_face_corners(m, [&](const double* a, const double* b, const double* c) {
    const double ax = a[0] - o[0], ay = a[1] - o[1], az = a[2] - o[2];
    const double bx = b[0] - o[0], by = b[1] - o[1], bz = b[2] - o[2];
    const double cx = c[0] - o[0], cy = c[1] - o[1], cz = c[2] - o[2];
    six_v += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  });
  return six_v / 6.0;
}

double surface_area(const RawMesh& m) {
  double area2 = 0;
  for_each_face_corners(m, [&](const double* a, const double* b, const double* c) {
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    area2 += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  });
  return area2 / 2.0;
}

void flip_orientation(RawMesh& m) {
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    std::swap(m.triangles[3 * f + 1], m.triangles[3 * f + 2]);
    if (m.has_texcoords())
      for (int k = 0; k < 2; ++k) std::swap(m.corner_texcoords[6 * f + 2 + k], m.corner_texcoords[6 * f + 4 + k]);
    if (m.has_corner_normals())
      for (int k = 0; k < 3; ++k) std::swap(m.corner_normals[9 * f + 3 + k], m.corner_normals[9 * f + 6 + k]);
  }
}

}  // namespace silclip
