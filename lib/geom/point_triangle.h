// silclip — the nearest point of a triangle to a point, and their distance.
//
// What: Ericson, "Real-Time Collision Detection" (2005), §5.1.5: p is classified against the
// Voronoi regions of the corners, then of the edges, then of the face, each by signs of dot
// products (d1..d6) and of the barycentric areas (va, vb, vc).
// Robustness (the two places that need it: the closest-point parametrisation of the bake,
// Cignoni et al. 1998, and the rounding tolerances of the nesting check): a divisor that is zero
// gives the region's corner; the face region's barycentrics are clamped into the triangle; a
// triangle whose area is rounding noise (|ab × ac|² <= 1e-14 |ab|² |ac|², or not finite), where
// the face region's division means nothing, is treated as the union of its three edges, and
// the nearest of them is taken (the first on a tie).
// Inputs: finite coordinates; any triangle, degenerate ones included. Nothing is allocated.
#pragma once

namespace silclip {

// The point of triangle (a, b, c) nearest to p, as barycentrics: point = a + u·(b − a) +
// v·(c − a), u, v >= 0, u + v <= 1 (Embree's convention).
void closest_point_on_triangle(const double p[3], const double a[3], const double b[3],
                               const double c[3], double& u, double& v);

// The squared distance from q to triangle (A, B, C), computed in coordinates relative to q
// (corners minus q first), so that it keeps its relative precision far from the origin and for
// q close to the triangle; u, v (when not null) receive the nearest point's barycentrics as
// above.
double point_triangle_distance2(const double A[3], const double B[3], const double C[3],
                                const double q[3], double* u = nullptr, double* v = nullptr);

}  // namespace silclip
