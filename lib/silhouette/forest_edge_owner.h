// silclip — which node of the flattened forest (silhouette/flat_forest.h) holds an edge of the
// mesh as one of its own edges (Sander et al. 2000, §5: every edge belongs to exactly one node).
//
// What: one pass over the stream's records (next_record) gives every lane its node's unit; the
// lanes' undirected vertex pairs, sorted, are then searched by binary search. Built once per
// forest (O(E log E); 0.2 s for the 2M edges of a 1.31M-face mesh on this 2-core machine),
// looked up in O(log E). The viewer's pick selects the node holding the picked edge.
#pragma once
#include <cstdint>
#include <vector>

#include "silhouette/flat_forest.h"

namespace silclip {

class ForestEdgeOwner {
 public:
  ForestEdgeOwner() = default;
  explicit ForestEdgeOwner(const FlatForest& forest);
  // The stream unit of the node whose own edges include the edge {a, b} (either direction), or
  // -1 when the forest has no such edge.
  long long node_of(std::uint32_t a, std::uint32_t b) const;
  std::size_t edge_count() const { return keys_.size(); }

 private:
  std::vector<std::uint64_t> keys_;   // min << 32 | max, sorted
  std::vector<std::uint32_t> units_;  // the node of keys_[i]
};

}  // namespace silclip
