// silclip — the Stencil panel: the winding numbers that the silhouette's fans leave in the
// stencil buffer (paper 6) for the viewport's view, in false colour (0 dark, each other value
// its own hue: stencil/winding_raster.h), with the number under the mouse. The coarse hull is
// drawn where it is not 0.
#include <cstdio>

#include "ui/backend_gl3.h"
#include "ui/layout.h"
#include "ui/widgets.h"
#include "workbench_panels.h"

namespace silclip {

void panel_stencil(ui::Context& ctx, Session& s, ViewState& v) {
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  v.stencil_visible = true;  // render_views() renders the stencil view this frame
  char buf[200];
  std::snprintf(buf, sizeof buf, "winding numbers %d ... %d; the coarse hull is drawn where they are not 0",
                v.winding_min, v.winding_max);
  ui::text_disabled(ctx, buf);
  const float h = std::max(ctx.frame_height() * 4.0f,
                           ctx.current_window()->content_rect.y1 - ctx.current_window()->cursor_y - ctx.frame_height() - 8.0f);
  ui::ImageReadout px;
  ui::image_view(ctx, "stencil", ui::Gl3Renderer::texture_id(v.stencil_texture), v.stencil_w, v.stencil_h,
                 {0.0f, h}, &v.stencil_image, &px);
  if (px.valid && !v.winding.empty())
    std::snprintf(buf, sizeof buf, "pixel (%d, %d): winding number %d", px.x, px.y,
                  v.winding[static_cast<std::size_t>(px.y) * static_cast<std::size_t>(v.stencil_w) + static_cast<std::size_t>(px.x)]);
  else
    std::snprintf(buf, sizeof buf, "%d x %d: wheel zooms, drag pans, double-click fits", v.stencil_w, v.stencil_h);
  ui::text(ctx, buf);
}

}  // namespace silclip
