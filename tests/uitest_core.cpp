// Tests of ui/ (the in-tree immediate-mode toolkit), headless: input is scripted frame by frame
// into a ui::Context and the tests assert what the widgets return, the hot/active state, the
// draw lists and the font.
#include <gtest/gtest.h>


#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "ui/context.h"
#include "ui/draw_list.h"
#include "ui/font.h"
#include "ui/id.h"
#include "ui/layout.h"
#include "ui/utf8.h"
#include "ui/widgets.h"
#include "uitest_harness.h"

namespace {

using uitest::Harness;

// One frame of a text field "path" editing `value`, its rectangle recorded: the run of the
// text-editing tests.
std::function<void()> path_field(Harness& h, std::string& value) {
  return [&h, &value] {
    h.frame([&] {
      ui::input_text(h.ctx, "path", &value);
      h.record();
    });
  };
}

// ---------------------------------------------------------------------------------------------
// Button

TEST(UiCore, ButtonClickIsTrueExactlyOnTheReleaseFrame) {
  Harness h;
  std::vector<bool> clicked;
  auto run = h.item_frame([&] { clicked.push_back(ui::button(h.ctx, "OK")); });
  h.move(-100, -100);
  run();                         // 0: lay out, find the button
  const ui::Rect bb = h.last_rect;
  ASSERT_GT(bb.width(), 0.0f);
  h.move_to(bb);
  run();                         // 1: hover
  EXPECT_EQ(h.ctx.hot_id(), h.last_id);
  h.mouse(true, run);            // 2: press
  EXPECT_EQ(h.ctx.active_id(), h.last_id);
  run();                         // 3: held
  h.mouse(false, run);           // 4: release over it
  run();                         // 5: after
  EXPECT_EQ(clicked, (std::vector<bool>{false, false, false, false, true, false}));
  EXPECT_EQ(h.ctx.active_id(), 0u);
}

TEST(UiCore, ButtonPressedThenReleasedOutsideDoesNotClick) {
  Harness h;
  bool any_click = false;
  auto run = h.item_frame([&] { any_click |= ui::button(h.ctx, "OK"); });
  run();
  const ui::Rect bb = h.last_rect;
  h.move_to(bb);
  run();
  h.mouse(true, run);
  h.move(bb.x1 + 50.0f, bb.y1 + 50.0f);  // leave the button, still held
  run();
  EXPECT_EQ(h.ctx.active_id(), h.last_id) << "a held item stays active outside it";
  EXPECT_NE(h.ctx.hot_id(), h.last_id);
  h.mouse(false, run);
  run();
  EXPECT_FALSE(any_click);
  EXPECT_EQ(h.ctx.active_id(), 0u);
}

TEST(UiCore, PressOnEmptySpaceThenDragOntoButtonNeitherHotNorClick) {
  Harness h;
  bool any_click = false;
  auto run = h.item_frame([&] { any_click |= ui::button(h.ctx, "OK"); });
  run();
  const ui::Rect bb = h.last_rect;
  h.move(300.0f, 250.0f);  // window background, no item
  run();
  h.mouse(true, run);
  EXPECT_EQ(h.ctx.active_id(), ui::Context::kVoidId);
  h.move_to(bb);
  run();
  EXPECT_EQ(h.ctx.hot_id(), 0u) << "no item becomes hot while a press elsewhere is held";
  h.mouse(false, run);
  EXPECT_FALSE(any_click);
  run();
  EXPECT_EQ(h.ctx.hot_id(), h.last_id);  // hovering normally again
}

// ---------------------------------------------------------------------------------------------
// Slider

TEST(UiCore, SliderDraggedPastRightEndClampsAtMaxAndStaysActive) {
  Harness h;
  float value = 0.5f;
  auto run = h.item_frame([&] { ui::slider_float(h.ctx, "speed", &value, 0.0f, 2.0f); });
  run();
  const ui::Id id = h.last_id;  // the slider's
  const ui::Rect bb = h.last_rect;
  h.move((bb.x0 + bb.x1) * 0.25f, (bb.y0 + bb.y1) * 0.5f);  // on the frame (left part of bb)
  run();
  h.mouse(true, run);
  EXPECT_EQ(h.ctx.active_id(), id);
  EXPECT_GT(value, 0.0f);
  EXPECT_LT(value, 2.0f);
  h.move(bb.x1 + 500.0f, bb.y1 + 80.0f);  // far right of the slider and below it
  run();
  EXPECT_FLOAT_EQ(value, 2.0f);
  EXPECT_EQ(h.ctx.active_id(), id) << "dragged past its end, the slider stays active";
  h.move(780.0f, 590.0f);  // outside the window too
  run();
  EXPECT_FLOAT_EQ(value, 2.0f);
  EXPECT_EQ(h.ctx.active_id(), id);
  h.move(-300.0f, bb.y0);  // past the left end
  run();
  EXPECT_FLOAT_EQ(value, 0.0f);
  h.mouse(false, run);
  EXPECT_EQ(h.ctx.active_id(), 0u);
  EXPECT_FLOAT_EQ(value, 0.0f);
}

TEST(UiCore, SliderIntRoundsAndClamps) {
  Harness h;
  int value = 3;
  auto run = h.item_frame([&] { ui::slider_int(h.ctx, "count", &value, 1, 10); });
  run();
  const ui::Rect bb = h.last_rect;
  h.move(bb.x0 + 2.0f, (bb.y0 + bb.y1) * 0.5f);
  run();
  h.mouse(true, run);
  EXPECT_EQ(value, 1);
  h.move(bb.x1 + 1000.0f, bb.y0);
  run();
  EXPECT_EQ(value, 10);
  h.mouse(false, run);
}

// Ctrl-clicks the slider of `h` at `bb`, then types `typed` over a frame.
void ctrl_click_and_type(Harness& h, const ui::Rect& bb, const std::function<void()>& run,
                         const std::string& typed) {
  h.move(bb.x0 + 4.0f, (bb.y0 + bb.y1) * 0.5f);
  run();
  h.ctx.input.ctrl = true;
  h.mouse(true, run);
  h.mouse(false);
  h.ctx.input.ctrl = false;
  run();
  h.ctx.input.text = typed;
  run();
}

TEST(UiCore, SliderCtrlClickTypeValueAndEnterSetsIt) {
  Harness h;
  float value = 0.75f;
  auto run = h.item_frame([&] { ui::slider_float(h.ctx, "alpha", &value, 0.0f, 1.0f); });
  run();
  const ui::Id id = h.last_id;  // the slider's
  ctrl_click_and_type(h, h.last_rect, run, "0.25");
  EXPECT_EQ(h.ctx.text_edit.id, id) << "ctrl-click turns the slider into a text field";
  EXPECT_EQ(h.ctx.text_edit.buffer, "0.25") << "typing replaces the selected value";
  EXPECT_FLOAT_EQ(value, 0.75f) << "nothing changes before Enter";
  h.tap_key(ui::Key::Enter, run);
  run();
  EXPECT_FLOAT_EQ(value, 0.25f);
  EXPECT_EQ(h.ctx.text_edit.id, 0u);
}

TEST(UiCore, SliderCtrlClickTypedValueIsClamped) {
  Harness h;
  float value = 0.5f;
  auto run = h.item_frame([&] { ui::slider_float(h.ctx, "alpha", &value, 0.0f, 1.0f); });
  run();
  ctrl_click_and_type(h, h.last_rect, run, "7");
  h.key(ui::Key::Enter, true);
  run();
  EXPECT_FLOAT_EQ(value, 1.0f);
}

TEST(UiCore, SliderCtrlClickEscapeCancels) {
  Harness h;
  float value = 0.75f;
  auto run = h.item_frame([&] { ui::slider_float(h.ctx, "alpha", &value, 0.0f, 1.0f); });
  run();
  ctrl_click_and_type(h, h.last_rect, run, "0.25");
  ASSERT_NE(h.ctx.text_edit.id, 0u);
  h.tap_key(ui::Key::Escape, run);
  run();
  EXPECT_FLOAT_EQ(value, 0.75f);
  EXPECT_EQ(h.ctx.text_edit.id, 0u);
}

TEST(UiCore, InputFloatClickTypeEnter) {
  Harness h;
  float value = 1.0f;
  bool changed = false;
  auto run = h.item_frame([&] { changed |= ui::input_float(h.ctx, "scale", &value); });
  run();
  h.type_into_field(run, "-2.5x");  // 'x' is filtered out of a number field
  h.tap_key(ui::Key::Backspace, run);  // deletes the '5'
  h.ctx.input.text = "75";
  run();
  EXPECT_EQ(h.ctx.text_edit.buffer, "-2.75");
  h.key(ui::Key::Enter, true);
  run();
  EXPECT_TRUE(changed);
  EXPECT_FLOAT_EQ(value, -2.75f);
}

TEST(UiCore, InputFieldCopiesAndPastesThroughTheClipboardHooks) {
  Harness h;
  std::string clipboard = "12.5e1zz";  // the letters are filtered out of a number field
  h.ctx.get_clipboard_text = [&] { return clipboard; };
  h.ctx.set_clipboard_text = [&](const std::string& t) { clipboard = t; };
  float value = 3.0f;
  auto run = h.item_frame([&] { ui::input_float(h.ctx, "scale", &value, "%.1f"); });
  run();
  h.click_into_field(run);
  h.ctx.input.ctrl = true;
  h.tap_key(ui::Key::C, run);  // copies "3.0"
  EXPECT_EQ(clipboard, "3.0");
  clipboard = "12.5e1zz";
  h.tap_key(ui::Key::V, run);  // replaces the selected text
  h.ctx.input.ctrl = false;
  EXPECT_EQ(h.ctx.text_edit.buffer, "12.5e1");
  h.tap_key(ui::Key::Enter, run);
  EXPECT_FLOAT_EQ(value, 125.0f);
}

TEST(UiCore, LongTextInAFieldScrollsToKeepTheCursorInView) {
  Harness h;
  std::string path = "short";
  ui::Rect field;
  float frame_w = 0.0f;
  auto run = [&] {
    h.frame([&] {
      frame_w = ui::item_width(h.ctx);  // the field's frame; its label is right of it
      ui::input_text(h.ctx, "path", &path);
      h.record();
      field = h.last_rect;
    });
  };
  run();
  // Far more than the field holds.
  h.type_into_field(run, "/a/very/long/path/to/some/folder/of/meshes/and/then/the/stanford-bunny-closed.obj");
  // Where the cursor (at the end) is drawn: the text's start, moved left by the scroll.
  const float pad = h.ctx.metrics().frame_padding_x;
  const float cursor_x =
      field.x0 + pad - h.ctx.text_edit.scroll_x + h.ctx.font().text_width(h.ctx.text_edit.buffer);
  EXPECT_GT(h.ctx.font().text_width(h.ctx.text_edit.buffer), frame_w) << "the text is longer than the field";
  EXPECT_GT(h.ctx.text_edit.scroll_x, 0.0f);
  EXPECT_GE(cursor_x, field.x0 + pad);
  EXPECT_LE(cursor_x, field.x0 + frame_w - pad + 1.0f) << "the cursor is inside the frame";
  h.tap_key(ui::Key::Home, run);  // back to the start: the scroll follows
  EXPECT_EQ(h.ctx.text_edit.scroll_x, 0.0f);
  h.tap_key(ui::Key::Enter, run);
  EXPECT_EQ(path, "/a/very/long/path/to/some/folder/of/meshes/and/then/the/stanford-bunny-closed.obj");
}

TEST(UiCore, CharactersTypedInTheFrameOfEnterArePartOfTheCommittedText) {
  // A slow frame can collect the last characters and Enter together: they are committed with
  // the rest (the workbench mouse test once opened "builtin:sphere?level=" for "...level=3").
  Harness h;
  std::string path = "old";
  const auto run = path_field(h, path);
  run();
  h.type_into_field(run, "builtin:sphere?level=");
  h.ctx.input.text = "3";
  h.tap_key(ui::Key::Enter, run);
  EXPECT_EQ(path, "builtin:sphere?level=3");
  EXPECT_EQ(h.ctx.text_edit.id, 0u) << "committed";

  // Likewise a click outside the field in the frame of the last character.
  h.click_into_field(run);
  h.ctx.input.text = "x";
  h.move(h.last_rect.x1 + 300.0f, h.last_rect.y1 + 200.0f);
  h.mouse(true, run);
  h.mouse(false, run);
  EXPECT_EQ(path, "x") << "the selected text was replaced by the typed character, then committed";
}

TEST(UiCore, AHeldKeysRepeatsEachActOnTheText) {
  // A held Backspace or arrow acts once per auto-repeat, however many one frame receives.
  Harness h;
  std::string path = "old";
  const auto run = path_field(h, path);
  run();
  h.type_into_field(run, "abcdefgh");
  h.key(ui::Key::Backspace, true);
  run();  // the press: "abcdefg"
  h.ctx.input.key_repeats[static_cast<int>(ui::Key::Backspace)] = 3;
  run();  // three repeats in one frame: "abcd"
  EXPECT_EQ(h.ctx.key_presses(ui::Key::Backspace), 3);
  EXPECT_EQ(h.ctx.input.key_repeats[static_cast<int>(ui::Key::Backspace)], 0) << "a per-frame field";
  run();  // held, no repeat: nothing
  EXPECT_FALSE(h.ctx.key_pressed(ui::Key::Backspace));
  h.key(ui::Key::Backspace, false);
  h.key(ui::Key::Left, true);
  h.ctx.input.key_repeats[static_cast<int>(ui::Key::Left)] = 2;
  run();  // the press and two repeats: the cursor three to the left, before "b"
  h.key(ui::Key::Left, false);
  h.ctx.input.text = "X";
  run();
  h.tap_key(ui::Key::Enter, run);
  EXPECT_EQ(path, "aXbcd");
}

// ---------------------------------------------------------------------------------------------
// IDs

TEST(UiCore, DuplicateIdsInOneFrameAreDetected) {
  Harness h;
  h.frame([&] {
    ui::button(h.ctx, "OK");
    ui::button(h.ctx, "OK");
    ui::button(h.ctx, "OK");
  });
  EXPECT_EQ(h.ctx.duplicate_id_count(), 2);
  EXPECT_EQ(h.ctx.first_duplicate_label(), "OK");
  h.frame([&] {
    ui::button(h.ctx, "OK");
    ui::button(h.ctx, "Cancel");
  });
  EXPECT_EQ(h.ctx.duplicate_id_count(), 0) << "counted per frame";
  h.frame([&] {
    h.ctx.push_id(1);
    ui::button(h.ctx, "OK");
    h.ctx.pop_id();
    h.ctx.push_id(2);
    ui::button(h.ctx, "OK");
    h.ctx.pop_id();
  });
  EXPECT_EQ(h.ctx.duplicate_id_count(), 0) << "push_id scopes make the same label distinct";
}

TEST(UiCore, HashSuffixGivesDistinctIdsButShowsTheSameText) {
  EXPECT_NE(ui::hash_label("a##1", ui::kIdRootSeed), ui::hash_label("a##2", ui::kIdRootSeed));
  EXPECT_EQ(ui::label_display_text("a##1"), "a");
  EXPECT_EQ(ui::label_display_text("a##2"), "a");
  EXPECT_EQ(ui::label_display_text("plain"), "plain");
  EXPECT_EQ(ui::hash_label("Speed###win", ui::kIdRootSeed), ui::hash_label("Other###win", ui::kIdRootSeed))
      << "### hashes only the id";
  EXPECT_EQ(ui::label_display_text("Speed###win"), "Speed");

  Harness h;
  ui::Rect r1, r2, r_plain;
  ui::Id id1 = 0, id2 = 0;
  bool clicked1 = false, clicked2 = false;
  auto run = [&] {
    h.frame([&] {
      clicked1 |= ui::button(h.ctx, "a##1");
      h.record();
      r1 = h.last_rect;
      id1 = h.last_id;
      clicked2 |= ui::button(h.ctx, "a##2");
      h.record();
      r2 = h.last_rect;
      id2 = h.last_id;
      ui::button(h.ctx, "a");
      h.record();
      r_plain = h.last_rect;
    });
  };
  run();
  EXPECT_EQ(h.ctx.duplicate_id_count(), 0);
  EXPECT_NE(id1, id2);
  EXPECT_FLOAT_EQ(r1.width(), r_plain.width()) << "only \"a\" is shown";
  EXPECT_FLOAT_EQ(r2.width(), r_plain.width());
  h.move_to(r2);
  run();
  h.mouse(true, run);
  h.mouse(false, run);
  EXPECT_FALSE(clicked1);
  EXPECT_TRUE(clicked2);
}

TEST(UiCore, CheckboxTogglesOnClick) {
  Harness h;
  bool value = false;
  auto run = h.item_frame([&] { ui::checkbox(h.ctx, "wireframe", &value); });
  run();
  h.move_to(h.last_rect);
  run();
  h.mouse(true, run);
  EXPECT_FALSE(value);
  h.mouse(false, run);
  EXPECT_TRUE(value);
}

TEST(UiCore, LayoutRowsSameLineAndIndent) {
  Harness h;
  ui::Rect a, b, c, d;
  h.frame([&] {
    ui::button(h.ctx, "A");
    a = h.ctx.current_window()->last_item;
    ui::same_line(h.ctx);
    ui::button(h.ctx, "B");
    b = h.ctx.current_window()->last_item;
    ui::button(h.ctx, "C");
    c = h.ctx.current_window()->last_item;
    ui::indent(h.ctx);
    ui::text(h.ctx, "D");
    d = h.ctx.current_window()->last_item;
    ui::unindent(h.ctx);
  });
  const ui::Style& m = h.ctx.metrics();
  EXPECT_FLOAT_EQ(b.y0, a.y0);
  EXPECT_FLOAT_EQ(b.x0, a.x1 + m.item_spacing_x);
  EXPECT_FLOAT_EQ(c.x0, a.x0);
  EXPECT_FLOAT_EQ(c.y0, a.y1 + m.item_spacing_y);
  EXPECT_FLOAT_EQ(d.x0, c.x0 + m.indent_spacing);
  EXPECT_GT(d.y0, c.y0);
}

TEST(UiCore, WindowDraggedByTitleBarKeepsItsPosition) {
  Harness h;
  h.frame([] {});
  const ui::WindowState* w = h.ctx.find_window(ui::hash_label("Test", ui::kIdRootSeed));
  ASSERT_NE(w, nullptr);
  const ui::Rect title = w->title_rect;
  h.move(title.x0 + 40.0f, title.y0 + 4.0f);
  h.frame([] {});
  h.mouse(true);
  h.frame([] {});
  h.move(title.x0 + 140.0f, title.y0 + 54.0f);
  h.frame([] {});
  h.mouse(false);
  h.frame([] {});
  EXPECT_FLOAT_EQ(w->pos.x, 100.0f);
  EXPECT_FLOAT_EQ(w->pos.y, 50.0f);
}

// ---------------------------------------------------------------------------------------------
// Draw lists

// Checks the command invariants of draw_list.h: commands tile the index array, indices are in
// range, triangles are whole.
void expect_well_formed(const ui::DrawList& dl) {
  std::uint32_t offset = 0;
  for (const ui::DrawCommand& cmd : dl.commands) {
    EXPECT_EQ(cmd.element_offset, offset);
    EXPECT_EQ(cmd.element_count % 3, 0u);
    offset += cmd.element_count;
  }
  EXPECT_EQ(offset, dl.indices.size());
  for (std::uint32_t i : dl.indices) ASSERT_LT(i, dl.vertices.size());
}

TEST(UiDrawList, ClippedWindowCommandsMatchTheWindow) {
  ui::Context ctx;
  ctx.input.display_size = {800.0f, 600.0f};
  ctx.begin_frame();
  ui::begin_window(ctx, "Clipped", {50.0f, 40.0f}, {200.0f, 120.0f});
  for (int i = 0; i < 20; ++i) {  // far more rows than fit: they overflow the bottom
    ctx.push_id(i);
    ui::button(ctx, "A rather long button label that overflows");
    ctx.pop_id();
  }
  const ui::Rect content = ctx.current_window()->content_rect;
  ui::end_window(ctx);
  ctx.end_frame();

  const ui::Rect window{50.0f, 40.0f, 250.0f, 160.0f};
  ASSERT_EQ(ctx.draw_data().lists.size(), 1u);
  const ui::DrawList& dl = *ctx.draw_data().lists[0];
  expect_well_formed(dl);
  ASSERT_GE(dl.commands.size(), 2u);
  EXPECT_EQ(dl.commands.front().clip, window) << "the frame is clipped to the window";
  EXPECT_EQ(dl.commands.back().clip, content) << "the items are clipped to the content";
  EXPECT_EQ(content, (ui::Rect{58.0f, 40.0f + std::round(ctx.frame_height()) + 8.0f, 242.0f, 152.0f}));
  for (const ui::DrawCommand& cmd : dl.commands) {
    EXPECT_GE(cmd.clip.x0, window.x0);
    EXPECT_GE(cmd.clip.y0, window.y0);
    EXPECT_LE(cmd.clip.x1, window.x1);
    EXPECT_LE(cmd.clip.y1, window.y1);
    EXPECT_GT(cmd.element_count, 0u);
  }
  // Rows wholly below the content rectangle are laid out but not drawn: no vertex lies further
  // below it than the one row that straddles its bottom edge.
  float lowest = 0.0f;
  for (const ui::DrawVertex& v : dl.vertices) lowest = std::max(lowest, v.y);
  EXPECT_LE(lowest, content.y1 + ctx.frame_height() + 1.0f);
}

TEST(UiDrawList, WindowPartlyOffTheDisplayIsClippedToTheDisplay) {
  ui::Context ctx;
  ctx.input.display_size = {300.0f, 200.0f};
  ctx.begin_frame();
  ui::begin_window(ctx, "Off", {250.0f, 150.0f}, {200.0f, 120.0f});
  ui::text(ctx, "hi");
  ui::end_window(ctx);
  ctx.end_frame();
  const ui::DrawList& dl = *ctx.draw_data().lists[0];
  for (const ui::DrawCommand& cmd : dl.commands) {
    EXPECT_LE(cmd.clip.x1, 300.0f);
    EXPECT_LE(cmd.clip.y1, 200.0f);
  }
}

TEST(UiDrawList, TextureChangeStartsANewCommand) {
  ui::DrawList dl;
  const ui::TextureId font = 1, image = 7;
  dl.reset(font, {0.5f, 0.5f}, {0, 0, 100, 100});
  dl.add_rect_filled({10, 10, 20, 20}, ui::rgba(255, 0, 0));
  dl.add_circle_filled({50, 50}, 8, ui::rgba(0, 255, 0));
  ASSERT_EQ(dl.commands.size(), 1u) << "same clip and texture: one command";
  dl.add_image(image, {30, 30, 60, 60});
  dl.add_image(image, {60, 30, 90, 60});  // consecutive, same texture: same command
  dl.add_rect_filled({0, 0, 5, 5}, ui::rgba(255, 255, 255));
  dl.finish();
  ASSERT_EQ(dl.commands.size(), 3u);
  EXPECT_EQ(dl.commands[0].texture, font);
  EXPECT_EQ(dl.commands[1].texture, image);
  EXPECT_EQ(dl.commands[1].element_count, 12u);
  EXPECT_EQ(dl.commands[2].texture, font);
  expect_well_formed(dl);
}

TEST(UiDrawList, ClipChangeStartsANewCommandAndEmptyChangesMerge) {
  ui::DrawList dl;
  dl.reset(1, {0.5f, 0.5f}, {0, 0, 100, 100});
  dl.add_rect_filled({10, 10, 20, 20}, ui::rgba(255, 0, 0));
  dl.push_clip_rect({0, 0, 50, 50});
  dl.pop_clip_rect();  // nothing drawn under it: no command left behind
  EXPECT_EQ(dl.commands.size(), 1u);
  dl.push_clip_rect({0, 0, 50, 200});
  EXPECT_EQ(dl.clip_rect(), (ui::Rect{0, 0, 50, 100})) << "intersected with the current clip";
  dl.add_rect_filled({10, 10, 20, 20}, ui::rgba(255, 0, 0));
  dl.pop_clip_rect();
  dl.add_rect_filled({10, 10, 20, 20}, ui::rgba(255, 0, 0));
  dl.finish();
  ASSERT_EQ(dl.commands.size(), 3u);
  EXPECT_EQ(dl.commands[1].clip, (ui::Rect{0, 0, 50, 100}));
  EXPECT_EQ(dl.commands[2].clip, (ui::Rect{0, 0, 100, 100}));
  expect_well_formed(dl);
}

void viewport_callback(const ui::DrawList&, const ui::DrawCommand&) {}

TEST(UiDrawList, CallbackIsItsOwnCommandBetweenTriangles) {
  ui::DrawList dl;
  int user = 42;
  dl.reset(1, {0.5f, 0.5f}, {0, 0, 100, 100});
  dl.add_rect_filled({10, 10, 20, 20}, ui::rgba(255, 0, 0));
  dl.add_callback(viewport_callback, &user);
  dl.add_rect_filled({30, 30, 40, 40}, ui::rgba(255, 0, 0));
  dl.finish();
  ASSERT_EQ(dl.commands.size(), 3u);
  EXPECT_EQ(dl.commands[1].callback, &viewport_callback);
  EXPECT_EQ(dl.commands[1].user_data, &user);
  EXPECT_EQ(dl.commands[1].element_count, 0u);
  EXPECT_EQ(dl.commands[2].element_count, 6u);
  expect_well_formed(dl);
}

TEST(UiDrawList, RectangleVertexAndIndexCounts) {
  ui::DrawList dl;
  const ui::Vec2 white{0.25f, 0.75f};
  dl.reset(1, white, {0, 0, 400, 400});

  dl.add_rect_filled({10, 10, 110, 60}, ui::rgba(10, 20, 30, 40));
  ASSERT_EQ(dl.vertices.size(), 4u);
  ASSERT_EQ(dl.indices.size(), 6u);
  EXPECT_EQ(dl.vertices[0].color, ui::rgba(10, 20, 30, 40));
  EXPECT_EQ(dl.vertices[0].u, white.x) << "untextured primitives sample the white texel";
  EXPECT_EQ(dl.vertices[2].x, 110.0f);
  EXPECT_EQ(dl.vertices[2].y, 60.0f);

  // Rounded: four arcs of (quarter + 1) points, each point an inner (full colour) and an outer
  // (alpha 0) vertex; a fan of N - 2 triangles plus a fringe quad per edge.
  const float radius = 8.0f;
  const int quarter = std::max(1, ui::circle_segment_count(radius) / 4);
  const std::size_t n = 4 * static_cast<std::size_t>(quarter + 1);
  dl.reset(1, white, {0, 0, 400, 400});
  dl.add_rect_filled({10, 10, 110, 60}, ui::rgba(255, 255, 255), radius);
  EXPECT_EQ(dl.vertices.size(), 2 * n);
  EXPECT_EQ(dl.indices.size(), 3 * (n - 2) + 6 * n);
  std::size_t transparent = 0;
  for (const ui::DrawVertex& v : dl.vertices) transparent += ui::color_alpha(v.color) == 0;
  EXPECT_EQ(transparent, n) << "half the vertices are the 1-px alpha fringe";

  // Outline without rounding: a closed antialiased polyline of 4 points.
  dl.reset(1, white, {0, 0, 400, 400});
  dl.add_rect({10, 10, 110, 60}, ui::rgba(255, 255, 255));
  EXPECT_EQ(dl.vertices.size(), 16u);
  EXPECT_EQ(dl.indices.size(), 4u * 18u);

  // A line: one quad with a 1-px fringe on each side (4 vertices across, at both ends).
  dl.reset(1, white, {0, 0, 400, 400});
  dl.add_line({0, 0}, {100, 0}, ui::rgba(255, 255, 255), 3.0f);
  ASSERT_EQ(dl.vertices.size(), 8u);
  EXPECT_EQ(dl.indices.size(), 18u);
  EXPECT_FLOAT_EQ(std::fabs(dl.vertices[0].y), 2.0f);  // core half-width 1 + fringe 1
  EXPECT_EQ(ui::color_alpha(dl.vertices[0].color), 0u);
  EXPECT_FLOAT_EQ(std::fabs(dl.vertices[1].y), 1.0f);
  EXPECT_EQ(ui::color_alpha(dl.vertices[1].color), 255u);
  expect_well_formed(dl);

  dl.reset(1, white, {0, 0, 400, 400});
  dl.add_triangle_filled({0, 0}, {10, 0}, {0, 10}, ui::rgba(255, 255, 255));
  EXPECT_EQ(dl.vertices.size(), 6u);
  EXPECT_EQ(dl.indices.size(), 3u + 18u);
}

// ---------------------------------------------------------------------------------------------
// Font

TEST(UiFont, SystemFontMeasuresHello) {
  if (ui::find_system_font().empty()) GTEST_SKIP() << "no DejaVu Sans (apt-get install fonts-dejavu-core)";
  ui::Font font;
  EXPECT_TRUE(font.build({}, 1.0f));
  EXPECT_FALSE(font.is_bitmap());
  const float hello = font.text_width("Hello");
  EXPECT_GT(hello, 0.0f);
  EXPECT_GT(hello, font.text_width("Hell"));
  EXPECT_GT(font.line_height(), 10.0f);
  EXPECT_TRUE(font.has_glyph(0xE9)) << "Latin-1 is baked";
  EXPECT_GT(font.text_width("caf\xC3\xA9"), font.text_width("caf"));
  // The white texel is opaque.
  const int wx = static_cast<int>(font.white_uv().x * font.atlas_width());
  const int wy = static_cast<int>(font.white_uv().y * font.atlas_height());
  EXPECT_EQ(font.atlas_alpha()[static_cast<std::size_t>(wy * font.atlas_width() + wx)], 255);
  // Twice the content scale: about twice the width.
  ui::Font big;
  big.build({}, 2.0f);
  EXPECT_NEAR(big.text_width("Hello") / hello, 2.0f, 0.15f);
}

TEST(UiFont, KerningPullsKernedPairsTogetherInMeasureAndDrawing) {
  if (ui::find_system_font().empty()) GTEST_SKIP() << "no DejaVu Sans (apt-get install fonts-dejavu-core)";
  ui::Font font;
  ASSERT_TRUE(font.build({}, 1.0f));
  // DejaVu Sans kerns "AV" and "To"; "HH" not at all.
  EXPECT_LT(font.kerning('A', 'V'), -0.3f);
  EXPECT_LT(font.kerning('T', 'o'), -0.3f);
  EXPECT_EQ(font.kerning('H', 'H'), 0.0f);
  EXPECT_NEAR(font.text_width("AV"), font.text_width("A") + font.text_width("V") + font.kerning('A', 'V'), 1e-4f);
  // The drawn pen follows the measure: V's quad starts where measuring says.
  ui::DrawList dl;
  dl.reset(1, font.white_uv(), {0, 0, 400, 100});
  dl.add_text(font, {10, 10}, ui::rgba(255, 255, 255), "AV");
  ui::DrawList plain;
  plain.reset(1, font.white_uv(), {0, 0, 400, 100});
  plain.add_text(font, {10, 10}, ui::rgba(255, 255, 255), "A");
  plain.add_text(font, {10 + font.text_width("A"), 10}, ui::rgba(255, 255, 255), "V");
  ASSERT_EQ(dl.vertices.size(), plain.vertices.size());
  const float shift = dl.vertices.back().x - plain.vertices.back().x;
  EXPECT_NEAR(shift, std::round(font.kerning('A', 'V')), 1.0f);
  EXPECT_LT(shift, 0.0f);
  // The bitmap font is monospaced: no kerning.
  ui::Font bitmap;
  bitmap.build({"/nonexistent/font.ttf", 15.0f}, 1.0f);
  ASSERT_TRUE(bitmap.is_bitmap());
  EXPECT_EQ(bitmap.kerning('A', 'V'), 0.0f);
}

TEST(UiFont, BitmapFallbackWhenTheFileDoesNotExist) {
  ui::Font font;
  ui::FontConfig config;
  config.path = "/nonexistent/silclip/NoSuchFont.ttf";
  config.pixel_size = 10.0f;
  EXPECT_FALSE(font.build(config, 1.0f));
  EXPECT_TRUE(font.is_bitmap());
  EXPECT_FLOAT_EQ(font.text_width("Hello"), 5.0f * 6.0f);
  EXPECT_GT(font.text_width("Hello"), 0.0f);
  EXPECT_EQ(font.text_size("a\nbb").y, 2.0f * font.line_height());
  // A glyph's pixels are in the atlas: 'H' has its left column set on row 1.
  const ui::Glyph& g = font.glyph('H');
  const int gx = static_cast<int>(std::lround(g.u0 * font.atlas_width()));
  const int gy = static_cast<int>(std::lround(g.v0 * font.atlas_height()));
  EXPECT_EQ(font.atlas_alpha()[static_cast<std::size_t>((gy + 1) * font.atlas_width() + gx)], 255);
  // Characters outside ASCII fall back to a replacement glyph, which still has a width.
  EXPECT_GT(font.text_width("\xC3\xA9"), 0.0f);
  // Scaled by a whole factor.
  config.pixel_size = 20.0f;
  font.build(config, 1.0f);
  EXPECT_FLOAT_EQ(font.text_width("Hello"), 5.0f * 12.0f);
}

TEST(UiFont, ContextWithBitmapFontStillRunsWidgets) {
  ui::FontConfig config;
  config.path = "/nonexistent/font.ttf";
  ui::Context ctx(config);
  ctx.begin_frame();
  ui::begin_window(ctx, "W", {0, 0}, {200, 100});
  ui::text(ctx, "Hello");
  ui::end_window(ctx);
  ctx.end_frame();
  EXPECT_TRUE(ctx.font().is_bitmap());
  EXPECT_GT(ctx.draw_data().total_vertices, 0u);
}

// ---------------------------------------------------------------------------------------------
// UTF-8

std::vector<std::uint32_t> decode_all(const std::string& s) {
  std::vector<std::uint32_t> out;
  for (const char *p = s.data(), *end = p + s.size(); p < end;) out.push_back(ui::utf8_decode(p, end));
  return out;
}

TEST(UiUtf8, DecodesMultibyteSequences) {
  using V = std::vector<std::uint32_t>;
  EXPECT_EQ(decode_all("A\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80z"), (V{0x41, 0xE9, 0x20AC, 0x1F600, 0x7A}));
  EXPECT_EQ(decode_all("\xF4\x8F\xBF\xBF"), (V{0x10FFFF}));
  std::string round_trip;
  for (std::uint32_t cp : {0x41u, 0xE9u, 0x20ACu, 0x1F600u}) ui::utf8_append(round_trip, cp);
  EXPECT_EQ(round_trip, "A\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80");
  EXPECT_EQ(ui::utf8_previous("a\xE2\x82\xAC", 4), 1u);
}

TEST(UiUtf8, InvalidBytesBecomeReplacementCharacters) {
  using V = std::vector<std::uint32_t>;
  const std::uint32_t R = ui::kReplacementCharacter;
  EXPECT_EQ(decode_all("a\xFF" "b"), (V{'a', R, 'b'}));         // never a UTF-8 byte
  EXPECT_EQ(decode_all("\x80" "b"), (V{R, 'b'}));               // lone continuation
  EXPECT_EQ(decode_all("a\xC3"), (V{'a', R}));                  // truncated at the end
  EXPECT_EQ(decode_all("\xE2\x82" "A"), (V{R, 'A'}));           // truncated before ASCII
  EXPECT_EQ(decode_all("\xC0\xAF"), (V{R, R}));                 // overlong '/'
  EXPECT_EQ(decode_all("\xE0\x80\xAF"), (V{R, R, R}));          // overlong, 3 bytes
  EXPECT_EQ(decode_all("\xED\xA0\x80"), (V{R, R, R}));          // UTF-16 surrogate
  EXPECT_EQ(decode_all("\xF4\x90\x80\x80"), (V{R, R, R, R}));   // above U+10FFFF
  std::string s;
  ui::utf8_append(s, 0xD800);
  EXPECT_EQ(s, "\xEF\xBF\xBD");
}

}  // namespace

