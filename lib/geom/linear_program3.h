// silclip — the 3-variable linear program that places a merged vertex of the progressive hull.
//
// Paper: Sander, Gu, Gortler, Hoppe, Snyder, "Silhouette Clipping", SIGGRAPH 2000, §3. For the
// collapse of edge (a, b) into one vertex v, every face f of the neighbourhood before the
// collapse gives the half-space "v on or outside the plane of f",
//     n_f . v >= n_f . p_f        (n_f the face's outward normal, p_f any point of its plane),
// and v minimises the mesh volume after the collapse, which is linear in v: minimise c . v
// (c = the sum over the faces around v after the collapse of their area-weighted normals, / 3;
// the caller computes it). The search is limited to the box B = { v : |v - m|_inf <= h } about a
// reference point m (the edge midpoint) of half-width h (a few local edge lengths).
//
// Method: Seidel's randomised incremental algorithm (R. Seidel, "Small-dimensional linear
// programming and convex hulls made easy", 1991), recursing from the 3D problem to the plane of
// a violated constraint (2D) and to a line (1D), each level bounded by its own box. Stage 1
// (below) first tries the vertex of three of the planes that m violates most, accepted only when
// it is feasible, inside the box and dual feasible (so optimal); else the incremental search. The same
// recursion, with "nearest to a target point" in place of the linear objective, solves the
// second, tie-breaking stage (the point of a polytope nearest a point is an LP-type problem of
// the same combinatorial dimension). Per solve, with P = the constraint polytope, ĉ = c / |c|:
//   1. z2 = min ĉ . v over P ∩ 2B (the box of twice the half-width);
//   2. v  = the point of P ∩ B ∩ { ĉ . v <= z2 + tol·h } nearest m (Euclidean; unique).
//   3. Only when stage 2 is empty: zB = min over P ∩ B (P ∩ B empty: Infeasible), and
//      v = the point of P ∩ B ∩ { ĉ . v <= zB + tol·h } nearest m, status BoxLimited.
// So v is always the point nearest m among the near-optimal points of the box; among a whole
// optimal facet (a flat neighbourhood, all planes alike) that is the projection of m onto it,
// and where the planes are nearly parallel and the exact optimum flies far away, the box (and so
// the status) says so. Near-optimal, not optimal: c . v may exceed the optimum by up to
// tol·|c|·h. At a well-defined vertex that moves v about tol·h towards m (off the vertex, on the
// feasible side); where the planes differ by angles near tol, the whole near-flat region counts
// and v is its point nearest m, not the far vertex rounding would pick. (c is used only through
// its direction; the magnitude matters only for telling c == 0 apart.)
//
// Statuses, exactly (tol = objective_tolerance, eps = feasibility_tolerance, in units of h, for
// the unit objective ĉ; "feasible" means every constraint satisfied within eps·h):
//   Optimal      P ∩ B is feasible and some point of B comes within tol·|c|·h of the objective
//                value over the box twice as wide: enlarging the box would not lower the
//                volume by more than the tolerance, so the box is not what stops the descent.
//                v as in stage 2 (or 3, if rounding made stage 2 empty while zB <= z2 + tol).
//                With c == 0 exactly: v = the feasible point of B nearest m, always Optimal.
//   BoxLimited   P ∩ B is feasible, but min over 2B < min over B - tol·|c|·h: the optimum of the
//                unboxed program lies outside B or does not exist (unbounded), and B is what
//                stops it. The caller refuses such a collapse. v = stage 3's point, on the box.
//   Infeasible   no point of B satisfies all constraints (within eps·h): the polytope is empty,
//                or it lies entirely outside the box. v = m.
//   TooManyConstraints  count > kLinearProgram3MaxConstraints. v = m.
//   InvalidInput a NaN or infinity among the inputs (or in (p - m) / h), h <= 0, count < 0, or
//                a negative / non-finite option. v = m (or 0 when m itself is not finite).
//
// Invariants:
//  - Scale and translation invariance: everything is solved in the coordinates x = (v - m) / h
//    with unit normals and unit objective, so every tolerance is relative to h, |c| and |n_f|,
//    none is absolute. Inputs scaled by s (points, m, h by s; normals and c by any positive
//    factor) or translated (points and m) give the same (v - m) / h up to the rounding of the
//    inputs themselves (measured: within 3e-12 for scales 1e-4 and 1e4 and translations by
//    1e3·h). Best accuracy: pass points (and m = 0) relative to the edge midpoint.
//  - Deterministic: the constraints are shuffled by a fixed generator seeded from `count`
//    only (then the four that m violates most are moved to the front, a speed heuristic), so
//    one input always gives bit-identical output; no global state, thread-safe.
//    Reordering the constraints changes v by rounding only where v is unique (always in exact
//    arithmetic, by the nearest-m rule).
//  - Never NaN or infinity in v, whatever the (finite) input: degenerate constraints (duplicate
//    planes, planes nearly parallel to one another) are decided by the tolerances; a normal
//    that is exactly zero (a face of zero area) is skipped, it constrains nothing (0 >= 0) and
//    is never tight; any other normal, however short, is normalised and counts in full (its
//    direction is the caller's; a near-zero-area face's computed normal may be noise).
//  - v satisfies every constraint within eps·h + rounding, not exactly: the caller verifies
//    with exact predicates (orient3d) and, if rounding lands v inside a plane, solves again
//    with a small outward_margin, moves v, or refuses.
//  - No allocation: about 10 KB of stack. Expected time linear in count (Seidel's bound), about
//    1 µs for a typical edge neighbourhood of 10 to 12 faces.
#pragma once

namespace silclip {

enum class LinearProgram3Status : int {
  Optimal = 0,
  BoxLimited = 1,
  Infeasible = 2,
  TooManyConstraints = 3,
  InvalidInput = 4,
};

// The largest number of constraints one call accepts (zero normals included).
constexpr int kLinearProgram3MaxConstraints = 256;

// Tolerances, all relative (see the statuses above). The defaults suit double-precision mesh
// data translated by up to ~1e3 box widths.
struct LinearProgram3Options {
  // Points whose objective is within objective_tolerance·|c|·h of the best count as optimal
  // (the tie-break to the point nearest m chooses among them; the BoxLimited test uses it).
  double objective_tolerance = 1e-9;
  // A constraint is satisfied when v lies at most feasibility_tolerance·h inside its plane.
  double feasibility_tolerance = 1e-10;
  // Every plane is moved outward (along its normal) by outward_margin·h before solving: a
  // positive margin leaves v strictly outside, for a caller whose exact check found rounding.
  double outward_margin = 0.0;
  // Constraint f is reported tight when v lies within tight_tolerance·h of its plane.
  double tight_tolerance = 1e-8;
};

// Minimises c . v subject to normals[3f..3f+2] . (v - points[3f..3f+2]) >= 0 for every
// f < count, and |v - m|_inf <= h, with the degenerate cases decided as described above.
//   count    number of constraints, 0 .. kLinearProgram3MaxConstraints
//   normals  3·count doubles: the outward normal of each face (any length; a cross product is
//            fine; exactly zero means "no constraint")
//   points   3·count doubles: a point on each face's plane (for instance its first corner)
//   c        the objective (the volume gradient); c == 0 asks for the feasible point nearest m
//   m, h     the box centre (the edge midpoint) and half-width (> 0)
//   v        out: the placed vertex (always finite; m when there is no solution)
//   tight    out, optional (nullptr or count bytes): 1 where v lies within tight_tolerance·h of
//            the constraint's plane (as moved by outward_margin) or inside it, else 0; all 0
//            unless Optimal or BoxLimited; not written when count is out of range
//   options  optional; nullptr means the defaults
LinearProgram3Status linear_program3(int count, const double* normals, const double* points,
                                     const double c[3], const double m[3], double h, double v[3],
                                     unsigned char* tight = nullptr,
                                     const LinearProgram3Options* options = nullptr);

// "optimal", "box_limited", "infeasible", "too_many_constraints", "invalid_input".
const char* linear_program3_status_name(LinearProgram3Status status);

}  // namespace silclip
