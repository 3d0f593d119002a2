// The application's panels (app/panel.h) as the workbench keeps them: every registered panel's
// options survive the trip through the dock layout file into a fresh set of panels, a value a
// panel cannot use leaves its default, and the registry lists each dock name once, Viewport first.
//
#include "panel.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "test_support.h"

using namespace silclip;

namespace {

// Each panel's options, as the workbench stores them in the dock.
void store(const std::vector<std::unique_ptr<Panel>>& panels, ui::DockSpace& dock) {
  for (const auto& p : panels) {
    PanelOptions o;
    p->save_options(o);
    ASSERT_TRUE(dock.set_panel_options(p->name(), o)) << p->name() << ": an option the file could not hold";
  }
}

PanelOptions options_of(const Panel& p) {
  PanelOptions o;
  p.save_options(o);
  return o;
}

Panel& find(const std::vector<std::unique_ptr<Panel>>& panels, const std::string& name) {
  for (const auto& p : panels)
    if (name == p->name()) return *p;
  throw std::runtime_error("no panel " + name);
}

}  // namespace

TEST(Panels, TheRegistryNamesEachPanelOnceViewportFirst) {
  const std::vector<std::unique_ptr<Panel>> panels = make_panels();
  ASSERT_FALSE(panels.empty());
  EXPECT_STREQ(panels.front()->name(), "Viewport") << "its picture is made before the panels that reuse it";
  std::set<std::string> names;
  for (const auto& p : panels) EXPECT_TRUE(names.insert(p->name()).second) << p->name();
  EXPECT_EQ(names, (std::set<std::string>{"Viewport", "Hull", "Nesting", "Slice", "Stencil", "Atlas", "Forest", "Contours", "Stats"}));
}

TEST(Panels, OptionsRoundTripThroughTheLayoutFile) {
  std::vector<std::unique_ptr<Panel>> panels = make_panels();
  // Away from the defaults: the hull's edges on, the offender unmarked, the debug map, no node.
  find(panels, "Hull").load_options({{"hull_edges", "1"}, {"offender", "0"}});
  find(panels, "Atlas").load_options({{"map", "2"}});
  find(panels, "Forest").load_options({{"show_node", "0"}});
  EXPECT_EQ(options_of(find(panels, "Hull")), (PanelOptions{{"hull_edges", "1"}, {"offender", "0"}, {"step_through", "0"}, {"speed", "4"}}));
  EXPECT_EQ(options_of(find(panels, "Atlas")), (PanelOptions{{"map", "2"}, {"shade", "1"}}));
  EXPECT_EQ(options_of(find(panels, "Forest")), (PanelOptions{{"show_node", "0"}}));

  ui::DockSpace dock;
  dock.dock("Viewport", 0);
  store(panels, dock);
  const std::string dir = silclip_test::temp_dir("panel_options");
  const std::string path = dir + "/layout.txt";
  std::string error;
  ASSERT_TRUE(dock.save_to(path, &error)) << error;

  ui::DockSpace read;
  ASSERT_TRUE(read.load_from(path, &error)) << error;
  std::vector<std::unique_ptr<Panel>> fresh = make_panels();
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    fresh[i]->load_options(read.panel_options(fresh[i]->name()));
    EXPECT_EQ(options_of(*fresh[i]), options_of(*panels[i])) << fresh[i]->name();
  }
}

TEST(Panels, AValueAPanelCannotUseLeavesItsDefault) {
  std::vector<std::unique_ptr<Panel>> panels = make_panels();
  const PanelOptions hull = options_of(find(panels, "Hull")), atlas = options_of(find(panels, "Atlas"));
  find(panels, "Hull").load_options({{"hull_edges", "yes"}, {"offender", ""}, {"unknown", "1"}});
  find(panels, "Atlas").load_options({{"map", "3"}});
  find(panels, "Atlas").load_options({{"map", "-1"}});
  find(panels, "Atlas").load_options({{"map", "1x"}});
  EXPECT_EQ(options_of(find(panels, "Hull")), hull);
  EXPECT_EQ(options_of(find(panels, "Atlas")), atlas);
}
