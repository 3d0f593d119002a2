// silclip — the legend of the winding-number colours over a picture (the Stencil panel, the
// viewport in Stencil mode): the palette of `silclip render --mode stencil` (winding_colour).
#include <algorithm>
#include <string>

#include "panel.h"
#include "ui/draw_list.h"

namespace silclip {

void draw_winding_legend(ui::Context& ctx, const ui::Rect& picture, int lo, int hi) {
  lo = std::max(-4, std::min(lo, -1)), hi = std::min(4, std::max(hi, 1));
  ui::DrawList& dl = ctx.current_window()->draw_list;
  const ui::Font& font = ctx.font();
  const float line = font.line_height(), pad = 0.4f * line, sw = 0.9f * line;
  const std::string title = "winding number";
  const float width = std::max(font.text_width(title), sw + pad + font.text_width("-4 (and below)")) + 2.0f * pad;
  const float height = line * static_cast<float>(hi - lo + 2) + 2.0f * pad;
  const ui::Rect box{picture.x0 + pad, picture.y0 + pad, std::min(picture.x1, picture.x0 + pad + width),
                     std::min(picture.y1, picture.y0 + pad + height)};
  dl.add_rect_filled(box, ui::rgba(20, 22, 26, 230), 3.0f);
  float y = box.y0 + pad;
  dl.add_text(font, {box.x0 + pad, y}, ctx.metrics().text, title);
  for (int n = hi; n >= lo; --n) {  // positive at the top, as a colour bar reads
    y += line;
    if (y + line > box.y1) break;
    std::uint8_t c[4];
    winding_colour(n, c);
    const ui::Rect s{box.x0 + pad, y + 0.1f * line, box.x0 + pad + sw, y + 0.1f * line + sw * 0.8f};
    dl.add_rect_filled(s, ui::rgba(c[0], c[1], c[2]));
    dl.add_rect(s, ui::rgba(120, 124, 130));
    std::string label = std::to_string(n);
    if (n == 0) label += " (outside)";
    if (n == 4) label += " (and above)";
    if (n == -4) label += " (and below)";
    dl.add_text(font, {s.x1 + pad, y}, ctx.metrics().text, label);
  }
}

}  // namespace silclip
