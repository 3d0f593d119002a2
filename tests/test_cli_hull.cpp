// `silclip hull` as a user meets it: the JSON contract, the written file, --verify,
// and exit status 2 with one line for bad usage (nothing written).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "mesh/load_mesh.h"
#include "test_support.h"

using silclip_test::run_silclip;
using silclip_test::temp_dir;
using silclip_test::write_file;

TEST(CliHull, OuterHullOfASphereWithVerify) {
  const std::string dir = temp_dir("cli_hull");
  const auto r = run_silclip("hull builtin:sphere?level=3 --faces 100 --verify --json -o " + dir + "/h.obj");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"time_s", "faces", "vertices", "volume", "original_volume", "collapses", "refused",
                        "self_intersections", "verified", "peak_rss_mb"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_LE(j["faces"].get<int>(), 100);
  EXPECT_EQ(j["verified"], true);
  EXPECT_EQ(j["self_intersections"], 0);
  EXPECT_GT(j["volume"].get<double>(), j["original_volume"].get<double>());
  // The file is the hull: closed, 100 faces or fewer, and its volume is the one reported.
  const silclip::LoadedMesh lm = silclip::load_mesh(dir + "/h.obj");
  EXPECT_TRUE(lm.report.topology.closed());
  EXPECT_EQ(static_cast<int>(lm.report.topology.faces), j["faces"].get<int>());
  EXPECT_NEAR(lm.report.volume, j["volume"].get<double>(), 1e-12 * lm.report.volume);
}

TEST(CliHull, InnerHullIsSmaller) {
  const std::string dir = temp_dir("cli_hull_inner");
  const auto r = run_silclip("hull builtin:sphere?level=3 --faces 100 --inner --verify --json -o " + dir + "/h.ply");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["verified"], true);
  EXPECT_LT(j["volume"].get<double>(), j["original_volume"].get<double>());
  EXPECT_TRUE(std::filesystem::exists(dir + "/h.ply"));
}

TEST(CliHull, AnOddFaceCountIsSaidToBeOneLess) {
  const std::string dir = temp_dir("cli_hull_odd");
  const auto r = run_silclip("hull builtin:sphere?level=3 --faces 101 --json -o " + dir + "/h.obj");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["faces"], 100);
  EXPECT_NE(r.err.find("100 faces, not 101"), std::string::npos) << r.err;
  const auto even = run_silclip("hull builtin:sphere?level=3 --faces 100 -o " + dir + "/e.obj");
  EXPECT_EQ(even.exit_code, 0) << even.err;
  EXPECT_EQ(even.err.find("not 100"), std::string::npos) << even.err;
}

TEST(CliHull, TheSelfIntersectionWarningDoesNotPrecedeAnErrorLine) {
  // Two closed tetrahedra through each other: closed and manifold, but self-intersecting.
  const std::string dir = temp_dir("cli_hull_crossed");
  const std::string crossed = write_file(dir, "crossed.obj",
                                         "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                         "v 0.3 0.3 0.3\nv 1.3 0.3 0.3\nv 0.3 1.3 0.3\nv 0.3 0.3 1.3\n"
                                         "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 5 7 6\nf 5 6 8\nf 5 8 7\nf 6 7 8\n");
  silclip_test::expect_one_line_error("hull " + crossed + " --faces 99 -o " + dir + "/h.obj", "--faces");
  const auto ok = run_silclip("hull " + crossed + " --faces 8 -o " + dir + "/h.obj");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.err.find("intersects itself"), std::string::npos) << ok.err;
}

TEST(CliHull, BadUsageWritesNothing) {
  const std::string dir = temp_dir("cli_hull_bad");
  const std::string open = write_file(dir, "open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n");
  const std::vector<silclip_test::UsageCase> cases = {
      {"hull " + open + " --faces 4 -o " + dir + "/a.obj", "pass --close-holes"},
      {"hull builtin:sphere --faces 10", "-o OUT.obj"},
      // A folder that takes no new file is found before the hull, with the system's reason.
      {"hull builtin:sphere --faces 10 -o /proc/silclip-h.obj", "cannot write in /proc ("},
      {"hull builtin:sphere --faces 10 -o ''", "-o needs a file name"},
      {"hull builtin:sphere -o " + dir + "/a.obj", "--faces N"},
      {"hull builtin:sphere --faces ten -o " + dir + "/a.obj", "whole number"},
      {"hull builtin:sphere --faces 2 -o " + dir + "/a.obj", "between 4 and"},
      {"hull builtin:sphere --faces 10 -o " + dir + "/a.stl", "use .obj or .ply"},
      {"hull builtin:sphere --faces 10 -o " + dir + "/missing/a.obj", "does not exist"},
  };
  silclip_test::expect_one_line_errors(cases);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path().filename() != "open.obj";
  EXPECT_EQ(files, 0u);
}
