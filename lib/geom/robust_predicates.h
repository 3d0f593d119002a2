// silclip — exact orientation predicates over plain doubles.
//
// Each function returns the sign of a polynomial in its inputs exactly, as if evaluated in
// infinite precision: no epsilon, no tolerance, and the answers of different calls are mutually
// consistent (the geometry code above may rely on case analyses that are only sound for exact
// signs). Implemented in one translation unit with CGAL's filtered predicates (Epick): a
// floating-point evaluation with a static error bound decides almost every call in a few
// nanoseconds without allocating; only near-degenerate inputs fall back to exact arithmetic,
// which may allocate. Inputs must be finite (no NaN, no infinity).
#pragma once

namespace silclip {

// Sign (+1, 0, -1) of det[b-a; c-a; d-a] = ((b-a) x (c-a)) . (d-a).
// +1: d lies strictly on the side the normal (b-a) x (c-a) points to, i.e. seen from d the
//     triangle a, b, c turns counter-clockwise. For a face a, b, c that is counter-clockwise seen
//     from outside (the mesh convention), +1 means d is strictly outside the face's plane and a
//     constraint "d on or outside the plane of face abc" reads orient3d(a, b, c, d) >= 0.
//  0: the four points are coplanar (also when a, b, c are collinear or any two coincide).
// This is the sign of CGAL::orientation and the opposite of Shewchuk's orient3d.
int orient3d(const double a[3], const double b[3], const double c[3], const double d[3]);

// Sign of (b-a) x (c-a) in the plane: +1 when a, b, c turn counter-clockwise (c left of the
// directed line a->b), 0 when collinear (or coincident), -1 when clockwise.
int orient2d(const double a[2], const double b[2], const double c[2]);

// orient2d of the projections of the 3D points a, b, c onto the coordinate plane that drops
// `axis` (0, 1 or 2), with the remaining coordinates taken cyclically (axis+1, axis+2): this is
// exactly the sign of component `axis` of the normal (b-a) x (c-a).
int orient2d_projected(const double a[3], const double b[3], const double c[3], int axis);

// True when a, b, c lie on one line (also when two or all three coincide).
bool collinear3d(const double a[3], const double b[3], const double c[3]);

}  // namespace silclip
