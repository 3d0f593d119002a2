#include "mesh/close_holes.h"

#include <algorithm>
#include <cmath>

#include "geom/triangle_triangle.h"

namespace silclip {

namespace {

// Does the fan (b, a, apex) over `loop` intersect itself or any face of m (mesh-aware: faces
// meeting only along shared corners or edges do not count)? A box filter, then exact tests.
bool fan_intersects(const RawMesh& m, const std::vector<std::uint32_t>& loop, const double apex[3],
                    std::uint32_t apex_id) {
  const std::size_t n = loop.size();
  double lo[3] = {apex[0], apex[1], apex[2]}, hi[3] = {apex[0], apex[1], apex[2]};
  for (std::uint32_t v : loop)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], m.positions[3 * v + k]), hi[k] = std::max(hi[k], m.positions[3 * v + k]);
  auto fan_face = [&](std::size_t i, std::uint32_t ids[3], const double* p[3]) {
    ids[0] = loop[(i + 1) % n];
    ids[1] = loop[i];
    ids[2] = apex_id;
    p[0] = &m.positions[3 * ids[0]];
    p[1] = &m.positions[3 * ids[1]];
    p[2] = apex;
  };
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t fi[3];
    const double* pi[3];
    fan_face(i, fi, pi);
    for (std::size_t j = i + 1; j < n; ++j) {
      std::uint32_t fj[3];
      const double* pj[3];
      fan_face(j, fj, pj);
      if (mesh_triangles_intersect(pi[0], pi[1], pi[2], fi, pj[0], pj[1], pj[2], fj)) return true;
    }
  }
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const std::uint32_t* t = &m.triangles[3 * f];
    bool outside = false;
    for (int k = 0; k < 3 && !outside; ++k) {
      const double a = m.positions[3 * t[0] + k], b = m.positions[3 * t[1] + k], c = m.positions[3 * t[2] + k];
      outside = std::max({a, b, c}) < lo[k] || std::min({a, b, c}) > hi[k];
    }
    if (outside) continue;
    const double* q[3] = {&m.positions[3 * t[0]], &m.positions[3 * t[1]], &m.positions[3 * t[2]]};
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t fi[3];
      const double* pi[3];
      fan_face(i, fi, pi);
      if (mesh_triangles_intersect(pi[0], pi[1], pi[2], fi, q[0], q[1], q[2], t)) return true;
    }
  }
  return false;
}

}  // namespace

std::size_t close_holes(RawMesh& m, const std::vector<std::vector<std::uint32_t>>& loops) {
  std::size_t added = 0;
  for (const auto& loop : loops) {
    if (loop.size() < 3) continue;  // a 2-edge loop cannot be fanned (and is non-manifold anyway)
    const std::size_t n = loop.size();
    double c[3] = {0, 0, 0}, normal[3] = {0, 0, 0};
    float col[4] = {0, 0, 0, 0};
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = &m.positions[3 * loop[i]];
      const double* q = &m.positions[3 * loop[(i + 1) % n]];
      for (int k = 0; k < 3; ++k) c[k] += p[k];
      // Newell's normal of the loop polygon.
      normal[0] += (p[1] - q[1]) * (p[2] + q[2]);
      normal[1] += (p[2] - q[2]) * (p[0] + q[0]);
      normal[2] += (p[0] - q[0]) * (p[1] + q[1]);
      if (m.has_colors())
        for (int k = 0; k < 4; ++k) col[k] += m.colors[4 * loop[i] + k];
    }
    for (double& x : c) x /= static_cast<double>(n);
    double radius = 0;
    for (std::uint32_t v : loop) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) d2 += (m.positions[3 * v + k] - c[k]) * (m.positions[3 * v + k] - c[k]);
      radius += std::sqrt(d2) / static_cast<double>(n);
    }
    const double nl = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    // The apex: the centroid, unless the fan about it would cut through the mesh or itself (a
    // non-planar loop, as at the scanned bunny's base); then the first position along the loop's
    // normal, in steps relative to the loop's radius, whose fan is clean. The face count is the
    // same either way (one fan per loop).
    const std::uint32_t centre = static_cast<std::uint32_t>(m.vertex_count());
    double apex[3] = {c[0], c[1], c[2]};
    if (nl > 0 && fan_intersects(m, loop, apex, centre)) {
      static const double steps[] = {0.1, -0.1, 0.2, -0.2, 0.35, -0.35, 0.5, -0.5, 0.75, -0.75, 1.0, -1.0};
      for (double s : steps) {
        double trial[3];
        for (int k = 0; k < 3; ++k) trial[k] = c[k] + s * radius * normal[k] / nl;
        if (!fan_intersects(m, loop, trial, centre)) {
          std::copy(trial, trial + 3, apex);
          break;
        }
      }
    }
    for (int k = 0; k < 3; ++k) m.positions.push_back(apex[k]);
    if (m.has_colors())
      for (int k = 0; k < 4; ++k) m.colors.push_back(col[k] / static_cast<float>(n));
    // The loop lists a, b, ... along the faces' boundary half-edges a→b; the closing face walks
    // the edge the other way.
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t a = loop[i], b = loop[(i + 1) % n];
      m.triangles.insert(m.triangles.end(), {b, a, centre});
      if (m.has_texcoords()) m.corner_texcoords.insert(m.corner_texcoords.end(), 6, 0.f);
      if (m.has_corner_normals()) m.corner_normals.insert(m.corner_normals.end(), 9, 0.f);
      ++added;
    }
  }
  return added;
}

}  // namespace silclip
