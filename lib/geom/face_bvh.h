// silclip — the library's one bounding-volume hierarchy over the faces of a triangle mesh.
//
// Every search over faces goes through it: the self-intersection broad phase
// (mesh/self_intersections), the nesting check's exact filters and rays (hull/nesting_check),
// the hierarchical winding number with its per-node caps (geom/winding_number, Jacobson et al.
// 2013, §3.2), and the hull builder's test of new faces against the live mesh, refitted in place
// as the mesh is coarsened (hull/hull_builder, Sander et al. 2000, §3).
//
// Build: boxes are the exact min and max of each face's corner coordinates (FaceBvh, double),
// so a box query is an exact filter; FaceBvhF stores them in float rounded outward, half the
// memory, a conservative filter (a superset) for callers with an exact test behind it. A node
// of more than `leaf_size` faces is split at the median (its first half gets floor(count / 2)
// faces) of the face-box centres along the longest axis of the centres' box (the lowest axis
// on a tie), ties in the centre broken by the input order: the tree is a function of the boxes
// alone, and its depth is about log2(n / leaf_size) whatever the face sizes (one huge face
// among many tiny ones costs one wide query, not a deep tree). Upper levels are built one level
// at a time with every node of a level in parallel, then the subtrees below them in parallel
// (geom/parallel_for); the result does not depend on the thread count.
// Layout: flat arrays, nodes in depth-first order — an inner node's first child is the next
// node, `first` is its second child; a leaf owns slots [first, first + count) of the leaf
// order, in which the faces' ids and boxes are stored. Per-node side data lives in the caller's
// own array indexed by node (the winding number's caps); traverse() hands out node indices.
// Refit (option `refit`): a face's box changes in place (its leaf, then every ancestor, becomes
// the union of its children: O(depth)); an empty box (lo > hi) removes the face from every
// query. Boxes stay conservative; the caller rebuilds when they have grown loose.
// Queries visit faces in the tree's order; visit(face) — or visit(face, box), box the face's
// stored 6 values — returns false to stop the query (the query then returns false), or returns
// nothing to go on to the end.
// By hand, not Embree: Embree's trees are float, opaque (no per-node data, no exact box or
// padded-segment filter, no single-face refit); the bake keeps Embree for its rays and points.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/cancellation.h"

namespace silclip {

struct FaceBvhOptions {
  std::uint32_t leaf_size = 4;  // a node of at most this many faces is a leaf (0 counts as 1)
  unsigned threads = 0;         // build workers (geom/parallel_for: 0 all cores)
  bool refit = false;           // keep what refit() needs (a parent per node, a leaf per face id)
  const CancelFlag* cancel = nullptr;  // polled by the parallel build (throws Cancelled)
};

// Real: the scalar of the stored boxes (double: exact; float: rounded outward).
template <class Real>
class BasicFaceBvh {
 public:
  struct Node {
    Real box[6];              // min xyz, max xyz
    std::uint32_t first = 0;  // leaf: its first slot; inner: its second child
    std::uint32_t count = 0;  // leaf: its slot count (> 0); inner: 0
    bool leaf() const { return count > 0; }
    const Real* lo() const { return box; }
    const Real* hi() const { return box + 3; }
  };
  struct Closest {
    std::uint32_t face = std::numeric_limits<std::uint32_t>::max();  // none: max()
    double u = 0, v = 0;  // point = A + u·(B − A) + v·(C − A) (point_triangle.h)
    double distance2 = std::numeric_limits<double>::infinity();
  };

  // Over the triangles (positions x y z per vertex, 3 indices per face, every index valid):
  // face f has id f.
  void build(const double* positions, const std::uint32_t* triangles, std::size_t face_count,
             const FaceBvhOptions& options = {});
  // Over given boxes: boxes[6i .. 6i+5] = min xyz, max xyz of item i, whose face id is ids[i]
  // (ids null: i). Ids must be distinct.
  void build_boxes(const double* boxes, std::size_t count, const std::uint32_t* ids,
                   const FaceBvhOptions& options = {});
  // The same with the boxes computed on demand, box_of(i, lo, hi) for item i (called a few
  // times per item, from the build's workers at once): no copy of them is made.
  template <class BoxOf>
  void build_with(std::size_t count, const std::uint32_t* ids, const BoxOf& box_of,
                  const FaceBvhOptions& options = {}) {
    build_function(
        count, ids,
        [](const void* context, std::uint32_t i, double lo[3], double hi[3]) {
          (*static_cast<const BoxOf*>(context))(i, lo, hi);
        },
        &box_of, options);
  }
  using BoxFunction = void (*)(const void* context, std::uint32_t item, double lo[3], double hi[3]);
  void build_function(std::size_t count, const std::uint32_t* ids, BoxFunction box_of,
                      const void* context, const FaceBvhOptions& options = {});

  bool empty() const { return nodes_.empty(); }
  std::size_t size() const { return faces_.size(); }  // faces indexed (slots)
  std::size_t node_count() const { return nodes_.size(); }
  const Node& node(std::uint32_t i) const { return nodes_[i]; }
  const Node& root() const { return nodes_[0]; }  // not empty()
  std::uint32_t face_at(std::uint32_t slot) const { return faces_[slot]; }
  const Real* box_at(std::uint32_t slot) const { return &boxes_[6 * std::size_t{slot}]; }

  // Faces whose closed box meets the closed box [lo, hi] (Q: double, or float for FaceBvhF with
  // a query box the caller rounded outward).
  template <class Q, class Visit>
  bool query_box(const Q lo[3], const Q hi[3], Visit&& visit) const {
    return walk([&](const Real* b) { return overlap(b, b + 3, lo, hi); }, visit);
  }

  // Faces whose box, padded by `pad` on every side, the segment [a, b] may meet: a superset of
  // the faces it meets when `pad` exceeds the rounding of the slab test (a few ulps of the
  // coordinates).
  template <class Visit>
  bool query_segment(const double a[3], const double b[3], double pad, Visit&& visit) const {
    const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    return query_ray(a, d, 0.0, 1.0, pad, visit);
  }
  // The same for the points o + t·d, t in [t0, t1] (t1 may be +infinity: a ray).
  template <class Visit>
  bool query_ray(const double o[3], const double d[3], double t0, double t1, double pad,
                 Visit&& visit) const {
    return walk([&](const Real* b) { return slab(b, o, d, t0, t1, pad); }, visit);
  }

  // The nearest point to p of the indexed faces of the mesh (positions, triangles: as given to
  // build, or the mesh the ids of build_boxes name), searched within sqrt(max_distance2).
  // Nearest child first, nodes farther than the best so far skipped; among faces at the same
  // distance the first visited. face == max() when none lies within the limit.
  Closest closest(const double p[3], const double* positions, const std::uint32_t* triangles,
                  double max_distance2 = std::numeric_limits<double>::infinity()) const;

  // Depth-first traversal for side data: open(node) for the root, and for both children of
  // every inner node that open() returned true for; leaf(node) after open() returned true for
  // a leaf. Both take the node index.
  template <class Open, class Leaf>
  void traverse(Open&& open, Leaf&& leaf) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[kMaxDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const std::uint32_t i = stack[--top];
      if (!open(i)) continue;
      const Node& n = nodes_[i];
      if (n.leaf()) {
        leaf(i);
        continue;
      }
      stack[top++] = n.first;
      stack[top++] = i + 1;
    }
  }

  // Refit (options.refit): face `face` now has box [lo, hi] (lo > hi on an axis: removed from
  // every query; float: rounded outward). A face id not indexed is ignored.
  void refit(std::uint32_t face, const double lo[3], const double hi[3]);
  void remove(std::uint32_t face);

  // The box [lo, hi] as this tree stores it (Real float: rounded outward), for query boxes
  // that match the stored ones.
  static void stored_box(const double lo[3], const double hi[3], Real box[6]) {
    for (int k = 0; k < 3; ++k) {
      box[k] = round_down(lo[k]);
      box[3 + k] = round_up(hi[k]);
    }
  }

  // The number of nodes of the tree over n faces with this leaf size (depth-first positions).
  static std::uint32_t nodes_for(std::uint32_t n, std::uint32_t leaf_size);

 private:
  // Median splits halve the count at every level: no path of a tree over < 2^32 faces is
  // longer than this, and a traversal's stack (at most one entry per level) fits.
  static constexpr int kMaxDepth = 64;

  // x rounded to Real, down or up (float: the nearest float on that side; double: x). The float
  // step to the neighbour is taken on the bits (f finite or infinite, x not NaN): this runs for
  // every face a few times per build and per query, where a libm call shows.
  static float float_step(float f, bool down) {
    if (f == 0) return down ? -std::numeric_limits<float>::denorm_min() : std::numeric_limits<float>::denorm_min();
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    bits += (f > 0) == down ? static_cast<std::uint32_t>(-1) : 1u;  // toward zero: one less
    std::memcpy(&f, &bits, sizeof bits);
    return f;
  }
  static Real round_down(double x) {
    if constexpr (std::is_same_v<Real, double>) {
      return x;
    } else {
      const float f = static_cast<float>(x);
      return f > x ? float_step(f, true) : f;
    }
  }
  static Real round_up(double x) {
    if constexpr (std::is_same_v<Real, double>) {
      return x;
    } else {
      const float f = static_cast<float>(x);
      return f < x ? float_step(f, false) : f;
    }
  }

  template <class Q>
  static bool overlap(const Real* alo, const Real* ahi, const Q* blo, const Q* bhi) {
    return alo[0] <= bhi[0] && blo[0] <= ahi[0] && alo[1] <= bhi[1] && blo[1] <= ahi[1] &&
           alo[2] <= bhi[2] && blo[2] <= ahi[2];
  }
  static bool slab(const Real* box, const double* o, const double* d, double t0, double t1,
                   double pad) {
    for (int k = 0; k < 3; ++k) {
      const double l = box[k] - pad, h = box[3 + k] + pad;
      if (!(l <= h)) return false;  // an empty box (a removed face)
      if (d[k] == 0) {
        if (o[k] < l || o[k] > h) return false;
        continue;
      }
      double u = (l - o[k]) / d[k], v = (h - o[k]) / d[k];
      if (u > v) std::swap(u, v);
      t0 = std::max(t0, u);
      t1 = std::min(t1, v);
      if (t0 > t1) return false;
    }
    return true;
  }

  // The nodes whose box passes `hits` (a predicate on a box of 6 Real), children tested before
  // they are pushed; visit for the faces whose own box passes it, in slot order.
  template <class Hits, class Visit>
  bool walk(Hits&& hits, Visit& visit) const {
    if (nodes_.empty() || !hits(nodes_[0].box)) return true;
    std::uint32_t stack[kMaxDepth];
    int top = 0;
    std::uint32_t v = 0;
    for (;;) {
      const Node& n = nodes_[v];
      if (n.leaf()) {
        for (std::uint32_t s = n.first; s < n.first + n.count; ++s) {
          const Real* box = &boxes_[6 * std::size_t{s}];
          if (!hits(box)) continue;
          if constexpr (std::is_invocable_v<Visit&, std::uint32_t, const Real*>) {
            if constexpr (std::is_void_v<std::invoke_result_t<Visit&, std::uint32_t, const Real*>>) {
              visit(faces_[s], box);
            } else if (!visit(faces_[s], box)) {
              return false;
            }
          } else if constexpr (std::is_void_v<std::invoke_result_t<Visit&, std::uint32_t>>) {
            visit(faces_[s]);
          } else if (!visit(faces_[s])) {
            return false;
          }
        }
      } else {
        const bool first = hits(nodes_[v + 1].box);
        const bool second = hits(nodes_[n.first].box);
        if (first && second) stack[top++] = n.first;
        if (first || second) {
          v = first ? v + 1 : n.first;
          continue;
        }
      }
      if (top == 0) return true;
      v = stack[--top];
    }
  }

  template <class BoxOf>
  void build_from(std::size_t count, const std::uint32_t* ids, BoxOf&& box_of, const FaceBvhOptions& options);
  void finish_build(const FaceBvhOptions& options, std::size_t id_bound);
  void refit_up(std::uint32_t leaf);

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> faces_;  // face id per slot
  std::vector<Real> boxes_;           // 6 per slot
  std::vector<std::uint32_t> parent_;   // refit: per node (root: max())
  std::vector<std::uint32_t> leaf_of_;  // refit: per face id (max(): not indexed)
};

using FaceBvh = BasicFaceBvh<double>;
using FaceBvhF = BasicFaceBvh<float>;
extern template class BasicFaceBvh<double>;
extern template class BasicFaceBvh<float>;

}  // namespace silclip
