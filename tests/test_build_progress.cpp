// The builders' progress (HullOptions::progress, ForestBuildOptions::progress) and the bake's and
// the nesting check's (BakeOptions::progress, NestingOptions::progress): what the application's
// menu bar shows while a large model's hulls and forest take a minute. Each report is a fraction
// in [0, 1], never smaller than the one before, the last one 1; the builders' come in many
// steps between the ends (finer than one per phase), the bake's and the check's one per stage.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "bake/bake_maps.h"
#include "hull/nesting_check.h"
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

TEST(BuildProgress, TheBakeAndTheNestingCheckReportTheirStages) {
  const RawMesh sphere = make_builtin_model("builtin:sphere?level=3");
  HullOptions ho;
  ho.target_faces = 200;
  ProgressiveHull h = ProgressiveHull::build(sphere, ho);
  h.set_level(h.max_level());
  const RawMesh hull = h.mesh();

  BakeOptions bo;
  bo.texels_per_face = 128;
  std::vector<double> bake_reports;
  bo.progress = [&](double f) { bake_reports.push_back(f); };
  const BakeResult b = bake_maps(sphere, hull, bo);
  EXPECT_EQ(check_reports(bake_reports), 4u) << "points, sampler, sampling, attributes";
  ASSERT_FALSE(bake_reports.empty());
  EXPECT_DOUBLE_EQ(bake_reports.back(), 1.0);
  EXPECT_GT(b.inside_texels, 0u);

  NestingOptions no;
  std::vector<double> check_reports_seen;
  no.progress = [&](double f) { check_reports_seen.push_back(f); };
  const NestingReport r = check_enclosure(hull, sphere, no);
  EXPECT_EQ(check_reports(check_reports_seen), 3u) << "hierarchy, points, inner edges";
  ASSERT_FALSE(check_reports_seen.empty());
  EXPECT_DOUBLE_EQ(check_reports_seen.back(), 1.0);
  EXPECT_TRUE(r.nested()) << r.message();
}
