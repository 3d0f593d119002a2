#include "hull/face_box_tree.h"

#include <algorithm>
#include <cmath>

namespace silclip {

void FaceBoxTree::build(const std::vector<double>& boxes, const std::vector<std::uint8_t>& live) {
  boxes_ = &boxes;
  const std::size_t nf = live.size();
  faces_.clear();
  for (std::uint32_t f = 0; f < nf; ++f)
    if (live[f]) faces_.push_back(f);
  dead_.assign(nf, 0);
  leaf_of_.assign(nf, UINT32_MAX);
  nodes_.clear();
  parent_.clear();
  if (faces_.empty()) return;
  nodes_.reserve(2 * faces_.size() / 4 + 8);
  // Iterative median split on the longest axis of the centroids; leaves of at most 4 faces, so
  // the depth stays ~log2(n/4) and the query stack of 128 never overflows (4 measured faster
  // than 8 on the bunny hull: 0.98 s against 1.10 s).
  struct Task { std::uint32_t node, first, count; };
  std::vector<Task> tasks;
  nodes_.push_back({});
  parent_.assign(1, UINT32_MAX);
  tasks.push_back({0, 0, static_cast<std::uint32_t>(faces_.size())});
  while (!tasks.empty()) {
    const Task t = tasks.back();
    tasks.pop_back();
    Node n;
    double clo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, chi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (int k = 0; k < 3; ++k) n.lo[k] = HUGE_VAL, n.hi[k] = -HUGE_VAL;
    for (std::uint32_t i = t.first; i < t.first + t.count; ++i) {
      const double* b = &boxes[6 * static_cast<std::size_t>(faces_[i])];
      for (int k = 0; k < 3; ++k) {
        n.lo[k] = std::min(n.lo[k], b[k]);
        n.hi[k] = std::max(n.hi[k], b[3 + k]);
        const double c = b[k] + b[3 + k];
        clo[k] = std::min(clo[k], c);
        chi[k] = std::max(chi[k], c);
      }
    }
    if (t.count <= 4) {
      n.first = t.first;
      n.count = t.count;
      nodes_[t.node] = n;
      for (std::uint32_t i = t.first; i < t.first + t.count; ++i) leaf_of_[faces_[i]] = t.node;
      continue;
    }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
    const std::uint32_t half = t.count / 2;
    std::nth_element(faces_.begin() + t.first, faces_.begin() + t.first + half, faces_.begin() + t.first + t.count,
                     [&](std::uint32_t a, std::uint32_t b) {
                       return boxes[6 * static_cast<std::size_t>(a) + axis] + boxes[6 * static_cast<std::size_t>(a) + 3 + axis] <
                              boxes[6 * static_cast<std::size_t>(b) + axis] + boxes[6 * static_cast<std::size_t>(b) + 3 + axis];
                     });
    n.first = static_cast<std::uint32_t>(nodes_.size());
    n.count = 0;
    nodes_[t.node] = n;
    nodes_.push_back({});
    nodes_.push_back({});
    parent_.resize(nodes_.size(), UINT32_MAX);
    parent_[n.first] = parent_[n.first + 1] = t.node;
    tasks.push_back({n.first, t.first, half});
    tasks.push_back({n.first + 1, t.first + half, t.count - half});
  }
}

void FaceBoxTree::refit_leaf(std::uint32_t node) {
  Node& n = nodes_[node];
  for (int k = 0; k < 3; ++k) n.lo[k] = HUGE_VAL, n.hi[k] = -HUGE_VAL;
  for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
    const std::uint32_t f = faces_[i];
    if (dead_[f]) continue;
    const double* b = &(*boxes_)[6 * static_cast<std::size_t>(f)];
    for (int k = 0; k < 3; ++k) n.lo[k] = std::min(n.lo[k], b[k]), n.hi[k] = std::max(n.hi[k], b[3 + k]);
  }
}

void FaceBoxTree::refit(std::uint32_t f, bool dead) {
  if (f >= leaf_of_.size() || leaf_of_[f] == UINT32_MAX) return;
  if (dead) dead_[f] = 1;
  std::uint32_t node = leaf_of_[f];
  refit_leaf(node);
  for (node = parent_[node]; node != UINT32_MAX; node = parent_[node]) {
    Node& n = nodes_[node];
    const Node& a = nodes_[n.first];
    const Node& b = nodes_[n.first + 1];
    for (int k = 0; k < 3; ++k) n.lo[k] = std::min(a.lo[k], b.lo[k]), n.hi[k] = std::max(a.hi[k], b.hi[k]);
  }
}

}  // namespace silclip
