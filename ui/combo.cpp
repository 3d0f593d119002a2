#include "ui/combo.h"

#include <algorithm>

#include "ui/layout.h"
#include "ui/popup.h"
#include "ui/widget_util.h"
#include "ui/widgets.h"

namespace ui {

bool begin_combo(Context& ctx, std::string_view label, std::string_view preview) {
  WindowState* w = ctx.current_window();
  if (!w) return false;
  const detail::FramedItem item = detail::place_framed_item(ctx, label);
  const Rect frame = item.frame;
  const Style& m = ctx.metrics();
  const ItemInteraction it = ctx.interact(item.id, frame);
  if (it.pressed) open_popup(ctx, label, {frame.x0, frame.y1}, frame.width());
  const bool open = is_popup_open(ctx, label);
  if (detail::visible(ctx, item.bb)) {
    DrawList& dl = w->draw_list;
    const float arrow = ctx.font().line_height();
    const Rect text_box{frame.x0 + m.frame_padding_x, frame.y0,
                        std::max(frame.x0 + m.frame_padding_x, frame.x1 - m.frame_padding_x - arrow), frame.y1};
    dl.add_rect_filled(frame, (open || it.held) ? m.frame_bg_active : it.hovered ? m.frame_bg_hovered : m.frame_bg,
                       m.frame_rounding);
    const bool overflow = ctx.font().text_width(preview) > text_box.width();
    if (overflow) dl.push_clip_rect(text_box);
    dl.add_text(ctx.font(), {text_box.x0, frame.y0 + m.frame_padding_y}, m.text, preview);
    if (overflow) dl.pop_clip_rect();
    detail::draw_arrow(ctx, {text_box.x1, frame.y0 + m.frame_padding_y}, arrow, true, m.text);
    detail::draw_label(ctx, frame, item.shown);
  }
  return begin_popup(ctx, label);
}

void end_combo(Context& ctx) { end_popup(ctx); }

bool combo(Context& ctx, std::string_view label, int* current, const char* const items[], int count) {
  const bool in_range = *current >= 0 && *current < count;
  if (!begin_combo(ctx, label, in_range ? items[*current] : "")) return false;
  bool changed = false;
  for (int i = 0; i < count; ++i) {
    ctx.push_id(i);  // items with the same text stay distinct
    if (selectable(ctx, items[i], i == *current)) {
      changed = *current != i;
      *current = i;
    }
    ctx.pop_id();
  }
  end_combo(ctx);
  return changed;
}

}  // namespace ui
