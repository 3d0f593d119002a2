// silclip — the half-edge index of a triangle soup, on flat arrays.
//
// Half-edge h is corner h of the face list: it runs from triangles[h] to the next corner of its
// face. Sorting half-edges by their undirected edge groups them into edges; an edge of exactly
// two half-edges in opposite directions links them as opposites. This is what topology checks,
// hole closing and vertex splitting share; OpenMesh is not used because it would refuse (or
// silently split) exactly the configurations these checks must find.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silclip {

inline std::size_t he_next(std::size_t h) { return h - h % 3 + (h % 3 + 1) % 3; }
inline std::size_t he_prev(std::size_t h) { return h - h % 3 + (h % 3 + 2) % 3; }

struct HalfEdgeIndex {
  std::vector<std::uint32_t> order;        // half-edges sorted by undirected edge: runs are edges
  std::vector<std::uint32_t> run_start;    // start of each edge's run in order, plus an end marker
  std::vector<std::int64_t> opposite;      // per half-edge: its opposite, or -1 (boundary, or an edge
                                           // that is non-manifold or used twice in one direction)
  std::vector<std::uint32_t> multiplicity; // per half-edge: how many half-edges its edge has

  std::size_t edge_count() const { return run_start.empty() ? 0 : run_start.size() - 1; }
};

HalfEdgeIndex index_half_edges(const std::uint32_t* triangles, std::size_t face_count);

// Per corner, the id of its fan: corners of one vertex in faces that are linked around that
// vertex through opposite half-edges share an id. A manifold vertex has one fan.
std::vector<std::uint32_t> corner_fans(const HalfEdgeIndex& index);

}  // namespace silclip
