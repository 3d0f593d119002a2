// silclip — one view's silhouette as far as the screen shows it: frustum-culled extraction
// (silhouette/frustum_culling.h) and its contours closed off screen with the winding restored
// (stencil/culled_contours.h), so that the stencil it draws equals the whole silhouette's on
// every pixel, at the cost of the edges a close-up can show. No GL: the CPU half of a frame.
//
// The frustum culls with a guard band of kCullMarginPx pixels on each side, so an edge just off
// screen still draws its antialiasing ramp over the border pixels. Where the closure does not
// apply (a silhouette vertex before the near plane, no line of sight decides the winding), the
// frame says why and the caller extracts the whole silhouette.
#pragma once
#include <cstdint>
#include <string>

#include "geom/face_bvh.h"
#include "mesh/raw_mesh.h"
#include "silhouette/flat_forest.h"
#include "silhouette/frustum_culling.h"
#include "silhouette/silhouette_mesh.h"
#include "stencil/culled_contours.h"

namespace silclip {

constexpr double kCullMarginPx = 2.0;

// Built once per model beside its forest: the frustum bounds and the original's face hierarchy
// (for the line of sight's crossing count).
struct CullingData {
  FrustumBounds bounds;
  FaceBvh faces;
  bool empty() const { return bounds.nodes.empty(); }
};
CullingData build_culling_data(const FlatForest& forest, const RawMesh& original, const SilhouetteMesh& mesh,
                               unsigned threads = 0);

struct CulledView {
  std::size_t edges = 0;        // silhouette edges found in the frustum, in the caller's buffer
  CulledContours contours;      // closed, with the winding offset; contours.ok false: use the whole silhouette
  ScreenView screen;            // the view the closure used (append_winding_offset takes it)
  ExtractionStats stats;
  FrustumCullStats cull;
  double extract_ms = 0, close_ms = 0;  // the culled extraction; the closure with its line of sight
};

// The camera as render_frame takes it: eye, target, up, vertical field of view, aspect, the
// near distance the projection uses, and the picture's height in pixels (for the guard band).
struct CullingCamera {
  double eye[3], target[3], up[3];
  double fov_y_deg = 40, aspect = 1, near_distance = 0;
  int height_px = 1;
};

// out: room for every edge of the forest and one more.
CulledView extract_culled_view(const CullingData& data, const FlatForest& forest, const SilhouetteMesh& mesh,
                               const RawMesh& original, const CullingCamera& camera, std::uint64_t* out);

}  // namespace silclip
