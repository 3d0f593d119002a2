// silclip — the side of a point against a closed mesh, exactly (see exact_side.h).
#include "hull/exact_side.h"

#include <algorithm>
#include <cmath>

#include "geom/splitmix64.h"

namespace silclip::nesting {

// Is X (in face f's plane) in the closed triangle f? strict: in its relative interior.
bool in_closed_face(const Mesh& m, std::uint32_t f, const double* v, const double* r, bool* strict) {
  const std::uint32_t* t = m.face(f);
  const double *A = m.p(t[0]), *B = m.p(t[1]), *C = m.p(t[2]);
  // A coordinate plane onto which the face projects one-to-one (exists: f is not degenerate).
  int orientation = 0;
  const int axis = projection_axis(A, B, C, &orientation);
  if (axis < 0) return false;
  const double* e[4] = {A, B, C, A};
  bool all_strict = true;
  for (int k = 0; k < 3; ++k) {
    int s = orient2d_projected(e[k], e[k + 1], v, axis);
    if (s == 0 && r) s = orient2d_projected(e[k], e[k + 1], r, axis);
    if (s * orientation < 0) return false;
    if (s == 0) all_strict = false;
  }
  if (strict) *strict = all_strict;
  return true;
}

// The side of X = v + ε(r − v) (or of v itself, r null) against closed mesh m, exactly: on the
// surface, or its winding number as the signed count of crossings of the segment from X to a
// point F just outside the box of all faces in a random direction (every sign exact; a new
// direction when the segment grazes an edge or lies in a face's plane).
Classification classify(const Mesh& m, const double* v, const double* r, std::uint64_t seed) {
  Classification out;
  bool on = false;
  m.hierarchy.query_box(v, v, [&](std::uint32_t f) {
    if (m.degenerate[f]) return true;
    if (m.side(f, v) != 0 || (r && m.side(f, r) != 0)) return true;
    if (in_closed_face(m, f, v, r)) on = true;
    return !on;
  });
  if (on) {
    out.on_surface = true;
    return out;
  }
  if (m.hierarchy.empty() || m.hierarchy.diagonal() == 0) return out;  // winding 0
  const FaceBvh::Node& root = m.hierarchy.root();
  for (int k = 0; k < 3; ++k)  // outside the box of every face: winding 0, and so is X
    if (v[k] < root.lo()[k] || v[k] > root.hi()[k]) return out;
  std::uint64_t state = seed * 0x2545F4914F6CDD1Dull + 0x1234567ull;
  for (int attempt = 0; attempt < 32; ++attempt) {
    double dir[3], len2;
    do {
      for (double& x : dir) x = 2 * splitmix64_uniform01(state) - 1;
      len2 = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
    } while (len2 < 0.01 || len2 > 1);
    const double len = std::sqrt(len2);
    for (double& x : dir) x /= len;
    // F: just beyond where the ray leaves the box (a short segment visits few nodes), and
    // strictly outside it, so that no face contains F and F's winding number is 0.
    double exit = INFINITY;
    for (int k = 0; k < 3; ++k)
      if (dir[k] != 0) exit = std::min(exit, ((dir[k] > 0 ? root.hi()[k] : root.lo()[k]) - v[k]) / dir[k]);
    double F[3];
    for (double pad = 1e-3 * m.hierarchy.diagonal();; pad *= 2) {
      bool beyond = false;
      for (int k = 0; k < 3; ++k) {
        F[k] = v[k] + (exit + pad) * dir[k];
        beyond = beyond || F[k] < root.lo()[k] || F[k] > root.hi()[k];
      }
      if (beyond) break;
    }
    bool graze = false;
    int winding = 0;
    m.hierarchy.query_segment(v, F, [&](std::uint32_t f) {
      if (m.degenerate[f]) return true;
      int s = m.side(f, v);
      if (s == 0 && r) s = m.side(f, r);
      const int sF = m.side(f, F);
      if (s == 0) {  // X in the plane, not on the face: only a segment in the plane can touch
        graze = sF == 0;
        return !graze;
      }
      if (sF == 0 || sF == s) return true;  // F is outside every face's box: not on f
      const std::uint32_t* t = m.face(f);
      const double* e[4] = {m.p(t[0]), m.p(t[1]), m.p(t[2]), m.p(t[0])};
      int pos = 0, neg = 0, zero = 0;
      for (int k = 0; k < 3; ++k) {
        int g = orient3d(v, F, e[k], e[k + 1]);
        if (g == 0 && r) g = orient3d(r, F, e[k], e[k + 1]);
        (g > 0 ? pos : g < 0 ? neg : zero)++;
      }
      if (pos && neg) return true;  // the line misses the triangle
      if (zero) {
        graze = true;
        return false;
      }
      winding += s < 0 ? 1 : -1;  // leaving through f from its inner side: X is one deeper
      return true;
    });
    if (!graze) {
      out.winding = winding;
      return out;
    }
  }
  out.resolved = false;
  return out;
}

std::int32_t contact(const Mesh& m, const double* v) {
  std::int32_t found = kNone;
  m.hierarchy.query_box(v, v, [&](std::uint32_t f) {
    if (m.degenerate[f] || m.side(f, v) != 0) return true;
    bool strict = false;
    if (!in_closed_face(m, f, v, nullptr, &strict)) return true;
    if (found == kNone && strict) {
      found = static_cast<std::int32_t>(f);
      return true;
    }
    found = kBoundary;
    return false;
  });
  return found;
}

}  // namespace silclip::nesting
