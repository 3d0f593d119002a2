// silclip — the forest's traversal for one eye, recorded (see forest_traversal_trace.h). The
// loop is silhouette_extraction.cpp's, statement for statement, with a record at each step.
#include "silhouette/forest_traversal_trace.h"

#include <new>

#include "silhouette/anchored_cones.h"

namespace silclip {

ForestTraversalTrace trace_forest_traversal(const FlatForest& forest, const float eye[3]) {
  ForestTraversalTrace t;
  for (int k = 0; k < 3; ++k) t.eye[k] = eye[k];
  const std::uint32_t* ev = forest.edge_vertices.data();
  const std::size_t size = forest.stream.size();
  // The skip offsets of the visit's open ancestors: their number is its depth.
  std::vector<std::uint32_t> open;
  std::size_t u = 0;
  while (u < size) {
    const StreamNode& n = forest.node_at(u);
    while (!open.empty() && open.back() <= u) open.pop_back();
    TraceVisit visit;
    visit.unit = static_cast<std::uint32_t>(u);
    visit.depth = static_cast<std::uint32_t>(open.size());
    visit.has_cones = n.scaled_axis[0] != 0.0f || n.scaled_axis[1] != 0.0f || n.scaled_axis[2] != 0.0f;
    // The extraction's test: both cones evaluated, either one culls the subtree.
    const bool in_front = in_anchored_cone(n.front_apex, n.scaled_axis, eye, 1.0f);
    const bool in_back = in_anchored_cone(n.back_apex, n.scaled_axis, eye, -1.0f);
    if (in_front | in_back) {
      visit.verdict = in_front ? TraceVerdict::FrontCulled : TraceVerdict::BackCulled;
      in_front ? ++t.front_culled : ++t.back_culled;
      for (std::size_t c = u; c < n.skip; c = forest.next_record(c)) {
        ++visit.skipped_nodes;
        visit.skipped_edges += forest.node_at(c).edge_count;
      }
      t.visits.push_back(visit);
      u = n.skip;
      continue;
    }
    visit.verdict = TraceVerdict::Tested;
    ++t.tested;
    visit.edges_tested = n.edge_count;
    visit.found_begin = static_cast<std::uint32_t>(t.found.size());
    t.edges_tested += n.edge_count;
    const std::uint32_t groups = edge_groups(n.edge_count);
    const std::uint32_t* v = ev + 2 * static_cast<std::size_t>(n.first_edge);
    for (std::uint32_t j = 0; j < groups; ++j, v += 2 * kGroupLanes) {
      const StreamEdgeGroup& g = *std::launder(reinterpret_cast<const StreamEdgeGroup*>(&forest.stream[u + 3 + 8 * std::size_t{j}]));
      // Every lane, padding included, as the extraction's emit does: a padding lane's planes are
      // (0, 0, 0, 0), never front-facing on either side, so it is never kept.
      for (std::uint32_t q = 0; q < kGroupLanes; ++q) {
        const float l[4] = {g.left[0][q], g.left[1][q], g.left[2][q], g.left[3][q]};
        const float r[4] = {g.right[0][q], g.right[1][q], g.right[2][q], g.right[3][q]};
        const bool left = face_front(l, eye), right = face_front(r, eye);
        if (left == right) continue;
        t.found.push_back(left ? pack_directed_edge(v[2 * q], v[2 * q + 1]) : pack_directed_edge(v[2 * q + 1], v[2 * q]));
      }
    }
    visit.found_count = static_cast<std::uint32_t>(t.found.size()) - visit.found_begin;
    t.visits.push_back(visit);
    open.push_back(n.skip);
    u += 3 + 8 * static_cast<std::size_t>(groups);
  }
  return t;
}

}  // namespace silclip
