#include "ui/table.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "ui/layout.h"
#include "ui/widget_util.h"
#include "ui/widgets.h"

namespace ui {
namespace {

struct Column {
  std::string label;
  float width_or_weight = 1.0f;
  bool fixed = false;
  float x0 = 0, x1 = 0;  // on screen, once laid out; columns tile [table x0, table x1)
};

constexpr std::size_t kNoVertex = static_cast<std::size_t>(-1);

struct Table {
  const Context* ctx = nullptr;
  std::uint64_t frame = 0;      // the frame it was begun in
  Id id = 0;
  Id window = 0;
  unsigned flags = 0;
  int column_count = 0;
  std::vector<Column> columns;  // reused: strings keep their capacity from frame to frame
  int described = 0;            // columns given by table_setup_column
  bool laid_out = false;
  bool child = false;           // rows inside a child region
  // The window's layout when the table began (inside the child region when `child`).
  Rect saved_content_rect;
  float saved_indent = 0;
  float x0 = 0, x1 = 0, top = 0;
  // Rows.
  bool in_row = false;
  bool header = false;
  int row_index = -1;          // data rows so far (the parity of the backgrounds)
  int column = -1;             // current cell's column, -1 before the row's first cell
  bool column_id_pushed = false;
  float row_y0 = 0, row_min_y1 = 0;
  float next_row_y = 0;        // where the next row starts: the last ended row's bottom
  bool row_visible = true;
  std::size_t bg_vertex = kNoVertex;  // the current row's background quad, sized when it ends
  float clip_row_height = 0;   // a ListClipper's row height: rows are made that tall
  // A scrolling table's header row is drawn last, at the top of the visible rows once they
  // scroll under it (so its labels stay in view); table_headers_row only reserves its place.
  bool sticky_header = false;
  float header_y = 0, header_h = 0;
};

// The tables being built on this thread, innermost last. `depth` counts the live ones; entries
// past it are kept for their capacity. References into it do not survive a begin_table.
thread_local std::vector<Table> t_tables;
thread_local std::size_t t_depth = 0;

Table* current_table(const Context& ctx) {
  if (t_depth == 0) return nullptr;
  Table& t = t_tables[t_depth - 1];
  const WindowState* w = ctx.current_window();
  return (t.ctx == &ctx && t.frame == ctx.frame() && w && w->id == t.window) ? &t : nullptr;
}

void lay_out_columns(Table& t) {
  if (t.laid_out) return;
  t.laid_out = true;
  float fixed = 0.0f, weights = 0.0f;
  for (const Column& c : t.columns) {
    if (c.fixed)
      fixed += std::max(0.0f, c.width_or_weight);
    else
      weights += c.width_or_weight > 0.0f ? c.width_or_weight : 1.0f;
  }
  const float rest = std::max(0.0f, (t.x1 - t.x0) - fixed);
  float x = t.x0;
  for (Column& c : t.columns) {
    const float wdt = c.fixed ? std::max(0.0f, c.width_or_weight)
                              : rest * (c.width_or_weight > 0.0f ? c.width_or_weight : 1.0f) / weights;
    c.x0 = std::round(x);
    x += wdt;
    c.x1 = std::round(x);
  }
  // With a stretch column the columns end exactly at the table's edge (no rounding gap).
  if (weights > 0.0f) t.columns.back().x1 = std::max(t.columns.back().x0, t.x1);
}

void pop_column_id(Context& ctx, Table& t) {
  if (t.column_id_pushed) ctx.pop_id();
  t.column_id_pushed = false;
}

void finish_row(Context& ctx, Table& t) {
  if (!t.in_row) return;
  WindowState& w = *ctx.current_window();
  pop_column_id(ctx, t);
  // Everything laid out before the row ended above its top, so the region's lowest item is the
  // row's lowest.
  const float y1 = std::max(t.row_min_y1, w.cursor_max_y + ctx.metrics().cell_padding_y);
  if (t.bg_vertex != kNoVertex) {
    // The quad's lower vertices (add_quad_uv's order: top-left, top-right, bottom-right,
    // bottom-left) move to the row's bottom, now that it is known.
    w.draw_list.vertices[t.bg_vertex + 2].y = y1;
    w.draw_list.vertices[t.bg_vertex + 3].y = y1;
  }
  t.next_row_y = y1;
  t.in_row = false;
  t.bg_vertex = kNoVertex;
}

void begin_row(Context& ctx, Table& t, float min_height, bool header) {
  finish_row(ctx, t);
  lay_out_columns(t);
  WindowState& w = *ctx.current_window();
  const Style& m = ctx.metrics();
  t.in_row = true;
  t.header = header;
  if (!header) ++t.row_index;
  t.column = -1;
  t.row_y0 = t.next_row_y;
  t.row_min_y1 = t.row_y0 + std::max({min_height, t.clip_row_height, table_row_height(ctx)});
  const Rect& clip = w.draw_list.clip_rect();
  // A row's bottom is known only when it ends: rows above the view count as visible.
  t.row_visible = t.row_y0 < clip.y1;
  const Color bg = header ? m.table_header_bg
                          : ((t.flags & kTableRowBg) && (t.row_index & 1)) ? m.table_row_bg_alt : 0u;
  t.bg_vertex = kNoVertex;
  if (color_alpha(bg) != 0 && t.row_visible && t.x1 > t.x0) {
    // Drawn now, under the cells' items, at the minimum height; finish_row stretches it.
    t.bg_vertex = w.draw_list.vertices.size();
    w.draw_list.add_rect_filled({t.x0, t.row_y0, t.x1, t.row_min_y1}, bg);
  }
}

void enter_cell(Context& ctx, Table& t, int column) {
  WindowState& w = *ctx.current_window();
  const Style& m = ctx.metrics();
  pop_column_id(ctx, t);
  ctx.push_id(column);
  t.column_id_pushed = true;
  t.column = column;
  const Column& c = t.columns[static_cast<std::size_t>(column)];
  w.content_rect.x0 = c.x0 + m.cell_padding_x;
  w.content_rect.x1 = std::max(w.content_rect.x0, c.x1 - m.cell_padding_x);
  w.indent = 0.0f;
  w.same_line_x = -1.0f;
  w.cursor_y = w.line_y = t.row_y0 + m.cell_padding_y;
  w.line_height = 0.0f;
}

}  // namespace

float table_row_height(const Context& ctx, float content_height) {
  return (content_height > 0.0f ? content_height : ctx.font().line_height()) + 2.0f * ctx.metrics().cell_padding_y;
}

bool begin_table(Context& ctx, std::string_view label, int columns, Vec2 size, unsigned flags) {
  WindowState* w = ctx.current_window();
  if (!w || columns < 1) return false;
  const Id id = detail::item_id(ctx, label);
  // Tables of this context left open in an earlier frame (an end_table missing) are dropped,
  // so one mistake does not misplace every later table.
  while (t_depth > 0 && t_tables[t_depth - 1].ctx == &ctx && t_tables[t_depth - 1].frame != ctx.frame()) --t_depth;
  if (t_tables.size() <= t_depth) t_tables.emplace_back();
  Table& t = t_tables[t_depth++];
  t.ctx = &ctx;
  t.frame = ctx.frame();
  t.id = id;
  t.window = w->id;
  t.flags = flags;
  t.column_count = columns;
  t.columns.resize(static_cast<std::size_t>(columns));
  for (Column& c : t.columns) c.label.clear(), c.width_or_weight = 1.0f, c.fixed = false;
  t.described = 0;
  t.laid_out = false;
  t.in_row = t.header = t.column_id_pushed = false;
  t.row_index = t.column = -1;
  t.bg_vertex = kNoVertex;
  t.clip_row_height = 0.0f;
  t.row_visible = true;
  t.sticky_header = false;

  ctx.push_id_seed(id);
  w->same_line_x = -1.0f;  // a table starts on a new line
  t.child = size.y > 0.0f;
  if (t.child) begin_child(ctx, "##rows", {size.x, size.y}, false);
  t.saved_content_rect = w->content_rect;
  t.saved_indent = w->indent;
  t.x0 = w->content_rect.x0 + w->indent;
  t.x1 = (!t.child && size.x > 0.0f) ? t.x0 + std::round(size.x) : std::max(t.x0, w->content_rect.x1);
  t.top = t.next_row_y = w->cursor_y;
  return true;
}

void table_setup_column(Context& ctx, std::string_view label, float width_or_weight, unsigned flags) {
  Table* t = current_table(ctx);
  if (!t || t->laid_out || t->described >= t->column_count) return;
  Column& c = t->columns[static_cast<std::size_t>(t->described++)];
  c.label.assign(label.data(), label.size());
  c.fixed = (flags & kColumnFixed) != 0;
  c.width_or_weight = width_or_weight;
}

static void draw_header_row(Context& ctx, Table& t) {
  begin_row(ctx, t, 0.0f, true);
  for (int i = 0; i < t.column_count; ++i) {
    enter_cell(ctx, t, i);
    const std::string_view shown = label_display_text(t.columns[static_cast<std::size_t>(i)].label);
    if (!shown.empty()) text(ctx, shown);
  }
  finish_row(ctx, t);
}

void table_headers_row(Context& ctx) {
  Table* t = current_table(ctx);
  if (!t) return;
  if (t->child) {
    finish_row(ctx, *t);
    t->sticky_header = true;
    t->header_y = t->next_row_y;
    t->header_h = table_row_height(ctx);
    t->next_row_y += t->header_h;
    return;
  }
  begin_row(ctx, *t, 0.0f, true);
  for (int i = 0; i < t->column_count; ++i) {
    enter_cell(ctx, *t, i);
    const std::string_view shown = label_display_text(t->columns[static_cast<std::size_t>(i)].label);
    if (!shown.empty()) text(ctx, shown);
  }
  finish_row(ctx, *t);
}

void table_next_row(Context& ctx, float min_height) {
  if (Table* t = current_table(ctx)) begin_row(ctx, *t, min_height, false);
}

bool table_set_column(Context& ctx, int column) {
  Table* t = current_table(ctx);
  if (!t) return false;
  if (!t->in_row) begin_row(ctx, *t, 0.0f, false);
  enter_cell(ctx, *t, std::clamp(column, 0, t->column_count - 1));
  return t->row_visible;
}

bool table_next_column(Context& ctx) {
  Table* t = current_table(ctx);
  if (!t) return false;
  if (!t->in_row || t->column + 1 >= t->column_count) begin_row(ctx, *t, 0.0f, false);
  enter_cell(ctx, *t, t->column + 1);
  return t->row_visible;
}

Rect table_cell_rect(const Context& ctx) {
  const Table* t = current_table(ctx);
  if (!t || !t->in_row || t->column < 0) return {};
  const Column& c = t->columns[static_cast<std::size_t>(t->column)];
  const float y1 = std::max(t->row_min_y1, ctx.current_window()->cursor_max_y + ctx.metrics().cell_padding_y);
  return {c.x0, t->row_y0, c.x1, y1};
}

void end_table(Context& ctx) {
  Table* tp = current_table(ctx);
  if (!tp) return;
  Table& t = *tp;
  WindowState& w = *ctx.current_window();
  finish_row(ctx, t);
  lay_out_columns(t);  // a table without rows still has its columns' borders
  const float bottom = std::max(t.next_row_y, t.top);
  if (t.sticky_header) {
    // Over the rows: at its place, or at the top of the view once that has scrolled past it
    // (never below the table's last row).
    const float clip_top = w.draw_list.clip_rect().y0;
    t.next_row_y = std::min(std::max(t.header_y, clip_top), std::max(t.header_y, bottom - t.header_h));
    // A row's bottom is the lowest item laid out since it began (finish_row): everything below
    // it is already laid out here, so the lowest mark starts again at its top, and comes back.
    const float saved_max_y = w.cursor_max_y;
    w.cursor_max_y = t.next_row_y;
    draw_header_row(ctx, t);
    w.cursor_max_y = saved_max_y;
    t.next_row_y = bottom;
  }
  pop_column_id(ctx, t);

  if ((t.flags & kTableBorders) && !w.skip_drawing) {
    const Rect r{t.x0, t.top, t.x1, bottom};
    const Rect& clip = w.draw_list.clip_rect();
    if (r.overlaps(clip)) {
      // Lines cut to the visible part: a 10,000-row table's borders stay a few pixels long.
      const float y0 = std::max(r.y0, clip.y0 - 1.0f), y1 = std::min(r.y1, clip.y1 + 1.0f);
      w.draw_list.add_rect({r.x0, y0, r.x1, y1}, ctx.metrics().table_border);
      for (std::size_t i = 0; i + 1 < t.columns.size(); ++i) {
        const float x = t.columns[i].x1 - 0.5f;
        w.draw_list.add_line({x, y0}, {x, y1}, ctx.metrics().table_border);
      }
    }
  }

  // The table becomes one item of the enclosing layout.
  w.content_rect = t.saved_content_rect;
  w.indent = t.saved_indent;
  w.same_line_x = -1.0f;
  w.cursor_y = t.top;
  Rect item = layout_item(ctx, {t.x1 - t.x0, bottom - t.top});
  const bool child = t.child;
  const Id id = t.id;
  --t_depth;  // `t` is not used past this point
  if (child) {
    end_child(ctx);
    item = w.last_item;
  }
  detail::set_last_item(ctx, id, item);
  ctx.pop_id();  // the table's seed
}

ListClipper::ListClipper(Context& ctx, int count, float row_height)
    : ctx_(&ctx), count_(std::max(count, 0)), row_height_(row_height) {
  WindowState* w = ctx.current_window();
  if (!w || row_height <= 0.0f) {
    first_ = 0, last_ = count_;
    ended_ = true;
    return;
  }
  Table* t = current_table(ctx);
  in_table_ = t != nullptr;
  if (t) {
    finish_row(ctx, *t);
    lay_out_columns(*t);
    y_start_ = t->next_row_y;
    t->clip_row_height = row_height;
  } else {
    w->same_line_x = -1.0f;  // rows start on a line of their own (cursor_y is already there)
    y_start_ = w->cursor_y;
  }
  const Rect& clip = w->draw_list.clip_rect();
  const float above = std::floor((clip.y0 - y_start_) / row_height);
  const float below = std::ceil((clip.y1 - y_start_) / row_height);
  first_ = static_cast<int>(std::clamp(above, 0.0f, static_cast<float>(count_)));
  last_ = static_cast<int>(std::clamp(below, static_cast<float>(first_), static_cast<float>(count_)));
  const float skipped = y_start_ + static_cast<float>(first_) * row_height;
  if (t) {
    t->next_row_y = skipped;
    t->row_index = first_ - 1;  // the next row is row `first_`, for the backgrounds' parity
  } else {
    w->cursor_y = skipped;
  }
}

void ListClipper::end() {
  if (ended_) return;
  ended_ = true;
  WindowState* w = ctx_->current_window();
  if (!w) return;
  const float bottom = y_start_ + static_cast<float>(count_) * row_height_;
  if (in_table_) {
    Table* t = current_table(*ctx_);
    if (!t) return;
    finish_row(*ctx_, *t);
    t->next_row_y = std::max(t->next_row_y, bottom);
    t->row_index = count_ - 1;
    t->clip_row_height = 0.0f;
  } else {
    w->same_line_x = -1.0f;
    w->cursor_y = std::max(w->cursor_y, bottom);
    w->cursor_max_y = std::max(w->cursor_max_y, bottom - ctx_->metrics().item_spacing_y);
  }
}

}  // namespace ui
