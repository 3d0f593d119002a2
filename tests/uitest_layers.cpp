// Tests of ui/'s windows beyond one flat window: scroll regions and child regions, nested
// windows (popups, tooltips) and their layers, the resize grip. Input is scripted frame by frame.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "ui/context.h"
#include "ui/layout.h"
#include "ui/menu.h"
#include "ui/popup.h"
#include "ui/widgets.h"

namespace {

struct Frames {
  ui::Context ctx;
  Frames() { ctx.input.display_size = {800.0f, 600.0f}; }
  void run(const std::function<void()>& body) {
    ctx.begin_frame();
    body();
    ctx.end_frame();
    ctx.input.time += 1.0 / 60.0;
  }
  void move(float x, float y) { ctx.input.mouse_pos = {x, y}; }
  void mouse(bool down) { ctx.input.mouse_down[ui::kMouseLeft] = down; }
};

void rows(ui::Context& ctx, int n) {
  for (int i = 0; i < n; ++i) {
    ctx.push_id(i);
    ui::button(ctx, "row");
    ctx.pop_id();
  }
}

// The window "Long" (300 x 200 at the origin, 60 rows of buttons): what its last frame reported.
struct LongWindow {
  float scroll = -1.0f, max_scroll = -1.0f;
  ui::Rect content;
};
void long_window_frame(Frames& f, LongWindow* w) {
  f.run([&] {
    ui::begin_window(f.ctx, "Long", {0, 0}, {300, 200});
    rows(f.ctx, 60);
    w->scroll = ui::scroll_y(f.ctx);
    w->max_scroll = ui::scroll_max_y(f.ctx);
    w->content = f.ctx.current_window()->content_rect;
    ui::end_window(f.ctx);
  });
}

TEST(UiScroll, TallContentGetsAScrollbarAndTheWheelScrollsWithinRange) {
  Frames f;
  LongWindow w;
  auto frame = [&] { long_window_frame(f, &w); };
  frame();
  const float full_width = w.content.width();
  frame();  // now last frame's content height is known
  EXPECT_LT(w.content.width(), full_width) << "the scrollbar takes room on the right";
  EXPECT_GT(w.max_scroll, 1000.0f);
  EXPECT_EQ(w.scroll, 0.0f);

  f.move(150, 100);
  f.ctx.input.wheel.y = -2.0f;  // two lines down
  frame();
  frame();
  EXPECT_GT(w.scroll, 0.0f);
  const float after_two = w.scroll;
  EXPECT_NEAR(after_two, 2.0f * 3.0f * f.ctx.font().line_height(), 1.0f);

  f.ctx.input.wheel.y = -1000.0f;
  frame();
  frame();
  EXPECT_EQ(w.scroll, w.max_scroll) << "clamped at the end";
  f.ctx.input.wheel.y = 1000.0f;
  frame();
  frame();
  EXPECT_EQ(w.scroll, 0.0f) << "clamped at the top";
}

TEST(UiScroll, DraggingTheGrabToTheBottomScrollsToTheEnd) {
  Frames f;
  LongWindow w;
  auto frame = [&] { long_window_frame(f, &w); };
  frame();
  frame();
  const float sb = f.ctx.metrics().scrollbar_size;
  const float title = std::round(f.ctx.frame_height());
  f.move(300 - sb * 0.5f, title + f.ctx.metrics().window_padding + 5.0f);  // on the grab, at the top
  f.mouse(true);
  frame();
  f.move(300 - sb * 0.5f, 5000.0f);  // far below the window: still held
  frame();
  frame();
  EXPECT_EQ(w.scroll, w.max_scroll);
  f.mouse(false);
  frame();
  frame();
  EXPECT_EQ(w.scroll, w.max_scroll) << "stays after release";
}

TEST(UiScroll, TheWheelScrollsTheInnermostRegionUnderTheMouse) {
  Frames f;
  float outer = 0.0f, inner = 0.0f;
  ui::Rect child;
  auto frame = [&] {
    f.run([&] {
      ui::begin_window(f.ctx, "W", {0, 0}, {400, 300});
      ui::begin_child(f.ctx, "list", {300, 120});
      rows(f.ctx, 40);
      inner = ui::scroll_y(f.ctx);
      ui::end_child(f.ctx);
      child = f.ctx.current_window()->last_item;
      rows(f.ctx, 40);
      outer = ui::scroll_y(f.ctx);
      ui::end_window(f.ctx);
    });
  };
  frame();
  frame();
  EXPECT_EQ(child.height(), 120.0f);
  f.move((child.x0 + child.x1) * 0.5f, (child.y0 + child.y1) * 0.5f);
  f.ctx.input.wheel.y = -1.0f;
  frame();
  frame();
  EXPECT_GT(inner, 0.0f) << "the child scrolled";
  EXPECT_EQ(outer, 0.0f) << "the window did not";

  f.move(350, 250);  // in the window, outside the child
  f.ctx.input.wheel.y = -1.0f;
  frame();
  frame();
  EXPECT_GT(outer, 0.0f);
}

TEST(UiScroll, ItemsScrolledOutOfAChildAreNotHot) {
  Frames f;
  ui::Id hot_after = 0;
  ui::Rect child;
  auto frame = [&] {
    f.run([&] {
      ui::begin_window(f.ctx, "W", {0, 0}, {400, 300});
      ui::text(f.ctx, "above");
      ui::begin_child(f.ctx, "list", {300, 100});
      rows(f.ctx, 40);
      ui::end_child(f.ctx);
      child = f.ctx.current_window()->last_item;
      ui::end_window(f.ctx);
    });
    hot_after = f.ctx.hot_id();
  };
  frame();
  f.move(50, child.y0 - 2.0f);  // just above the child: rows may extend there when scrolled
  f.ctx.input.wheel.y = 0;
  frame();
  EXPECT_EQ(hot_after, 0u);
}

TEST(UiPopup, OpensOnPressStaysOnInsideClickClosesOnOutsidePressAndToggles) {
  Frames f;
  bool open = false;
  bool item_clicked = false;
  ui::Rect opener, popup_rect;
  std::size_t lists = 0;
  auto frame = [&] {
    f.run([&] {
      ui::begin_window(f.ctx, "Main", {0, 0}, {400, 300});
      ui::button(f.ctx, "Menu");
      opener = f.ctx.current_window()->last_item;
      const ui::ItemInteraction dummy{};
      (void)dummy;
      if (f.ctx.active_id() == f.ctx.last_item_id() && f.ctx.mouse_pressed()) ui::open_popup(f.ctx, "menu", {opener.x0, opener.y1});
      open = ui::begin_popup(f.ctx, "menu");
      if (open) {
        item_clicked = ui::button(f.ctx, "Item") || item_clicked;
        popup_rect = f.ctx.current_window()->rect;
        ui::end_popup(f.ctx);
      }
      ui::end_window(f.ctx);
    });
    lists = f.ctx.draw_data().lists.size();
  };
  auto click = [&](float x, float y) {
    f.move(x, y);
    frame();
    f.mouse(true);
    frame();
    f.mouse(false);
    frame();
  };
  frame();
  click(opener.x0 + 5, opener.y0 + 5);
  ASSERT_TRUE(open);
  frame();  // the auto-sized popup is drawn from its second frame
  EXPECT_EQ(lists, 2u) << "the popup's list after the window's";
  EXPECT_EQ(f.ctx.draw_data().lists.back(), &f.ctx.find_window(f.ctx.popup_stack()[0].window)->draw_list);
  EXPECT_GE(popup_rect.y0, opener.y1 - 0.5f);

  click(popup_rect.x0 + f.ctx.metrics().window_padding + 3, popup_rect.y0 + f.ctx.metrics().window_padding + 3);
  EXPECT_TRUE(item_clicked);
  EXPECT_TRUE(open) << "a click inside keeps it open";

  click(opener.x0 + 5, opener.y0 + 5);
  EXPECT_FALSE(open) << "a press on the opener closes it and does not reopen it";

  click(opener.x0 + 5, opener.y0 + 5);
  EXPECT_TRUE(open);
  click(390, 290);
  EXPECT_FALSE(open) << "a press outside closes it";
}

TEST(UiPopup, EscapeClosesAndAnUnbegunPopupCloses) {
  Frames f;
  bool open = false, show = true;
  auto frame = [&] {
    f.run([&] {
      ui::begin_window(f.ctx, "Main", {0, 0}, {400, 300});
      if (f.ctx.frame() == 1) ui::open_popup(f.ctx, "p", {10, 10});
      open = show && ui::begin_popup(f.ctx, "p");
      if (open) {
        ui::text(f.ctx, "hello");
        ui::end_popup(f.ctx);
      }
      ui::end_window(f.ctx);
    });
  };
  frame();
  frame();
  EXPECT_TRUE(open);
  f.ctx.input.set_key(ui::Key::Escape, true);
  frame();
  f.ctx.input.set_key(ui::Key::Escape, false);
  EXPECT_FALSE(open);

  f.ctx.popup_stack().clear();
  f.run([&] {
    ui::begin_window(f.ctx, "Main", {0, 0}, {400, 300});
    ui::open_popup(f.ctx, "p", {10, 10});
    ui::end_window(f.ctx);
  });
  EXPECT_EQ(f.ctx.popup_stack().size(), 1u);
  show = false;
  frame();  // not begun: it closes
  EXPECT_TRUE(f.ctx.popup_stack().empty());
}

TEST(UiPopup, NestedWindowRestoresTheIdStackOfItsParent) {
  Frames f;
  ui::Id before = 0, after = 0, inside = 0;
  f.run([&] {
    ui::begin_window(f.ctx, "Main", {0, 0}, {400, 300});
    f.ctx.push_id("scope");
    before = f.ctx.get_id("x");
    ui::open_popup(f.ctx, "p", {10, 10});
    if (ui::begin_popup(f.ctx, "p")) {
      inside = f.ctx.get_id("x");
      EXPECT_EQ(f.ctx.window_depth(), 2u);
      ui::end_popup(f.ctx);
    }
    after = f.ctx.get_id("x");
    f.ctx.pop_id();
    ui::end_window(f.ctx);
  });
  EXPECT_EQ(before, after);
  EXPECT_NE(before, inside);
}

TEST(UiTooltip, DrawnOnTopAndNeverHovered) {
  Frames f;
  ui::Id button_id = 0;
  bool tooltip_drawn = false;
  ui::Rect b;
  auto frame = [&] {
    f.run([&] {
      ui::begin_window(f.ctx, "Main", {0, 0}, {400, 300});
      ui::button(f.ctx, "Hover me");
      b = f.ctx.current_window()->last_item;
      button_id = f.ctx.last_item_id();
      if (f.ctx.is_item_hovered()) ui::set_tooltip(f.ctx, "a tip");
      ui::end_window(f.ctx);
    });
    tooltip_drawn = f.ctx.draw_data().lists.size() == 2;
  };
  f.move(b.x0 + 4, b.y0 + 4);
  frame();
  f.move(b.x0 + 4, b.y0 + 4);
  frame();
  frame();
  EXPECT_TRUE(tooltip_drawn);
  const ui::WindowState* tip = f.ctx.find_window(ui::hash_label("##tooltip", ui::kIdRootSeed));
  ASSERT_NE(tip, nullptr);
  EXPECT_GT(tip->rect.x0, b.x0 + 4);
  // Move onto the tooltip: the button under it (if any) or the window stays the hovered one.
  f.move(tip->rect.x0 + 2, tip->rect.y0 + 2);
  frame();
  EXPECT_NE(f.ctx.hovered_window_id(), tip->id);
  EXPECT_EQ(f.ctx.hovered_window_id(), ui::hash_label("Main", ui::kIdRootSeed));
}

TEST(UiWindow, ResizeGripDragChangesSizeWithAMinimum) {
  Frames f;
  ui::Vec2 size;
  auto frame = [&] {
    f.run([&] {
      ui::begin_window(f.ctx, "R", {100, 100}, {200, 150});
      size = f.ctx.current_window()->size;
      ui::end_window(f.ctx);
    });
  };
  frame();
  f.move(100 + 200 - 3, 100 + 150 - 3);
  frame();
  f.mouse(true);
  frame();
  f.move(100 + 260 - 3, 100 + 190 - 3);
  frame();
  frame();
  EXPECT_EQ(size.x, 260.0f);
  EXPECT_EQ(size.y, 190.0f);
  f.move(0, 0);  // far up-left: clamped to the minimum
  frame();
  frame();
  EXPECT_GT(size.x, 20.0f);
  EXPECT_GT(size.y, 20.0f);
  f.mouse(false);
  frame();
}

TEST(UiWindow, DockedLayerStaysBehindFloatingEvenWhenPressed) {
  Frames f;
  auto frame = [&] {
    f.run([&] {
      ui::begin_window(f.ctx, "Float", {50, 50}, {200, 200});
      ui::end_window(f.ctx);
      f.ctx.set_next_window_rect({0, 0, 800, 600});
      ui::begin_window(f.ctx, "Docked", {0, 0}, {0, 0}, ui::kWindowDocked);
      ui::end_window(f.ctx);
    });
  };
  frame();
  f.move(600, 500);  // on the docked window only
  frame();
  f.mouse(true);
  frame();
  f.mouse(false);
  frame();
  ASSERT_EQ(f.ctx.draw_data().lists.size(), 2u);
  EXPECT_EQ(f.ctx.draw_data().lists[0], &f.ctx.find_window(ui::hash_label("Docked", ui::kIdRootSeed))->draw_list);
  f.move(100, 100);
  frame();
  EXPECT_EQ(f.ctx.hovered_window_id(), ui::hash_label("Float", ui::kIdRootSeed));
}

TEST(UiMenu, PressOpensHoverSwitchesItemTogglesAndCloses) {
  Frames f;
  bool grid = false, file_open = false, view_open = false;
  ui::Rect file_title, view_title, item;
  auto frame = [&] {
    f.run([&] {
      ui::begin_main_menu_bar(f.ctx);
      file_open = ui::begin_menu(f.ctx, "File");
      file_title = f.ctx.find_window(ui::hash_label("##mainmenubar", ui::kIdRootSeed))->last_item;
      if (file_open) {
        ui::menu_item(f.ctx, "Quit", "Ctrl+Q");
        ui::end_menu(f.ctx);
      }
      view_open = ui::begin_menu(f.ctx, "View");
      if (view_open) {
        ui::menu_item(f.ctx, "Grid", "", &grid);
        item = f.ctx.current_window()->last_item;
        ui::end_menu(f.ctx);
      }
      ui::end_main_menu_bar(f.ctx);
    });
  };
  frame();
  // the "View" title sits right of "File" on the bar
  f.move(file_title.x1 + 20.0f, file_title.y0 + 5.0f);
  frame();
  f.move(file_title.x0 + 5, file_title.y0 + 5);
  frame();
  f.mouse(true);
  frame();
  f.mouse(false);
  frame();
  EXPECT_TRUE(file_open);
  EXPECT_FALSE(view_open);
  f.move(file_title.x1 + 20.0f, file_title.y0 + 5.0f);  // over "View"
  frame();
  frame();
  EXPECT_FALSE(file_open);
  EXPECT_TRUE(view_open);
  frame();  // the menu is drawn (and its rows hit-tested) from its second frame
  f.move(item.x0 + 10, item.y0 + 4);
  frame();
  f.mouse(true);
  frame();
  f.mouse(false);
  frame();
  EXPECT_TRUE(grid);
  frame();
  EXPECT_FALSE(view_open) << "a chosen item closes the menu";
  EXPECT_LE(file_title.y1, ui::main_menu_bar_height(f.ctx));
}

}  // namespace
