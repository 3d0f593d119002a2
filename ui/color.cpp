#include "ui/color.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/drag.h"
#include "ui/layout.h"
#include "ui/popup.h"
#include "ui/widget_util.h"

namespace ui {
namespace {

unsigned to_byte(float f) {
  if (std::isnan(f)) return 0;
  return static_cast<unsigned>(std::lround(std::clamp(f, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

bool color_swatch(Context& ctx, std::string_view label, Color color, Vec2 size) {
  WindowState* w = ctx.current_window();
  if (!w) return false;
  const Id id = detail::item_id(ctx, label);
  const std::string_view shown = label_display_text(label);
  const Style& m = ctx.metrics();
  const float sw = size.x > 0.0f ? std::round(size.x) : std::round(ctx.frame_height());
  const float sh = size.y > 0.0f ? std::round(size.y) : std::round(ctx.frame_height());
  const float label_w = shown.empty() ? 0.0f : m.inner_spacing_x + ctx.font().text_width(shown);
  const Rect bb = layout_item(ctx, {sw + label_w, sh});
  const Rect swatch{bb.x0, bb.y0, bb.x0 + sw, bb.y0 + sh};
  detail::set_last_item(ctx, id, bb);
  const ItemInteraction it = ctx.interact(id, bb);
  if (detail::visible(ctx, bb)) {
    DrawList& dl = w->draw_list;
    // Square corners: the checkerboard's cells would otherwise need a clip to the rounding.
    if (color_alpha(color) < 255) {
      // Cells of about a quarter of the height: light background, dark cells on alternate
      // squares (the last row and column cut to the swatch).
      const float cell = std::max(2.0f, std::round(sh * 0.25f));
      dl.add_rect_filled(swatch, m.checker_light);
      int row = 0;
      for (float y = swatch.y0; y < swatch.y1; y += cell, ++row) {
        int col = 0;
        for (float x = swatch.x0; x < swatch.x1; x += cell, ++col)
          if ((row + col) % 2 == 1)
            dl.add_rect_filled({x, y, std::min(x + cell, swatch.x1), std::min(y + cell, swatch.y1)}, m.checker_dark);
      }
    }
    dl.add_rect_filled(swatch, color);
    detail::draw_label(ctx, swatch, shown);
  }
  if (ctx.is_item_hovered()) {
    const unsigned r = color & 255u, g = (color >> 8) & 255u, b = (color >> 16) & 255u, a = color >> 24;
    char buf[64];
    std::snprintf(buf, sizeof buf, "R %u  G %u  B %u  A %u\n#%02X%02X%02X%02X", r, g, b, a, r, g, b, a);
    set_tooltip(ctx, buf);
  }
  return it.clicked;
}

bool color_edit(Context& ctx, std::string_view label, float rgba_value[4]) {
  WindowState* w = ctx.current_window();
  if (!w) return false;
  const Id id = detail::item_id(ctx, label);
  const std::string_view shown = label_display_text(label);
  const Style& m = ctx.metrics();
  const float swatch = std::round(ctx.frame_height());
  const float gap = m.inner_spacing_x;
  const float field_w = std::max(1.0f, std::floor((item_width(ctx) - swatch - 4.0f * gap) / 4.0f));
  static const char* const kNames[4] = {"##r", "##g", "##b", "##a"};
  static const char* const kFormats[4] = {"R:%d", "G:%d", "B:%d", "A:%d"};
  bool changed = false;
  ctx.push_id_seed(id);
  Rect whole;
  for (int i = 0; i < 4; ++i) {
    if (i > 0) same_line(ctx, gap);
    double v = to_byte(rgba_value[i]);
    if (detail::drag_scalar(ctx, kNames[i], &v, 1.0, 0.0, 255.0, kFormats[i], true, field_w)) {
      rgba_value[i] = static_cast<float>(v / 255.0);
      changed = true;
    }
    if (i == 0) whole = w->last_item;
  }
  same_line(ctx, gap);
  color_swatch(ctx, "##swatch",
               rgba(to_byte(rgba_value[0]), to_byte(rgba_value[1]), to_byte(rgba_value[2]), to_byte(rgba_value[3])),
               {swatch, swatch});
  ctx.pop_id();
  if (!shown.empty()) {
    same_line(ctx, m.inner_spacing_x);
    const Rect lb = layout_item(ctx, {ctx.font().text_width(shown), ctx.frame_height()});
    if (detail::visible(ctx, lb)) w->draw_list.add_text(ctx.font(), {lb.x0, lb.y0 + m.frame_padding_y}, m.text, shown);
  }
  whole.x1 = w->last_item.x1;
  whole.y1 = std::max(whole.y1, w->last_item.y1);
  detail::set_last_item(ctx, id, whole);
  return changed;
}

}  // namespace ui
