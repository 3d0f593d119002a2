// silclip — the Viewport panel: the model through silhouette clipping (or any reference mode)
// under the orbit camera. Left drag orbits, right or middle drag pans, the wheel zooms; the
// picture is rendered by render_gl() into a texture at the panel's size, with every panel's
// overlay (Panel::overlay) drawn over it. Owns the picture; the camera, the mode and the frame's
// statistics are shared (SharedView).
#include <chrono>
#include <cmath>
#include <cstdio>

#include "panel.h"
#include "ui/backend_gl3.h"
#include "ui/combo.h"
#include "ui/layout.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

class ViewportPanel final : public Panel {
 public:
  const char* name() const override { return "Viewport"; }

  void ui(ui::Context& ctx, Session& s, SharedView& v) override {
    static const char* const kModes[] = {"original", "coarse", "clipped", "clipped-aa", "stencil", "contours"};
    int mode = static_cast<int>(v.mode);
    if (ui::combo(ctx, "mode", &mode, kModes, 6)) v.mode = static_cast<RenderMode>(mode);
    ui::same_line(ctx);
    if (ui::button(ctx, "Frame")) v.framed = false;
    char buf[200];
    bool painted = false;  // a panel makes the picture (the Nesting panel's X-ray or gap map)
    if (v.panels)
      for (const std::unique_ptr<Panel>& p : *v.panels) painted = painted || p->draws_viewport(s, v);
    if (s.ready() && painted) {
      ui::text(ctx, "the Nesting panel's X-ray or gap map (the mode is back once it is off)");
    } else if (s.ready()) {
      const FrameStats& st = v.stats;
      std::snprintf(buf, sizeof buf, "%s%zu silhouette edges, %zu contours, %zu loops, %zu fan triangles",
                    st.fallback ? "eye inside the convex hull: the original is drawn. " : "", st.silhouette_edges,
                    st.contours, st.loops, st.fan_triangles);
      ui::text(ctx, buf);
    }

    ui::WindowState& w = *ctx.current_window();
    const float top = w.cursor_y;
    const ui::Rect area{w.content_rect.x0, top, w.content_rect.x1, std::max(top + 1.0f, w.content_rect.y1)};
    const ui::Rect r = ui::layout_item(ctx, {area.width(), area.height()});
    v.viewport_w = static_cast<int>(r.width());
    v.viewport_h = static_cast<int>(r.height());
    if (!s.ready()) {
      ui::WindowState& ww = *ctx.current_window();
      const std::string status = s.status();
      ww.draw_list.add_text(ctx.font(), {r.x0 + 10.0f, r.y0 + 10.0f}, ctx.metrics().text_disabled, status);
      return;
    }
    if (!v.framed) {
      const auto& c = s.scene().silhouette_mesh.centre;
      const double rad = s.scene().silhouette_mesh.radius;
      const glm::dvec3 centre(c[0], c[1], c[2]);
      v.orbit.yaw = kDefaultYaw, v.orbit.pitch = kDefaultPitch;
      frame_bounds(v.orbit, centre - glm::dvec3(rad * 0.62), centre + glm::dvec3(rad * 0.62),
                   r.height() > 0 ? r.width() / r.height() : 1.0);
      v.framed = true;
    }

    // Mouse: an item over the picture owns presses on it.
    const ui::Id id = ctx.get_id("##viewport");
    ctx.log_item("viewport", r);
    const ui::ItemInteraction it = ctx.interact(id, r);
    const ui::Vec2 d = ctx.mouse_delta();
    if (it.held && !(d == ui::Vec2{})) orbit(v.orbit, -0.008 * d.x, 0.008 * d.y);
    const bool over = ctx.is_current_window_hovered() && r.contains(ctx.mouse_pos());
    v.viewport_mouse_x = over ? ctx.mouse_pos().x - r.x0 : -1.0f;
    v.viewport_mouse_y = over ? ctx.mouse_pos().y - r.y0 : -1.0f;
    if (v.frame_box) {  // a panel asked to look at a box (a violation clicked)
      frame_bounds(v.orbit, v.frame_lo, v.frame_hi, r.height() > 0 ? r.width() / r.height() : 1.0);
      v.frame_box = false;
    }
    if (over && (ctx.mouse_down(ui::kMouseRight) || ctx.mouse_down(ui::kMouseMiddle)) && !(d == ui::Vec2{}))
      pan(v.orbit, d.x, d.y, r.height());
    if (over && ctx.wheel_available() && ctx.input.wheel.y != 0.0f) {
      zoom(v.orbit, ctx.input.wheel.y);
      ctx.consume_wheel();
    }
    if (it.held) ctx.cursor = ui::Cursor::ResizeAll;

    // The texture's rows are bottom first: flip v.
    if (picture_.texture != 0)
      w.draw_list.add_image(ui::Gl3Renderer::texture_id(picture_.texture), r, {0.0f, 1.0f}, {1.0f, 0.0f});
    // Stencil mode: which colour is which winding number (the Stencil panel's palette).
    if (picture_.texture != 0 && v.mode == RenderMode::Stencil && !painted && !v.stats.fallback)
      draw_winding_legend(ctx, r, -2, 2);
  }

  void render_gl(Session& s, SharedView& v) override {
    // The picture as it stands is what File > Save the viewport reads, ready or not.
    if (picture_.texture_fbo != 0) v.viewport_picture = {picture_.texture_fbo, picture_.width, picture_.height};
    if (!s.ready() || v.viewport_w <= 0 || v.viewport_h <= 0) return;
    resize_view_texture(picture_, v.viewport_w, v.viewport_h);
    v.viewport_picture = {picture_.texture_fbo, picture_.width, picture_.height};
    bind_offscreen_target(picture_.target);
    const RenderCamera cam = view_camera(v, v.viewport_w, v.viewport_h);
    Panel* painter = nullptr;
    if (v.panels)
      for (const std::unique_ptr<Panel>& p : *v.panels)
        if (!painter && p->draws_viewport(s, v)) painter = p.get();
    if (painter) {
      glViewport(0, 0, cam.width, cam.height);
      glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
      glClearDepth(1.0);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
      painter->draw_viewport(s, v, cam);
      v.stats = {};
    } else {
      v.stats = render_frame(s.scene(), v.mode, cam);
    }
    if (!painter && v.mode == RenderMode::Stencil && !v.stats.fallback) {
      // Stencil mode colours nothing (render_frame leaves the winding numbers in the stencil):
      // the viewport shows them in the Stencil panel's false colour, rows bottom first as a
      // published texture has them. No overlays in this mode. The Stencil panel reuses them.
      v.viewport_stencil = read_stencil(picture_.target);
      std::vector<std::uint8_t> rgba(v.viewport_stencil.size() * 4);
      for (std::size_t i = 0; i < v.viewport_stencil.size(); ++i)
        winding_colour(static_cast<std::int8_t>(v.viewport_stencil[i]), &rgba[4 * i]);
      glBindTexture(GL_TEXTURE_2D, picture_.texture);
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, picture_.width, picture_.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
      glBindTexture(GL_TEXTURE_2D, 0);
    } else {
      if (v.panels)
        for (const std::unique_ptr<Panel>& p : *v.panels) p->draw_3d(s, v, cam);
      draw_overlays(s, v, cam);
      publish_view_texture(picture_);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  void release_gl() override { destroy_view_texture(picture_); }

 private:
  // Everything the panels draw over the viewport, in one draw (depth test off: on top, for
  // teaching).
  static void draw_overlays(Session& s, SharedView& v, const RenderCamera& cam) {
    SilhouetteClippingScene& sc = s.scene();
    Overlay o;
    o.origin = sc.original_buffers.origin;
    if (v.panels)
      for (const std::unique_ptr<Panel>& p : *v.panels) p->overlay(s, v, o);
    if (o.empty()) return;
    upload_segments(sc.lines, o.seg.data(), o.seg.size() / 6, o.col.data());
    const glm::dvec3 centre(sc.silhouette_mesh.centre[0], sc.silhouette_mesh.centre[1], sc.silhouette_mesh.centre[2]);
    const glm::mat4 mvp = camera_projection(cam, centre, sc.view_radius) * camera_model_view(cam, o.origin);
    draw_segments(sc.lines, mvp, cam.width, cam.height, 1.0f, LineBlend::Over);
  }

  ViewTexture picture_;
};

}  // namespace

std::unique_ptr<Panel> make_viewport_panel() { return std::make_unique<ViewportPanel>(); }

}  // namespace silclip
