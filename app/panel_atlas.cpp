// silclip — the Atlas panel: the texture tiles baked from the original onto the current hull
// level (paper 4): normal map, colour map, or the debug map (inside grey, gutters blue, normal
// shooting's fallbacks red, parametric discontinuities yellow), with the texel under the mouse.
// Opening the panel bakes the current level on a worker thread.
#include <cstdio>

#include "ui/backend_gl3.h"
#include "ui/layout.h"
#include "ui/widgets.h"
#include "workbench_panels.h"

namespace silclip {

void panel_atlas(ui::Context& ctx, Session& s, ViewState& v) {
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  s.request_bake();
  const BakeResult* b = s.bake();
  if (b == nullptr) {
    ui::text_disabled(ctx, s.bake_running() ? "baking the current hull level..." : s.status());
    return;
  }
  ui::radio_button(ctx, "normal", &v.atlas_map, 0);
  ui::same_line(ctx);
  if (!b->color_map.empty()) {
    ui::radio_button(ctx, "colour", &v.atlas_map, 1);
    ui::same_line(ctx);
  } else if (v.atlas_map == 1) {
    v.atlas_map = 0;
  }
  ui::radio_button(ctx, "debug", &v.atlas_map, 2);
  ui::same_line(ctx);
  bool mapped = s.use_normal_map;
  if (ui::checkbox(ctx, "shade the hull with it", &mapped)) s.set_use_normal_map(mapped);

  const std::vector<std::uint8_t>& map = v.atlas_map == 1 ? b->color_map : v.atlas_map == 2 ? b->debug_map : b->normal_map;
  if (v.atlas_uploaded_level != s.level() || v.atlas_uploaded_map != v.atlas_map) {
    upload_rgba_texture(&v.atlas_texture, b->layout.width, b->layout.height, map.data(), true);
    v.atlas_uploaded_level = s.level();
    v.atlas_uploaded_map = v.atlas_map;
  }
  char buf[220];
  std::snprintf(buf, sizeof buf, "%d x %d atlas, %zu faces; fallback %.2f %%, %zu discontinuities; baked in %.2f s",
                b->layout.width, b->layout.height, b->layout.face_count(), 100.0 * b->fallback_fraction,
                b->discontinuities, s.bake_s);
  ui::text_disabled(ctx, buf);
  const float h = std::max(ctx.frame_height() * 4.0f,
                           ctx.current_window()->content_rect.y1 - ctx.current_window()->cursor_y - ctx.frame_height() - 8.0f);
  ui::ImageReadout px;
  ui::image_view(ctx, "atlas", ui::Gl3Renderer::texture_id(v.atlas_texture), b->layout.width, b->layout.height,
                 {0.0f, h}, &v.atlas_image, &px);
  if (px.valid) {
    const std::size_t i = static_cast<std::size_t>(px.y) * static_cast<std::size_t>(b->layout.width) + static_cast<std::size_t>(px.x);
    const std::uint8_t* p = &map[4 * i];
    if (b->normals[3 * i] != 0.0f || b->normals[3 * i + 1] != 0.0f || b->normals[3 * i + 2] != 0.0f)
      std::snprintf(buf, sizeof buf, "texel (%d, %d) = %u %u %u; normal (%.3f, %.3f, %.3f)", px.x, px.y, p[0], p[1], p[2],
                    static_cast<double>(b->normals[3 * i]), static_cast<double>(b->normals[3 * i + 1]),
                    static_cast<double>(b->normals[3 * i + 2]));
    else
      std::snprintf(buf, sizeof buf, "texel (%d, %d): gutter (not written)", px.x, px.y);
  } else {
    std::snprintf(buf, sizeof buf, "wheel zooms, drag pans, double-click fits");
  }
  ui::text(ctx, buf);
}

}  // namespace silclip
