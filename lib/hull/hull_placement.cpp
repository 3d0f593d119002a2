#include "hull/hull_placement.h"

#include <algorithm>
#include <cmath>

#include "geom/linear_program3.h"
#include "geom/robust_predicates.h"

namespace silclip {

namespace {

inline void sub(const double* a, const double* b, double* r) {
  r[0] = a[0] - b[0];
  r[1] = a[1] - b[1];
  r[2] = a[2] - b[2];
}
inline void cross(const double* a, const double* b, double* r) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}
inline double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

Placement place_hull_vertex(const double* old_faces, std::size_t old_count, const double* new_faces,
                            std::size_t new_count, const double a[3], const double b[3], double box_half_width) {
  Placement out;
  if (old_count > kMaxPlacementFaces || new_count > kMaxPlacementFaces) {
    out.status = PlacementStatus::kTooLarge;
    return out;
  }
  const double m[3] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
  // Constraints n·(x − p) ≥ 0 in coordinates x = v − m (the LP normalises the normals itself
  // and skips exactly zero ones: a zero-area face bounds nothing).
  double normals[3 * kMaxPlacementFaces], points[3 * kMaxPlacementFaces];
  double before = 0;  // 6 × volume of the old patch relative to m
  for (std::size_t f = 0; f < old_count; ++f) {
    const double* t = old_faces + 9 * f;
    double p[3], q[3], r[3], e1[3], e2[3], qr[3];
    sub(t, m, p);
    sub(t + 3, m, q);
    sub(t + 6, m, r);
    cross(q, r, qr);
    before += dot(p, qr);
    sub(q, p, e1);
    sub(r, p, e2);
    cross(e1, e2, &normals[3 * f]);
    std::copy(p, p + 3, &points[3 * f]);
  }
  // 6 V_after(x) = Σ x·(q × r) over the new faces (v, q, r): objective c = Σ q × r.
  double c[3] = {0, 0, 0};
  for (std::size_t f = 0; f < new_count; ++f) {
    double q[3], r[3], qr[3];
    sub(new_faces + 6 * f, m, q);
    sub(new_faces + 6 * f + 3, m, r);
    cross(q, r, qr);
    for (int k = 0; k < 3; ++k) c[k] += qr[k];
  }
  const double zero[3] = {0, 0, 0};
  // Solve, then verify exactly in absolute coordinates (m + x rounds too). When rounding left v
  // inside a plane, solve again with the planes moved outward by a small margin relative to the
  // box, growing, before giving up.
  auto same = [](const double* p, const double* q) { return p[0] == q[0] && p[1] == q[1] && p[2] == q[2]; };
  auto exactly_feasible = [&](const double* v) {
    for (std::size_t f = 0; f < old_count; ++f) {
      const double* t = old_faces + 9 * f;
      // A corner of the face is on its plane: no need to ask (and the exact path is costly).
      if (same(v, t) || same(v, t + 3) || same(v, t + 6)) continue;
      if (orient3d(t, t + 3, t + 6, v) < 0) return false;
    }
    return true;
  };
  auto accept = [&](const double* v) {
    std::copy(v, v + 3, out.v);
    // ΔV from the rounded, verified point.
    const double xr[3] = {v[0] - m[0], v[1] - m[1], v[2] - m[2]};
    out.volume_increase = (dot(c, xr) - before) / 6.0;
    out.status = PlacementStatus::kOk;
    return out;
  };
  // The planes are moved outward by 1e-12 of the box before solving: the optimum then sits
  // clearly outside its tight planes, so the exact check is decided by the floating-point
  // filter instead of exact arithmetic (on the closed bunny: ~1.2 million exact evaluations
  // avoided), at the price of a growth of 1e-12 h per collapse. If rounding still lands inside a
  // plane, the margin grows tenfold per attempt.
  constexpr double kFirstMargin = 1e-12;
  LinearProgram3Options lp_options;
  for (int attempt = 0; attempt < 6; ++attempt) {
    lp_options.outward_margin = kFirstMargin * std::pow(10.0, attempt);
    double x[3];
    const LinearProgram3Status st = linear_program3(static_cast<int>(old_count), normals, points, c, zero,
                                                    box_half_width, x, nullptr, &lp_options);
    if (st == LinearProgram3Status::BoxLimited) return out.status = PlacementStatus::kBoxLimited, out;
    if (st == LinearProgram3Status::TooManyConstraints) return out.status = PlacementStatus::kTooLarge, out;
    if (st != LinearProgram3Status::Optimal) return out.status = PlacementStatus::kInfeasible, out;
    if (attempt == 0) {
      // Where an endpoint of the edge is itself optimal (a flat or ridge neighbourhood: the
      // optimal set contains it), take it: it lies exactly on its planes, so flat regions stay
      // exactly flat instead of drifting by the margin. A float test first, so curved
      // neighbourhoods (where no endpoint is optimal) pay nothing exact for it.
      const double cn = std::sqrt(dot(c, c));
      const double z = dot(c, x) + 1e-9 * cn * box_half_width;
      for (const double* e : {b, a}) {
        const double xe[3] = {e[0] - m[0], e[1] - m[1], e[2] - m[2]};
        if (dot(c, xe) > z) continue;
        // An endpoint is usually inside the planes of the other endpoint's faces: reject it in
        // floating point when it clearly is, before any exact test.
        bool clearly_inside = false;
        for (std::size_t f = 0; f < old_count && !clearly_inside; ++f) {
          const double* n = &normals[3 * f];
          const double nn = std::sqrt(dot(n, n));
          const double d[3] = {xe[0] - points[3 * f], xe[1] - points[3 * f + 1], xe[2] - points[3 * f + 2]};
          clearly_inside = dot(n, d) < -1e-9 * nn * box_half_width;
        }
        if (!clearly_inside && exactly_feasible(e)) return accept(e);
      }
    }
    const double v[3] = {m[0] + x[0], m[1] + x[1], m[2] + x[2]};
    if (exactly_feasible(v)) return accept(v);
  }
  out.status = PlacementStatus::kRounding;
  return out;
}

}  // namespace silclip
