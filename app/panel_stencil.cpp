// silclip — the Stencil panel: the stencil setting and the antialiasing of paper §6, step by
// step, for the viewport's eye and hull level. The stages: the silhouette edges chained into
// contours (one contour a step), the contours decomposed into short loops (one loop a step), the
// fans drawn one at a time into the winding buffer (false colour, 0 dark, each other value its
// own hue: stencil/winding_raster.h; the current fan outlined; the number under the mouse), the
// silhouette lines' alpha ramp alone (grey), and the final frame (the coarse hull clipped and
// antialiased). Back, forward, play at a speed, to the start and to the end (buttons; Space and
// PageUp/PageDown while the panel is in front); stepping past either end stops there. A step is
// drawn in render_gl() only when the step or the view changed: the first K fans are drawn again
// from an empty stencil each step (docs/benchmarks.md: a step of all the bunny's fans at
// 1600x1000 on software GL).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "panel.h"
#include "render/stencil_steps.h"
#include "step_through.h"
#include "ui/backend_gl3.h"
#include "ui/image_view.h"
#include "ui/layout.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

constexpr int kChain = kStageChain, kDecompose = kStageDecompose, kFans = kStageFans, kRamp = kStageRamp,
              kFinal = kStageFinal;

// What a picture was drawn for: the view and the step (and the hull it clips, for the frame).
struct PictureKey {
  glm::dvec3 eye{0.0}, target{0.0};
  double fov = 0;
  int width = 0, height = 0;
  std::size_t max_loop = 0;
  int hull = 0;
  const void* bake = nullptr;
  int stage = -1;
  std::size_t index = 0;
  int radius = 0;  // of the lines drawn (the picture's zoom)
  bool operator==(const PictureKey& o) const {
    return eye == o.eye && target == o.target && fov == o.fov && width == o.width && height == o.height &&
           max_loop == o.max_loop && hull == o.hull && bake == o.bake && stage == o.stage && index == o.index &&
           radius == o.radius;
  }
  bool same_view(const PictureKey& o) const {
    return eye == o.eye && target == o.target && fov == o.fov && width == o.width && height == o.height &&
           max_loop == o.max_loop;
  }
};

constexpr std::uint8_t kBackground[4] = {28, 30, 34, 255};

class StencilPanel final : public Panel {
 public:
  const char* name() const override { return "Stencil"; }

  void ui(ui::Context& ctx, Session& s, SharedView& v) override {
    what_is_this(ctx, "6", "the fans' winding numbers: non-zero is inside",
                 "Each fan from a point adds +1 per covered pixel where it turns counter-clockwise, -1 where "
                 "clockwise; the pixels with a non-zero sum (the winding number) are inside the silhouette. "
                 "The winding number: how many times the projected silhouette winds around the pixel. Step through "
                 "the contours, the loops, the fans one at a time with the buffer accumulating, the silhouette "
                 "lines' alpha ramp and the clipped hull.");
    if (!s.ready()) {
      ui::text_disabled(ctx, "The step-through waits for the model:");
      ui::text_disabled(ctx, s.status());
      return;
    }
    if (!s.has_forest()) {  // no silhouette, no fans
      ui::text_wrapped_disabled(ctx, s.hull_note());
      return;
    }
    update_steps(s, v);
    controls(ctx, v);
    char buf[320];
    describe_step(buf, sizeof buf);
    const float text_top = ctx.current_window()->cursor_y;
    ui::text(ctx, buf);
    if (ctx.item_log_enabled) {  // where the step-through stands, for tests driving the window
      std::snprintf(buf, sizeof buf, "stencil step %zu/%zu stage %d", steps_.position() + 1, steps_.total(),
                    steps_.stage());
      const ui::WindowState& win = *ctx.current_window();
      ctx.log_item(buf, {win.content_rect.x0, text_top, win.content_rect.x1, win.cursor_y});
    }

    ui::WindowState& w = *ctx.current_window();
    const float top = w.cursor_y;
    const float h = std::max(ctx.frame_height() * 4.0f, w.content_rect.y1 - top - ctx.frame_height() - 8.0f);
    ui::ImageReadout px;
    ui::image_view(ctx, "stencil", ui::Gl3Renderer::texture_id(texture_), width_, height_, {0.0f, h}, &image_, &px);
    const ui::Rect picture{w.content_rect.x0, top, w.content_rect.x1, top + h};
    if (shown_.stage == kFans) draw_winding_legend(ctx, picture, winding_min_, winding_max_);
    readout(px, buf, sizeof buf);
    ui::text(ctx, buf);
  }

  void render_gl(Session& s, SharedView& /*v*/) override {
    if (!s.has_forest() || !have_steps_ || steps_.empty()) return;
    PictureKey want = view_key_;
    want.hull = s.view_key();
    want.bake = s.bake();
    want.stage = steps_.stage(), want.index = steps_.index();
    // Lines stay visible in a picture shown shrunk: as wide as a screen pixel or more.
    want.radius = want.stage <= kFans && image_.zoom > 0.0f ? std::min(4, static_cast<int>(0.5f / image_.zoom)) : 0;
    if (want == shown_ && texture_ != 0) return;
    const auto t0 = std::chrono::steady_clock::now();
    const int w = view_.camera.width, h = view_.camera.height;
    resize_view_texture(target_, w, h);
    bind_offscreen_target(target_.target);
    glViewport(0, 0, w, h);
    std::vector<std::uint8_t> rgba;  // rows top first
    winding_.clear(), alpha_.clear();
    winding_min_ = winding_max_ = 0;
    const std::uint8_t white[4] = {255, 255, 255, 255};
    const int radius = want.radius;
    switch (want.stage) {
      case kChain:
      case kDecompose: {
        // The loops so far (blue), the current one (white), the rest faint.
        const Contours& c = want.stage == kChain ? view_.contours : view_.loops;
        rgba.resize(4 * static_cast<std::size_t>(w) * h);
        for (std::size_t i = 0; i < rgba.size(); i += 4) std::copy_n(kBackground, 4, &rgba[i]);
        const std::uint8_t later[4] = {70, 74, 82, 255}, done[4] = {90, 150, 240, 255};
        for (std::size_t k = 0; k < c.loops(); ++k)
          if (k != want.index)
            draw_window_segments(rgba, w, h, loop_outline(view_, c, k), k < want.index ? done : later, radius);
        draw_window_segments(rgba, w, h, loop_outline(view_, c, want.index), white, radius);
        break;
      }
      case kFans: {
        draw_first_fans(s.scene(), view_, want.index + 1);
        take_winding(read_stencil(target_.target), w, h, &rgba);
        draw_window_segments(rgba, w, h, fan_outline(view_, want.index), white, radius);
        break;
      }
      case kRamp: {
        draw_antialiasing_alpha(s.scene(), view_);
        alpha_ = flip_rows(ramp_alone(read_rgba(target_.target)), w, h, 1);
        rgba.resize(4 * alpha_.size());
        for (std::size_t i = 0; i < alpha_.size(); ++i) {
          const float a = static_cast<float>(alpha_[i]) / 255.0f;
          for (int k = 0; k < 3; ++k)
            rgba[4 * i + k] = static_cast<std::uint8_t>(std::lround(kBackground[k] * (1.0f - a) + 255.0f * a));
          rgba[4 * i + 3] = 255;
        }
        break;
      }
      default: {
        // The frame: its colour is premultiplied by the alpha it blended by; over the dark grey.
        render_frame(s.scene(), RenderMode::ClippedAA, view_.camera);
        std::vector<std::uint8_t> frame = flip_rows(read_rgba(target_.target), w, h, 4);
        take_winding(read_stencil(target_.target), w, h, &rgba);
        for (std::size_t i = 0; i < frame.size(); i += 4) {
          const int a = frame[i + 3];
          for (int k = 0; k < 3; ++k)
            rgba[i + k] = static_cast<std::uint8_t>(std::min(255, frame[i + k] + kBackground[k] * (255 - a) / 255));
          rgba[i + 3] = 255;
        }
        break;
      }
    }
    upload_rgba_texture(&texture_, w, h, rgba.data(), true);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    width_ = w, height_ = h, shown_ = want;
    step_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

  void release_gl() override {
    destroy_view_texture(target_);
    if (texture_) glDeleteTextures(1, &texture_);
    texture_ = 0;
    shown_ = PictureKey{};
  }

  void model_replaced() override {
    have_steps_ = false;
    shown_ = PictureKey{};
    steps_.pause();
  }

  void save_options(PanelOptions& out) const override {
    out.emplace_back("speed", std::to_string(static_cast<int>(steps_.speed)));
  }
  void load_options(const PanelOptions& in) override {
    int speed = static_cast<int>(steps_.speed);
    read_int_option(in, "speed", 1, 60, &speed);
    steps_.speed = speed;
    // Read, never saved: `view --set Stencil.step=N` opens at step N (1-based, clamped), for figures.
    read_int_option(in, "step", 1, 1 << 30, &start_step_);
  }

 private:
  // The view's pieces, again when the viewport's eye, size or the loop length changed.
  void update_steps(Session& s, SharedView& v) {
    const int w = std::max(v.viewport_w, 16), h = std::max(v.viewport_h, 16);
    const RenderCamera cam = view_camera(v, w, h);
    PictureKey k;
    k.eye = cam.eye, k.target = cam.target, k.fov = cam.fov_y_deg, k.width = w, k.height = h;
    k.max_loop = s.scene().max_loop_length;
    if (have_steps_ && k.same_view(view_key_)) return;
    const bool first = !have_steps_;
    view_ = compute_stencil_steps(s.scene(), cam);
    view_key_ = k;
    have_steps_ = true;
    steps_.set_stages(stencil_stage_steps(view_));
    // At first the step asked for (--set Stencil.step=N), else the winding buffer after every fan.
    if (first && start_step_ > 0)
      steps_.seek(static_cast<std::size_t>(start_step_ - 1));
    else if (first && !view_.fallback)
      steps_.seek(view_.contours.loops() + view_.loops.loops() + view_.fan_count() - 1);
  }

  void controls(ui::Context& ctx, SharedView& v) {
    const bool keys = ctx.shortcuts_available() && (ctx.is_current_window_hovered() || ctx.is_current_window_focused());
    step_controls(ctx, steps_, v, keys, "the first contour", "the final frame", "stencil");
  }

  void describe_step(char* buf, std::size_t n) const {
    const std::size_t i = steps_.index() + 1, of = steps_.stage_size(steps_.stage());
    const std::size_t pos = steps_.position() + 1, total = steps_.total();
    switch (view_.fallback ? kFinal : steps_.stage()) {
      case kChain:
        std::snprintf(buf, n,
                      "Step %zu/%zu. Contours chained: contour %zu of %zu (white), %zu edges;\n"
                      "the %zu silhouette edges joined end to start into closed loops.",
                      pos, total, i, of, view_.contours.loop_size(steps_.index()), view_.silhouette_edges);
        break;
      case kDecompose:
        std::snprintf(buf, n,
                      "Step %zu/%zu. Loops decomposed: loop %zu of %zu (white), %zu edges;\n"
                      "contours longer than the loop length halved by chords that cancel out.",
                      pos, total, i, of, view_.loops.loop_size(steps_.index()));
        break;
      case kFans:
        std::snprintf(buf, n,
                      "Step %zu/%zu. Fans: %zu of %zu drawn into the winding buffer;\n"
                      "the last one outlined in white (%u triangles).",
                      pos, total, i, of,
                      view_.fans.loop_first_triangle[steps_.index() + 1] - view_.fans.loop_first_triangle[steps_.index()]);
        break;
      case kRamp:
        std::snprintf(buf, n,
                      "Step %zu/%zu. Antialiasing: the silhouette lines' alpha ramp alone\n"
                      "(grey = alpha), each pixel's coverage across the outline; the wheel zooms in.",
                      pos, total);
        break;
      default:
        std::snprintf(buf, n, "%s the coarse hull where the winding number is not 0,\nblended by that alpha.",
                      view_.fallback ? "The eye is inside the original's convex hull: no steps; the original\n"
                                       "is drawn instead of"
                                     : "The final frame:");
        break;
    }
  }

  void readout(const ui::ImageReadout& px, char* buf, std::size_t n) const {
    const std::size_t at = static_cast<std::size_t>(px.y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(px.x);
    if (px.valid && at < winding_.size())
      std::snprintf(buf, n, "pixel (%d, %d): winding number %d%s  (step drawn in %.1f ms)", px.x, px.y, winding_[at],
                    winding_[at] != 0 ? ", inside" : "", step_ms_);
    else if (px.valid && at < alpha_.size())
      std::snprintf(buf, n, "pixel (%d, %d): alpha %.3f  (step drawn in %.1f ms)", px.x, px.y, alpha_[at] / 255.0,
                    step_ms_);
    else
      std::snprintf(buf, n, "%d x %d: wheel zooms, drag pans, double-click fits; step drawn in %.1f ms", width_,
                    height_, step_ms_);
  }

  // The stencil (rows bottom first) into winding_ (rows top first) and its false colour.
  void take_winding(const std::vector<std::uint8_t>& st, int w, int h, std::vector<std::uint8_t>* rgba) {
    winding_.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    rgba->resize(4 * winding_.size());
    int lo = 0, hi = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * w + x;
        const std::int8_t n = static_cast<std::int8_t>(st[static_cast<std::size_t>(h - 1 - y) * w + x]);
        winding_[i] = n;
        lo = std::min<int>(lo, n), hi = std::max<int>(hi, n);
        winding_colour(n, &(*rgba)[4 * i]);
      }
    winding_min_ = lo, winding_max_ = hi;
  }

  StepThrough steps_;
  StencilSteps view_;
  PictureKey view_key_, shown_;
  bool have_steps_ = false;
  ViewTexture target_;                // the step's GL drawing, at the viewport's size
  std::vector<std::int8_t> winding_;  // rows top first, width_ x height_ (fan and frame steps)
  std::vector<std::uint8_t> alpha_;   // rows top first (the ramp step)
  int width_ = 0, height_ = 0;
  GLuint texture_ = 0;                // the step's picture
  ui::ImageViewState image_;
  int winding_min_ = 0, winding_max_ = 0;
  double step_ms_ = 0;
  int start_step_ = 0;  // the first view's step, 1-based (0: after the last fan)
};

}  // namespace

std::unique_ptr<Panel> make_stencil_panel() { return std::make_unique<StencilPanel>(); }

}  // namespace silclip
