// silclip — which forest node holds an edge (silhouette/forest_edge_owner.h).
#include "silhouette/forest_edge_owner.h"

#include <algorithm>
#include <numeric>

namespace silclip {

namespace {
inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t{a} << 32 | b) : (std::uint64_t{b} << 32 | a);
}
}  // namespace

ForestEdgeOwner::ForestEdgeOwner(const FlatForest& forest) {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> pairs;
  pairs.reserve(forest.edges);
  for (std::size_t u = 0; u < forest.stream.size(); u = forest.next_record(u)) {
    const StreamNode& n = forest.node_at(u);
    for (std::uint32_t e = 0; e < n.edge_count; ++e) {
      const std::size_t lane = std::size_t{n.first_edge} + e;
      if (2 * lane + 1 >= forest.edge_vertices.size()) break;
      pairs.emplace_back(edge_key(forest.edge_vertices[2 * lane], forest.edge_vertices[2 * lane + 1]),
                         static_cast<std::uint32_t>(u));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  keys_.resize(pairs.size());
  units_.resize(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) keys_[i] = pairs[i].first, units_[i] = pairs[i].second;
}

long long ForestEdgeOwner::node_of(std::uint32_t a, std::uint32_t b) const {
  const std::uint64_t k = edge_key(a, b);
  const auto it = std::lower_bound(keys_.begin(), keys_.end(), k);
  if (it == keys_.end() || *it != k) return -1;
  return units_[static_cast<std::size_t>(it - keys_.begin())];
}

}  // namespace silclip
