// Tests of the image view (ui/image_view.h) and the plots (ui/plot.h, ui/plot_axis.h), headless:
// scripted input frame by frame, assertions on the view state, the read-outs, the plot's laid-out
// result and the draw lists.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "ui/context.h"
#include "ui/draw_list.h"
#include "ui/image_view.h"
#include "ui/layout.h"
#include "ui/plot.h"
#include "ui/plot_axis.h"
#include "uitest_harness.h"

namespace {

constexpr ui::TextureId kTex = 77;  // not the font texture (0)

// One window "Views", 700 × 560, that exists (and can be hovered) from the second frame on.
struct Harness : uitest::Harness {
  Harness() : uitest::Harness("Views", {700.0f, 560.0f}) { frame([] {}); }
};

ui::Vec2 center_of(const ui::Rect& r) { return {(r.x0 + r.x1) * 0.5f, (r.y0 + r.y1) * 0.5f}; }

// ---------------------------------------------------------------------------------------------
// Image view

// A 40 × 20 texture in a 200 × 100 frame: the fit zoom is exactly 5 and the image fills the frame.
struct ImageFixture {
  Harness h;
  ui::ImageViewState state;
  ui::ImageReadout px;
  ui::Rect frame;
  bool changed = false;
  int tex_w = 40, tex_h = 20;
  ui::Vec2 size{200.0f, 100.0f};
  bool use_state = true;

  void run() {
    h.frame([&] {
      changed = ui::image_view(h.ctx, "img", kTex, tex_w, tex_h, size, use_state ? &state : nullptr, &px);
      frame = h.ctx.current_window()->last_item;
    });
  }
  // The mouse to p, then a frame.
  void move(ui::Vec2 p) {
    h.move(p);
    run();
  }
  // The screen position of continuous texel (tx, ty) under the current view.
  ui::Vec2 at(float tx, float ty) const { return ui::image_to_screen(frame, state, {tx, ty}); }
};

// The image quad of the last frame: the four vertices of the command drawing `kTex`.
std::vector<ui::DrawVertex> image_vertices(const ui::DrawList& dl) {
  std::vector<ui::DrawVertex> out;
  for (const ui::DrawCommand& cmd : dl.commands) {
    if (cmd.texture != kTex) continue;
    for (std::uint32_t i = cmd.element_offset; i < cmd.element_offset + cmd.element_count; ++i) {
      const ui::DrawVertex& v = dl.vertices[dl.indices[i]];
      bool seen = false;
      for (const ui::DrawVertex& o : out) seen |= o.x == v.x && o.y == v.y;
      if (!seen) out.push_back(v);
    }
  }
  return out;
}

TEST(UiImageView, FitShowsTheWholeImageAndReadsOutTexels) {
  ImageFixture f;
  f.run();
  EXPECT_EQ(f.frame.width(), 200.0f);
  EXPECT_EQ(f.frame.height(), 100.0f);
  EXPECT_TRUE(f.state.fit);
  EXPECT_FLOAT_EQ(f.state.zoom, 5.0f);
  EXPECT_FLOAT_EQ(f.state.center.x, 20.0f);
  EXPECT_FLOAT_EQ(f.state.center.y, 10.0f);
  EXPECT_FALSE(f.px.valid) << "the mouse is far away";

  f.move({f.frame.x0 + 5.0f * 7 + 2.5f, f.frame.y0 + 5.0f * 3 + 2.5f});  // centre of texel (7, 3)
  ASSERT_TRUE(f.px.valid);
  EXPECT_EQ(f.px.x, 7);
  EXPECT_EQ(f.px.y, 3);
  EXPECT_NEAR(f.px.texel.x, 7.5f, 1e-4f);

  f.move({f.frame.x1 - 0.5f, f.frame.y1 - 0.5f});  // last pixel: the bottom-right texel
  ASSERT_TRUE(f.px.valid);
  EXPECT_EQ(f.px.x, 39);
  EXPECT_EQ(f.px.y, 19);

  f.move({f.frame.x0 + 0.25f, f.frame.y0 + 4.9f});
  ASSERT_TRUE(f.px.valid);
  EXPECT_EQ(f.px.x, 0);
  EXPECT_EQ(f.px.y, 0);

  f.move({f.frame.x1 + 3.0f, f.frame.y0 + 10.0f});  // right of the frame
  EXPECT_FALSE(f.px.valid);
}

TEST(UiImageView, ReadOutIsInvalidOverTheFrameButOffTheImage) {
  ImageFixture f;
  f.tex_w = f.tex_h = 40;  // square: fit zoom 2.5, the image spans x in [50, 150) of the frame
  f.run();
  EXPECT_FLOAT_EQ(f.state.zoom, 2.5f);
  f.move({f.frame.x0 + 20.0f, f.frame.y0 + 50.0f});
  EXPECT_FALSE(f.px.valid);
  f.move({f.frame.x0 + 51.0f, f.frame.y0 + 99.0f});
  ASSERT_TRUE(f.px.valid);
  EXPECT_EQ(f.px.x, 0);
  EXPECT_EQ(f.px.y, 39);
}

TEST(UiImageView, WheelZoomKeepsTheTexelUnderTheMouse) {
  ImageFixture f;
  f.run();
  const ui::Vec2 mouse = f.at(12.3f, 7.6f);
  f.move(mouse);
  ASSERT_TRUE(f.px.valid);
  EXPECT_EQ(f.px.x, 12);
  EXPECT_EQ(f.px.y, 7);

  f.h.ctx.input.wheel = {0.0f, 2.0f};  // two lines: ×2
  f.run();
  EXPECT_TRUE(f.changed);
  EXPECT_FALSE(f.state.fit);
  EXPECT_FLOAT_EQ(f.state.zoom, 10.0f);
  const ui::Vec2 t = ui::screen_to_image(f.frame, f.state, mouse);
  EXPECT_NEAR(t.x, 12.3f, 1e-3f);
  EXPECT_NEAR(t.y, 7.6f, 1e-3f);
  EXPECT_EQ(f.px.x, 12);
  EXPECT_EQ(f.px.y, 7);
  EXPECT_NE(f.state.center.x, 20.0f) << "zooming off-centre moves the centre";

  f.h.ctx.input.wheel = {0.0f, 3.0f};
  f.run();
  EXPECT_NEAR(f.state.zoom, 10.0f * std::exp2(1.5f), 1e-3f);
  EXPECT_NEAR(ui::screen_to_image(f.frame, f.state, mouse).x, 12.3f, 1e-3f);
  EXPECT_EQ(f.px.x, 12);
  EXPECT_EQ(f.px.y, 7);

  f.h.ctx.input.wheel = {0.0f, 100.0f};
  f.run();
  EXPECT_FLOAT_EQ(f.state.zoom, ui::kImageViewMaxZoom);
  EXPECT_EQ(f.px.x, 12);
  EXPECT_EQ(f.px.y, 7);
  f.h.ctx.input.wheel = {0.0f, -200.0f};
  f.run();
  EXPECT_FLOAT_EQ(f.state.zoom, ui::kImageViewMinZoom);
  f.run();
  EXPECT_FALSE(f.changed) << "no input, no change";
}

TEST(UiImageView, LeftAndMiddleDragPanByTheMouseDelta) {
  ImageFixture f;
  f.run();
  const ui::Vec2 p0 = f.at(20.0f, 10.0f);
  f.move(p0);
  f.h.button(ui::kMouseLeft, true);
  f.run();
  EXPECT_FALSE(f.changed) << "the press itself does not pan";
  f.move(p0 + ui::Vec2{30.0f, -10.0f});
  EXPECT_TRUE(f.changed);
  EXPECT_FALSE(f.state.fit);
  EXPECT_FLOAT_EQ(f.state.center.x, 20.0f - 30.0f / 5.0f);
  EXPECT_FLOAT_EQ(f.state.center.y, 10.0f + 10.0f / 5.0f);
  const ui::Vec2 grabbed = ui::screen_to_image(f.frame, f.state, p0 + ui::Vec2{30.0f, -10.0f});
  EXPECT_NEAR(grabbed.x, 20.0f, 1e-4f) << "the grabbed image point follows the mouse";
  EXPECT_NEAR(grabbed.y, 10.0f, 1e-4f);
  EXPECT_EQ(f.h.ctx.cursor, ui::Cursor::ResizeAll);
  f.h.button(ui::kMouseLeft, false);
  f.run();
  f.move(p0);
  EXPECT_FLOAT_EQ(f.state.center.x, 14.0f) << "released: moving no longer pans";

  f.h.button(ui::kMouseMiddle, true);
  f.run();
  f.move(p0 + ui::Vec2{-5.0f, 15.0f});
  EXPECT_FLOAT_EQ(f.state.center.x, 14.0f + 1.0f);
  EXPECT_FLOAT_EQ(f.state.center.y, 12.0f - 3.0f);
  f.h.button(ui::kMouseMiddle, false);
  f.run();

  // The centre is kept over the image however far the drag goes.
  f.h.button(ui::kMouseLeft, true);
  f.run();
  f.move(p0 + ui::Vec2{5000.0f, 5000.0f});
  EXPECT_FLOAT_EQ(f.state.center.x, 0.0f);
  EXPECT_FLOAT_EQ(f.state.center.y, 0.0f);
  f.h.button(ui::kMouseLeft, false);
  f.run();
}

TEST(UiImageView, DoubleClickAndHomeResetToFit) {
  ImageFixture f;
  f.run();
  f.h.move(f.at(5.0f, 5.0f));
  f.h.ctx.input.wheel = {0.0f, 4.0f};
  f.run();
  ASSERT_FALSE(f.state.fit);
  ASSERT_FLOAT_EQ(f.state.zoom, 20.0f);
  f.h.button(ui::kMouseLeft, true);
  f.run();
  f.h.button(ui::kMouseLeft, false);
  f.run();
  EXPECT_FALSE(f.state.fit) << "one click is not a reset";
  f.h.button(ui::kMouseLeft, true);
  f.run();
  EXPECT_TRUE(f.changed);
  EXPECT_TRUE(f.state.fit);
  EXPECT_FLOAT_EQ(f.state.zoom, 5.0f);
  EXPECT_FLOAT_EQ(f.state.center.x, 20.0f);
  f.h.button(ui::kMouseLeft, false);
  f.run();

  f.h.ctx.input.wheel = {0.0f, 2.0f};
  f.run();
  ASSERT_FALSE(f.state.fit);
  f.h.ctx.input.set_key(ui::Key::Home, true);
  f.run();
  f.h.ctx.input.set_key(ui::Key::Home, false);
  EXPECT_TRUE(f.state.fit);
  EXPECT_FLOAT_EQ(f.state.zoom, 5.0f);
}

TEST(UiImageView, StatePersistsInWindowStorageWithoutACallerState) {
  ImageFixture f;
  f.use_state = false;
  f.run();
  const ui::Vec2 anchor = center_of(f.frame) + ui::Vec2{40.0f, 20.0f};
  f.h.move(anchor);
  f.h.ctx.input.wheel = {0.0f, 2.0f};
  f.run();
  EXPECT_TRUE(f.changed);
  // The same zoom computed with the pure helpers predicts the next frames' read-outs.
  ui::ImageViewState expect;
  ui::image_view_fit(&expect, f.frame, 40, 20);
  ui::image_view_zoom_at(&expect, f.frame, 40, 20, anchor, 10.0f);
  const ui::Vec2 probe{f.frame.x0 + 3.0f, f.frame.y0 + 97.0f};
  const ui::Vec2 t = ui::screen_to_image(f.frame, expect, probe);
  f.move(probe);
  f.run();
  ASSERT_TRUE(f.px.valid);
  EXPECT_EQ(f.px.x, static_cast<int>(std::floor(t.x)));
  EXPECT_EQ(f.px.y, static_cast<int>(std::floor(t.y)));
  EXPECT_NE(f.px.x, 0) << "at fit the probe would read texel (0, 19)";
}

TEST(UiImageView, QuadStaysInsideTheFrameWithUvsOfTheVisiblePart) {
  ImageFixture f;
  f.run();
  {
    const std::vector<ui::DrawVertex> q = image_vertices(f.h.draw_list());
    ASSERT_EQ(q.size(), 4u);
    for (const ui::DrawVertex& v : q) {
      EXPECT_TRUE(v.u == 0.0f || v.u == 1.0f) << "at fit the whole image shows";
      EXPECT_TRUE(v.v == 0.0f || v.v == 1.0f);
    }
  }
  // Zoom ×4 about a point near the top-left corner, then pan: only part of the image shows.
  f.h.move(f.at(3.0f, 2.0f));
  f.h.ctx.input.wheel = {0.0f, 4.0f};
  f.run();
  f.h.button(ui::kMouseLeft, true);
  f.run();
  f.move(f.at(3.0f, 2.0f) + ui::Vec2{37.0f, 11.0f});
  f.h.button(ui::kMouseLeft, false);
  f.move({-100.0f, -100.0f});
  const std::vector<ui::DrawVertex> q = image_vertices(f.h.draw_list());
  ASSERT_EQ(q.size(), 4u);
  float umin = 1, umax = 0, vmin = 1, vmax = 0;
  for (const ui::DrawVertex& v : q) {
    EXPECT_GE(v.x, f.frame.x0);
    EXPECT_LE(v.x, f.frame.x1);
    EXPECT_GE(v.y, f.frame.y0);
    EXPECT_LE(v.y, f.frame.y1);
    EXPECT_GE(v.u, 0.0f);
    EXPECT_LE(v.u, 1.0f);
    EXPECT_GE(v.v, 0.0f);
    EXPECT_LE(v.v, 1.0f);
    // Each corner's uv is the texel under it, over the texture size.
    const ui::Vec2 t = ui::screen_to_image(f.frame, f.state, {v.x, v.y});
    EXPECT_NEAR(v.u, t.x / 40.0f, 1e-5f);
    EXPECT_NEAR(v.v, t.y / 20.0f, 1e-5f);
    umin = std::min(umin, v.u), umax = std::max(umax, v.u);
    vmin = std::min(vmin, v.v), vmax = std::max(vmax, v.v);
  }
  EXPECT_GT(umin, 0.0f) << "the left of the image is panned out of view";
  EXPECT_LT(umax - umin, 0.5f) << "zoomed ×4: a quarter of the width shows";
  EXPECT_NEAR(umax - umin, 0.25f, 1e-4f);
  EXPECT_NEAR(vmax - vmin, 0.25f, 1e-4f);
  const ui::Rect content = f.h.ctx.find_window(ui::hash_label("Views", ui::kIdRootSeed))->content_rect;
  for (const ui::DrawCommand& cmd : f.h.draw_list().commands) {
    if (cmd.texture != kTex) continue;
    EXPECT_EQ(cmd.clip, content) << "no clip command of its own: the uvs crop the image";
  }
}

TEST(UiImageView, PixelGridAppearsFromZoom8) {
  ImageFixture f;
  f.run();
  const std::size_t fit_indices = f.h.draw_list().indices.size();
  f.h.move(center_of(f.frame));
  f.h.ctx.input.wheel = {0.0f, 2.0f};  // ×2 about the centre: zoom 10, centre still (20, 10)
  f.run();
  ASSERT_FLOAT_EQ(f.state.zoom, 10.0f);
  f.move({-100.0f, -100.0f});  // no hovered-texel outline
  // Visible texels [10, 30] × [5, 15]: 21 vertical and 11 horizontal lines, one quad each.
  EXPECT_EQ(f.h.draw_list().indices.size(), fit_indices + (21 + 11) * 6);
}

TEST(UiImageView, EmptyTextureDrawsAFrameAndNothingElse) {
  for (const auto& dims : {std::pair<int, int>{0, 20}, {40, 0}, {-3, -7}}) {
    ImageFixture f;
    f.tex_w = dims.first;
    f.tex_h = dims.second;
    const ui::ImageViewState before = f.state;
    f.run();
    f.h.move(center_of(f.frame));
    f.h.ctx.input.wheel = {0.0f, 3.0f};
    f.run();
    f.h.button(ui::kMouseLeft, true);
    f.run();
    f.move(center_of(f.frame) + ui::Vec2{10.0f, 10.0f});
    EXPECT_FALSE(f.changed);
    EXPECT_FALSE(f.px.valid);
    EXPECT_EQ(f.state.zoom, before.zoom);
    EXPECT_TRUE(image_vertices(f.h.draw_list()).empty());
    EXPECT_GT(f.frame.height(), 0.0f);
    for (const ui::DrawVertex& v : f.h.draw_list().vertices) {
      ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
    }
  }
  // Default size with no texture: content width, a finite default height.
  ImageFixture g;
  g.tex_w = 0;
  g.size = {0.0f, 0.0f};
  g.run();
  EXPECT_GT(g.frame.width(), 100.0f);
  EXPECT_GT(g.frame.height(), 0.0f);
  EXPECT_TRUE(std::isfinite(g.frame.height()));
}

TEST(UiImageView, PureHelpersRoundTripAndFit) {
  const ui::Rect frame{10.0f, 20.0f, 330.0f, 260.0f};
  EXPECT_FLOAT_EQ(ui::image_fit_zoom(frame, 64, 32), 5.0f);   // min(320 / 64, 240 / 32)
  EXPECT_FLOAT_EQ(ui::image_fit_zoom(frame, 16, 60), 4.0f);
  EXPECT_FLOAT_EQ(ui::image_fit_zoom(frame, 0, 60), 1.0f);
  float lo, hi;
  ui::image_zoom_limits(frame, 100000, 10, &lo, &hi);
  EXPECT_FLOAT_EQ(lo, 320.0f / 100000.0f) << "a huge image can still be fitted";
  EXPECT_FLOAT_EQ(hi, ui::kImageViewMaxZoom);
  ui::ImageViewState s;
  s.zoom = 3.0f;
  s.center = {7.0f, 4.5f};
  const ui::Vec2 p = ui::image_to_screen(frame, s, {7.0f, 4.5f});
  EXPECT_FLOAT_EQ(p.x, 170.0f);
  EXPECT_FLOAT_EQ(p.y, 140.0f);
  const ui::Vec2 t = ui::screen_to_image(frame, s, {200.0f, 110.0f});
  EXPECT_FLOAT_EQ(t.x, 17.0f);
  EXPECT_FLOAT_EQ(t.y, -5.5f);
  ui::image_view_pan(&s, {9.0f, -6.0f}, 64, 32);  // the image moves right and up
  EXPECT_FLOAT_EQ(s.center.x, 4.0f);
  EXPECT_FLOAT_EQ(s.center.y, 6.5f);
  ui::image_view_pan(&s, {30.0f, 0.0f}, 64, 32);
  EXPECT_FLOAT_EQ(s.center.x, 0.0f) << "4 − 10 clamps to the image's left edge";
}

// ---------------------------------------------------------------------------------------------
// Plot axes: ranges, ticks, labels, mapping

std::string tick_label(double v, int precision) {
  char buf[48];
  ui::format_tick(v, precision, buf, sizeof buf);
  return buf;
}

std::vector<std::string> labels(const ui::AxisTicks& t) {
  std::vector<std::string> out;
  for (double v : t.major) out.push_back(tick_label(v, t.precision));
  return out;
}

TEST(UiPlotAxis, NiceStepsAreOneTwoFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(1.0, 5), 0.2);
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(1.0, 10), 0.1);
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(1.0, 4), 0.2) << "0.25 is nearer 0.2 than 0.5 on a log scale";
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(1.0, 3), 0.5);
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(1251.0, 3), 500.0);
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(1251.0, 6), 200.0);
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(1251.0, 10), 100.0);
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(12.0, 1), 10.0);
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(0.0041, 5), 0.001);
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(7.0, 1), 5.0);
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(7.1, 1), 10.0);
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(0.0, 5), 0.0);
  EXPECT_DOUBLE_EQ(ui::nice_tick_step(std::numeric_limits<double>::quiet_NaN(), 5), 0.0);
}

TEST(UiPlotAxis, LinearTicksForSeveralRanges) {
  ui::AxisTicks t;
  ui::linear_ticks(0.0, 1.0, 5, &t);
  EXPECT_EQ(t.major, (std::vector<double>{0.0, 0.2, 0.4, 0.6, 0.8, 1.0})) << "exact decimals";
  EXPECT_EQ(labels(t), (std::vector<std::string>{"0", "0.2", "0.4", "0.6", "0.8", "1"}));

  ui::linear_ticks(0.003, 0.0071, 5, &t);
  EXPECT_EQ(t.major, (std::vector<double>{0.003, 0.004, 0.005, 0.006, 0.007}));
  EXPECT_EQ(labels(t), (std::vector<std::string>{"0.003", "0.004", "0.005", "0.006", "0.007"}));
  ui::linear_ticks(0.003, 0.0071, 10, &t);
  ASSERT_EQ(t.major.size(), 9u);
  EXPECT_EQ(t.major[1], 0.0035);
  EXPECT_EQ(tick_label(t.major[1], t.precision), "0.0035");

  ui::linear_ticks(-17.0, 1234.0, 6, &t);
  EXPECT_EQ(t.major, (std::vector<double>{0, 200, 400, 600, 800, 1000, 1200}));
  EXPECT_EQ(labels(t).back(), "1200") << "not 1.2e+03";
  ui::linear_ticks(-17.0, 1234.0, 3, &t);
  EXPECT_EQ(t.major, (std::vector<double>{0, 500, 1000}));
  ui::linear_ticks(-17.0, 1234.0, 10, &t);
  ASSERT_EQ(t.major.size(), 13u);  // 0, 100, ..., 1200
  EXPECT_EQ(t.major[7], 700.0);

  ui::linear_ticks(0.1, 0.7, 6, &t);
  ASSERT_EQ(t.major.size(), 7u);
  EXPECT_EQ(t.major[2], 0.3) << "3/10, not 3 × 0.1";

  ui::linear_ticks(-2.5, -0.5, 4, &t);
  EXPECT_EQ(t.major, (std::vector<double>{-2.5, -2.0, -1.5, -1.0, -0.5}));
  EXPECT_EQ(labels(t), (std::vector<std::string>{"-2.5", "-2", "-1.5", "-1", "-0.5"}));

  ui::linear_ticks(1e7, 5e7, 4, &t);
  EXPECT_EQ(labels(t), (std::vector<std::string>{"1e7", "2e7", "3e7", "4e7", "5e7"}));

  ui::linear_ticks(1.0, 1.0, 5, &t);
  EXPECT_TRUE(t.major.empty());
}

TEST(UiPlotAxis, LogTicksAreDecadesWithMinorTicks) {
  ui::AxisTicks t;
  ui::log_ticks(1e-3, 5e2, 8, &t);
  ASSERT_EQ(t.major.size(), 6u);
  const double decades[6] = {1e-3, 1e-2, 1e-1, 1.0, 10.0, 100.0};
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(t.major[static_cast<std::size_t>(i)], decades[i]);
  EXPECT_EQ(labels(t), (std::vector<std::string>{"0.001", "0.01", "0.1", "1", "10", "100"}));
  // 2..9 in each of the 5 whole decades, then 200, 300, 400, 500.
  ASSERT_EQ(t.minor.size(), 5u * 8u + 4u);
  EXPECT_DOUBLE_EQ(t.minor.front(), 2e-3);
  EXPECT_DOUBLE_EQ(t.minor.back(), 500.0);
  for (double v : t.minor) {
    EXPECT_GE(v, 1e-3);
    EXPECT_LE(v, 5e2);
  }

  ui::log_ticks(1e-3, 5e2, 2, &t);  // too many decades: every third one, no minor ticks
  ASSERT_EQ(t.major.size(), 2u);
  EXPECT_DOUBLE_EQ(t.major[0], 1e-3);
  EXPECT_DOUBLE_EQ(t.major[1], 1.0);
  EXPECT_TRUE(t.minor.empty());

  ui::log_ticks(1e-7, 1e7, 20, &t);
  EXPECT_EQ(labels(t).front(), "1e-7");
  EXPECT_EQ(labels(t).back(), "1e7");

  ui::log_ticks(2.0, 7.0, 5, &t);  // no power of ten inside: linear fallback
  EXPECT_EQ(t.major, (std::vector<double>{2, 3, 4, 5, 6, 7}));

  ui::log_ticks(-1.0, 10.0, 5, &t);
  EXPECT_TRUE(t.major.empty());
}

TEST(UiPlotAxis, FormatTickIsCompact) {
  EXPECT_EQ(tick_label(1e-5, 4), "1e-5");
  EXPECT_EQ(tick_label(1e6, 4), "1e6");
  EXPECT_EQ(tick_label(2.5e-12, 3), "2.5e-12");
  EXPECT_EQ(tick_label(-0.0, 3), "0");
  EXPECT_EQ(tick_label(0.30000000000000004, 1), "0.3");
  char small[4];
  EXPECT_EQ(ui::format_tick(123456.0, 6, small, sizeof small), 3);
  EXPECT_EQ(std::string(small), "123");
}

TEST(UiPlotAxis, AutoRangePadsDegenerateData) {
  ui::PlotRange r = ui::plot_auto_range(0.0, 10.0, false);
  EXPECT_DOUBLE_EQ(r.lo, -0.5);
  EXPECT_DOUBLE_EQ(r.hi, 10.5);
  r = ui::plot_auto_range(5.0, 5.0, false);
  EXPECT_DOUBLE_EQ(r.lo, 4.5);
  EXPECT_DOUBLE_EQ(r.hi, 5.5);
  r = ui::plot_auto_range(-2.0, -2.0, false);
  EXPECT_DOUBLE_EQ(r.lo, -2.2);
  EXPECT_DOUBLE_EQ(r.hi, -1.8);
  r = ui::plot_auto_range(0.0, 0.0, false);
  EXPECT_DOUBLE_EQ(r.lo, -1.0);
  EXPECT_DOUBLE_EQ(r.hi, 1.0);
  r = ui::plot_auto_range(3.0, 3.0, true);
  EXPECT_NEAR(r.lo, 3.0 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(r.hi, 3.0 * std::sqrt(10.0), 1e-12);
  r = ui::plot_auto_range(1e-3, 1e3, true);  // 6 decades, 5 % of them on each side
  EXPECT_NEAR(std::log10(r.lo), -3.3, 1e-12);
  EXPECT_NEAR(std::log10(r.hi), 3.3, 1e-12);
  const double inf = std::numeric_limits<double>::infinity();
  r = ui::plot_auto_range(inf, -inf, false);  // no data
  EXPECT_DOUBLE_EQ(r.lo, 0.0);
  EXPECT_DOUBLE_EQ(r.hi, 1.0);
  r = ui::plot_auto_range(inf, -inf, true);
  EXPECT_DOUBLE_EQ(r.lo, 1.0);
  EXPECT_DOUBLE_EQ(r.hi, 10.0);
}

TEST(UiPlotAxis, MappingLinearAndLog) {
  const ui::AxisMapping y{0.0, 10.0, 200.0f, 0.0f, false};  // a y axis: up is smaller y
  EXPECT_FLOAT_EQ(y.to_screen(0.0), 200.0f);
  EXPECT_FLOAT_EQ(y.to_screen(2.5), 150.0f);
  EXPECT_FLOAT_EQ(y.to_screen(10.0), 0.0f);
  EXPECT_NEAR(y.to_value(50.0f), 7.5, 1e-9);
  const ui::AxisMapping x{1.0, 1000.0, 0.0f, 300.0f, true};
  EXPECT_FLOAT_EQ(x.to_screen(10.0), 100.0f);
  EXPECT_FLOAT_EQ(x.to_screen(100.0), 200.0f);
  EXPECT_NEAR(x.to_value(150.0f), std::sqrt(1000.0), 1e-9);
  EXPECT_TRUE(std::isnan(x.to_screen(0.0)));
  EXPECT_TRUE(std::isnan(x.to_screen(-4.0)));
  EXPECT_FLOAT_EQ(x.to_screen(1e300), 30000.0f);
  EXPECT_FLOAT_EQ(y.to_screen(1e300), -1e5f) << "far values clamp to finite pixels";
  EXPECT_FLOAT_EQ(y.to_screen(-1e300), 200.0f + 1e5f);
}

// ---------------------------------------------------------------------------------------------
// Plot widget

// The plot's result copied out of a frame (the reference is only valid until the next plot).
struct PlotRun {
  ui::PlotResult result;
  std::size_t indices_before = 0, indices_after = 0;
};

PlotRun run_plot(Harness& h, const ui::PlotAxes& axes, const std::function<void()>& series,
                 ui::Vec2 size = {500.0f, 320.0f}) {
  PlotRun out;
  h.frame([&] {
    out.indices_before = h.ctx.current_window()->draw_list.indices.size();
    if (ui::begin_plot(h.ctx, "Speed against error", size, axes)) {
      series();
      out.result = ui::end_plot(h.ctx);
    }
    out.indices_after = h.ctx.current_window()->draw_list.indices.size();
  });
  return out;
}

// The commands of the window's draw list that hold any of the plot's triangles.
int plot_commands(const ui::DrawList& dl, const PlotRun& run, std::vector<ui::Rect>* clips = nullptr) {
  int n = 0;
  for (const ui::DrawCommand& cmd : dl.commands) {
    const std::size_t b = cmd.element_offset, e = b + cmd.element_count;
    if (cmd.element_count > 0 && b < run.indices_after && e > run.indices_before) {
      ++n;
      if (clips) clips->push_back(cmd.clip);
    }
  }
  return n;
}

void expect_finite_geometry(const ui::DrawList& dl) {
  for (const ui::DrawVertex& v : dl.vertices) ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
}

TEST(UiPlot, AutoRangeCoversAllSeriesAndTheirPointsLieInTheArea) {
  Harness h;
  const float ax[4] = {1.0f, 2.0f, 3.0f, 4.0f}, ay[4] = {0.5f, 0.25f, 0.2f, 0.1f};
  const float bx[3] = {-3.0f, 0.5f, 9.0f}, by[3] = {2.0f, 1.0f, -0.75f};
  const PlotRun run = run_plot(h, {}, [&] {
    ui::plot_line(h.ctx, "a", ax, ay, 4);
    ui::plot_scatter(h.ctx, "b", bx, by, 3);
  });
  const ui::PlotResult& r = run.result;
  EXPECT_EQ(r.series_count, 2);
  EXPECT_EQ(r.points_drawn, 7);
  EXPECT_EQ(r.points_skipped, 0);
  // [−3, 9] and [−0.75, 2], each padded by 5 % of its span.
  EXPECT_DOUBLE_EQ(r.x.lo, -3.0 - 0.6);
  EXPECT_DOUBLE_EQ(r.x.hi, 9.0 + 0.6);
  EXPECT_DOUBLE_EQ(r.y.lo, -0.75 - 0.1375);
  EXPECT_DOUBLE_EQ(r.y.hi, 2.0 + 0.1375);
  for (int i = 0; i < 3; ++i) {
    const ui::Vec2 p{r.x.to_screen(bx[i]), r.y.to_screen(by[i])};
    EXPECT_TRUE(r.area.contains(p)) << i;
  }
  EXPECT_FALSE(r.clipped) << "auto-fitted data needs no clip command";
  EXPECT_EQ(plot_commands(h.draw_list(), run), 1);
  // Ticks are inside the range, and the area sits inside the frame.
  ASSERT_GE(r.x_ticks.major.size(), 3u);
  ASSERT_GE(r.y_ticks.major.size(), 3u);
  for (double t : r.x_ticks.major) EXPECT_TRUE(t >= r.x.lo && t <= r.x.hi) << t;
  EXPECT_GE(r.area.x0, r.frame.x0);
  EXPECT_LE(r.area.x1, r.frame.x1);
  EXPECT_GE(r.area.y0, r.frame.y0);
  EXPECT_LE(r.area.y1, r.frame.y1);
  EXPECT_GT(r.area.width(), 300.0f);
  EXPECT_GT(r.area.height(), 200.0f);
}

TEST(UiPlot, LogAxisSkipsNonPositiveValues) {
  Harness h;
  const float xs[6] = {1, 2, 3, 4, 5, 6}, ys[6] = {1.0f, 0.0f, -3.0f, 10.0f, 100.0f, 1e-20f};
  ui::PlotAxes axes;
  axes.log_y = true;
  const PlotRun run = run_plot(h, axes, [&] { ui::plot_line(h.ctx, "err", xs, ys, 6); });
  const ui::PlotResult& r = run.result;
  EXPECT_EQ(r.points_skipped, 2);
  EXPECT_EQ(r.points_drawn, 4);
  // y from 1e-20 to 100: about 22 decades, 5 % (1.1 decades) of padding on each side.
  const double l0 = std::log10(static_cast<double>(1e-20f)), span = 2.0 - l0;
  EXPECT_NEAR(std::log10(r.y.lo), l0 - 0.05 * span, 1e-9);
  EXPECT_NEAR(std::log10(r.y.hi), 2.0 + 0.05 * span, 1e-9);
  EXPECT_GT(r.y.lo, 0.0);
  for (double t : r.y_ticks.major) EXPECT_GT(t, 0.0);
  expect_finite_geometry(h.draw_list());

  ui::PlotAxes both;
  both.log_x = both.log_y = true;
  const float lx[4] = {-1.0f, 1e-3f, 0.1f, 500.0f}, ly[4] = {1.0f, 2.0f, 0.0f, 3.0f};
  const PlotRun run2 = run_plot(h, both, [&] { ui::plot_scatter(h.ctx, "s", lx, ly, 4); });
  EXPECT_EQ(run2.result.points_skipped, 2);
  EXPECT_EQ(run2.result.points_drawn, 2);  // (1e-3, 2) and (500, 3)
  EXPECT_LE(run2.result.x.lo, 1e-3);
  EXPECT_GE(run2.result.x.hi, 500.0);
  EXPECT_EQ(run2.result.x_ticks.major.size(), 6u) << "decades 1e-3 .. 100";
  expect_finite_geometry(h.draw_list());
}

TEST(UiPlot, NanAndInfinitePointsAreSkipped) {
  Harness h;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float xs[6] = {0, 1, nan, 3, 4, inf}, ys[6] = {1, nan, 5, 2, -inf, 3};
  const PlotRun run = run_plot(h, {}, [&] { ui::plot_line(h.ctx, "n", xs, ys, 6); });
  const ui::PlotResult& r = run.result;
  EXPECT_EQ(r.points_skipped, 4);
  EXPECT_EQ(r.points_drawn, 2);  // (0, 1) and (3, 2)
  EXPECT_DOUBLE_EQ(r.x.lo, -0.15);
  EXPECT_DOUBLE_EQ(r.x.hi, 3.15);
  EXPECT_DOUBLE_EQ(r.y.lo, 0.95);
  EXPECT_DOUBLE_EQ(r.y.hi, 2.05);
  expect_finite_geometry(h.draw_list());
}

TEST(UiPlot, OnePointOrIdenticalValuesStillGetARange) {
  Harness h;
  const float x1[1] = {5.0f}, y1[1] = {5.0f};
  PlotRun run = run_plot(h, {}, [&] { ui::plot_scatter(h.ctx, "one", x1, y1, 1); });
  EXPECT_DOUBLE_EQ(run.result.x.lo, 4.5);
  EXPECT_DOUBLE_EQ(run.result.x.hi, 5.5);
  EXPECT_GE(run.result.x_ticks.major.size(), 2u);
  EXPECT_GE(run.result.y_ticks.major.size(), 2u);
  const float xs[3] = {1, 2, 3}, same[3] = {0.25f, 0.25f, 0.25f};
  run = run_plot(h, {}, [&] { ui::plot_line(h.ctx, "flat", xs, same, 3); });
  EXPECT_DOUBLE_EQ(run.result.y.lo, 0.225);
  EXPECT_DOUBLE_EQ(run.result.y.hi, 0.275);
  EXPECT_NEAR(run.result.y.to_screen(0.25), (run.result.area.y0 + run.result.area.y1) * 0.5f, 0.5f)
      << "a flat line sits mid-height";
  run = run_plot(h, {}, [&] {});  // no series at all
  EXPECT_DOUBLE_EQ(run.result.x.lo, 0.0);
  EXPECT_DOUBLE_EQ(run.result.x.hi, 1.0);
  expect_finite_geometry(h.draw_list());
}

TEST(UiPlot, LegendListsEachLabelledSeriesWithItsColour) {
  Harness h;
  const float xs[3] = {1, 2, 3}, ys[3] = {3, 1, 2};
  const PlotRun run = run_plot(h, {}, [&] {
    ui::plot_line(h.ctx, "progressive hull", xs, ys, 3);
    ui::plot_scatter(h.ctx, "brute force##b", xs, ys, 3);
    ui::plot_line(h.ctx, "##unlabelled", xs, ys, 3);
    ui::plot_line(h.ctx, "convex", xs, ys, 3);
  });
  const ui::PlotResult& r = run.result;
  ASSERT_EQ(r.legend.size(), 3u);
  EXPECT_EQ(r.legend[0].label, "progressive hull");
  EXPECT_EQ(r.legend[1].label, "brute force");
  EXPECT_EQ(r.legend[2].label, "convex");
  EXPECT_EQ(r.legend[0].color, ui::plot_palette_color(0));
  EXPECT_EQ(r.legend[1].color, ui::plot_palette_color(1));
  EXPECT_EQ(r.legend[2].color, ui::plot_palette_color(3)) << "colours follow submission order";
  EXPECT_FALSE(r.legend[0].scatter);
  EXPECT_TRUE(r.legend[1].scatter);
  EXPECT_FALSE(r.legend_rect.empty());
  EXPECT_GE(r.legend_rect.x0, r.area.x0);
  EXPECT_LE(r.legend_rect.x1, r.area.x1);
  EXPECT_GE(r.legend_rect.y0, r.area.y0);
  EXPECT_LE(r.legend_rect.y1, r.area.y1);
  // The palette's colours are distinct.
  for (int i = 0; i < ui::kPlotPaletteSize; ++i)
    for (int j = i + 1; j < ui::kPlotPaletteSize; ++j) EXPECT_NE(ui::plot_palette_color(i), ui::plot_palette_color(j));
  EXPECT_EQ(ui::plot_palette_color(ui::kPlotPaletteSize + 2), ui::plot_palette_color(2));

  ui::PlotAxes none;
  none.legend = false;
  const PlotRun off = run_plot(h, none, [&] { ui::plot_line(h.ctx, "a", xs, ys, 3); });
  EXPECT_TRUE(off.result.legend.empty());
  EXPECT_TRUE(off.result.legend_rect.empty());
}

TEST(UiPlot, LegendAvoidsTheCornerWithThePoints) {
  Harness h;
  // Points crowd the top-right and top-left corners; the bottom-right is free.
  const float xs[6] = {0, 0.05f, 0.1f, 0.9f, 0.95f, 1}, ys[6] = {1, 0.97f, 0.95f, 0.95f, 0.97f, 1};
  const float bx[1] = {0.0f}, by[1] = {0.0f};  // and one point bottom-left
  const PlotRun run = run_plot(h, {}, [&] {
    ui::plot_scatter(h.ctx, "top", xs, ys, 6);
    ui::plot_scatter(h.ctx, "corner", bx, by, 1);
  });
  const ui::PlotResult& r = run.result;
  EXPECT_GT(r.legend_rect.x0, (r.area.x0 + r.area.x1) * 0.5f) << "right half";
  EXPECT_GT(r.legend_rect.y0, (r.area.y0 + r.area.y1) * 0.5f) << "bottom half";
}

TEST(UiPlot, FixedRangeClipsTheSeriesInOneCommandAndStaysWithinThree) {
  Harness h;
  const float xs[5] = {-10, 0, 1, 2, 30}, ys[5] = {0, 1, 4, 9, 900};
  ui::PlotAxes axes;
  axes.x_min = 0.0, axes.x_max = 2.0;
  axes.y_min = 0.0, axes.y_max = 10.0;
  const PlotRun run = run_plot(h, axes, [&] {
    ui::plot_line(h.ctx, "square", xs, ys, 5);
    ui::plot_scatter(h.ctx, "square points", xs, ys, 5);
  });
  const ui::PlotResult& r = run.result;
  EXPECT_DOUBLE_EQ(r.x.lo, 0.0);
  EXPECT_DOUBLE_EQ(r.x.hi, 2.0);
  EXPECT_DOUBLE_EQ(r.y.hi, 10.0);
  EXPECT_TRUE(r.clipped);
  std::vector<ui::Rect> clips;
  EXPECT_EQ(plot_commands(h.draw_list(), run, &clips), 3);
  int area_clips = 0;
  for (const ui::Rect& c : clips) area_clips += c == r.area;
  EXPECT_EQ(area_clips, 1) << "one command clipped to the plot area";
  expect_finite_geometry(h.draw_list());

  // Two plots one after the other: each stays within 3 commands, the window's stays small.
  const float x2[2] = {0, 1}, y2[2] = {0, 1};
  PlotRun first, second;
  h.frame([&] {
    for (int k = 0; k < 2; ++k) {
      PlotRun& pr = k == 0 ? first : second;
      h.ctx.push_id(k);
      pr.indices_before = h.ctx.current_window()->draw_list.indices.size();
      if (ui::begin_plot(h.ctx, "p", {300.0f, 200.0f}, axes)) {
        ui::plot_line(h.ctx, "l", x2, y2, 2);
        ui::end_plot(h.ctx);
      }
      pr.indices_after = h.ctx.current_window()->draw_list.indices.size();
      h.ctx.pop_id();
    }
  });
  EXPECT_LE(plot_commands(h.draw_list(), first), 3);
  EXPECT_LE(plot_commands(h.draw_list(), second), 3);
  EXPECT_EQ(h.ctx.duplicate_id_count(), 0);
}

TEST(UiPlot, HoveredPointIsReported) {
  Harness h;
  const double xs[4] = {1e-3, 1e-2, 1e-1, 1.0}, ys[4] = {40.0, 20.0, 8.0, 2.0};
  ui::PlotAxes axes;
  axes.log_x = true;
  axes.x_label = "error";
  axes.y_label = "ms";
  auto series = [&] {
    ui::plot_line(h.ctx, "hull", xs, ys, 4);
    ui::plot_scatter(h.ctx, "other", ys, xs, 4);
  };
  PlotRun run = run_plot(h, axes, series);
  const ui::Vec2 p{run.result.x.to_screen(1e-2), run.result.y.to_screen(20.0)};
  h.move(p + ui::Vec2{3.0f, -2.0f});
  run = run_plot(h, axes, series);
  const std::size_t indices_hovered = run.indices_after - run.indices_before;
  ASSERT_TRUE(run.result.hovered);
  EXPECT_EQ(run.result.hovered_series, 0);
  EXPECT_EQ(run.result.hovered_index, 1);
  EXPECT_DOUBLE_EQ(run.result.hovered_x, 1e-2);
  EXPECT_DOUBLE_EQ(run.result.hovered_y, 20.0);
  h.move(p + ui::Vec2{30.0f, 30.0f});  // inside the area, far from every point
  run = run_plot(h, axes, series);
  EXPECT_FALSE(run.result.hovered);
  EXPECT_GT(indices_hovered, run.indices_after - run.indices_before) << "the read-out is drawn";
}

}  // namespace
