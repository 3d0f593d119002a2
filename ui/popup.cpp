#include "ui/popup.h"

#include <algorithm>
#include <cstdio>

#include "ui/layout.h"
#include "ui/widgets.h"

namespace ui {
namespace {

int find_open(const Context& ctx, Id id) {
  const auto& stack = ctx.popup_stack();
  for (std::size_t i = 0; i < stack.size(); ++i)
    if (stack[i].id == id) return static_cast<int>(i);
  return -1;
}

// The popup window's title: unique per popup id, shown nowhere (popups have no title bar).
void popup_window_name(Id id, char (&buf)[32]) { std::snprintf(buf, sizeof buf, "##popup%08x", id); }

}  // namespace

void open_popup(Context& ctx, std::string_view label, Vec2 pos, float min_width) {
  const Id id = ctx.get_id(label);
  if (find_open(ctx, id) >= 0 || ctx.popup_closed_this_frame(id)) return;
  // Opening from inside popup k closes the popups above k (a sibling submenu replaces another).
  auto& stack = ctx.popup_stack();
  const WindowState* w = ctx.current_window();
  std::size_t depth = 0;
  for (std::size_t i = 0; i < stack.size(); ++i)
    if (w != nullptr && stack[i].window == w->id) depth = i + 1;
  stack.resize(depth);
  Context::OpenPopup p;
  p.id = id;
  p.pos = (pos.x >= 0.0f && pos.y >= 0.0f) ? pos : ctx.mouse_pos();
  p.min_width = min_width;
  p.opened_frame = ctx.frame();
  stack.push_back(p);
}

bool is_popup_open(const Context& ctx, std::string_view label) {
  return find_open(ctx, ctx.get_id(label)) >= 0;
}

bool begin_popup(Context& ctx, std::string_view label) {
  const Id id = ctx.get_id(label);
  const int index = find_open(ctx, id);
  if (index < 0) return false;
  char name[32];
  popup_window_name(id, name);
  Context::OpenPopup& p = ctx.popup_stack()[static_cast<std::size_t>(index)];
  p.window = hash_label(name, kIdRootSeed);
  // Placed where it was opened, sized to its content but at least min_width wide.
  ctx.set_next_window_rect(rect_from_size(p.pos, {p.min_width, 0.0f}));
  begin_window(ctx, name, p.pos, {p.min_width, 0.0f}, kWindowPopup | kWindowAutoSize);
  return true;
}

void end_popup(Context& ctx) { end_window(ctx); }

void close_current_popup(Context& ctx) {
  const WindowState* w = ctx.current_window();
  if (!w) return;
  auto& stack = ctx.popup_stack();
  for (std::size_t i = 0; i < stack.size(); ++i) {
    if (stack[i].window == w->id) {
      stack.resize(i);
      return;
    }
  }
}

void begin_tooltip(Context& ctx) {
  const float offset = 16.0f * ctx.input.content_scale;
  begin_tooltip(ctx, ctx.mouse_pos() + Vec2{offset, offset});
}

void begin_tooltip(Context& ctx, Vec2 pos) {
  ctx.set_next_window_rect(rect_from_size(pos, {0.0f, 0.0f}));
  begin_window(ctx, "##tooltip", pos, {0.0f, 0.0f}, kWindowTooltip | kWindowAutoSize);
}

void end_tooltip(Context& ctx) { end_window(ctx); }

void set_tooltip(Context& ctx, std::string_view text_utf8) {
  begin_tooltip(ctx);
  text(ctx, text_utf8);
  end_tooltip(ctx);
}

}  // namespace ui
