#include "mesh/split_vertices.h"

#include <unordered_map>

#include "mesh/half_edges.h"

namespace silclip {

std::size_t split_nonmanifold_vertices(RawMesh& m) {
  const std::size_t nf = m.face_count(), nh = 3 * nf;
  const HalfEdgeIndex ix = index_half_edges(m.triangles.data(), nf);
  const std::vector<std::uint32_t> fan = corner_fans(ix);
  // The first fan met at a vertex keeps it; every other fan gets a new copy.
  std::vector<std::uint32_t> kept_fan(m.vertex_count(), UINT32_MAX);
  std::unordered_map<std::uint32_t, std::uint32_t> copy_of_fan;
  std::size_t added = 0;
  for (std::size_t h = 0; h < nh; ++h) {
    const std::uint32_t v = m.triangles[h];
    if (kept_fan[v] == UINT32_MAX) kept_fan[v] = fan[h];
    if (kept_fan[v] == fan[h]) continue;
    auto it = copy_of_fan.find(fan[h]);
    if (it == copy_of_fan.end()) {
      const std::uint32_t c = static_cast<std::uint32_t>(m.vertex_count());
      for (int k = 0; k < 3; ++k) m.positions.push_back(m.positions[3 * v + k]);
      if (m.has_colors())
        for (int k = 0; k < 4; ++k) m.colors.push_back(m.colors[4 * v + k]);
      it = copy_of_fan.emplace(fan[h], c).first;
      ++added;
    }
    m.triangles[h] = it->second;
  }
  return added;
}

}  // namespace silclip
