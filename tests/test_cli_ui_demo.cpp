// `silclip ui-demo` bad usage: exit status 2 with one line, before any window opens (so no
// display is needed), and nothing written. The screenshot itself is tested under Xvfb
// (gltest_ui_backend.cpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"

using silclip_test::run_silclip;
using silclip_test::temp_dir;

TEST(CliUiDemo, BadUsageWritesNothing) {
  const std::string dir = temp_dir("cli_ui_demo_bad");
  const std::string shot = " --screenshot " + dir + "/a.png";
  const std::vector<silclip_test::UsageCase> cases = {
      {"ui-demo builtin:knot" + shot, "takes no MODEL"},
      {"ui-demo --bogus" + shot, "unknown option --bogus"},
      {"ui-demo --screenshot", "needs a value"},
      {"ui-demo --screenshot " + dir + "/a.jpg", "writes .png"},
      {"ui-demo --screenshot " + dir + "/missing/a.png", "does not exist"},
      {"ui-demo --size 10x10" + shot, "--size"},
      {"ui-demo --size 640" + shot, "--size"},
      {"ui-demo --size 640x400x3" + shot, "--size"},
      {"ui-demo --frames 0" + shot, "--frames"},
      {"ui-demo --frames many" + shot, "--frames"},
      {"ui-demo --scale 9" + shot, "--scale"},
      {"ui-demo --scale big" + shot, "--scale"},
  };
  silclip_test::expect_one_line_errors(cases);
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.jpg"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/missing"));
}

TEST(CliUiDemo, HelpListsTheOptions) {
  const auto r = run_silclip("ui-demo --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* option : {"--screenshot", "--size", "--frames", "--scale"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  const auto all = run_silclip("--help");
  EXPECT_NE(all.out.find("ui-demo"), std::string::npos);
}
