// silclip — the face hierarchy (see face_bvh.h).
#include "geom/face_bvh.h"

#include <cmath>
#include <type_traits>

#include "geom/parallel_for.h"
#include "geom/point_triangle.h"

namespace silclip {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// Below this many faces per worker the build runs on one thread.
constexpr std::size_t kParallelBuildFaces = 8192;

template <class Real>
struct Item {
  Real centre[3];
  std::uint32_t item;  // index of the input face or box (the tie-break)
};

template <class Real>
void set_empty(Real* box) {
  for (int k = 0; k < 3; ++k) {
    box[k] = INFINITY;
    box[3 + k] = -INFINITY;
  }
}
template <class Real>
void expand(Real* box, const Real* other) {
  for (int k = 0; k < 3; ++k) {
    box[k] = std::min(box[k], other[k]);
    box[3 + k] = std::max(box[3 + k], other[3 + k]);
  }
}

template <class Real>
double box_distance2(const Real* box, const double* p) {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max({box[k] - p[k], 0.0, p[k] - box[3 + k]});
    s += d * d;
  }
  return s;
}

// The split of the items into nodes; the boxes are set afterwards, bottom-up.
template <class Real>
struct Builder {
  std::uint32_t leaf_size;
  std::vector<Item<Real>>& items;
  std::vector<typename BasicFaceBvh<Real>::Node>& nodes;
  std::vector<std::uint32_t>& faces;

  struct Task {
    std::uint32_t node, begin, end;
  };

  // Node t.node over items [t.begin, t.end): a leaf (returns false), or split (children's
  // tasks into a and b, returns true).
  bool split(const Task& t, Task& a, Task& b) {
    typename BasicFaceBvh<Real>::Node& node = nodes[t.node];
    const std::uint32_t count = t.end - t.begin;
    if (count <= leaf_size) {
      node.first = t.begin;
      node.count = count;
      // The face ids, slot boxes and node boxes follow once the items are gone.
      for (std::uint32_t s = t.begin; s < t.end; ++s) faces[s] = items[s].item;
      return false;
    }
    Real lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::uint32_t i = t.begin; i < t.end; ++i)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], items[i].centre[k]);
        hi[k] = std::max(hi[k], items[i].centre[k]);
      }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
    const std::uint32_t mid = t.begin + count / 2;
    std::nth_element(items.begin() + t.begin, items.begin() + mid, items.begin() + t.end,
                     [axis](const Item<Real>& x, const Item<Real>& y) {
                       return x.centre[axis] != y.centre[axis] ? x.centre[axis] < y.centre[axis]
                                                               : x.item < y.item;
                     });
    const std::uint32_t second = t.node + 1 + BasicFaceBvh<Real>::nodes_for(mid - t.begin, leaf_size);
    node.first = second;
    node.count = 0;
    a = {t.node + 1, t.begin, mid};
    b = {second, mid, t.end};
    return true;
  }

  void subtree(const Task& t) {
    Task a, b;
    if (!split(t, a, b)) return;
    subtree(a);
    subtree(b);
  }
};

}  // namespace

template <class Real>
std::uint32_t BasicFaceBvh<Real>::nodes_for(std::uint32_t n, std::uint32_t leaf_size) {
  if (n == 0) return 0;
  leaf_size = std::max<std::uint32_t>(1, leaf_size);
  // Halving keeps the sizes on one level within one of each other, so two sizes (lo and
  // lo + 1) and their multiplicities describe a level.
  std::uint64_t nodes = 0, at_lo = 1, at_hi = 0;
  std::uint32_t lo = n;
  while (at_lo + at_hi > 0) {
    nodes += at_lo + at_hi;
    const std::uint32_t half = lo / 2;  // children have half or half + 1 faces
    std::uint64_t next_lo = 0, next_hi = 0;
    for (const auto& [size, count] : {std::pair<std::uint64_t, std::uint64_t>{lo, at_lo}, {std::uint64_t{lo} + 1, at_hi}}) {
      if (size <= leaf_size || count == 0) continue;  // leaves
      for (const std::uint64_t child : {size / 2, size - size / 2}) (child == half ? next_lo : next_hi) += count;
    }
    lo = half;
    at_lo = next_lo;
    at_hi = next_hi;
  }
  return static_cast<std::uint32_t>(nodes);
}

template <class Real>
void BasicFaceBvh<Real>::build(const double* positions, const std::uint32_t* triangles, std::size_t face_count,
                               const FaceBvhOptions& options) {
  auto box_of = [&](std::uint32_t f, Real* box) {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int c = 0; c < 3; ++c) {
      const double* p = positions + 3 * std::size_t{triangles[3 * std::size_t{f} + c]};
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
    stored_box(lo, hi, box);
  };
  build_from(face_count, nullptr, box_of, options);
}

template <class Real>
void BasicFaceBvh<Real>::build_boxes(const double* boxes, std::size_t count, const std::uint32_t* ids,
                                     const FaceBvhOptions& options) {
  auto box_of = [&](std::uint32_t i, Real* box) {
    const double* b = boxes + 6 * std::size_t{i};
    stored_box(b, b + 3, box);
  };
  build_from(count, ids, box_of, options);
}

template <class Real>
void BasicFaceBvh<Real>::build_function(std::size_t count, const std::uint32_t* ids, BoxFunction box_of,
                                        const void* context, const FaceBvhOptions& options) {
  auto stored = [&](std::uint32_t i, Real* box) {
    double lo[3], hi[3];
    box_of(context, i, lo, hi);
    stored_box(lo, hi, box);
  };
  build_from(count, ids, stored, options);
}

template <class Real>
template <class BoxOf>
void BasicFaceBvh<Real>::build_from(std::size_t count, const std::uint32_t* ids, BoxOf&& box_of,
                                    const FaceBvhOptions& options) {
  nodes_.clear();
  faces_.clear();
  boxes_.clear();
  parent_.clear();
  leaf_of_.clear();
  const std::uint32_t n = static_cast<std::uint32_t>(count);
  std::size_t id_bound = 0;
  if (n == 0) return;
  const std::uint32_t leaf_size = std::max<std::uint32_t>(1, options.leaf_size);
  std::vector<Item<Real>> items(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    Item<Real>& it = items[i];
    it.item = i;
    id_bound = std::max<std::size_t>(id_bound, std::size_t{ids ? ids[i] : i} + 1);
    Real b[6];
    box_of(i, b);
    for (int k = 0; k < 3; ++k) {
      const Real c = static_cast<Real>(0.5) * b[k] + static_cast<Real>(0.5) * b[3 + k];
      it.centre[k] = c == c ? c : static_cast<Real>(0);  // an empty box (+inf, -inf)
    }
  }
  nodes_.resize(nodes_for(n, leaf_size));
  faces_.resize(n);
  using B = Builder<Real>;
  B builder{leaf_size, items, nodes_, faces_};

  ParallelOptions parallel;
  parallel.threads = options.threads;
  parallel.min_per_worker = kParallelBuildFaces;
  parallel.cancel = options.cancel;
  const unsigned workers = parallel_workers(n, parallel);
  if (workers <= 1) {
    throw_if_cancelled(options.cancel);
    builder.subtree({0, 0, n});
  } else {
    // Upper levels one at a time, every node of a level in parallel, until there are enough
    // subtrees to share; then the subtrees.
    std::vector<typename B::Task> level{{0, 0, n}}, next;
    ParallelOptions per_node = parallel;
    per_node.min_per_worker = 1;
    while (level.size() < 8 * std::size_t{workers}) {
      std::vector<typename B::Task> children(2 * level.size(), typename B::Task{kNone, 0, 0});
      parallel_for(level.size(), per_node, [&](std::size_t i) {
        typename B::Task a, b;
        if (builder.split(level[i], a, b)) children[2 * i] = a, children[2 * i + 1] = b;
      });
      next.clear();
      for (std::size_t i = 0; i < level.size(); ++i)
        if (children[2 * i].node != kNone) {
          next.push_back(children[2 * i]);
          next.push_back(children[2 * i + 1]);
        }
      level.swap(next);
      if (level.empty()) break;
    }
    parallel_for(level.size(), per_node, [&](std::size_t i) { builder.subtree(level[i]); });
  }
  // The items freed first, so that the build's peak is the larger of the two, not their sum.
  std::vector<Item<Real>>().swap(items);
  // Slot boxes in input order (the inputs read in sequence, the boxes scattered), then ids.
  boxes_.resize(6 * std::size_t{n});
  std::vector<std::uint32_t> slot_of(n);
  for (std::uint32_t slot = 0; slot < n; ++slot) slot_of[faces_[slot]] = slot;
  ParallelOptions fill = parallel;
  fill.chunk = 4096;
  fill.min_per_worker = kParallelBuildFaces;
  parallel_for(n, fill, [&](std::size_t i) {
    box_of(static_cast<std::uint32_t>(i), &boxes_[6 * std::size_t{slot_of[i]}]);
  });
  if (ids)
    for (std::uint32_t slot = 0; slot < n; ++slot) faces_[slot] = ids[faces_[slot]];
  // Node boxes bottom-up: in depth-first order every child comes after its parent.
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& node = nodes_[i];
    if (node.leaf()) {
      set_empty(node.box);
      for (std::uint32_t slot = node.first; slot < node.first + node.count; ++slot)
        expand(node.box, &boxes_[6 * std::size_t{slot}]);
    } else {
      for (int k = 0; k < 6; ++k) node.box[k] = nodes_[i + 1].box[k];
      expand(node.box, nodes_[node.first].box);
    }
  }
  finish_build(options, id_bound);
}

template <class Real>
void BasicFaceBvh<Real>::finish_build(const FaceBvhOptions& options, std::size_t id_bound) {
  if (!options.refit) return;
  parent_.assign(nodes_.size(), kNone);
  leaf_of_.assign(id_bound, kNone);
  for (std::uint32_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    if (n.leaf()) {
      for (std::uint32_t s = n.first; s < n.first + n.count; ++s) leaf_of_[faces_[s]] = i;
    } else {
      parent_[i + 1] = parent_[n.first] = i;
    }
  }
}

template <class Real>
void BasicFaceBvh<Real>::refit(std::uint32_t face, const double lo[3], const double hi[3]) {
  if (face >= leaf_of_.size() || leaf_of_[face] == kNone) return;
  const std::uint32_t leaf = leaf_of_[face];
  const Node& n = nodes_[leaf];
  for (std::uint32_t s = n.first; s < n.first + n.count; ++s)
    if (faces_[s] == face) {
      stored_box(lo, hi, &boxes_[6 * std::size_t{s}]);
    }
  refit_up(leaf);
}

template <class Real>
void BasicFaceBvh<Real>::remove(std::uint32_t face) {
  double empty[6];
  set_empty(empty);
  refit(face, empty, empty + 3);
}

template <class Real>
void BasicFaceBvh<Real>::refit_up(std::uint32_t leaf) {
  Node& n = nodes_[leaf];
  set_empty(n.box);
  for (std::uint32_t s = n.first; s < n.first + n.count; ++s) expand(n.box, &boxes_[6 * std::size_t{s}]);
  for (std::uint32_t v = parent_[leaf]; v != kNone; v = parent_[v]) {
    Node& p = nodes_[v];
    for (int k = 0; k < 6; ++k) p.box[k] = nodes_[v + 1].box[k];
    expand(p.box, nodes_[p.first].box);
  }
}

template <class Real>
typename BasicFaceBvh<Real>::Closest BasicFaceBvh<Real>::closest(const double p[3], const double* positions,
                                                                 const std::uint32_t* triangles,
                                                                 double max_distance2) const {
  Closest best;
  best.distance2 = max_distance2;
  if (nodes_.empty()) return best;
  struct Entry {
    std::uint32_t node;
    double d2;
  };
  Entry stack[kMaxDepth + 1];
  int top = 0;
  stack[top++] = {0, box_distance2(nodes_[0].box, p)};
  auto better = [&](double d2) { return d2 < best.distance2 || (best.face == kNone && d2 <= best.distance2); };
  while (top > 0) {
    const Entry e = stack[--top];
    if (!better(e.d2)) continue;
    const Node& n = nodes_[e.node];
    if (n.leaf()) {
      for (std::uint32_t s = n.first; s < n.first + n.count; ++s) {
        if (!better(box_distance2(&boxes_[6 * std::size_t{s}], p))) continue;
        const std::uint32_t f = faces_[s];
        const std::uint32_t* t = triangles + 3 * std::size_t{f};
        double u, v;
        const double d2 = point_triangle_distance2(positions + 3 * std::size_t{t[0]}, positions + 3 * std::size_t{t[1]},
                                                   positions + 3 * std::size_t{t[2]}, p, &u, &v);
        if (better(d2)) best = {f, u, v, d2};
      }
      continue;
    }
    const Entry a{e.node + 1, box_distance2(nodes_[e.node + 1].box, p)};
    const Entry b{n.first, box_distance2(nodes_[n.first].box, p)};
    if (a.d2 <= b.d2) {  // the nearer child on top
      stack[top++] = b;
      stack[top++] = a;
    } else {
      stack[top++] = a;
      stack[top++] = b;
    }
  }
  return best;
}

template class BasicFaceBvh<double>;
template class BasicFaceBvh<float>;

}  // namespace silclip
