// silclip — picking a point of a triangle surface: the first face a ray meets, the face's
// nearest corner and edge to a point on it, and the nearest point of the surface to any point
// (the viewer's click on the original or the hull, and its distance to the other surface).
//
// What: the ray is tested against the faces whose boxes it meets in the face hierarchy
// (geom/face_bvh.h, exact double boxes, padded by a few ulps of the coordinates), each by the
// Möller–Trumbore ray–triangle test in double precision, relative to the ray's origin; the
// nearest hit with t > 0 is kept, whichever side of the face it meets (a closed surface seen
// from outside is met on its front first). Barycentrics within 1e-12 outside the triangle
// count as a hit, so a ray through a shared edge or corner is not lost between two faces.
// Nearest points: FaceBvh::closest (geom/point_triangle.h). Cost: O(log n) boxes and a few
// faces per ray on a well-shaped mesh (docs/benchmarks.md: the 1.31M-face sphere).
// The picker keeps its own copy of the mesh's arrays, so it may be built on a background thread
// and outlive the mesh it was made from.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/cancellation.h"
#include "geom/face_bvh.h"

namespace silclip {

struct SurfaceHit {
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t face = kNone;  // kNone: the ray meets nothing
  double t = std::numeric_limits<double>::infinity();  // hit = origin + t · direction
  double u = 0, v = 0;  // point = A + u·(B − A) + v·(C − A)
  double point[3] = {0, 0, 0};
  bool hit() const { return face != kNone; }
};

// The corner and the edge of one face nearest to a point (on it, or anywhere).
struct FaceFeatures {
  std::uint32_t vertex = 0;              // the nearest corner's vertex index
  double vertex_distance = 0;
  std::uint32_t edge[2] = {0, 0};        // the nearest edge's vertices, in the face's order
  double edge_distance = 0;
};

class SurfacePicker {
 public:
  SurfacePicker() = default;
  // Over the triangles (x y z per vertex, 3 indices per face, every index valid, coordinates
  // finite). cancel: polled by the hierarchy's build (throws Cancelled).
  SurfacePicker(std::vector<double> positions, std::vector<std::uint32_t> triangles, unsigned threads = 0,
                const CancelFlag* cancel = nullptr);

  // The first face met by origin + t · direction, t > 0 (direction need not be unit; non-finite
  // input meets nothing).
  SurfaceHit cast(const double origin[3], const double direction[3]) const;
  // The distance from p to the surface; nearest (when not null) its nearest point, face its face.
  // +infinity for a surface without faces.
  double distance(const double p[3], double nearest[3] = nullptr, std::uint32_t* face = nullptr) const;
  // Face f's corner and edge nearest to p.
  FaceFeatures features(std::uint32_t face, const double p[3]) const;

  std::size_t face_count() const { return triangles_.size() / 3; }
  const std::vector<double>& positions() const { return positions_; }
  const std::vector<std::uint32_t>& triangles() const { return triangles_; }

 private:
  std::vector<double> positions_;
  std::vector<std::uint32_t> triangles_;
  FaceBvh bvh_;
  double pad_ = 0;  // the slab test's padding: a few ulps of the largest coordinate
};

// Möller–Trumbore: t and the barycentrics of the ray's meeting with triangle (a, b, c), all
// relative to the origin o; false when the ray is parallel to the plane or misses by more than
// `tolerance` in barycentrics.
bool ray_triangle(const double o[3], const double d[3], const double a[3], const double b[3], const double c[3],
                  double tolerance, double* t, double* u, double* v);

}  // namespace silclip
