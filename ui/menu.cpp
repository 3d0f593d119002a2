#include "ui/menu.h"

#include <algorithm>
#include <cmath>

#include "ui/layout.h"
#include "ui/popup.h"
#include "ui/widget_util.h"

namespace ui {
namespace {

constexpr const char* kBarName = "##mainmenubar";

}  // namespace

float main_menu_bar_height(const Context& ctx) { return std::round(ctx.frame_height() + 2.0f * ctx.metrics().frame_padding_y); }

bool begin_main_menu_bar(Context& ctx) {
  const float h = main_menu_bar_height(ctx);
  ctx.set_next_window_rect({0.0f, 0.0f, ctx.input.display_size.x, h});
  begin_window(ctx, kBarName, {0, 0}, {ctx.input.display_size.x, h},
               kWindowDocked | kWindowNoTitleBar | kWindowNoScrollbar | kWindowNoBringToFront);
  WindowState& w = *ctx.current_window();
  w.draw_list.add_rect_filled(w.rect, ctx.metrics().title_bg);
  // Titles sit on one line from the left edge, vertically centred.
  w.cursor_y = w.line_y = w.rect.y0 + ctx.metrics().frame_padding_y;
  w.content_rect.x0 = w.rect.x0 + ctx.metrics().frame_padding_x;
  return true;
}

void end_main_menu_bar(Context& ctx) { end_window(ctx); }

bool begin_menu(Context& ctx, std::string_view label) {
  WindowState* w = ctx.current_window();
  if (!w) return false;
  const Id id = detail::item_id(ctx, label);
  const Style& m = ctx.metrics();
  const std::string_view shown = label_display_text(label);
  if (w->last_item_id != 0) same_line(ctx, 0.0f);
  const Vec2 ts = ctx.font().text_size(shown);
  const Rect bb = layout_item(ctx, {std::round(ts.x + 2.0f * m.frame_padding_x), ctx.frame_height()});
  w->last_item_id = id;
  ctx.log_item(label, bb);
  const ItemInteraction it = ctx.interact(id, bb);
  const bool open = is_popup_open(ctx, label);
  // While another menu is open, hovering this title switches to it (opening from the bar
  // replaces the whole popup stack).
  if ((it.pressed && !open) || (!open && it.hovered && !ctx.popup_stack().empty()))
    open_popup(ctx, label, {bb.x0, w->rect.y1}, 0.0f);
  if (it.pressed) ctx.clear_active();
  const bool now_open = is_popup_open(ctx, label);
  if (now_open || it.hovered) w->draw_list.add_rect_filled(bb, now_open ? m.button : m.button_hovered, m.frame_rounding);
  w->draw_list.add_text(ctx.font(), {bb.x0 + m.frame_padding_x, bb.y0 + m.frame_padding_y}, m.text, shown);
  return now_open && begin_popup(ctx, label);
}

void end_menu(Context& ctx) { end_popup(ctx); }

void menu_bar_text(Context& ctx, std::string_view text, bool disabled) {
  WindowState* w = ctx.current_window();
  if (!w || text.empty()) return;
  const Style& m = ctx.metrics();
  if (w->last_item_id != 0) same_line(ctx, 3.0f * m.item_spacing_x);
  const Vec2 ts = ctx.font().text_size(text);
  const Rect bb = layout_item(ctx, {ts.x + 2.0f * m.frame_padding_x, ctx.frame_height()});
  w->draw_list.add_text(ctx.font(), {bb.x0 + m.frame_padding_x, bb.y0 + m.frame_padding_y},
                        disabled ? m.text_disabled : m.text, text);
}

bool menu_item(Context& ctx, std::string_view label, std::string_view shortcut, bool* selected) {
  WindowState* w = ctx.current_window();
  if (!w) return false;
  const Id id = detail::item_id(ctx, label);
  const Style& m = ctx.metrics();
  const std::string_view shown = label_display_text(label);
  const float check_w = ctx.font().line_height();
  const float text_w = ctx.font().text_width(shown);
  const float short_w = shortcut.empty() ? 0.0f : ctx.font().text_width(shortcut) + 2.0f * m.item_spacing_x;
  const float width = std::max(content_width(ctx), std::round(check_w + text_w + short_w + m.frame_padding_x));
  const Rect bb = layout_item(ctx, {width, ctx.frame_height()});
  w->last_item_id = id;
  ctx.log_item(label, bb);
  const ItemInteraction it = ctx.interact(id, bb);
  DrawList& dl = w->draw_list;
  if (it.hovered) dl.add_rect_filled(bb, m.button_hovered, m.frame_rounding);
  const float ty = bb.y0 + m.frame_padding_y;
  if (selected != nullptr && *selected) {
    const float s = check_w;
    const Vec2 pts[3] = {{bb.x0 + s * 0.25f, ty + s * 0.5f}, {bb.x0 + s * 0.45f, ty + s * 0.72f},
                         {bb.x0 + s * 0.8f, ty + s * 0.28f}};
    dl.add_polyline(pts, 3, m.check_mark, false, std::max(1.5f, s / 8.0f));
  }
  dl.add_text(ctx.font(), {bb.x0 + check_w, ty}, m.text, shown);
  if (!shortcut.empty())
    dl.add_text(ctx.font(), {bb.x1 - ctx.font().text_width(shortcut) - m.frame_padding_x, ty}, m.text_disabled, shortcut);
  if (it.clicked) {
    if (selected != nullptr) *selected = !*selected;
    // Close the whole menu chain.
    ctx.popup_stack().clear();
    return true;
  }
  return false;
}

}  // namespace ui
