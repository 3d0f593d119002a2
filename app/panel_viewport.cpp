// silclip — the Viewport panel: the model through silhouette clipping (or any reference mode)
// under the orbit camera. Left drag orbits, right or middle drag pans, the wheel zooms; the
// picture is rendered by render_views() into a texture at the panel's size.
#include <cmath>
#include <cstdio>

#include "ui/combo.h"
#include "ui/layout.h"
#include "ui/widgets.h"
#include "ui/backend_gl3.h"
#include "workbench_panels.h"

namespace silclip {

void panel_viewport(ui::Context& ctx, Session& s, ViewState& v) {
  static const char* const kModes[] = {"original", "coarse", "clipped", "clipped-aa", "stencil", "contours"};
  int mode = static_cast<int>(v.mode);
  if (ui::combo(ctx, "mode", &mode, kModes, 6)) v.mode = static_cast<RenderMode>(mode);
  ui::same_line(ctx);
  if (ui::button(ctx, "Frame")) v.framed = false;
  char buf[200];
  if (s.ready()) {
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
  v.viewport_visible = true;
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
  if (over && (ctx.mouse_down(ui::kMouseRight) || ctx.mouse_down(ui::kMouseMiddle)) && !(d == ui::Vec2{}))
    pan(v.orbit, d.x, d.y, r.height());
  if (over && ctx.wheel_available() && ctx.input.wheel.y != 0.0f) {
    zoom(v.orbit, ctx.input.wheel.y);
    ctx.consume_wheel();
  }
  if (it.held) ctx.cursor = ui::Cursor::ResizeAll;

  // The texture's rows are bottom first: flip v.
  if (v.viewport.texture != 0)
    w.draw_list.add_image(ui::Gl3Renderer::texture_id(v.viewport.texture), r, {0.0f, 1.0f}, {1.0f, 0.0f});
}

}  // namespace silclip
