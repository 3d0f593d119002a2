// silclip — timing extractors over random views and checking them against brute force: what
// `silclip silhouette` and `silclip bench` (the paper's Table 2) both measure.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "silhouette/brute_force.h"
#include "silhouette/flat_forest.h"

namespace silclip {

double median(std::vector<double> v);

// Per-view timings and counters of one extractor over a list of eyes.
struct Run {
  std::vector<double> ns;
  double silhouette = 0, tested_edges = 0, tested_nodes = 0;
};

using Extractor = std::function<std::size_t(const float*, std::uint64_t*, ExtractionStats*)>;

// The views in blocks of 64: every extractor on block 1's views, then every extractor on
// block 2's, and so on. On a shared machine whose speed drifts (by 40 % within minutes here),
// each extractor is timed under the same conditions, block by block, so the ratios of the
// medians do not depend on when each happened to run; within a block an extractor runs view
// after view, as a viewer does, so one extractor's data streaming through the caches does not
// stand in the other's way at every view (that costs the forest 2 to 3x on the large models:
// docs/benchmarks.md).
// buffer: room for every edge. Returns one Run per extractor, in their order.
std::vector<Run> time_views(const SilhouetteMesh& sm, const std::vector<double>& eyes, std::uint64_t* buffer,
                            const std::vector<Extractor>& extractors);

// Table 2's fields from the forest's run and brute force's (the same in `silhouette` and `bench`):
// silhouette_edges_avg, tested_edges_avg, tested_nodes_avg, tested_per_silhouette_edge,
// tree_ns_per_view, brute_ns_per_view (medians) and speedup.
void put_table2_fields(nlohmann::ordered_json& j, const Run& tree, const Run& brute);

// Views on which the forest (or the flat clusters) return a different set than brute force.
std::size_t count_mismatches(const SilhouetteMesh& sm, const std::vector<double>& eyes, const FlatForest& forest,
                             BruteForceSilhouette& brute);

}  // namespace silclip
