// `silclip render` bad usage: exit status 2 with one line, before any GL work, and
// nothing written. The images themselves are tested under Xvfb (gltest_render.cpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"

using silclip_test::run_silclip;
using silclip_test::temp_dir;

TEST(CliRender, BadUsageWritesNothing) {
  const std::string dir = temp_dir("cli_render_bad");
  const std::string o = " -o " + dir + "/a.png";
  const std::vector<silclip_test::UsageCase> cases = {
      {"render builtin:sphere --eye 0,0,4 --faces 100" + o, "--mode"},
      {"render builtin:sphere --mode shiny --eye 0,0,4 --faces 100" + o, "one of original"},
      {"render builtin:sphere --mode clipped --faces 100" + o, "--eye"},
      {"render builtin:sphere --mode clipped --eye 0,0 --faces 100" + o, "three numbers"},
      {"render builtin:sphere --mode clipped --eye 0,0,4", "-o OUT.png"},
      {"render builtin:sphere --mode clipped --eye 0,0,4 --faces 100 -o " + dir + "/a.jpg", "writes .png"},
      {"render builtin:sphere --mode clipped --eye 0,0,4" + o, "needs --faces"},
      {"render builtin:sphere --mode clipped --eye 0,0,4 --faces 2" + o, "--faces"},
      {"render builtin:sphere --mode clipped --eye 0,0,4 --faces 100 --size 8x8" + o, "--size"},
      {"render builtin:sphere --mode clipped --eye 0,0,4 --faces 100 --max-loop 2" + o, "--max-loop"},
      {"render builtin:sphere --mode clipped --eye 0,0,0 --target 0,0,0 --faces 100" + o, "must differ"},
      {"render builtin:sphere --mode clipped --eye 0,0,0 --faces 100" + o, "--eye is the model's centre"},
  };
  silclip_test::expect_one_line_errors(cases);
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.jpg"));
}
