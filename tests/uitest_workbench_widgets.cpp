// The toolkit's parts the application's window-wide controls are built on: a slider's arrow-key
// step (taken before the window's own arrow keys), the stepped slider (typed values, the wheel),
// wrapped text, the recent-files list kept beside the layout file and the Open dialog's file
// browser. Headless, input scripted frame by frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ui/file_browser.h"
#include "ui/recent_files.h"
#include "uitest_harness.h"

namespace {

namespace fs = std::filesystem;

TEST(WorkbenchWidgets, AnArrowKeyOverASliderStepsItOnceAndIsTaken) {
  uitest::Harness h;
  int v = 5;
  bool taken_after = false;
  auto run = [&] {
    h.frame([&] {
      ui::slider_int(h.ctx, "n", &v, 0, 10);
      h.record();
      taken_after = !h.ctx.take_key(ui::Key::Right) && h.ctx.key_pressed(ui::Key::Right);
    });
  };
  run();
  h.move_to(h.last_rect);
  run();
  h.tap_key(ui::Key::Right, run);
  EXPECT_EQ(v, 6);
  EXPECT_TRUE(taken_after);  // the window-wide shortcut finds it taken
  h.tap_key(ui::Key::Left, run);
  run();  // the release seen
  h.tap_key(ui::Key::Left, run);
  EXPECT_EQ(v, 4);
  // Not over it: the key is left for the window.
  h.move(700.0f, 500.0f);
  run();
  h.tap_key(ui::Key::Right, run);
  EXPECT_EQ(v, 4);
  EXPECT_FALSE(taken_after);
}

TEST(WorkbenchWidgets, ASteppedSliderReportsSteppingTypingAndTheWheel) {
  uitest::Harness h;
  ui::SliderSteps r;
  auto run = [&] {
    h.frame([&] {
      r = ui::slider_steps(h.ctx, "hull", 0.25, "outer, 600 faces", "600");
      h.record();
    });
  };
  run();
  h.move_to(h.last_rect);
  run();
  h.tap_key(ui::Key::Right, run);
  EXPECT_EQ(r.step, 1);
  h.ctx.input.wheel = {0.0f, -1.0f};
  run();
  EXPECT_EQ(r.step, -1);
  run();
  EXPECT_EQ(r.step, 0);
  // Ctrl-click: a field starting with the caller's text; Enter gives the number as typed.
  h.ctx.input.ctrl = true;
  h.click_into_field(run);
  h.ctx.input.ctrl = false;
  EXPECT_EQ(h.ctx.text_edit.buffer, "600");
  h.ctx.input.text = "1234";
  run();
  h.tap_key(ui::Key::Enter, run);
  EXPECT_TRUE(r.typed);
  EXPECT_EQ(r.typed_value, 1234.0);
  // A press on the track: dragged to where it landed.
  h.move(h.last_rect.x0 + 2.0f, (h.last_rect.y0 + h.last_rect.y1) * 0.5f);
  run();
  h.mouse(true);
  run();
  EXPECT_TRUE(r.dragged);
  EXPECT_LT(r.position, 0.05);
  h.mouse(false);
  run();
}

TEST(WorkbenchWidgets, WrappedTextBreaksAtSpacesWithinTheContentWidth) {
  uitest::Harness h("Narrow", {160.0f, 300.0f});
  const std::string msg =
      "the outer sequence stopped at 240 faces, above the 200 it was built towards: every edge left could not collapse";
  ui::Rect bb;
  int lines = 0;
  h.frame([&] {
    ui::text_wrapped(h.ctx, msg);
    bb = h.last();
    lines = ui::wrapped_line_count(h.ctx, msg, ui::content_width(h.ctx));
  });
  const ui::Rect content = h.window().content_rect;
  EXPECT_GT(lines, 3);
  EXPECT_LE(bb.x1, content.x1 + 0.5f);  // nothing cut at the panel's edge
  EXPECT_NEAR(bb.height(), lines * h.ctx.font().line_height(), 0.5f);
  // Wide enough: one line.
  EXPECT_EQ(ui::wrapped_line_count(h.ctx, "short", 1000.0f), 1);
  EXPECT_EQ(ui::wrapped_line_count(h.ctx, "two\nlines", 1000.0f), 2);
}

TEST(WorkbenchWidgets, RecentFilesAreBoundedNewestFirstAndKeptInAFile) {
  const std::string dir = uitest::fresh_dir("recent-files");
  fs::create_directories(dir);
  const std::string file = dir + "/recent-files.txt";
  ui::RecentFiles r(3);
  for (const char* p : {"a.obj", "b.obj", "c.obj", "d.obj"}) r.add(p);
  r.add("b.obj");
  r.add("bad\npath");
  ASSERT_EQ(r.paths().size(), 3u);
  EXPECT_EQ(r.paths()[0], "b.obj");
  EXPECT_EQ(r.paths()[1], "d.obj");
  EXPECT_EQ(r.paths()[2], "c.obj");
  std::string error;
  ASSERT_TRUE(r.save(file, &error)) << error;
  ui::RecentFiles back(3);
  ASSERT_TRUE(back.load(file, &error)) << error;
  EXPECT_EQ(back.paths(), r.paths());
  // No file yet: an empty list. Not ours: refused, said.
  ui::RecentFiles none(3);
  EXPECT_TRUE(none.load(dir + "/missing.txt", &error));
  EXPECT_TRUE(none.paths().empty());
  { std::ofstream(dir + "/other.txt") << "hello\n"; }
  EXPECT_FALSE(none.load(dir + "/other.txt", &error));
  EXPECT_NE(error.find("no header"), std::string::npos) << error;
}

TEST(WorkbenchWidgets, TheFileBrowserListsFoldersThenMeshFilesBoundedAndAClickChooses) {
  const std::string dir = uitest::fresh_dir("file-browser");
  fs::create_directories(dir + "/sub");
  for (int i = 0; i < 30; ++i) std::ofstream(dir + "/m" + std::to_string(10 + i) + ".OBJ") << "v 0 0 0\n";
  std::ofstream(dir + "/notes.txt") << "x\n";
  std::ofstream(dir + "/.hidden.obj") << "x\n";
  ui::FileBrowser b;
  b.extensions = {".obj", ".ply"};
  b.max_shown = 20;
  b.list(dir);
  ASSERT_TRUE(b.error.empty()) << b.error;
  ASSERT_EQ(b.entries.size(), 20u);
  EXPECT_TRUE(b.entries[0].folder);
  EXPECT_EQ(b.entries[0].name, "sub");
  EXPECT_EQ(b.entries[1].name, "m10.OBJ");
  EXPECT_EQ(b.not_shown, 11u);  // 31 matching, 20 shown
  for (const auto& e : b.entries) EXPECT_NE(e.name, "notes.txt");

  // In a window: a click on a file chooses it (the path field shows it); on a folder enters it.
  uitest::Harness h("Open", {500.0f, 500.0f});
  h.ctx.item_log_enabled = true;
  std::string path = dir + "/";
  bool chosen = false;
  auto run = [&] { h.frame([&] { chosen = ui::file_browser(h.ctx, "files", &b, &path, 400.0f) || chosen; }); };
  run();
  auto rect_of = [&](const std::string& label) {
    for (const auto& it : h.ctx.item_log())
      if (it.label == label) return it.rect;
    ADD_FAILURE() << "no item " << label;
    return ui::Rect{};
  };
  h.move_to(rect_of("m11.OBJ"));
  h.click(run);
  EXPECT_TRUE(chosen);
  EXPECT_EQ(fs::path(path).filename().string(), "m11.OBJ");
  chosen = false;
  h.move_to(rect_of("sub/"));
  h.click(run);
  EXPECT_FALSE(chosen);
  EXPECT_EQ(fs::path(b.folder).filename().string(), "sub");
  // A path that is not there (a name half typed) lists the nearest folder above it.
  b.list(dir + "/no-such-folder/deeper/");
  EXPECT_EQ(fs::path(b.folder).filename().string(), "file-browser");
  EXPECT_TRUE(b.error.empty()) << b.error;
}

}  // namespace
