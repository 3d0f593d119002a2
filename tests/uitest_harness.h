// The headless harness of the UI tests (uitest_*.cpp): one window on an 800 × 600 display, input
// scripted frame by frame into a ui::Context; each frame() runs `body` inside the window and
// advances the clock by `step` seconds.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "ui/context.h"
#include "ui/dock.h"
#include "ui/draw_list.h"
#include "ui/id.h"
#include "ui/layout.h"
#include "ui/widgets.h"

namespace uitest {

struct Harness {
  ui::Context ctx;
  std::string title;
  ui::Vec2 size;
  double step = 1.0 / 60.0;
  ui::Rect last_rect;  // last_item rectangle recorded by record()
  ui::Id last_id = 0;

  explicit Harness(std::string window_title = "Test", ui::Vec2 window_size = {400.0f, 300.0f})
      : title(std::move(window_title)), size(window_size) {
    ctx.input.display_size = {800.0f, 600.0f};
  }

  void frame(const std::function<void()>& body) {
    ctx.begin_frame();
    ui::begin_window(ctx, title.c_str(), {0.0f, 0.0f}, size);
    body();
    ui::end_window(ctx);
    ctx.end_frame();
    ctx.input.time += step;
  }
  void record() {
    last_rect = ctx.current_window()->last_item;
    last_id = ctx.last_item_id();
  }
  ui::Rect last() const { return ctx.current_window()->last_item; }
  ui::WindowState& window() { return *ctx.find_window(ui::hash_label(title, ui::kIdRootSeed)); }
  const ui::DrawList& draw_list() const { return *ctx.draw_data().lists.at(0); }

  void move(float x, float y) { ctx.input.mouse_pos = {x, y}; }
  void move(ui::Vec2 p) { ctx.input.mouse_pos = p; }
  void move_to(const ui::Rect& r) { move((r.x0 + r.x1) * 0.5f, (r.y0 + r.y1) * 0.5f); }
  void mouse(bool down) { ctx.input.mouse_down[ui::kMouseLeft] = down; }
  // The left button down or up, then a frame of `run`.
  void mouse(bool down, const std::function<void()>& run) {
    mouse(down);
    run();
  }
  void button(int b, bool down) { ctx.input.mouse_down[b] = down; }
  void key(ui::Key k, bool down) { ctx.input.set_key(k, down); }
  // The `run` of most tests: one frame that draws `item` and records it (last_rect, last_id).
  std::function<void()> item_frame(std::function<void()> item) {
    return [this, item = std::move(item)] {
      frame([&] {
        item();
        record();
      });
    };
  }
  // Key k down for one frame of `run`, then up (seen by the next frame).
  void tap_key(ui::Key k, const std::function<void()>& run) {
    key(k, true);
    run();
    key(k, false);
  }
  // Hover, press, release at the mouse position: three frames of `run`.
  void click(const std::function<void()>& run) {
    run();
    mouse(true);
    run();
    mouse(false);
    run();
  }
  // The same just inside the left end of the recorded item: a text field opens for typing, all
  // of its text selected.
  void click_into_field(const std::function<void()>& run) {
    move(last_rect.x0 + 4.0f, (last_rect.y0 + last_rect.y1) * 0.5f);
    click(run);
  }
  // click_into_field, then `text` typed over one frame: it replaces the selected text.
  void type_into_field(const std::function<void()>& run, const std::string& text) {
    click_into_field(run);
    ctx.input.text = text;
    run();
  }
};

// A fresh, empty folder tests/tmp/<name> for one test's files (not made yet).
inline std::string fresh_dir(const std::string& name) {
  const std::string dir = std::string(SILCLIP_TEST_TMP) + "/" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

// `dock` saved to `path`, then read back from it into *loaded; a failure is a fatal one.
inline void save_and_load(ui::DockSpace& dock, const std::string& path, ui::DockSpace* loaded) {
  std::string error;
  ASSERT_TRUE(dock.save_to(path, &error)) << error;
  ASSERT_TRUE(loaded->load_from(path, &error)) << error;
}

// The dock tests' harness: a DockSpace over the whole 800 × 600 display holding the panels
// `names`, each a line of text, laid out by `default_layout` (also its default_layout) and drawn
// once. Every input step below draws one frame; `shown` lists the panels whose widgets the last
// frame built.
struct DockHarness {
  ui::Context ctx;
  ui::DockSpace dock;
  ui::Rect area{0, 0, 800, 600};
  std::vector<std::string> shown;
  std::vector<std::string> names;  // the panels the program has

  DockHarness(std::vector<std::string> panel_names, void (*default_layout)(ui::DockSpace&))
      : names(std::move(panel_names)) {
    ctx.input.display_size = {800.0f, 600.0f};
    dock.default_layout = default_layout;
    default_layout(dock);
    frame();
  }
  void frame() {
    shown.clear();
    ctx.begin_frame();
    dock.begin(ctx, area);
    for (const std::string& name : names) {
      if (dock.begin_panel(ctx, name)) {
        shown.push_back(name);
        ui::text(ctx, "panel " + name);
      }
      dock.end_panel(ctx);
    }
    dock.end(ctx);
    ctx.end_frame();
    ctx.input.time += 1.0 / 60.0;
  }
  void move(ui::Vec2 p) {
    ctx.input.mouse_pos = p;
    frame();
  }
  void press() {
    ctx.input.mouse_down[0] = true;
    frame();
  }
  void release() {
    ctx.input.mouse_down[0] = false;
    frame();
  }
  // Move to p, press and release there.
  void click(ui::Vec2 p) {
    move(p);
    press();
    release();
  }
  // Press at `from`, move in a few steps to `to`, release there.
  void drag(ui::Vec2 from, ui::Vec2 to, const std::function<void()>& before_release = {}) {
    move(from);
    press();
    for (int i = 1; i <= 4; ++i) move(from + (to - from) * (static_cast<float>(i) / 4.0f));
    frame();
    if (before_release) before_release();
    release();
  }
};

}  // namespace uitest
