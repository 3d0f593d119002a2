// View-adaptive silhouette clipping on Mesa llvmpipe: the silhouette taken from an outer level
// of the progressive hull (SilhouetteSource), the coarse hull per instance (coarse_override),
// instances composited far to near (clear_colour = false), and the source's convex-hull
// fallback. Run under xvfb-run by ctest.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "geom/splitmix64.h"
#include "gl_test_context.h"
#include "hull/progressive_hull.h"
#include "io/image_io.h"
#include "mesh/load_mesh.h"
#include "mesh/builtin_models.h"
#include "mesh/mesh_measures.h"
#include "render/coverage_error.h"
#include "render/offscreen_target.h"
#include "render/silhouette_clipping.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/level_choice.h"
#include "silhouette/silhouette_levels.h"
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

// A model with its silhouette ladder (one outer progressive hull to a few hundred faces) and
// the scene that draws it; every level ≥ 1 uploaded once as a hull.
struct LadderScene {
  RawMesh original;
  SilhouetteLadder ladder;
  std::vector<double> deviations;
  SilhouetteClippingScene scene;
  std::vector<MeshBuffers> hulls;  // [0] unused: level 0 is the original's own buffers
  explicit LadderScene(RawMesh m) : original(std::move(m)) {
    HullOptions ho;
    ho.target_faces = 300;
    ProgressiveHull ph = ProgressiveHull::build(original, ho);
    ladder = build_silhouette_ladder(original, ph, SilhouetteLadderOptions{});
    deviations = ladder.deviations();
    const std::size_t coarsest = ladder.levels.size() - 1;
    create_scene(scene, original, coarsest ? ladder.levels[coarsest].mesh : original);
    hulls.resize(ladder.levels.size());
    for (std::size_t k = 1; k < ladder.levels.size(); ++k) {
      const RawMesh& h = ladder.levels[k].mesh;
      hulls[k] = upload_mesh(h.positions.data(), h.vertex_count(), h.triangles.data(), h.face_count());
    }
  }
  ~LadderScene() {
    for (MeshBuffers& b : hulls) destroy_mesh(b);
    destroy_scene(scene);
  }
  LadderScene(const LadderScene&) = delete;
  LadderScene& operator=(const LadderScene&) = delete;
  const MeshBuffers* hull(std::size_t k) const { return k == 0 ? &scene.original_buffers : &hulls[k]; }
  // The frame options of a choice: its silhouette level as the source, its hull level drawn.
  FrameOptions options(const LevelChoice& c) const {
    FrameOptions o;
    o.source = silhouette_source(ladder.levels[c.silhouette]);
    o.coarse_override = hull(c.hull);
    return o;
  }
};

// `count` eyes about the model's bounding sphere, directions uniform, distances log-uniform
// in [2R, 200R], each looking at the centre.
std::vector<RenderCamera> random_far_eyes(const SilhouetteLadder& l, std::size_t count, int size, std::uint64_t seed) {
  std::vector<RenderCamera> out;
  const glm::dvec3 c(l.centre[0], l.centre[1], l.centre[2]);
  for (std::size_t i = 0; i < count; ++i) {
    const double z = 2.0 * splitmix64_uniform01(seed) - 1.0, phi = 6.283185307179586 * splitmix64_uniform01(seed);
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double dist = 2.0 * l.radius * std::pow(100.0, splitmix64_uniform01(seed));
    RenderCamera cam;
    cam.eye = c + dist * glm::dvec3(rho * std::cos(phi), rho * std::sin(phi), z);
    cam.target = c;
    cam.width = cam.height = size;
    out.push_back(cam);
  }
  return out;
}

ViewForLevels view_of(const RenderCamera& cam) {
  ViewForLevels v;
  v.eye[0] = cam.eye.x, v.eye[1] = cam.eye.y, v.eye[2] = cam.eye.z;
  v.fov_y_deg = cam.fov_y_deg;
  v.width = cam.width, v.height = cam.height;
  return v;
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

// τ → 0: every view, however far, gets level 0 for silhouette and hull, and the frame drawn
// with that choice is today's frame pixel for pixel (while τ = 0.5 px does pick coarser levels
// for the same far views, so the choice is not level 0 by construction).
TEST(AdaptiveGl, TauTowardsZeroChoosesTheOriginalAndDrawsTodaysFrame) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  LadderScene ls(make_icosphere(4));
  ASSERT_GE(ls.ladder.levels.size(), 3u) << ls.ladder.note;
  LevelChooser exact(1e-9, 1e-9), half_px(0.5, 4.0);
  std::size_t coarse_at_half_px = 0;
  for (const RenderCamera& cam : random_far_eyes(ls.ladder, 12, 256, 7)) {
    exact.reset(), half_px.reset();
    const LevelChoice c = exact.choose(view_of(cam), ls.ladder.centre, ls.ladder.radius, ls.deviations);
    EXPECT_EQ(c.silhouette, 0u);
    EXPECT_EQ(c.hull, 0u);
    coarse_at_half_px += half_px.choose(view_of(cam), ls.ladder.centre, ls.ladder.radius, ls.deviations).silhouette > 0;
    FrameOptions o;
    o.source = silhouette_source(ls.ladder.levels[c.silhouette]);
    EXPECT_TRUE(o.source.empty());
    for (RenderMode mode : {RenderMode::Clipped, RenderMode::ClippedAA}) {
      const Frame today = render(ls.scene, mode, cam);
      const Frame chosen = render(ls.scene, mode, cam, o);
      EXPECT_EQ(chosen.rgba, today.rgba) << render_mode_name(mode);
      EXPECT_EQ(chosen.stats.silhouette_faces, ls.original.face_count());
    }
  }
  EXPECT_GE(coarse_at_half_px, 6u);
}

namespace {

// τ = 0.5 px over random far eyes: the adaptive clipped coverage against full-resolution
// clipping (the original's silhouette, the same hull) differs by at most half a pixel per
// pixel of outline, and enough views really draw a coarser silhouette level.
constexpr std::size_t kShortOutline = 64;  // outline pixels

void expect_half_pixel(const RawMesh& model, const std::string& name, std::size_t views) {
  LadderScene ls(model);
  ASSERT_GE(ls.ladder.levels.size(), 2u) << name << ": " << ls.ladder.note;
  LevelChooser chooser(0.5, 4.0);
  std::size_t coarse = 0, compared = 0;
  double worst = 0, sum = 0;
  for (const RenderCamera& cam : random_far_eyes(ls.ladder, views, 384, 11)) {
    chooser.reset();
    const LevelChoice c = chooser.choose(view_of(cam), ls.ladder.centre, ls.ladder.radius, ls.deviations);
    EXPECT_LE(c.silhouette_error_px, 0.5);
    FrameOptions full;
    full.coarse_override = ls.hull(c.hull);
    const Frame f = render(ls.scene, RenderMode::Clipped, cam, full);
    const Frame a = render(ls.scene, RenderMode::Clipped, cam, ls.options(c));
    EXPECT_FALSE(a.stats.adaptive_fallback);
    coarse += c.silhouette > 0;
    const std::size_t len = silhouette_length_px(f.rgba, cam.width, cam.height);
    ASSERT_GT(len, 0u) << name << ": the model should be on screen";
    const std::size_t mismatch = coverage_mismatch_px(a.rgba, f.rgba);
    const double err = static_cast<double>(mismatch) / static_cast<double>(len);
    // A model a few pixels across has an outline of a few dozen pixels, where a handful of
    // pixel centres decide the ratio (and counting outline pixels shortens a slanted outline by
    // up to √2): there 4 pixels beyond half a pixel per outline pixel are allowed.
    const double allowed = len >= kShortOutline ? 0.5 : 0.5 + 4.0 / static_cast<double>(len);
    EXPECT_LE(err, allowed) << name << ": level " << c.silhouette << " at "
                            << glm::length(cam.eye - cam.target) / ls.ladder.radius << " R, outline " << len << " px";
    if (len >= kShortOutline) worst = std::max(worst, err);
    sum += err, ++compared;
  }
  EXPECT_GE(coarse, views / 3) << name << ": too few views drew a coarse silhouette level to prove anything";
  std::printf("[ figure ] %s: tau 0.5 px, %zu views at 2R-200R, %zu on a coarse level; coverage error vs full "
              "resolution: worst %.3f (outlines of 64 px or more), mean %.3f px per outline pixel\n",
              name.c_str(), compared, coarse, worst, sum / static_cast<double>(compared));
}

}  // namespace

// The knot and holes3 enter as a 6,000-face outer level of their own hull (closed, of the same
// shape): the ladder of the full 186k-face builtins takes minutes to bound on this machine.
TEST(AdaptiveGl, HalfAPixelTauKeepsTheOutlineOnBuiltins) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  expect_half_pixel(make_icosphere(4), "builtin:sphere", 24);
  expect_half_pixel(outer_hull_mesh(make_builtin_model("builtin:knot"), 6000), "builtin:knot (6000-face level)", 24);
  expect_half_pixel(outer_hull_mesh(make_builtin_model("builtin:holes3"), 6000), "builtin:holes3 (6000-face level)", 24);
}

TEST(AdaptiveGl, HalfAPixelTauKeepsTheOutlineOnTheBunny) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  LoadOptions lo;
  lo.close_holes = lo.require_closed = true;
  expect_half_pixel(load_mesh(bunny, lo).mesh, "stanford-bunny (closed)", 24);
}

// A ladder level as the source with the eye inside its convex hull and outside the
// original's (between the original's surface and the level's): the original's forest is used.
TEST(AdaptiveGl, ALadderLevelFallsBackWhenTheEyeIsInsideItsConvexHull) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  LadderScene ls(make_icosphere(4));
  const std::size_t k = ls.ladder.levels.size() - 1;
  ASSERT_GE(k, 1u);
  const RawMesh& lv = ls.ladder.levels[k].mesh;
  std::size_t far_v = 0;
  double far_r = 0;
  for (std::size_t v = 0; v < lv.vertex_count(); ++v) {
    const double r = glm::length(glm::dvec3(lv.positions[3 * v], lv.positions[3 * v + 1], lv.positions[3 * v + 2]));
    if (r > far_r) far_r = r, far_v = v;
  }
  ASSERT_GT(far_r, 1.01);
  const glm::dvec3 dir =
      glm::dvec3(lv.positions[3 * far_v], lv.positions[3 * far_v + 1], lv.positions[3 * far_v + 2]) / far_r;
  RenderCamera cam;
  cam.eye = 0.5 * (1.0 + far_r) * dir;
  cam.target = glm::dvec3(0.0);
  cam.up = std::fabs(dir.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  cam.fov_y_deg = 100;
  cam.width = cam.height = 200;
  LevelChoice c;
  c.silhouette = c.hull = k;
  const Frame f = render(ls.scene, RenderMode::ClippedAA, cam, ls.options(c));
  EXPECT_TRUE(f.stats.adaptive_fallback);
  EXPECT_FALSE(f.stats.fallback);
  EXPECT_EQ(f.stats.silhouette_faces, ls.original.face_count());
  FrameOptions same_hull;
  same_hull.coarse_override = ls.hull(k);
  EXPECT_EQ(f.rgba, render(ls.scene, RenderMode::ClippedAA, cam, same_hull).rgba);
  // The chooser never asks for that level there: the eye is within its reach.
  LevelChooser chooser(0.5, 4.0);
  const LevelChoice asked = chooser.choose(view_of(cam), ls.ladder.centre, ls.ladder.radius, ls.deviations);
  EXPECT_LT(asked.silhouette, k);
}

// silclip bench --scene end to end on a small model: the summary fields, per-frame detail for
// every instance, fewer edges than full resolution at a coverage error within τ, and the
// figure with its labels.
TEST(BenchScene, JsonSummaryPerFrameDetailAndFigure) {
  const std::string dir = silclip_test::temp_dir("bench_scene");
  const std::string fig = dir + "/scene.png";
  const auto r = silclip_test::run_silclip("bench --scene 'builtin:sphere?level=4' --instances 10 --path-frames 4 --size 320x240 "
                                           "--reps 1 --figure " + fig + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["instances"], 10);
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["tau_px"].get<double>(), 0.5);
  EXPECT_EQ(j["layout"]["rows"], 3);
  EXPECT_EQ(j["layout"]["columns"], 3);
  EXPECT_GE(j["ladder"]["levels"].size(), 3u);
  const double edges = j["extracted_edges_ratio"].get<double>(), time = j["extraction_time_ratio"].get<double>();
  EXPECT_GT(edges, 0.0);
  EXPECT_LT(edges, 0.9) << "the far instances should use coarser silhouette levels";
  EXPECT_GT(time, 0.0);
  EXPECT_LT(j["tested_edges_ratio"].get<double>(), 0.9);
  EXPECT_LE(j["max_coverage_error"].get<double>(), 0.5);
  ASSERT_EQ(j["per_frame"].size(), 4u);
  std::size_t coarse = 0;
  for (const auto& f : j["per_frame"]) {
    ASSERT_EQ(f["silhouette_levels"].size(), 10u);
    ASSERT_EQ(f["hull_levels"].size(), 10u);
    for (std::size_t i = 0; i < 10; ++i) {
      EXPECT_GE(f["hull_levels"][i].get<int>(), f["silhouette_levels"][i].get<int>());
      coarse += f["silhouette_levels"][i].get<int>() > 0;
    }
    EXPECT_GT(f["instances_on_screen"].get<int>(), 0);
    EXPECT_LE(f["extracted_edges"]["adaptive"].get<double>(), f["extracted_edges"]["full"].get<double>());
  }
  EXPECT_GT(coarse, 10u);
  // The dolly backs away: the last frame's instance 0 is 10 times as far as the first's.
  EXPECT_NEAR(j["per_frame"][3]["distance_over_radius"].get<double>() / j["per_frame"][0]["distance_over_radius"].get<double>(),
              10.0, 1e-6);
  const ImageRGBA8 img = read_image_rgba8(fig);
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
  std::ifstream labels(j["figure_labels"].get<std::string>());
  std::string line;
  std::size_t n = 0;
  while (std::getline(labels, line))
    if (!line.empty() && line[0] != '#') ++n;
  EXPECT_GT(n, 3u);
  EXPECT_LE(n, 10u);
}

// A ladder with the original alone (the hull built no further than the model): said on
// stderr, and the bench still runs, every instance at full resolution.
TEST(BenchScene, TheOriginalAloneIsSaidAndStillRuns) {
  const auto r = silclip_test::run_silclip(
      "bench --scene 'builtin:sphere?level=3' --hull-faces 100000 --instances 4 --path-frames 2 --size 160x120 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ladder"]["levels"].size(), 1u);
  EXPECT_FALSE(j["ladder"]["note"].get<std::string>().empty());
  EXPECT_NE(r.err.find(j["ladder"]["note"].get<std::string>()), std::string::npos) << r.err;
  EXPECT_EQ(j["extracted_edges_ratio"].get<double>(), 1.0);
  EXPECT_EQ(j["max_coverage_error"].get<double>(), 0.0);
}
