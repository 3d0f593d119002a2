// silclip — Google Benchmark of the ladder of silhouette levels (silhouette/silhouette_levels.h):
// per level of one progressive hull (face ratio 1/2, as far as the outer sequence built to 256
// faces goes), the time of its deviation bound against the original (hull/deviation_bound.h,
// tolerance 0.05, all cores) and of its forest (make_silhouette_mesh, build_silhouette_forest,
// flatten_forest), with its faces, deviation as a fraction of the bounding radius R and forest
// bytes as counters; level 0 is the original's own forest. The model is $SILCLIP_LEVELS_MODEL
// (a file or builtin:…, default builtin:holes3); holes are closed.
//   build/bin/silclip_bench --benchmark_filter=SilhouetteLevel --benchmark_repetitions=5
// Arguments past the ladder's last level report an error row saying how many levels it has.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "hull/deviation_bound.h"
#include "hull/one_sided_distance.h"
#include "hull/progressive_hull.h"
#include "mesh/load_mesh.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/silhouette_levels.h"
#include "silhouette/silhouette_mesh.h"

namespace {

using namespace silclip;

struct LadderScene {
  RawMesh original;
  SilhouetteLadder ladder;
  std::unique_ptr<SurfaceDistance> to_original;
  std::size_t original_forest_bytes = 0;
};

LadderScene& ladder_scene() {
  static LadderScene s = [] {
    LadderScene sc;
    const char* env = std::getenv("SILCLIP_LEVELS_MODEL");
    LoadOptions lo;
    lo.close_holes = true;
    lo.require_closed = true;
    sc.original = load_mesh(env && *env ? env : "builtin:holes3", lo).mesh;
    HullOptions ho;
    ho.target_faces = 256;
    ProgressiveHull hull = ProgressiveHull::build(sc.original, ho);
    sc.ladder = build_silhouette_ladder(sc.original, hull, SilhouetteLadderOptions{});
    sc.to_original = std::make_unique<SurfaceDistance>(sc.original, 0, nullptr);
    const SilhouetteMesh m = make_silhouette_mesh(sc.original);
    sc.original_forest_bytes = flatten_forest(m, build_silhouette_forest(m)).bytes();
    return sc;
  }();
  return s;
}

// The level for this row, or null after reporting why there is none.
const SilhouetteLevel* level_of(benchmark::State& state) {
  const LadderScene& s = ladder_scene();
  const std::size_t k = static_cast<std::size_t>(state.range(0));
  if (k >= s.ladder.levels.size()) {
    state.SkipWithError(("the ladder has " + std::to_string(s.ladder.levels.size()) + " levels").c_str());
    return nullptr;
  }
  return &s.ladder.levels[k];
}

void set_counters(benchmark::State& state, const SilhouetteLevel& level, std::size_t forest_bytes) {
  const LadderScene& s = ladder_scene();
  state.counters["faces"] = static_cast<double>(level.faces);
  state.counters["deviation_over_R"] = level.deviation / s.ladder.radius;
  state.counters["forest_bytes"] = static_cast<double>(forest_bytes);
  state.counters["ladder_forest_bytes"] = static_cast<double>(s.ladder.forest_bytes());
  state.counters["original_forest_bytes"] = static_cast<double>(s.original_forest_bytes);
}

void BM_SilhouetteLevelDeviationBound(benchmark::State& state) {
  const SilhouetteLevel* level = level_of(state);
  if (!level) return;
  if (state.range(0) == 0) {
    state.SkipWithError("level 0 is the original: deviation 0");
    return;
  }
  DeviationBound b;
  for (auto _ : state) {
    b = deviation_bound(level->mesh, *ladder_scene().to_original, 0.05, 0, nullptr);
    benchmark::DoNotOptimize(b.upper);
  }
  set_counters(state, *level, level->forest.bytes());
  state.counters["cells"] = static_cast<double>(b.cells);
}

void BM_SilhouetteLevelForest(benchmark::State& state) {
  const SilhouetteLevel* level = level_of(state);
  if (!level) return;
  const RawMesh& mesh = state.range(0) == 0 ? ladder_scene().original : level->mesh;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const SilhouetteMesh m = make_silhouette_mesh(mesh);
    const FlatForest f = flatten_forest(m, build_silhouette_forest(m));
    bytes = f.bytes();
    benchmark::DoNotOptimize(bytes);
  }
  set_counters(state, *level, bytes);
}

BENCHMARK(BM_SilhouetteLevelDeviationBound)->DenseRange(1, 10)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SilhouetteLevelForest)->DenseRange(0, 10)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
