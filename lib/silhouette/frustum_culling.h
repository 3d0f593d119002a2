// silclip — view-frustum culling in the anchored-cone forest: the silhouette edges that a
// close-up can show, without visiting the parts of the model that lie off screen.
//
// Every forest node gets a bounding sphere of its subtree's edges (side arrays beside the
// stream of flat_forest.h, which stays as it is); a node whose sphere lies wholly outside one
// plane of the view frustum is skipped with its subtree, as a node whose cone holds the eye is.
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

// Per node, in the stream's depth-first order (node ordinal i, the i-th record of the stream):
// spheres[4i..4i+3] the centre relative to the local frame (x, y, z) and the radius, floats,
// such that every endpoint of every edge of node i's subtree lies in the sphere (the distance
// padded outward for the float rounding of centre and radius); subtree_nodes[i] the number of
// nodes in node i's subtree, itself included (a skipped subtree advances the ordinal by it as
// `skip` advances the unit offset). extent: the largest |centre| + radius over the nodes, which
// scales the run-time test's rounding slack. A node whose subtree holds no edge gets radius −1
// and is always culled.
struct FrustumBounds {
  std::vector<float> spheres;
  std::vector<std::uint32_t> subtree_nodes;
  double extent = 0;
};

// The bounds of `forest`, built from `mesh` (the RawMesh the forest's SilhouetteMesh was made
// from: its vertex indices are the stream's) and centre (SilhouetteMesh::centre). Linear in the
// edges times the forest's depth; threads as parallel_for (0: all cores).
FrustumBounds build_frustum_bounds(const FlatForest& forest, const RawMesh& mesh, const double centre[3],
                                   unsigned threads = 0);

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
  std::size_t segment_tests = 0;     // silhouette edges given to segment_in_frustum
};

// The directed silhouette edges for a local float eye (eye_to_local) that meet the frustum,
// packed as in silhouette_mesh.h, written to out (room for every edge); returns how many. The
// order is the forest's, as extract_silhouette's. mesh, centre: as given to
// build_frustum_bounds. ExtractionStats: silhouette_edges (those returned), tested_edges and
// tested_nodes (those whose planes or cones were evaluated); stats and cull optional. eye should
// be the frustum's eye rounded by eye_to_local, but need not be: the result is defined for any.
std::size_t extract_silhouette_in_frustum(const FlatForest& forest, const FrustumBounds& bounds,
                                          const ViewFrustum& frustum, const RawMesh& mesh, const double centre[3],
                                          const float eye[3], std::uint64_t* out, ExtractionStats* stats = nullptr,
                                          FrustumCullStats* cull = nullptr);

}  // namespace silclip
