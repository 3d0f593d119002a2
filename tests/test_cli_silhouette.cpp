// `silclip silhouette` as a user meets it: the JSON contract over random views, the
// OBJ polylines of one view, and exit status 2 with one line for bad usage (nothing written).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.h"

using silclip_test::run_silclip;
using silclip_test::temp_dir;
using silclip_test::write_file;

TEST(CliSilhouette, AnOrbitOfViewsIsExactToo) {
  const auto r = run_silclip("silhouette builtin:sphere --views 360 --orbit --adversarial 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["view_path"], "orbit");
  EXPECT_EQ(j["mismatched_views"], 0);
  EXPECT_EQ(j["adversarial_views"], 0) << "--adversarial 0 asks for none";
  EXPECT_GT(j["silhouette_edges_avg"].get<double>(), 0);
  const auto bad = run_silclip("silhouette builtin:sphere --eye 0,0,5 --orbit -o x.obj");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--orbit"), std::string::npos) << bad.err;
}

TEST(CliSilhouette, StatisticsOverRandomViews) {
  const auto r = run_silclip("silhouette builtin:sphere --views 300 --adversarial 300 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"build_s", "forest", "silhouette_edges_avg", "tested_edges_avg", "tested_nodes_avg",
                        "tree_ns_per_view", "brute_ns_per_view", "speedup", "mismatched_views", "adversarial_views",
                        "adversarial_mismatched", "flat", "peak_rss_mb"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["mismatched_views"], 0);
  EXPECT_EQ(j["adversarial_mismatched"], 0);
  EXPECT_EQ(j["flat"]["mismatched_views"], 0);
  EXPECT_GT(j["adversarial_views"].get<int>(), 200);
  EXPECT_GT(j["silhouette_edges_avg"].get<double>(), 0);
  EXPECT_GE(j["tested_edges_avg"].get<double>(), j["silhouette_edges_avg"].get<double>());
  EXPECT_LT(j["tested_edges_avg"].get<double>(), j["edges"].get<double>());
  EXPECT_GT(j["forest"]["nodes"].get<int>(), 0);
  EXPECT_GT(j["forest"]["memory_mb"].get<double>(), 0);
  // Seeded: the same seed repeats the statistics, another one does not.
  const auto again = nlohmann::json::parse(run_silclip("silhouette builtin:sphere --views 300 --adversarial 0 --json").out);
  EXPECT_EQ(again["silhouette_edges_avg"], j["silhouette_edges_avg"]);
  const auto other =
      nlohmann::json::parse(run_silclip("silhouette builtin:sphere --views 300 --seed 2 --adversarial 0 --json").out);
  EXPECT_NE(other["silhouette_edges_avg"], j["silhouette_edges_avg"]);
}

TEST(CliSilhouette, ADearerEdgeTestTradesTestedEdgesForTestedNodes) {
  // The build's greedy cost weighs a cone test (4) against an edge test (--edge-cost): dearer
  // edges make smaller leaves, so fewer edges and more nodes are tested, and the set stays exact.
  // --compare-edge-cost builds the second forest in the same run, timed in the same turns.
  const auto r = run_silclip("silhouette builtin:sphere?level=4 --views 200 --adversarial 100 --json --edge-cost 1.5 "
                             "--compare-edge-cost 12");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& dear = j["compared"];
  EXPECT_EQ(j["forest"]["edge_cost"], 1.5);
  EXPECT_EQ(j["forest"]["cone_cost"], 4.0);
  EXPECT_EQ(dear["edge_cost"], 12.0);
  EXPECT_EQ(j["mismatched_views"], 0);
  EXPECT_EQ(j["adversarial_mismatched"], 0);
  EXPECT_EQ(dear["mismatched_views"], 0);
  EXPECT_EQ(dear["silhouette_edges_avg"], j["silhouette_edges_avg"]);
  EXPECT_LT(dear["tested_edges_avg"].get<double>(), j["tested_edges_avg"].get<double>());
  EXPECT_GT(dear["tested_nodes_avg"].get<double>(), j["tested_nodes_avg"].get<double>());
  EXPECT_GT(dear["nodes"].get<int>(), j["forest"]["nodes"].get<int>());
  EXPECT_GT(dear["ns_per_view"].get<double>(), 0.0);
  EXPECT_FALSE(nlohmann::json::parse(run_silclip("silhouette builtin:sphere --views 10 --adversarial 0 --json").out)
                   .contains("compared"));
}

TEST(CliSilhouette, OneViewAsObjPolylines) {
  const std::string dir = temp_dir("cli_silhouette");
  const auto r = run_silclip("silhouette builtin:sphere --eye 0,0,5 -o " + dir + "/s.obj --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["matches_brute_force"], true);
  std::ifstream f(dir + "/s.obj");
  std::string line;
  std::size_t v = 0, l = 0;
  std::vector<std::pair<long, long>> edges;
  while (std::getline(f, line)) {
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag == "v") {
      double x, y, z;
      ASSERT_TRUE(static_cast<bool>(ss >> x >> y >> z)) << line;
      // Seen from +z far away, the unit sphere's silhouette is near its equator.
      EXPECT_LT(std::fabs(z), 0.35) << line;
      ++v;
    } else if (tag == "l") {
      long a, b;
      ASSERT_TRUE(static_cast<bool>(ss >> a >> b)) << line;
      edges.push_back({a, b});
      ++l;
    }
  }
  EXPECT_EQ(l, j["silhouette_edges"].get<std::size_t>());
  EXPECT_EQ(v, l);  // one closed loop: as many vertices as edges
  for (const auto& e : edges) {
    EXPECT_GE(e.first, 1);
    EXPECT_LE(e.second, static_cast<long>(v));
  }
}

TEST(CliSilhouette, BadUsageWritesNothing) {
  const std::string dir = temp_dir("cli_silhouette_bad");
  const std::string open = write_file(dir, "open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n");
  const std::vector<silclip_test::UsageCase> cases = {
      {"silhouette " + open + " --views 10", "pass --close-holes"},
      {"silhouette", "exactly one MODEL"},
      {"silhouette builtin:sphere --views 0", "--views"},
      {"silhouette builtin:sphere --views many", "--views"},
      {"silhouette builtin:sphere --eye 1,2 -o " + dir + "/a.obj", "three numbers"},
      {"silhouette builtin:sphere --eye 1,2,nan -o " + dir + "/a.obj", "finite"},
      {"silhouette builtin:sphere --eye 1,2,3", "-o EDGES.obj"},
      {"silhouette builtin:sphere -o " + dir + "/a.obj", "needs --eye"},
      {"silhouette builtin:sphere --eye 0,0,5 -o " + dir + "/a.ply", ".obj polylines"},
      {"silhouette builtin:sphere --eye 0,0,5 -o " + dir + "/missing/a.obj", "does not exist"},
      {"silhouette builtin:sphere --cone-estimate exact", "support or merged"},
      {"silhouette builtin:sphere --edge-cost 0", "--edge-cost"},
      {"silhouette builtin:sphere --edge-cost nan", "--edge-cost"},
      {"silhouette builtin:sphere --compare-edge-cost -1", "--compare-edge-cost"},
      {"silhouette builtin:sphere --eye 0,0,5 -o " + dir + "/a.obj --compare-edge-cost 3", "not --eye"},
      {"silhouette builtin:sphere --eye 0,0,5 -o " + dir + "/a.obj --seed 3", "--seed is for --views K"},
      {"silhouette builtin:sphere --frobnicate", "--frobnicate"},
  };
  silclip_test::expect_one_line_errors(cases);
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.obj"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.ply"));
}

// --close-up F: random close-ups measured culled against the whole silhouette in one run, the
// culled set checked against brute force's edges in the frustum on every view.
TEST(CliSilhouette, CloseUpsAreExactAndSeeAPartOfTheSilhouette) {
  const auto r = run_silclip("silhouette builtin:sphere --close-up 0.1 --views 300 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("close_up")) << r.out;
  const auto& c = j["close_up"];
  for (const char* k : {"fraction", "fov_y_deg_median", "culled_ns_per_view", "whole_ns_per_view", "time_ratio",
                        "silhouette_edges_avg", "whole_silhouette_edges_avg", "tested_edges_avg", "whole_tested_edges_avg",
                        "tested_nodes_avg", "whole_tested_nodes_avg", "culled_nodes_avg", "mismatched_views"})
    EXPECT_TRUE(c.contains(k)) << k;
  EXPECT_EQ(j["views"], 300);
  EXPECT_EQ(c["mismatched_views"], 0);
  EXPECT_DOUBLE_EQ(c["fraction"].get<double>(), 0.1);
  EXPECT_GT(c["silhouette_edges_avg"].get<double>(), 0);
  EXPECT_LT(c["silhouette_edges_avg"].get<double>(), c["whole_silhouette_edges_avg"].get<double>());
  EXPECT_LT(c["tested_edges_avg"].get<double>(), c["whole_tested_edges_avg"].get<double>());
  EXPECT_GT(c["culled_nodes_avg"].get<double>(), 0);
  // At 3R the fov for a tenth of the sphere's cross-section at the target is narrow.
  EXPECT_GT(c["fov_y_deg_median"].get<double>(), 3);
  EXPECT_LT(c["fov_y_deg_median"].get<double>(), 15);
  // A frustum holding the whole cross-section sees more of the silhouette than a tenth does.
  const auto all = nlohmann::json::parse(run_silclip("silhouette builtin:sphere --close-up 1 --views 300 --json").out);
  EXPECT_EQ(all["close_up"]["mismatched_views"], 0);
  EXPECT_GT(all["close_up"]["silhouette_edges_avg"].get<double>(), c["silhouette_edges_avg"].get<double>());
}

TEST(CliSilhouette, BadCloseUpsAreRefusedWithOneLine) {
  const std::vector<silclip_test::UsageCase> cases = {
      {"silhouette builtin:sphere --close-up 0", "--close-up F is the fraction"},
      {"silhouette builtin:sphere --close-up -0.25", "--close-up F is the fraction"},
      {"silhouette builtin:sphere --close-up 1.5", "--close-up F is the fraction"},
      {"silhouette builtin:sphere --close-up nan", "--close-up expects a number"},
      {"silhouette builtin:sphere --close-up inf", "--close-up expects a number"},
      {"silhouette builtin:sphere --close-up tenth", "--close-up expects a number"},
      {"silhouette builtin:sphere --close-up 0.1 --orbit", "--orbit is not for --close-up"},
      {"silhouette builtin:sphere --close-up 0.1 --adversarial 5", "--adversarial is not for --close-up"},
  };
  silclip_test::expect_one_line_errors(cases);
}
