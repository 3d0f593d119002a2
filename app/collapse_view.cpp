#include "collapse_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <tuple>

#include "mesh/mesh_measures.h"
#include "ui/widgets.h"

namespace silclip {
namespace {
using P3 = std::tuple<double, double, double>;

}  // namespace

CollapseView compare_levels(const RawMesh& before, const RawMesh& after, int level) {
  CollapseView c;
  c.level = level;
  auto pos = [](const RawMesh& m, std::uint32_t v) { return P3(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]); };
  auto face_key = [&](const RawMesh& m, std::size_t f) {
    std::array<P3, 3> k{pos(m, m.triangles[3 * f]), pos(m, m.triangles[3 * f + 1]), pos(m, m.triangles[3 * f + 2])};
    std::sort(k.begin(), k.end());
    return k;
  };
  std::set<std::array<P3, 3>> fb, fa;
  for (std::size_t f = 0; f < before.face_count(); ++f) fb.insert(face_key(before, f));
  for (std::size_t f = 0; f < after.face_count(); ++f) fa.insert(face_key(after, f));
  std::set<P3> vb, va;
  for (std::size_t v = 0; v < before.vertex_count(); ++v) vb.insert(pos(before, static_cast<std::uint32_t>(v)));
  for (std::size_t v = 0; v < after.vertex_count(); ++v) va.insert(pos(after, static_cast<std::uint32_t>(v)));
  auto push = [](std::vector<glm::dvec3>& out, const std::array<P3, 3>& k) {
    for (const P3& p : k) out.emplace_back(std::get<0>(p), std::get<1>(p), std::get<2>(p));
  };
  std::map<P3, int> corner_count;
  std::size_t added = 0;
  for (const auto& k : fa)
    if (!fb.count(k)) {
      push(c.after, k);
      ++added;
      for (const P3& p : k) ++corner_count[p];
    }
  for (const auto& k : fb)
    if (!fa.count(k)) push(c.before, k);
  for (const auto& [p, n] : corner_count)
    if (static_cast<std::size_t>(n) == added) c.merged = glm::dvec3(std::get<0>(p), std::get<1>(p), std::get<2>(p));
  for (const P3& p : vb)
    if (!va.count(p)) c.edge.emplace_back(std::get<0>(p), std::get<1>(p), std::get<2>(p));
  if (c.edge.size() == 1) c.edge.push_back(c.merged);
  c.volume_added = signed_volume(after) - signed_volume(before);
  c.valid = added > 0 && c.edge.size() == 2;
  return c;
}


void collapse_view_text(ui::Context& ctx, const CollapseView& c) {
  char buf[320];
  if (!c.valid) {
    ui::text_disabled(ctx, "this level's collapse could not be told from its neighbours");
    return;
  }
  std::snprintf(buf, sizeof buf, "collapse %d of the %s sequence: edge (%.4g %.4g %.4g)-(%.4g %.4g %.4g)", std::abs(c.level),
                c.level > 0 ? "outer" : "inner", c.edge[0].x, c.edge[0].y, c.edge[0].z, c.edge[1].x, c.edge[1].y, c.edge[1].z);
  ui::text_wrapped(ctx, buf);
  std::snprintf(buf, sizeof buf, "merged vertex at (%.4g %.4g %.4g); %zu faces before, %zu after; %zu planes in its linear program",
                c.merged.x, c.merged.y, c.merged.z, c.before.size() / 3, c.after.size() / 3, c.before.size() / 3);
  ui::text_wrapped_disabled(ctx, buf);
  std::snprintf(buf, sizeof buf, "volume %s %.4g (%.3g %% of the original's)", c.volume_added >= 0 ? "added" : "removed",
                std::fabs(c.volume_added), c.original_volume != 0 ? 100.0 * std::fabs(c.volume_added) / c.original_volume : 0.0);
  ui::text_wrapped(ctx, buf);
}

void collapse_view_overlay(const CollapseView& c, double cross, Overlay& o) {
  if (!c.valid) return;
  auto faces = [&](const std::vector<glm::dvec3>& f, float r, float g, float b) {
    for (std::size_t i = 0; i + 2 < f.size(); i += 3)
      for (int k = 0; k < 3; ++k) o.point(f[i + k]), o.point(f[i + (k + 1) % 3]), o.colour(r, g, b);
  };
  faces(c.before, 1.0f, 0.6f, 0.1f);
  faces(c.after, 0.3f, 0.9f, 1.0f);
  o.point(c.edge[0]), o.point(c.edge[1]), o.colour(1.0f, 0.1f, 0.1f);
  for (int k = 0; k < 3; ++k) {
    glm::dvec3 e(0.0);
    e[k] = cross;
    o.point(c.merged - e), o.point(c.merged + e), o.colour(1.0f, 1.0f, 1.0f);
  }
}

}  // namespace silclip
