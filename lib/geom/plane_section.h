// silclip — the section of a triangle mesh by a plane: the segments where its faces cross it.
//
// The plane is given by three points a, b, c on it (exact: the side of every vertex is the sign
// of orient3d(a, b, c, vertex), geom/robust_predicates.h). A vertex exactly on the plane is
// counted on the positive side (a symbolic rule: the plane is pushed by an infinitesimal towards
// the negative side), so every face whose corners are not all on one side crosses the plane
// exactly once and every edge is cut at most once: a vertex on the plane neither doubles nor
// drops a segment. An edge's crossing point is computed from the edge alone (endpoints in index
// order), so the two faces of an edge end their segments at the same point and the section of a
// closed mesh is closed loops. A crossing at a vertex on the plane is that vertex, exactly; a
// segment of zero length (a face touching the plane only at one vertex) is dropped.
//
// GL-free: the application's slice panel draws the result over the viewport and in 2D.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silclip {

struct SectionPlane {
  double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};  // three points on the plane
  // The unit normal (b − a) × (c − a), normalised; the positive side is where it points.
  void normal(double n[3]) const;
};

// The plane x[axis] = value (axis 0, 1, 2), its normal along +axis; the three points are exact.
SectionPlane axis_plane(int axis, double value);
// The plane through `point` with normal `normal` (not zero): its three points are the point and
// the point moved along two directions in the plane (rounded: the plane is the one they span).
SectionPlane point_normal_plane(const double point[3], const double normal[3]);

struct PlaneSection {
  std::vector<double> segments;      // 6 a segment: the two endpoints
  std::vector<std::uint32_t> faces;  // the face each segment lies on
  std::size_t size() const { return faces.size(); }
};

// The section of the mesh (positions x y z per vertex, 3 indices per face) by `plane`. Each
// segment is oriented by its face's winding and the plane's normal alone (a face whose lone
// corner is on the positive side has its segment reversed), so for a closed, consistently
// oriented mesh every loop runs the same way round the solid's section, for every plane.
PlaneSection section_by_plane(const double* positions, std::size_t vertex_count, const std::uint32_t* triangles,
                              std::size_t face_count, const SectionPlane& plane);

// In-plane coordinates: u = (p − origin)·e1, v = (p − origin)·e2 with e1, e2 an orthonormal basis
// of the plane (e1 along the plane's first edge b − a, e2 = n × e1).
void plane_basis(const SectionPlane& plane, double e1[3], double e2[3]);

}  // namespace silclip
