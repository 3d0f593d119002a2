// Tests of ui/dock: the dock tree's edits, the mouse (tab dragged onto a drop target, tab
// dragged out, floating panel dropped back, splitters, close and reopen) with input scripted
// frame by frame, and the layout file (round trip, rejection of bad files, autosave).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <functional>
#include <string>
#include <vector>

#include "ui/context.h"
#include "ui/dock.h"
#include "ui/layout.h"
#include "ui/widgets.h"
#include "uitest_harness.h"

namespace {

ui::Vec2 center(const ui::Rect& r) { return {(r.x0 + r.x1) * 0.5f, (r.y0 + r.y1) * 0.5f}; }
// Where a person grabs a tab: on its label, left of its close button.
ui::Vec2 grab(const ui::Rect& tab) { return {tab.x0 + 5.0f, (tab.y0 + tab.y1) * 0.5f}; }

void default_abc(ui::DockSpace& d) {
  d.clear();
  d.dock("A", 0);
  const int right = d.split(0, ui::DropSide::Right, 0.7f);
  d.dock("B", right);
  d.dock("C", d.leaf_of("B"));
}

struct DockHarness : uitest::DockHarness {
  DockHarness() : uitest::DockHarness({"A", "B", "C"}, default_abc) {}
};

TEST(UiDock, DefaultLayoutHasTheExpectedTree) {
  DockHarness h;
  EXPECT_EQ(h.dock.describe(), "X0.30([A*]|[B,C*])");
  EXPECT_EQ(h.shown, (std::vector<std::string>{"A", "C"})) << "only selected tabs build their widgets";
  // The leaves tile the area with one splitter gap between them.
  const auto& n = h.dock.nodes();
  ASSERT_EQ(n.size(), 3u);
  EXPECT_EQ(n[1].rect.x0, 0.0f);
  EXPECT_EQ(n[2].rect.x1, 800.0f);
  EXPECT_GT(n[2].rect.x0, n[1].rect.x1);
}

TEST(UiDock, PressOnATabSelectsIt) {
  DockHarness h;
  const ui::Rect tb = h.dock.tab_rect("B");
  ASSERT_FALSE(tb.empty());
  h.click(grab(tb));
  EXPECT_EQ(h.dock.describe(), "X0.30([A*]|[B*,C])");
  EXPECT_EQ(h.shown, (std::vector<std::string>{"A", "B"}));
}

TEST(UiDock, TabDraggedOntoAnotherNodesRightTargetSplitsThatNode) {
  DockHarness h;
  const ui::Rect tc = h.dock.tab_rect("C");
  h.move(grab(tc));
  h.press();
  h.move({300, 300});  // out of the tab bar: C floats and follows the mouse
  EXPECT_TRUE(h.dock.dragging());
  EXPECT_EQ(h.dock.leaf_of("C"), -1);
  const int a = h.dock.leaf_of("A");
  const ui::Rect target = h.dock.drop_target_rect(a, ui::DropSide::Right);
  h.move(center(target));
  h.frame();
  // The floating window follows the mouse.
  const ui::WindowState* wc = h.ctx.find_window(ui::hash_label("C", ui::kIdRootSeed));
  ASSERT_NE(wc, nullptr);
  EXPECT_EQ(wc->layer, ui::kLayerFloating);
  EXPECT_TRUE(wc->rect.contains(center(target)));
  h.release();
  EXPECT_FALSE(h.dock.dragging());
  EXPECT_EQ(h.dock.describe(), "X0.30(X0.50([A*]|[C*])|[B*])");
  h.frame();
  EXPECT_EQ(h.ctx.find_window(ui::hash_label("C", ui::kIdRootSeed))->layer, ui::kLayerDocked);
}

TEST(UiDock, TabDraggedOutAndReleasedAwayFromTargetsFloats) {
  DockHarness h;
  const ui::Rect tb = h.dock.tab_rect("C");
  h.drag(grab(tb), {420, 380});
  EXPECT_EQ(h.dock.leaf_of("C"), -1);
  EXPECT_EQ(h.dock.describe(), "X0.30([A*]|[B*])");
  h.frame();
  const ui::WindowState* w = h.ctx.find_window(ui::hash_label("C", ui::kIdRootSeed));
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->layer, ui::kLayerFloating);
  EXPECT_TRUE(w->title_rect.contains({420, 380})) << "the grabbed point stays under the mouse";
  EXPECT_EQ(h.ctx.draw_data().lists.back(), &w->draw_list) << "a floating panel is drawn over the docked ones";
}

TEST(UiDock, FloatingPanelDraggedByItsTitleOntoACentreTargetBecomesATab) {
  DockHarness h;
  h.drag(grab(h.dock.tab_rect("C")), {420, 380});
  ASSERT_EQ(h.dock.leaf_of("C"), -1);
  const ui::WindowState* w = h.ctx.find_window(ui::hash_label("C", ui::kIdRootSeed));
  const ui::Vec2 grab{w->title_rect.x0 + 30.0f, center(w->title_rect).y};
  const ui::Rect target = h.dock.drop_target_rect(h.dock.leaf_of("A"), ui::DropSide::Center);
  h.drag(grab, center(target));
  EXPECT_EQ(h.dock.describe(), "X0.30([A,C*]|[B*])");
}

TEST(UiDock, DropPreviewShowsTheAreaThePanelWouldTake) {
  DockHarness h;
  const int b = h.dock.leaf_of("B");
  const ui::Rect leaf = h.dock.nodes()[static_cast<std::size_t>(b)].rect;
  const ui::Rect bottom = h.dock.drop_preview_rect(b, ui::DropSide::Bottom);
  EXPECT_EQ(bottom.y1, leaf.y1);
  EXPECT_NEAR(bottom.height(), leaf.height() * 0.5f, 1.0f);
  EXPECT_EQ(h.dock.drop_preview_rect(b, ui::DropSide::Center), leaf);
  // Targets lie inside their leaf and do not overlap.
  for (int s = 0; s < static_cast<int>(ui::DropSide::Count); ++s) {
    const ui::Rect t = h.dock.drop_target_rect(b, static_cast<ui::DropSide>(s));
    EXPECT_GE(t.x0, leaf.x0);
    EXPECT_LE(t.x1, leaf.x1);
    for (int o = s + 1; o < static_cast<int>(ui::DropSide::Count); ++o)
      EXPECT_FALSE(t.overlaps(h.dock.drop_target_rect(b, static_cast<ui::DropSide>(o))));
  }
}

TEST(UiDock, SplitterDragResizesAndClampsAtAMinimum) {
  DockHarness h;
  const ui::Rect s = h.dock.splitter_rect(0);
  ASSERT_FALSE(s.empty());
  const float before = h.dock.nodes()[1].rect.width();
  h.drag(center(s), center(s) + ui::Vec2{100.0f, 0.0f});
  EXPECT_NEAR(h.dock.nodes()[1].rect.width(), before + 100.0f, 1.0f);
  EXPECT_TRUE(h.dock.changed());
  h.drag(center(h.dock.splitter_rect(0)), {-500.0f, 300.0f});
  EXPECT_GE(h.dock.nodes()[1].rect.width(), 2.0f * h.ctx.frame_height() - 1.0f);
}

TEST(UiDock, CloseButtonClosesAndReopeningReturnsNextToItsNeighbour) {
  DockHarness h;
  const ui::Rect close = h.dock.tab_close_rect("C");
  ASSERT_FALSE(close.empty());
  h.click(center(close));
  EXPECT_FALSE(h.dock.is_open("C"));
  EXPECT_EQ(h.dock.describe(), "X0.30([A*]|[B*])");
  h.frame();
  EXPECT_EQ(h.shown, (std::vector<std::string>{"A", "B"}));
  h.dock.set_open("C", true);
  EXPECT_EQ(h.dock.describe(), "X0.30([A*]|[B,C*])");
}

TEST(UiDock, ClosingALeafsLastPanelCollapsesItsSplit) {
  DockHarness h;
  h.dock.set_open("A", false);
  EXPECT_EQ(h.dock.describe(), "[B,C*]");
  EXPECT_EQ(h.dock.nodes().size(), 1u);
  h.frame();
  EXPECT_EQ(h.dock.nodes()[0].rect, h.area);
  h.dock.set_open("A", true);  // its old leaf is gone: into the largest leaf
  EXPECT_EQ(h.dock.describe(), "[B,C,A*]");
}

TEST(UiDock, SavedLayoutReloadsToTheSameTree) {
  DockHarness h;
  h.drag(grab(h.dock.tab_rect("C")), {420, 380});  // C floats
  h.drag(center(h.dock.splitter_rect(0)), center(h.dock.splitter_rect(0)) + ui::Vec2{60, 0});
  const std::string text = h.dock.serialize();
  ui::DockSpace other;
  std::string error;
  ASSERT_TRUE(other.deserialize(text, &error)) << error;
  EXPECT_EQ(other.describe(), h.dock.describe());
  EXPECT_EQ(other.serialize(), text);
  ASSERT_NE(other.find_panel("C"), nullptr);
  EXPECT_EQ(other.find_panel("C")->floating, h.dock.find_panel("C")->floating);

  const std::string dir = uitest::fresh_dir("dock");
  ui::DockSpace third;
  ASSERT_NO_FATAL_FAILURE(uitest::save_and_load(h.dock, dir + "/nested/ui-layout.txt", &third));
  EXPECT_EQ(third.serialize(), text);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/nested")) files += e.is_regular_file();
  EXPECT_EQ(files, 1) << "no temporary file left behind";
}

TEST(UiDock, BadLayoutFilesAreRejectedWithTheLineAndChangeNothing) {
  DockHarness h;
  const std::string before = h.dock.serialize();
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "empty"},
      {"hello\n", "not a silclip"},
      {"silclip-ui-layout\t2\n", "version 2"},
      {"silclip-ui-layout\t1\nnode\t0\t-1\tsplit\tX\t1.5\t1\t2\nnode\t1\t0\tleaf\t0\nnode\t2\t0\tleaf\t0\n", "line 2"},
      {"silclip-ui-layout\t1\nnode\t0\t-1\tsplit\tX\t0.5\t1\t1\nnode\t1\t0\tleaf\t0\ntab\t1\tA\n", "reached twice"},
      {"silclip-ui-layout\t1\nnode\t0\t-1\tsplit\tX\t0.5\t1\t2\nnode\t1\t0\tleaf\t0\n", "missing"},
      {"silclip-ui-layout\t1\nnode\t0\t-1\tleaf\t0\ntab\t0\tA\ntab\t0\tA\n", "line 4: panel \"A\" docked twice"},
      {"silclip-ui-layout\t1\nnode\t0\t-1\tleaf\t0\nwindow\tA\n", "line 3: unknown record"},
      {"silclip-ui-layout\t1\nnode\t0\t-1\tsplit\tX\t0.5\t1\t2\nnode\t1\t0\tleaf\t0\nnode\t2\t0\tleaf\t0\ntab\t1\tA\n",
       "has no tabs"},
      {"silclip-ui-layout\t1\nnode\t0\t-1\tleaf\t0\npanel\t1\tnan\t0\t10\t10\t0\tA\t\n", "bad panel"},
  };
  for (const auto& [text, why] : bad) {
    std::string error;
    EXPECT_FALSE(h.dock.deserialize(text, &error)) << why;
    EXPECT_NE(error.find(why), std::string::npos) << "error \"" << error << "\" should say " << why;
    EXPECT_EQ(error.find('\n'), std::string::npos) << "one line";
    EXPECT_EQ(h.dock.serialize(), before);
  }
}

TEST(UiDock, AutosaveWritesOnlyAfterTheUserChangedTheLayout) {
  const std::string dir = uitest::fresh_dir("dock-autosave");
  const std::string path = dir + "/ui-layout.txt";
  DockHarness h;
  h.dock.autosave_path = path;
  for (int i = 0; i < 5; ++i) h.frame();
  EXPECT_FALSE(std::filesystem::exists(path)) << "the default layout is never written";
  h.drag(center(h.dock.splitter_rect(0)), center(h.dock.splitter_rect(0)) + ui::Vec2{40, 0});
  ASSERT_TRUE(std::filesystem::exists(path));
  ui::DockSpace reloaded;
  std::string error;
  ASSERT_TRUE(reloaded.load_from(path, &error)) << error;
  EXPECT_EQ(reloaded.describe(), h.dock.describe());
  EXPECT_FALSE(h.dock.changed());
}

TEST(UiDock, RatiosSurviveADifferentDisplaySize) {
  DockHarness h;
  const float share = h.dock.nodes()[1].rect.width() / 800.0f;
  h.area = {0, 0, 1600, 1000};
  h.ctx.input.display_size = {1600, 1000};
  h.frame();
  EXPECT_NEAR(h.dock.nodes()[1].rect.width() / 1600.0f, share, 0.01f);
  EXPECT_EQ(h.dock.nodes()[2].rect.y1, 1000.0f);
}

TEST(UiDock, ReorderingTabsAlongTheBar) {
  DockHarness h;
  const ui::Rect tb = h.dock.tab_rect("B"), tc = h.dock.tab_rect("C");
  h.move(grab(tc));
  h.press();
  h.move(grab(tb));
  h.release();
  EXPECT_EQ(h.dock.describe(), "X0.30([A*]|[C*,B])");
}

TEST(UiDock, ReorderIsStableWhenANarrowTabIsHeldOverAWideOne) {
  DockHarness h;
  h.names.push_back("A much wider tab");
  h.dock.dock("A much wider tab", h.dock.leaf_of("B"));  // [B, C, A much wider tab*]
  h.frame();
  const ui::Rect tc = h.dock.tab_rect("C"), wide = h.dock.tab_rect("A much wider tab");
  ASSERT_GT(wide.width(), 2.0f * tc.width());
  h.move(grab(tc));
  h.press();
  // Just inside the wide tab: the narrow one, moved there, would not be under the mouse.
  h.move({wide.x0 + 3.0f, (wide.y0 + wide.y1) * 0.5f});
  const std::string before = h.dock.describe();
  for (int i = 0; i < 4; ++i) h.frame();
  EXPECT_EQ(h.dock.describe(), before) << "no swapping back and forth";
  h.move({wide.x1 - 3.0f, (wide.y0 + wide.y1) * 0.5f});  // its far end: now it swaps, once
  h.frame();
  h.frame();
  h.release();
  EXPECT_EQ(h.dock.describe(), "X0.30([A*]|[B,A much wider tab,C*])");
}

TEST(UiDock, AClickOnAFloatingTitleOverADropTargetDocksNothing) {
  DockHarness h;
  const int a = h.dock.leaf_of("A");
  const ui::Rect target = h.dock.drop_target_rect(a, ui::DropSide::Center);
  // C floats with its title bar right over A's centre target.
  const ui::Vec2 at = center(target);
  h.dock.undock("C", ui::rect_from_size({at.x - 40.0f, at.y - 8.0f}, {220.0f, 160.0f}));
  h.frame();
  h.click(at);
  h.frame();
  EXPECT_EQ(h.dock.leaf_of("C"), -1) << "still floating";
}

TEST(UiDock, ALayoutFileCannotHideALeaf) {
  DockHarness h;
  std::string error;
  // A docked panel marked closed, and a leaf whose selected tab names a panel this program
  // does not have.
  ASSERT_TRUE(h.dock.deserialize("silclip-ui-layout\t1\n"
                                 "node\t0\t-1\tsplit\tX\t0.5\t1\t2\n"
                                 "node\t1\t0\tleaf\t0\n"
                                 "node\t2\t0\tleaf\t0\n"
                                 "tab\t1\tA\ntab\t2\tRenamed\ntab\t2\tB\n"
                                 "panel\t0\t0\t0\t100\t100\t0\tA\t\n",
                                 &error))
      << error;
  EXPECT_TRUE(h.dock.is_open("A"));
  h.frame();
  h.frame();
  EXPECT_EQ(h.shown, (std::vector<std::string>{"A", "B", "C"})) << "C, not in the file, floats";
  EXPECT_EQ(h.dock.describe(), "X0.50([A*]|[Renamed,B*])");
}

TEST(UiDock, SelectBringsATabToTheFrontWithoutReordering) {
  DockHarness h;
  EXPECT_TRUE(h.dock.select("B"));
  EXPECT_EQ(h.dock.describe(), "X0.30([A*]|[B*,C])");
  EXPECT_FALSE(h.dock.select("Z"));
}

}  // namespace

// --layout naming some other file by mistake: it is never overwritten. A damaged layout file
// (ours) is replaced at the next change, and --reset-layout replaces whatever is there.
TEST(UiDock, AFileThatIsNoLayoutIsNeverOverwritten) {
  const std::string dir = uitest::fresh_dir("dock-foreign");
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name, std::ios::binary) << text;
    return dir + "/" + name;
  };
  auto read = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string mesh = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string foreign = write("model.obj", mesh);
  const std::string damaged = write("damaged.txt", "# comment\nsilclip-ui-layout\t1\nnode\tbad\n");
  const std::string reset = write("reset.obj", mesh);
  const std::string empty = write("empty.txt", "");  // nothing to lose: replaced
  EXPECT_FALSE(ui::DockSpace::is_layout_file(foreign));
  EXPECT_TRUE(ui::DockSpace::is_layout_file(damaged));
  EXPECT_FALSE(ui::DockSpace::is_layout_file(dir + "/missing.txt"));
  for (const std::string* path : {&foreign, &damaged, &reset, &empty}) {
    DockHarness h;
    h.dock.use_layout_file(*path, path == &reset, "test");
    for (int i = 0; i < 3; ++i) h.frame();
    h.drag(center(h.dock.splitter_rect(0)), center(h.dock.splitter_rect(0)) + ui::Vec2{40, 0});
    for (int i = 0; i < 3; ++i) h.frame();
    if (path == &foreign) {
      EXPECT_EQ(read(*path), mesh) << "left as it was";
      EXPECT_TRUE(h.dock.autosave_path.empty());
    } else {
      EXPECT_TRUE(ui::DockSpace::is_layout_file(*path)) << *path << " replaced by the layout";
      ui::DockSpace reloaded;
      std::string error;
      EXPECT_TRUE(reloaded.load_from(*path, &error)) << error;
    }
  }
}
