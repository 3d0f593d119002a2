// silclip — Seidel's incremental LP in 3 variables for the progressive hull (paper §3).
//
// Internal coordinates: x = (v - m) / h, unit constraint normals a, unit objective ĉ, so the
// problem box B is [-1, 1]^3 and every tolerance below is a plain number (already relative).
//
// Constraints (w.plane, in processing order; a . x >= b):
//   slot 0   the objective threshold -ĉ . x >= -(z + tol) of the nearest-point stages (unused
//            by the linear stages);
//   slot 1.. the caller's constraints, shuffled (fixed seed from count), zero normals left out,
//            then the four most violated at the origin moved to the front;
//   and the six faces of the current box [-R, R]^3, handled apart (a = ±e_k needs no dot
//   product). They come before every slot at the lower levels.
// Level 3 starts with a point optimal for the box alone (its corner for the linear objective,
// the origin for the nearest point) and adds the slots one by one. When the current point
// violates slot i, the optimum of the box and slots < i restricted to plane i is found by
// level 2, which adds those again, as half-planes of plane i; it is bounded by a square of
// half-width 2R about the projection q of the origin onto the plane, which holds the whole of
// plane ∩ box (|q| <= 2R is checked first, else the plane misses the box). Level 1 does the
// same on the line of a violated half-plane, clipped to that square. Level 2 tests each
// constraint at the current 3D point (one dot product) and projects only a violated one into
// the plane; level 1 restricts the constraints to its line in 3D (two dot products each).
//
// Correctness of the incremental step (both objectives): if the optimum x of the first i - 1
// constraints violates constraint i, the optimum of the first i lies on plane i (the segment
// from any better feasible point to x crosses the plane, and the objective is convex).
//
// Tolerances: a constraint counts as violated only when the point lies more than eps inside it;
// in 1D the exact interval [lo, hi] and the relaxed one [lo - eps/|κ|, hi + eps/|κ|] are both
// kept: empty relaxed interval → infeasible; empty exact but non-empty relaxed → the midpoint of
// the conflict, clamped into the relaxed interval. The value eps is a distance in x-space at
// every level, because the 2D and 1D forms of a constraint are exact restrictions of a . x - b.
#include "geom/linear_program3.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "geom/splitmix64.h"

namespace silclip {
namespace {

constexpr int kThresholdSlot = 0;
constexpr int kFirstReal = 1;
constexpr int kSlots = kFirstReal + kLinearProgram3MaxConstraints;
// How many of the constraints most violated at m stage 1 takes first (see there).
constexpr int kViolatedFirst = 4;

// Offsets beyond this (in units of h) are clamped: a plane that far is either satisfied by the
// whole box or by none of it, and the clamp keeps that while keeping every number small.
constexpr double kFarOffset = 1e6;
// Below this (a sine, or a component of a unit vector) a restricted constraint is constant.
constexpr double kTiny = 1e-150;
// The same for a constraint restricted to a line p0 + t d with |d| >= kTiny: |kappa t| stays
// below 1e-40 over the square, and |r / kappa| far from overflow.
constexpr double kTinyKappa = 1e-200;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Plane {  // a . x >= b, |a| = 1
  double a[3];
  double b;
};

struct Workspace {
  Plane plane[kSlots];
  int origin[kSlots];  // the caller's index of a real slot
  int count = kFirstReal;
  double eps = 0;
};

inline double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline double clamp_to(double t, double lo, double hi) { return t < lo ? lo : (t > hi ? hi : t); }

// Box face f (0..5) of [-R, R]^3: sign * x_k >= -R with k = f / 2, sign = +1 for even f.
inline double face_sign(int f) { return (f & 1) ? -1.0 : 1.0; }

void set_threshold(Workspace& w, const double c[3], double z) {
  Plane& p = w.plane[kThresholdSlot];
  p.a[0] = -c[0], p.a[1] = -c[1], p.a[2] = -c[2];
  p.b = -z;
}

// An orthonormal basis (u, v) of the plane orthogonal to the unit vector n (Duff, Burgess,
// Christensen, Hill, Kensler, Liani, Villemin: "Building an orthonormal basis, revisited",
// JCGT 2017): continuous except across n_z = 0, accurate for every unit n.
inline void plane_basis(const double n[3], double u[3], double v[3]) {
  const double sign = std::copysign(1.0, n[2]);
  const double a = -1.0 / (sign + n[2]);
  const double b = n[0] * n[1] * a;
  u[0] = 1.0 + sign * n[0] * n[0] * a;
  u[1] = sign * b;
  u[2] = -sign * n[0];
  v[0] = b;
  v[1] = sign + n[1] * n[1] * a;
  v[2] = -n[1];
}

// Level 1 on the line P0 + t D, t in [lo, hi] (the square): adds the first `faces` box faces and
// slots [begin, end) and picks t: the one nearest 0 (kNearest; P0 is then the line's point
// nearest the target) or the one minimising g t. False when no t is feasible.
template <bool kNearest>
bool solve_line(const Workspace& w, const double P0[3], const double D[3], double lo, double hi,
                int faces, int begin, int end, double R, double g, double& t) {
  const double eps = w.eps;
  double elo = lo, ehi = hi;  // exact
  double slo = lo, shi = hi;  // relaxed by eps
  auto bound = [&](double kappa, double r) {  // kappa t >= r
    if (kappa > kTinyKappa) {
      const double ik = 1.0 / kappa;
      elo = std::max(elo, r * ik);
      slo = std::max(slo, (r - eps) * ik);
    } else if (kappa < -kTinyKappa) {
      const double ik = 1.0 / kappa;
      ehi = std::min(ehi, r * ik);
      shi = std::min(shi, (r - eps) * ik);
    } else if (r > eps) {
      return false;
    }
    return true;
  };
  for (int f = 0; f < faces; ++f) {
    const double sign = face_sign(f);
    if (!bound(sign * D[f >> 1], -R - sign * P0[f >> 1])) return false;
  }
  for (int j = begin; j < end; ++j) {
    const Plane& Q = w.plane[j];
    if (!bound(dot3(Q.a, D), Q.b - dot3(Q.a, P0))) return false;
  }
  if (slo > shi) return false;
  if (elo <= ehi) {
    if (kNearest) {
      t = clamp_to(0.0, elo, ehi);
    } else {
      t = g > 0 ? elo : (g < 0 ? ehi : clamp_to(0.0, elo, ehi));
    }
  } else {
    t = clamp_to(0.5 * (elo + ehi), slo, shi);
  }
  return true;
}

// Level 2: the optimum on plane i subject to the box and the slots before i, written to x.
// kNearest: the point nearest the origin; otherwise minimise c . x. The order in which the
// constraints are added only matters for speed: the nearest-point search starts at the
// origin's projection, mostly inside the box, so the box faces go first (and are mostly
// satisfied); the linear search starts at a corner of the square, so the caller's constraints
// go first (after them the optimum is mostly inside the box) and the box faces last.
template <bool kNearest>
bool solve_plane(const Workspace& w, int i, const double c[3], double R, double x[3]) {
  const Plane& P = w.plane[i];
  double u[3], v[3];
  plane_basis(P.a, u, v);
  const double q[3] = {P.b * P.a[0], P.b * P.a[1], P.b * P.a[2]};
  const double R2 = 2.0 * R;  // |q| <= 2R, and plane ∩ box lies within sqrt(3)·R of q
  const double eps = w.eps;
  double st[2] = {0, 0};
  if (!kNearest) {
    const double gs = dot3(c, u), gt = dot3(c, v);
    st[0] = gs > 0 ? -R2 : (gs < 0 ? R2 : 0.0);
    st[1] = gt > 0 ? -R2 : (gt < 0 ? R2 : 0.0);
  }
  for (int k = 0; k < 3; ++k) x[k] = q[k] + st[0] * u[k] + st[1] * v[k];
  const int first = kNearest ? kThresholdSlot : kFirstReal;

  // The half-plane al s + be t >= ga of plane i is violated at x by more than eps: move x to
  // the optimum on its line, subject to the constraints added before it.
  auto to_line = [&](double al, double be, double ga, int faces, int begin, int end) -> bool {
    const double len2 = al * al + be * be;
    // Nearly constant on the plane, or a line that misses the square (which lies within
    // 2·R2 of q): every point of the square violates it.
    if (len2 < kTiny * kTiny || ga * ga > 4.0 * R2 * R2 * len2) return false;
    const double dx = -be, dy = al;  // direction, unnormalised
    const double f = ga / len2;
    const double px = al * f, py = be * f;  // the line's point nearest q
    double lo = -kInf, hi = kInf;
    // The square's slabs |s| <= R2 and |t| <= R2 cut the line's parameter range.
    const double dir[2] = {dx, dy}, at[2] = {px, py};
    for (int k = 0; k < 2; ++k) {
      if (std::fabs(dir[k]) > 0.5 * kTiny) {
        const double r = 1.0 / dir[k];
        const double t0 = (-R2 - at[k]) * r, t1 = (R2 - at[k]) * r;
        lo = std::max(lo, std::min(t0, t1));
        hi = std::min(hi, std::max(t0, t1));
      } else if (std::fabs(at[k]) > R2) {
        return false;
      }
    }
    // lo, hi are finite: one of |dx|, |dy| is at least |d| / sqrt(2) >= kTiny / sqrt(2).
    double P0[3], D[3];
    for (int k = 0; k < 3; ++k) {
      P0[k] = q[k] + px * u[k] + py * v[k];
      D[k] = dx * u[k] + dy * v[k];
    }
    double t;
    if (!solve_line<kNearest>(w, P0, D, lo, hi, faces, begin, end, R, kNearest ? 0.0 : dot3(c, D),
                              t))
      return false;
    for (int k = 0; k < 3; ++k) x[k] = P0[k] + t * D[k];
    return true;
  };
  auto add_faces = [&](int begin, int end) -> bool {  // the box faces, after slots [begin, end)
    for (int f = 0; f < 6; ++f) {
      const int k = f >> 1;
      const double sign = face_sign(f);
      if (sign * x[k] < -R - eps &&
          !to_line(sign * u[k], sign * v[k], -R - sign * q[k], f, begin, end))
        return false;
    }
    return true;
  };
  auto add_slots = [&](int faces) -> bool {  // slots first..i-1, after `faces` box faces
    for (int j = first; j < i; ++j) {
      const Plane& Q = w.plane[j];
      if (dot3(Q.a, x) < Q.b - eps &&
          !to_line(dot3(Q.a, u), dot3(Q.a, v), Q.b - dot3(Q.a, q), faces, first, j))
        return false;
    }
    return true;
  };
  if (kNearest) return add_faces(first, first) && add_slots(6);
  return add_slots(0) && add_faces(first, i);
}

// Level 3 over the box [-R, R]^3 and the slots (from 0 for the nearest point, from 1 for the
// linear objective).
template <bool kNearest>
bool solve_space(const Workspace& w, const double c[3], double R, double x[3]) {
  for (int k = 0; k < 3; ++k) x[k] = kNearest ? 0.0 : (c[k] > 0 ? -R : (c[k] < 0 ? R : 0.0));
  const double eps = w.eps;
  for (int i = kNearest ? kThresholdSlot : kFirstReal; i < w.count; ++i) {
    const Plane& P = w.plane[i];
    if (dot3(P.a, x) < P.b - eps) {
      // The box lies within sqrt(3)·R of the origin: a plane farther away on its positive side
      // is violated by the whole box (and one on the negative side is never violated).
      if (P.b > 2.0 * R) return false;
      if (!solve_plane<kNearest>(w, i, c, R, x)) return false;
    }
  }
  return true;
}

// A shortcut for the linear stage over the box [-R, R]^3: the vertex x of three of the first
// `candidates` real slots, when it is the optimum. That holds when x lies inside the box,
// satisfies every slot (within eps, the criterion of the incremental search) and is dual
// feasible: ĉ = Σ λ a over its three planes with every λ >= 0, so ĉ . y >= ĉ . x for every y
// on the right side of those three (Farkas), let alone of all. False when no triple of them
// qualifies (or their planes are too close to dependent, |det| < kGuessMinDet for unit
// normals, for Cramer's rule to be trusted): the incremental search decides then. On the bunny
// hull, three of the four planes that m violates most are the optimum's in 40 % of the solves.
constexpr double kGuessMinDet = 1e-3;
bool guess_vertex(const Workspace& w, const double c[3], double R, int candidates, double x[3]) {
  const int end = std::min(w.count, kFirstReal + candidates);
  for (int i = kFirstReal; i < end; ++i)
    for (int j = i + 1; j < end; ++j)
      for (int k = j + 1; k < end; ++k) {
        const Plane &A = w.plane[i], &B = w.plane[j], &C = w.plane[k];
        double bc[3], ca[3], ab[3];
        bc[0] = B.a[1] * C.a[2] - B.a[2] * C.a[1], bc[1] = B.a[2] * C.a[0] - B.a[0] * C.a[2],
        bc[2] = B.a[0] * C.a[1] - B.a[1] * C.a[0];
        const double det = dot3(A.a, bc);
        if (!(std::fabs(det) >= kGuessMinDet)) continue;
        ca[0] = C.a[1] * A.a[2] - C.a[2] * A.a[1], ca[1] = C.a[2] * A.a[0] - C.a[0] * A.a[2],
        ca[2] = C.a[0] * A.a[1] - C.a[1] * A.a[0];
        ab[0] = A.a[1] * B.a[2] - A.a[2] * B.a[1], ab[1] = A.a[2] * B.a[0] - A.a[0] * B.a[2],
        ab[2] = A.a[0] * B.a[1] - A.a[1] * B.a[0];
        // λ = (ĉ . bc, ĉ . ca, ĉ . ab) / det: the coefficients of ĉ in the basis A.a, B.a, C.a.
        const double id = 1.0 / det;
        if (dot3(c, bc) * id < 0 || dot3(c, ca) * id < 0 || dot3(c, ab) * id < 0) continue;
        double y[3];
        for (int d = 0; d < 3; ++d) y[d] = (A.b * bc[d] + B.b * ca[d] + C.b * ab[d]) * id;
        if (!(std::fabs(y[0]) <= R && std::fabs(y[1]) <= R && std::fabs(y[2]) <= R)) continue;
        bool feasible = true;
        for (int s = kFirstReal; s < w.count && feasible; ++s)
          feasible = dot3(w.plane[s].a, y) >= w.plane[s].b - w.eps;
        if (!feasible) continue;
        x[0] = y[0], x[1] = y[1], x[2] = y[2];
        return true;
      }
  return false;
}

// Moves the caller's constraints that x lies on (or inside) to the front of the real slots.
void move_to_front_tight(Workspace& w, const double x[3]) {
  int front = kFirstReal;
  for (int s = kFirstReal; s < w.count; ++s) {
    const Plane& P = w.plane[s];
    if (dot3(P.a, x) - P.b <= 1e-9) {
      if (s != front) {
        std::swap(w.plane[s], w.plane[front]);
        std::swap(w.origin[s], w.origin[front]);
      }
      ++front;
    }
  }
}

// Normalises n into a; false when n is exactly zero.
inline bool unit(const double n[3], double a[3]) {
  const double l2 = dot3(n, n);
  if (l2 > 1e-280 && l2 < 1e280) {
    const double r = 1.0 / std::sqrt(l2);
    a[0] = n[0] * r, a[1] = n[1] * r, a[2] = n[2] * r;
    return true;
  }
  const double s = std::max(std::fabs(n[0]), std::max(std::fabs(n[1]), std::fabs(n[2])));
  if (s == 0) return false;
  const double is = 1.0 / s;
  double t[3] = {n[0] * is, n[1] * is, n[2] * is};
  const double r = 1.0 / std::sqrt(dot3(t, t));
  a[0] = t[0] * r, a[1] = t[1] * r, a[2] = t[2] * r;
  return true;
}

inline bool finite3(const double p[3]) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

}  // namespace

LinearProgram3Status linear_program3(int count, const double* normals, const double* points,
                                     const double c[3], const double m[3], double h, double v[3],
                                     unsigned char* tight, const LinearProgram3Options* options) {
  const LinearProgram3Options opt = options ? *options : LinearProgram3Options{};
  const bool m_ok = m && finite3(m);
  for (int k = 0; k < 3; ++k) v[k] = m_ok ? m[k] : 0.0;
  if (tight && count > 0 && count <= kLinearProgram3MaxConstraints)
    std::fill(tight, tight + count, static_cast<unsigned char>(0));

  if (count > kLinearProgram3MaxConstraints) return LinearProgram3Status::TooManyConstraints;
  if (count < 0 || !m_ok || !c || !finite3(c) || !(h > 0) || !std::isfinite(h) ||
      (count > 0 && (!normals || !points)) || !(opt.objective_tolerance >= 0) ||
      !(opt.feasibility_tolerance >= 0) || !(opt.tight_tolerance >= 0) ||
      !std::isfinite(opt.objective_tolerance) || !std::isfinite(opt.feasibility_tolerance) ||
      !std::isfinite(opt.tight_tolerance) || !std::isfinite(opt.outward_margin))
    return LinearProgram3Status::InvalidInput;
  const double inv_h = 1.0 / h;
  if (!std::isfinite(inv_h)) return LinearProgram3Status::InvalidInput;

  Workspace w;
  w.eps = opt.feasibility_tolerance;

  // The caller's constraints, in a fixed pseudo-random order (seeded from count alone).
  int order[kLinearProgram3MaxConstraints];
  for (int i = 0; i < count; ++i) order[i] = i;
  std::uint64_t state = 0x5DEECE66Dull + static_cast<std::uint64_t>(count);
  for (int i = count - 1; i > 0; --i) {
    const std::uint64_t r = splitmix64(state) >> 32;
    const int j = static_cast<int>((r * static_cast<std::uint64_t>(i + 1)) >> 32);
    std::swap(order[i], order[j]);
  }
  double finite_check = 0;  // stays 0 for finite data, NaN otherwise
  for (int k = 0; k < count; ++k) {
    const int i = order[k];
    const double* n = normals + 3 * i;
    const double* p = points + 3 * i;
    const double d[3] = {(p[0] - m[0]) * inv_h, (p[1] - m[1]) * inv_h, (p[2] - m[2]) * inv_h};
    finite_check += (n[0] - n[0]) + (n[1] - n[1]) + (n[2] - n[2]) + (d[0] - d[0]) +
                    (d[1] - d[1]) + (d[2] - d[2]);
    Plane& P = w.plane[w.count];
    if (!unit(n, P.a)) continue;  // zero area: 0 >= 0, no constraint
    const double b = dot3(P.a, d) + opt.outward_margin;
    P.b = clamp_to(b, -kFarOffset, kFarOffset);
    w.origin[w.count] = i;
    ++w.count;
  }
  if (finite_check != 0) return LinearProgram3Status::InvalidInput;

  double cn[3] = {0, 0, 0};
  const bool has_objective = unit(c, cn);
  const double tol = opt.objective_tolerance;
  double x[3];
  LinearProgram3Status status = LinearProgram3Status::Optimal;

  if (!has_objective) {
    set_threshold(w, cn, 1.0);  // 0 >= -1: no threshold
    if (!solve_space<true>(w, cn, 1.0, x)) return LinearProgram3Status::Infeasible;
  } else {
    // Stage 1: the best value over the box twice as wide.
    // The constraints that m violates most go first (the rest stay shuffled): where the
    // neighbourhood bulges, those planes usually support the optimum, so the later ones are
    // mostly satisfied and cost one dot product each instead of a level-2 solve (the order only
    // changes the running time and, where v is unique, v by rounding; on the bunny hull it
    // removes ~20 % of stage 1's work).
    for (int k = 0; k < kViolatedFirst && kFirstReal + k < w.count; ++k) {
      int best = kFirstReal + k;
      for (int s = best + 1; s < w.count; ++s)
        if (w.plane[s].b > w.plane[best].b) best = s;
      std::swap(w.plane[best], w.plane[kFirstReal + k]);
      std::swap(w.origin[best], w.origin[kFirstReal + k]);
    }
    if (!guess_vertex(w, cn, 2.0, kViolatedFirst, x) && !solve_space<false>(w, cn, 2.0, x))
      return LinearProgram3Status::Infeasible;
    const double z2 = dot3(cn, x);
    // Stage 2: the near-optimal point of B nearest m. The constraints tight at stage 1's
    // optimum go first: they are the likely support of the answer, so the rest are mostly
    // mere checks (the order only changes the running time, and it is deterministic).
    move_to_front_tight(w, x);
    set_threshold(w, cn, z2 + tol);
    if (!solve_space<true>(w, cn, 1.0, x)) {
      // Stage 3: B cannot reach that value: the best over B, then its point nearest m.
      if (!solve_space<false>(w, cn, 1.0, x)) return LinearProgram3Status::Infeasible;
      const double zB = dot3(cn, x);
      if (zB > z2 + tol) status = LinearProgram3Status::BoxLimited;
      set_threshold(w, cn, zB + tol);
      double y[3];
      if (solve_space<true>(w, cn, 1.0, y)) x[0] = y[0], x[1] = y[1], x[2] = y[2];
    }
  }

  for (int k = 0; k < 3; ++k) v[k] = m[k] + h * x[k];
  if (tight) {
    for (int s = kFirstReal; s < w.count; ++s) {
      const Plane& P = w.plane[s];
      if (dot3(P.a, x) - P.b <= opt.tight_tolerance) tight[w.origin[s]] = 1;
    }
  }
  return status;
}

const char* linear_program3_status_name(LinearProgram3Status status) {
  switch (status) {
    case LinearProgram3Status::Optimal: return "optimal";
    case LinearProgram3Status::BoxLimited: return "box_limited";
    case LinearProgram3Status::Infeasible: return "infeasible";
    case LinearProgram3Status::TooManyConstraints: return "too_many_constraints";
    case LinearProgram3Status::InvalidInput: return "invalid_input";
  }
  return "unknown";
}

}  // namespace silclip
