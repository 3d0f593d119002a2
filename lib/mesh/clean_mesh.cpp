#include "mesh/clean_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <unordered_map>

#include "geom/robust_predicates.h"
#include "core/input_error.h"

namespace silclip {

namespace {

void check_finite_and_indices(const RawMesh& m) {
  const std::size_t nv = m.vertex_count();
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(m.positions[3 * v + k]))
        throw InputError("vertex " + std::to_string(v + 1) + " (counting from 1) has a non-finite coordinate (" +
                         std::to_string(m.positions[3 * v + k]) + "); fix or remove it");
  for (std::size_t c = 0; c < m.triangles.size(); ++c)
    if (m.triangles[c] >= nv)
      throw InputError("face " + std::to_string(c / 3 + 1) + " (counting from 1) refers to vertex " +
                       std::to_string(static_cast<unsigned long long>(m.triangles[c]) + 1) +
                       " but there are " + std::to_string(nv) + " vertices");
}

// Maps every vertex to its representative: the lowest-numbered vertex at the same position
// (exact), or in the same weld cluster (epsilon, single linkage over a grid of cell size eps).
std::vector<std::uint32_t> weld_map(const RawMesh& m, double eps) {
  const std::size_t nv = m.vertex_count();
  std::vector<std::uint32_t> rep(nv);
  std::iota(rep.begin(), rep.end(), 0u);
  const double* p = m.positions.data();
  if (eps <= 0) {
    std::vector<std::uint32_t> order(nv);
    std::iota(order.begin(), order.end(), 0u);
    auto less = [p](std::uint32_t a, std::uint32_t b) {
      for (int k = 0; k < 3; ++k)
        if (p[3 * a + k] != p[3 * b + k]) return p[3 * a + k] < p[3 * b + k];
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    for (std::size_t i = 1; i < nv; ++i) {
      const std::uint32_t a = order[i - 1], b = order[i];
      if (p[3 * a] == p[3 * b] && p[3 * a + 1] == p[3 * b + 1] && p[3 * a + 2] == p[3 * b + 2])
        rep[b] = rep[a];  // runs are sorted by index, so rep[a] is the run's lowest
    }
    return rep;
  }
  // Union-find over pairs closer than eps found through a hash grid of cell size eps.
  std::vector<std::uint32_t> parent(nv);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto cell_key = [](long long x, long long y, long long z) {
    return (static_cast<unsigned long long>(x) * 73856093ULL) ^
           (static_cast<unsigned long long>(y) * 19349663ULL) ^
           (static_cast<unsigned long long>(z) * 83492791ULL);
  };
  std::unordered_multimap<unsigned long long, std::uint32_t> grid;
  grid.reserve(nv);
  const double eps2 = eps * eps;
  // Cells are counted from the box's low corner, so a cell number is at most extent / eps,
  // which clean_mesh keeps below 2^40 (kMinWeldEpsilon); the range is checked before the cast
  // all the same (a double outside long long's range is undefined behaviour to convert).
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[3 * v + k]);
  auto cell = [&](std::uint32_t v, int k) -> long long {
    const double c = std::floor((p[3 * v + k] - lo[k]) / eps);
    constexpr double kMaxCell = 4503599627370496.0;  // 2^52
    return c >= 0 && c <= kMaxCell ? static_cast<long long>(c) : c < 0 ? 0 : static_cast<long long>(kMaxCell);
  };
  for (std::uint32_t v = 0; v < nv; ++v) {
    const long long cx = cell(v, 0);
    const long long cy = cell(v, 1);
    const long long cz = cell(v, 2);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto range = grid.equal_range(cell_key(cx + dx, cy + dy, cz + dz));
          for (auto it = range.first; it != range.second; ++it) {
            const std::uint32_t u = it->second;
            double d2 = 0;
            for (int k = 0; k < 3; ++k) d2 += (p[3 * u + k] - p[3 * v + k]) * (p[3 * u + k] - p[3 * v + k]);
            if (d2 <= eps2) {
              const std::uint32_t a = find(u), b = find(v);
              if (a != b) parent[std::max(a, b)] = std::min(a, b);
            }
          }
        }
    grid.emplace(cell_key(cx, cy, cz), v);
  }
  for (std::uint32_t v = 0; v < nv; ++v) rep[v] = find(v);
  return rep;
}

std::vector<bool> referenced(const RawMesh& m) {
  std::vector<bool> used(m.vertex_count(), false);
  for (std::uint32_t v : m.triangles) used[v] = true;
  return used;
}

}  // namespace

std::size_t compact_vertices(RawMesh& m, const std::vector<bool>& keep) {
  const std::size_t nv = m.vertex_count();
  std::vector<std::uint32_t> remap(nv, UINT32_MAX);
  std::uint32_t next = 0;
  const bool colors = m.has_colors();
  for (std::size_t v = 0; v < nv; ++v) {
    if (!keep[v]) continue;
    remap[v] = next;
    for (int k = 0; k < 3; ++k) m.positions[3 * next + k] = m.positions[3 * v + k];
    if (colors)
      for (int k = 0; k < 4; ++k) m.colors[4 * next + k] = m.colors[4 * v + k];
    ++next;
  }
  m.positions.resize(3 * static_cast<std::size_t>(next));
  if (colors) m.colors.resize(4 * static_cast<std::size_t>(next));
  for (std::uint32_t& v : m.triangles) v = remap[v];
  return nv - next;
}

CleanReport clean_mesh(RawMesh& m, const CleanOptions& options) {
  CleanReport r;
  r.input_vertices = m.vertex_count();
  r.input_faces = m.face_count();
  if (r.input_faces == 0) throw InputError("the mesh has no faces");
  check_finite_and_indices(m);

  r.unreferenced_vertices_removed = compact_vertices(m, referenced(m));

  double eps = 0;
  if (!(options.weld_epsilon >= 0) || options.weld_epsilon > kMaxWeldEpsilon)
    throw InputError("weld epsilon " + std::to_string(options.weld_epsilon) + " is outside [0, " +
                     std::to_string(kMaxWeldEpsilon) + "]");
  if (options.weld_epsilon > 0 && options.weld_epsilon < kMinWeldEpsilon) {
    char text[64];
    std::snprintf(text, sizeof text, "weld epsilon %g is below %g", options.weld_epsilon, kMinWeldEpsilon);
    throw InputError(std::string(text) +
                     " of the bounding-box diagonal, finer than coordinates can tell apart; use 0 to weld "
                     "exactly coincident vertices only");
  }
  if (options.weld_epsilon > 0) {
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (std::size_t v = 0; v < m.vertex_count(); ++v)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], m.positions[3 * v + k]);
        hi[k] = std::max(hi[k], m.positions[3 * v + k]);
      }
    eps = options.weld_epsilon * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                           (hi[2] - lo[2]) * (hi[2] - lo[2]));
  }
  const std::vector<std::uint32_t> rep = weld_map(m, eps);
  for (std::size_t v = 0; v < rep.size(); ++v) r.vertices_welded += rep[v] != v;
  if (r.vertices_welded) {
    for (std::uint32_t& v : m.triangles) v = rep[v];
  }

  // Zero-area faces: a repeated corner, or exactly collinear corners.
  const std::size_t nf = m.face_count();
  std::size_t out = 0;
  const bool uv = m.has_texcoords(), nrm = m.has_corner_normals();
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t a = m.triangles[3 * f], b = m.triangles[3 * f + 1], c = m.triangles[3 * f + 2];
    const bool degenerate = a == b || b == c || a == c ||
                            collinear3d(&m.positions[3 * a], &m.positions[3 * b], &m.positions[3 * c]);
    if (degenerate) continue;
    for (int k = 0; k < 3; ++k) m.triangles[3 * out + k] = m.triangles[3 * f + k];
    if (uv) for (int k = 0; k < 6; ++k) m.corner_texcoords[6 * out + k] = m.corner_texcoords[6 * f + k];
    if (nrm) for (int k = 0; k < 9; ++k) m.corner_normals[9 * out + k] = m.corner_normals[9 * f + k];
    ++out;
  }
  r.degenerate_faces_removed = nf - out;
  m.triangles.resize(3 * out);
  if (uv) m.corner_texcoords.resize(6 * out);
  if (nrm) m.corner_normals.resize(9 * out);
  if (out == 0) throw InputError("every face has zero area; nothing is left of the mesh");

  // Welded-away vertices and those only degenerate faces used.
  const std::size_t dropped = compact_vertices(m, referenced(m));
  r.unreferenced_vertices_removed += dropped - r.vertices_welded;
  return r;
}

}  // namespace silclip
