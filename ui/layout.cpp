#include "ui/layout.h"

#include <algorithm>
#include <cmath>

namespace ui {
namespace {

int layer_of(unsigned flags) {
  if (flags & kWindowTooltip) return kLayerTooltip;
  if (flags & kWindowPopup) return kLayerPopup;
  if (flags & kWindowDocked) return kLayerDocked;
  return kLayerFloating;
}

// Storage keys of a region's persistent state.
Id scroll_key(Id region) { return hash_int(1, region); }
Id content_height_key(Id region) { return hash_int(2, region); }

// Pushes a scroll region over `outer`: reads its scroll offset and last frame's content height,
// reserves the scrollbar when that content overflows, clamps the offset, pushes the clip
// rectangle and saves the enclosing level's cursor. Items then start at inner.y0 - scroll.
void begin_region(Context& ctx, WindowState& w, Id id, const Rect& outer, float padding, bool allow_scrollbar) {
  const Style& m = ctx.metrics();
  RegionFrame f;
  f.id = id;
  f.outer = outer;
  f.content_rect = w.content_rect;
  f.cursor_y = w.cursor_y, f.indent = w.indent, f.line_y = w.line_y, f.line_height = w.line_height;
  f.same_line_x = w.same_line_x, f.cursor_max_x = w.cursor_max_x, f.cursor_max_y = w.cursor_max_y;

  Rect inner{outer.x0 + padding, outer.y0 + padding, std::max(outer.x0 + padding, outer.x1 - padding),
             std::max(outer.y0 + padding, outer.y1 - padding)};
  const float content_h = w.storage.get_float(content_height_key(id));
  f.scrollbar = allow_scrollbar && content_h > inner.height() + 0.5f;
  if (f.scrollbar) inner.x1 = std::max(inner.x0, outer.x1 - m.scrollbar_size - 1.0f);
  float scroll = w.storage.get_float(scroll_key(id));
  scroll = std::clamp(scroll, 0.0f, std::max(0.0f, content_h - inner.height()));
  scroll = std::round(scroll);
  w.storage.set_float(scroll_key(id), scroll);
  f.inner = inner;
  f.origin_y = inner.y0 - scroll;
  w.regions.push_back(f);

  w.draw_list.push_clip_rect(inner);
  w.content_rect = inner;
  w.indent = 0.0f;
  w.cursor_y = w.line_y = f.origin_y;
  w.line_height = 0.0f;
  w.same_line_x = -1.0f;
  w.cursor_max_x = inner.x0;
  w.cursor_max_y = f.origin_y;
  w.last_item = {inner.x0, f.origin_y, inner.x0, f.origin_y};
  w.last_item_id = 0;
}

// Pops the innermost region: records its content height, lets the wheel scroll it when the
// mouse is over it and nothing inside took the wheel, draws and drags its scrollbar, and
// restores the enclosing level's cursor.
void end_region(Context& ctx, WindowState& w) {
  RegionFrame f = w.regions.back();
  w.regions.pop_back();
  const Style& m = ctx.metrics();
  const float content_h = std::max(0.0f, w.cursor_max_y - f.origin_y);
  const float visible_h = f.inner.height();
  const float max_scroll = std::max(0.0f, content_h - visible_h);
  float scroll = f.inner.y0 - f.origin_y;
  w.storage.set_float(content_height_key(f.id), content_h);
  w.content_extent_scratch = {w.cursor_max_x - f.inner.x0, content_h};
  w.draw_list.pop_clip_rect();

  const bool over = ctx.is_current_window_hovered() && f.outer.contains(ctx.mouse_pos()) &&
                    w.draw_list.clip_rect().contains(ctx.mouse_pos());
  if (over && max_scroll > 0.0f && ctx.wheel_available() && ctx.input.wheel.y != 0.0f) {
    scroll -= ctx.input.wheel.y * 3.0f * ctx.font().line_height();
    ctx.consume_wheel();
  }

  if (f.scrollbar) {
    // The track along the right edge; the grab's length is the visible fraction.
    const Rect track{f.outer.x1 - m.scrollbar_size, f.inner.y0, f.outer.x1 - 1.0f, f.inner.y1};
    const float track_h = track.height();
    const float grab_h = std::clamp(track_h * visible_h / std::max(content_h, 1.0f),
                                    std::min(m.grab_min_size, track_h), track_h);
    const float travel = std::max(track_h - grab_h, 1.0f);
    const Id sb_id = hash_label("#scrollbar", f.id);
    const ItemInteraction it = ctx.interact(sb_id, track);
    float grab_y = track.y0 + (max_scroll > 0.0f ? scroll / max_scroll : 0.0f) * travel;
    const Id grab_key = hash_int(3, f.id);
    if (it.pressed) {
      const float my = ctx.mouse_pos().y;
      if (my >= grab_y && my < grab_y + grab_h) {
        w.storage.set_float(grab_key, my - grab_y);  // drag the grab where it was taken
      } else {
        scroll += (my < grab_y ? -1.0f : 1.0f) * visible_h;  // a click on the track pages
        w.storage.set_float(grab_key, -1.0f);
      }
    } else if (it.held && w.storage.get_float(grab_key) >= 0.0f) {
      const float t = (ctx.mouse_pos().y - w.storage.get_float(grab_key) - track.y0) / travel;
      scroll = std::clamp(t, 0.0f, 1.0f) * max_scroll;
    }
    scroll = std::clamp(scroll, 0.0f, max_scroll);
    grab_y = track.y0 + (max_scroll > 0.0f ? scroll / max_scroll : 0.0f) * travel;
    if (it.hovered || it.held) ctx.cursor = Cursor::Arrow;
    if (!w.skip_drawing) {
      DrawList& dl = w.draw_list;
      dl.add_rect_filled(track, m.scrollbar_bg, m.scrollbar_size * 0.5f);
      const Color c = it.held ? m.scrollbar_grab_active : it.hovered ? m.scrollbar_grab_hovered : m.scrollbar_grab;
      dl.add_rect_filled({track.x0 + 2.0f, grab_y + 2.0f, track.x1 - 2.0f, grab_y + grab_h - 2.0f}, c,
                         m.scrollbar_size * 0.5f - 2.0f);
    }
  }
  w.storage.set_float(scroll_key(f.id), std::clamp(scroll, 0.0f, max_scroll));

  // The body's rectangle outlives end_window (hit-testing and tests read it next frame).
  if (!w.regions.empty()) w.content_rect = f.content_rect;
  w.cursor_y = f.cursor_y, w.indent = f.indent, w.line_y = f.line_y, w.line_height = f.line_height;
  w.same_line_x = f.same_line_x, w.cursor_max_x = f.cursor_max_x, w.cursor_max_y = f.cursor_max_y;
}

}  // namespace

bool begin_window(Context& ctx, std::string_view title, Vec2 pos, Vec2 size, unsigned flags) {
  const Id id = hash_label(title, kIdRootSeed);
  Rect placed;
  const bool has_placement = ctx.take_next_window_rect(&placed);
  if (flags & kWindowDocked) flags |= kWindowNoMove | kWindowNoResize;
  if (flags & (kWindowPopup | kWindowTooltip)) flags |= kWindowNoTitleBar | kWindowNoMove | kWindowNoResize;
  WindowState& w = ctx.begin_window_state(id, pos, size, layer_of(flags));
  w.flags = flags;
  w.no_bring_to_front = (flags & kWindowNoBringToFront) != 0;
  w.title.assign(label_display_text(title));
  const Style& m = ctx.metrics();
  const Font& font = ctx.font();
  const Rect display{0.0f, 0.0f, ctx.input.display_size.x, ctx.input.display_size.y};
  const bool has_title = !(flags & kWindowNoTitleBar);
  const float title_h = has_title ? std::round(ctx.frame_height()) : 0.0f;
  const bool square = (flags & kWindowDocked) != 0;
  const float rounding = square ? 0.0f : (flags & (kWindowPopup | kWindowTooltip)) ? m.popup_rounding : m.window_rounding;

  if (has_placement) {
    w.pos = {placed.x0, placed.y0};
    w.size = {placed.width(), placed.height()};
  }
  if (flags & kWindowAutoSize) {
    // Last frame's content, and at least a placement's size (a combo's list is as wide as it).
    const Vec2 min_size = has_placement ? Vec2{placed.width(), placed.height()} : Vec2{};
    w.size = {std::max(min_size.x, std::ceil(w.content_extent.x + 2.0f * m.window_padding)),
              std::max(min_size.y, std::ceil(w.content_extent.y + 2.0f * m.window_padding + title_h))};
  }
  // An auto-sized window does not know its size on the frame it appears: it is laid out but
  // not drawn (nor hit-tested) that frame.
  w.skip_drawing = (flags & kWindowAutoSize) && w.appearing;

  // Drag by the title bar and resize by the grip, hit-tested against this frame's rectangle
  // before anything is drawn.
  w.rect = rect_from_size(w.pos, w.size);
  w.draw_list.reset(ctx.font_texture, font.white_uv(), intersect(w.rect, display));
  if (has_title && !(flags & kWindowNoMove)) {
    const Id move_id = hash_label("#move", id);
    const ItemInteraction it = ctx.interact(move_id, rect_from_size(w.pos, {w.size.x, title_h}));
    if (it.pressed) w.drag_offset = ctx.mouse_pos() - w.pos;
    if (it.held) w.pos = ctx.mouse_pos() - w.drag_offset;
  }
  const float grip = std::round(m.resize_grip_size);
  bool grip_hovered = false, grip_held = false;
  if (!(flags & kWindowNoResize)) {
    const Id resize_id = hash_label("#resize", id);
    const Rect grip_rect{w.pos.x + w.size.x - grip, w.pos.y + w.size.y - grip, w.pos.x + w.size.x,
                         w.pos.y + w.size.y};
    const ItemInteraction it = ctx.interact(resize_id, grip_rect);
    if (it.pressed) w.drag_offset = ctx.mouse_pos() - (w.pos + w.size);
    if (it.held) {
      const Vec2 corner = ctx.mouse_pos() - w.drag_offset;
      const float min_w = 4.0f * ctx.frame_height(), min_h = title_h + 2.0f * ctx.frame_height();
      w.size = {std::max(min_w, corner.x - w.pos.x), std::max(min_h, corner.y - w.pos.y)};
    }
    grip_hovered = it.hovered;
    grip_held = it.held;
    if (it.hovered || it.held) ctx.cursor = Cursor::ResizeAll;
  }
  if (flags & (kWindowPopup | kWindowTooltip)) {
    // Kept on the display.
    w.pos.x = std::max(0.0f, std::min(w.pos.x, display.x1 - w.size.x));
    w.pos.y = std::max(0.0f, std::min(w.pos.y, display.y1 - w.size.y));
  }
  w.pos = {std::round(w.pos.x), std::round(w.pos.y)};
  w.size = {std::round(w.size.x), std::round(w.size.y)};
  w.rect = rect_from_size(w.pos, w.size);
  w.title_rect = has_title ? Rect{w.rect.x0, w.rect.y0, w.rect.x1, w.rect.y0 + title_h}
                           : Rect{w.rect.x0, w.rect.y0, w.rect.x0, w.rect.y0};

  // Frame drawing, clipped to the window: one command.
  DrawList& dl = w.draw_list;
  dl.reset(ctx.font_texture, font.white_uv(), intersect(w.rect, display));
  const Color bg = (flags & (kWindowPopup | kWindowTooltip)) ? m.popup_bg : m.window_bg;
  const bool background = !(flags & kWindowNoBackground);
  if (background) dl.add_rect_filled(w.rect, bg, rounding);
  if (has_title && !(flags & kWindowDocked)) {
    const Color tbg = ctx.is_current_window_focused() ? m.title_bg_active : m.title_bg;
    dl.add_rect_filled(w.title_rect, tbg, rounding);
    // Square the title bar's lower corners where it meets the body.
    dl.add_rect_filled({w.title_rect.x0, w.title_rect.y1 - std::ceil(rounding), w.title_rect.x1, w.title_rect.y1},
                       tbg, 0.0f);
    // A title wider than its bar is clipped (a command of its own only then).
    const bool overflow = font.text_width(w.title) > w.title_rect.width() - 2.0f * m.frame_padding_x;
    if (overflow)
      dl.push_clip_rect({w.title_rect.x0 + m.frame_padding_x, w.title_rect.y0,
                         w.title_rect.x1 - m.frame_padding_x, w.title_rect.y1});
    dl.add_text(font, {w.title_rect.x0 + m.frame_padding_x, w.title_rect.y0 + m.frame_padding_y},
                m.text, w.title);
    if (overflow) dl.pop_clip_rect();
  }
  if (!(flags & kWindowNoResize)) {
    const Vec2 br{w.rect.x1 - 1.0f, w.rect.y1 - 1.0f};
    dl.add_triangle_filled(br, {br.x - grip, br.y}, {br.x, br.y - grip},
                           grip_hovered || grip_held ? m.resize_grip_hovered : m.resize_grip);
  }
  if (m.window_border > 0.0f && !square && background) dl.add_rect(w.rect, m.border, rounding, m.window_border);

  // The body: a scroll region below the title bar, its items a second command.
  w.regions.clear();
  const Rect body{w.rect.x0, w.title_rect.y1, w.rect.x1, std::max(w.title_rect.y1, w.rect.y1)};
  begin_region(ctx, w, id, body, m.window_padding,
               !(flags & (kWindowNoScrollbar | kWindowAutoSize)));
  return true;
}

void end_window(Context& ctx) {
  WindowState* w = ctx.current_window();
  if (!w) return;
  while (w->regions.size() > 1) end_region(ctx, *w);  // an end_child missing
  if (!w->regions.empty()) end_region(ctx, *w);
  w->content_extent = w->content_extent_scratch;
  w->draw_list.finish();
  ctx.end_window_state();
}

void begin_child(Context& ctx, std::string_view label, Vec2 size, bool border) {
  WindowState* w = ctx.current_window();
  if (!w) return;
  const Id id = ctx.get_id(label);
  ctx.register_item(id, label);
  const Style& m = ctx.metrics();
  const RegionFrame& parent = w->regions.back();
  Vec2 s = size;
  if (s.x <= 0.0f) s.x = content_width(ctx);
  if (s.y <= 0.0f) {
    const float top = w->same_line_x >= 0.0f ? w->line_y : w->cursor_y;
    s.y = std::max(parent.inner.y1 - top, 3.0f * ctx.frame_height());
  }
  const Rect outer = layout_item(ctx, {std::round(s.x), std::round(s.y)});
  if (!w->skip_drawing && outer.overlaps(w->draw_list.clip_rect())) {
    w->draw_list.add_rect_filled(outer, m.child_bg, m.frame_rounding);
    if (border) w->draw_list.add_rect(outer, m.border, m.frame_rounding, 1.0f);
  }
  begin_region(ctx, *w, id, outer, border ? m.frame_padding_x : 0.0f, true);
}

void end_child(Context& ctx) {
  WindowState* w = ctx.current_window();
  if (!w || w->regions.size() < 2) return;
  const Rect outer = w->regions.back().outer;
  const Id id = w->regions.back().id;
  end_region(ctx, *w);
  w->last_item = outer;
  w->last_item_id = id;
}

float scroll_y(const Context& ctx) {
  const WindowState* w = ctx.current_window();
  if (!w || w->regions.empty()) return 0.0f;
  return w->regions.back().inner.y0 - w->regions.back().origin_y;
}

float scroll_max_y(const Context& ctx) {
  const WindowState* w = ctx.current_window();
  if (!w || w->regions.empty()) return 0.0f;
  const RegionFrame& f = w->regions.back();
  return std::max(0.0f, w->storage.get_float(content_height_key(f.id)) - f.inner.height());
}

void set_scroll_y(Context& ctx, float y) {
  WindowState* w = ctx.current_window();
  if (!w || w->regions.empty()) return;
  w->storage.set_float(scroll_key(w->regions.back().id), std::max(0.0f, y));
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
  w.cursor_max_x = std::max(w.cursor_max_x, w.last_item.x1);
  w.cursor_max_y = std::max(w.cursor_max_y, w.last_item.y1);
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
  w.cursor_max_y = std::max(w.cursor_max_y, w.cursor_y);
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
