// silclip — the pairs of faces of a triangle mesh that intersect each other.
//
// The progressive hull refuses a collapse whose neighbourhood becomes self-intersecting
// (Sander et al. 2000, §3), and `silclip info` reports it for whole meshes; both ask this.
//
// Broad phase: the face hierarchy (geom/face_bvh.h: exact boxes, median splits, so its depth
// is about log2(n) whatever the face sizes; one huge face among many tiny ones costs one wide
// query, not a flood of grid cells). Each face asks it for faces of larger index whose closed
// boxes touch its own. Narrow phase: mesh_triangles_intersect (geom/triangle_triangle.h),
// exact, and aware of shared vertices and edges. Large meshes are split into chunks of 1,024
// consecutive faces that the workers of geom/parallel_for take in increasing order, so the
// result does not depend on scheduling.
#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/cancellation.h"

namespace silclip {

using FacePair = std::pair<std::uint32_t, std::uint32_t>;

// positions: x y z per vertex, vertex_count vertices; triangles: 3 vertex indices per face,
// face_count faces. Returns the pairs (i, j), i < j, of faces that intersect in the sense of
// mesh_triangles_intersect — faces meeting only at their shared vertex or along their shared
// edge are not reported; coincident positions under different indices count as contact —
// sorted lexicographically. With more than max_pairs such pairs, returns the first max_pairs of
// that order (the search stops early, and the answer is still deterministic).
// Throws InputError when an index is not below vertex_count or a coordinate is not finite;
// Cancelled when `cancel` is set (polled between chunks of faces). Null: never cancelled.
std::vector<FacePair> find_self_intersections(const double* positions, std::size_t vertex_count,
                                              const std::uint32_t* triangles,
                                              std::size_t face_count,
                                              std::size_t max_pairs = SIZE_MAX,
                                              const CancelFlag* cancel = nullptr);

// The most pairs a command's report counts (info, hull): enough to say that a mesh intersects
// itself badly, bounded in time for a file of overlapping faces.
constexpr std::size_t kReportedSelfIntersections = 100000;

// The number of intersecting pairs, min(all of them, max_count): the search stops once it has
// counted max_count (a file of thousands of overlapping faces has millions of pairs), and no
// pair is stored, so memory does not grow with the count. Throws as find_self_intersections.
std::size_t count_self_intersections(const double* positions, std::size_t vertex_count,
                                     const std::uint32_t* triangles, std::size_t face_count,
                                     std::size_t max_count = SIZE_MAX, const CancelFlag* cancel = nullptr);

}  // namespace silclip
