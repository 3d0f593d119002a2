// silclip — a bounding-box tree over the faces of a mesh that is being coarsened.
//
// The progressive hull must refuse a collapse whose new faces cut through any other face of
// the current mesh, near or far in the topology (a thin ear folding into the head). The tree is
// built over the live faces once; a face that changes is refitted in place (its leaf and the
// leaf's ancestors grow or shrink to the union of their children: O(depth)), a face that dies is
// skipped. Refitting keeps every box conservative, so queries stay exact filters; the owner
// rebuilds when the mesh has shrunk enough that the old split planes no longer fit it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silclip {

class FaceBoxTree {
 public:
  // boxes: 6 doubles per face id (min xyz, max xyz); live: which face ids to index.
  void build(const std::vector<double>& boxes, const std::vector<std::uint8_t>& live);
  // Calls visit(face) for every live indexed face whose box overlaps [lo, hi]; stops and
  // returns true as soon as visit returns true.
  template <class Visit>
  bool query(const double lo[3], const double hi[3], Visit&& visit) const;
  // The box of face f changed (boxes[6f..] already updated), or it died (dead = true).
  void refit(std::uint32_t f, bool dead = false);
  std::size_t indexed_faces() const { return faces_.size(); }

 private:
  struct Node {
    double lo[3], hi[3];
    std::uint32_t first, count;  // leaf: faces_[first, first+count); inner: count == 0, children first, first+1
  };
  void refit_leaf(std::uint32_t node);
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> parent_;       // per node (root: UINT32_MAX)
  std::vector<std::uint32_t> leaf_of_;      // per face id: its leaf node, UINT32_MAX if not indexed
  std::vector<std::uint8_t> dead_;          // per face id
  std::vector<std::uint32_t> faces_;
  const std::vector<double>* boxes_ = nullptr;
};

template <class Visit>
bool FaceBoxTree::query(const double lo[3], const double hi[3], Visit&& visit) const {
  if (nodes_.empty()) return false;
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top) {
    const Node& n = nodes_[stack[--top]];
    if (n.lo[0] > hi[0] || n.hi[0] < lo[0] || n.lo[1] > hi[1] || n.hi[1] < lo[1] || n.lo[2] > hi[2] ||
        n.hi[2] < lo[2])
      continue;
    if (n.count) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const std::uint32_t f = faces_[i];
        if (dead_[f]) continue;
        const double* b = &(*boxes_)[6 * static_cast<std::size_t>(f)];
        if (b[0] > hi[0] || b[3] < lo[0] || b[1] > hi[1] || b[4] < lo[1] || b[2] > hi[2] || b[5] < lo[2]) continue;
        if (visit(f)) return true;
      }
    } else if (top + 2 <= 128) {
      stack[top++] = n.first;
      stack[top++] = n.first + 1;
    }
  }
  return false;
}

}  // namespace silclip
