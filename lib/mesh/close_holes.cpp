#include "mesh/close_holes.h"

namespace silclip {

std::size_t close_holes(RawMesh& m, const std::vector<std::vector<std::uint32_t>>& loops) {
  std::size_t added = 0;
  for (const auto& loop : loops) {
    if (loop.size() < 3) continue;  // a 2-edge loop cannot be fanned (and is non-manifold anyway)
    double c[3] = {0, 0, 0};
    float col[4] = {0, 0, 0, 0};
    for (std::uint32_t v : loop) {
      for (int k = 0; k < 3; ++k) c[k] += m.positions[3 * v + k];
      if (m.has_colors())
        for (int k = 0; k < 4; ++k) col[k] += m.colors[4 * v + k];
    }
    const std::uint32_t centre = static_cast<std::uint32_t>(m.vertex_count());
    for (int k = 0; k < 3; ++k) m.positions.push_back(c[k] / static_cast<double>(loop.size()));
    if (m.has_colors())
      for (int k = 0; k < 4; ++k) m.colors.push_back(col[k] / static_cast<float>(loop.size()));
    // The loop lists a, b, ... along the faces' boundary half-edges a→b; the closing face walks
    // the edge the other way.
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
      m.triangles.insert(m.triangles.end(), {b, a, centre});
      if (m.has_texcoords()) m.corner_texcoords.insert(m.corner_texcoords.end(), 6, 0.f);
      if (m.has_corner_normals()) m.corner_normals.insert(m.corner_normals.end(), 9, 0.f);
      ++added;
    }
  }
  return added;
}

}  // namespace silclip
