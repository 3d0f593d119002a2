#include "mesh/tri_mesh.h"

#include <vector>

#include "core/input_error.h"

namespace silclip {

TriMesh to_trimesh(const RawMesh& raw) {
  TriMesh m;
  m.reserve(raw.vertex_count(), raw.vertex_count() + raw.face_count(), raw.face_count());
  std::vector<TriMesh::VertexHandle> vh(raw.vertex_count());
  for (std::size_t v = 0; v < raw.vertex_count(); ++v)
    vh[v] = m.add_vertex(TriMesh::Point(raw.positions[3 * v], raw.positions[3 * v + 1], raw.positions[3 * v + 2]));
  for (std::size_t f = 0; f < raw.face_count(); ++f) {
    auto fh = m.add_face(vh[raw.triangles[3 * f]], vh[raw.triangles[3 * f + 1]], vh[raw.triangles[3 * f + 2]]);
    if (!fh.is_valid())
      throw InputError("face " + std::to_string(f + 1) + " cannot be added to the half-edge mesh (non-manifold)");
  }
  return m;
}

RawMesh from_trimesh(const TriMesh& m) {
  RawMesh raw;
  std::vector<std::uint32_t> index(m.n_vertices(), UINT32_MAX);
  std::uint32_t next = 0;
  for (auto v : m.vertices()) {
    if (m.status(v).deleted()) continue;
    index[v.idx()] = next++;
    const auto& p = m.point(v);
    raw.positions.insert(raw.positions.end(), {p[0], p[1], p[2]});
  }
  for (auto f : m.faces()) {
    if (m.status(f).deleted()) continue;
    for (auto v : m.fv_range(f)) raw.triangles.push_back(index[v.idx()]);
  }
  return raw;
}

}  // namespace silclip
