// silclip — the Stencil panel: the winding numbers that the silhouette's fans leave in the
// stencil buffer (paper 6) for the viewport's view, in false colour (0 dark, each other value
// its own hue: stencil/winding_raster.h), with the number under the mouse. The coarse hull is
// drawn where it is not 0. Its render_gl() renders the viewport's view in Stencil mode at the
// viewport's size (or takes the viewport's own read-back when it is in that mode).
#include <cstdio>

#include "panel.h"
#include "ui/backend_gl3.h"
#include "ui/image_view.h"
#include "ui/layout.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

class StencilPanel final : public Panel {
 public:
  const char* name() const override { return "Stencil"; }

  void ui(ui::Context& ctx, Session& s, SharedView& /*v*/) override {
    if (!s.ready()) {
      ui::text_disabled(ctx, s.status());
      return;
    }
    char buf[200];
    std::snprintf(buf, sizeof buf, "winding numbers %d ... %d; the coarse hull is drawn where they are not 0",
                  winding_min_, winding_max_);
    ui::text_disabled(ctx, buf);
    const float h = std::max(ctx.frame_height() * 4.0f,
                             ctx.current_window()->content_rect.y1 - ctx.current_window()->cursor_y - ctx.frame_height() - 8.0f);
    ui::ImageReadout px;
    ui::image_view(ctx, "stencil", ui::Gl3Renderer::texture_id(texture_), width_, height_, {0.0f, h}, &image_, &px);
    if (px.valid && !winding_.empty())
      std::snprintf(buf, sizeof buf, "pixel (%d, %d): winding number %d", px.x, px.y,
                    winding_[static_cast<std::size_t>(px.y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(px.x)]);
    else
      std::snprintf(buf, sizeof buf, "%d x %d: wheel zooms, drag pans, double-click fits", width_, height_);
    ui::text(ctx, buf);
  }

  void render_gl(Session& s, SharedView& v) override {
    if (!s.ready() || v.viewport_w <= 0 || v.viewport_h <= 0) return;
    // The viewport's view in Stencil mode: the winding number of every pixel (paper 6). The
    // viewport in stencil mode has just made the same picture (same camera and size).
    resize_view_texture(view_, v.viewport_w, v.viewport_h);
    std::vector<std::uint8_t> st = std::move(v.viewport_stencil);  // rows bottom first
    v.viewport_stencil.clear();
    if (st.empty()) {
      bind_offscreen_target(view_.target);
      render_frame(s.scene(), RenderMode::Stencil, view_camera(v, v.viewport_w, v.viewport_h));
      st = read_stencil(view_.target);
    }
    const int w = view_.width, h = view_.height;
    winding_.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    int lo = 0, hi = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::int8_t n = static_cast<std::int8_t>(st[static_cast<std::size_t>(h - 1 - y) * w + x]);
        winding_[static_cast<std::size_t>(y) * w + x] = n;
        lo = std::min<int>(lo, n), hi = std::max<int>(hi, n);
      }
    width_ = w, height_ = h, winding_min_ = lo, winding_max_ = hi;
    std::vector<std::uint8_t> rgba(winding_.size() * 4);
    for (std::size_t i = 0; i < winding_.size(); ++i) winding_colour(winding_[i], &rgba[4 * i]);
    upload_rgba_texture(&texture_, w, h, rgba.data(), true);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  void release_gl() override {
    destroy_view_texture(view_);
    if (texture_) glDeleteTextures(1, &texture_);
    texture_ = 0;
  }

 private:
  ViewTexture view_;                 // rendered in Stencil mode at the viewport's size
  std::vector<std::int8_t> winding_;  // rows top first, width_ x height_
  int width_ = 0, height_ = 0;
  GLuint texture_ = 0;               // false colour of winding_
  ui::ImageViewState image_;
  int winding_min_ = 0, winding_max_ = 0;
};

}  // namespace

std::unique_ptr<Panel> make_stencil_panel() { return std::make_unique<StencilPanel>(); }

}  // namespace silclip
