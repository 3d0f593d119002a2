// silclip — view-frustum culling in the anchored-cone forest: the silhouette edges that a
// close-up can show, without visiting the parts of the model that lie off screen.
//
// Every forest node gets a bounding sphere of its subtree's edges, and one of its own edges, and
// every edge group one of its four edges (side arrays beside the stream of flat_forest.h, which
// stays as it is); a node whose sphere lies wholly outside one plane of the view frustum is
// skipped with its subtree, as a node whose cone holds the eye is, and a node that crosses the
// frustum's boundary skips its groups that lie outside.
//
// Exactness, restated for a frustum: extract_silhouette_in_frustum() returns exactly the
// directed edges that brute force (brute_force.h) finds and segment_in_frustum() accepts — the
// same float facing predicate (face_front(), silhouette_mesh.h) and the same double-precision
// segment test on the same doubles, bit for bit. A sphere is culled only when the segment test
// would reject every edge in it (both endpoints strictly outside one plane), so culling loses
// nothing; the argument with its rounding bounds: docs/correctness.md, "Frustum culling is exact".
//
// The local frame is the forest's (silhouette_mesh.h): model coordinates minus the mesh's
// bounding-sphere centre, in double; an endpoint is positions[v] − centre, rounded once.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/raw_mesh.h"
#include "silhouette/flat_forest.h"
#include "silhouette/silhouette_mesh.h"

namespace silclip {

// Five half-spaces { x : n·x + d >= 0 } in the local frame, n a unit inward normal:
// plane[0..3] the left, right, bottom and top sides, plane[4] the near plane through the eye
// (n = the view direction). The frustum has no far plane. A point on a plane is inside.
struct ViewFrustum {
  double plane[5][4];
};

// The frustum of a perspective camera at `eye` looking at `target` (both in model coordinates,
// like `up`), vertical field of view fov_y_deg in (0, 180), aspect = width / height > 0; centre:
// the local frame's origin (SilhouetteMesh::centre). The near plane passes through the eye, so
// the frustum holds everything in front of the eye that a camera with any near distance could
// show. Throws InputError for an eye at the target, an up along the view direction, or a
// field of view or aspect out of range (or not finite).
ViewFrustum make_view_frustum(const double centre[3], const double eye[3], const double target[3], const double up[3],
                              double fov_y_deg, double aspect);

// Per node, in the stream's depth-first order (node ordinal i, the i-th record of the stream),
// one 96-byte record holding everything the traversal needs of the node, so that it reads the
// stream only for the edge groups it classifies: `sphere` the centre relative to the local
// frame (x, y, z) and the radius, floats, such that every endpoint of every edge of node i's
// subtree lies in it (the distance padded outward for the float rounding of centre and radius);
// `own_sphere` the same for node i's own edges alone (a parent's own edges may lie in a corner
// of its subtree's sphere); `subtree_nodes` the number of nodes in node i's subtree, itself
// included (a skipped subtree advances the ordinal by it as `skip` advances the unit offset);
// `unit` its record's unit offset in the stream; a copy of the record's cones, first edge lane
// and edge count. A sphere that holds no endpoint has radius −1 and is always culled.
struct alignas(32) FrustumNodeBounds {
  float sphere[4];
  float own_sphere[4];
  float front_apex[3], back_apex[3], scaled_axis[3];
  std::uint32_t subtree_nodes = 1;
  std::uint32_t unit = 0;
  std::uint32_t first_edge = 0, edge_count = 0;
  std::uint32_t unused[3] = {0, 0, 0};
};
static_assert(sizeof(FrustumNodeBounds) == 96, "one node's bounds: 96 bytes");

// A spatial chunk of a forest built with ForestBuildOptions::spatial_chunks: the ordinals
// first_node … first_node + nodes − 1 (its roots' subtrees, consecutive in the stream) and the
// sphere of their edges' endpoints (as a node's, radius −1 when empty). A chunk whose sphere lies
// outside one plane is skipped with all its nodes by one test. 32 bytes.
struct FrustumChunkBounds {
  float sphere[4];
  std::uint32_t first_node = 0, nodes = 0;
  std::uint32_t unused[2] = {0, 0};
};
static_assert(sizeof(FrustumChunkBounds) == 32, "one chunk's bounds: 32 bytes");

// nodes: per ordinal, as above; group_spheres: 4 floats per edge group of the stream (group g
// holds lanes 4g … 4g + 3), the sphere of its edges' endpoints, so a node that crosses the
// frustum's boundary tests its groups one by one. extent: the largest |centre| + radius over
// every sphere, which scales the run-time test's rounding slack. 96 bytes a node and 4 a lane:
// 0.56 MB beside the bunny's 4.2 MB forest. chunks: empty, or the forest's spatial chunks in
// stream order, covering every ordinal once.
struct FrustumBounds {
  std::vector<FrustumNodeBounds> nodes;
  std::vector<float> group_spheres;
  std::vector<FrustumChunkBounds> chunks;
  double extent = 0;
  std::size_t bytes() const {
    return nodes.size() * sizeof(FrustumNodeBounds) + group_spheres.size() * sizeof(float) +
           chunks.size() * sizeof(FrustumChunkBounds);
  }
};

// The bounds of `forest`, built from `mesh` (the RawMesh the forest's SilhouetteMesh was made
// from: its vertex indices are the stream's) and centre (SilhouetteMesh::centre). Linear in the
// edges times the forest's depth; threads as parallel_for (0: all cores). chunk_roots: the
// SilhouetteForest's chunk_roots the forest was flattened from (its roots are the stream's, in
// order), which adds one chunk record per spatial chunk; empty: none (the traversal starts at the
// roots). Throws std::invalid_argument when chunk_roots does not fit the forest's roots.
FrustumBounds build_frustum_bounds(const FlatForest& forest, const RawMesh& mesh, const double centre[3],
                                   unsigned threads = 0, const std::vector<std::uint32_t>& chunk_roots = {});

// The local-frame endpoint of vertex v: positions[v] − centre, each coordinate rounded once.
// The one conversion both the culled traversal and any reference filter use.
inline void local_point(const RawMesh& mesh, const double centre[3], std::uint32_t v, double out[3]) {
  for (int k = 0; k < 3; ++k) out[k] = mesh.positions[3 * std::size_t{v} + k] - centre[k];
}

// True when the closed segment [a, b] (local frame) meets the frustum. Rejects when both
// endpoints are strictly outside one plane (n·p + d < 0, evaluated as ((n0·p0 + n1·p1) + n2·p2)
// + d in double), then clips the segment's parameter interval [0, 1] plane by plane and accepts
// when it is not empty. Deterministic: the same doubles give the same answer on every call.
bool segment_in_frustum(const ViewFrustum& f, const double a[3], const double b[3]);

// Counters of one culled traversal beside ExtractionStats.
struct FrustumCullStats {
  std::size_t culled_subtrees = 0;   // nodes whose sphere was outside a plane (each with its subtree)
  std::size_t culled_nodes = 0;      // nodes inside those subtrees, the roots included
  std::size_t segment_tests = 0;     // silhouette edges given to the segment test
  std::size_t culled_chunks = 0;     // chunk records outside a plane (their nodes are in culled_nodes)
};

// The directed silhouette edges for a local float eye (eye_to_local) that meet the frustum,
// packed as in silhouette_mesh.h, written to out (room for every edge and one more, as for
// extract_silhouette); returns how many, in the forest's order. The set is exactly brute
// force's edges for that eye whose segment (source, target, by local_point) segment_in_frustum
// accepts. mesh, centre: as given to build_frustum_bounds. The traversal: chunk by chunk where
// the bounds have chunk records, a chunk's sphere outside a plane skipping its nodes unread; then
// within a chunk (or over the whole forest) by node ordinal, a
// node's subtree sphere outside a plane skips the subtree unread; then its cones as
// extract_silhouette; then its own edges' sphere, and where that crosses the boundary each edge
// group's, and the segment test on the silhouette edges of groups whose sphere crosses a
// plane (only on the planes it crosses, which gives the full test's answer). ExtractionStats:
// silhouette_edges (those returned), tested_edges (those classified), tested_nodes (those whose
// sphere was tested); stats and cull optional. eye should be the frustum's eye rounded by
// eye_to_local, but need not be: the result is defined for any. Throws std::invalid_argument
// when the bounds are not the forest's.
std::size_t extract_silhouette_in_frustum(const FlatForest& forest, const FrustumBounds& bounds,
                                          const ViewFrustum& frustum, const RawMesh& mesh, const double centre[3],
                                          const float eye[3], std::uint64_t* out, ExtractionStats* stats = nullptr,
                                          FrustumCullStats* cull = nullptr);

}  // namespace silclip
