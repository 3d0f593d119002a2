// The command line as a user meets it: `silclip info` figures and JSON, help on every
// subcommand, and exit status 2 with one line on stderr for every kind of bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.h"

using silclip_test::expect_one_line_error;
using silclip_test::run_silclip;
using silclip_test::temp_dir;
using silclip_test::write_file;

namespace {

nlohmann::json info_json(const std::string& args) {
  const auto r = run_silclip("info " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}


}  // namespace

TEST(CliInfo, BuiltinSphereJsonHasTheContractFields) {
  const auto j = info_json("builtin:sphere?level=2");
  for (const char* k : {"vertices", "faces", "edges", "boundary_loops", "boundary_loop_lengths", "components",
                        "genus", "closed", "oriented", "manifold", "degenerate_faces_removed",
                        "unreferenced_vertices_removed", "volume", "bbox", "time_s", "peak_rss_mb"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["faces"], 320);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_EQ(j["closed"], true);
  EXPECT_GT(j["volume"].get<double>(), 3.5);  // inscribed in the unit sphere: below 4π/3
  EXPECT_LT(j["volume"].get<double>(), 4.19);
}

// 500 overlapping tetrahedra have about a million intersecting face pairs: info counts up to
// its cap and says that it stopped; a mesh without any says 0, not capped.
TEST(CliInfo, SelfIntersectionsAreCountedUpToACap) {
  std::string off = "OFF\n2000 2000 0\n";
  for (int i = 0; i < 500; ++i) {
    const double d = 0.002 * i, e = 0.0013 * (i % 7);
    const double v[4][3] = {{d, e, 0}, {1 + d, e, 0}, {d, 1 + e, 0}, {d, e, 1}};
    for (const auto& p : v) off += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
  }
  for (int i = 0; i < 500; ++i) {
    const int b = 4 * i;  // faces counter-clockwise from outside
    const int faces[4][3] = {{b, b + 2, b + 1}, {b, b + 1, b + 3}, {b, b + 3, b + 2}, {b + 1, b + 2, b + 3}};
    for (const auto& f : faces)
      off += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  }
  const std::string path = write_file(temp_dir("info-overlap"), "tets.off", off);
  const auto j = info_json(path);
  EXPECT_EQ(j["self_intersections"], 100000);
  EXPECT_EQ(j["self_intersections_capped"], true);
  EXPECT_EQ(j["components"], 500);
  const auto sphere = info_json("builtin:sphere?level=2");
  EXPECT_EQ(sphere["self_intersections"], 0);
  EXPECT_EQ(sphere["self_intersections_capped"], false);
}

TEST(CliInfo, KnotAndHoles3) {
  auto k = info_json("builtin:knot");
  EXPECT_EQ(k["faces"], 185856);
  EXPECT_EQ(k["closed"], true);
  EXPECT_EQ(k["genus"], 1);
  auto h = info_json("builtin:holes3");
  EXPECT_EQ(h["genus"], 3);
  EXPECT_EQ(h["closed"], true);
  EXPECT_NEAR(h["faces"].get<double>(), 188000, 10000);
}

TEST(CliInfo, BunnyOpenThenClosed) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  auto open = info_json("'" + bunny + "'");
  EXPECT_EQ(open["faces"], 69451);
  EXPECT_EQ(open["boundary_loops"], 5);
  EXPECT_EQ(open["closed"], false);
  EXPECT_TRUE(open["volume"].is_null());
  auto closed = info_json("'" + bunny + "' --close-holes");
  EXPECT_EQ(closed["faces"], 69674);
  EXPECT_EQ(closed["closed"], true);
  EXPECT_EQ(closed["oriented"], true);
  EXPECT_EQ(closed["holes_closed"], 5);
}

TEST(CliInfo, TextReportGoesToStdout) {
  const auto r = run_silclip("info builtin:sphere?level=1");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("faces 80"), std::string::npos) << r.out;
}

TEST(CliErrors, ARepairNoticeDoesNotPrecedeTheErrorLine) {
  // The notice of a repair made while loading waits until the command is past its checks: an
  // error found after the load is still the one line on stderr; on success the notice is said.
  const std::string dir = silclip_test::temp_dir("cli_notice");
  const std::string open = write_file(dir, "open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n");
  for (const std::string& cmd : {"hull " + open + " --close-holes --faces 99 -o " + dir + "/h.obj",
                                 "silhouette " + open + " --close-holes --faces 99 --views 5",
                                 "export " + open + " --close-holes --faces 99 -o " + dir + "/h.glb"})
    expect_one_line_error(cmd, "--faces");
  const auto ok = run_silclip("silhouette " + open + " --close-holes --views 5 --adversarial 0");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.err.find("closed 1 boundary loop"), std::string::npos) << ok.err;
}

TEST(CliHelp, EverySubcommandHasHelp) {
  for (const char* c : {"", "info ", "view ", "hull "}) {
    const auto r = run_silclip(std::string(c) + "--help");
    EXPECT_EQ(r.exit_code, 0) << c;
    EXPECT_NE(r.out.find("usage:"), std::string::npos) << c << r.out;
  }
  EXPECT_EQ(run_silclip("help info").exit_code, 0);
}

TEST(CliErrors, BadUsageAndBadInputExitWithTwo) {
  const std::string dir = temp_dir("cli_errors");
  const std::string empty = write_file(dir, "empty.obj", "");
  const std::string garbage = write_file(dir, "garbage.ply", "\x01\x02 not a ply");
  const std::string range = write_file(dir, "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  const std::string nan = write_file(dir, "nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  const std::string fin = write_file(dir, "fin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n");
  const std::string twisted = write_file(dir, "twisted.obj",
      "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
      "f 1 5 3\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n");
  const std::string bowtie = write_file(dir, "bowtie.obj",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv -1 0 0\nv 0 -1 0\nv 0 0 -1\n"
      "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 1 6 5\nf 1 5 7\nf 1 7 6\nf 5 6 7\n");
  const std::string unsupported = write_file(dir, "mesh.3ds", "xx");
  expect_one_line_error("info " + dir + "/missing.obj", "no such file");
  expect_one_line_error("info " + empty, "empty file");
  expect_one_line_error("info " + garbage, garbage);
  expect_one_line_error("info " + range, "refers to vertex 7");
  expect_one_line_error("info " + nan, "non-finite");
  expect_one_line_error("info " + fin, "not manifold: edge");
  expect_one_line_error("info " + twisted, "inconsistent orientation");
  expect_one_line_error("info " + bowtie, "not manifold: vertex");
  expect_one_line_error("info " + unsupported, "unsupported extension");
  expect_one_line_error("info builtin:cube", "builtin:knot");
  expect_one_line_error("info", "exactly one MODEL");
  expect_one_line_error("info builtin:sphere --bogus", "unknown option --bogus");
  expect_one_line_error("info builtin:sphere --weld-epsilon abc", "expects a number");
  expect_one_line_error("frobnicate", "unknown command");
  expect_one_line_error("view builtin:sphere --size 10x", "--size");
  expect_one_line_error("view builtin:sphere --edge-cost 0", "--edge-cost");
  expect_one_line_error("bench -o x.md", "unknown option -o for 'bench'");
}
