// Tests for geom/surface_pick.h (the viewer's click on a surface) and
// silhouette/forest_edge_owner.h (the forest node holding the picked edge).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/surface_pick.h"
#include "mesh/builtin_models.h"
#include "render/orbit_camera.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_edge_owner.h"

using namespace silclip;

namespace {

// The face drawn at window point (x, y) found without any ray: every face projected to the
// window with the camera's matrices, the point tested against each projected triangle in 2D,
// the nearest by interpolated NDC depth (affine in the window) kept. Returns kNone where no
// face covers the point, and sets *ambiguous when the winner's 2D barycentrics are within
// 1e-6 of its edges or a second face is within 1e-9 in depth (an edge pixel: either is right).
std::uint32_t face_by_projection(const RawMesh& m, const OrbitCamera& cam, double w, double h, double x, double y,
                                 bool* ambiguous) {
  const glm::dmat4 pv = projection_matrix(cam, w / h) * view_matrix(cam);
  std::uint32_t best = SurfaceHit::kNone;
  double best_z = std::numeric_limits<double>::infinity(), second_z = best_z, best_margin = 0;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    double sx[3], sy[3], sz[3];
    bool behind = false;
    for (int k = 0; k < 3; ++k) {
      const double* p = &m.positions[3 * std::size_t{m.triangles[3 * f + k]}];
      const glm::dvec4 c = pv * glm::dvec4(p[0], p[1], p[2], 1.0);
      behind = behind || c.w <= 0;
      sx[k] = (c.x / c.w + 1) * 0.5 * w;
      sy[k] = (1 - c.y / c.w) * 0.5 * h;
      sz[k] = c.z / c.w;
    }
    if (behind) continue;
    const double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
    if (area == 0) continue;
    const double l1 = ((x - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (y - sy[0])) / area;
    const double l2 = ((sx[1] - sx[0]) * (y - sy[0]) - (x - sx[0]) * (sy[1] - sy[0])) / area;
    const double l0 = 1 - l1 - l2;
    const double margin = std::min({l0, l1, l2});
    if (margin < -1e-6) continue;
    const double z = l0 * sz[0] + l1 * sz[1] + l2 * sz[2];
    if (z < best_z) {
      second_z = best_z, best_z = z, best = static_cast<std::uint32_t>(f), best_margin = margin;
    } else if (z < second_z) {
      second_z = z;
    }
  }
  *ambiguous = best != SurfaceHit::kNone && (best_margin < 1e-6 || second_z - best_z < 1e-9);
  return best;
}

}  // namespace

TEST(SurfacePick, APixelPicksTheFaceDrawnThereOnTheSphere) {
  const RawMesh m = make_builtin_model("builtin:sphere?level=4");  // 5,120 faces
  SurfacePicker pick(m.positions, m.triangles);
  ASSERT_EQ(pick.face_count(), m.face_count());
  for (bool free : {false, true}) {
    OrbitCamera cam;
    reset_camera(cam, {-1, -1, -1}, {1, 1, 1}, 320.0 / 240.0);
    set_free_orbit(cam, free);
    if (free) orbit(cam, 0.7, 2.1);  // over the pole, rolled
    std::size_t checked = 0, background = 0;
    for (int py = 3; py < 240; py += 9)
      for (int px = 5; px < 320; px += 11) {
        const double x = px + 0.5, y = py + 0.5;
        bool ambiguous = false;
        const std::uint32_t expected = face_by_projection(m, cam, 320, 240, x, y, &ambiguous);
        if (ambiguous) continue;
        glm::dvec3 o, d;
        pixel_ray(cam, 320, 240, x, y, &o, &d);
        const double od[3] = {o.x, o.y, o.z}, dd[3] = {d.x, d.y, d.z};
        const SurfaceHit hit = pick.cast(od, dd);
        ASSERT_EQ(hit.face, expected) << "pixel " << px << "," << py;
        if (!hit.hit()) {
          ++background;
          continue;
        }
        ++checked;
        // The point lies on the unit-ish sphere's face, along the ray.
        const glm::dvec3 p(hit.point[0], hit.point[1], hit.point[2]);
        EXPECT_NEAR(glm::length(glm::cross(p - o, glm::normalize(d))), 0.0, 1e-9);
        EXPECT_NEAR(pick.distance(hit.point), 0.0, 1e-12);
      }
    EXPECT_GT(checked, 100u);
    EXPECT_GT(background, 50u);
  }
}

TEST(SurfacePick, NearestCornerEdgeAndDistanceToTheOtherSurface) {
  const RawMesh m = make_builtin_model("builtin:sphere?level=2");
  SurfacePicker pick(m.positions, m.triangles);
  // Face 7's corner 1, nudged inside the face: its nearest corner, and an edge through it.
  const std::uint32_t* f = &m.triangles[21];
  double p[3];
  for (int k = 0; k < 3; ++k)
    p[k] = 0.9 * m.positions[3 * f[1] + k] + 0.06 * m.positions[3 * f[0] + k] + 0.04 * m.positions[3 * f[2] + k];
  const FaceFeatures ff = pick.features(7, p);
  EXPECT_EQ(ff.vertex, f[1]);
  EXPECT_TRUE(ff.edge[0] == f[1] || ff.edge[1] == f[1]);
  EXPECT_TRUE((ff.edge[0] == f[0] || ff.edge[1] == f[0]));  // 0.06 > 0.04: the edge to corner 0
  EXPECT_LT(ff.edge_distance, ff.vertex_distance);
  // A point 0.5 outside the sphere (radius 1, faces a little inside): distance about 0.5.
  const double q[3] = {0.0, 1.5, 0.0};
  double nearest[3];
  std::uint32_t face = 0;
  const double dist = pick.distance(q, nearest, &face);
  EXPECT_GE(dist, 0.5 - 1e-12);
  EXPECT_LT(dist, 0.56);
  EXPECT_LT(face, m.face_count());
  EXPECT_NEAR(std::hypot(nearest[0] - q[0], nearest[1] - q[1], nearest[2] - q[2]), dist, 1e-12);
  // Rays that meet nothing, or make no sense, pick nothing.
  const double away[3] = {0, 0, 5}, out[3] = {0, 0, 1}, zero[3] = {0, 0, 0}, nan3[3] = {std::nan(""), 0, 0};
  EXPECT_FALSE(pick.cast(away, out).hit());
  EXPECT_FALSE(pick.cast(away, zero).hit());
  EXPECT_FALSE(pick.cast(nan3, out).hit());
  SurfacePicker empty;
  EXPECT_FALSE(empty.cast(away, out).hit());
  EXPECT_TRUE(std::isinf(empty.distance(q)));
}

TEST(ForestEdgeOwner, EveryEdgeIsFoundInTheNodeThatHoldsIt) {
  const RawMesh m = make_builtin_model("builtin:sphere?level=3");
  const SilhouetteMesh sm = make_silhouette_mesh(m);
  const FlatForest forest = flatten_forest(sm, build_silhouette_forest(sm));
  const ForestEdgeOwner owner(forest);
  ASSERT_EQ(owner.edge_count(), sm.edge_count());
  for (std::size_t e = 0; e < sm.edge_count(); ++e) {
    const std::uint32_t a = sm.edge_vertices[2 * e], b = sm.edge_vertices[2 * e + 1];
    const long long u = owner.node_of(b, a);  // either direction
    ASSERT_GE(u, 0);
    ASSERT_EQ(owner.node_of(a, b), u);
    // The node's own lanes hold it.
    const StreamNode& n = forest.node_at(static_cast<std::size_t>(u));
    bool found = false;
    for (std::uint32_t k = 0; k < n.edge_count && !found; ++k) {
      const std::size_t lane = std::size_t{n.first_edge} + k;
      const std::uint32_t s = forest.edge_vertices[2 * lane], t = forest.edge_vertices[2 * lane + 1];
      found = (s == a && t == b) || (s == b && t == a);
    }
    EXPECT_TRUE(found) << "edge " << e;
  }
  // Two vertices that share no edge: no node.
  EXPECT_EQ(owner.node_of(0, 0), -1);
  EXPECT_EQ(owner.node_of(0, static_cast<std::uint32_t>(m.vertex_count() + 5)), -1);
}
