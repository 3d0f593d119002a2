// silclip — exact segment–triangle and triangle–triangle intersection tests.
//
// Everything is decided by the exact signs of robust_predicates.h: orient3d for plane sides and
// line–edge sides, orient2d on a coordinate projection chosen (exactly) to be one-to-one on the
// common plane for the coplanar cases. No epsilon anywhere, so the answers are those of the
// real-number geometry of the given doubles, at any scale or offset. No allocation of their own
// (the predicates' rare exact fallback may allocate).
//
// All sets are closed: touching at a single point counts as intersecting. A triangle whose
// corners are collinear (or coincide) is the segment or point it spans, and is handled as such.
// Inputs must be finite.
//
// The case analysis (proofs in triangle_triangle.cpp) rests on one fact: two closed triangles
// meet iff an edge of one meets the other (take an extreme point of the convex intersection: it
// cannot lie in both relative interiors).
#pragma once
#include <cstdint>

namespace silclip {

// Closed segment [a, b] against closed triangle t0 t1 t2. a == b (a point) is allowed.
bool segment_triangle_intersect(const double a[3], const double b[3], const double t0[3],
                                const double t1[3], const double t2[3]);

// Closed triangle p0 p1 p2 against closed triangle q0 q1 q2: true when they share a point.
bool triangles_intersect(const double p0[3], const double p1[3], const double p2[3],
                         const double q0[3], const double q1[3], const double q2[3]);

// Two faces of one mesh, with their corner positions and vertex indices. Shared corners are
// recognised by index; let S be the convex hull of the shared corners' positions (a point for
// one shared vertex, the edge for two). What counts:
//  - no shared index: triangles_intersect (corners that merely coincide in position, under
//    different indices, do count as touching — that is a genuine contact);
//  - one or two shared indices: true iff the triangles have a common point outside S. So faces
//    that only meet at their shared vertex or along their shared edge are not reported; a face
//    that pierces or grazes its neighbour anywhere else, two faces on one edge that fold onto
//    each other (coplanar, on the same side of the edge), or two faces at a vertex whose
//    corners (as in a collapsed fan) overlap, are. Exact also when a face is degenerate
//    (collinear corners: it is then the segment it spans);
//  - three shared indices (the same face twice, in either orientation): always true; a
//    duplicated or back-to-back face is a defect a self-intersection check must show.
// A face with a repeated index (u, u, v) takes part as the segment [u, v] it is. One index must
// mean one position: the shared corners' positions are read from the first face.
bool mesh_triangles_intersect(const double p0[3], const double p1[3], const double p2[3],
                              const std::uint32_t p_vertices[3], const double q0[3],
                              const double q1[3], const double q2[3],
                              const std::uint32_t q_vertices[3]);

// The same for faces f and g (3 vertex indices each) of a mesh with positions x y z per vertex.
bool mesh_triangles_intersect(const double* positions, const std::uint32_t f[3],
                              const std::uint32_t g[3]);

}  // namespace silclip
