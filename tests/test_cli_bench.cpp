// `silclip bench` without a display (--no-render: Table 2 alone) and its bad usage: one line,
// exit 2, before any measurement. The rendering tables are tested in gltest_bench.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "test_support.h"

using silclip_test::run_silclip;

TEST(CliBench, Table2AloneWithoutADisplay) {
  const auto r = run_silclip("bench builtin:sphere 'builtin:sphere?level=2' --views 200 --adversarial 100 --no-render --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["models"].size(), 2u);
  for (const auto& m : j["models"]) {
    EXPECT_FALSE(m.contains("table1"));
    const auto& t = m["table2"];
    for (const char* k : {"build_s", "nodes", "memory_mb", "silhouette_edges_avg", "tested_edges_avg", "tested_nodes_avg",
                          "tree_ns_per_view", "brute_ns_per_view", "speedup", "mismatched_views", "adversarial_mismatched"})
      EXPECT_TRUE(t.contains(k)) << k;
    EXPECT_EQ(t["mismatched_views"], 0);
    EXPECT_EQ(t["adversarial_mismatched"], 0);
    EXPECT_GT(t["silhouette_edges_avg"].get<double>(), 0);
    EXPECT_LT(t["tested_edges_avg"].get<double>(), m["edges"].get<double>());
  }
  // The finer sphere has more faces and more silhouette edges.
  EXPECT_GT(j["models"][0]["faces"].get<int>(), j["models"][1]["faces"].get<int>());
  EXPECT_GT(j["models"][0]["table2"]["silhouette_edges_avg"].get<double>(),
            j["models"][1]["table2"]["silhouette_edges_avg"].get<double>());
}

TEST(CliBench, MarkdownTablesOnStdout) {
  const auto r = run_silclip("bench builtin:sphere --views 50 --adversarial 0 --no-render");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| builtin:sphere | 5120 | 7680 |"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("Table 2"), std::string::npos);  // progress goes to stderr
}

TEST(CliBench, BadUsage) {
  const std::string dir = silclip_test::temp_dir("cli_bench_bad");
  const std::vector<silclip_test::UsageCase> cases = {
      {"bench builtin:sphere --levels 100,abc", "--levels"},
      {"bench builtin:sphere --levels 2", "--levels"},
      {"bench builtin:sphere --levels ,", "--levels"},
      {"bench builtin:sphere --no-render --frames 3", "--no-render"},
      {"bench builtin:sphere --no-render --levels 100", "--no-render"},
      {"bench builtin:sphere --no-render --faces 100", "--no-render"},
      {"bench builtin:sphere --no-render --size 64x64", "--no-render"},
      {"bench 'builtin:sphere?level=1'", "(the default)"},
      {"bench builtin:sphere --views 0 --no-render", "--views"},
      {"bench builtin:sphere --size 4x4", "--size"},
      {"bench builtin:sphere " + dir + "/none.obj --no-render", "none.obj"},
      // Checked against the model before any window opens: no display needed to see it.
      {"bench builtin:sphere --faces 100000", "has only 5120 faces"},
  };
  silclip_test::expect_one_line_errors(cases);
}

// bench --scene's bad usage: one line, exit 2, before any window opens (so without a display).
TEST(CliBench, SceneBadUsage) {
  const std::string dir = silclip_test::temp_dir("cli_bench_scene_bad");
  const std::vector<silclip_test::UsageCase> cases = {
      {"bench --scene builtin:sphere --tau 0", "tau"},
      {"bench --scene builtin:sphere --tau -1", "tau"},
      {"bench --scene builtin:sphere --tau nan", "--tau"},
      {"bench --scene builtin:sphere --tau inf", "--tau"},
      {"bench --scene builtin:sphere --tau 1e9", "tau"},
      {"bench --scene builtin:sphere --tau 2 --tau-interior 1", "interior"},
      {"bench --scene builtin:sphere --instances 0", "--instances"},
      {"bench --scene builtin:sphere --instances 100000", "--instances"},
      {"bench --scene builtin:sphere --path spiral", "--path"},
      {"bench --scene builtin:sphere --path-frames 0", "--path-frames"},
      {"bench --scene builtin:sphere --height-fraction 0", "--height-fraction"},
      {"bench --scene builtin:sphere --deviation-tolerance -1", "--deviation-tolerance"},
      {"bench --scene builtin:sphere --figure " + dir + "/scene.jpg", ".png"},
      {"bench --scene builtin:sphere --figure-frame 2", "--figure"},
      {"bench --scene builtin:sphere --path-frames 4 --figure " + dir + "/s.png --figure-frame 4", "--figure-frame"},
      {"bench --scene builtin:sphere builtin:knot", "one MODEL"},
      {"bench --scene " + dir + "/none.obj", "none.obj"},
      {"bench --scene builtin:sphere --views 10", "--views"},
  };
  silclip_test::expect_one_line_errors(cases);
}
