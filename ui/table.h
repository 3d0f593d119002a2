// Tables: rows of cells in columns of fixed or stretched widths, with an optional header row,
// alternating row backgrounds and, when given a height, a scroll region of their own.
//
//   if (ui::begin_table(ctx, "files", 3, {0, 300})) {     // 300 px tall: rows scroll inside
//     ui::table_setup_column(ctx, "Name");                // stretch, weight 1
//     ui::table_setup_column(ctx, "Size", 80, ui::kColumnFixed);
//     ui::table_setup_column(ctx, "Kind");
//     ui::table_headers_row(ctx);
//     ui::ListClipper clip(ctx, count, ui::table_row_height(ctx));
//     for (int i = clip.first(); i < clip.last(); ++i) {
//       ui::table_next_row(ctx);
//       ctx.push_id(i);
//       ui::table_next_column(ctx); ui::text(ctx, names[i]);
//       ...
//       ctx.pop_id();
//     }
//     clip.end();
//     ui::end_table(ctx);
//   }
//
// Layout: a table starts on a new line and spans the content width (or size.x). Fixed columns
// take their width (framebuffer pixels); the stretch columns share what is left by weight. A
// cell's items lay out in the cell's rectangle inset by the style's cell padding: the window's
// content rectangle and indent are the cell's while it is current, and end_table restores
// them. Items are not clipped to their cell (no clip change per cell). A row is as tall as its
// tallest cell (at least one text line plus the cell padding) and rows tile without gaps.
// The header row scrolls with the rows.
//
// Ids: items in a cell are scoped by the table and the column index; items repeated in every
// row need a per-row push_id (as above), like any list.
//
// Tables keep no state across frames (widths are recomputed every frame; the scroll offset is
// the child region's): the tables being built are a per-thread stack, so they nest (a table in
// a cell) and must be begun and ended within one window in one frame.
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

enum TableFlags : unsigned {
  kTableNone = 0,
  kTableRowBg = 1u << 0,    // every other row (the 2nd, 4th, ...) gets Style::table_row_bg_alt
  kTableBorders = 1u << 1,  // an outer border and lines between columns
};

enum TableColumnFlags : unsigned {
  kColumnStretch = 0,       // width_or_weight is a weight (<= 0: 1)
  kColumnFixed = 1u << 0,   // width_or_weight is a width in pixels
};

// Begins a table of `columns` columns. size.x <= 0: the content width; size.y > 0: the table
// is a child region that tall and its rows scroll inside it. False (and nothing to end) without
// a current window or with columns < 1.
bool begin_table(Context& ctx, std::string_view label, int columns, Vec2 size = {},
                 unsigned flags = kTableRowBg);
void end_table(Context& ctx);

// Describes the next column (call once per column, before the first row). Columns never
// described stretch with weight 1 and have no header label.
void table_setup_column(Context& ctx, std::string_view label, float width_or_weight = 0.0f,
                        unsigned flags = kColumnStretch);

// A row showing the columns' labels on the header background. Not counted in the row parity.
void table_headers_row(Context& ctx);

// Ends the current row and starts the next, at least `min_height` tall.
void table_next_row(Context& ctx, float min_height = 0.0f);

// Makes the next cell current (the first cell of a new row after the last column, or when no
// row is begun). False when the row starts below the visible area: its items may be skipped.
bool table_next_column(Context& ctx);
// Makes cell `column` of the current row current (starting a row if none is begun).
bool table_set_column(Context& ctx, int column);

// The current cell's rectangle: its column's full width, from the row's top to its bottom as
// far as it is known yet. Empty outside a cell.
Rect table_cell_rect(const Context& ctx);

// The height of a row whose tallest item is `content_height` tall (<= 0: one text line): what
// a ListClipper over a table's rows is given.
float table_row_height(const Context& ctx, float content_height = 0.0f);

// Which of `count` equally tall rows are visible, so that a long list or table submits only
// those: rows first() .. last() - 1. The constructor moves the layout past the rows above the
// visible ones; end() (or the destructor) moves it past the rows below, so the region's content
// height, and its scroll range, are those of all `count` rows.
//   * in a table (between begin_table and end_table of the current window), rows are table
//     rows, `row_height` their height (table_row_height); each visible row is made at least
//     that tall, and must not be taller;
//   * elsewhere, rows are lines of items: `row_height` is their pitch, item height plus the
//     style's item_spacing_y.
// row_height <= 0 makes every row visible. In a table, call end() before end_table (the
// destructor comes too late there: the table's height would miss the rows below the view).
class ListClipper {
 public:
  ListClipper(Context& ctx, int count, float row_height);
  ~ListClipper() { end(); }
  ListClipper(const ListClipper&) = delete;
  ListClipper& operator=(const ListClipper&) = delete;

  int first() const { return first_; }
  int last() const { return last_; }
  void end();

 private:
  Context* ctx_;
  int count_ = 0;
  int first_ = 0, last_ = 0;
  float row_height_ = 0.0f;
  float y_start_ = 0.0f;
  bool in_table_ = false;
  bool ended_ = false;
};

}  // namespace ui
