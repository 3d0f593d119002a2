// silclip — object-space normals to glTF's tangent space (see tangent_space_map.h).
#include "bake/tangent_space_map.h"

#include <cmath>
#include <stdexcept>

namespace silclip {

namespace {

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline void cross3(const double* a, const double* b, double* c) {
  c[0] = a[1] * b[2] - a[2] * b[1], c[1] = a[2] * b[0] - a[0] * b[2], c[2] = a[0] * b[1] - a[1] * b[0];
}
inline bool normalise(double* v) {
  const double len = std::sqrt(dot3(v, v));
  if (!(len > 0) || !std::isfinite(len)) return false;
  for (int k = 0; k < 3; ++k) v[k] /= len;
  return true;
}

inline std::uint8_t unorm8(double x) {
  const double c = x < 0 ? 0 : (x > 1 ? 1 : x);
  return static_cast<std::uint8_t>(std::lround(c * 255.0));
}

}  // namespace

FaceTangentFrames face_tangent_frames(const RawMesh& coarse, const AtlasLayout& layout) {
  const std::size_t nf = coarse.face_count();
  if (layout.face_count() != nf) throw std::invalid_argument("tangent frames: the layout is for another mesh");
  FaceTangentFrames fr;
  fr.normal.resize(3 * nf);
  fr.tangent.resize(4 * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    double p[3][3], uv[3][2];
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = coarse.triangles[3 * f + c];
      for (int k = 0; k < 3; ++k) p[c][k] = coarse.positions[3 * v + k];
      for (int k = 0; k < 2; ++k) uv[c][k] = layout.corners_uv[6 * f + 2 * c + k];
    }
    double e1[3], e2[3], n[3], t[3], b[3];
    for (int k = 0; k < 3; ++k) e1[k] = p[1][k] - p[0][k], e2[k] = p[2][k] - p[0][k];
    const double du1 = uv[1][0] - uv[0][0], dv1 = uv[1][1] - uv[0][1];
    const double du2 = uv[2][0] - uv[0][0], dv2 = uv[2][1] - uv[0][1];
    const double det = du1 * dv2 - du2 * dv1;
    cross3(e1, e2, n);
    const bool has_normal = normalise(n);
    bool ok = has_normal && det != 0;
    if (ok) {
      // The affine map's derivatives: P(u, v) = P0 + dP/du·(u − u0) + dP/dv·(v − v0).
      for (int k = 0; k < 3; ++k) t[k] = (e1[k] * dv2 - e2[k] * dv1) / det, b[k] = (e2[k] * du1 - e1[k] * du2) / det;
      const double tn = dot3(t, n);
      for (int k = 0; k < 3; ++k) t[k] -= tn * n[k];
      ok = normalise(t);
    }
    double w = 1;
    if (ok) {
      double nt[3];
      cross3(n, t, nt);
      w = dot3(nt, b) > 0 ? -1.0 : 1.0;  // B = cross(N, T)·w along −dP/dv
    } else {
      // A degenerate face: any orthonormal frame (such a face owns texels nobody sees).
      if (!has_normal) n[0] = 0, n[1] = 0, n[2] = 1;
      const double a[3] = {std::fabs(n[0]) < 0.9 ? 1.0 : 0.0, std::fabs(n[0]) < 0.9 ? 0.0 : 1.0, 0.0};
      cross3(a, n, t);
      normalise(t);
    }
    for (int k = 0; k < 3; ++k) fr.normal[3 * f + k] = static_cast<float>(n[k]), fr.tangent[4 * f + k] = static_cast<float>(t[k]);
    fr.tangent[4 * f + 3] = static_cast<float>(w);
  }
  return fr;
}

std::vector<std::uint8_t> tangent_space_normal_map(const AtlasLayout& layout, const std::vector<float>& normals,
                                                   const FaceTangentFrames& frames) {
  const std::size_t W = static_cast<std::size_t>(layout.width), H = static_cast<std::size_t>(layout.height);
  if (normals.size() != 3 * W * H) throw std::invalid_argument("tangent-space map: normals are not 3 per texel");
  if (frames.normal.size() != 3 * layout.face_count()) throw std::invalid_argument("tangent-space map: frames for another mesh");
  std::vector<std::uint8_t> map(4 * W * H);
  for (std::size_t i = 0; i < W * H; ++i) map[4 * i] = 128, map[4 * i + 1] = 128, map[4 * i + 2] = 255, map[4 * i + 3] = 255;
  for (const TexelSample& s : texel_samples(layout)) {
    const std::size_t px = static_cast<std::size_t>(s.y) * W + s.x;
    double n[3] = {normals[3 * px], normals[3 * px + 1], normals[3 * px + 2]};
    if (!normalise(n)) continue;  // the bake found nothing there
    const float* N = &frames.normal[3 * s.face];
    const float* T = &frames.tangent[4 * s.face];
    const double nd[3] = {N[0], N[1], N[2]}, td[3] = {T[0], T[1], T[2]};
    double b[3];
    cross3(nd, td, b);
    for (double& x : b) x *= T[3];
    const double c[3] = {dot3(n, td), dot3(n, b), dot3(n, nd)};
    for (int k = 0; k < 3; ++k) map[4 * px + k] = unorm8(0.5 * c[k] + 0.5);
  }
  return map;
}

}  // namespace silclip
