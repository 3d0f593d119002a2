// silclip — the point of a convex hull nearest the origin, by Gilbert's algorithm.
//
// E. G. Gilbert, D. W. Johnson, S. S. Keerthi, "A fast procedure for computing the distance
// between complex objects in three-dimensional space", IEEE J. Robotics and Automation 1988.
// Silhouette clipping (Sander et al. 2000, §5) uses it on a cluster's unit face normals: the
// nearest point x of their hull gives the anchored cones' axis x/|x|, and every normal m has
// m·x >= |x|² (x is the nearest point of a convex set), so the cones exist exactly when x != 0.
//
// Iteration: a simplex S of at most 4 of the points; x = the point of conv(S) nearest the origin
// (by trying every face of S, which for 4 points is 15 small Gram systems: exact enough, and
// degenerate faces are simply skipped); w = the input point minimising x·w (the support point
// in direction −x); stop when x·x − x·w <= tol·x·x (no point lies measurably beyond x's
// supporting plane), when w is already in S (cycling), or after max_iterations. Early stops are
// harmless for the caller: it recomputes the cone angle from the final axis over all points.
#pragma once
#include <cstddef>

namespace silclip {

struct GilbertResult {
  bool origin_inside = false;  // the origin lies in the hull (within tolerance): no axis
  double x[3] = {0, 0, 0};     // the nearest point found
  int iterations = 0;
  bool converged = false;      // stopped by the tolerance, not by the cap or cycling
};

// points: 3·count doubles. start: index of the first simplex point (e.g. the point nearest a
// guessed axis). count >= 1.
GilbertResult gilbert_closest_point(const double* points, std::size_t count, std::size_t start = 0,
                                    int max_iterations = 64, double tolerance = 1e-12);

}  // namespace silclip
