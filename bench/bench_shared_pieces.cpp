// silclip — Google Benchmark of the work that runs on the library's shared pieces (the face
// hierarchy, the parallel loop): the nesting check of an outer hull against its original
// (paper §3), the self-intersection search, one outer hull built to 500 faces, and the bake of
// that hull's maps (§4). The model is
// $SILCLIP_BENCH_MODEL (a file or builtin:…, default builtin:holes3; holes are closed), its hull
// built once at start-up with $SILCLIP_BENCH_HULL_FACES faces (default 500).
//   SILCLIP_BENCH_MODEL=…/stanford-bunny.obj build/bin/silclip_bench --benchmark_filter='Nesting|SelfIntersections|HullBuild|Bake' --benchmark_repetitions=5
// Written against the library's public headers only, so that the same file measures two builds
// of it (docs/benchmarks.md, "The shared pieces").
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "bake/bake_maps.h"
#include "hull/nesting_check.h"
#include "hull/progressive_hull.h"
#include "mesh/load_mesh.h"
#include "mesh/self_intersections.h"

namespace {

using namespace silclip;

std::size_t hull_faces() {
  const char* env = std::getenv("SILCLIP_BENCH_HULL_FACES");
  return env && *env ? static_cast<std::size_t>(std::atoll(env)) : 500;
}

// The outer sequence alone, down to hull_faces().
HullOptions outer_hull_options() {
  HullOptions ho;
  ho.target_faces = hull_faces();
  ho.outer = true;
  ho.inner = false;
  return ho;
}

struct HullScene {
  RawMesh original, outer;
};

const HullScene& hull_scene() {
  static const HullScene s = [] {
    HullScene sc;
    const char* env = std::getenv("SILCLIP_BENCH_MODEL");
    LoadOptions lo;
    lo.close_holes = true;
    lo.require_closed = true;
    sc.original = load_mesh(env && *env ? env : "builtin:holes3", lo).mesh;
    const HullOptions ho = outer_hull_options();
    ProgressiveHull hull = ProgressiveHull::build(sc.original, ho);
    hull.set_level(hull.level_for_faces(ho.target_faces, false));
    sc.outer = hull.mesh();
    return sc;
  }();
  return s;
}

void BM_NestingCheckOuterHull(benchmark::State& state) {
  const HullScene& s = hull_scene();
  std::size_t outside = 0;
  for (auto _ : state) {
    const NestingReport r = check_enclosure(s.outer, s.original);
    outside += r.points_outside + r.edges_crossing + r.outer_edges_crossing;
  }
  if (outside) state.SkipWithError("the hull does not enclose the original");
  state.counters["hull_faces"] = static_cast<double>(s.outer.face_count());
}

void BM_SelfIntersectionsOfOriginal(benchmark::State& state) {
  const HullScene& s = hull_scene();
  std::size_t pairs = 0;
  for (auto _ : state)
    pairs += find_self_intersections(s.original.positions.data(), s.original.vertex_count(),
                                     s.original.triangles.data(), s.original.face_count())
                 .size();
  benchmark::DoNotOptimize(pairs);
}

void BM_HullBuildOuter(benchmark::State& state) {
  const HullScene& s = hull_scene();
  for (auto _ : state) {
    const HullOptions ho = outer_hull_options();
    ProgressiveHull hull = ProgressiveHull::build(s.original, ho);
    benchmark::DoNotOptimize(hull.outer_stats().collapses);
  }
}

void BM_BakeMapsOfOuterHull(benchmark::State& state) {
  const HullScene& s = hull_scene();
  for (auto _ : state) {
    const BakeResult r = bake_maps(s.original, s.outer, BakeOptions{});
    benchmark::DoNotOptimize(r.normal_map.data());
  }
}

BENCHMARK(BM_NestingCheckOuterHull)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfIntersectionsOfOriginal)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HullBuildOuter)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_BakeMapsOfOuterHull)->Unit(benchmark::kMillisecond);

}  // namespace
