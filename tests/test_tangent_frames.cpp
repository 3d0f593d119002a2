// Tests of bake/tangent_space_map's face frames against two derivations written here:
//  - MikkTSpace's, per triangle, on flat per-face corners as the export writes them (no corner is
//    shared, so MikkTSpace's averaging has one triangle to average): T = dP/du made orthogonal to
//    the face normal and unit, w the sign of the bitangent dP/dv' against cross(N, T), where
//    v' = 1 − v is the image's upward axis, the uv a MikkTSpace tool sees before a glTF exporter
//    flips v. The export's frames must equal it (T to float precision, w exactly).
//  - three.js's when a primitive has no TANGENT (r160, getTangentFrame in normalmap_pars_fragment:
//    the screen-space derivative frame). Per face, where the derivatives are exact, it is
//    T' = ∇u, B' = ∇v (the gradients of u and v along the face), both divided by the larger of
//    their lengths, not made orthogonal; GLTFLoader negates the map's y for such a primitive, so
//    the viewer shades with n' = normalize(x·T' − y·B' + z·N). It agrees with the exported frame in
//    handedness always, and reconstructs the normal exactly only where the tile is similar to the
//    face.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bake/atlas_layout.h"
#include "bake/tangent_space_map.h"
#include "hull/progressive_hull.h"
#include "mesh/builtin_models.h"
#include "mesh/load_mesh.h"

using namespace silclip;

namespace {

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }
V3 unit(V3 a) { return (1 / norm(a)) * a; }
double angle_deg(V3 a, V3 b) { return std::acos(std::clamp(dot(unit(a), unit(b)), -1.0, 1.0)) * 180 / M_PI; }

struct Face {
  V3 p[3];
  double u[3], v[3];
};

Face face_of(const RawMesh& m, const AtlasLayout& L, std::size_t f) {
  Face r;
  for (int c = 0; c < 3; ++c) {
    const double* q = &m.positions[3 * m.triangles[3 * f + c]];
    r.p[c] = {q[0], q[1], q[2]};
    r.u[c] = L.corners_uv[6 * f + 2 * c];
    r.v[c] = L.corners_uv[6 * f + 2 * c + 1];
  }
  return r;
}

struct Frame {
  V3 n, t;
  double w = 0;
};

// MikkTSpace's per-triangle frame in the upward uv (u, 1 − v).
Frame mikktspace_frame(const Face& F) {
  const V3 e1 = F.p[1] - F.p[0], e2 = F.p[2] - F.p[0];
  const double s1 = F.u[1] - F.u[0], s2 = F.u[2] - F.u[0];
  const double t1 = (1 - F.v[1]) - (1 - F.v[0]), t2 = (1 - F.v[2]) - (1 - F.v[0]);
  const double r = 1 / (s1 * t2 - s2 * t1);
  const V3 sdir = r * (t2 * e1 - t1 * e2);  // dP/du
  const V3 tdir = r * (s1 * e2 - s2 * e1);  // dP/dv'
  Frame fr;
  fr.n = unit(cross(e1, e2));
  fr.t = unit(sdir - dot(sdir, fr.n) * fr.n);
  fr.w = dot(cross(fr.n, fr.t), tdir) < 0 ? -1 : 1;
  return fr;
}

// The surface gradient of the affine function with values a[0..2] at the face's corners.
V3 gradient(const Face& F, const double* a) {
  const V3 e1 = F.p[1] - F.p[0], e2 = F.p[2] - F.p[0];
  const V3 n = cross(e1, e2);  // |n| = twice the area
  // ∇a = ((a1 − a0)·cross(e2, n) + (a2 − a0)·cross(n, e1)) / |n|²: then ∇a·e1 = a1 − a0, ∇a·e2 = a2 − a0.
  return (1 / dot(n, n)) * ((a[1] - a[0]) * cross(e2, n) + (a[2] - a[0]) * cross(n, e1));
}

// three.js's derivative frame and its reconstruction of the texel (x, y, z).
V3 threejs_normal(const Face& F, const V3& n, double x, double y, double z) {
  V3 tu = gradient(F, F.u), bv = gradient(F, F.v);
  const double s = 1 / std::sqrt(std::max(dot(tu, tu), dot(bv, bv)));
  tu = s * tu, bv = s * bv;
  return unit(x * tu + (-y) * bv + z * n);
}

// The texel the export writes for the unit normal m with the frame (N, T, w).
void texel(const float* N, const float* T, const V3& m, double* c) {
  const V3 n{N[0], N[1], N[2]}, t{T[0], T[1], T[2]};
  const V3 b = T[3] * cross(n, t);
  c[0] = dot(m, t), c[1] = dot(m, b), c[2] = dot(m, n);
}

RawMesh sphere_hull(std::size_t faces) {
  LoadOptions lo;
  lo.require_closed = true;
  return outer_hull_mesh(load_mesh("builtin:sphere", lo).mesh, faces);
}

RawMesh one_triangle(V3 a, V3 b, V3 c) {
  RawMesh m;
  m.positions = {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z};
  m.triangles = {0, 1, 2};
  return m;
}

// x → −x with each face's winding reversed (corners 1 and 2 swapped): the mirror image, still
// counter-clockwise from outside.
RawMesh mirrored(RawMesh m) {
  for (std::size_t v = 0; v < m.vertex_count(); ++v) m.positions[3 * v] = -m.positions[3 * v];
  for (std::size_t f = 0; f < m.face_count(); ++f) std::swap(m.triangles[3 * f + 1], m.triangles[3 * f + 2]);
  return m;
}

void expect_equals_mikktspace(const RawMesh& m, const AtlasLayout& L) {
  const FaceTangentFrames fr = face_tangent_frames(m, L);
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const Frame ref = mikktspace_frame(face_of(m, L, f));
    const float* N = &fr.normal[3 * f];
    const float* T = &fr.tangent[4 * f];
    EXPECT_LT(norm(V3{N[0], N[1], N[2]} - ref.n), 1e-6) << "face " << f;
    EXPECT_LT(norm(V3{T[0], T[1], T[2]} - ref.t), 1e-6) << "face " << f;
    EXPECT_EQ(T[3], ref.w) << "face " << f;
  }
}

// Unit normals spread over the hemisphere around n (the ones a normal map holds).
std::vector<V3> hemisphere(const V3& n) {
  const V3 a = std::fabs(n.x) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
  const V3 e1 = unit(cross(a, n)), e2 = cross(n, e1);
  std::vector<V3> out;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j < 12; ++j) {
      const double th = i * (75.0 / 6) * M_PI / 180, ph = j * M_PI / 6;
      out.push_back(std::cos(th) * n + std::sin(th) * (std::cos(ph) * e1 + std::sin(ph) * e2));
    }
  return out;
}

// The largest angle between a normal and three.js's reconstruction of its texel on face f.
double worst_threejs_error(const RawMesh& m, const AtlasLayout& L, const FaceTangentFrames& fr, std::size_t f) {
  const Face F = face_of(m, L, f);
  const V3 n{fr.normal[3 * f], fr.normal[3 * f + 1], fr.normal[3 * f + 2]};
  double worst = 0;
  for (const V3& want : hemisphere(n)) {
    double c[3];
    texel(&fr.normal[3 * f], &fr.tangent[4 * f], want, c);
    worst = std::max(worst, angle_deg(threejs_normal(F, n, c[0], c[1], c[2]), want));
  }
  return worst;
}

}  // namespace

TEST(TangentFrames, ASkewedTriangleEqualsMikkTSpace) {
  const AtlasLayout L = build_atlas_layout(1, 64);
  expect_equals_mikktspace(one_triangle({0, 0, 0}, {3, 0.5, 0.2}, {2.5, 1, -0.3}), L);
  expect_equals_mikktspace(one_triangle({1, 2, 3}, {0.2, 2.1, 3.3}, {1.4, 2.2, 1.9}), L);
}

TEST(TangentFrames, TheSphereHullEqualsMikkTSpace) {
  const RawMesh hull = sphere_hull(200);
  expect_equals_mikktspace(hull, build_atlas_layout(hull.face_count(), 128));
}

TEST(TangentFrames, MirroredGeometryAndAMirroredAtlasEqualMikkTSpace) {
  const RawMesh hull = sphere_hull(200);
  const AtlasLayout L = build_atlas_layout(hull.face_count(), 128);
  const RawMesh mirror = mirrored(hull);
  expect_equals_mikktspace(mirror, L);
  // The atlas mirrored left to right (u → 1 − u): every face's handedness flips.
  AtlasLayout flipped = L;
  for (std::size_t i = 0; i < flipped.corners_uv.size(); i += 2) flipped.corners_uv[i] = 1 - flipped.corners_uv[i];
  expect_equals_mikktspace(hull, flipped);
  const FaceTangentFrames a = face_tangent_frames(hull, L), b = face_tangent_frames(hull, flipped);
  for (std::size_t f = 0; f < hull.face_count(); ++f) EXPECT_EQ(a.tangent[4 * f + 3], -b.tangent[4 * f + 3]) << "face " << f;
}

TEST(TangentFrames, ThreejsDerivativeFrameIsExactOnATileSimilarToItsFace) {
  // Right isosceles faces with the right angle at corner 0, like their tiles, in a rotated
  // plane; as built, and with the tile mirrored (corners 1 and 2 swapped).
  const V3 a = unit({1, 2, 0.5}), b = unit(cross(a, {0.3, -0.2, 1}));
  for (const bool mirror : {false, true}) {
    const RawMesh tri = one_triangle({1, 1, 1}, V3{1, 1, 1} + 2.0 * a, V3{1, 1, 1} + 2.0 * (mirror ? -1.0 : 1.0) * b);
    const AtlasLayout L = build_atlas_layout(1, 64);
    const FaceTangentFrames fr = face_tangent_frames(tri, L);
    // Degrees; the frame is stored in float.
    EXPECT_LT(worst_threejs_error(tri, L, fr, 0), 1e-4) << (mirror ? "mirrored" : "as built");
  }
}

TEST(TangentFrames, ThreejsDerivativeFrameAgreesInHandednessOnlyOnSkewedTiles) {
  // The sphere hull's faces are far from right isosceles: on their tiles the affine map skews,
  // ∇u is not along dP/du, ∇u and ∇v are not orthogonal, nor of one length.
  const RawMesh hull = sphere_hull(200);
  const AtlasLayout L = build_atlas_layout(hull.face_count(), 128);
  const FaceTangentFrames fr = face_tangent_frames(hull, L);
  double worst = 0;
  std::size_t off_by_a_degree = 0;
  for (std::size_t f = 0; f < hull.face_count(); ++f) {
    const Face F = face_of(hull, L, f);
    const V3 n{fr.normal[3 * f], fr.normal[3 * f + 1], fr.normal[3 * f + 2]};
    const V3 t{fr.tangent[4 * f], fr.tangent[4 * f + 1], fr.tangent[4 * f + 2]};
    const V3 bt = fr.tangent[4 * f + 3] * cross(n, t);
    // Handedness: three.js's (∇u, −∇v, N) turns the same way as the exported (T, B, N), and each
    // axis points within 90° of its counterpart.
    const V3 tu = gradient(F, F.u), bv = -1.0 * gradient(F, F.v);
    EXPECT_GT(dot(cross(tu, bv), n) * dot(cross(t, bt), n), 0) << "face " << f;
    EXPECT_GT(dot(tu, t), 0) << "face " << f;
    EXPECT_GT(dot(bv, bt), 0) << "face " << f;
    const double e = worst_threejs_error(hull, L, fr, f);
    worst = std::max(worst, e);
    off_by_a_degree += e > 1;
  }
  // ...but not the normal: most faces reconstruct some normals more than a degree off, and the
  // worst by many degrees.
  EXPECT_GT(off_by_a_degree, hull.face_count() / 2);
  EXPECT_GT(worst, 10);
  std::printf("three.js's derivative frame on the 200-face sphere hull: %zu of %zu faces off by > 1°, worst %.1f°\n",
              off_by_a_degree, hull.face_count(), worst);
}
