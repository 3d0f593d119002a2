// What the widgets share (internal to ui/'s widget files, not for application code): the id
// and placement of an item, its label, number formatting and parsing, and small shapes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "ui/context.h"

namespace ui {
namespace detail {

// A widget's id from its label, registered for the duplicate check.
Id item_id(Context& ctx, std::string_view label);

// Records `bb` and `id` as the current window's last item (what is_item_hovered asks about).
void set_last_item(Context& ctx, Id id, const Rect& bb);

// False when `r` lies entirely outside the clip rectangle (laid out, not drawn).
bool visible(Context& ctx, const Rect& r);

// The label text right of a framed widget's `frame`.
void draw_label(Context& ctx, const Rect& frame, std::string_view shown);

// Size of a framed widget `frame_w` wide plus its label on the right.
Vec2 framed_size(Context& ctx, float frame_w, std::string_view shown);

// A framed widget's place: its id, the label text shown, the whole item (frame plus label on
// the right) laid out and recorded as the last item, and the frame itself.
struct FramedItem {
  Id id;
  std::string_view shown;
  Rect bb, frame;
};
// `frame_w` <= 0: the default item width.
FramedItem place_framed_item(Context& ctx, std::string_view label, float frame_w = 0.0f);

// `text` centred in `frame` (vertically at the frame padding), clipped only when it overflows
// (every clip change is a new draw command).
void draw_centered_text(Context& ctx, const Rect& frame, std::string_view text, Color color);

// One frame of `item`'s frame being typed into (a ctrl-clicked slider or drag, a number field;
// ctx.text_edit.id is item.id), its label drawn. On Enter the typed number, rounded when
// `integer` and clamped to [lo, hi] when `clamp`, is stored in *value; true when that changed it.
bool edit_number_in_place(Context& ctx, const FramedItem& item, double* value, bool integer, bool clamp, double lo,
                          double hi);

// A number typed into a text field: the whole string (trailing spaces allowed), finite.
bool parse_number(const std::string& s, double* out);
// `v` formatted with printf's `format`, given an int when `integer`.
void format_number(char* buf, std::size_t size, const char* format, double v, bool integer);
// `format` reduced to its conversion ("R:%.0f" -> "%.0f"): the text a field starts editing with
// must parse as a number. "%d" (or "%.3f") when `format` has no conversion.
std::string number_only_format(const char* format, bool integer);

// True when this press on item `id` follows the previous press on it within
// kDoubleClickTime seconds (ctx.input.time): a double-click. Call on each press of the item;
// the window's storage remembers the last press (one slot per window).
constexpr double kDoubleClickTime = 0.30;
bool is_double_press(Context& ctx, Id id);

// A filled triangle pointing right (open = false) or down (open = true) in a square of side
// `size` whose top-left is `pos`: the arrow of collapsing headers, tree nodes and combos.
void draw_arrow(Context& ctx, Vec2 pos, float size, bool down, Color color);

}  // namespace detail
}  // namespace ui
