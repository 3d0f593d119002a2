// silclip — contours from a culled silhouette: the edges found inside the view frustum closed
// into loops off screen, and the winding they left out restored, so that the stencil on screen
// is the full silhouette's (paper §6 with frustum culling, silhouette/frustum_culling.h).
//
// Culled extraction keeps the silhouette edges that meet the view frustum F. The full contours
// are closed loops; without the culled edges they fall apart into chains whose ends are
// endpoints of culled edges, hence outside F. The stencil (stencil/fans.h) needs closed loops:
//  1. Each chain end y is joined to a chain start x by a closing path that stays outside F: from
//     y outward in the picture, at y's depth, to a guard square |q|∞ = G ≥ 2 (q the point's
//     position on the picture, ±1 at the screen's edges), along that square counter-clockwise
//     to x's direction, the depth going linearly from y's to x's, and inward to x. Ends are
//     paired in the order of their directions about the screen's centre; any pairing would do.
//  2. The closed loops' winding then differs from the full silhouette's by the winding of the
//     1-cycle (culled chains − closing paths), which lies outside F: its winding number is the
//     same at every pixel (two lines of sight through the screen bound a planar sector inside
//     F that the cycle does not meet). That constant k is measured at one line of sight:
//     k = (front-facing faces of the original the line crosses, geom/ray_crossings.h — the full
//     silhouette's winding there) − (the closed loops' winding about it, counted exactly on the
//     picture). A line of sight within 1e-9 of a projected edge, or degenerate for the crossing
//     count, is replaced by the next of a fixed list.
//  3. The stencil adds k everywhere (append_winding_offset: |k| screen-covering triangles, facing
//     the eye for k > 0 and away for k < 0), so culled and full extraction draw the same stencil
//     at every pixel whose centre is not on a silhouette edge.
// Every point of the loops must lie beyond the near plane (the fans are drawn in 3D and the
// argument needs no triangle clipped): a silhouette vertex before it, or a chain end on screen
// (which culling cannot produce), gives ok = false and the caller extracts the whole silhouette.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "stencil/contours.h"
#include "stencil/fans.h"

namespace silclip {

// The view as the closure sees it: a point p in front projects to
//   q = ((p−e)·right / (z·tan_half_x), (p−e)·up / (z·tan_half_y)),  z = (p−e)·forward,
// the screen being |q|∞ ≤ 1 (of the frustum that culled, which may hold a guard band).
struct ScreenView {
  double eye[3] = {0, 0, 0};
  double forward[3] = {0, 0, -1}, right[3] = {1, 0, 0}, up[3] = {0, 1, 0};  // orthonormal
  double tan_half_x = 1, tan_half_y = 1;
  double near_distance = 0;  // the drawing's near plane, depth along forward
};
// From a camera as glm::lookAt and glm::perspective take it (up made orthogonal to the view);
// margin_px widens the screen by that many pixels on each side (height_px the picture's height).
ScreenView make_screen_view(const double eye[3], const double target[3], const double up[3], double fov_y_deg,
                            double aspect, double near_distance, double margin_px = 0, int height_px = 0);

// The full silhouette's winding about the line of sight from `eye` along `dir`; false when it
// cannot be told (a degenerate line): the next line of sight is tried.
using ReferenceWinding = std::function<bool(const double eye[3], const double dir[3], int* winding)>;

struct CulledContours {
  Contours loops;                  // closed loops over local vertex ids
  std::vector<double> positions;   // 3 per local id, absolute: the silhouette's vertices, then the closing paths'
  std::size_t silhouette_vertices = 0;  // local ids below this are mesh vertices (mesh_vertex[id])
  std::vector<std::uint32_t> mesh_vertex;
  std::size_t open_ends = 0;       // chain ends closed by a path (0: every contour came whole)
  int winding_offset = 0;          // k, to add to the fans' stencil everywhere
  bool ok = false;
  std::string why;                 // when !ok: why the whole silhouette must be extracted
};

// edges: the culled extraction's directed edges (silhouette_mesh.h packing) over the mesh whose
// absolute vertex positions are `positions`.
CulledContours close_culled_contours(const std::uint64_t* edges, std::size_t count, const double* positions,
                                     const ScreenView& view, const ReferenceWinding& reference);

// Appends |k| triangles covering the whole screen at depth `depth` (beyond the near plane),
// counter-clockwise on the picture for k > 0: the stencil pass then adds k at every pixel.
// Positions relative to `origin`, as build_fans writes them; they are appended as one more loop.
void append_winding_offset(Fans& fans, const ScreenView& view, int k, double depth, const double origin[3]);

// The winding number about the picture point q of the closed loops (positions as in
// CulledContours, every point in front of the eye); false when q lies within `tolerance` of a
// projected edge. Exact crossing rule (half-open in y), no angles summed.
bool projected_winding(const Contours& loops, const double* positions, const ScreenView& view, const double q[2],
                       double tolerance, int* winding);

}  // namespace silclip
