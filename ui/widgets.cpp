#include "ui/widgets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ui/layout.h"
#include "ui/popup.h"
#include "ui/text_edit.h"
#include "ui/widget_util.h"

namespace ui {
namespace {

using detail::draw_label;
using detail::format_number;
using detail::FramedItem;
using detail::item_id;
using detail::parse_number;
using detail::place_framed_item;
using detail::set_last_item;
using detail::visible;
using detail::framed_size;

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

  if (ctx.text_edit.id == id) return detail::edit_number_in_place(ctx, item, value, integer, true, lo, hi);

  const ItemInteraction it = ctx.interact(id, frame);
  // Left/Right while the mouse is over it (or it is held): one step (1 for an integer slider,
  // a hundredth of the range otherwise), taken before the window-wide arrow keys see them.
  if (it.hovered || ctx.active_id() == id) {
    const double step = integer ? 1.0 : (hi - lo) / 100.0;
    int steps = 0;
    if (ctx.take_key(Key::Left)) steps -= ctx.key_presses(Key::Left);
    if (ctx.take_key(Key::Right)) steps += ctx.key_presses(Key::Right);
    if (steps != 0) {
      const double v = std::clamp(*value + steps * step, lo, hi);
      changed = v != *value;
      *value = v;
    }
  }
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

  if (ctx.text_edit.id == id) return detail::edit_number_in_place(ctx, item, value, integer, false, 0.0, 0.0);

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

bool input_text_field(Context& ctx, std::string_view label, std::string* value) {
  if (!ctx.current_window()) return false;
  const FramedItem item = place_framed_item(ctx, label);
  const Style& m = ctx.metrics();
  const Rect bb = item.bb, frame = item.frame;
  if (ctx.text_edit.id == item.id) {
    const TextEditResult r = text_edit_field(ctx, item.id, frame, false);
    draw_label(ctx, frame, item.shown);
    if (r != TextEditResult::Committed) return false;
    *value = ctx.text_edit.buffer;
    return true;
  }
  const ItemInteraction it = ctx.interact(item.id, frame);
  if (it.pressed) {
    text_edit_begin(ctx, item.id, *value);
    ctx.clear_active();
  }
  if (visible(ctx, bb)) {
    DrawList& dl = ctx.current_window()->draw_list;
    dl.add_rect_filled(frame, it.hovered ? m.frame_bg_hovered : m.frame_bg, m.frame_rounding);
    // A long text shows its end (a path's file name), clipped at the frame's left.
    const float avail = frame.width() - 2.0f * m.frame_padding_x;
    const float tw = ctx.font().text_width(*value);
    const bool overflow = tw > avail;
    if (overflow) dl.push_clip_rect(frame);
    const float x = overflow ? frame.x1 - m.frame_padding_x - tw : frame.x0 + m.frame_padding_x;
    dl.add_text(ctx.font(), {x, frame.y0 + m.frame_padding_y}, m.text, *value);
    if (overflow) dl.pop_clip_rect();
    draw_label(ctx, frame, item.shown);
  }
  return false;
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

namespace {

// `utf8` broken into lines no wider than `width` at spaces (a word wider than the line is cut
// between characters); '\n' always breaks.
std::vector<std::string_view> wrap_lines(const Font& font, std::string_view utf8, float width) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= utf8.size()) {
    const std::size_t nl = utf8.find('\n', start);
    const std::string_view para = utf8.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start);
    std::size_t b = 0;
    while (true) {
      std::string_view rest = para.substr(b);
      if (font.text_width(rest) <= width || rest.empty()) {
        lines.push_back(rest);
        break;
      }
      // The longest prefix ending before a space that fits; else the longest that fits at all.
      std::size_t cut = 0, last_space = std::string_view::npos;
      for (std::size_t i = 0; i < rest.size(); ++i) {
        if ((static_cast<unsigned char>(rest[i]) & 0xC0) == 0x80) continue;  // inside a character
        if (font.text_width(rest.substr(0, i)) > width) break;
        cut = i;
        if (rest[i] == ' ') last_space = i;
      }
      if (last_space != std::string_view::npos && last_space > 0) {
        lines.push_back(rest.substr(0, last_space));
        b += last_space + 1;
      } else {
        if (cut == 0) {  // not even one character fits: take one anyway
          cut = 1;
          while (cut < rest.size() && (static_cast<unsigned char>(rest[cut]) & 0xC0) == 0x80) ++cut;
        }
        lines.push_back(rest.substr(0, cut));
        b += cut;
      }
      while (b < para.size() && para[b] == ' ') ++b;
      if (b >= para.size()) break;
    }
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  return lines;
}

void text_wrapped_colored(Context& ctx, std::string_view utf8, Color color) {
  WindowState* w = ctx.current_window();
  if (!w) return;
  const float width = std::max(content_width(ctx), ctx.font().text_width("M") * 4.0f);
  const std::vector<std::string_view> lines = wrap_lines(ctx.font(), utf8, width);
  const float lh = ctx.font().line_height();
  float widest = 0.0f;
  for (std::string_view l : lines) widest = std::max(widest, ctx.font().text_width(l));
  const Rect bb = layout_item(ctx, {widest, lh * static_cast<float>(lines.size())});
  if (!visible(ctx, bb)) return;
  for (std::size_t i = 0; i < lines.size(); ++i)
    w->draw_list.add_text(ctx.font(), {bb.x0, bb.y0 + lh * static_cast<float>(i)}, color, lines[i]);
}

}  // namespace

void text_wrapped(Context& ctx, std::string_view utf8) { text_wrapped_colored(ctx, utf8, ctx.metrics().text); }
void text_wrapped_disabled(Context& ctx, std::string_view utf8) {
  text_wrapped_colored(ctx, utf8, ctx.metrics().text_disabled);
}
int wrapped_line_count(const Context& ctx, std::string_view utf8, float width) {
  return static_cast<int>(wrap_lines(ctx.font(), utf8, width).size());
}

SliderSteps slider_steps(Context& ctx, std::string_view label, double position, std::string_view shown_text,
                         std::string_view typed_text, bool wheel_steps) {
  SliderSteps r;
  if (!ctx.current_window()) return r;
  const FramedItem item = place_framed_item(ctx, label);
  const Id id = item.id;
  const Style& m = ctx.metrics();
  const Rect bb = item.bb, frame = item.frame;
  const float frame_w = frame.x1 - frame.x0;
  if (ctx.text_edit.id == id) {
    const TextEditResult t = text_edit_field(ctx, id, frame, true);
    draw_label(ctx, frame, item.shown);
    if (t == TextEditResult::Committed) {
      double v = 0;
      if (parse_number(ctx.text_edit.buffer, &v)) r.typed = true, r.typed_value = v;
      else r.typed_invalid = true;
    }
    return r;
  }
  const ItemInteraction it = ctx.interact(id, frame);
  if (it.hovered || ctx.active_id() == id) {
    if (ctx.take_key(Key::Left)) r.step -= ctx.key_presses(Key::Left);
    if (ctx.take_key(Key::Right)) r.step += ctx.key_presses(Key::Right);
    if (wheel_steps && it.hovered && ctx.wheel_available() && ctx.input.wheel.y != 0.0f) {
      r.step += ctx.input.wheel.y > 0.0f ? 1 : -1;
      ctx.consume_wheel();
    }
  }
  position = std::clamp(position, 0.0, 1.0);
  if (it.pressed && ctx.input.ctrl) {
    text_edit_begin(ctx, id, typed_text);
    ctx.clear_active();
  } else if (it.held) {
    const float grab = std::min(m.grab_width, frame_w);
    const float track = std::max(frame_w - grab, 1.0f);
    const double t = std::clamp((ctx.mouse_pos().x - (frame.x0 + grab * 0.5f)) / track, 0.0f, 1.0f);
    if (it.pressed || t != position) r.dragged = true, r.position = t;
  }
  if (visible(ctx, bb)) {
    DrawList& dl = ctx.current_window()->draw_list;
    const bool active = ctx.active_id() == id;
    dl.add_rect_filled(frame, active ? m.frame_bg_active : it.hovered ? m.frame_bg_hovered : m.frame_bg, m.frame_rounding);
    const float grab = std::min(m.grab_width, frame_w);
    const float gx = std::round(frame.x0 + static_cast<float>(position) * (frame_w - grab));
    const float inset = std::max(1.0f, std::round(m.frame_padding_y * 0.5f));
    dl.add_rect_filled({gx + inset, frame.y0 + inset, gx + grab - inset, frame.y1 - inset},
                       active ? m.slider_grab_active : m.slider_grab, m.frame_rounding);
    detail::draw_centered_text(ctx, frame, shown_text, m.text);
    draw_label(ctx, frame, item.shown);
  }
  return r;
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

namespace {

// A check box or radio button: a square of the frame height and the label right of it, laid
// out, recorded as the last item and interacted with.
struct BoxItem {
  std::string_view shown;  // the label's text
  float box = 0;           // the square's side
  Rect bb;                 // square and label
  ItemInteraction it;
};
BoxItem box_item(Context& ctx, std::string_view label) {
  BoxItem b;
  const Id id = item_id(ctx, label);
  b.shown = label_display_text(label);
  b.box = ctx.frame_height();
  b.bb = layout_item(ctx, framed_size(ctx, b.box, b.shown));
  set_last_item(ctx, id, b.bb);
  b.it = ctx.interact(id, b.bb);
  return b;
}

}  // namespace

bool checkbox(Context& ctx, std::string_view label, bool* value) {
  if (!ctx.current_window()) return false;
  const BoxItem b = box_item(ctx, label);
  if (b.it.clicked) *value = !*value;
  if (visible(ctx, b.bb)) {
    const Style& m = ctx.metrics();
    DrawList& dl = ctx.current_window()->draw_list;
    const float box = b.box;
    const Rect square{b.bb.x0, b.bb.y0, b.bb.x0 + box, b.bb.y1};
    dl.add_rect_filled(square, b.it.held ? m.frame_bg_active : b.it.hovered ? m.frame_bg_hovered : m.frame_bg,
                       m.frame_rounding);
    if (*value) {
      // A tick: two strokes through (0.22, 0.52), (0.42, 0.72), (0.78, 0.30) of the box.
      const Vec2 pts[3] = {{square.x0 + box * 0.22f, square.y0 + box * 0.52f},
                           {square.x0 + box * 0.42f, square.y0 + box * 0.72f},
                           {square.x0 + box * 0.78f, square.y0 + box * 0.30f}};
      dl.add_polyline(pts, 3, m.check_mark, false, std::max(1.5f, box / 7.0f));
    }
    draw_label(ctx, square, b.shown);
  }
  return b.it.clicked;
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

bool input_text(Context& ctx, std::string_view label, std::string* value) {
  return input_text_field(ctx, label, value);
}

void separator(Context& ctx) {
  if (!ctx.current_window()) return;
  const float thickness = std::max(1.0f, std::round(ctx.input.content_scale));
  const Rect bb = layout_item(ctx, {content_width(ctx), thickness});
  if (visible(ctx, bb)) ctx.current_window()->draw_list.add_rect_filled(bb, ctx.metrics().separator);
}

bool radio_button(Context& ctx, std::string_view label, bool active) {
  if (!ctx.current_window()) return false;
  const BoxItem b = box_item(ctx, label);
  if (visible(ctx, b.bb)) {
    const Style& m = ctx.metrics();
    DrawList& dl = ctx.current_window()->draw_list;
    const Vec2 center{b.bb.x0 + b.box * 0.5f, b.bb.y0 + b.box * 0.5f};
    const float radius = (b.box - 1.0f) * 0.5f;  // the fringe adds half a pixel outside
    dl.add_circle_filled(center, radius,
                         b.it.held ? m.frame_bg_active : b.it.hovered ? m.frame_bg_hovered : m.frame_bg);
    if (active) dl.add_circle_filled(center, std::max(2.0f, radius * 0.45f), m.check_mark);
    draw_label(ctx, {b.bb.x0, b.bb.y0, b.bb.x0 + b.box, b.bb.y1}, b.shown);
  }
  return b.it.clicked;
}

bool radio_button(Context& ctx, std::string_view label, int* value, int v_button) {
  const bool clicked = radio_button(ctx, label, *value == v_button);
  if (clicked) *value = v_button;
  return clicked;
}

bool selectable(Context& ctx, std::string_view label, bool selected, Vec2 size) {
  WindowState* w = ctx.current_window();
  if (!w) return false;
  const Id id = item_id(ctx, label);
  const std::string_view shown = label_display_text(label);
  const Style& m = ctx.metrics();
  const Vec2 ts = ctx.font().text_size(shown);
  // At least as wide as the text, so an auto-sized popup grows to its widest row.
  const Vec2 s{size.x > 0.0f ? size.x : std::max(content_width(ctx), ts.x),
               size.y > 0.0f ? size.y : std::max(ts.y, ctx.font().line_height())};
  const Rect bb = layout_item(ctx, {std::round(s.x), std::round(s.y)});
  const float above = std::floor(m.item_spacing_y * 0.5f);
  const Rect hit{bb.x0, bb.y0 - above, bb.x1, bb.y1 + (m.item_spacing_y - above)};
  set_last_item(ctx, id, hit);
  const ItemInteraction it = ctx.interact(id, hit);
  if (visible(ctx, hit)) {
    DrawList& dl = w->draw_list;
    if (selected || it.hovered || it.held)
      dl.add_rect_filled(hit, (it.held && it.hovered) ? m.header_active : it.hovered ? m.header_hovered : m.header);
    const bool overflow = ts.x > bb.width();
    if (overflow) dl.push_clip_rect(bb);
    dl.add_text(ctx.font(), {bb.x0, bb.y0 + std::floor((bb.height() - ts.y) * 0.5f)}, m.text, shown);
    if (overflow) dl.pop_clip_rect();
  }
  if (it.clicked && (w->flags & kWindowPopup)) close_current_popup(ctx);
  return it.clicked;
}

void progress_bar(Context& ctx, float fraction, Vec2 size, std::string_view overlay) {
  if (!ctx.current_window()) return;
  const Style& m = ctx.metrics();
  const float f = std::isnan(fraction) ? 0.0f : std::clamp(fraction, 0.0f, 1.0f);
  const Vec2 s{size.x < 0.0f ? content_width(ctx) : size.x == 0.0f ? item_width(ctx) : size.x,
               size.y > 0.0f ? size.y : ctx.frame_height()};
  const Rect bb = layout_item(ctx, {std::round(s.x), std::round(s.y)});
  if (!visible(ctx, bb)) return;
  DrawList& dl = ctx.current_window()->draw_list;
  dl.add_rect_filled(bb, m.frame_bg, m.frame_rounding);
  const float fill_w = std::round(bb.width() * f);
  if (fill_w > 0.0f) dl.add_rect_filled({bb.x0, bb.y0, bb.x0 + fill_w, bb.y1}, m.progress_fill, m.frame_rounding);
  char buf[16];
  if (overlay.empty()) {
    std::snprintf(buf, sizeof buf, "%.0f%%", static_cast<double>(f) * 100.0);
    overlay = buf;
  }
  detail::draw_centered_text(ctx, bb, overlay, m.text);
}

bool item_tooltip(Context& ctx, std::string_view text_utf8, float delay) {
  WindowState* w = ctx.current_window();
  if (!w) return false;
  // Items without an id (text, a progress bar) are told apart by their rectangle.
  const Id item = w->last_item_id != 0 ? w->last_item_id : hash_bytes(&w->last_item, sizeof(Rect), w->id);
  const Id key_item = hash_label("#tooltip_item", w->id), key_time = hash_label("#tooltip_time", w->id);
  const Id timed = static_cast<Id>(w->storage.get_int(key_item));
  if (!ctx.is_item_hovered()) {
    if (timed == item) w->storage.set_int(key_item, 0);
    return false;
  }
  float rested = 0.0f;
  if (timed == item)
    rested = w->storage.get_float(key_time) + ctx.delta_time();
  else
    w->storage.set_int(key_item, static_cast<int>(item));
  w->storage.set_float(key_time, rested);
  if (rested < delay) return false;
  set_tooltip(ctx, text_utf8);
  return true;
}

}  // namespace ui
