#include "ui/widgets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ui/layout.h"
#include "ui/text_edit.h"

namespace ui {
namespace {

// A widget's id from its label, registered for the duplicate check and recorded as the last
// item's id.
Id item_id(Context& ctx, std::string_view label) {
  const Id id = ctx.get_id(label);
  ctx.register_item(id, label);
  return id;
}

void set_last_item(Context& ctx, Id id, const Rect& bb) {
  WindowState& w = *ctx.current_window();
  w.last_item = bb;
  w.last_item_id = id;
}

// False when `r` lies entirely outside the clip rectangle (laid out, not drawn).
bool visible(Context& ctx, const Rect& r) {
  return r.overlaps(ctx.current_window()->draw_list.clip_rect());
}

void draw_label(Context& ctx, const Rect& frame, std::string_view shown) {
  if (shown.empty()) return;
  const Style& m = ctx.metrics();
  ctx.current_window()->draw_list.add_text(
      ctx.font(), {frame.x1 + m.inner_spacing_x, frame.y0 + m.frame_padding_y}, m.text, shown);
}

// Width of a framed widget plus its label on the right.
Vec2 framed_size(Context& ctx, float frame_w, std::string_view shown) {
  const float label_w = shown.empty() ? 0.0f : ctx.metrics().inner_spacing_x + ctx.font().text_width(shown);
  return {frame_w + label_w, ctx.frame_height()};
}

// A framed widget's place: its id, the label text shown, the whole item (frame plus label on
// the right) laid out and recorded as the last item, and the frame itself.
struct FramedItem {
  Id id;
  std::string_view shown;
  Rect bb, frame;
};

FramedItem place_framed_item(Context& ctx, std::string_view label) {
  FramedItem f;
  f.id = item_id(ctx, label);
  f.shown = label_display_text(label);
  const float frame_w = item_width(ctx);
  f.bb = layout_item(ctx, framed_size(ctx, frame_w, f.shown));
  f.frame = Rect{f.bb.x0, f.bb.y0, f.bb.x0 + frame_w, f.bb.y1};
  set_last_item(ctx, f.id, f.bb);
  return f;
}

bool parse_number(const std::string& s, double* out) {
  const char* begin = s.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(v)) return false;
  while (*end == ' ') ++end;
  if (*end != '\0') return false;
  *out = v;
  return true;
}

void format_number(char* buf, std::size_t size, const char* format, double v, bool integer) {
  if (integer)
    std::snprintf(buf, size, format, static_cast<int>(std::lround(v)));
  else
    std::snprintf(buf, size, format, v);
}

// The slider behind slider_float and slider_int, on doubles.
bool slider_scalar(Context& ctx, std::string_view label, double* value, double min, double max,
                   const char* format, bool integer) {
  if (!ctx.current_window()) return false;
  const FramedItem item = place_framed_item(ctx, label);
  const Id id = item.id;
  const std::string_view shown = item.shown;
  const Style& m = ctx.metrics();
  const Rect bb = item.bb, frame = item.frame;
  const float frame_w = frame.x1 - frame.x0;
  const double lo = std::min(min, max), hi = std::max(min, max);
  bool changed = false;

  if (ctx.text_edit.id == id) {
    const TextEditResult r = text_edit_field(ctx, id, frame, true);
    double typed;
    if (r == TextEditResult::Committed && parse_number(ctx.text_edit.buffer, &typed)) {
      typed = std::clamp(integer ? std::round(typed) : typed, lo, hi);
      changed = typed != *value;
      *value = typed;
    }
    draw_label(ctx, frame, shown);
    return changed;
  }

  const ItemInteraction it = ctx.interact(id, frame);
  if (it.pressed && ctx.input.ctrl) {
    // Ctrl-click: type a value instead of dragging.
    char buf[64];
    format_number(buf, sizeof buf, format, *value, integer);
    text_edit_begin(ctx, id, buf);
    ctx.clear_active();
  } else if (it.held) {
    const float grab = std::min(m.grab_width, frame_w);
    const float track = std::max(frame_w - grab, 1.0f);
    const double t = std::clamp((ctx.mouse_pos().x - (frame.x0 + grab * 0.5f)) / track, 0.0f, 1.0f);
    double v = min + t * (max - min);
    if (integer) v = std::round(v);
    v = std::clamp(v, lo, hi);
    changed = v != *value;
    *value = v;
  }

  if (visible(ctx, bb)) {
    DrawList& dl = ctx.current_window()->draw_list;
    const bool active = ctx.active_id() == id;
    dl.add_rect_filled(frame, active ? m.frame_bg_active : it.hovered ? m.frame_bg_hovered : m.frame_bg,
                       m.frame_rounding);
    const float grab = std::min(m.grab_width, frame_w);
    const double t = max != min ? std::clamp((*value - min) / (max - min), 0.0, 1.0) : 0.0;
    const float gx = std::round(frame.x0 + static_cast<float>(t) * (frame_w - grab));
    const float inset = std::max(1.0f, std::round(m.frame_padding_y * 0.5f));
    dl.add_rect_filled({gx + inset, frame.y0 + inset, gx + grab - inset, frame.y1 - inset},
                       active ? m.slider_grab_active : m.slider_grab, m.frame_rounding);
    char buf[64];
    format_number(buf, sizeof buf, format, *value, integer);
    const float tw = ctx.font().text_width(buf);
    // Clip only text that overflows: every clip change is a new command (a draw call).
    const bool overflow = tw > frame_w;
    if (overflow) dl.push_clip_rect(frame);
    dl.add_text(ctx.font(), {frame.x0 + (frame_w - tw) * 0.5f, frame.y0 + m.frame_padding_y}, m.text, buf);
    if (overflow) dl.pop_clip_rect();
    draw_label(ctx, frame, shown);
  }
  return changed;
}

// The field behind input_float and input_int.
bool input_scalar(Context& ctx, std::string_view label, double* value, const char* format,
                  bool integer) {
  if (!ctx.current_window()) return false;
  const FramedItem item = place_framed_item(ctx, label);
  const Id id = item.id;
  const std::string_view shown = item.shown;
  const Style& m = ctx.metrics();
  const Rect bb = item.bb, frame = item.frame;
  const float frame_w = frame.x1 - frame.x0;
  bool changed = false;

  if (ctx.text_edit.id == id) {
    const TextEditResult r = text_edit_field(ctx, id, frame, true);
    double typed;
    if (r == TextEditResult::Committed && parse_number(ctx.text_edit.buffer, &typed)) {
      if (integer) typed = std::round(typed);
      changed = typed != *value;
      *value = typed;
    }
    draw_label(ctx, frame, shown);
    return changed;
  }

  const ItemInteraction it = ctx.interact(id, frame);
  char buf[64];
  format_number(buf, sizeof buf, format, *value, integer);
  if (it.pressed) {
    text_edit_begin(ctx, id, buf);
    ctx.clear_active();
  }
  if (visible(ctx, bb)) {
    DrawList& dl = ctx.current_window()->draw_list;
    dl.add_rect_filled(frame, it.hovered ? m.frame_bg_hovered : m.frame_bg, m.frame_rounding);
    const bool overflow = ctx.font().text_width(buf) > frame_w - 2.0f * m.frame_padding_x;
    if (overflow) dl.push_clip_rect(frame);
    dl.add_text(ctx.font(), {frame.x0 + m.frame_padding_x, frame.y0 + m.frame_padding_y}, m.text, buf);
    if (overflow) dl.pop_clip_rect();
    draw_label(ctx, frame, shown);
  }
  return changed;
}

void text_colored(Context& ctx, std::string_view utf8, Color color) {
  if (!ctx.current_window()) return;
  const Rect bb = layout_item(ctx, ctx.font().text_size(utf8));
  if (visible(ctx, bb)) ctx.current_window()->draw_list.add_text(ctx.font(), {bb.x0, bb.y0}, color, utf8);
}

}  // namespace

void text(Context& ctx, std::string_view utf8) { text_colored(ctx, utf8, ctx.metrics().text); }

void text_disabled(Context& ctx, std::string_view utf8) {
  text_colored(ctx, utf8, ctx.metrics().text_disabled);
}

bool button(Context& ctx, std::string_view label) {
  if (!ctx.current_window()) return false;
  const Id id = item_id(ctx, label);
  const std::string_view shown = label_display_text(label);
  const Style& m = ctx.metrics();
  const Vec2 ts = ctx.font().text_size(shown);
  const Rect bb = layout_item(
      ctx, {std::round(ts.x + 2.0f * m.frame_padding_x), std::max(ctx.frame_height(), ts.y + 2.0f * m.frame_padding_y)});
  set_last_item(ctx, id, bb);
  const ItemInteraction it = ctx.interact(id, bb);
  if (visible(ctx, bb)) {
    DrawList& dl = ctx.current_window()->draw_list;
    const Color bg = (it.held && it.hovered) ? m.button_active : it.hovered ? m.button_hovered : m.button;
    dl.add_rect_filled(bb, bg, m.frame_rounding);
    dl.add_text(ctx.font(), {bb.x0 + m.frame_padding_x, bb.y0 + m.frame_padding_y}, m.text, shown);
  }
  return it.clicked;
}

bool checkbox(Context& ctx, std::string_view label, bool* value) {
  if (!ctx.current_window()) return false;
  const Id id = item_id(ctx, label);
  const std::string_view shown = label_display_text(label);
  const Style& m = ctx.metrics();
  const float box = ctx.frame_height();
  const Rect bb = layout_item(ctx, framed_size(ctx, box, shown));
  set_last_item(ctx, id, bb);
  const ItemInteraction it = ctx.interact(id, bb);
  if (it.clicked) *value = !*value;
  if (visible(ctx, bb)) {
    DrawList& dl = ctx.current_window()->draw_list;
    const Rect square{bb.x0, bb.y0, bb.x0 + box, bb.y1};
    dl.add_rect_filled(square, it.held ? m.frame_bg_active : it.hovered ? m.frame_bg_hovered : m.frame_bg,
                       m.frame_rounding);
    if (*value) {
      // A tick: two strokes through (0.22, 0.52), (0.42, 0.72), (0.78, 0.30) of the box.
      const Vec2 pts[3] = {{square.x0 + box * 0.22f, square.y0 + box * 0.52f},
                           {square.x0 + box * 0.42f, square.y0 + box * 0.72f},
                           {square.x0 + box * 0.78f, square.y0 + box * 0.30f}};
      dl.add_polyline(pts, 3, m.check_mark, false, std::max(1.5f, box / 7.0f));
    }
    draw_label(ctx, square, shown);
  }
  return it.clicked;
}

bool slider_float(Context& ctx, std::string_view label, float* value, float min, float max,
                  const char* format) {
  double v = *value;
  const bool changed = slider_scalar(ctx, label, &v, min, max, format, false);
  *value = static_cast<float>(v);
  return changed;
}

bool slider_int(Context& ctx, std::string_view label, int* value, int min, int max, const char* format) {
  double v = *value;
  const bool changed = slider_scalar(ctx, label, &v, min, max, format, true);
  *value = static_cast<int>(std::lround(v));
  return changed;
}

bool input_float(Context& ctx, std::string_view label, float* value, const char* format) {
  double v = *value;
  const bool changed = input_scalar(ctx, label, &v, format, false);
  *value = static_cast<float>(v);
  return changed;
}

bool input_int(Context& ctx, std::string_view label, int* value) {
  double v = *value;
  const bool changed = input_scalar(ctx, label, &v, "%d", true);
  *value = static_cast<int>(std::lround(v));
  return changed;
}

void separator(Context& ctx) {
  if (!ctx.current_window()) return;
  const float thickness = std::max(1.0f, std::round(ctx.input.content_scale));
  const Rect bb = layout_item(ctx, {content_width(ctx), thickness});
  if (visible(ctx, bb)) ctx.current_window()->draw_list.add_rect_filled(bb, ctx.metrics().separator);
}

}  // namespace ui
