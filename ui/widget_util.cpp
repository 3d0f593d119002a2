#include "ui/widget_util.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "ui/layout.h"
#include "ui/text_edit.h"

namespace ui {
namespace detail {

Id item_id(Context& ctx, std::string_view label) {
  const Id id = ctx.get_id(label);
  ctx.register_item(id, label);
  return id;
}

void set_last_item(Context& ctx, Id id, const Rect& bb) {
  WindowState& w = *ctx.current_window();
  w.last_item = bb;
  w.last_item_id = id;
  if (ctx.item_log_enabled) ctx.log_item(ctx.last_registered_label(), bb);
}

bool visible(Context& ctx, const Rect& r) {
  return r.overlaps(ctx.current_window()->draw_list.clip_rect());
}

void draw_label(Context& ctx, const Rect& frame, std::string_view shown) {
  if (shown.empty()) return;
  const Style& m = ctx.metrics();
  ctx.current_window()->draw_list.add_text(
      ctx.font(), {frame.x1 + m.inner_spacing_x, frame.y0 + m.frame_padding_y}, m.text, shown);
}

Vec2 framed_size(Context& ctx, float frame_w, std::string_view shown) {
  const float label_w = shown.empty() ? 0.0f : ctx.metrics().inner_spacing_x + ctx.font().text_width(shown);
  return {frame_w + label_w, ctx.frame_height()};
}

FramedItem place_framed_item(Context& ctx, std::string_view label, float frame_w) {
  FramedItem f;
  f.id = item_id(ctx, label);
  f.shown = label_display_text(label);
  if (frame_w <= 0.0f) frame_w = item_width(ctx);
  f.bb = layout_item(ctx, framed_size(ctx, frame_w, f.shown));
  f.frame = Rect{f.bb.x0, f.bb.y0, f.bb.x0 + frame_w, f.bb.y1};
  set_last_item(ctx, f.id, f.bb);
  return f;
}

void draw_centered_text(Context& ctx, const Rect& frame, std::string_view text, Color color) {
  DrawList& dl = ctx.current_window()->draw_list;
  const float tw = ctx.font().text_width(text);
  const bool overflow = tw > frame.width();
  if (overflow) dl.push_clip_rect(frame);
  dl.add_text(ctx.font(), {frame.x0 + (frame.width() - tw) * 0.5f, frame.y0 + ctx.metrics().frame_padding_y},
              color, text);
  if (overflow) dl.pop_clip_rect();
}

bool edit_number_in_place(Context& ctx, const FramedItem& item, double* value, bool integer, bool clamp, double lo,
                          double hi) {
  const TextEditResult r = text_edit_field(ctx, item.id, item.frame, true);
  bool changed = false;
  double typed;
  if (r == TextEditResult::Committed && parse_number(ctx.text_edit.buffer, &typed)) {
    if (integer) typed = std::round(typed);
    if (clamp) typed = std::clamp(typed, lo, hi);
    changed = typed != *value;
    *value = typed;
  }
  draw_label(ctx, item.frame, item.shown);
  return changed;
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

std::string number_only_format(const char* format, bool integer) {
  for (const char* p = format; p && *p; ++p) {
    if (*p != '%') continue;
    if (p[1] == '%') {
      ++p;
      continue;
    }
    const char* q = p + 1;
    while (*q && std::strchr("-+ #0123456789.", *q)) ++q;
    if (*q && std::strchr(integer ? "di" : "fFeEgG", *q)) return std::string(p, static_cast<std::size_t>(q + 1 - p));
    break;
  }
  return integer ? "%d" : "%.3f";
}

namespace {
// A double kept exactly in two int slots of the window's storage (whose values are 32-bit).
void store_double(Storage& s, Id key_lo, Id key_hi, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  s.set_int(key_lo, static_cast<int>(static_cast<std::uint32_t>(bits)));
  s.set_int(key_hi, static_cast<int>(static_cast<std::uint32_t>(bits >> 32)));
}
double load_double(const Storage& s, Id key_lo, Id key_hi, double fallback) {
  const std::uint64_t bits = static_cast<std::uint64_t>(static_cast<std::uint32_t>(s.get_int(key_hi))) << 32 |
                             static_cast<std::uint32_t>(s.get_int(key_lo));
  if (bits == 0) return fallback;
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
}  // namespace

bool is_double_press(Context& ctx, Id id) {
  WindowState& w = *ctx.current_window();
  const Id key_item = hash_label("#dclick_item", w.id);
  const Id key_lo = hash_int(1, key_item), key_hi = hash_int(2, key_item);
  const double now = ctx.input.time;
  const bool same_item = static_cast<Id>(w.storage.get_int(key_item)) == id;
  const double last = load_double(w.storage, key_lo, key_hi, -1e30);
  const bool dbl = same_item && now - last >= 0.0 && now - last < kDoubleClickTime;
  // A double-click consumes its first press: a third press starts a new pair.
  w.storage.set_int(key_item, dbl ? 0 : static_cast<int>(id));
  store_double(w.storage, key_lo, key_hi, now);
  return dbl;
}

void draw_arrow(Context& ctx, Vec2 pos, float size, bool down, Color color) {
  // Inside the middle half of the square; the tip reaches 0.8 r past the centre, the base
  // 0.6 r behind it, so the triangle's centroid sits near the square's centre.
  const Vec2 center{pos.x + size * 0.5f, pos.y + size * 0.5f};
  const float r = size * 0.25f;
  DrawList& dl = ctx.current_window()->draw_list;
  if (down)
    dl.add_triangle_filled({center.x - r, center.y - r * 0.6f}, {center.x + r, center.y - r * 0.6f},
                           {center.x, center.y + r * 0.8f}, color);
  else
    dl.add_triangle_filled({center.x - r * 0.6f, center.y - r}, {center.x + r * 0.8f, center.y},
                           {center.x - r * 0.6f, center.y + r}, color);
}

}  // namespace detail
}  // namespace ui
