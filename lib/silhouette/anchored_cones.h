// silclip — the pair of anchored cones of a cluster of faces (Sander et al. 2000, §5.1).
//
// For a cluster F of faces: two cones with one axis n (opposite directions) and one half-angle
// θ, the front cone af = { p : angle(p − af.o, n) <= θ } inside frontfacing(F) (every face of F
// front-facing from p) and the back cone ab = { p : angle(p − ab.o, −n) <= θ } inside
// backfacing(F). n: Gilbert's axis of the unit face normals (or the hint, when it gives the
// larger θ); θ = 90° − max_f angle(n, n_f) over every face; the apexes as far back as the two
// polyhedra allow (LPs with constraint generation).
//
// Guarantee, against the float classification of silhouette_mesh.h: an eye that
// in_anchored_cone() puts in af sees every face of F front-facing by face_front(), and one it
// puts in ab sees none front-facing, so culling never loses a silhouette edge. The three margins
// that make the float test conservative (apex pushed, angle shrunk by 1e-5 rad, cos θ' raised by
// 2e-6) and why they suffice: docs/correctness.md, "Anchored cones are conservative".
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
