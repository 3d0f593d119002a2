// The stencil setting and the antialiasing step by step (render/stencil_steps.h, the Stencil and
// Contours panels' step-through, render --mode stencil --fans K and --mode lines): the
// step-through's ends, play and view changes; its counts against the frame's; the winding
// buffer after the first K fans against the CPU reference and, after the last, against the full
// stencil pass read back pixel for pixel; the ramp only near the silhouette; the command line.
// Run under xvfb-run by ctest (software GL).
#include <gtest/gtest.h>

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "gl_test_context.h"
#include "io/image_io.h"
#include "mesh/builtin_models.h"
#include "render/offscreen_target.h"
#include "render/silhouette_clipping.h"
#include "render/stencil_steps.h"
#include "step_through.h"
#include "stencil/winding_raster.h"
#include "test_support.h"

using namespace silclip;

namespace {

bool gl_ready() { return silclip_test::gl_test_context_current(); }

// The knot (several contours that overlap in the image: winding numbers 2 and more) and a scene
// over it, built once for this file's GL tests; loops split at 48 edges for many fans.
struct KnotScene {
  RawMesh mesh = make_builtin_model("builtin:knot");
  SilhouetteClippingScene scene;
  KnotScene() {
    create_scene(scene, mesh, mesh);
    scene.max_loop_length = 48;
  }
};
KnotScene& knot() {
  static KnotScene k;
  return k;
}

std::vector<RenderCamera> views(const RawMesh& m) { return three_fixed_eyes(m, 320, 240); }

}  // namespace

TEST(StepThrough, StepsForwardAndBackThroughEveryStageAndStopsAtEitherEnd) {
  StepThrough s;
  s.set_stages({3, 0, 2, 1});  // the empty stage is passed over
  ASSERT_EQ(s.total(), 6u);
  EXPECT_EQ(s.position(), 0u);
  EXPECT_FALSE(s.back()) << "back at the start stays there";
  const int stage[6] = {0, 0, 0, 2, 2, 3};
  const std::size_t index[6] = {0, 1, 2, 0, 1, 0};
  for (int p = 0; p < 6; ++p) {
    EXPECT_EQ(s.position(), static_cast<std::size_t>(p));
    EXPECT_EQ(s.stage(), stage[p]) << p;
    EXPECT_EQ(s.index(), index[p]) << p;
    EXPECT_EQ(s.forward(), p < 5) << p;
  }
  EXPECT_EQ(s.position(), 5u) << "forward at the end stays there";
  for (int p = 5; p > 0; --p) EXPECT_TRUE(s.back());
  EXPECT_EQ(s.position(), 0u);
  EXPECT_TRUE(s.to_end());
  EXPECT_EQ(s.stage(), 3);
  EXPECT_FALSE(s.to_end());
  EXPECT_TRUE(s.to_start());
  EXPECT_EQ(s.stage(), 0);

  StepThrough none;
  none.set_stages({0, 0});
  EXPECT_TRUE(none.empty());
  EXPECT_FALSE(none.forward());
  EXPECT_FALSE(none.back());
  none.toggle_play();
  EXPECT_FALSE(none.playing());
}

TEST(StepThrough, PlayAdvancesAtItsSpeedAndStopsAtTheEnd) {
  StepThrough s;
  s.set_stages({10});
  s.speed = 4.0;
  EXPECT_FALSE(s.tick(1.0)) << "paused: time does not move it";
  s.toggle_play();
  ASSERT_TRUE(s.playing());
  EXPECT_FALSE(s.tick(0.2));  // 0.8 of a step
  EXPECT_TRUE(s.tick(0.1));   // 1.2 steps
  EXPECT_EQ(s.position(), 1u);
  EXPECT_TRUE(s.tick(0.5));   // 2 more
  EXPECT_EQ(s.position(), 3u);
  EXPECT_TRUE(s.tick(100.0));
  EXPECT_EQ(s.position(), 9u) << "play stops at the last step";
  EXPECT_FALSE(s.playing());
  s.toggle_play();  // at the end: from the start again
  EXPECT_TRUE(s.playing());
  EXPECT_EQ(s.position(), 0u);
  s.toggle_play();
  EXPECT_FALSE(s.playing());
}

TEST(StepThrough, ANewViewKeepsTheStageAndClampsTheStep) {
  StepThrough s;
  s.set_stages({5, 8, 8, 1, 1});
  ASSERT_TRUE(s.seek(5 + 7));  // the last step of stage 1
  s.set_stages({4, 3, 3, 1, 1});
  EXPECT_EQ(s.stage(), 1);
  EXPECT_EQ(s.index(), 2u);
  s.set_stages({4, 0, 3, 1, 1});  // that stage is empty now: the next one's start
  EXPECT_EQ(s.stage(), 2);
  EXPECT_EQ(s.index(), 0u);
  ASSERT_TRUE(s.to_end());
  s.set_stages({4, 2, 3, 0, 0});  // nothing later: the last step there is
  EXPECT_EQ(s.stage(), 2);
  EXPECT_EQ(s.index(), 2u);
}

TEST(StencilSteps, TheStepThroughHasAStepPerContourLoopAndFanOfTheFrame) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  KnotScene& k = knot();
  for (const RenderCamera& cam : views(k.mesh)) {
    OffscreenTarget t = create_offscreen_target(cam.width, cam.height);
    bind_offscreen_target(t);
    const FrameStats fs = render_frame(k.scene, RenderMode::Stencil, cam);
    destroy_offscreen_target(t);
    ASSERT_FALSE(fs.fallback);
    const StencilSteps st = compute_stencil_steps(k.scene, cam);
    EXPECT_EQ(st.silhouette_edges, fs.silhouette_edges);
    EXPECT_EQ(st.contours.loops(), fs.contours);
    EXPECT_EQ(st.loops.loops(), fs.loops);
    EXPECT_EQ(st.fan_count(), fs.loops) << "one fan per loop";
    EXPECT_EQ(st.fans.triangle_count(), fs.fan_triangles);
    EXPECT_GT(st.loops.loops(), st.contours.loops()) << "loops longer than 48 edges were split";

    // Walk it as the Stencil panel does: every contour, loop and fan, the ramp, the frame.
    const std::vector<std::size_t> sizes = stencil_stage_steps(st);
    ASSERT_EQ(sizes.size(), static_cast<std::size_t>(kStageCount));
    EXPECT_EQ(sizes[kStageChain], fs.contours);
    EXPECT_EQ(sizes[kStageDecompose], fs.loops);
    EXPECT_EQ(sizes[kStageFans], fs.loops);
    StepThrough s;
    s.set_stages(sizes);
    std::vector<std::size_t> seen(kStageCount, 0);
    std::size_t steps = 1;
    ++seen[static_cast<std::size_t>(s.stage())];
    while (s.forward()) ++steps, ++seen[static_cast<std::size_t>(s.stage())];
    EXPECT_EQ(seen, sizes);
    EXPECT_EQ(steps, fs.contours + 2 * fs.loops + 2);
    EXPECT_EQ(s.stage(), kStageFinal);
    std::size_t back = 0;
    while (s.back()) ++back;
    EXPECT_EQ(back, steps - 1);
    EXPECT_EQ(s.stage(), kStageChain);
    EXPECT_EQ(s.index(), 0u);
  }
}

TEST(StencilSteps, TheWindingBufferAccumulatesFanByFanAndEndsAsTheFullStencilPass) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  KnotScene& k = knot();
  for (const RenderCamera& cam : views(k.mesh)) {
    OffscreenTarget t = create_offscreen_target(cam.width, cam.height);
    bind_offscreen_target(t);
    render_frame(k.scene, RenderMode::Stencil, cam);
    const std::vector<std::uint8_t> full = read_stencil(t);
    const StencilSteps st = compute_stencil_steps(k.scene, cam);
    const std::size_t n = st.fan_count();
    ASSERT_GT(n, 4u);

    draw_first_fans(k.scene, st, 0);
    const std::vector<std::uint8_t> none = read_stencil(t);
    EXPECT_EQ(std::count(none.begin(), none.end(), 0), static_cast<long>(none.size())) << "no fan: all 0";

    // After K fans: the CPU winding number of those fans' triangles (away from their edges).
    for (std::size_t kf : {std::size_t{1}, n / 3, n - 1}) {
      draw_first_fans(k.scene, st, kf);
      const std::vector<std::uint8_t> got = read_stencil(t);
      const WindingImage ref =
          rasterize_winding(st.fans.triangles.data(), st.fans.loop_first_triangle[kf], &st.mvp[0][0], cam.width, cam.height);
      std::size_t differ = 0, nonzero = 0;
      for (std::size_t i = 0; i < got.size(); ++i) {
        if (ref.near_edge[i]) continue;
        differ += static_cast<std::uint8_t>(ref.winding[i] & 0xFF) != got[i];
        nonzero += got[i] != 0;
      }
      EXPECT_EQ(differ, 0u) << kf << " of " << n << " fans";
      // (the first fans can be too small to cover a pixel centre)
      if (kf == n - 1) {
        EXPECT_GT(nonzero, 0u);
      }
    }

    // After the last: the full stencil pass, every pixel.
    draw_first_fans(k.scene, st, n);
    const std::vector<std::uint8_t> all = read_stencil(t);
    std::size_t differ = 0, inside = 0;
    for (std::size_t i = 0; i < all.size(); ++i) differ += all[i] != full[i], inside += full[i] != 0;
    EXPECT_EQ(differ, 0u);
    EXPECT_GT(inside, 2000u);
    draw_first_fans(k.scene, st, n + 100);  // beyond the count: all of them
    EXPECT_EQ(read_stencil(t), full);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    destroy_offscreen_target(t);
  }
}

TEST(StencilSteps, TheRampAloneIsNonZeroOnlyNearTheSilhouette) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  KnotScene& k = knot();
  for (const RenderCamera& cam : views(k.mesh)) {
    OffscreenTarget t = create_offscreen_target(cam.width, cam.height);
    bind_offscreen_target(t);
    const StencilSteps st = compute_stencil_steps(k.scene, cam);
    ASSERT_TRUE(draw_antialiasing_alpha(k.scene, st));
    const std::vector<std::uint8_t> ramp = ramp_alone(read_rgba(t));
    const std::vector<std::uint8_t> stencil = read_stencil(t);  // every fan
    destroy_offscreen_target(t);
    const int w = cam.width, h = cam.height;
    auto inside = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < w && y < h && stencil[static_cast<std::size_t>(y) * w + x] != 0;
    };
    std::size_t lit = 0, far_off = 0, boundary = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        // Near: a pixel within 2 of it on the other side of the stencil's outline.
        bool near = false;
        for (int dy = -2; dy <= 2 && !near; ++dy)
          for (int dx = -2; dx <= 2 && !near; ++dx) near = inside(x + dx, y + dy) != inside(x, y);
        boundary += near && inside(x, y) && !inside(x + 1, y);
        if (ramp[static_cast<std::size_t>(y) * w + x] == 0) continue;
        ++lit;
        far_off += !near;
      }
    EXPECT_EQ(far_off, 0u) << "of " << lit << " pixels with alpha";
    EXPECT_GT(lit, 200u);
    EXPECT_GT(boundary, 20u);
  }
}

// --- the command line ---

namespace {

struct Png {
  int width = 0, height = 0;
  std::vector<std::uint8_t> px;
  const std::uint8_t* at(int x, int y) const { return &px[4 * (static_cast<std::size_t>(y) * width + x)]; }
};

Png read_png(const std::string& path) {
  const ImageRGBA8 img = read_image_rgba8(path);
  return {img.width, img.height, img.pixels};
}

// The sphere, its loops split at 8 edges (several fans), seen from one eye.
const std::string kSphereView =
    "render builtin:sphere?level=3 --faces 200 --eye 0.4,0.9,3.5 --size 240x200 --max-loop 8 ";

// The legend's box: render's legend is the top-left corner (2 .. 44 times the scale down, 2 ..
// 24 across; scale = max(2, height / 160)).
bool in_legend(int x, int y, int height) {
  const int s = std::max(2, height / 160);
  return x < 26 * s && y < 46 * s;
}

}  // namespace

TEST(StencilStepsCli, AllTheFansAreTheStencilModeAndNoFanIsAnEmptyBuffer) {
  const std::string dir = silclip_test::temp_dir("stencil_fans_cli");
  const auto whole = silclip_test::run_silclip(kSphereView + "--mode stencil -o " + dir + "/all.png --json");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const auto jw = nlohmann::json::parse(whole.out);
  const long long fans = jw["fans"].get<long long>();
  ASSERT_GT(fans, 3) << "a contour split at 8 edges";
  EXPECT_EQ(fans, jw["loops"].get<long long>());

  const auto k_all = silclip_test::run_silclip(kSphereView + "--mode stencil --fans " + std::to_string(fans) + " -o " +
                                               dir + "/k.png --json");
  ASSERT_EQ(k_all.exit_code, 0) << k_all.err;
  const auto jk = nlohmann::json::parse(k_all.out);
  EXPECT_EQ(jk["fans"], fans);
  EXPECT_EQ(jk["fans_drawn"], fans);
  EXPECT_EQ(jk["winding_min"], jw["winding_min"]);
  EXPECT_EQ(jk["winding_max"], jw["winding_max"]);
  EXPECT_TRUE(jk.contains("stencil_step_ms"));
  const Png a = read_png(dir + "/all.png"), b = read_png(dir + "/k.png");
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  // The same picture but for the K-th fan's white outline (white is no winding colour).
  std::size_t same = 0, outline = 0, differ = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t *p = a.at(x, y), *q = b.at(x, y);
      const bool white = q[0] == 255 && q[1] == 255 && q[2] == 255 && q[3] == 255;
      if (white && !in_legend(x, y, a.height)) {
        ++outline;
        continue;
      }
      (std::equal(p, p + 4, q) ? same : differ)++;
    }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(outline, 10u) << "the last fan is outlined";

  // Beyond the count: clamped, said on stderr, the same picture.
  const auto over = silclip_test::run_silclip(kSphereView + "--mode stencil --fans " + std::to_string(fans + 50) +
                                              " -o " + dir + "/over.png");
  ASSERT_EQ(over.exit_code, 0) << over.err;
  EXPECT_NE(over.err.find("this view has " + std::to_string(fans) + " fans"), std::string::npos) << over.err;
  EXPECT_EQ(read_png(dir + "/over.png").px, b.px);

  // K = 0: nothing but the legend.
  const auto zero = silclip_test::run_silclip(kSphereView + "--mode stencil --fans 0 -o " + dir + "/zero.png --json");
  ASSERT_EQ(zero.exit_code, 0) << zero.err;
  EXPECT_EQ(nlohmann::json::parse(zero.out)["winding_max"], 0);
  const Png z = read_png(dir + "/zero.png");
  std::size_t drawn = 0;
  for (int y = 0; y < z.height; ++y)
    for (int x = 0; x < z.width; ++x) drawn += !in_legend(x, y, z.height) && z.at(x, y)[3] != 0;
  EXPECT_EQ(drawn, 0u);
}

TEST(StencilStepsCli, ABadFanCountIsRefused) {
  silclip_test::expect_one_line_errors({
      {kSphereView + "--mode stencil --fans -1 -o /tmp/x.png", "--fans"},
      {kSphereView + "--mode stencil --fans two -o /tmp/x.png", "--fans"},
      {kSphereView + "--mode stencil --fans 1.5 -o /tmp/x.png", "--fans"},
      {kSphereView + "--mode stencil --fans 99999999999999999999 -o /tmp/x.png", "--fans"},
      {kSphereView + "--mode lines --background grey -o /tmp/x.png", "--background"},
  });
}

TEST(StencilStepsCli, LinesHaveAlphaOnlyNearTheSilhouette) {
  const std::string dir = silclip_test::temp_dir("stencil_lines_cli");
  // Wide enough that the stencil picture's legend (top left) stays clear of the sphere.
  const std::string view = "render builtin:sphere?level=3 --eye 0.4,0.9,3.5 --size 400x200 ";
  const auto st = silclip_test::run_silclip(view + "--faces 200 --mode stencil -o " + dir + "/st.png");
  ASSERT_EQ(st.exit_code, 0) << st.err;
  const auto li = silclip_test::run_silclip(view + "--mode lines -o " + dir + "/lines.png --json");
  ASSERT_EQ(li.exit_code, 0) << li.err;
  const auto j = nlohmann::json::parse(li.out);
  EXPECT_EQ(j["mode"], "lines");
  EXPECT_GT(j["fans"].get<int>(), 0);
  const Png s = read_png(dir + "/st.png"), l = read_png(dir + "/lines.png");
  ASSERT_EQ(s.width, l.width);
  auto inside = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < s.width && y < s.height && !in_legend(x, y, s.height) && s.at(x, y)[3] != 0;
  };
  std::size_t lit = 0, far_off = 0;
  for (int y = 0; y < l.height; ++y)
    for (int x = 0; x < l.width; ++x) {
      if (l.at(x, y)[3] == 0) continue;
      ++lit;
      bool near = false;
      for (int dy = -2; dy <= 2 && !near; ++dy)
        for (int dx = -2; dx <= 2 && !near; ++dx) near = inside(x + dx, y + dy) != inside(x, y);
      far_off += !near;
    }
  EXPECT_GT(lit, 100u);
  EXPECT_EQ(far_off, 0u) << "of " << lit;
  // The corners are transparent, and the inside of the sphere too: the lines alone.
  EXPECT_EQ(l.at(0, 0)[3], 0);
  EXPECT_EQ(l.at(l.width / 2, l.height / 2)[3], 0);
}
