// Contours of a culled silhouette: closed off screen, the winding restored — on every pixel of
// the picture the closed loops plus the offset wind as the full silhouette does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geom/face_bvh.h"
#include "geom/ray_crossings.h"
#include "mesh/builtin_models.h"
#include "mesh/load_mesh.h"
#include "silhouette/brute_force.h"
#include "silhouette/silhouette_mesh.h"
#include "stencil/contours.h"
#include "stencil/culled_contours.h"
#include "test_support.h"

namespace {

using namespace silclip;

struct Model {
  RawMesh mesh;
  SilhouetteMesh sm;
  FaceBvh bvh;
};

Model prepare(RawMesh mesh) {
  Model m;
  m.mesh = std::move(mesh);
  m.sm = make_silhouette_mesh(m.mesh);
  m.bvh.build(m.mesh.positions.data(), m.mesh.triangles.data(), m.mesh.face_count());
  return m;
}

// The full silhouette's winding about a line of sight: front-facing faces crossed, out to
// beyond the bounding sphere.
ReferenceWinding crossings_of(const Model& m) {
  return [&m](const double e[3], const double dir[3], int* w) {
    const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    double to_centre = 0;
    for (int k = 0; k < 3; ++k) to_centre += (m.sm.centre[k] - e[k]) * (m.sm.centre[k] - e[k]);
    const double reach = std::sqrt(to_centre) + 2 * m.sm.radius;
    const double f[3] = {e[0] + dir[0] / n * reach, e[1] + dir[1] / n * reach, e[2] + dir[2] / n * reach};
    const RayCrossings c = ray_crossings(m.bvh, m.mesh, e, f);
    if (c.degenerate) return false;
    *w = c.front;
    return true;
  };
}

struct Checked {
  std::size_t views = 0, culled_views = 0, open_views = 0, offset_views = 0, refused = 0;
};

// Random close-ups: the eye at 1.5–4 R from the centre, looking at a random vertex with a narrow
// field of view; edges outside one side plane of the screen are culled (a subset of what the
// frustum test culls). At a grid of picture points, closed loops + k wind as the full contours.
Checked check_closeups(const Model& m, int views, std::uint64_t seed) {
  Checked out;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  BruteForceSilhouette brute(m.sm);
  std::vector<std::uint64_t> all(m.sm.edge_count());
  const double* P = m.mesh.positions.data();
  for (int v = 0; v < views; ++v) {
    double dir[3];
    do {
      for (double& d : dir) d = 2 * u(rng) - 1;
    } while (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2] > 1 || dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2] < 1e-3);
    const double dn = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    const double dist = (1.5 + 2.5 * u(rng)) * m.sm.radius;
    double eye[3], target[3];
    const std::size_t t = static_cast<std::size_t>(u(rng) * m.mesh.vertex_count()) % m.mesh.vertex_count();
    for (int k = 0; k < 3; ++k) eye[k] = m.sm.centre[k] + dir[k] / dn * dist, target[k] = P[3 * t + k];
    const double up[3] = {0, 1, 0};
    const double fov = 5 + 40 * u(rng), aspect = 0.5 + 1.5 * u(rng);
    const ScreenView view = make_screen_view(eye, target, up, fov, aspect, 1e-3 * m.sm.radius);
    // Every vertex in front (the full contours' projected winding is the reference).
    bool in_front = true;
    for (std::size_t i = 0; i < m.mesh.vertex_count() && in_front; ++i) {
      double z = 0;
      for (int k = 0; k < 3; ++k) z += (P[3 * i + k] - eye[k]) * view.forward[k];
      in_front = z > 1e-2 * m.sm.radius;
    }
    if (!in_front) continue;
    float le[3];
    eye_to_local(m.sm, eye, le);
    const std::size_t n = brute.extract(le, all.data());
    // Cull: both endpoints outside one of the four side planes.
    auto outside = [&](std::uint32_t a, std::uint32_t b) {
      double q[2][2];
      for (int s = 0; s < 2; ++s) {
        const std::uint32_t id = s == 0 ? a : b;
        double d[3];
        for (int k = 0; k < 3; ++k) d[k] = P[3 * std::size_t{id} + k] - eye[k];
        const double z = d[0] * view.forward[0] + d[1] * view.forward[1] + d[2] * view.forward[2];
        q[s][0] = (d[0] * view.right[0] + d[1] * view.right[1] + d[2] * view.right[2]) / (z * view.tan_half_x);
        q[s][1] = (d[0] * view.up[0] + d[1] * view.up[1] + d[2] * view.up[2]) / (z * view.tan_half_y);
      }
      return (q[0][0] > 1 && q[1][0] > 1) || (q[0][0] < -1 && q[1][0] < -1) || (q[0][1] > 1 && q[1][1] > 1) ||
             (q[0][1] < -1 && q[1][1] < -1);
    };
    std::vector<std::uint64_t> kept;
    for (std::size_t i = 0; i < n; ++i)
      if (!outside(directed_source(all[i]), directed_target(all[i]))) kept.push_back(all[i]);
    const CulledContours cc = close_culled_contours(kept.data(), kept.size(), P, view, crossings_of(m));
    if (!cc.ok) {
      ++out.refused;
      continue;
    }
    ++out.views;
    if (kept.size() < n) ++out.culled_views;
    if (cc.open_ends > 0) ++out.open_views;
    if (cc.winding_offset != 0) ++out.offset_views;
    const Contours full = build_contours(all.data(), n);
    int mismatches = 0, decided = 0;
    for (int i = 0; i < 21; ++i)
      for (int j = 0; j < 21; ++j) {
        const double q[2] = {-0.99 + 0.099 * i, -0.99 + 0.099 * j};
        int wf = 0, wc = 0;
        if (!projected_winding(full, P, view, q, 1e-9, &wf)) continue;
        if (!projected_winding(cc.loops, cc.positions.data(), view, q, 1e-9, &wc)) continue;
        ++decided;
        if (wc + cc.winding_offset != wf) ++mismatches;
      }
    EXPECT_EQ(mismatches, 0) << "view " << v << ": " << kept.size() << " of " << n << " edges kept, "
                             << cc.open_ends << " open ends, k = " << cc.winding_offset;
    EXPECT_GT(decided, 400) << v;
  }
  return out;
}

TEST(CulledContours, WindAsTheFullSilhouetteOnEveryPixelOfCloseUps) {
  for (const char* name : {"builtin:sphere?level=4", "builtin:knot?along=300&around=24", "builtin:holes3?level=2"}) {
    const Model m = prepare(make_builtin_model(name));
    const Checked c = check_closeups(m, 150, 7);
    SCOPED_TRACE(name);
    EXPECT_GT(c.views, 60u);
    EXPECT_GT(c.open_views, 20u);    // the closing paths were exercised
    EXPECT_GT(c.offset_views, 5u);   // and so was the winding offset
    EXPECT_LT(c.refused, c.views / 4 + 1);
  }
}

TEST(CulledContours, WindAsTheFullSilhouetteOnTheBunny) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  LoadOptions lo;
  lo.close_holes = true;
  lo.require_closed = true;
  const Model m = prepare(load_mesh(bunny, lo).mesh);
  const Checked c = check_closeups(m, 60, 11);
  EXPECT_GT(c.views, 20u);
  EXPECT_GT(c.open_views, 10u);
}

// The crossing count is the silhouette's winding: on a sphere seen from outside, 1 inside the
// outline and 0 beyond it; through a torus' hole 0, through its tube 1 (holes3 from above).
TEST(CulledContours, CrossingsCountTheFrontFacesALineOfSightMeets) {
  const Model s = prepare(make_icosphere(3));
  const double e[3] = {0.01, 0.02, 5};
  const double through[3] = {0.013, -0.021, -5}, beside[3] = {3.5, 0.3, -5};
  RayCrossings c = ray_crossings(s.bvh, s.mesh, e, through);
  EXPECT_FALSE(c.degenerate);
  EXPECT_EQ(c.front, 1);
  EXPECT_EQ(c.back, 1);
  c = ray_crossings(s.bvh, s.mesh, e, beside);
  EXPECT_EQ(c.front + c.back, 0);
  // Through a vertex: degenerate, never a wrong count.
  const double* v0 = s.mesh.positions.data();
  const double far[3] = {2 * v0[0], 2 * v0[1], 2 * v0[2]};
  const double origin_side[3] = {-2 * v0[0], -2 * v0[1], -2 * v0[2]};
  EXPECT_TRUE(ray_crossings(s.bvh, s.mesh, origin_side, far).degenerate);
}

// Nothing culled and the whole model in view: the loops are the contours, k = 0.
TEST(CulledContours, NothingCulledIsTheContoursThemselves) {
  const Model m = prepare(make_builtin_model("builtin:knot?along=200&around=16"));
  BruteForceSilhouette brute(m.sm);
  std::vector<std::uint64_t> all(m.sm.edge_count());
  const double eye[3] = {0.3, 0.5, 4}, target[3] = {0, 0, 0}, up[3] = {0, 1, 0};
  float le[3];
  eye_to_local(m.sm, eye, le);
  const std::size_t n = brute.extract(le, all.data());
  const ScreenView view = make_screen_view(eye, target, up, 40, 1.0, 0.01);
  const CulledContours cc = close_culled_contours(all.data(), n, m.mesh.positions.data(), view, crossings_of(m));
  ASSERT_TRUE(cc.ok) << cc.why;
  EXPECT_EQ(cc.open_ends, 0u);
  EXPECT_EQ(cc.winding_offset, 0);
  EXPECT_EQ(cc.loops.edge_count(), n);
  EXPECT_EQ(cc.positions.size(), 3 * cc.silhouette_vertices);
}

// Everything culled, the eye close to a sphere looking at its middle: no edge on screen, the
// whole picture inside the outline — k alone says so.
TEST(CulledContours, NoEdgeLeftAndThePictureInsideTheOutline) {
  const Model m = prepare(make_icosphere(4));
  const double eye[3] = {0, 0, 1.5}, target[3] = {0, 0, 0}, up[3] = {0, 1, 0};
  const ScreenView view = make_screen_view(eye, target, up, 10, 1.0, 0.01);
  const CulledContours cc = close_culled_contours(nullptr, 0, m.mesh.positions.data(), view, crossings_of(m));
  ASSERT_TRUE(cc.ok) << cc.why;
  EXPECT_EQ(cc.loops.loops(), 0u);
  EXPECT_EQ(cc.winding_offset, 1);
  // Looking away: 0.
  const double away[3] = {0, 0, 3};
  const CulledContours none = close_culled_contours(nullptr, 0, m.mesh.positions.data(),
                                                    make_screen_view(eye, away, up, 10, 1.0, 0.01), crossings_of(m));
  ASSERT_TRUE(none.ok) << none.why;
  EXPECT_EQ(none.winding_offset, 0);
}

// A vertex before the near plane: refused, so the caller extracts the whole silhouette.
TEST(CulledContours, AVertexBeforeTheNearPlaneIsRefused) {
  const Model m = prepare(make_icosphere(2));
  BruteForceSilhouette brute(m.sm);
  std::vector<std::uint64_t> all(m.sm.edge_count());
  const double eye[3] = {0, 0, 1.2}, target[3] = {0, 0, 0}, up[3] = {0, 1, 0};
  float le[3];
  eye_to_local(m.sm, eye, le);
  const std::size_t n = brute.extract(le, all.data());
  const CulledContours cc = close_culled_contours(all.data(), n, m.mesh.positions.data(),
                                                  make_screen_view(eye, target, up, 60, 1.0, 1.0), crossings_of(m));
  EXPECT_FALSE(cc.ok);
  EXPECT_NE(cc.why.find("near plane"), std::string::npos) << cc.why;
}

}  // namespace
