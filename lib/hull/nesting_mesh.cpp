// silclip — one mesh of the nesting check (see nesting_mesh.h).
#include "hull/nesting_mesh.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "core/input_error.h"

namespace silclip::nesting {

bool is_closed(const RawMesh& m) {
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(m.triangles.size());
  for (std::size_t f = 0; f < m.face_count(); ++f)
    for (int c = 0; c < 3; ++c) {
      const std::uint64_t i = m.triangles[3 * f + c], j = m.triangles[3 * f + (c + 1) % 3];
      if (i != j) keyed.emplace_back(std::min(i, j) << 32 | std::max(i, j), i < j ? 1 : -1);
    }
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t k = 0; k < keyed.size();) {
    long balance = 0;
    std::size_t end = k;
    for (; end < keyed.size() && keyed[end].first == keyed[k].first; ++end) balance += keyed[end].second;
    if (balance != 0) return false;
    k = end;
  }
  return true;
}

void validate(const RawMesh& m, const char* name) {
  if (m.positions.size() % 3 || m.triangles.size() % 3)
    throw InputError(std::string("check_enclosure: ") + name +
                     " mesh has a position or index array whose size is not a multiple of 3");
  for (double x : m.positions)
    if (!std::isfinite(x))
      throw InputError(std::string("check_enclosure: ") + name +
                       " mesh has a coordinate that is not finite; fix or drop that vertex");
  const std::size_t nv = m.vertex_count();
  for (std::uint32_t i : m.triangles)
    if (i >= nv)
      throw InputError(std::string("check_enclosure: ") + name + " mesh has vertex index " +
                       std::to_string(i) + " but only " + std::to_string(nv) + " vertices");
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> unique_edges(const RawMesh& m) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(3 * m.face_count());
  for (std::size_t f = 0; f < m.face_count(); ++f)
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t i = m.triangles[3 * f + c], j = m.triangles[3 * f + (c + 1) % 3];
      if (i != j) edges.emplace_back(std::min(i, j), std::max(i, j));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

Hierarchy::Hierarchy(const double* positions, const std::uint32_t* triangles, std::size_t face_count,
                     unsigned threads, const CancelFlag* cancel) {
  FaceBvhOptions options;  // leaves of 4 faces
  options.threads = threads;
  options.cancel = cancel;
  tree_.build(positions, triangles, face_count, options);
  for (std::size_t i = 0; i < 3 * face_count; ++i) {
    const double* p = positions + 3 * static_cast<std::size_t>(triangles[i]);
    for (int k = 0; k < 3; ++k) max_abs_ = std::max(max_abs_, std::fabs(p[k]));
  }
  if (!tree_.empty()) {
    const double *lo = tree_.root().lo(), *hi = tree_.root().hi();
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
    diagonal_ = std::sqrt(d2);
  }
  margin_ = 1e-9 * diagonal_ + 16 * DBL_EPSILON * max_abs_;
}

Mesh::Mesh(const RawMesh& m, unsigned threads, const CancelFlag* cancel)
    : positions(m.positions.data()),
      triangles(m.triangles.data()),
      vertex_count(m.vertex_count()),
      face_count(m.face_count()),
      hierarchy(m.positions.data(), m.triangles.data(), m.face_count(), threads, cancel) {
  degenerate.resize(face_count);
  edge_faces.reserve(3 * face_count);
  for (std::size_t f = 0; f < face_count; ++f) {
    const std::uint32_t* t = triangles + 3 * f;
    degenerate[f] = collinear3d(p(t[0]), p(t[1]), p(t[2])) ? 1 : 0;
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t i = t[c], j = t[(c + 1) % 3];
      if (i != j)
        edge_faces.push_back({std::min(i, j), std::max(i, j), static_cast<std::uint32_t>(f)});
    }
  }
  std::sort(edge_faces.begin(), edge_faces.end(), edge_less);
  closed = is_closed(m);
}

}  // namespace silclip::nesting
