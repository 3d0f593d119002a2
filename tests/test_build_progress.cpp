// The builders' progress (HullOptions::progress, ForestBuildOptions::progress): what the
// application's menu bar shows while a large model's hulls and forest take a minute. Each report
// is a fraction in [0, 1], never smaller than the one before, the last one 1, and there are many
// of them between the ends (finer than one per phase).
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "hull/progressive_hull.h"
#include "mesh/builtin_models.h"
#include "silhouette/forest_builder.h"
#include "silhouette/silhouette_mesh.h"

using namespace silclip;

namespace {

// Every report in [0, 1], none below the one before; the count of distinct values strictly
// between 0 and 1.
std::size_t check_reports(const std::vector<double>& reports) {
  std::set<double> inside;
  double last = 0.0;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    EXPECT_GE(reports[i], 0.0) << "report " << i;
    EXPECT_LE(reports[i], 1.0) << "report " << i;
    EXPECT_GE(reports[i], last) << "report " << i << " went back";
    last = reports[i];
    if (reports[i] > 0.0 && reports[i] < 1.0) inside.insert(reports[i]);
  }
  return inside.size();
}

}  // namespace

TEST(BuildProgress, TheHullBuilderReportsCollapsesDoneOverCollapsesExpected) {
  const RawMesh sphere = make_builtin_model("builtin:sphere?level=4");  // 5120 faces
  HullOptions o;
  o.target_faces = 200;
  o.outer = o.inner = true;
  std::vector<double> reports;
  o.progress = [&](double f) { reports.push_back(f); };
  const ProgressiveHull h = ProgressiveHull::build(sphere, o);
  ASSERT_FALSE(reports.empty());
  EXPECT_DOUBLE_EQ(reports.back(), 1.0);
  // About 2460 collapses a direction, a report every 256 steps: several per direction.
  EXPECT_GE(check_reports(reports), 10u);
  // The outer direction is the first half: a report near 0.5 when it is done.
  bool near_half = false;
  for (double f : reports) near_half = near_half || (f > 0.4 && f < 0.6);
  EXPECT_TRUE(near_half);
  EXPECT_GT(h.max_level(), 0);
}

TEST(BuildProgress, TheForestBuilderReportsItsStagesAndJoins) {
  const SilhouetteMesh mesh = make_silhouette_mesh(make_builtin_model("builtin:sphere?level=4"));
  ForestBuildOptions o;
  std::vector<double> reports;
  o.progress = [&](double f) { reports.push_back(f); };
  const SilhouetteForest f = build_silhouette_forest(mesh, o);
  ASSERT_FALSE(reports.empty());
  EXPECT_DOUBLE_EQ(reports.back(), 1.0);
  EXPECT_GE(check_reports(reports), 5u);
  EXPECT_FALSE(f.node_edges.empty());
}
