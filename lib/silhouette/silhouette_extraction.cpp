// silclip — per-view extraction by the flattened forest (paper §5; see flat_forest.h).
//
// Two walks give the same edges in the same order; extract_silhouette takes the wavefront for a
// stream larger than the cache holds (flat_forest.h). The wavefront (the forest's `wavefront`
// array): the cones of one level of nodes are tested in a row, the survivors' children make the
// next level and their stream records a list; the list is sorted into stream order and the
// records' edge groups are classified with their loads prefetched ahead. The stream walk (when
// a forest has no wavefront array): depth first along the stream, a culled node's skip taken.
// Why the wavefront: every node test of the depth-first walk waits for the load its
// predecessor's verdict chose, which costs a cache miss per culled node once the stream is
// larger than the cache; the wavefront knows a level's nodes before it loads any of them.
#include <algorithm>
#include <new>
#include <vector>

#include "silhouette/anchored_cones.h"
#include "silhouette/edge_group.h"
#include "silhouette/flat_forest.h"

namespace silclip {

using edge_group::classify_group;
using edge_group::emit_group;
using edge_group::GroupFacing;

namespace {

// How far ahead the wavefront prefetches: the node records of a level, the stream records of
// the sorted list, and (once a record has arrived) its edge groups and vertex pairs. Measured
// at a million faces (docs/benchmarks.md, "Extraction at a million faces").
constexpr std::size_t kNodesAhead = 16;
constexpr std::size_t kRecordsAhead = 16;
constexpr std::size_t kGroupsAhead = 8;
constexpr std::uint32_t kMaxPrefetchGroups = 8;

inline const StreamNode& record(const StreamUnit* s, std::size_t unit) {
  return *std::launder(reinterpret_cast<const StreamNode*>(s + unit));
}
inline const StreamEdgeGroup& group(const StreamUnit* s, std::size_t unit) {
  return *std::launder(reinterpret_cast<const StreamEdgeGroup*>(s + unit));
}

// Classifies and writes a record's edge groups (the record at `unit`); returns its edge count.
inline std::uint32_t test_record_edges(const StreamUnit* s, const std::uint32_t* ev, std::size_t unit,
                                       const float eye[3], std::uint64_t* out, std::size_t& count) {
  const StreamNode& n = record(s, unit);
  const std::uint32_t groups = edge_groups(n.edge_count);
  const std::uint32_t* v = ev + 2 * static_cast<std::size_t>(n.first_edge);
  for (std::uint32_t j = 0; j < groups; ++j, v += 2 * kGroupLanes) {
    const GroupFacing f = classify_group(group(s, unit + 3 + 8 * std::size_t{j}), eye);
    emit_group(v, f.left, f.left ^ f.right, out, count);
  }
  return n.edge_count;
}

}  // namespace

std::size_t extract_silhouette_depth_first(const FlatForest& forest, const float eye[3], std::uint64_t* out,
                                           ExtractionStats* stats) {
  const StreamUnit* s = forest.stream.data();
  const std::uint32_t* ev = forest.edge_vertices.data();
  const std::size_t size = forest.stream.size();
  std::size_t count = 0, tested_nodes = 0, tested_edges = 0;
  std::size_t u = 0;
  while (u < size) {
    const StreamNode& n = record(s, u);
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
    tested_edges += test_record_edges(s, ev, u, eye, out, count);
    u += 3 + 8 * static_cast<std::size_t>(edge_groups(n.edge_count));
  }
  if (stats) {
    stats->silhouette_edges = count;
    stats->tested_nodes = tested_nodes;
    stats->tested_edges = tested_edges;
  }
  return count;
}

namespace {

// The wavefront's work lists, kept per thread between views (no allocation once grown).
struct WavefrontScratch {
  std::vector<std::uint32_t> level, next, units, sorted;
  std::vector<std::uint32_t> histogram;
};

// Sorts a[0 … n) ascending (LSD radix by 11-bit digits, only as many passes as the largest key
// needs; tmp: room for n) and returns where the sorted keys are: a or tmp.
std::uint32_t* sort_units(std::uint32_t* a, std::uint32_t* tmp, std::size_t n, std::vector<std::uint32_t>& histogram) {
  if (n < 64) {
    std::sort(a, a + n);
    return a;
  }
  std::uint32_t largest = 0;
  for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, a[i]);
  constexpr unsigned kBits = 11, kBuckets = 1u << kBits;
  histogram.resize(kBuckets);
  std::uint32_t* h = histogram.data();
  unsigned shift = 0;
  do {
    std::fill(h, h + kBuckets, 0u);
    for (std::size_t i = 0; i < n; ++i) ++h[(a[i] >> shift) & (kBuckets - 1)];
    std::uint32_t sum = 0;
    for (unsigned b = 0; b < kBuckets; ++b) {
      const std::uint32_t c = h[b];
      h[b] = sum;
      sum += c;
    }
    for (std::size_t i = 0; i < n; ++i) tmp[h[(a[i] >> shift) & (kBuckets - 1)]++] = a[i];
    std::swap(a, tmp);
    shift += kBits;
  } while (shift < 32 && (largest >> shift) != 0);
  return a;
}

std::size_t extract_wavefront(const FlatForest& forest, const float eye[3], std::uint64_t* out,
                              ExtractionStats* stats) {
  thread_local WavefrontScratch scratch;
  const std::size_t nn = forest.wavefront.size();
  if (scratch.level.size() < nn) {
    scratch.level.resize(nn);
    scratch.next.resize(nn);
    scratch.units.resize(nn);
    scratch.sorted.resize(nn);
  }
  const WavefrontNode* w = forest.wavefront.data();
  std::uint32_t* level = scratch.level.data();
  std::uint32_t* next = scratch.next.data();
  std::uint32_t* units = scratch.units.data();
  std::size_t in_level = forest.roots, listed = 0, tested_nodes = 0;
  for (std::size_t k = 0; k < in_level; ++k) level[k] = static_cast<std::uint32_t>(k);

  // The cones, a level at a time: which nodes' edges are tested.
  while (in_level) {
    std::size_t in_next = 0;
    for (std::size_t k = 0; k < in_level; ++k) {
      if (k + kNodesAhead < in_level) {
        const char* p = reinterpret_cast<const char*>(w + level[k + kNodesAhead]);
        __builtin_prefetch(p);
        __builtin_prefetch(p + sizeof(WavefrontNode) - 1);
      }
      const WavefrontNode& n = w[level[k]];
      const bool in_front = in_anchored_cone(n.front_apex, n.scaled_axis, eye, 1.0f);
      const bool in_back = in_anchored_cone(n.back_apex, n.scaled_axis, eye, -1.0f);
      if (in_front | in_back) continue;
      units[listed++] = n.unit;
      for (std::uint32_t c = 0; c < n.child_count; ++c) next[in_next++] = n.first_child + c;
    }
    tested_nodes += in_level;
    std::swap(level, next);
    in_level = in_next;
  }

  // The listed records in stream order (so the edges come out as the stream walk writes them),
  // then their edge groups, each record's lines asked for ahead of its turn.
  const std::uint32_t* sorted = sort_units(units, scratch.sorted.data(), listed, scratch.histogram);
  const StreamUnit* s = forest.stream.data();
  const std::uint32_t* ev = forest.edge_vertices.data();
  std::size_t count = 0, tested_edges = 0;
  for (std::size_t k = 0; k < listed; ++k) {
    if (k + kRecordsAhead < listed) {
      const char* p = reinterpret_cast<const char*>(s + sorted[k + kRecordsAhead]);
      __builtin_prefetch(p);
      __builtin_prefetch(p + 64);
    }
    if (k + kGroupsAhead < listed) {
      // Its record has arrived (asked for kRecordsAhead − kGroupsAhead turns ago): the rest of
      // its groups, and its vertex pairs.
      const std::size_t u = sorted[k + kGroupsAhead];
      const StreamNode& n = record(s, u);
      const std::uint32_t groups = std::min(edge_groups(n.edge_count), kMaxPrefetchGroups);
      const char* p = reinterpret_cast<const char*>(s + u);
      const char* end = reinterpret_cast<const char*>(s + u + 3 + 8 * std::size_t{groups});
      for (const char* q = p + 128; q < end; q += 64) __builtin_prefetch(q);
      const char* v = reinterpret_cast<const char*>(ev + 2 * static_cast<std::size_t>(n.first_edge));
      for (std::uint32_t g = 0; g < groups; g += 2) __builtin_prefetch(v + 32 * g);
    }
    tested_edges += test_record_edges(s, ev, sorted[k], eye, out, count);
  }
  if (stats) {
    stats->silhouette_edges = count;
    stats->tested_nodes = tested_nodes;
    stats->tested_edges = tested_edges;
  }
  return count;
}

}  // namespace

std::size_t extract_silhouette(const FlatForest& forest, const float eye[3], std::uint64_t* out,
                               ExtractionStats* stats) {
  if (forest.stream.size() * sizeof(StreamUnit) >= kWavefrontStreamBytes)
    return extract_silhouette_wavefront(forest, eye, out, stats);
  return extract_silhouette_depth_first(forest, eye, out, stats);
}

std::size_t extract_silhouette_wavefront(const FlatForest& forest, const float eye[3], std::uint64_t* out,
                                         ExtractionStats* stats) {
  if (forest.wavefront.size() != forest.nodes || forest.nodes == 0 || forest.roots == 0 || forest.roots > forest.nodes)
    return extract_silhouette_depth_first(forest, eye, out, stats);
  return extract_wavefront(forest, eye, out, stats);
}

}  // namespace silclip
