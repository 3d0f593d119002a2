// silclip — meshlet-style flat clusters (see flat_clusters.h).
#include "silhouette/flat_clusters.h"

#include <cmath>

namespace silclip {

SilhouetteForest build_flat_clusters(const SilhouetteMesh& mesh, std::size_t cluster_faces) {
  const std::size_t nf = mesh.face_count(), ne = mesh.edge_count();
  if (cluster_faces == 0) cluster_faces = 1;
  // Face adjacency through the edges (3 neighbours per face on a closed manifold mesh).
  std::vector<std::uint32_t> adj_start(nf + 1, 0), adj(2 * ne);
  for (std::size_t e = 0; e < ne; ++e) ++adj_start[mesh.edge_faces[2 * e] + 1], ++adj_start[mesh.edge_faces[2 * e + 1] + 1];
  for (std::size_t f = 0; f < nf; ++f) adj_start[f + 1] += adj_start[f];
  {
    std::vector<std::uint32_t> fill(adj_start.begin(), adj_start.end() - 1);
    for (std::size_t e = 0; e < ne; ++e) {
      const std::uint32_t a = mesh.edge_faces[2 * e], b = mesh.edge_faces[2 * e + 1];
      adj[fill[a]++] = b;
      adj[fill[b]++] = a;
    }
  }
  constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<std::uint32_t> cluster_of(nf, kNone);
  std::vector<std::uint32_t> queue;
  std::uint32_t clusters = 0;
  for (std::size_t seed = 0; seed < nf; ++seed) {
    if (cluster_of[seed] != kNone) continue;
    queue.assign(1, static_cast<std::uint32_t>(seed));
    cluster_of[seed] = clusters;
    std::size_t size = 1;
    for (std::size_t head = 0; head < queue.size() && size < cluster_faces; ++head)
      for (std::uint32_t i = adj_start[queue[head]]; i < adj_start[queue[head] + 1] && size < cluster_faces; ++i) {
        const std::uint32_t g = adj[i];
        if (cluster_of[g] != kNone) continue;
        cluster_of[g] = clusters;
        queue.push_back(g);
        ++size;
      }
    ++clusters;
  }
  SilhouetteForest forest;
  forest.node_edges.resize(clusters);
  forest.node_children.resize(clusters);
  forest.node_axis.assign(3 * clusters, 0.0);
  for (std::size_t e = 0; e < ne; ++e) forest.node_edges[cluster_of[mesh.edge_faces[2 * e]]].push_back(static_cast<std::uint32_t>(e));
  // The hint axis: the mean normal of the cluster's faces.
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) forest.node_axis[3 * cluster_of[f] + k] += mesh.planes[4 * f + k];
  for (std::uint32_t c = 0; c < clusters; ++c) {
    double* u = &forest.node_axis[3 * c];
    const double len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (int k = 0; k < 3; ++k) u[k] = len > 0 ? u[k] / len : (k == 2 ? 1.0 : 0.0);
    forest.roots.push_back(c);
  }
  return forest;
}

}  // namespace silclip
