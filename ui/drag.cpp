#include "ui/drag.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/layout.h"
#include "ui/text_edit.h"
#include "ui/widget_util.h"

namespace ui {
namespace detail {

bool drag_scalar(Context& ctx, std::string_view label, double* value, double speed, double min, double max,
                 const char* format, bool integer, float frame_w) {
  WindowState* w = ctx.current_window();
  if (!w) return false;
  const FramedItem item = place_framed_item(ctx, label, frame_w);
  const Id id = item.id;
  const Rect frame = item.frame;
  const Style& m = ctx.metrics();
  const bool bounded = min < max;
  bool changed = false;

  if (ctx.text_edit.id == id) return edit_number_in_place(ctx, item, value, integer, bounded, min, max);

  const ItemInteraction it = ctx.interact(id, frame);
  // The fraction of an integer step dragged but not yet applied.
  const Id remainder_key = hash_int(1, id);
  // is_double_press must see every plain press (it remembers the last one), so it is asked
  // only when Ctrl is up.
  if (it.pressed && (ctx.input.ctrl || is_double_press(ctx, id))) {
    char buf[64];
    format_number(buf, sizeof buf, number_only_format(format, integer).c_str(), *value, integer);
    text_edit_begin(ctx, id, buf);
    ctx.clear_active();
  } else if (it.pressed) {
    w->storage.set_float(remainder_key, 0.0f);
  } else if (it.held && ctx.mouse_delta().x != 0.0f) {
    double rate = speed;
    if (ctx.input.shift) rate *= 10.0;
    if (ctx.input.alt) rate *= 0.1;
    double step = static_cast<double>(ctx.mouse_delta().x) * rate;
    if (integer) {
      step += w->storage.get_float(remainder_key);
      const double whole = std::trunc(step);
      w->storage.set_float(remainder_key, static_cast<float>(step - whole));
      step = whole;
    }
    double v = *value + step;
    if (bounded) v = std::clamp(v, min, max);
    changed = v != *value;
    *value = v;
  }
  if (it.hovered || it.held) ctx.cursor = Cursor::ResizeEW;

  if (visible(ctx, item.bb)) {
    DrawList& dl = w->draw_list;
    dl.add_rect_filled(frame, it.held ? m.frame_bg_active : it.hovered ? m.frame_bg_hovered : m.frame_bg,
                       m.frame_rounding);
    char buf[64];
    format_number(buf, sizeof buf, format, *value, integer);
    draw_centered_text(ctx, frame, buf, m.text);
    draw_label(ctx, frame, item.shown);
  }
  return changed;
}

}  // namespace detail

bool drag_float(Context& ctx, std::string_view label, float* value, float speed, float min, float max,
                const char* format) {
  double v = *value;
  const bool changed = detail::drag_scalar(ctx, label, &v, speed, min, max, format, false);
  *value = static_cast<float>(v);
  return changed;
}

bool drag_int(Context& ctx, std::string_view label, int* value, float speed, int min, int max, const char* format) {
  double v = *value;
  const bool changed = detail::drag_scalar(ctx, label, &v, speed, min, max, format, true);
  // An unbounded drag may leave int's range.
  v = std::clamp(v, static_cast<double>(std::numeric_limits<int>::min()),
                 static_cast<double>(std::numeric_limits<int>::max()));
  *value = static_cast<int>(std::lround(v));
  return changed;
}

}  // namespace ui
