// silclip — the traversal of the anchored-cone forest (paper §5) for one eye, written down
// node by node, for teaching: which nodes the extraction visits, in its order, what it decides
// at each, and which edges it tests and finds.
//
// Contract: trace_forest_traversal(f, eye) walks f.stream exactly as
// extract_silhouette_depth_first(f, eye) does (flat_forest.h; the wavefront walk that
// extract_silhouette takes for a large stream tests the same nodes, level by level, and writes
// the same edges in the same order) — the same forward order, the same run-time cone test
// (in_anchored_cone, front then back), the same per-lane face test (face_front on the stream's
// float planes, which is what the SIMD lanes compute, operation for operation) — so
//   visits.size()       == ExtractionStats::tested_nodes   (every node the walk reaches)
//   edges_tested        == ExtractionStats::tested_edges   (own edges of the Tested visits)
//   found               == extract_silhouette's output, edge for edge and in its order.
// Only the bookkeeping differs: the trace records, the extraction does not. It is not the hot
// path (no SIMD, a vector push per visit); the application makes one per eye, not per frame.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "silhouette/flat_forest.h"

namespace silclip {

enum class TraceVerdict : std::uint8_t {
  FrontCulled,  // the eye is inside the node's front cone: every face below faces it; skipped
  BackCulled,   // inside the back cone: every face below faces away; skipped
  Tested,       // neither (or the node has no cones): its own edges tested, its children visited
};

struct TraceVisit {
  std::uint32_t unit = 0;          // the node's stream unit (FlatForest::node_at)
  std::uint32_t depth = 0;         // 0 for a root
  TraceVerdict verdict = TraceVerdict::Tested;
  bool has_cones = true;           // false: scaled axis zero, never culled
  std::uint32_t edges_tested = 0;  // Tested: its own edge count; culled: 0
  // Tested: its silhouette edges are found[found_begin, found_begin + found_count).
  std::uint32_t found_begin = 0, found_count = 0;
  // Culled: what the skip jumps over — nodes and edges of its subtree, itself included.
  std::uint32_t skipped_nodes = 0, skipped_edges = 0;
};

struct ForestTraversalTrace {
  float eye[3] = {0, 0, 0};             // the local float eye (eye_to_local)
  std::vector<TraceVisit> visits;       // in the extraction's order
  std::vector<std::uint64_t> found;     // directed silhouette edges (pack_directed_edge), in order
  std::size_t edges_tested = 0;         // sum of visits' edges_tested
  std::size_t front_culled = 0, back_culled = 0, tested = 0;  // visits by verdict
};

// The traversal of `forest` from the local float eye `eye`.
ForestTraversalTrace trace_forest_traversal(const FlatForest& forest, const float eye[3]);

}  // namespace silclip
