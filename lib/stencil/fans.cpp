// silclip — build_fans (paper §6): one triangle per contour edge, about the loop's centroid.
#include "stencil/fans.h"

namespace silclip {

Fans build_fans(const Contours& contours, const double* positions, const double origin[3]) {
  Fans f;
  const std::size_t loops = contours.loops();
  f.triangles.resize(9 * contours.edge_count());
  f.loop_first_triangle.resize(loops + 1);
  f.centroids.resize(3 * loops);
  float* t = f.triangles.data();
  for (std::size_t k = 0; k < loops; ++k) {
    const std::uint32_t first = contours.loop_start[k], end = contours.loop_start[k + 1];
    f.loop_first_triangle[k] = first;
    const std::size_t n = end - first;
    // The centroid relative to the origin, summed relative to the loop's first vertex so the sum
    // stays small (precise) even far from the origin.
    const double* p0 = positions + 3 * static_cast<std::size_t>(contours.vertices[first]);
    double s[3] = {0, 0, 0};
    for (std::uint32_t i = first; i < end; ++i) {
      const double* p = positions + 3 * static_cast<std::size_t>(contours.vertices[i]);
      for (int a = 0; a < 3; ++a) s[a] += p[a] - p0[a];
    }
    float c[3];
    for (int a = 0; a < 3; ++a) {
      const double centroid = p0[a] + s[a] / static_cast<double>(n);
      f.centroids[3 * k + a] = centroid;
      c[a] = static_cast<float>((p0[a] - origin[a]) + s[a] / static_cast<double>(n));
    }
    for (std::uint32_t i = first; i < end; ++i) {
      const std::uint32_t j = (i + 1 == end) ? first : i + 1;
      const double* a = positions + 3 * static_cast<std::size_t>(contours.vertices[i]);
      const double* b = positions + 3 * static_cast<std::size_t>(contours.vertices[j]);
      for (int d = 0; d < 3; ++d) {
        t[d] = c[d];
        t[3 + d] = static_cast<float>(a[d] - origin[d]);
        t[6 + d] = static_cast<float>(b[d] - origin[d]);
      }
      t += 9;
    }
  }
  f.loop_first_triangle[loops] = static_cast<std::uint32_t>(contours.edge_count());
  return f;
}

}  // namespace silclip
