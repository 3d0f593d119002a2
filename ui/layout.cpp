#include "ui/layout.h"

#include <cmath>

namespace ui {

bool begin_window(Context& ctx, std::string_view title, Vec2 pos, Vec2 size, unsigned flags) {
  const Id id = hash_label(title, kIdRootSeed);
  WindowState& w = ctx.begin_window_state(id, pos, size);
  w.title.assign(label_display_text(title));
  const Style& m = ctx.metrics();
  const Font& font = ctx.font();
  const Rect display{0.0f, 0.0f, ctx.input.display_size.x, ctx.input.display_size.y};
  const bool has_title = !(flags & kWindowNoTitleBar);
  const float title_h = has_title ? std::round(ctx.frame_height()) : 0.0f;

  // Drag by the title bar (hit-tested against this frame's state before drawing).
  w.rect = rect_from_size(w.pos, w.size);
  w.draw_list.reset(ctx.font_texture, font.white_uv(), intersect(w.rect, display));
  if (has_title && !(flags & kWindowNoMove)) {
    const Id move_id = hash_label("#move", id);
    const ItemInteraction it = ctx.interact(move_id, rect_from_size(w.pos, {w.size.x, title_h}));
    if (it.pressed) w.drag_offset = ctx.mouse_pos() - w.pos;
    if (it.held) w.pos = ctx.mouse_pos() - w.drag_offset;
  }
  w.pos = {std::round(w.pos.x), std::round(w.pos.y)};
  w.rect = rect_from_size(w.pos, w.size);
  w.title_rect = has_title ? Rect{w.rect.x0, w.rect.y0, w.rect.x1, w.rect.y0 + title_h}
                           : Rect{w.rect.x0, w.rect.y0, w.rect.x0, w.rect.y0};
  const float pad = m.window_padding;
  w.content_rect = {w.rect.x0 + pad, w.title_rect.y1 + pad, std::max(w.rect.x0 + pad, w.rect.x1 - pad),
                    std::max(w.title_rect.y1 + pad, w.rect.y1 - pad)};

  // Frame drawing, clipped to the window: one command.
  DrawList& dl = w.draw_list;
  dl.reset(ctx.font_texture, font.white_uv(), intersect(w.rect, display));
  dl.add_rect_filled(w.rect, m.window_bg, m.window_rounding);
  if (has_title) {
    const Color bg = ctx.is_current_window_focused() ? m.title_bg_active : m.title_bg;
    dl.add_rect_filled(w.title_rect, bg, m.window_rounding);
    // Square the title bar's lower corners where it meets the body.
    dl.add_rect_filled({w.title_rect.x0, w.title_rect.y1 - std::ceil(m.window_rounding),
                        w.title_rect.x1, w.title_rect.y1},
                       bg, 0.0f);
    // A title wider than its bar is clipped (a command of its own only then).
    const bool overflow = font.text_width(w.title) > w.title_rect.width() - 2.0f * m.frame_padding_x;
    if (overflow)
      dl.push_clip_rect({w.title_rect.x0 + m.frame_padding_x, w.title_rect.y0,
                         w.title_rect.x1 - m.frame_padding_x, w.title_rect.y1});
    dl.add_text(font, {w.title_rect.x0 + m.frame_padding_x, w.title_rect.y0 + m.frame_padding_y},
                m.text, w.title);
    if (overflow) dl.pop_clip_rect();
  }
  if (m.window_border > 0.0f) dl.add_rect(w.rect, m.border, m.window_rounding, m.window_border);

  // Items: a second command, clipped to the content rectangle.
  dl.push_clip_rect(w.content_rect);
  w.indent = 0.0f;
  w.cursor_y = w.line_y = w.content_rect.y0;
  w.line_height = 0.0f;
  w.same_line_x = -1.0f;
  w.last_item = {w.content_rect.x0, w.content_rect.y0, w.content_rect.x0, w.content_rect.y0};
  w.last_item_id = 0;
  return true;
}

void end_window(Context& ctx) {
  WindowState* w = ctx.current_window();
  if (!w) return;
  w->draw_list.pop_clip_rect();
  w->draw_list.finish();
  ctx.end_window_state();
}

Rect layout_item(Context& ctx, Vec2 size) {
  WindowState& w = *ctx.current_window();
  Vec2 pos;
  if (w.same_line_x >= 0.0f) {
    pos = {w.same_line_x, w.line_y};
    w.line_height = std::max(w.line_height, size.y);
  } else {
    pos = {w.content_rect.x0 + w.indent, w.cursor_y};
    w.line_y = pos.y;
    w.line_height = size.y;
  }
  w.same_line_x = -1.0f;
  w.cursor_y = w.line_y + w.line_height + ctx.metrics().item_spacing_y;
  w.last_item = rect_from_size(pos, size);
  w.last_item_id = 0;
  return w.last_item;
}

void same_line(Context& ctx, float spacing_px) {
  WindowState& w = *ctx.current_window();
  w.same_line_x = w.last_item.x1 + (spacing_px < 0.0f ? ctx.metrics().item_spacing_x : spacing_px);
}

void new_line(Context& ctx) {
  WindowState& w = *ctx.current_window();
  w.same_line_x = -1.0f;
  w.cursor_y += ctx.font().line_height() + ctx.metrics().item_spacing_y;
}

void spacing(Context& ctx) {
  WindowState& w = *ctx.current_window();
  w.same_line_x = -1.0f;
  w.cursor_y += ctx.metrics().item_spacing_y;
}

void indent(Context& ctx, float width) {
  WindowState& w = *ctx.current_window();
  w.indent += width > 0.0f ? width : ctx.metrics().indent_spacing;
}

void unindent(Context& ctx, float width) {
  WindowState& w = *ctx.current_window();
  w.indent = std::max(0.0f, w.indent - (width > 0.0f ? width : ctx.metrics().indent_spacing));
}

float content_width(const Context& ctx) {
  const WindowState& w = *ctx.current_window();
  return std::max(0.0f, w.content_rect.x1 - (w.content_rect.x0 + w.indent));
}

float item_width(const Context& ctx) {
  return std::max(std::round(content_width(ctx) * ctx.metrics().item_width_fraction),
                  ctx.frame_height());
}

}  // namespace ui
