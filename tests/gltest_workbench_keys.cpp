// The Hull panel driven headless as the window drives it: a face count typed into its slider
// (ctrl-click) lands on that level, out of range is clamped and said; an arrow key over the
// slider moves one collapse; the step-through (PageDown / PageUp while the panel is in front)
// moves one collapse on and back and the level's mesh comes back exactly; stepping past either
// end stops there. Also the screenshot's box filter and the viewport rendered offscreen at a
// size of its own. Run by ctest through xvfb-run with the other GL tests.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <chrono>
#include <thread>

#include "gl_test_context.h"
#include "panel.h"
#include "ui/layout.h"
#include "ui/widgets.h"
#include "viewport_shot.h"
#include "workbench.h"

using namespace silclip;

namespace {

using KeysGl = silclip_test::GlTestContext;

// A ready session of the 1280-face icosphere and the Hull panel in a window of its own.
struct HullRig {
  std::unique_ptr<Session> s;
  std::vector<std::unique_ptr<Panel>> panels = make_panels();
  Panel* hull = nullptr;
  SharedView v;
  ui::Context ctx;
  double t = 0;
  explicit HullRig(const PanelOptions& options = {}) {
    SessionOptions o;
    o.model = "builtin:sphere?level=3";
    o.faces = 600;
    s = std::make_unique<Session>(o);
    s->start();
    const auto t0 = std::chrono::steady_clock::now();
    while (!s->ready() && s->stage() != Session::Stage::Failed &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
      s->poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    for (auto& p : panels)
      if (std::string(p->name()) == "Hull") hull = p.get();
    if (hull) hull->load_options(options);
    v.panels = &panels;
    ctx.input.display_size = {900.0f, 900.0f};
    ctx.item_log_enabled = true;
  }
  ~HullRig() {
    for (auto& p : panels) p->release_gl();
    if (s) s->release_gl();
  }
  void frame() {
    v.animating = false;  // as the workbench clears it each frame
    ctx.begin_frame();
    ui::begin_window(ctx, "Hull", {0.0f, 0.0f}, {880.0f, 880.0f});
    hull->ui(ctx, *s, v);
    ui::end_window(ctx);
    ctx.end_frame();
    t += 1.0 / 60.0;
    ctx.input.time = t;
  }
  ui::Rect item(const std::string& label) {
    for (const auto& it : ctx.item_log())
      if (it.label == label) return it.rect;
    ADD_FAILURE() << "no item " << label;
    return {};
  }
  void move_to(const ui::Rect& r) { ctx.input.mouse_pos = {(r.x0 + r.x1) * 0.5f, (r.y0 + r.y1) * 0.5f}; }
  void tap(ui::Key k) {
    ctx.input.set_key(k, true);
    frame();
    ctx.input.set_key(k, false);
    frame();
  }
  void click() {
    ctx.input.mouse_down[0] = true;
    frame();
    ctx.input.mouse_down[0] = false;
    frame();
  }
  // Ctrl-click on the slider, `text` typed, Enter.
  void type_into_slider(const std::string& text) {
    frame();
    const ui::Rect r = item("hull");
    ctx.input.mouse_pos = {r.x0 + 10.0f, (r.y0 + r.y1) * 0.5f};
    frame();
    ctx.input.ctrl = true;
    click();
    ctx.input.ctrl = false;
    ctx.input.text = text;
    frame();
    tap(ui::Key::Enter);
  }
};

TEST(WorkbenchKeys, ATypedFaceCountLandsOnThatLevelAndOutOfRangeIsClampedAndSaid) {
  KeysGl gl;
  ASSERT_TRUE(gl.ok);
  HullRig rig;
  ASSERT_TRUE(rig.s->ready()) << rig.s->status();
  const ProgressiveHull& h = rig.s->hull();
  rig.type_into_slider("800");
  EXPECT_EQ(rig.s->coarse().face_count(), 800u);
  EXPECT_EQ(rig.s->level(), h.level_for_faces(800, false));
  // The inner side: negative.
  rig.type_into_slider("-900");
  EXPECT_EQ(rig.s->coarse().face_count(), 900u);
  EXPECT_LT(rig.s->level(), 0);
  // More than the original's: the original, said.
  std::string said;
  EXPECT_EQ(level_for_typed_faces(h, 99999, 200, &said), 0);
  EXPECT_NE(said.find("more than the original's 1280"), std::string::npos) << said;
  rig.type_into_slider("99999");
  EXPECT_EQ(rig.s->level(), 0);
  // Fewer than the sequence reaches: its coarsest level, said.
  rig.type_into_slider("10");
  EXPECT_EQ(rig.s->level(), h.max_level());
  EXPECT_EQ(level_for_typed_faces(h, 10, 200, &said), h.max_level());
  EXPECT_NE(said.find("fewer than the outer sequence reaches"), std::string::npos) << said;
  // An odd count: no level has it; the next with fewer.
  EXPECT_EQ(h.faces_at_level(level_for_typed_faces(h, 701, 200, &said)), 700u);
  EXPECT_NE(said.find("no level has 701"), std::string::npos) << said;
}

TEST(WorkbenchKeys, AnArrowKeyOrTheWheelOverTheHullSliderMovesOneCollapse) {
  KeysGl gl;
  ASSERT_TRUE(gl.ok);
  HullRig rig;
  ASSERT_TRUE(rig.s->ready()) << rig.s->status();
  rig.frame();
  const int level = rig.s->level();
  const std::size_t faces = rig.s->coarse().face_count();
  rig.move_to(rig.item("hull"));
  rig.frame();
  rig.tap(ui::Key::Right);
  EXPECT_EQ(rig.s->level(), level + 1);
  EXPECT_EQ(rig.s->coarse().face_count(), faces - 2);  // one collapse: two faces fewer
  rig.tap(ui::Key::Left);
  EXPECT_EQ(rig.s->level(), level);
  rig.ctx.input.wheel = {0.0f, 1.0f};
  rig.frame();
  EXPECT_EQ(rig.s->level(), level + 1);
}

TEST(WorkbenchKeys, ASteppedCollapseRestoresTheLevelsMeshExactlyAndTheEndsStop) {
  KeysGl gl;
  ASSERT_TRUE(gl.ok);
  PanelOptions options;
  options.emplace_back("step_through", "1");
  HullRig rig(options);
  ASSERT_TRUE(rig.s->ready()) << rig.s->status();
  rig.frame();
  const int level = rig.s->level();
  const RawMesh before = rig.s->coarse();
  rig.ctx.input.mouse_pos = {400.0f, 860.0f};  // over the panel, over no widget: it is in front
  rig.frame();
  rig.tap(ui::Key::PageDown);
  ASSERT_EQ(rig.s->level(), level + 1);
  EXPECT_EQ(rig.s->coarse().face_count(), before.face_count() - 2);
  rig.tap(ui::Key::PageUp);
  ASSERT_EQ(rig.s->level(), level);
  EXPECT_EQ(rig.s->coarse().positions, before.positions);
  EXPECT_EQ(rig.s->coarse().triangles, before.triangles);
  // The panel's buttons do the same.
  rig.frame();
  rig.move_to(rig.item("hull on"));
  rig.frame();
  rig.click();
  EXPECT_EQ(rig.s->level(), level + 1);
  rig.move_to(rig.item("hull back"));
  rig.frame();
  rig.click();
  EXPECT_EQ(rig.s->level(), level);
  EXPECT_EQ(rig.s->coarse().positions, before.positions);
  EXPECT_EQ(rig.s->coarse().triangles, before.triangles);
  // Either end stops there.
  const int top = rig.s->hull().max_level();
  rig.s->set_level(top);
  rig.ctx.input.mouse_pos = {400.0f, 860.0f};
  rig.frame();
  rig.tap(ui::Key::PageDown);
  EXPECT_EQ(rig.s->level(), top);
  rig.s->set_level(0);
  rig.frame();
  rig.tap(ui::Key::PageUp);
  EXPECT_EQ(rig.s->level(), 0);
  // Play runs on at its speed and stops at the coarsest level.
  rig.s->set_level(top - 3);
  rig.tap(ui::Key::Space);
  for (int i = 0; i < 120 && rig.s->level() < top; ++i) rig.frame();
  EXPECT_EQ(rig.s->level(), top);
  rig.frame();
  rig.frame();
  EXPECT_FALSE(rig.v.animating) << "paused at the end";
}

TEST(WorkbenchKeys, TheBoxFilterAveragesBlocksWithPremultipliedAlpha) {
  // 4 x 2 pixels, ss 2: two output pixels.
  std::vector<std::uint8_t> src = {
      255, 0, 0, 255, 0, 0, 255, 255, 10, 10, 10, 0,  10, 10, 10, 0,
      255, 0, 0, 255, 0, 0, 255, 255, 200, 200, 200, 255, 10, 10, 10, 0,
  };
  const std::vector<std::uint8_t> t = box_downsample(src, 4, 2, 2, nullptr);
  ASSERT_EQ(t.size(), 8u);
  EXPECT_EQ(t[0], 128);  // half red, half blue, opaque
  EXPECT_EQ(t[2], 128);
  EXPECT_EQ(t[3], 255);
  EXPECT_EQ(t[4], 200);  // one opaque texel of four: its colour, a quarter covered
  EXPECT_EQ(t[7], 64);
  const float bg[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  const std::vector<std::uint8_t> o = box_downsample(src, 4, 2, 2, bg);
  EXPECT_EQ(o[4], 50);  // over black: a quarter of 200
  EXPECT_EQ(o[7], 255);
}

TEST(WorkbenchKeys, TheViewportRenderedOffscreenHasTheSizeAskedForAndItsBackground) {
  KeysGl gl;
  ASSERT_TRUE(gl.ok);
  HullRig rig;
  ASSERT_TRUE(rig.s->ready()) << rig.s->status();
  frame_bounds(rig.v.orbit, glm::dvec3(-1.2), glm::dvec3(1.2), 1.6);
  ViewportShot shot;
  shot.width = 160, shot.height = 100, shot.supersample = 3;
  const std::vector<std::uint8_t> a = render_viewport_shot(*rig.s, rig.v, shot);
  ASSERT_EQ(a.size(), 160u * 100u * 4u);
  EXPECT_EQ(a[3], 0) << "a transparent corner";
  const std::size_t mid = (50u * 160u + 80u) * 4u;
  EXPECT_EQ(a[mid + 3], 255) << "the sphere in the middle";
  shot.transparent = false;
  const std::vector<std::uint8_t> b = render_viewport_shot(*rig.s, rig.v, shot);
  EXPECT_EQ(b[3], 255) << "a solid corner";
  EXPECT_NEAR(b[0], 0.12 * 255, 1.0);
  // 4x: halved twice on the GPU; the same picture as 3x, within the filters' difference.
  shot.supersample = 4;
  const std::vector<std::uint8_t> c = render_viewport_shot(*rig.s, rig.v, shot);
  ASSERT_EQ(c.size(), b.size());
  EXPECT_EQ(c[3], 255);
  EXPECT_NEAR(c[0], 0.12 * 255, 1.0);
  EXPECT_EQ(c[mid + 3], 255);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[mid + k], b[mid + k], 6) << "the sphere's middle, channel " << k;
  shot.transparent = true;
  const std::vector<std::uint8_t> d = render_viewport_shot(*rig.s, rig.v, shot);
  EXPECT_EQ(d[3], 0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d[mid + k], a[mid + k], 6) << "transparent, channel " << k;
  shot.width = 100000;
  EXPECT_THROW(render_viewport_shot(*rig.s, rig.v, shot), std::exception);
}

}  // namespace
