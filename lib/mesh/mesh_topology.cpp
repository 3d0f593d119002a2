#include "mesh/mesh_topology.h"

#include <algorithm>
#include <numeric>

#include "mesh/half_edges.h"

namespace silclip {

std::vector<std::size_t> TopologyReport::boundary_loop_lengths() const {
  std::vector<std::size_t> out;
  for (const auto& l : boundary_loops) out.push_back(l.size());
  return out;
}

namespace {
std::string vname(std::uint32_t v) { return std::to_string(static_cast<unsigned long long>(v) + 1); }
}  // namespace

TopologyReport analyze_topology(const RawMesh& m) {
  TopologyReport r;
  const std::size_t nv = m.vertex_count(), nf = m.face_count(), nh = 3 * nf;
  r.vertices = nv;
  r.faces = nf;
  const std::uint32_t* t = m.triangles.data();
  const HalfEdgeIndex ix = index_half_edges(t, nf);
  r.edges = ix.edge_count();

  for (std::size_t e = 0; e < r.edges; ++e) {
    const std::size_t n = ix.run_start[e + 1] - ix.run_start[e];
    const std::uint32_t h0 = ix.order[ix.run_start[e]];
    if (n == 1) {
      ++r.boundary_edges;
    } else if (n == 2) {
      const std::uint32_t h1 = ix.order[ix.run_start[e] + 1];
      if (ix.opposite[h0] < 0 && r.misoriented_edges++ == 0)
        r.first_misoriented_edge = "edge (" + vname(t[h0]) + ", " + vname(t[he_next(h0)]) +
                                   ") is used in the same direction by faces " + std::to_string(h0 / 3 + 1) +
                                   " and " + std::to_string(h1 / 3 + 1);
    } else if (r.non_manifold_edges++ == 0) {
      r.first_non_manifold_edge = "edge (" + vname(t[h0]) + ", " + vname(t[he_next(h0)]) + ") is shared by " +
                                  std::to_string(n) + " faces";
    }
  }

  // Components: union-find over vertices joined by edges.
  std::vector<std::uint32_t> parent(nv);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<bool> used(nv, false);
  for (std::size_t h = 0; h < nh; ++h) {
    used[t[h]] = true;
    const std::uint32_t a = find(t[h]), b = find(t[he_next(h)]);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  for (std::uint32_t v = 0; v < nv; ++v) r.components += used[v] && find(v) == v;

  // One fan per vertex. (Meaningful across consistently oriented manifold edges only: the
  // callers refuse the other two defects first.)
  const std::vector<std::uint32_t> fan = corner_fans(ix);
  std::vector<std::uint32_t> fans(nv, 0);
  {
    // Count distinct fan ids per vertex: sort corners by (vertex, fan).
    std::vector<std::uint64_t> vf(nh);
    for (std::size_t h = 0; h < nh; ++h) vf[h] = static_cast<std::uint64_t>(t[h]) << 32 | fan[h];
    std::sort(vf.begin(), vf.end());
    for (std::size_t i = 0; i < nh; ++i)
      if (i == 0 || vf[i] != vf[i - 1]) ++fans[vf[i] >> 32];
  }
  for (std::uint32_t v = 0; v < nv; ++v)
    if (fans[v] > 1 && r.non_manifold_vertices++ == 0)
      r.first_non_manifold_vertex = "vertex " + vname(v) + " joins " + std::to_string(fans[v]) +
                                    " separate fans of faces";

  // Boundary loops: from a boundary half-edge a→b, the next is the boundary half-edge out of b
  // (unique at a manifold vertex).
  if (r.boundary_edges && r.vertex_manifold() && r.edge_manifold()) {
    std::vector<std::int64_t> boundary_out(nv, -1);
    for (std::size_t h = 0; h < nh; ++h)
      if (ix.multiplicity[h] == 1) boundary_out[t[h]] = static_cast<std::int64_t>(h);
    std::vector<bool> done(nh, false);
    for (std::size_t h = 0; h < nh; ++h) {
      if (ix.multiplicity[h] != 1 || done[h]) continue;
      std::vector<std::uint32_t> loop;
      for (std::int64_t g = static_cast<std::int64_t>(h); g >= 0 && !done[g]; g = boundary_out[t[he_next(g)]]) {
        done[g] = true;
        loop.push_back(t[g]);
      }
      r.boundary_loops.push_back(std::move(loop));
    }
  }

  r.euler_characteristic = static_cast<long long>(nv) - static_cast<long long>(r.edges) + static_cast<long long>(nf);
  r.genus = (2 * static_cast<long long>(r.components) - static_cast<long long>(r.boundary_loops.size()) -
             r.euler_characteristic) / 2;
  return r;
}

}  // namespace silclip
