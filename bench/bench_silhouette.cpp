// silclip — Google Benchmark of per-view silhouette extraction (paper §5): the forest, brute
// force and flat clusters on the same views. The model is $SILCLIP_BENCH_MODEL (a file or
// builtin:…, default builtin:holes3); hole closing is applied when it has holes.
//   build/bin/silclip_bench --benchmark_filter=Silhouette --benchmark_repetitions=5
// (SilhouetteForestDepthFirst / SilhouetteForestWavefront: the forest's two walks on one build.)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include "mesh/load_mesh.h"
#include "silhouette/brute_force.h"
#include "silhouette/flat_clusters.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/random_views.h"

namespace {

using namespace silclip;

struct Scene {
  SilhouetteMesh mesh;
  FlatForest forest, clusters;
  std::unique_ptr<BruteForceSilhouette> brute;
  std::vector<float> eyes;  // local, 3 per view
  std::vector<std::uint64_t> out;
};

Scene& scene() {
  static Scene s = [] {
    Scene sc;
    const char* env = std::getenv("SILCLIP_BENCH_MODEL");
    LoadOptions lo;
    lo.close_holes = true;
    lo.require_closed = true;
    const LoadedMesh lm = load_mesh(env && *env ? env : "builtin:holes3", lo);
    sc.mesh = make_silhouette_mesh(lm.mesh);
    sc.forest = flatten_forest(sc.mesh, build_silhouette_forest(sc.mesh));
    sc.clusters = flatten_forest(sc.mesh, build_flat_clusters(sc.mesh));
    sc.brute = std::make_unique<BruteForceSilhouette>(sc.mesh);
    const std::vector<double> eyes = random_view_eyes(sc.mesh.centre, sc.mesh.radius, std::getenv("SILCLIP_BENCH_VIEWS") ? std::atoi(std::getenv("SILCLIP_BENCH_VIEWS")) : 256, 1);
    sc.eyes.resize(eyes.size());
    for (std::size_t i = 0; i < eyes.size() / 3; ++i) eye_to_local(sc.mesh, &eyes[3 * i], &sc.eyes[3 * i]);
    sc.out.resize(sc.mesh.edge_count() + 1);
    return sc;
  }();
  return s;
}

template <typename F>
void run_views(benchmark::State& state, F&& extract) {
  Scene& s = scene();
  const std::size_t views = s.eyes.size() / 3;
  std::size_t i = 0, edges = 0;
  for (auto _ : state) {
    edges += extract(s, &s.eyes[3 * (i % views)]);
    ++i;
  }
  state.counters["silhouette_edges"] = benchmark::Counter(static_cast<double>(edges) / static_cast<double>(i));
}

void BM_SilhouetteForest(benchmark::State& state) {
  run_views(state, [](Scene& s, const float* e) { return extract_silhouette(s.forest, e, s.out.data()); });
}
void BM_SilhouetteBruteForce(benchmark::State& state) {
  run_views(state, [](Scene& s, const float* e) { return s.brute->extract(e, s.out.data()); });
}
void BM_SilhouetteBruteForcePerEdge(benchmark::State& state) {
  run_views(state, [](Scene& s, const float* e) { return s.brute->extract_per_edge(e, s.out.data()); });
}
void BM_SilhouetteFlatClusters(benchmark::State& state) {
  run_views(state, [](Scene& s, const float* e) { return extract_silhouette(s.clusters, e, s.out.data()); });
}

// The forest's two walks by themselves (BM_SilhouetteForest takes the one extract_silhouette
// chooses by the stream's size): the depth-first stream walk and the breadth-first wavefront.
void BM_SilhouetteForestDepthFirst(benchmark::State& state) {
  run_views(state, [](Scene& s, const float* e) { return extract_silhouette_depth_first(s.forest, e, s.out.data()); });
}
void BM_SilhouetteForestWavefront(benchmark::State& state) {
  run_views(state, [](Scene& s, const float* e) { return extract_silhouette_wavefront(s.forest, e, s.out.data()); });
}

// The forest build itself (one build an iteration) on one thread and on all cores: the same
// forest either way (ForestBuildOptions::threads); the leaves and the first candidates are what
// the cores share.
void BM_ForestBuild(benchmark::State& state) {
  Scene& s = scene();
  ForestBuildOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  std::size_t nodes = 0;
  for (auto _ : state) {
    const SilhouetteForest f = build_silhouette_forest(s.mesh, o);
    nodes = f.node_edges.size();
    benchmark::DoNotOptimize(nodes);
  }
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["edges"] = static_cast<double>(s.mesh.edge_count());
}

BENCHMARK(BM_SilhouetteForest)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SilhouetteForestDepthFirst)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SilhouetteForestWavefront)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SilhouetteBruteForce)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SilhouetteBruteForcePerEdge)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SilhouetteFlatClusters)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForestBuild)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
