// silclip — Google Benchmark of the viewer's pick (geom/surface_pick.h): one click as the
// Viewport panel makes it, on builtin:sphere?level=8 (1,310,720 faces) framed in a 1280x800
// picture — the ray through a pixel against the original, the same ray against a hull (here
// the 1,280-face level-3 sphere scaled by 1.05, which encloses it), the hit's nearest corner
// and edge, the hit's distance to the other surface — and, apart, the forest node lookup of
// an edge (silhouette/forest_edge_owner.h) on the level-6 sphere's forest. The pixels are
// drawn uniformly in the sphere's disc (every ray hits) from a fixed seed.
//   build/bin/silclip_bench --benchmark_filter=Pick --benchmark_repetitions=5
// The indexes are built once, before the first iteration (their build time is printed).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "geom/splitmix64.h"
#include "geom/surface_pick.h"
#include "mesh/builtin_models.h"
#include "render/orbit_camera.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_edge_owner.h"

namespace {

using namespace silclip;

// Each face into four, the midpoints on the unit sphere (corners not shared: picking needs none).
RawMesh split_on_sphere(const RawMesh& m) {
  RawMesh out;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    glm::dvec3 c[6];
    for (int k = 0; k < 3; ++k) {
      const double* p = &m.positions[3 * std::size_t{m.triangles[3 * f + k]}];
      c[k] = {p[0], p[1], p[2]};
    }
    for (int k = 0; k < 3; ++k) c[3 + k] = glm::normalize(c[k] + c[(k + 1) % 3]);
    const auto base = static_cast<std::uint32_t>(out.positions.size() / 3);
    for (const glm::dvec3& q : c) out.positions.insert(out.positions.end(), {q.x, q.y, q.z});
    const std::uint32_t t[12] = {0, 3, 5, 3, 1, 4, 5, 4, 2, 3, 4, 5};
    for (std::uint32_t i : t) out.triangles.push_back(base + i);
  }
  return out;
}

struct PickScene {
  std::unique_ptr<SurfacePicker> original, hull;
  OrbitCamera cam;
  double width = 1280, height = 800;
  PickScene() {
    const RawMesh m = split_on_sphere(make_builtin_model("builtin:sphere?level=7"));
    RawMesh h = make_builtin_model("builtin:sphere?level=3");
    for (double& x : h.positions) x *= 1.05;
    const auto t0 = std::chrono::steady_clock::now();
    original = std::make_unique<SurfacePicker>(m.positions, m.triangles);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "picking index of %zu faces built in %.3f s\n", m.face_count(), s);
    hull = std::make_unique<SurfacePicker>(h.positions, h.triangles);
    reset_camera(cam, {-0.62, -0.62, -0.62}, {0.62, 0.62, 0.62}, width / height);
  }
};

PickScene& scene() {
  static PickScene s;
  return s;
}

void BM_PickOnAMillionFaces(benchmark::State& state) {
  PickScene& s = scene();
  std::uint64_t rng = 7;
  // The sphere's disc on screen: about a third of the picture's height about its centre.
  const glm::dmat4 pv = projection_matrix(s.cam, s.width / s.height) * view_matrix(s.cam);
  const glm::dvec4 c = pv * glm::dvec4(0, 0, 0, 1);
  const double cx = (c.x / c.w + 1) * 0.5 * s.width, cy = (1 - c.y / c.w) * 0.5 * s.height;
  const double reach = 0.25 * s.height;
  std::size_t hits = 0;
  for (auto _ : state) {
    const double x = cx + reach * (2 * splitmix64_uniform01(rng) - 1), y = cy + reach * (2 * splitmix64_uniform01(rng) - 1);
    glm::dvec3 o, d;
    pixel_ray(s.cam, s.width, s.height, x, y, &o, &d);
    const double od[3] = {o.x, o.y, o.z}, dd[3] = {d.x, d.y, d.z};
    const SurfaceHit ho = s.original->cast(od, dd);
    const SurfaceHit hh = s.hull->cast(od, dd);
    if (hh.hit()) {
      const FaceFeatures f = s.hull->features(hh.face, hh.point);
      double q[3];
      std::uint32_t face = 0;
      const double dist = s.original->distance(hh.point, q, &face);
      const FaceFeatures of = s.original->features(face, q);
      benchmark::DoNotOptimize(f);
      benchmark::DoNotOptimize(of);
      benchmark::DoNotOptimize(dist);
    }
    hits += ho.hit();
    benchmark::DoNotOptimize(ho);
  }
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PickOnAMillionFaces)->Unit(benchmark::kMicrosecond);

void BM_PickForestNodeOfAnEdge(benchmark::State& state) {
  static const RawMesh m = make_builtin_model("builtin:sphere?level=6");
  static const SilhouetteMesh sm = make_silhouette_mesh(m);
  static const FlatForest forest = flatten_forest(sm, build_silhouette_forest(sm));
  static const ForestEdgeOwner owner(forest);
  std::uint64_t rng = 11;
  for (auto _ : state) {
    const std::size_t e = static_cast<std::size_t>(splitmix64_uniform01(rng) * static_cast<double>(sm.edge_count()));
    benchmark::DoNotOptimize(owner.node_of(sm.edge_vertices[2 * e], sm.edge_vertices[2 * e + 1]));
  }
}
BENCHMARK(BM_PickForestNodeOfAnEdge)->Unit(benchmark::kMicrosecond);

}  // namespace
