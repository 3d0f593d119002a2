#include "hull/violation_regions.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace silclip {

namespace {

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root is the lowest member
  }
};

double face_area(const RawMesh& m, std::size_t f) {
  const double* A = &m.positions[3 * std::size_t{m.triangles[3 * f]}];
  const double* B = &m.positions[3 * std::size_t{m.triangles[3 * f + 1]}];
  const double* C = &m.positions[3 * std::size_t{m.triangles[3 * f + 2]}];
  const double u[3] = {B[0] - A[0], B[1] - A[1], B[2] - A[2]};
  const double v[3] = {C[0] - A[0], C[1] - A[1], C[2] - A[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

}  // namespace

std::vector<std::int32_t> face_clusters(const RawMesh& mesh, const std::vector<std::uint8_t>& flagged,
                                        std::size_t* count) {
  const std::size_t nf = mesh.face_count();
  std::vector<std::uint32_t> members;  // flagged faces, increasing
  for (std::size_t f = 0; f < nf; ++f)
    if (flagged[f]) members.push_back(static_cast<std::uint32_t>(f));
  struct Edge {
    std::uint32_t lo, hi, member;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * members.size());
  for (std::uint32_t i = 0; i < members.size(); ++i) {
    const std::uint32_t* t = &mesh.triangles[3 * std::size_t{members[i]}];
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t a = t[c], b = t[(c + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), i});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.member < y.member;
  });
  UnionFind uf(members.size());
  for (std::size_t k = 1; k < edges.size(); ++k)
    if (edges[k].lo == edges[k - 1].lo && edges[k].hi == edges[k - 1].hi) uf.join(edges[k - 1].member, edges[k].member);

  std::vector<std::int32_t> region_of(members.size(), -1);
  std::vector<std::int32_t> cluster(nf, -1);
  std::int32_t n = 0;
  for (std::uint32_t i = 0; i < members.size(); ++i) {
    const std::uint32_t root = uf.find(i);
    if (region_of[root] < 0) region_of[root] = n++;
    cluster[members[i]] = region_of[root];
  }
  if (count) *count = static_cast<std::size_t>(n);
  return cluster;
}

std::vector<ViolationRegion> violation_regions(const RawMesh& mesh, const std::vector<std::uint8_t>& flagged,
                                               const std::vector<ExcursionCandidate>& candidates,
                                               double diagonal, std::vector<std::int32_t>* face_region) {
  const std::size_t nf = mesh.face_count();
  std::size_t count = 0;
  const std::vector<std::int32_t> cluster = face_clusters(mesh, flagged, &count);
  std::vector<ViolationRegion> regions(count);
  for (std::size_t f = 0; f < nf; ++f) {
    if (cluster[f] < 0) continue;
    ViolationRegion& r = regions[static_cast<std::size_t>(cluster[f])];
    r.faces.push_back(static_cast<std::uint32_t>(f));
    r.area += face_area(mesh, f);
  }
  std::vector<std::uint8_t> has(regions.size(), 0);
  for (const ExcursionCandidate& c : candidates) {
    if (c.face >= nf || cluster[c.face] < 0) continue;
    const std::size_t ri = static_cast<std::size_t>(cluster[c.face]);
    ViolationRegion& r = regions[ri];
    if (!has[ri] || c.distance > r.max_excursion) {
      has[ri] = 1;
      r.max_excursion = c.distance;
      std::copy(c.point, c.point + 3, r.point);
    }
  }
  for (std::size_t ri = 0; ri < regions.size(); ++ri) {
    ViolationRegion& r = regions[ri];
    if (!has[ri]) {  // no candidate: the centroid of its first face, at excursion 0
      const std::uint32_t* t = &mesh.triangles[3 * std::size_t{r.faces[0]}];
      for (int k = 0; k < 3; ++k)
        r.point[k] = (mesh.positions[3 * std::size_t{t[0]} + k] + mesh.positions[3 * std::size_t{t[1]} + k] +
                      mesh.positions[3 * std::size_t{t[2]} + k]) / 3;
    }
    r.max_excursion_rel = diagonal > 0 ? r.max_excursion / diagonal : 0;
  }
  // Regions were numbered by their lowest face; a stable sort keeps that order on ties.
  std::vector<std::size_t> order(regions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (regions[a].max_excursion != regions[b].max_excursion) return regions[a].max_excursion > regions[b].max_excursion;
    return regions[a].area > regions[b].area;
  });
  std::vector<ViolationRegion> sorted;
  sorted.reserve(regions.size());
  if (face_region) face_region->assign(nf, -1);
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted.push_back(std::move(regions[order[k]]));
    if (face_region)
      for (std::uint32_t f : sorted.back().faces) (*face_region)[f] = static_cast<std::int32_t>(k);
  }
  return sorted;
}

}  // namespace silclip
