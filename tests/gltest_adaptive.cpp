// View-adaptive silhouette clipping on Mesa llvmpipe: the silhouette taken from an outer level
// of the progressive hull (SilhouetteSource), the coarse hull per instance (coarse_override),
// instances composited far to near (clear_colour = false), and the source's convex-hull
// fallback. Run under xvfb-run by ctest.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gl_test_context.h"
#include "hull/progressive_hull.h"
#include "mesh/builtin_models.h"
#include "mesh/mesh_measures.h"
#include "render/coverage_error.h"
#include "render/offscreen_target.h"
#include "render/silhouette_clipping.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "test_support.h"

using namespace silclip;

namespace {

bool gl_ready() { return silclip_test::gl_test_context_current(); }

struct Frame {
  std::vector<std::uint8_t> rgba;
  FrameStats stats;
};

Frame render(SilhouetteClippingScene& scene, RenderMode mode, const RenderCamera& cam, const FrameOptions& opt = {}) {
  OffscreenTarget t = create_offscreen_target(cam.width, cam.height);
  bind_offscreen_target(t);
  Frame f;
  f.stats = render_frame(scene, mode, cam, opt);
  glFinish();
  f.rgba = read_rgba(t);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  destroy_offscreen_target(t);
  return f;
}

struct ScopedScene : SilhouetteClippingScene {
  ScopedScene(const RawMesh& original, const RawMesh& hull) { create_scene(*this, original, hull); }
  ~ScopedScene() { destroy_scene(*this); }
  ScopedScene(const ScopedScene&) = delete;
  ScopedScene& operator=(const ScopedScene&) = delete;
};

// A mesh with its silhouette structures: what a SilhouetteSource points at.
struct SourceMesh {
  RawMesh mesh;
  SilhouetteMesh silhouette;
  FlatForest forest;
  explicit SourceMesh(RawMesh m) : mesh(std::move(m)) {
    silhouette = make_silhouette_mesh(mesh);
    forest = flatten_forest(silhouette, build_silhouette_forest(silhouette));
  }
  SilhouetteSource source() const { return {&silhouette, &forest, &mesh}; }
};

std::size_t covered(const std::vector<std::uint8_t>& rgba) {
  std::size_t n = 0;
  for (std::size_t i = 3; i < rgba.size(); i += 4) n += rgba[i] > 0;
  return n;
}

}  // namespace

// The original given as its own source: the same frame, pixel for pixel, in every clipped mode.
TEST(AdaptiveGl, TheOriginalAsItsOwnSourceIsTodaysFrame) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  const RawMesh m = make_builtin_model("builtin:knot");
  const RawMesh hull = outer_hull_mesh(m, 500);
  ScopedScene scene(m, hull);
  FrameOptions opt;
  opt.source = {&scene.silhouette_mesh, &scene.forest, &m};
  for (const RenderCamera& cam : three_fixed_eyes(m, 256, 224))
    for (RenderMode mode : {RenderMode::Clipped, RenderMode::ClippedAA, RenderMode::Stencil, RenderMode::Contours}) {
      const Frame today = render(scene, mode, cam);
      const Frame same = render(scene, mode, cam, opt);
      EXPECT_EQ(today.rgba, same.rgba) << render_mode_name(mode);
      EXPECT_EQ(today.stats.silhouette_edges, same.stats.silhouette_edges);
      EXPECT_FALSE(same.stats.adaptive_fallback);
      EXPECT_EQ(same.stats.silhouette_faces, m.face_count());
      EXPECT_GT(same.stats.tested_edges, 0u);
    }
}

// An outer level as the source: fewer edges tested, the coverage a little larger than the
// original's silhouette (the level encloses it) and never smaller where it counts; the hull
// drawn through coarse_override is counted in hull_faces.
TEST(AdaptiveGl, AnOuterLevelAsTheSourceEnclosesTheOriginalsSilhouette) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  const RawMesh m = make_builtin_model("builtin:knot");
  HullOptions ho;
  ho.target_faces = 300;
  ProgressiveHull ph = ProgressiveHull::build(m, ho);
  ph.set_level(ph.level_for_faces(4000, false));
  const SourceMesh level(ph.mesh());
  ph.set_level(ph.max_level());
  const RawMesh coarse = ph.mesh();
  ScopedScene scene(m, coarse);
  FrameOptions opt;
  opt.source = level.source();
  MeshBuffers finer_hull = upload_mesh(level.mesh.positions.data(), level.mesh.vertex_count(),
                                       level.mesh.triangles.data(), level.mesh.face_count());
  for (const RenderCamera& cam : three_fixed_eyes(m, 320, 320)) {
    const Frame full = render(scene, RenderMode::Clipped, cam);
    const Frame adaptive = render(scene, RenderMode::Clipped, cam, opt);
    EXPECT_FALSE(adaptive.stats.adaptive_fallback);
    EXPECT_EQ(adaptive.stats.silhouette_faces, level.mesh.face_count());
    EXPECT_EQ(adaptive.stats.hull_faces, coarse.face_count());
    EXPECT_LT(adaptive.stats.tested_edges, full.stats.tested_edges);
    // The level encloses the original: nearly every pixel of the full-resolution picture is
    // covered (up to pixel centres on shared edges), and the excess is a thin band.
    std::size_t lost = 0;
    for (std::size_t i = 3; i < full.rgba.size(); i += 4) lost += full.rgba[i] > 0 && adaptive.rgba[i] == 0;
    const double len = static_cast<double>(silhouette_length_px(full.rgba, cam.width, cam.height));
    EXPECT_LE(static_cast<double>(lost), 0.02 * len);
    EXPECT_GE(covered(adaptive.rgba), covered(full.rgba));
    EXPECT_LE(static_cast<double>(coverage_mismatch_px(full.rgba, adaptive.rgba)), 3.0 * len);
    // The level itself as the hull: the same coverage (the stencil decides it), more faces.
    FrameOptions with_hull = opt;
    with_hull.coarse_override = &finer_hull;
    const Frame own = render(scene, RenderMode::Clipped, cam, with_hull);
    EXPECT_EQ(own.stats.hull_faces, level.mesh.face_count());
    EXPECT_LE(static_cast<double>(coverage_mismatch_px(own.rgba, adaptive.rgba)), 0.02 * len);
  }
  destroy_mesh(finer_hull);
}

// The eye inside the convex hull of the source's mesh but outside the original's: the frame
// uses the original's forest (adaptive_fallback) and is today's frame; inside the original's
// hull too, the original is drawn (fallback) as today.
TEST(AdaptiveGl, TheEyeInsideTheSourcesConvexHullFallsBackToTheOriginalsForest) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  const RawMesh m = make_icosphere(3);
  const SourceMesh level(outer_hull_mesh(m, 40));
  ScopedScene scene(m, level.mesh);
  // Halfway between the unit sphere and the level's farthest vertex: inside the level's convex
  // hull (on a segment from the centre to a vertex of it), outside the sphere's.
  std::size_t far_v = 0;
  double far_r = 0;
  for (std::size_t v = 0; v < level.mesh.vertex_count(); ++v) {
    const double* p = &level.mesh.positions[3 * v];
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (r > far_r) far_r = r, far_v = v;
  }
  ASSERT_GT(far_r, 1.05);
  const glm::dvec3 dir = glm::dvec3(level.mesh.positions[3 * far_v], level.mesh.positions[3 * far_v + 1],
                                    level.mesh.positions[3 * far_v + 2]) / far_r;
  RenderCamera cam;
  cam.eye = 0.5 * (1.0 + far_r) * dir;
  cam.target = glm::dvec3(0.0);
  cam.up = std::fabs(dir.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  cam.fov_y_deg = 90;
  cam.width = cam.height = 200;
  FrameOptions opt;
  opt.source = level.source();
  const Frame today = render(scene, RenderMode::Clipped, cam);
  const Frame f = render(scene, RenderMode::Clipped, cam, opt);
  EXPECT_TRUE(f.stats.adaptive_fallback);
  EXPECT_FALSE(f.stats.fallback);
  EXPECT_EQ(f.stats.silhouette_faces, m.face_count());
  EXPECT_EQ(f.rgba, today.rgba);
  EXPECT_GT(covered(f.rgba), 1000u);
  // At the centre: inside both hulls, the original drawn.
  cam.eye = glm::dvec3(0.0);
  cam.target = dir;
  const Frame inside = render(scene, RenderMode::Clipped, cam, opt);
  EXPECT_TRUE(inside.stats.adaptive_fallback);
  EXPECT_TRUE(inside.stats.fallback);
  // Far away the source is used.
  cam.eye = 6.0 * dir;
  cam.target = glm::dvec3(0.0);
  const Frame outside = render(scene, RenderMode::Clipped, cam, opt);
  EXPECT_FALSE(outside.stats.adaptive_fallback);
  EXPECT_EQ(outside.stats.silhouette_faces, level.mesh.face_count());
}

// Two instances drawn far to near with clear_colour = false: the near one's pixels where it
// covers, the far one's where only it covers, nothing elsewhere — each exactly as drawn alone.
TEST(AdaptiveGl, InstancesCompositeInPaintersOrder) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  const RawMesh m = make_builtin_model("builtin:knot");
  const RawMesh hull = outer_hull_mesh(m, 500);
  ScopedScene scene(m, hull);
  const BoundingBox b = bounding_box(m);
  const double r = 0.5 * b.diagonal();
  const glm::dvec3 c(b.centre()[0], b.centre()[1], b.centre()[2]);
  RenderCamera cam;
  cam.eye = c + glm::dvec3(0.3 * r, 0.4 * r, 3.5 * r);
  cam.target = c + glm::dvec3(0.6 * r, 0, 0);
  cam.width = 320, cam.height = 240;
  const glm::dvec3 far_offset(1.0 * r, 0.1 * r, -2.5 * r), near_offset(0.0);
  for (RenderMode mode : {RenderMode::Clipped, RenderMode::Original}) {
    const Frame far_alone = render(scene, mode, instance_camera(cam, far_offset));
    const Frame near_alone = render(scene, mode, instance_camera(cam, near_offset));
    OffscreenTarget t = create_offscreen_target(cam.width, cam.height);
    bind_offscreen_target(t);
    FrameOptions keep;
    keep.clear_colour = false;
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    render_frame(scene, mode, instance_camera(cam, far_offset), keep);
    render_frame(scene, mode, instance_camera(cam, near_offset), keep);
    glFinish();
    const std::vector<std::uint8_t> both = read_rgba(t);
    destroy_offscreen_target(t);
    std::size_t overlap = 0, far_only = 0, wrong = 0;
    for (std::size_t p = 0; p < both.size(); p += 4) {
      const bool in_near = near_alone.rgba[p + 3] > 0, in_far = far_alone.rgba[p + 3] > 0;
      const std::vector<std::uint8_t>& want = in_near ? near_alone.rgba : far_alone.rgba;
      overlap += in_near && in_far;
      far_only += in_far && !in_near;
      if (!in_near && !in_far) {
        wrong += both[p + 3] != 0;
        continue;
      }
      for (int k = 0; k < 4; ++k) wrong += both[p + k] != want[p + k];
    }
    EXPECT_EQ(wrong, 0u) << render_mode_name(mode);
    EXPECT_GT(overlap, 500u) << "the instances should overlap in the picture";
    EXPECT_GT(far_only, 500u);
  }
}

// Antialiased instances over an opaque background: each composites its colour by its own
// coverage, so where the near one covers fully its colour is as drawn alone, where neither
// covers the background stays, and where only the far one covers fully, the far one's colour.
TEST(AdaptiveGl, AntialiasedInstancesCompositeOverAnOpaqueBackground) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  const RawMesh m = make_builtin_model("builtin:knot");
  const RawMesh hull = outer_hull_mesh(m, 500);
  ScopedScene scene(m, hull);
  const BoundingBox b = bounding_box(m);
  const double r = 0.5 * b.diagonal();
  const glm::dvec3 c(b.centre()[0], b.centre()[1], b.centre()[2]);
  RenderCamera cam;
  cam.eye = c + glm::dvec3(0.3 * r, 0.4 * r, 3.5 * r);
  cam.target = c + glm::dvec3(0.6 * r, 0, 0);
  cam.width = 320, cam.height = 240;
  const glm::dvec3 far_offset(1.0 * r, 0.1 * r, -2.5 * r);
  const Frame far_alone = render(scene, RenderMode::ClippedAA, instance_camera(cam, far_offset));
  const Frame near_alone = render(scene, RenderMode::ClippedAA, cam);
  OffscreenTarget t = create_offscreen_target(cam.width, cam.height);
  bind_offscreen_target(t);
  const std::uint8_t bg[3] = {51, 77, 102};
  glClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  FrameOptions keep;
  keep.clear_colour = false;
  render_frame(scene, RenderMode::ClippedAA, instance_camera(cam, far_offset), keep);
  render_frame(scene, RenderMode::ClippedAA, cam, keep);
  glFinish();
  const std::vector<std::uint8_t> both = read_rgba(t);
  destroy_offscreen_target(t);
  std::size_t near_full = 0, far_full = 0, empty = 0, wrong = 0;
  for (std::size_t p = 0; p < both.size(); p += 4) {
    const int an = near_alone.rgba[p + 3], af = far_alone.rgba[p + 3];
    const std::uint8_t* want = nullptr;
    if (an == 255) want = &near_alone.rgba[p], ++near_full;
    else if (an == 0 && af == 255) want = &far_alone.rgba[p], ++far_full;
    else if (an == 0 && af == 0) want = bg, ++empty;
    if (!want) continue;
    for (int k = 0; k < 3; ++k) wrong += std::abs(both[p + k] - want[k]) > 1;
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(near_full, 2000u);
  EXPECT_GT(far_full, 500u);
  EXPECT_GT(empty, 2000u);
}
