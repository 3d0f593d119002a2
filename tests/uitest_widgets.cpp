// Tests of ui/'s second set of widgets (radio buttons, drag fields, selectables, combos,
// collapsing headers and tree nodes, progress bars, colour swatches, tooltips, tables and the
// list clipper). Input is scripted frame by frame; the tests assert values, ids, layout
// rectangles and the draw lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "ui/color.h"
#include "ui/combo.h"
#include "ui/context.h"
#include "ui/drag.h"
#include "ui/layout.h"
#include "ui/popup.h"
#include "ui/table.h"
#include "ui/tree.h"
#include "ui/widgets.h"
#include "uitest_harness.h"

namespace {

using uitest::Harness;

std::size_t count_color(const ui::DrawList& dl, ui::Color c) {
  return static_cast<std::size_t>(
      std::count_if(dl.vertices.begin(), dl.vertices.end(), [&](const ui::DrawVertex& v) { return v.color == c; }));
}

// The horizontal extent of the vertices of colour `c` (x0 > x1 when there are none).
std::pair<float, float> x_extent_of_color(const ui::DrawList& dl, ui::Color c) {
  float x0 = 1e30f, x1 = -1e30f;
  for (const ui::DrawVertex& v : dl.vertices)
    if (v.color == c) x0 = std::min(x0, v.x), x1 = std::max(x1, v.x);
  return {x0, x1};
}

// The vertical extent of the vertices of colour `c`.
std::pair<float, float> y_extent_of_color(const ui::DrawList& dl, ui::Color c) {
  float y0 = 1e30f, y1 = -1e30f;
  for (const ui::DrawVertex& v : dl.vertices)
    if (v.color == c) y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  return {y0, y1};
}

bool contains(const ui::Rect& outer, const ui::Rect& inner) {
  return inner.x0 >= outer.x0 && inner.x1 <= outer.x1 && inner.y0 >= outer.y0 && inner.y1 <= outer.y1;
}

// ---------------------------------------------------------------------------------------------
// Radio buttons

TEST(UiWidgets, RadioGroupIsExclusive) {
  Harness h;
  int choice = 0;
  ui::Rect r[3];
  std::vector<int> clicked;
  auto run = [&] {
    h.frame([&] {
      const char* labels[3] = {"Low", "Mid", "High"};
      for (int i = 0; i < 3; ++i) {
        if (ui::radio_button(h.ctx, labels[i], &choice, i)) clicked.push_back(i);
        r[i] = h.last();
      }
    });
  };
  run();
  h.move_to(r[2]);
  h.click(run);
  EXPECT_EQ(choice, 2);
  h.move_to(r[1]);
  h.click(run);
  EXPECT_EQ(choice, 1);
  h.click(run);  // clicking the chosen one keeps it
  EXPECT_EQ(choice, 1);
  EXPECT_EQ(clicked, (std::vector<int>{2, 1, 1}));

  // The bool form only reports; its dot follows `active`.
  bool a = false;
  std::size_t dots_off = 0, dots_on = 0;
  h.move(390, 290);
  h.frame([&] { a = ui::radio_button(h.ctx, "solo", false); });
  dots_off = count_color(h.window().draw_list, h.ctx.metrics().check_mark);
  h.frame([&] { a = ui::radio_button(h.ctx, "solo", true); });
  dots_on = count_color(h.window().draw_list, h.ctx.metrics().check_mark);
  EXPECT_FALSE(a);
  EXPECT_EQ(dots_off, 0u);
  EXPECT_GT(dots_on, 0u);
}

// ---------------------------------------------------------------------------------------------
// Drag fields

TEST(UiWidgets, DragChangesBySpeedTimesPixelsWithModifiersAndClamps) {
  Harness h;
  float v = 20.0f;
  ui::Rect frame;
  bool changed = false;
  auto run = [&] {
    h.frame([&] {
      changed = ui::drag_float(h.ctx, "gain", &v, 0.5f, 0.0f, 100.0f);
      frame = h.last();
    });
  };
  run();
  const float x = frame.x0 + 10.0f, y = (frame.y0 + frame.y1) * 0.5f;
  h.move(x, y);
  run();
  EXPECT_EQ(h.ctx.cursor, ui::Cursor::ResizeEW) << "hovered";
  h.mouse(true, run);
  EXPECT_FLOAT_EQ(v, 20.0f) << "a press alone does not change it";
  h.move(x + 10.0f, y + 40.0f);  // 10 px right (and off the field: still held)
  run();
  EXPECT_TRUE(changed);
  EXPECT_FLOAT_EQ(v, 25.0f);
  EXPECT_EQ(h.ctx.cursor, ui::Cursor::ResizeEW) << "held";
  h.ctx.input.shift = true;  // ×10
  h.move(x + 20.0f, y);
  run();
  EXPECT_FLOAT_EQ(v, 75.0f);
  h.ctx.input.shift = false;
  h.ctx.input.alt = true;  // ×0.1
  h.move(x + 10.0f, y);
  run();
  EXPECT_NEAR(v, 74.5f, 1e-4f);
  h.ctx.input.alt = false;
  h.move(x + 1000.0f, y);
  run();
  EXPECT_FLOAT_EQ(v, 100.0f) << "clamped at max";
  h.move(x + 996.0f, y);
  run();
  EXPECT_FLOAT_EQ(v, 98.0f) << "turning back moves it at once";
  h.move(x - 2000.0f, y);
  run();
  EXPECT_FLOAT_EQ(v, 0.0f) << "clamped at min";
  h.mouse(false, run);
  h.move(x - 5.0f, y);
  run();
  EXPECT_FLOAT_EQ(v, 0.0f) << "released: moving does nothing";
}

TEST(UiWidgets, DragIntCarriesFractionsAndIsUnboundedWithoutARange) {
  Harness h;
  int v = 0;
  ui::Rect frame;
  std::vector<int> seen;
  auto run = [&] {
    h.frame([&] {
      ui::drag_int(h.ctx, "n", &v, 0.25f);
      frame = h.last();
    });
    seen.push_back(v);
  };
  run();
  const float x = frame.x0 + 10.0f, y = (frame.y0 + frame.y1) * 0.5f;
  h.move(x, y);
  run();
  h.mouse(true, run);
  for (int i = 1; i <= 8; ++i) {  // 8 frames of 1 px at 0.25 per px: a step every 4 px
    h.move(x - static_cast<float>(i), y);
    run();
  }
  h.mouse(false, run);
  EXPECT_EQ(v, -2) << "below 0: min == max means no clamp";
  EXPECT_EQ(std::vector<int>(seen.end() - 9, seen.end()), (std::vector<int>{0, 0, 0, -1, -1, -1, -1, -2, -2}));
}

TEST(UiWidgets, DragCtrlClickAndDoubleClickTypeAValue) {
  Harness h;
  float v = 1.0f;
  ui::Rect frame;
  ui::Id id = 0;
  auto run = [&] {
    h.frame([&] {
      ui::drag_float(h.ctx, "scale", &v, 0.1f, 0.0f, 10.0f, "x %.2f");
      frame = h.last();
      id = h.ctx.last_item_id();
    });
  };
  run();
  h.move(frame.x0 + 5.0f, (frame.y0 + frame.y1) * 0.5f);
  h.ctx.input.ctrl = true;
  h.click(run);
  h.ctx.input.ctrl = false;
  ASSERT_EQ(h.ctx.text_edit.id, id) << "ctrl-click edits";
  EXPECT_EQ(h.ctx.text_edit.buffer, "1.00") << "the number alone, without the format's prefix";
  h.ctx.input.text = "42";
  run();
  h.ctx.input.set_key(ui::Key::Enter, true);
  run();
  h.ctx.input.set_key(ui::Key::Enter, false);
  run();
  EXPECT_FLOAT_EQ(v, 10.0f) << "typed values are clamped";
  EXPECT_EQ(h.ctx.text_edit.id, 0u);

  // Two presses far apart in time: no edit.
  h.step = 1.0;
  h.click(run);
  h.click(run);
  EXPECT_EQ(h.ctx.text_edit.id, 0u);
  // Two presses 2/60 s apart: a double-click.
  h.step = 1.0 / 60.0;
  run();
  h.mouse(true, run);
  h.mouse(false, run);
  h.mouse(true, run);
  h.mouse(false, run);
  ASSERT_EQ(h.ctx.text_edit.id, id) << "double-click edits";
  h.ctx.input.text = "2.5";
  run();
  h.ctx.input.set_key(ui::Key::Enter, true);
  run();
  h.ctx.input.set_key(ui::Key::Enter, false);
  EXPECT_FLOAT_EQ(v, 2.5f);
}

// ---------------------------------------------------------------------------------------------
// Combo

TEST(UiWidgets, ComboOpensBelowChoosesClosesAndPressOutsideCancels) {
  Harness h;
  const char* const items[] = {"Alpha", "Beta", "Gamma", "Delta"};
  int current = 1;
  bool changed = false;
  ui::Rect frame;
  float box_w = 0.0f;  // the box's width (the item adds the label on its right)
  auto run = [&] {
    h.frame([&] {
      box_w = ui::item_width(h.ctx);
      changed = ui::combo(h.ctx, "Mode", &current, items, 4) || changed;
      frame = h.last();
    });
  };
  auto popup = [&]() -> ui::WindowState* {
    if (h.ctx.popup_stack().empty()) return nullptr;
    return h.ctx.find_window(h.ctx.popup_stack()[0].window);
  };
  run();
  // Press on the box (its left part: the whole item includes the label on the right).
  h.move(frame.x0 + 10.0f, (frame.y0 + frame.y1) * 0.5f);
  run();
  h.mouse(true, run);
  ASSERT_EQ(h.ctx.popup_stack().size(), 1u) << "opens on the press";
  h.mouse(false, run);
  run();  // auto-sized: drawn from its second frame
  ui::WindowState* p = popup();
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->rect.x0, frame.x0);
  EXPECT_GE(p->rect.y0, frame.y1 - 0.5f) << "below the box";
  EXPECT_LE(p->rect.y0, frame.y1 + 0.5f);
  EXPECT_GE(p->rect.width(), box_w) << "at least as wide as the box";
  ASSERT_EQ(h.ctx.draw_data().lists.back(), &p->draw_list);

  // The current item is highlighted: one header-coloured quad, on the second row.
  const ui::Style& m = h.ctx.metrics();
  const float pitch = h.ctx.font().line_height() + m.item_spacing_y;
  EXPECT_EQ(count_color(p->draw_list, m.header), 4u);
  float hy = 0.0f;
  for (const ui::DrawVertex& v : p->draw_list.vertices)
    if (v.color == m.header) hy = std::max(hy, v.y);
  // Rows start at the popup's padding (its content rectangle is valid only while it is built).
  const float top = p->rect.y0 + m.window_padding;
  EXPECT_NEAR(hy, top + 2.0f * pitch - std::floor(m.item_spacing_y * 0.5f), 1.0f);

  // Click the third item.
  h.move(p->rect.x0 + m.window_padding + 5.0f, top + 2.0f * pitch + 0.5f * h.ctx.font().line_height());
  h.click(run);
  EXPECT_EQ(current, 2);
  EXPECT_TRUE(changed);
  EXPECT_TRUE(h.ctx.popup_stack().empty()) << "choosing closes the list";
  run();
  EXPECT_TRUE(h.ctx.popup_stack().empty());

  // Open again, then press outside: closed, nothing chosen.
  changed = false;
  h.move(frame.x0 + 10.0f, (frame.y0 + frame.y1) * 0.5f);
  h.click(run);
  run();
  ASSERT_EQ(h.ctx.popup_stack().size(), 1u);
  h.move(390.0f, 290.0f);
  h.click(run);
  EXPECT_TRUE(h.ctx.popup_stack().empty());
  EXPECT_EQ(current, 2);
  EXPECT_FALSE(changed);

  // A press on the box while open closes it (and does not reopen it).
  h.move(frame.x0 + 10.0f, (frame.y0 + frame.y1) * 0.5f);
  h.click(run);
  run();
  ASSERT_EQ(h.ctx.popup_stack().size(), 1u);
  h.click(run);
  EXPECT_TRUE(h.ctx.popup_stack().empty());
}

TEST(UiWidgets, SelectableRowsTileAndHighlight) {
  Harness h;
  ui::Rect r0, r1;
  float width = 0.0f;
  bool clicked = false;
  auto run = [&] {
    h.frame([&] {
      width = ui::content_width(h.ctx);
      ui::selectable(h.ctx, "one", false);
      r0 = h.last();
      clicked = ui::selectable(h.ctx, "two", true) || clicked;
      r1 = h.last();
    });
  };
  run();
  EXPECT_EQ(r0.y1, r1.y0) << "hit areas meet: no gap between rows";
  EXPECT_EQ(r0.width(), width) << "a row spans the content width";
  h.move(r1.x1 - 2.0f, r1.y0 + 1.0f);
  h.click(run);
  EXPECT_TRUE(clicked);
}

// ---------------------------------------------------------------------------------------------
// Collapsing headers and tree nodes

TEST(UiWidgets, CollapsingHeaderTogglesAndKeepsItsState) {
  Harness h;
  bool open = false, open_default = false, child_shown = false;
  ui::Rect bar, content;
  auto run = [&] {
    h.frame([&] {
      content = h.ctx.current_window()->content_rect;
      open = ui::collapsing_header(h.ctx, "Lighting");
      bar = h.last();
      child_shown = false;
      if (open) {
        ui::text(h.ctx, "inside");
        child_shown = true;
      }
      open_default = ui::collapsing_header(h.ctx, "Camera", true);
    });
  };
  run();
  EXPECT_FALSE(open);
  EXPECT_TRUE(open_default);
  EXPECT_EQ(bar.x0, content.x0);
  EXPECT_EQ(bar.x1, content.x1) << "full width";
  h.move_to(bar);
  h.click(run);
  EXPECT_TRUE(open);
  EXPECT_TRUE(child_shown);
  h.move(390, 290);
  for (int i = 0; i < 3; ++i) run();
  EXPECT_TRUE(open) << "kept across frames";
  h.move_to(bar);
  h.click(run);
  EXPECT_FALSE(open);
  EXPECT_FALSE(child_shown);
  EXPECT_TRUE(open_default);
}

TEST(UiWidgets, TreeNodeOpensIndentsScopesIdsAndTreePopRestores) {
  Harness h;
  bool open_a = false, open_b = false;
  ui::Rect node_a, child_a, after;
  ui::Id id_in_a = 0, id_in_b = 0;
  std::size_t depth_before = 0, depth_after = 0;
  auto run = [&] {
    h.frame([&] {
      depth_before = h.ctx.id_stack_depth();
      open_a = ui::tree_node(h.ctx, "A");
      node_a = h.last();
      if (open_a) {
        ui::button(h.ctx, "item");
        child_a = h.last();
        id_in_a = h.ctx.last_item_id();
        ui::tree_pop(h.ctx);
      }
      open_b = ui::tree_node(h.ctx, "B", true);
      if (open_b) {
        ui::button(h.ctx, "item");
        id_in_b = h.ctx.last_item_id();
        ui::tree_pop(h.ctx);
      }
      ui::button(h.ctx, "after");
      after = h.last();
      depth_after = h.ctx.id_stack_depth();
    });
  };
  run();
  EXPECT_FALSE(open_a);
  EXPECT_TRUE(open_b);
  h.move_to(node_a);
  h.click(run);
  ASSERT_TRUE(open_a);
  EXPECT_EQ(child_a.x0, node_a.x0 + h.ctx.metrics().indent_spacing) << "children indented";
  EXPECT_EQ(after.x0, node_a.x0) << "tree_pop restores the indent";
  EXPECT_EQ(depth_after, depth_before) << "and the ID stack";
  EXPECT_NE(id_in_a, 0u);
  EXPECT_NE(id_in_a, id_in_b) << "the same label under two nodes";
  EXPECT_EQ(h.ctx.duplicate_id_count(), 0);
  EXPECT_EQ(id_in_a, ui::hash_label("item", ui::hash_label("A", h.window().id)));
}

// ---------------------------------------------------------------------------------------------
// Progress bar

TEST(UiWidgets, ProgressBarFillIsClamped) {
  Harness h;
  const ui::Color fill = h.ctx.metrics().progress_fill;
  ui::Rect bar;
  auto fill_extent = [&](float fraction) {
    h.frame([&] {
      ui::progress_bar(h.ctx, fraction, {200.0f, 0.0f});
      bar = h.last();
    });
    return x_extent_of_color(h.window().draw_list, fill);
  };
  auto e = fill_extent(0.25f);
  EXPECT_EQ(bar.width(), 200.0f);
  EXPECT_NEAR(e.first, bar.x0, 1.0f);
  EXPECT_NEAR(e.second, bar.x0 + 50.0f, 1.0f);
  e = fill_extent(1.7f);
  EXPECT_NEAR(e.second, bar.x1, 1.0f) << "clamped to 1";
  e = fill_extent(-0.5f);
  EXPECT_GT(e.first, e.second) << "clamped to 0: no fill";
  e = fill_extent(std::nanf(""));
  EXPECT_GT(e.first, e.second);
  float width = 0.0f;
  h.frame([&] {
    width = ui::content_width(h.ctx);
    ui::progress_bar(h.ctx, 0.5f);
    bar = h.last();
  });
  EXPECT_EQ(bar.width(), width) << "default: the content width";
}

// ---------------------------------------------------------------------------------------------
// Colour

TEST(UiWidgets, ColorSwatchTooltipCheckerAndClick) {
  Harness h;
  ui::Color c = ui::rgba(255, 128, 0);
  bool clicked = false;
  ui::Rect sw;
  auto run = [&] {
    h.frame([&] {
      clicked = ui::color_swatch(h.ctx, "##c", c) || clicked;
      sw = h.last();
    });
  };
  run();
  EXPECT_EQ(count_color(h.window().draw_list, h.ctx.metrics().checker_dark), 0u) << "opaque: no checkerboard";
  c = ui::rgba(255, 128, 0, 100);
  run();
  EXPECT_GT(count_color(h.window().draw_list, h.ctx.metrics().checker_dark), 0u);
  EXPECT_EQ(count_color(h.window().draw_list, c), 4u) << "one quad of the colour";
  h.move_to(sw);
  run();
  run();
  EXPECT_EQ(h.ctx.draw_data().lists.size(), 2u) << "hovering shows the tooltip";
  h.click(run);
  EXPECT_TRUE(clicked);
}

TEST(UiWidgets, ColorEditDragsAComponent) {
  Harness h;
  float col[4] = {0.5f, 0.2f, 0.2f, 1.0f};
  ui::Rect whole;
  bool changed = false;
  auto run = [&] {
    h.frame([&] {
      changed = ui::color_edit(h.ctx, "tint", col) || changed;
      whole = h.last();
    });
  };
  run();
  const float x = whole.x0 + 4.0f, y = (whole.y0 + whole.y1) * 0.5f;  // on the R field
  h.move(x, y);
  run();
  h.mouse(true, run);
  h.move(x + 10.0f, y);
  run();
  h.mouse(false, run);
  EXPECT_TRUE(changed);
  EXPECT_NEAR(col[0], (128.0f + 10.0f) / 255.0f, 1e-5f);
  EXPECT_FLOAT_EQ(col[1], 0.2f) << "the others untouched";
  EXPECT_EQ(h.ctx.duplicate_id_count(), 0);
}

// ---------------------------------------------------------------------------------------------
// Tooltips

TEST(UiWidgets, ItemTooltipAppearsAfterTheDelay) {
  Harness h;
  h.step = 0.15;
  bool shown = false;
  ui::Rect b;
  auto run = [&] {
    h.frame([&] {
      ui::button(h.ctx, "Hover");
      b = h.last();
      shown = ui::item_tooltip(h.ctx, "explains");
      ui::button(h.ctx, "Other");
      ui::item_tooltip(h.ctx, "other");
    });
  };
  run();
  h.move_to(b);
  std::vector<bool> seen;
  for (int i = 0; i < 5; ++i) {
    run();
    seen.push_back(shown);
  }
  // Hovered from frame 0 on, 0.15 s a frame: rested 0.45 s >= 0.4 s at frame 3.
  EXPECT_EQ(seen, (std::vector<bool>{false, false, false, true, true}));
  EXPECT_EQ(h.ctx.draw_data().lists.size(), 2u) << "the tooltip window is drawn";
  h.move(390, 290);
  run();
  EXPECT_FALSE(shown);
  h.move_to(b);
  run();
  EXPECT_FALSE(shown) << "leaving restarts the timer";
  h.frame([&] {
    ui::button(h.ctx, "Now");  // where "Hover" was: hovered at once
    shown = ui::item_tooltip(h.ctx, "at once", 0.0f);
  });
  EXPECT_TRUE(shown) << "delay 0: shown on the first hovered frame";
}

// ---------------------------------------------------------------------------------------------
// Tables

TEST(UiWidgets, TableCellsLieInTheirColumnsWithAHeaderRow) {
  Harness h;
  constexpr int kRows = 4;
  ui::Rect cells[kRows][3], buttons[kRows][3];
  ui::Rect table, content_before, content_after, next_item;
  ui::Rect header_probe;
  bool began = false;
  h.frame([&] {
    content_before = h.ctx.current_window()->content_rect;
    began = ui::begin_table(h.ctx, "t", 3, {}, ui::kTableRowBg | ui::kTableBorders);
    if (!began) return;
    ui::table_setup_column(h.ctx, "Name", 80.0f, ui::kColumnFixed);
    ui::table_setup_column(h.ctx, "A", 1.0f);
    ui::table_setup_column(h.ctx, "B", 2.0f);
    ui::table_headers_row(h.ctx);
    for (int r = 0; r < kRows; ++r) {
      ui::table_next_row(h.ctx);
      h.ctx.push_id(r);
      for (int c = 0; c < 3; ++c) {
        ui::table_next_column(h.ctx);
        ui::button(h.ctx, "b");  // same label in every cell: scoped by column and row
        buttons[r][c] = h.last();
        cells[r][c] = ui::table_cell_rect(h.ctx);
      }
      h.ctx.pop_id();
    }
    ui::table_set_column(h.ctx, 0);
    header_probe = ui::table_cell_rect(h.ctx);
    ui::end_table(h.ctx);
    table = h.last();
    content_after = h.ctx.current_window()->content_rect;
    ui::text(h.ctx, "below");
    next_item = h.last();
  });
  ASSERT_TRUE(began);
  const ui::Style& m = h.ctx.metrics();
  EXPECT_EQ(h.ctx.duplicate_id_count(), 0);
  EXPECT_EQ(content_after, content_before) << "end_table restores the content rectangle";
  EXPECT_EQ(table.x0, content_before.x0);
  EXPECT_EQ(table.x1, content_before.x1);
  EXPECT_GE(next_item.y0, table.y1) << "the next item goes below the table";
  EXPECT_EQ(next_item.x0, content_before.x0);

  // Columns: fixed 80, then the rest shared 1 : 2, tiling the table's width.
  EXPECT_EQ(cells[0][0].x0, table.x0);
  EXPECT_EQ(cells[0][0].width(), 80.0f);
  EXPECT_EQ(cells[0][1].x0, cells[0][0].x1);
  EXPECT_EQ(cells[0][2].x0, cells[0][1].x1);
  EXPECT_EQ(cells[0][2].x1, table.x1);
  EXPECT_NEAR(cells[0][2].width(), 2.0f * cells[0][1].width(), 1.0f);
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_TRUE(contains(cells[r][c], buttons[r][c])) << "row " << r << " column " << c;
      EXPECT_EQ(buttons[r][c].x0, cells[r][c].x0 + m.cell_padding_x);
      EXPECT_EQ(buttons[r][c].y0, cells[r][c].y0 + m.cell_padding_y);
      EXPECT_EQ(cells[r][c].x0, cells[0][c].x0);
    }
    if (r > 0) {
      EXPECT_EQ(cells[r][0].y0, cells[r - 1][0].y1) << "rows tile";
    }
  }
  // The header row sits between the table's top and the first row.
  const float header_h = h.ctx.font().line_height() + 2.0f * m.cell_padding_y;
  EXPECT_NEAR(cells[0][0].y0, table.y0 + header_h, 0.01f);
  const ui::DrawList& dl = h.window().draw_list;
  EXPECT_EQ(count_color(dl, m.table_header_bg), 4u) << "one header background quad";
  EXPECT_EQ(count_color(dl, m.table_row_bg_alt), 4u * (kRows / 2)) << "every other row";
  const auto header_y = y_extent_of_color(dl, m.table_header_bg);
  EXPECT_EQ(header_y.first, table.y0);
  EXPECT_EQ(header_y.second, cells[0][0].y0);
  const auto alt_y = y_extent_of_color(dl, m.table_row_bg_alt);
  EXPECT_EQ(alt_y.first, cells[1][0].y0) << "the 2nd row's background, from its top...";
  EXPECT_EQ(alt_y.second, cells[3][0].y1) << "... to the 4th row's bottom";
  EXPECT_EQ(header_probe.y0, cells[kRows - 1][0].y0) << "table_set_column stays in the row";
  EXPECT_EQ(dl.commands.size(), 2u) << "no clip changes: frame + body";
}

TEST(UiWidgets, TableNestsInACellAndTallCellsMakeTallRows) {
  Harness h;
  ui::Rect outer_cell, inner_cell, next_cell, second_row;
  h.frame([&] {
    ASSERT_TRUE(ui::begin_table(h.ctx, "outer", 2));
    ui::table_next_column(h.ctx);
    ASSERT_TRUE(ui::begin_table(h.ctx, "inner", 2));
    ui::table_next_column(h.ctx);
    ui::text(h.ctx, "a\nb\nc");  // three lines: the inner row, and so the outer row, is tall
    inner_cell = ui::table_cell_rect(h.ctx);
    ui::end_table(h.ctx);
    outer_cell = ui::table_cell_rect(h.ctx);
    ui::table_next_column(h.ctx);
    next_cell = ui::table_cell_rect(h.ctx);
    ui::table_next_column(h.ctx);  // past the last column: a new row
    second_row = ui::table_cell_rect(h.ctx);
    ui::end_table(h.ctx);
  });
  const ui::Style& m = h.ctx.metrics();
  EXPECT_GE(inner_cell.x0, outer_cell.x0 + m.cell_padding_x);
  EXPECT_LE(inner_cell.x1, outer_cell.x1 - m.cell_padding_x + 0.5f) << "the inner table spans the outer cell";
  EXPECT_EQ(next_cell.x0, outer_cell.x1);
  EXPECT_EQ(next_cell.y0, outer_cell.y0) << "the same row";
  EXPECT_NEAR(second_row.y0 - outer_cell.y0,
              3.0f * h.ctx.font().line_height() + 4.0f * m.cell_padding_y, 0.01f)
      << "the row is as tall as its tallest cell";
  EXPECT_EQ(second_row.x0, outer_cell.x0);
  EXPECT_EQ(h.ctx.duplicate_id_count(), 0);
}

// A scrolling table's header stays at the top of the view: its background (drawn last, over
// the rows) starts at the table's top whatever the scroll, and the rows still land at their
// places below the header's reserved space.
TEST(UiWidgets, ScrollingTableKeepsItsHeaderInView) {
  Harness h;
  ui::Rect table;
  float scroll = 0.0f, row_h = 0.0f;
  auto run = [&] {
    h.frame([&] {
      if (!ui::begin_table(h.ctx, "big", 2, {0.0f, 200.0f})) return;
      ui::table_setup_column(h.ctx, "#");
      ui::table_setup_column(h.ctx, "value");
      ui::table_headers_row(h.ctx);
      row_h = ui::table_row_height(h.ctx);
      ui::ListClipper clip(h.ctx, 1000, row_h);
      for (int i = clip.first(); i < clip.last(); ++i) {
        ui::table_next_row(h.ctx);
        h.ctx.push_id(i);
        ui::table_next_column(h.ctx);
        ui::text(h.ctx, std::to_string(i));
        h.ctx.pop_id();
      }
      clip.end();
      scroll = ui::scroll_y(h.ctx);
      ui::end_table(h.ctx);
      table = h.last();
    });
  };
  auto header_top = [&] {
    float top = 1e9f;
    for (const ui::DrawVertex& v : h.window().draw_list.vertices)
      if (v.color == h.ctx.metrics().table_header_bg) top = std::min(top, v.y);
    return top;
  };
  auto header_bottom = [&] {
    float bottom = -1e9f;
    for (const ui::DrawVertex& v : h.window().draw_list.vertices)
      if (v.color == h.ctx.metrics().table_header_bg) bottom = std::max(bottom, v.y);
    return bottom;
  };
  run();
  run();
  EXPECT_NEAR(header_top(), table.y0, 0.5f);
  EXPECT_NEAR(header_bottom() - header_top(), row_h, 1.0f);
  h.move_to(table);
  h.ctx.input.wheel.y = -30.0f;
  run();
  run();
  ASSERT_GT(scroll, 5.0f * row_h);
  EXPECT_NEAR(header_top(), table.y0, 0.5f) << "still at the top of the view";
  EXPECT_NEAR(header_bottom() - header_top(), row_h, 1.0f) << "one row tall, not covering the rows";
  // Its background is the last quad drawn in the list's item command: over the rows.
  const ui::DrawList& dl = h.window().draw_list;
  bool header_after_rows = false;
  for (std::size_t i = dl.vertices.size(); i-- > 0;) {
    if (dl.vertices[i].color == h.ctx.metrics().table_header_bg) {
      header_after_rows = true;
      break;
    }
    if (dl.vertices[i].color == h.ctx.metrics().table_row_bg_alt) break;
  }
  EXPECT_TRUE(header_after_rows);
}

TEST(UiWidgets, TenThousandRowTableWithClipperLaysOutOnlyVisibleRowsAndScrolls) {
  Harness h;
  constexpr int kRows = 10000;
  std::vector<int> submitted;
  float row_h = 0.0f, scroll = 0.0f, scroll_max = 0.0f;
  ui::Rect table, first_cell;
  bool rows_in_place = true;
  auto run = [&] {
    submitted.clear();
    h.frame([&] {
      if (!ui::begin_table(h.ctx, "big", 2, {0.0f, 200.0f})) return;
      ui::table_setup_column(h.ctx, "#", 60.0f, ui::kColumnFixed);
      ui::table_setup_column(h.ctx, "value");
      row_h = ui::table_row_height(h.ctx);
      ui::ListClipper clip(h.ctx, kRows, row_h);
      const ui::Rect content = h.ctx.current_window()->content_rect;
      for (int i = clip.first(); i < clip.last(); ++i) {
        ui::table_next_row(h.ctx);
        h.ctx.push_id(i);
        ui::table_next_column(h.ctx);
        if (i == clip.first()) first_cell = ui::table_cell_rect(h.ctx);
        // Rows land where their index puts them.
        if (std::fabs(ui::table_cell_rect(h.ctx).y0 - (content.y0 - ui::scroll_y(h.ctx) + i * row_h)) > 0.01f)
          rows_in_place = false;
        ui::text(h.ctx, std::to_string(i));
        ui::table_next_column(h.ctx);
        ui::text(h.ctx, "row");
        h.ctx.pop_id();
        submitted.push_back(i);
      }
      clip.end();
      scroll = ui::scroll_y(h.ctx);
      scroll_max = ui::scroll_max_y(h.ctx);
      ui::end_table(h.ctx);
      table = h.last();
    });
  };
  run();
  run();
  EXPECT_EQ(table.height(), 200.0f);
  ASSERT_FALSE(submitted.empty());
  EXPECT_EQ(submitted.front(), 0);
  const int visible = static_cast<int>(std::ceil(200.0f / row_h));
  EXPECT_LE(static_cast<int>(submitted.size()), visible + 1) << "only the visible rows";
  EXPECT_LT(h.ctx.draw_data().total_vertices, 4000u) << "a few rows' worth of vertices";
  EXPECT_NEAR(scroll_max, kRows * row_h - 200.0f, 2.0f) << "the scroll range spans all rows";
  EXPECT_TRUE(rows_in_place);
  EXPECT_EQ(h.ctx.duplicate_id_count(), 0);

  // The wheel over the table scrolls it: later rows are submitted, at their places.
  h.move_to(table);
  h.ctx.input.wheel.y = -20.0f;
  run();
  run();
  EXPECT_GT(scroll, 0.0f);
  ASSERT_FALSE(submitted.empty());
  EXPECT_GT(submitted.front(), 10);
  EXPECT_EQ(submitted.front(), static_cast<int>(std::floor(scroll / row_h)));
  EXPECT_LE(first_cell.y0, table.y0) << "the first submitted row reaches the top of the view";
  EXPECT_GT(first_cell.y0 + row_h, table.y0);
  EXPECT_TRUE(rows_in_place);

  // Scrolled to the end: the last row is submitted.
  h.ctx.input.wheel.y = -1e6f;
  run();
  run();
  ASSERT_FALSE(submitted.empty());
  EXPECT_EQ(submitted.back(), kRows - 1);
  EXPECT_LE(static_cast<int>(submitted.size()), visible + 1);
}

TEST(UiWidgets, ListClipperOutsideATableReservesTheWholeList) {
  Harness h;
  std::vector<int> submitted;
  float max_scroll = 0.0f, scroll = 0.0f;
  ui::Rect after, content, first_line;
  float pitch = 0.0f;
  auto run = [&] {
    submitted.clear();
    h.frame([&] {
      pitch = h.ctx.font().line_height() + h.ctx.metrics().item_spacing_y;  // the font is built by begin_frame
      content = h.ctx.current_window()->content_rect;
      scroll = ui::scroll_y(h.ctx);
      ui::ListClipper clip(h.ctx, 1000, pitch);
      for (int i = clip.first(); i < clip.last(); ++i) {
        ui::text(h.ctx, "line");
        if (i == clip.first()) first_line = h.last();
        submitted.push_back(i);
      }
      clip.end();
      ui::text(h.ctx, "after");
      after = h.last();
      max_scroll = ui::scroll_max_y(h.ctx);
    });
  };
  run();
  run();
  EXPECT_LT(submitted.size(), 30u);
  EXPECT_NEAR(after.y0 - content.y0, 1000.0f * pitch, 1.0f) << "laid out below all 1000 lines";
  EXPECT_GT(max_scroll, 1000.0f * pitch - 300.0f);

  h.move(200, 150);
  h.ctx.input.wheel.y = -30.0f;
  run();
  run();
  ASSERT_GT(scroll, 0.0f);
  ASSERT_FALSE(submitted.empty());
  EXPECT_EQ(submitted.front(), static_cast<int>(std::floor(scroll / pitch)));
  EXPECT_NEAR(first_line.y0, content.y0 - scroll + submitted.front() * pitch, 0.01f)
      << "the first visible line is where the whole list would put it";
  EXPECT_LT(submitted.size(), 30u);
}

// ---------------------------------------------------------------------------------------------
// IDs and draw calls across the widgets

TEST(UiWidgets, DuplicateIdsAreStillDetected) {
  Harness h;
  const char* const items[] = {"x", "x"};  // the same text twice: scoped by index
  int cur = 0;
  float f = 0.0f;
  h.frame([&] {
    ui::radio_button(h.ctx, "same", true);
    ui::selectable(h.ctx, "same", false);
  });
  EXPECT_EQ(h.ctx.duplicate_id_count(), 1);
  EXPECT_EQ(h.ctx.first_duplicate_label(), "same");
  h.frame([&] {
    ui::drag_float(h.ctx, "v", &f);
    ui::combo(h.ctx, "v", &cur, items, 2);
    ui::collapsing_header(h.ctx, "v");
  });
  EXPECT_EQ(h.ctx.duplicate_id_count(), 2);
  h.frame([&] {
    if (ui::begin_table(h.ctx, "t", 1)) {
      for (int r = 0; r < 2; ++r) {
        ui::table_next_column(h.ctx);
        ui::button(h.ctx, "cell");  // no per-row push_id: the same id in both rows
      }
      ui::end_table(h.ctx);
    }
    ui::button(h.ctx, "t");  // the table's own label
  });
  EXPECT_EQ(h.ctx.duplicate_id_count(), 2);
  EXPECT_EQ(h.ctx.first_duplicate_label(), "cell");
  h.frame([&] {
    ui::radio_button(h.ctx, "a", true);
    ui::selectable(h.ctx, "b", false);
    ui::drag_float(h.ctx, "c", &f);
    ui::combo(h.ctx, "d", &cur, items, 2);
    if (ui::tree_node(h.ctx, "e", true)) {
      ui::button(h.ctx, "a");
      ui::tree_pop(h.ctx);
    }
  });
  EXPECT_EQ(h.ctx.duplicate_id_count(), 0);
}

TEST(UiWidgets, WidgetsDrawWithoutClipChanges) {
  Harness h;
  const char* const items[] = {"one", "two"};
  int cur = 0, radio = 0;
  float f = 1.0f;
  float col[4] = {1.0f, 0.5f, 0.0f, 0.5f};
  h.frame([&] {
    ui::radio_button(h.ctx, "r", &radio, 0);
    ui::drag_float(h.ctx, "d", &f);
    ui::selectable(h.ctx, "s", true);
    ui::combo(h.ctx, "c", &cur, items, 2);
    ui::collapsing_header(h.ctx, "h");
    if (ui::tree_node(h.ctx, "n", true)) ui::tree_pop(h.ctx);
    ui::progress_bar(h.ctx, 0.3f);
    ui::color_edit(h.ctx, "col", col);
  });
  EXPECT_EQ(h.window().draw_list.commands.size(), 2u) << "the window's frame and its body, nothing more";
}

}  // namespace
