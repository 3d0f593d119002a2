// The dock layout file as a hostile input: what reading it may cost is bounded. A FIFO or a
// folder in place of the file is refused without being opened (opening a FIFO waits for a
// writer), a huge file without a newline is not read whole to find its header, and a layout
// that names more panels than a frame can dock quickly is refused with a line number.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ui/dock.h"
#include "uitest_harness.h"

namespace {

namespace fs = std::filesystem;

// An empty folder of the test's own.
std::string empty_dir(const std::string& name) {
  const std::string dir = uitest::fresh_dir(name);
  fs::create_directories(dir);
  return dir;
}

// A valid layout: one leaf holding `panels` panels as its tabs.
std::string layout_with_panels(int panels) {
  std::string text = "silclip-ui-layout\t1\nnode\t0\t-1\tleaf\t0\n";
  for (int i = 0; i < panels; ++i) text += "tab\t0\tpanel " + std::to_string(i) + "\n";
  return text;
}

TEST(LayoutBounds, AFifoOrAFolderIsRefusedWithoutWaiting) {
  const std::string dir = empty_dir("layout-bounds-fifo");
  const std::string fifo = dir + "/layout.txt";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(ui::DockSpace::is_layout_file(fifo));  // returns at once: nothing is opened
  ui::DockSpace dock;
  std::string error;
  EXPECT_FALSE(dock.load_from(fifo, &error));
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  EXPECT_FALSE(ui::DockSpace::is_layout_file(dir));
  error.clear();
  EXPECT_FALSE(dock.load_from(dir, &error));
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
}

TEST(LayoutBounds, AHugeFileWithoutANewlineIsNotReadWhole) {
  const std::string dir = empty_dir("layout-bounds-huge");
  const std::string path = dir + "/layout.txt";
  {
    std::ofstream out(path, std::ios::binary);
    out << "silclip-ui-layout";  // no tab, no newline: what follows is a sparse hole
  }
  // 3 GiB of zero bytes that take no disk space: a reader that looks for the first newline
  // would hold all of them.
  ASSERT_EQ(truncate(path.c_str(), static_cast<off_t>(3) << 30), 0);
  EXPECT_FALSE(ui::DockSpace::is_layout_file(path));
  ui::DockSpace dock;
  std::string error;
  EXPECT_FALSE(dock.load_from(path, &error));
  EXPECT_NE(error.find("larger than 1 MiB"), std::string::npos) << error;
}

TEST(LayoutBounds, TooManyTabsAreRefusedWithTheirLine) {
  ui::DockSpace dock;
  std::string error;
  EXPECT_TRUE(dock.deserialize(layout_with_panels(1024), &error)) << error;
  ui::DockSpace other;
  error.clear();
  EXPECT_FALSE(other.deserialize(layout_with_panels(1025), &error));
  // The header, the node, then tabs 0 .. 1023 on lines 3 .. 1026: the 1025th tab is line 1027.
  EXPECT_NE(error.find("line 1027"), std::string::npos) << error;
  EXPECT_NE(error.find("more than 1024 tabs"), std::string::npos) << error;
}

}  // namespace
