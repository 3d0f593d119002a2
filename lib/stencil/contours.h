// silclip — contours: the directed silhouette edges joined into closed loops (paper §6).
//
// Sander et al. §6: "the silhouette edges are joined into closed contours by hashing on the
// source vertex". Input: directed edges packed as (source | target << 32) (silhouette_mesh.h),
// each with its front-facing face on the left. On a closed mesh every vertex has as many
// outgoing as incoming silhouette edges, so the edges split into closed loops.
//
// Where contours touch (a vertex with k > 1 outgoing edges), the walk takes, among the unused
// outgoing edges of the vertex it stands on, the one with the smallest target id; and whenever
// the walk comes back to a vertex already on its current path, the cycle from that vertex is
// cut off as a loop of its own. Hence every loop is vertex-simple (no vertex twice), every edge
// is used exactly once, and the result depends only on the set of edges, not on their order:
// walks start from the smallest unused (source, target) pair.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silclip {

// Closed loops of vertex ids, concatenated. Loop k is vertices[loop_start[k] .. loop_start[k+1]);
// its edges go from each vertex to the next, and from the last back to the first.
struct Contours {
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint32_t> loop_start{0};  // loops()+1 entries, starts with 0

  std::size_t loops() const { return loop_start.empty() ? 0 : loop_start.size() - 1; }
  std::size_t edge_count() const { return vertices.size(); }
  std::size_t loop_size(std::size_t k) const { return loop_start[k + 1] - loop_start[k]; }
};

// Joins `count` directed edges into closed loops (rule above). Duplicated edges are kept as
// separate edges; a self-loop (source == target) becomes a loop of one vertex. Throws
// std::invalid_argument when the edges cannot all be closed into loops (some vertex has more
// outgoing than incoming edges, or the reverse). O(count log count), never more than `count`
// walk steps.
Contours build_contours(const std::uint64_t* directed_edges, std::size_t count);

}  // namespace silclip
