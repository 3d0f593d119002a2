// silclip — the pair of anchored cones of a cluster of faces (Sander et al. 2000, §5.1).
//
// For a cluster F of faces, frontfacing(F) = { p : every face of F is front-facing from p } and
// backfacing(F) likewise. Both are convex polyhedra; the forest bounds them from inside by two
// cones with one axis n (opposite directions) and one half-angle θ:
//   af = { p : angle(p − af.o, n) <= θ },   ab = { p : angle(p − ab.o, −n) <= θ }.
// n is the direction of the point of conv(unit face normals) nearest the origin (Gilbert's
// algorithm; when a second candidate axis is given, the one giving the larger θ is kept), and
// θ = 90° − max_f angle(n, n_f), computed from the final axis over every face so that an early
// stop of Gilbert only makes the cone narrower, never wrong. af.o minimises n·o over
// frontfacing(F) (the apex as far back as the polyhedron allows; a 3-variable LP solved by
// linear_program3 with constraint generation, ties broken toward the cluster's centroid), ab.o
// minimises −n·o over backfacing(F).
//
// Conservative by construction, against the float classification of silhouette_mesh.h:
//   1. The apex is pushed along ±n until it satisfies every plane exactly in double, then a
//      further t = 2(V + c(|o| + D)) / (sin θ − c), c = 4(u + γ4) with u = 2⁻²⁴, γ4 = 4u/(1−4u),
//      V the remaining violation, D the largest |plane offset|. Then every face's exact value at
//      the float apex is at least 2γ4(|apex| + D): more than the float error of evaluating it.
//   2. The angle is shrunk by μ = 1e-5 rad (θ1 = θ − μ): for any eye p in the shrunk cone, each
//      plane's value grows by at least |p − apex|·sin μ > 2γ4·|p − apex|, which covers the float
//      error of the face test at p beyond the apex's.
//   3. The stored angle θ' satisfies cos θ' = cos θ1 + 2e-6: the float run-time test
//      (s > 0 and s² > |d|², s = d·n/cos θ', d = p − apex) errs by less than 1e-6 in cos(angle),
//      so it only accepts eyes within θ1 of the axis.
// So an eye the float test puts in af sees every face of F front-facing by face_front(), and
// one in ab sees none front-facing: culling never loses a silhouette edge.
// θ is capped at 90° − 1e-4 rad (coplanar clusters), so n / cos θ' stays finite (< 1e4); a
// cluster whose θ after the margins is not positive, or that holds a degenerate face, has no
// cones (valid = false) and is never culled.
#pragma once
#include <cstddef>
#include <cstdint>

namespace silclip {

struct AnchoredCones {
  bool valid = false;
  double axis[3] = {0, 0, 0};   // unit n
  double theta = 0;             // the half-angle before the margins (radians)
  double theta_stored = 0;      // θ' used by the run-time test
  double front_apex[3] = {0, 0, 0};
  double back_apex[3] = {0, 0, 0};
  int lp_rounds = 0;            // constraint-generation rounds of the two anchor LPs
  bool gilbert_axis = true;     // false when the hint axis gave the larger θ
};

// planes, centroids: as in silhouette_mesh.h (4 floats, 3 doubles per face, local frame);
// faces: the cluster's face ids; hint_axis: an optional second candidate axis (unit), or nullptr.
AnchoredCones compute_anchored_cones(const float* planes, const double* centroids, const std::uint32_t* faces,
                                     std::size_t count, const double* hint_axis = nullptr);

// The run-time test (float, as the forest stores it): true when the eye lies in the front cone
// (sign = +1) or the back cone (sign = −1) given apex, scaled axis n / cos θ' .
inline bool in_anchored_cone(const float* apex, const float* scaled_axis, const float* eye, float sign) {
  const float dx = eye[0] - apex[0], dy = eye[1] - apex[1], dz = eye[2] - apex[2];
  const float s = sign * (dx * scaled_axis[0] + dy * scaled_axis[1] + dz * scaled_axis[2]);
  return (s > 0.0f) & (s * s > dx * dx + dy * dy + dz * dz);  // no short circuit: one branch per node
}

}  // namespace silclip
