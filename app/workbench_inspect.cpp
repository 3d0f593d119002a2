#include "workbench_inspect.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geom/face_bvh.h"
#include "geom/parallel_for.h"
#include "geom/winding_number.h"
#include "mesh/mesh_measures.h"

namespace silclip {
namespace {

// Distance from each of `count` points to the nearest point of `mesh`.
void distances_to(const RawMesh& mesh, const double* points, std::size_t count, float* out, const CancelFlag* cancel) {
  FaceBvh bvh;
  FaceBvhOptions bo;
  bo.cancel = cancel;
  bvh.build(mesh.positions.data(), mesh.triangles.data(), mesh.face_count(), bo);
  ParallelOptions po;
  po.chunk = 256;
  po.cancel = cancel;
  parallel_for(count, po, [&](std::size_t i) {
    const FaceBvh::Closest c = bvh.closest(points + 3 * i, mesh.positions.data(), mesh.triangles.data());
    out[i] = static_cast<float>(std::sqrt(c.distance2));
  });
}

}  // namespace

std::string HullInspection::summary() const {
  char buf[320];
  const double d = diagonal > 0 ? 100.0 / diagonal : 0.0;
  std::snprintf(buf, sizeof buf,
                "%zu original vertices on the wrong side in %zu regions (deepest %.3g, %.2f %% of the diagonal); "
                "hull to original max %.3g (%.2f %%), original to hull max %.3g (%.2f %%); volume %.4f x",
                wrong_vertices, regions.size(), wrong_side_max, wrong_side_max * d, hull_to_original_max,
                hull_to_original_max * d, original_to_hull_max, original_to_hull_max * d, volume_ratio);
  return buf;
}

HullInspection inspect_hull(const RawMesh& original, const RawMesh& hull, bool outer, const CancelFlag* cancel,
                            JobProgress* progress) {
  HullInspection r;
  r.outer = outer;
  const std::size_t nv = original.vertex_count(), hv = hull.vertex_count();
  const BoundingBox box = bounding_box(original);
  r.diagonal = box.diagonal();
  const double ov = signed_volume(original);
  r.volume_ratio = ov != 0 ? signed_volume(hull) / ov : 0.0;

  // Sides of the original's vertices against the hull.
  if (progress) progress->set(0.05, "winding numbers of the hull at the original's vertices");
  std::vector<double> w(nv);
  WindingNumberOptions wo;
  wo.cancel = cancel;
  winding_numbers(hull.positions.data(), hull.triangles.data(), hull.face_count(), original.positions.data(), nv, w.data(),
                  nullptr, wo);
  r.wrong_side.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const bool inside = w[v] >= 0.5;
    r.wrong_side[v] = outer ? !inside : inside;
    r.wrong_vertices += r.wrong_side[v];
  }
  if (progress) progress->set(0.3, "distances of the original to the hull");
  r.original_distance.resize(nv);
  distances_to(hull, original.positions.data(), nv, r.original_distance.data(), cancel);
  if (progress) progress->set(0.6, "distances of the hull to the original");
  r.hull_gap.resize(hv);
  distances_to(original, hull.positions.data(), hv, r.hull_gap.data(), cancel);
  // The hull's vertices inside the original (outer) or outside it (inner) are on the wrong side.
  std::vector<double> wh(hv);
  winding_numbers(original.positions.data(), original.triangles.data(), original.face_count(), hull.positions.data(), hv,
                  wh.data(), nullptr, wo);
  for (std::size_t v = 0; v < hv; ++v) {
    const bool inside = wh[v] >= 0.5;
    const bool wrong = outer ? inside : !inside;
    if (wrong && r.hull_gap[v] > 0) r.hull_gap[v] = -r.hull_gap[v];
    r.hull_to_original_max = std::max(r.hull_to_original_max, static_cast<double>(std::fabs(r.hull_gap[v])));
    r.hull_to_original_mean += std::fabs(r.hull_gap[v]);
  }
  if (hv) r.hull_to_original_mean /= static_cast<double>(hv);
  for (std::size_t v = 0; v < nv; ++v) {
    r.original_to_hull_max = std::max(r.original_to_hull_max, static_cast<double>(r.original_distance[v]));
    r.original_to_hull_mean += r.original_distance[v];
    if (r.wrong_side[v]) r.wrong_side_max = std::max(r.wrong_side_max, static_cast<double>(r.original_distance[v]));
  }
  if (nv) r.original_to_hull_mean /= static_cast<double>(nv);
  throw_if_cancelled(cancel);

  // Regions: connected wrong-side vertices (union-find over the original's edges).
  if (progress) progress->set(0.9, "violation regions");
  std::vector<std::uint32_t> parent(nv);
  for (std::size_t v = 0; v < nv; ++v) parent[v] = static_cast<std::uint32_t>(v);
  auto find = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<double> corner_area(nv, 0.0);
  const std::size_t nf = original.face_count();
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t* t = &original.triangles[3 * f];
    const double* a = &original.positions[3 * t[0]];
    const double* b = &original.positions[3 * t[1]];
    const double* c = &original.positions[3 * t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, q[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double x = u[1] * q[2] - u[2] * q[1], y = u[2] * q[0] - u[0] * q[2], z = u[0] * q[1] - u[1] * q[0];
    const double area3 = 0.5 * std::sqrt(x * x + y * y + z * z) / 3.0;
    for (int k = 0; k < 3; ++k) {
      corner_area[t[k]] += area3;
      const std::uint32_t p = t[k], n = t[(k + 1) % 3];
      if (r.wrong_side[p] && r.wrong_side[n]) {
        const std::uint32_t rp = find(p), rn = find(n);
        if (rp != rn) parent[std::max(rp, rn)] = std::min(rp, rn);
      }
    }
  }
  std::vector<int> region_of(nv, -1);
  for (std::size_t v = 0; v < nv; ++v) {
    if (!r.wrong_side[v]) continue;
    const std::uint32_t root = find(static_cast<std::uint32_t>(v));
    if (region_of[root] < 0) {
      region_of[root] = static_cast<int>(r.regions.size());
      InspectionRegion g;
      for (int k = 0; k < 3; ++k) g.lo[k] = g.hi[k] = original.positions[3 * v + k];
      r.regions.push_back(g);
    }
    InspectionRegion& g = r.regions[static_cast<std::size_t>(region_of[root])];
    ++g.vertices;
    g.area += corner_area[v];
    const double* p = &original.positions[3 * v];
    for (int k = 0; k < 3; ++k) g.lo[k] = std::min(g.lo[k], p[k]), g.hi[k] = std::max(g.hi[k], p[k]);
    if (g.vertices == 1 || r.original_distance[v] > g.excursion) {
      g.excursion = r.original_distance[v];
      for (int k = 0; k < 3; ++k) g.point[k] = p[k];
    }
  }
  std::stable_sort(r.regions.begin(), r.regions.end(),
                   [](const InspectionRegion& a, const InspectionRegion& b) { return a.area > b.area; });
  if (progress) progress->set(1.0);
  return r;
}

}  // namespace silclip
