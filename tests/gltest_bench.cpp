// `silclip bench` with its rendering tables under Xvfb (Mesa llvmpipe): Table 1's times, and
// the speed-against-error rows — clipping leaves the outline exact at every hull size while the
// coarse hull alone gets it less wrong the more faces it has.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.h"

TEST(Bench, TablesOneAndTwoAndSpeedAgainstError) {
  const auto r = silclip_test::run_silclip(
      "bench builtin:sphere --views 100 --adversarial 50 --faces 200 --levels 50,100,101,400,99999 --size 192x192 "
      "--frames 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["models"].size(), 1u);
  const auto& m = j["models"][0];
  EXPECT_EQ(m["table2"]["mismatched_views"], 0);
  const auto& t1 = m["table1"];
  EXPECT_EQ(t1["coarse_faces"].get<int>(), 200);
  for (const char* k : {"original_gpu_ms", "extract_cpu_ms", "stencil_ms", "coarse_gpu_ms", "total_ms"})
    EXPECT_GT(t1[k].get<double>(), 0) << k;
  EXPECT_GT(t1["original_over_total"].get<double>(), 0);
  // 99999 is not below the sphere's 5120 faces: left out, with a note. 101 faces is no level
  // (each collapse removes two faces): it lands on the 100-face level, said on stderr, and that
  // level makes one row, not two.
  const auto& rows = m["speed_against_error"];
  ASSERT_EQ(rows.size(), 3u) << rows.dump();
  EXPECT_EQ(rows[0]["faces"].get<int>(), 50);
  EXPECT_EQ(rows[1]["faces"].get<int>(), 100);
  EXPECT_EQ(rows[2]["faces"].get<int>(), 400);
  EXPECT_NE(r.err.find("nearest level to 101 faces has 100"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of the --levels sizes"), std::string::npos) << r.err;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    EXPECT_LE(row["clipped_coverage_error_worst"].get<double>(), 0.5) << row.dump();
    EXPECT_GT(row["coarse_coverage_error"].get<double>(), 2 * row["clipped_coverage_error"].get<double>()) << row.dump();
    EXPECT_GT(row["volume_excess"].get<double>(), 0) << "an outer hull encloses the original";
    EXPECT_GT(row["clipped_ms"].get<double>(), 0);
    if (i > 0) {
      EXPECT_GT(row["faces"].get<int>(), rows[i - 1]["faces"].get<int>());
      EXPECT_LT(row["volume_excess"].get<double>(), rows[i - 1]["volume_excess"].get<double>());
      EXPECT_LT(row["coarse_coverage_error"].get<double>(), rows[i - 1]["coarse_coverage_error"].get<double>());
    }
  }
}
