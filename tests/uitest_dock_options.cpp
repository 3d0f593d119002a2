// Tests of the per-panel options the application keeps in the dock layout file (ui/dock.h:
// set_panel_options / panel_options; ui/dock_layout_file.cpp: the "option" record): they round-
// trip through the text and the file, a change made by the user is autosaved while a baseline is
// not, and a bad option record is refused like any other layout error, changing nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "ui/context.h"
#include "ui/dock.h"
#include "ui/layout.h"
#include "ui/widgets.h"
#include "uitest_harness.h"

namespace {

void default_ab(ui::DockSpace& d) {
  d.clear();
  d.dock("Hull", 0);
  d.dock("Atlas", d.split(0, ui::DropSide::Right, 0.6f));
}

struct OptionsHarness : uitest::DockHarness {
  OptionsHarness() : uitest::DockHarness({"Hull", "Atlas"}, default_ab) {}
};

const ui::DockOptions kHull = {{"hull_edges", "1"}, {"offender", "0"}};
const ui::DockOptions kAtlas = {{"map", "2"}, {"note", "spaces and = signs are fine: a=b"}, {"empty", ""}};

TEST(UiDockOptions, OptionsRoundTripThroughTheLayoutTextAndFile) {
  OptionsHarness h;
  ASSERT_TRUE(h.dock.set_panel_options("Hull", kHull));
  ASSERT_TRUE(h.dock.set_panel_options("Atlas", kAtlas));
  const std::string text = h.dock.serialize();
  EXPECT_NE(text.find("option\tHull\thull_edges\t1\n"), std::string::npos) << text;

  ui::DockSpace other;
  std::string error;
  ASSERT_TRUE(other.deserialize(text, &error)) << error;
  EXPECT_EQ(other.panel_options("Hull"), kHull);
  EXPECT_EQ(other.panel_options("Atlas"), kAtlas) << "in order, values kept exactly";
  EXPECT_TRUE(other.panel_options("Stats").empty());
  EXPECT_EQ(other.serialize(), text);
  EXPECT_EQ(other.describe(), h.dock.describe()) << "the layout itself is unchanged";

  const std::string dir = uitest::fresh_dir("dock-options");
  ui::DockSpace third;
  ASSERT_NO_FATAL_FAILURE(uitest::save_and_load(h.dock, dir + "/layout.txt", &third));
  EXPECT_EQ(third.panel_options("Hull"), kHull);
  EXPECT_EQ(third.panel_options("Atlas"), kAtlas);

  // A file with no options (every layout written before) reads as none.
  ui::DockSpace plain;
  ASSERT_TRUE(plain.deserialize("silclip-ui-layout\t1\nnode\t0\t-1\tleaf\t0\ntab\t0\tHull\n", &error)) << error;
  EXPECT_TRUE(plain.panel_options("Hull").empty());
}

TEST(UiDockOptions, AUserChangeIsAutosavedABaselineIsNot) {
  const std::string dir = uitest::fresh_dir("dock-options-autosave");
  const std::string path = dir + "/layout.txt";
  OptionsHarness h;
  h.dock.autosave_path = path;
  ASSERT_TRUE(h.dock.set_panel_options("Hull", kHull, false));  // what the program starts with
  for (int i = 0; i < 3; ++i) h.frame();
  EXPECT_FALSE(h.dock.changed());
  EXPECT_FALSE(std::filesystem::exists(path)) << "a baseline is never written by itself";
  ASSERT_TRUE(h.dock.set_panel_options("Hull", kHull));  // the same again: no change
  h.frame();
  EXPECT_FALSE(std::filesystem::exists(path));

  ASSERT_TRUE(h.dock.set_panel_options("Hull", {{"hull_edges", "0"}, {"offender", "0"}}));
  EXPECT_TRUE(h.dock.changed());
  h.frame();
  ASSERT_TRUE(std::filesystem::exists(path)) << "saved like a moved splitter";
  EXPECT_FALSE(h.dock.changed());
  ui::DockSpace reloaded;
  std::string error;
  ASSERT_TRUE(reloaded.load_from(path, &error)) << error;
  EXPECT_EQ(reloaded.panel_options("Hull"), (ui::DockOptions{{"hull_edges", "0"}, {"offender", "0"}}));
}

TEST(UiDockOptions, OptionsTheFileCouldNotHoldAreRefused) {
  OptionsHarness h;
  ASSERT_TRUE(h.dock.set_panel_options("Hull", kHull));
  const std::vector<ui::DockOptions> bad = {
      {{"", "1"}},
      {{"has space", "1"}},
      {{"tab\tkey", "1"}},
      {{std::string(65, 'k'), "1"}},
      {{"k", "line\nbreak"}},
      {{"k", "a\tb"}},
      {{"k", std::string(1025, 'v')}},
      {{"k", "1"}, {"k", "2"}},
  };
  for (const ui::DockOptions& o : bad) {
    EXPECT_FALSE(h.dock.set_panel_options("Hull", o)) << o.front().first;
    EXPECT_EQ(h.dock.panel_options("Hull"), kHull) << "nothing changed";
  }
  EXPECT_FALSE(h.dock.set_panel_options("", {{"k", "1"}})) << "no panel name";
}

TEST(UiDockOptions, BadOptionRecordsRejectTheWholeFileWithTheLine) {
  OptionsHarness h;
  ASSERT_TRUE(h.dock.set_panel_options("Hull", kHull));
  const std::string before = h.dock.serialize();
  const std::string head = "silclip-ui-layout\t1\nnode\t0\t-1\tleaf\t0\ntab\t0\tHull\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {head + "option\tHull\thull_edges\n", "line 4: bad option record"},
      {head + "option\tHull\thull_edges\t1\textra\n", "line 4: bad option record"},
      {head + "option\t\thull_edges\t1\n", "line 4: bad option record"},
      {head + "option\tHull\thull edges\t1\n", "line 4: bad option record"},
      {head + "option\tHull\t\t1\n", "line 4: bad option record"},
      {head + "option\tHull\tk\t" + std::string(1025, 'v') + "\n", "line 4: bad option record"},
      {head + "option\tHull\tmap\t1\n# a comment\noption\tHull\tmap\t2\n", "line 6: option \"map\" of panel \"Hull\" given twice"},
      // A bad option fails the file even when the layout before it is good.
      {head + "option\tHull\tmap\t1\nnode\t0\t-1\tleaf\t0\n", "line 5: node 0 defined twice"},
  };
  for (const auto& [text, why] : bad) {
    std::string error;
    EXPECT_FALSE(h.dock.deserialize(text, &error)) << why;
    EXPECT_NE(error.find(why), std::string::npos) << "error \"" << error << "\" should say " << why;
    EXPECT_EQ(error.find('\n'), std::string::npos) << "one line";
    EXPECT_EQ(h.dock.serialize(), before) << "nothing changed, the options included";
    EXPECT_EQ(h.dock.panel_options("Hull"), kHull);
  }
  // The same option for two panels is two options.
  std::string error;
  ASSERT_TRUE(h.dock.deserialize(head + "option\tHull\tmap\t1\noption\tAtlas\tmap\t2\n", &error)) << error;
  EXPECT_EQ(h.dock.panel_options("Atlas"), (ui::DockOptions{{"map", "2"}}));
}

}  // namespace
