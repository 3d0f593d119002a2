// silclip — per-view extraction by the flattened forest (paper §5; see flat_forest.h).
#include <new>

#include "silhouette/anchored_cones.h"
#include "silhouette/edge_group.h"
#include "silhouette/flat_forest.h"

namespace silclip {

using edge_group::classify_group;
using edge_group::emit_group;
using edge_group::GroupFacing;

std::size_t extract_silhouette(const FlatForest& forest, const float eye[3], std::uint64_t* out,
                               ExtractionStats* stats) {
  const StreamUnit* s = forest.stream.data();
  const std::uint32_t* ev = forest.edge_vertices.data();
  const std::size_t size = forest.stream.size();
  std::size_t count = 0, tested_nodes = 0, tested_edges = 0;
  std::size_t u = 0;
  while (u < size) {
    const StreamNode& n = *std::launder(reinterpret_cast<const StreamNode*>(s + u));
    // The skip target is the place the prefetcher cannot guess.
    __builtin_prefetch(s + n.skip);
    ++tested_nodes;
    // Inside either cone: every face of the subtree faces the same way, no silhouette edge.
    const bool in_front = in_anchored_cone(n.front_apex, n.scaled_axis, eye, 1.0f);
    const bool in_back = in_anchored_cone(n.back_apex, n.scaled_axis, eye, -1.0f);
    if (in_front | in_back) {
      u = n.skip;
      continue;
    }
    const std::uint32_t groups = edge_groups(n.edge_count);
    const std::uint32_t* v = ev + 2 * static_cast<std::size_t>(n.first_edge);
    tested_edges += n.edge_count;
    // The node's groups follow its record in the stream: a sequential run the prefetcher sees
    // (62 edges a node on the bunny at the default cost ratio, 1 to 4 at the paper's).
    for (std::uint32_t j = 0; j < groups; ++j, v += 2 * kGroupLanes) {
      const GroupFacing f =
          classify_group(*std::launder(reinterpret_cast<const StreamEdgeGroup*>(s + u + 3 + 8 * std::size_t{j})), eye);
      emit_group(v, f.left, f.left ^ f.right, out, count);
    }
    u += 3 + 8 * static_cast<std::size_t>(groups);
  }
  if (stats) {
    stats->silhouette_edges = count;
    stats->tested_nodes = tested_nodes;
    stats->tested_edges = tested_edges;
  }
  return count;
}

}  // namespace silclip
