// silclip — self-intersecting face pairs (see self_intersections.h).
#include "mesh/self_intersections.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <thread>

#include "geom/triangle_triangle.h"
#include "core/input_error.h"

namespace silclip {
namespace {

// Face boxes in single precision, rounded outward: half the memory of doubles, and still a
// conservative filter in front of the exact test.
struct Box {
  float lo[3], hi[3];
};

float round_down(double x) {
  const float f = static_cast<float>(x);
  return f > x ? std::nextafter(f, -INFINITY) : f;
}
float round_up(double x) {
  const float f = static_cast<float>(x);
  return f < x ? std::nextafter(f, INFINITY) : f;
}

// Closed boxes: touching counts, as touching faces may intersect.
bool overlap(const Box& a, const Box& b) {
  return a.lo[0] <= b.hi[0] && b.lo[0] <= a.hi[0] && a.lo[1] <= b.hi[1] && b.lo[1] <= a.hi[1] &&
         a.lo[2] <= b.hi[2] && b.lo[2] <= a.hi[2];
}

void expand(Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k) {
    a.lo[k] = std::min(a.lo[k], b.lo[k]);
    a.hi[k] = std::max(a.hi[k], b.hi[k]);
  }
}

// Node of the hierarchy, in depth-first order: an inner node's first child follows it and
// `index` is its second child; a leaf (count > 0) owns slots [index, index + count).
struct Node {
  Box box;
  std::uint32_t index = 0, count = 0;
};

constexpr std::uint32_t kLeafSize = 4;
// Median splits halve the face count at every level, so no root-to-leaf path of a tree over
// fewer than 2^32 faces is longer than this.
constexpr int kMaxDepth = 40;

// Nodes of the tree over n faces, level by level: halving keeps the sizes on one level within
// one of each other, so two sizes (lo and lo + 1) and their multiplicities describe a level.
std::uint32_t node_count(std::uint32_t n) {
  std::uint64_t nodes = 0, at_lo = 1, at_hi = 0;
  std::uint32_t lo = n;
  while (at_lo + at_hi > 0) {
    nodes += at_lo + at_hi;
    const std::uint32_t half = lo / 2;  // children have half or half + 1 faces
    std::uint64_t next_lo = 0, next_hi = 0;
    for (const auto& [size, count] :
         {std::pair<std::uint32_t, std::uint64_t>{lo, at_lo}, {lo + 1, at_hi}}) {
      if (size <= kLeafSize || count == 0) continue;  // leaves
      for (const std::uint32_t child : {size / 2, size - size / 2})
        (child == half ? next_lo : next_hi) += count;
    }
    lo = half;
    at_lo = next_lo;
    at_hi = next_hi;
  }
  return static_cast<std::uint32_t>(nodes);
}

class FaceHierarchy {
 public:
  // `threads` > 1 builds the upper subtrees concurrently.
  FaceHierarchy(const std::vector<Box>& boxes, unsigned threads) {
    const std::uint32_t n = static_cast<std::uint32_t>(boxes.size());
    // The build permutes these in place, so every pass over a node's faces reads memory in
    // order; face boxes are then stored in leaf order for the same reason.
    items_.resize(n);
    for (std::uint32_t f = 0; f < n; ++f) {
      items_[f].face = f;
      for (int k = 0; k < 3; ++k) {
        const float c = 0.5f * boxes[f].lo[k] + 0.5f * boxes[f].hi[k];
        items_[f].centre[k] = c == c ? c : 0.0f;  // a box from -inf to inf (beyond float range)
      }
    }
    nodes_.resize(node_count(n));
    faces_.resize(n);
    leaf_boxes_.resize(n);
    int parallel_depth = 0;
    while ((2u << parallel_depth) <= threads) ++parallel_depth;
    build(boxes, 0, 0, n, parallel_depth);
    items_.clear();
    items_.shrink_to_fit();
  }

  // Calls visit(face) for every face whose box touches `query`.
  template <class Visit>
  void query(const Box& query, Visit&& visit) const {
    std::uint32_t stack[kMaxDepth + 2];
    int top = 0;
    std::uint32_t v = 0;
    if (!overlap(nodes_[0].box, query)) return;
    for (;;) {
      const Node& node = nodes_[v];
      if (node.count > 0) {
        for (std::uint32_t i = node.index; i < node.index + node.count; ++i)
          if (overlap(leaf_boxes_[i], query)) visit(faces_[i]);
      } else {
        const bool first = overlap(nodes_[v + 1].box, query);
        const bool second = overlap(nodes_[node.index].box, query);
        if (first && second) stack[top++] = node.index;
        if (first || second) {
          v = first ? v + 1 : node.index;
          continue;
        }
      }
      if (top == 0) return;
      v = stack[--top];
    }
  }

 private:
  struct Item {
    float centre[3];
    std::uint32_t face;
  };

  // Builds node v over items [begin, end) and returns its box.
  Box build(const std::vector<Box>& boxes, std::uint32_t v, std::uint32_t begin, std::uint32_t end,
            int parallel_depth) {
    Node& node = nodes_[v];
    if (end - begin <= kLeafSize) {
      node.index = begin;
      node.count = end - begin;
      for (std::uint32_t i = begin; i < end; ++i) {
        faces_[i] = items_[i].face;
        leaf_boxes_[i] = boxes[items_[i].face];
      }
      node.box = leaf_boxes_[begin];
      for (std::uint32_t i = begin + 1; i < end; ++i) expand(node.box, leaf_boxes_[i]);
      return node.box;
    }
    float lo[3], hi[3];
    for (int k = 0; k < 3; ++k) lo[k] = hi[k] = items_[begin].centre[k];
    for (std::uint32_t i = begin + 1; i < end; ++i)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], items_[i].centre[k]);
        hi[k] = std::max(hi[k], items_[i].centre[k]);
      }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(
        items_.begin() + begin, items_.begin() + mid, items_.begin() + end,
        [axis](const Item& a, const Item& b) { return a.centre[axis] < b.centre[axis]; });
    const std::uint32_t second = v + 1 + node_count(mid - begin);
    node.index = second;
    node.count = 0;
    Box box, other;
    if (parallel_depth > 0) {
      std::thread worker([&] { other = build(boxes, second, mid, end, parallel_depth - 1); });
      box = build(boxes, v + 1, begin, mid, parallel_depth - 1);
      worker.join();
    } else {
      box = build(boxes, v + 1, begin, mid, 0);
      other = build(boxes, second, mid, end, 0);
    }
    expand(box, other);
    nodes_[v].box = box;
    return box;
  }

  std::vector<Item> items_;  // during the build only
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> faces_;  // face of each leaf slot
  std::vector<Box> leaf_boxes_;       // its box
};

struct MeshView {
  const double* positions;
  const std::uint32_t* triangles;
  const Box* boxes;
};

bool faces_intersect(const MeshView& m, std::uint32_t f, std::uint32_t g) {
  return mesh_triangles_intersect(m.positions, m.triangles + 3 * std::size_t(f),
                                  m.triangles + 3 * std::size_t(g));
}

// Pairs (f, g > f) for faces f in [begin, end), in order, stopping once `limit` are found.
void search_faces(const MeshView& m, const FaceHierarchy& tree, std::uint32_t begin,
                  std::uint32_t end, std::size_t limit, std::vector<std::uint32_t>& partners,
                  std::vector<FacePair>& out) {
  for (std::uint32_t f = begin; f < end && out.size() < limit; ++f) {
    partners.clear();
    tree.query(m.boxes[f], [&](std::uint32_t g) {
      if (g > f && faces_intersect(m, f, g)) partners.push_back(g);
    });
    std::sort(partners.begin(), partners.end());
    for (std::uint32_t g : partners) out.emplace_back(f, g);
  }
}

void validate(const double* positions, std::size_t vertex_count, const std::uint32_t* triangles,
              std::size_t face_count) {
  if (face_count > 0xffffffffu)
    throw InputError("self-intersection check: more than 2^32 - 1 faces");
  for (std::size_t i = 0; i < 3 * vertex_count; ++i)
    if (!std::isfinite(positions[i]))
      throw InputError("self-intersection check: vertex " + std::to_string(i / 3) +
                       " has a coordinate that is not finite; fix or remove it");
  for (std::size_t i = 0; i < 3 * face_count; ++i)
    if (triangles[i] >= vertex_count)
      throw InputError("self-intersection check: face " + std::to_string(i / 3) +
                       " refers to vertex " + std::to_string(triangles[i]) + " but there are " +
                       std::to_string(vertex_count) + " vertices");
}

}  // namespace

std::vector<FacePair> find_self_intersections(const double* positions, std::size_t vertex_count,
                                              const std::uint32_t* triangles,
                                              std::size_t face_count, std::size_t max_pairs) {
  validate(positions, vertex_count, triangles, face_count);
  std::vector<FacePair> result;
  if (max_pairs == 0 || face_count < 2) return result;
  const std::uint32_t n = static_cast<std::uint32_t>(face_count);

  std::vector<Box> boxes(n);
  for (std::uint32_t f = 0; f < n; ++f) {
    const double* p[3];
    for (int c = 0; c < 3; ++c)
      p[c] = positions + 3 * std::size_t(triangles[3 * std::size_t(f) + c]);
    for (int k = 0; k < 3; ++k) {
      boxes[f].lo[k] = round_down(std::min({p[0][k], p[1][k], p[2][k]}));
      boxes[f].hi[k] = round_up(std::max({p[0][k], p[1][k], p[2][k]}));
    }
  }
  const MeshView mesh{positions, triangles, boxes.data()};

  // A neighbourhood of a few dozen faces (the hull's collapse test): all pairs, no tree.
  if (n <= 32) {
    for (std::uint32_t f = 0; f < n && result.size() < max_pairs; ++f)
      for (std::uint32_t g = f + 1; g < n && result.size() < max_pairs; ++g)
        if (overlap(boxes[f], boxes[g]) && faces_intersect(mesh, f, g)) result.emplace_back(f, g);
    return result;
  }

  unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), 8u));
  threads = std::min<unsigned>(threads, (n + 8191) / 8192);
  const FaceHierarchy tree(boxes, threads);
  constexpr std::uint32_t kChunk = 1024;
  const std::uint32_t chunk_count = (n + kChunk - 1) / kChunk;

  // Chunk c covers faces [c * kChunk, (c + 1) * kChunk). Chunks are taken in increasing order,
  // so the taken ones always form a prefix; `found` counts pairs of finished chunks, and once it
  // reaches max_pairs no further chunk is taken: the first max_pairs pairs lie in that prefix.
  std::vector<std::vector<FacePair>> chunk_pairs(chunk_count);
  std::atomic<std::uint32_t> next_chunk{0};
  std::atomic<std::size_t> found{0};
  auto work = [&] {
    std::vector<std::uint32_t> partners;
    while (found.load(std::memory_order_relaxed) < max_pairs) {
      const std::uint32_t c = next_chunk.fetch_add(1);
      if (c >= chunk_count) break;
      const std::uint32_t begin = c * kChunk, end = std::min(n, begin + kChunk);
      search_faces(mesh, tree, begin, end, max_pairs, partners, chunk_pairs[c]);
      found.fetch_add(chunk_pairs[c].size());
    }
  };
  if (threads <= 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
  }

  for (const std::vector<FacePair>& pairs : chunk_pairs) {
    for (const FacePair& p : pairs) {
      if (result.size() == max_pairs) return result;
      result.push_back(p);
    }
  }
  return result;
}

std::size_t count_self_intersections(const double* positions, std::size_t vertex_count,
                                     const std::uint32_t* triangles, std::size_t face_count) {
  return find_self_intersections(positions, vertex_count, triangles, face_count).size();
}

}  // namespace silclip
