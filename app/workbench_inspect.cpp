#include "workbench_inspect.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geom/face_bvh.h"
#include "geom/parallel_for.h"
#include "geom/winding_number.h"
#include "hull/nesting_inspection.h"

namespace silclip {

std::string HullInspection::summary() const {
  char buf[400];
  const double d = diagonal > 0 ? 100.0 / diagonal : 0.0;
  std::snprintf(buf, sizeof buf,
                "%s: %zu original vertices on the wrong side in %zu regions (deepest %.3g, %.2f %% of the diagonal); "
                "hull to original max %.3g (%.2f %%), mean %.3g; original to hull max %.3g (%.2f %%); volume %.4f x; "
                "%zu self-intersecting face pairs",
                nested ? "nested" : "NOT nested", wrong_vertices, regions.size(), wrong_side_max, wrong_side_max * d,
                hull_to_original_max, hull_to_original_max * d, hull_to_original_mean, original_to_hull_max,
                original_to_hull_max * d, volume_ratio, self_intersections);
  return buf;
}

HullInspection inspect_hull(const RawMesh& original, const RawMesh& hull, bool outer, const CancelFlag* cancel,
                            JobProgress* progress) {
  if (progress) progress->set(0.0, "inspecting the nesting: the check, the sides, the regions, the distances");
  InspectionOptions io;
  io.cancel = cancel;
  const NestingInspection ins = inspect_nesting(original, hull, outer ? HullSide::kOuter : HullSide::kInner, io);
  if (progress) progress->set(0.95, "the regions' boxes");
  HullInspection r;
  r.outer = outer;
  r.nested = ins.nested();
  r.self_intersections = ins.self_intersections;
  r.diagonal = ins.diagonal;
  r.volume_ratio = ins.volume_ratio;
  r.wrong_side = ins.original_wrong_side;
  r.wrong_vertices = ins.vertices_wrong_side;
  r.original_distance.assign(ins.original_vertex_distance.begin(), ins.original_vertex_distance.end());
  r.hull_gap.resize(hull.vertex_count());
  for (std::size_t v = 0; v < r.hull_gap.size(); ++v) {
    const double d = v < ins.hull_vertex_distance.size() ? ins.hull_vertex_distance[v] : 0.0;
    const bool wrong = v < ins.hull_wrong_side.size() && ins.hull_wrong_side[v];
    r.hull_gap[v] = static_cast<float>(wrong ? -d : d);
  }
  r.hull_to_original_max = ins.max_gap;
  r.hull_to_original_mean = ins.mean_gap;
  for (double d : ins.original_vertex_distance) r.original_to_hull_max = std::max(r.original_to_hull_max, d);
  double sum = 0;
  for (double d : ins.original_vertex_distance) sum += d;
  r.original_to_hull_mean = ins.original_vertex_distance.empty() ? 0.0 : sum / static_cast<double>(ins.original_vertex_distance.size());
  r.wrong_side_max = ins.max_excursion;
  std::vector<std::uint32_t> mark(original.vertex_count(), 0);
  std::uint32_t stamp = 0;
  for (const ViolationRegion& g : ins.regions) {
    throw_if_cancelled(cancel);
    InspectionRegion q;
    q.faces = g.faces.size();
    q.area = g.area;
    q.excursion = g.max_excursion;
    std::copy(g.point, g.point + 3, q.point);
    ++stamp;
    bool first = true;
    for (std::uint32_t f : g.faces)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = original.triangles[3 * std::size_t{f} + k];
        const double* p = &original.positions[3 * std::size_t{v}];
        if (mark[v] != stamp) mark[v] = stamp, ++q.vertices;
        for (int c = 0; c < 3; ++c) {
          q.lo[c] = first ? p[c] : std::min(q.lo[c], p[c]);
          q.hi[c] = first ? p[c] : std::max(q.hi[c], p[c]);
        }
        first = false;
      }
    r.regions.push_back(q);
  }

  // The gap map's finer mesh.
  if (progress) progress->set(0.97, "the gap map");
  const std::size_t hf = hull.face_count();
  const int n = hf == 0 ? 1 : std::max(1, std::min(8, static_cast<int>(std::sqrt(60000.0 / static_cast<double>(hf)))));
  RawMesh& m = r.display;
  if (n == 1) {
    m.positions = hull.positions;
    m.triangles = hull.triangles;
    r.display_gap = r.hull_gap;
  } else {
    const std::size_t per = static_cast<std::size_t>((n + 1) * (n + 2) / 2);
    m.positions.reserve(3 * per * hf);
    m.triangles.reserve(3 * static_cast<std::size_t>(n * n) * hf);
    for (std::size_t f = 0; f < hf; ++f) {
      const double* a = &hull.positions[3 * std::size_t{hull.triangles[3 * f]}];
      const double* b = &hull.positions[3 * std::size_t{hull.triangles[3 * f + 1]}];
      const double* c = &hull.positions[3 * std::size_t{hull.triangles[3 * f + 2]}];
      const std::uint32_t base = static_cast<std::uint32_t>(m.positions.size() / 3);
      // Row i (0..n) from a towards c, column j (0..n-i) towards b.
      auto index = [&](int i, int j) { return base + static_cast<std::uint32_t>(i * (n + 1) - i * (i - 1) / 2 + j); };
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n - i; ++j) {
          const double u = static_cast<double>(j) / n, w = static_cast<double>(i) / n;
          for (int k = 0; k < 3; ++k) m.positions.push_back(a[k] + u * (b[k] - a[k]) + w * (c[k] - a[k]));
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n - i; ++j) {
          m.triangles.insert(m.triangles.end(), {index(i, j), index(i, j + 1), index(i + 1, j)});
          if (j + 1 < n - i) m.triangles.insert(m.triangles.end(), {index(i, j + 1), index(i + 1, j + 1), index(i + 1, j)});
        }
    }
    const std::size_t dv = m.positions.size() / 3;
    r.display_gap.resize(dv);
    FaceBvh bvh;
    FaceBvhOptions bo;
    bo.cancel = cancel;
    bvh.build(original.positions.data(), original.triangles.data(), original.face_count(), bo);
    ParallelOptions po;
    po.chunk = 256;
    po.cancel = cancel;
    parallel_for(dv, po, [&](std::size_t i) {
      const FaceBvh::Closest c = bvh.closest(&m.positions[3 * i], original.positions.data(), original.triangles.data());
      r.display_gap[i] = static_cast<float>(std::sqrt(c.distance2));
    });
    std::vector<double> w(dv);
    WindingNumberOptions wo;
    wo.cancel = cancel;
    winding_numbers(original.positions.data(), original.triangles.data(), original.face_count(), m.positions.data(), dv,
                    w.data(), nullptr, wo);
    const double on_surface = 1e-9 * r.diagonal;
    for (std::size_t i = 0; i < dv; ++i) {
      const bool inside = w[i] >= 0.5;
      if ((outer ? inside : !inside) && r.display_gap[i] > on_surface) r.display_gap[i] = -r.display_gap[i];
    }
  }
  bool any = false;
  for (float g : r.display_gap)
    if (g >= 0) {
      r.gap_min = any ? std::min(r.gap_min, static_cast<double>(g)) : g;
      r.gap_max = any ? std::max(r.gap_max, static_cast<double>(g)) : g;
      any = true;
    }
  std::vector<float> right;
  for (float g : r.display_gap)
    if (g >= 0) right.push_back(g);
  if (!right.empty()) {
    const std::size_t k = std::min(right.size() - 1, static_cast<std::size_t>(0.98 * static_cast<double>(right.size())));
    std::nth_element(right.begin(), right.begin() + static_cast<std::ptrdiff_t>(k), right.end());
    r.gap_p98 = right[k];
  }
  if (progress) progress->set(1.0);
  return r;
}

}  // namespace silclip
