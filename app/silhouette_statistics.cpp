// silclip — timing extractors and counting mismatches (see silhouette_statistics.h).
#include "silhouette_statistics.h"

#include <algorithm>
#include <chrono>

namespace silclip {

namespace {
using Clock = std::chrono::steady_clock;
constexpr std::size_t kBlock = 64;  // views per turn (silhouette_statistics.h)
}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

std::vector<Run> time_views(const SilhouetteMesh& sm, const std::vector<double>& eyes, std::uint64_t* buffer,
                            const std::vector<Extractor>& extractors) {
  std::vector<Run> runs(extractors.size());
  const std::size_t k = eyes.size() / 3;
  std::vector<float> local(3 * k);
  for (std::size_t i = 0; i < k; ++i) eye_to_local(sm, &eyes[3 * i], &local[3 * i]);
  for (Run& r : runs) r.ns.reserve(k);
  for (std::size_t begin = 0; begin < k; begin += kBlock)
    for (std::size_t x = 0; x < extractors.size(); ++x)
      for (std::size_t i = begin; i < std::min(k, begin + kBlock); ++i) {
        ExtractionStats st;
        const auto t = Clock::now();
        extractors[x](&local[3 * i], buffer, &st);
        runs[x].ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t).count());
        runs[x].silhouette += static_cast<double>(st.silhouette_edges);
        runs[x].tested_edges += static_cast<double>(st.tested_edges);
        runs[x].tested_nodes += static_cast<double>(st.tested_nodes);
      }
  if (k)
    for (Run& r : runs) r.silhouette /= k, r.tested_edges /= k, r.tested_nodes /= k;
  return runs;
}

std::size_t count_mismatches(const SilhouetteMesh& sm, const std::vector<double>& eyes, const FlatForest& forest,
                             BruteForceSilhouette& brute) {
  const std::size_t ne = sm.edge_count();
  std::vector<std::uint64_t> a(ne + 1), b(ne + 1);
  std::size_t bad = 0;
  for (std::size_t i = 0; i < eyes.size() / 3; ++i) {
    float e[3];
    eye_to_local(sm, &eyes[3 * i], e);
    const std::size_t na = extract_silhouette(forest, e, a.data());
    const std::size_t nb = brute.extract(e, b.data());
    std::sort(a.begin(), a.begin() + na);
    std::sort(b.begin(), b.begin() + nb);
    bad += na != nb || !std::equal(a.begin(), a.begin() + na, b.begin());
  }
  return bad;
}

void put_table2_fields(nlohmann::ordered_json& j, const Run& tree, const Run& brute) {
  const double tree_ns = median(tree.ns), brute_ns = median(brute.ns);
  j["silhouette_edges_avg"] = tree.silhouette;
  j["tested_edges_avg"] = tree.tested_edges;
  j["tested_nodes_avg"] = tree.tested_nodes;
  j["tested_per_silhouette_edge"] = tree.silhouette > 0 ? tree.tested_edges / tree.silhouette : 0.0;
  j["tree_ns_per_view"] = tree_ns;
  j["brute_ns_per_view"] = brute_ns;
  j["speedup"] = tree_ns > 0 ? brute_ns / tree_ns : 0.0;
}

}  // namespace silclip
