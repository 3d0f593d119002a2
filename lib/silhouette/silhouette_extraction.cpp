// silclip — per-view extraction by the flattened forest (paper §5; see flat_forest.h).
#include <new>

#include "silhouette/anchored_cones.h"
#include "silhouette/flat_forest.h"

namespace silclip {

std::size_t extract_silhouette(const FlatForest& forest, const float eye[3], std::uint64_t* out,
                               ExtractionStats* stats) {
  const StreamUnit* s = forest.stream.data();
  const std::uint32_t* ev = forest.edge_vertices.data();
  const std::size_t size = forest.stream.size();
  std::size_t count = 0, tested_nodes = 0, tested_edges = 0;
  std::size_t u = 0;
  while (u < size) {
    const StreamNode& n = *std::launder(reinterpret_cast<const StreamNode*>(s + u));
    // The two places the traversal can go next: the skip target is the one the prefetcher
    // cannot guess.
    __builtin_prefetch(s + n.skip);
    __builtin_prefetch(s + u + 3 + 2 * static_cast<std::size_t>(n.edge_count));
    ++tested_nodes;
    // Inside either cone: every face of the subtree faces the same way, no silhouette edge.
    const bool in_front = in_anchored_cone(n.front_apex, n.scaled_axis, eye, 1.0f);
    const bool in_back = in_anchored_cone(n.back_apex, n.scaled_axis, eye, -1.0f);
    if (in_front | in_back) {
      u = n.skip;
      continue;
    }
    const StreamEdge* e = std::launder(reinterpret_cast<const StreamEdge*>(s + u + 3));
    const std::uint32_t k = n.edge_count;
    const std::uint32_t* v = ev + 2 * static_cast<std::size_t>(n.first_edge);
    tested_edges += k;
    for (std::uint32_t j = 0; j < k; ++j) {
      const unsigned l = face_front(e[j].left, eye), r = face_front(e[j].right, eye);
      // Written always, kept when the faces differ; the source is v[2j] when the left face is
      // the front one. No branch on the (unpredictable) classification.
      out[count] = pack_directed_edge(v[2 * j + 1 - l], v[2 * j + l]);
      count += l ^ r;
    }
    u += 3 + 2 * static_cast<std::size_t>(k);
  }
  if (stats) {
    stats->silhouette_edges = count;
    stats->tested_nodes = tested_nodes;
    stats->tested_edges = tested_edges;
  }
  return count;
}

}  // namespace silclip
