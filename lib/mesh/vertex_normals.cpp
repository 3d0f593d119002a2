#include "mesh/vertex_normals.h"

#include <cmath>
#include <vector>

namespace silclip {

void area_weighted_vertex_normals(const double* positions, std::size_t vertex_count,
                                  const std::uint32_t* triangles, std::size_t face_count,
                                  float* normals) {
  std::vector<double> acc(3 * vertex_count, 0.0);
  for (std::size_t f = 0; f < face_count; ++f) {
    const std::uint32_t* t = triangles + 3 * f;
    if (t[0] >= vertex_count || t[1] >= vertex_count || t[2] >= vertex_count) continue;
    const double* a = positions + 3 * t[0];
    const double* b = positions + 3 * t[1];
    const double* c = positions + 3 * t[2];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0]};
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) acc[3 * t[k] + i] += n[i];
  }
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const double* n = &acc[3 * v];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double s = (len > 0 && std::isfinite(len)) ? 1.0 / len : 0.0;
    for (int i = 0; i < 3; ++i) normals[3 * v + i] = static_cast<float>(n[i] * s);
  }
}

}  // namespace silclip
