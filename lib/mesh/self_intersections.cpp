// silclip — self-intersecting face pairs (see self_intersections.h).
#include "mesh/self_intersections.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "geom/face_bvh.h"
#include "geom/parallel_for.h"
#include "geom/triangle_triangle.h"
#include "core/input_error.h"

namespace silclip {
namespace {

// Closed boxes: touching counts, as touching faces may intersect.
void face_box(const double* positions, const std::uint32_t* triangles, std::uint32_t f, double lo[3],
              double hi[3]) {
  const double* p[3];
  for (int c = 0; c < 3; ++c) p[c] = positions + 3 * std::size_t(triangles[3 * std::size_t(f) + c]);
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::min({p[0][k], p[1][k], p[2][k]});
    hi[k] = std::max({p[0][k], p[1][k], p[2][k]});
  }
}

bool faces_intersect(const double* positions, const std::uint32_t* triangles, std::uint32_t f,
                     std::uint32_t g) {
  return mesh_triangles_intersect(positions, triangles + 3 * std::size_t(f), triangles + 3 * std::size_t(g));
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

namespace {

// The search both entry points share. Pairs are found chunk by chunk (chunk c: faces
// [c * kChunk, (c + 1) * kChunk)); chunks are taken in increasing order, so the taken ones
// always form a prefix, and `found` counts the pairs of finished chunks: once it reaches `limit`
// a chunk taken after that finds nothing, since the first `limit` pairs lie in the finished
// chunks before it. With `pairs` null only the counts are kept (no pair is stored).
std::size_t search_pairs(const double* positions, std::size_t vertex_count, const std::uint32_t* triangles,
                         std::size_t face_count, std::size_t limit, const CancelFlag* cancel,
                         std::vector<FacePair>* pairs) {
  validate(positions, vertex_count, triangles, face_count);
  if (limit == 0 || face_count < 2) return 0;
  const std::uint32_t n = static_cast<std::uint32_t>(face_count);
  std::size_t total = 0;
  auto take = [&](std::uint32_t f, std::uint32_t g) {
    ++total;
    if (pairs) pairs->emplace_back(f, g);
  };

  // A neighbourhood of a few dozen faces (the hull's collapse test): all pairs, no tree.
  if (n <= 32) {
    double boxes[32][6];
    for (std::uint32_t f = 0; f < n; ++f) face_box(positions, triangles, f, boxes[f], boxes[f] + 3);
    auto overlap = [&](std::uint32_t f, std::uint32_t g) {
      for (int k = 0; k < 3; ++k)
        if (boxes[f][k] > boxes[g][3 + k] || boxes[g][k] > boxes[f][3 + k]) return false;
      return true;
    };
    for (std::uint32_t f = 0; f < n && total < limit; ++f)
      for (std::uint32_t g = f + 1; g < n && total < limit; ++g)
        if (overlap(f, g) && faces_intersect(positions, triangles, f, g)) take(f, g);
    return total;
  }

  // Boxes in single precision, rounded outward: half the memory of doubles, and still a
  // conservative filter in front of the exact test.
  FaceBvhF tree;
  FaceBvhOptions tree_options;  // leaves of 4 faces
  tree_options.cancel = cancel;
  tree.build(positions, triangles, n, tree_options);
  constexpr std::uint32_t kChunk = 1024;
  const std::uint32_t chunk_count = (n + kChunk - 1) / kChunk;

  std::vector<std::vector<FacePair>> chunk_pairs(pairs ? chunk_count : 0);
  std::vector<std::size_t> chunk_counts(chunk_count, 0);
  std::atomic<std::size_t> found{0};
  ParallelOptions parallel;
  parallel.min_per_worker = 8;  // chunks: no more workers than one per 8,192 faces
  parallel.cancel = cancel;
  std::vector<std::vector<std::uint32_t>> partners(parallel_workers(chunk_count, parallel));
  parallel_for_workers(chunk_count, parallel, [&](std::size_t c, unsigned worker) {
    if (found.load(std::memory_order_relaxed) >= limit) return;
    std::size_t& count = chunk_counts[c];
    const std::uint32_t begin = static_cast<std::uint32_t>(c) * kChunk, end = std::min(n, begin + kChunk);
    for (std::uint32_t f = begin; f < end && count < limit; ++f) {
      std::vector<std::uint32_t>& with = partners[worker];
      with.clear();
      double lo[3], hi[3];
      float box[6];
      face_box(positions, triangles, f, lo, hi);
      FaceBvhF::stored_box(lo, hi, box);
      tree.query_box(box, box + 3, [&](std::uint32_t g) {
        if (g > f && faces_intersect(positions, triangles, f, g)) with.push_back(g);
      });
      count += with.size();
      if (pairs) {
        std::sort(with.begin(), with.end());
        for (std::uint32_t g : with) chunk_pairs[c].emplace_back(f, g);
      }
    }
    found.fetch_add(count);
  });

  for (std::uint32_t c = 0; c < chunk_count && total < limit; ++c) {
    if (!pairs) {
      total += chunk_counts[c];
      continue;
    }
    for (const FacePair& p : chunk_pairs[c]) {
      if (total == limit) break;
      take(p.first, p.second);
    }
  }
  return std::min(total, limit);
}

}  // namespace

std::vector<FacePair> find_self_intersections(const double* positions, std::size_t vertex_count,
                                              const std::uint32_t* triangles,
                                              std::size_t face_count, std::size_t max_pairs,
                                              const CancelFlag* cancel) {
  std::vector<FacePair> result;
  search_pairs(positions, vertex_count, triangles, face_count, max_pairs, cancel, &result);
  return result;
}

std::size_t count_self_intersections(const double* positions, std::size_t vertex_count,
                                     const std::uint32_t* triangles, std::size_t face_count,
                                     std::size_t max_count, const CancelFlag* cancel) {
  return search_pairs(positions, vertex_count, triangles, face_count, max_count, cancel, nullptr);
}

}  // namespace silclip
