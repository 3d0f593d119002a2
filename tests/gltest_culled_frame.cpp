// Frustum-culled silhouette clipping on Mesa llvmpipe: close-ups drawn from the edges the view
// can show, their contours closed off screen and the winding restored, give the same stencil
// and the same clipped picture as the whole silhouette, pixel for pixel. Run under xvfb-run.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "gl_test_context.h"
#include "io/image_io.h"
#include "mesh/builtin_models.h"
#include "mesh/load_mesh.h"
#include "render/offscreen_target.h"
#include "render/silhouette_clipping.h"
#include "test_support.h"

using namespace silclip;

namespace {

struct Frame {
  std::vector<std::uint8_t> rgba;
  std::vector<std::uint8_t> stencil;
  FrameStats stats;
};

Frame render(SilhouetteClippingScene& scene, RenderMode mode, const RenderCamera& cam, bool cull) {
  OffscreenTarget t = create_offscreen_target(cam.width, cam.height);
  bind_offscreen_target(t);
  FrameOptions opt;
  opt.frustum_culling = cull;
  Frame f;
  f.stats = render_frame(scene, mode, cam, opt);
  glFinish();
  f.rgba = read_rgba(t);
  if (mode == RenderMode::Stencil) {
    f.stencil.resize(static_cast<std::size_t>(cam.width) * cam.height);
    glReadPixels(0, 0, cam.width, cam.height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, f.stencil.data());
  }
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

std::size_t differing(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, std::size_t stride) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + stride <= a.size(); i += stride)
    n += !std::equal(a.begin() + i, a.begin() + i + stride, b.begin() + i);
  return n;
}

struct Seen {
  std::size_t views = 0, culled = 0, open = 0, offset = 0;
  double edges_full = 0, edges_culled = 0;
};

// Random close-ups: the eye at 1.3–3 R from the centre looking at a random vertex, fields of
// view 8–40°, odd picture sizes. The stencil (winding numbers) and the clipped picture with
// culling equal those without, at every pixel.
Seen expect_same_frames(const RawMesh& mesh, int views, std::uint64_t seed) {
  const RawMesh hull = outer_hull_mesh(mesh, 500);
  ScopedScene scene(mesh, hull);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const glm::dvec3 c(scene.silhouette_mesh.centre[0], scene.silhouette_mesh.centre[1], scene.silhouette_mesh.centre[2]);
  const double r = scene.silhouette_mesh.radius;
  Seen seen;
  for (int v = 0; v < views; ++v) {
    glm::dvec3 d;
    do d = glm::dvec3(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1);
    while (glm::length(d) > 1 || glm::length(d) < 0.05);
    RenderCamera cam;
    cam.eye = c + (1.3 + 1.7 * u(rng)) * r * glm::normalize(d);
    const std::size_t t = static_cast<std::size_t>(u(rng) * mesh.vertex_count()) % mesh.vertex_count();
    cam.target = glm::dvec3(mesh.positions[3 * t], mesh.positions[3 * t + 1], mesh.positions[3 * t + 2]);
    cam.fov_y_deg = 8 + 32 * u(rng);
    cam.width = 160 + static_cast<int>(u(rng) * 97);
    cam.height = 120 + static_cast<int>(u(rng) * 61);
    const Frame full_s = render(scene, RenderMode::Stencil, cam, false);
    if (full_s.stats.fallback) continue;
    const Frame cull_s = render(scene, RenderMode::Stencil, cam, true);
    const Frame full_c = render(scene, RenderMode::Clipped, cam, false);
    const Frame cull_c = render(scene, RenderMode::Clipped, cam, true);
    ++seen.views;
    if (!cull_s.stats.frustum_culled) continue;  // a vertex before the near plane: the whole silhouette
    ++seen.culled;
    seen.open += cull_s.stats.open_ends > 0;
    seen.offset += cull_s.stats.winding_offset != 0;
    seen.edges_full += static_cast<double>(full_s.stats.silhouette_edges);
    seen.edges_culled += static_cast<double>(cull_s.stats.silhouette_edges);
    EXPECT_LE(cull_s.stats.silhouette_edges, full_s.stats.silhouette_edges);
    EXPECT_EQ(differing(full_s.stencil, cull_s.stencil, 1), 0u)
        << "view " << v << ": " << cull_s.stats.silhouette_edges << " of " << full_s.stats.silhouette_edges
        << " edges, " << cull_s.stats.open_ends << " open ends, k = " << cull_s.stats.winding_offset;
    EXPECT_EQ(differing(full_c.rgba, cull_c.rgba, 4), 0u) << "view " << v;
  }
  return seen;
}

TEST(CulledFrameGl, CloseUpsDrawTheWholeSilhouettesStencil) {
  if (!silclip_test::gl_test_context_current()) GTEST_SKIP() << "no GL context";
  for (const char* name : {"builtin:sphere?level=4", "builtin:knot?along=400&around=24", "builtin:holes3?level=3"}) {
    SCOPED_TRACE(name);
    const Seen s = expect_same_frames(make_builtin_model(name), 40, 3);
    EXPECT_GT(s.culled, 15u);
    EXPECT_GT(s.open, 10u);     // chains were closed off screen
    EXPECT_GT(s.offset, 0u);    // and the winding offset was needed
    EXPECT_LT(s.edges_culled, 0.8 * s.edges_full);
  }
}

TEST(CulledFrameGl, CloseUpsOfTheBunny) {
  if (!silclip_test::gl_test_context_current()) GTEST_SKIP() << "no GL context";
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  LoadOptions lo;
  lo.close_holes = true;
  lo.require_closed = true;
  const Seen s = expect_same_frames(load_mesh(bunny, lo).mesh, 30, 5);
  EXPECT_GT(s.culled, 10u);
  EXPECT_GT(s.open, 5u);
}

// The whole model in view: nothing to cull, the same frame; the eye inside the model's convex
// hull: the original, as without culling.
TEST(CulledFrameGl, WideViewsAndTheFallbackAreUnchanged) {
  if (!silclip_test::gl_test_context_current()) GTEST_SKIP() << "no GL context";
  const RawMesh knot = make_builtin_model("builtin:knot?along=400&around=24");
  const RawMesh hull = outer_hull_mesh(knot, 500);
  ScopedScene scene(knot, hull);
  for (const RenderCamera& cam : three_fixed_eyes(knot, 200, 160)) {
    const Frame a = render(scene, RenderMode::Clipped, cam, false), b = render(scene, RenderMode::Clipped, cam, true);
    EXPECT_TRUE(b.stats.frustum_culled) << b.stats.cull_note;
    EXPECT_EQ(b.stats.open_ends, 0u);
    EXPECT_EQ(b.stats.winding_offset, 0);
    EXPECT_EQ(a.stats.silhouette_edges, b.stats.silhouette_edges);
    EXPECT_EQ(differing(a.rgba, b.rgba, 4), 0u);
  }
  RenderCamera inside;
  inside.eye = glm::dvec3(0, 0, 0);
  inside.target = glm::dvec3(1, 0, 0);
  inside.width = 64, inside.height = 64;
  const Frame f = render(scene, RenderMode::Clipped, inside, true);
  EXPECT_TRUE(f.stats.fallback);
  EXPECT_FALSE(f.stats.frustum_culled);
}

// render --cull: the same picture, fewer edges, and the JSON says what the closure did.
TEST(CulledFrameCli, RenderCullWritesTheSamePicture) {
  const std::string dir = silclip_test::temp_dir("render_cull");
  const std::string view = "render builtin:holes3?level=3 --faces 400 --eye 0.3,0.55,0.7 --target 0.35,0.1,0.05 "
                           "--fov 25 --size 240x180 --json ";
  for (const char* mode : {"clipped", "clipped-aa", "stencil"}) {
    SCOPED_TRACE(mode);
    const auto whole = silclip_test::run_silclip(view + "--mode " + mode + " -o " + dir + "/whole.png");
    const auto cull = silclip_test::run_silclip(view + "--mode " + mode + " --cull -o " + dir + "/cull.png");
    ASSERT_EQ(whole.exit_code, 0) << whole.err;
    ASSERT_EQ(cull.exit_code, 0) << cull.err;
    const auto jw = nlohmann::json::parse(whole.out), jc = nlohmann::json::parse(cull.out);
    EXPECT_FALSE(jw.contains("frustum_culled"));
    EXPECT_EQ(jc["frustum_culled"], true);
    EXPECT_GT(jc["open_ends"].get<int>(), 0);
    EXPECT_LT(jc["silhouette_edges"].get<int>(), jw["silhouette_edges"].get<int>());
    EXPECT_EQ(read_image_rgba8(dir + "/whole.png").pixels, read_image_rgba8(dir + "/cull.png").pixels);
  }
}

}  // namespace
