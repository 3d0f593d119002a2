// silclip — the Hull panel: the nested sequence of progressive hulls (paper 3), inner coarsest
// ... original ... outer coarsest, on one slider; what the current level is, and how tightly it
// encloses (or is enclosed by) the original; its nesting check (a background job, cancellable).
// Over the viewport: the hull's edges and the check's first offender. Options: hull_edges,
// offender (0/1).
#include <cmath>
#include <cstdio>

#include "panel.h"
#include "ui/layout.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

class HullPanel final : public Panel {
 public:
  const char* name() const override { return "Hull"; }
  void ui(ui::Context& ctx, Session& s, SharedView& v) override;
  void overlay(Session& s, SharedView& v, Overlay& o) override;
  void save_options(PanelOptions& out) const override {
    out.emplace_back("hull_edges", show_hull_edges_ ? "1" : "0");
    out.emplace_back("offender", show_offender_ ? "1" : "0");
  }
  void load_options(const PanelOptions& in) override {
    read_bool_option(in, "hull_edges", &show_hull_edges_);
    read_bool_option(in, "offender", &show_offender_);
  }

 private:
  bool show_hull_edges_ = false;  // the coarse hull's edges over the viewport
  bool show_offender_ = true;     // the nesting check's first offender, marked
};

void HullPanel::ui(ui::Context& ctx, Session& s, SharedView& /*v*/) {
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  ProgressiveHull& h = s.hull();
  char buf[200];
  std::snprintf(buf, sizeof buf, "%d inner levels, original, %d outer levels", -h.min_level(), h.max_level());
  ui::text_disabled(ctx, buf);
  int level = s.level();
  // The slider runs from the coarsest inner hull (left) through the original (middle) to the
  // coarsest outer hull (right), geometric in the face count: each step of the grab divides
  // the faces by the same factor, so the coarse levels, where the hulls differ most, are not
  // squeezed into the last pixels. Its text is the face count.
  const double full = static_cast<double>(h.faces_at_level(0));
  auto position_of = [&](int l) {
    const int end = l < 0 ? h.min_level() : h.max_level();
    if (l == 0 || end == 0) return 0.0f;
    const double coarsest = static_cast<double>(h.faces_at_level(end));
    const double t = std::log(full / static_cast<double>(h.faces_at_level(l))) / std::log(full / coarsest);
    return static_cast<float>(l < 0 ? -t : t);
  };
  float pos = position_of(level);
  std::snprintf(buf, sizeof buf, "%s%zu faces", level < 0 ? "inner, " : level > 0 ? "outer, " : "original, ",
                h.faces_at_level(level));
  if (ui::slider_float(ctx, "hull", &pos, -1.0f, 1.0f, buf)) {
    const bool inner = pos < 0.0f;
    const int end = inner ? h.min_level() : h.max_level();
    const double coarsest = static_cast<double>(h.faces_at_level(end));
    const double faces = full * std::pow(coarsest / full, static_cast<double>(std::fabs(pos)));
    s.set_level(std::fabs(pos) < 1e-4f ? 0 : h.level_for_faces(static_cast<std::size_t>(std::llround(faces)), inner));
  }
  // Shortcuts to the sizes a sequence holds: below the original, not below its coarsest level.
  static const int kSteps[] = {200, 500, 2000, 10000};
  for (const bool inner : {false, true}) {
    const double coarsest = static_cast<double>(h.faces_at_level(inner ? h.min_level() : h.max_level()));
    bool first = true;
    for (const int step : kSteps) {
      if (step >= full || step < coarsest) continue;
      if (!first) ui::same_line(ctx);
      first = false;
      std::snprintf(buf, sizeof buf, "%s %d", inner ? "inner" : "outer", step);
      if (ui::button(ctx, buf)) s.set_level(h.level_for_faces(static_cast<std::size_t>(step), inner));
    }
  }
  if (ui::button(ctx, "original")) s.set_level(0);
  // External hulls (--hull, File > Open a hull...): one place each beside the sequence.
  for (std::size_t i = 0; i < s.externals().size(); ++i) {
    const ExternalHull& e = s.externals()[i];
    std::snprintf(buf, sizeof buf, "%s, %zu faces%s%s##external%zu", e.name.c_str(), e.mesh.face_count(), e.note.empty() ? "" : ", ",
                  e.note.c_str(), i);
    if (ui::selectable(ctx, buf, s.external() == static_cast<int>(i))) s.select_external(static_cast<int>(i));
  }
  if (s.external_loading()) ui::text_disabled(ctx, "loading a hull...");
  if (!s.external_error().empty()) {
    ui::text(ctx, s.external_error());
    ui::item_tooltip(ctx, s.external_error());
  }
  if (s.external() >= 0) {
    const bool outer = !s.current_inner();
    if (ui::radio_button(ctx, "it must enclose the original (outer)", outer)) s.set_external_outer(true);
    if (ui::radio_button(ctx, "it must be enclosed (inner)", !outer)) s.set_external_outer(false);
  }
  ui::separator(ctx);
  const double ratio = s.original_volume() != 0.0 ? s.coarse_volume() / s.original_volume() : 0.0;
  if (s.external() >= 0)
    std::snprintf(buf, sizeof buf, "%s hull %s, %zu faces, %zu vertices", s.current_inner() ? "inner" : "outer",
                  s.externals()[static_cast<std::size_t>(s.external())].name.c_str(), s.coarse().face_count(), s.coarse().vertex_count());
  else
    std::snprintf(buf, sizeof buf, "%s hull, %zu faces, %zu vertices", level > 0 ? "outer" : level < 0 ? "inner" : "the original:",
                  s.coarse().face_count(), s.coarse().vertex_count());
  ui::text(ctx, buf);
  std::snprintf(buf, sizeof buf, "volume %.6g, %.4f x the original's", s.coarse_volume(), ratio);
  ui::text(ctx, buf);
  std::snprintf(buf, sizeof buf, "built in %.2f s (outer %zu collapses, inner %zu)", s.hull_s,
                h.outer_stats().collapses, h.inner_stats().collapses);
  ui::text_disabled(ctx, buf);
  ui::checkbox(ctx, "hull edges over the viewport", &show_hull_edges_);
  ui::separator(ctx);

  // The independent check (winding numbers, edge crossings; hull/nesting_check.h).
  if (s.showing_original()) {
    ui::text_disabled(ctx, "the original: nothing to check");
  } else if (const NestingReport* r = s.nesting()) {
    std::snprintf(buf, sizeof buf, "%s (%.2f s)", r->nested() ? "nested" : "NOT nested", s.nesting_s);
    ui::text(ctx, buf);
    const std::string msg = r->message();
    ui::text_disabled(ctx, msg);
    ui::item_tooltip(ctx, msg);
    if (!r->nested()) ui::checkbox(ctx, "mark the first offender in the viewport", &show_offender_);
  } else if (s.nesting_pending()) {
    std::snprintf(buf, sizeof buf, "checking the nesting... %.0f s", s.nesting_elapsed_s());
    ui::text_disabled(ctx, buf);
    ui::same_line(ctx);
    if (ui::button(ctx, "Cancel##nesting")) s.cancel_nesting_check();
  } else {
    if (ui::button(ctx, !s.current_inner() ? "Check that it encloses the original" : "Check that the original encloses it"))
      s.request_nesting_check();
  }
}

void HullPanel::overlay(Session& s, SharedView& /*v*/, Overlay& o) {
  // The coarse hull's edges, cyan: where they dip behind the original's surface is where the
  // nesting would fail.
  if (show_hull_edges_ && !s.showing_original()) {
    const RawMesh& m = s.coarse();
    for (std::size_t f = 0; f < m.face_count(); ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = m.triangles[3 * f + k], b = m.triangles[3 * f + (k + 1) % 3];
        if (a > b) continue;  // each edge once (closed mesh: both half-edges exist)
        o.point({m.positions[3 * a], m.positions[3 * a + 1], m.positions[3 * a + 2]});
        o.point({m.positions[3 * b], m.positions[3 * b + 1], m.positions[3 * b + 2]});
        o.colour(0.3f, 0.85f, 0.95f);
      }
  }
  // The nesting check's first offender, magenta: a point of the inner surface outside the outer
  // one (a cross), or an edge crossing the other surface.
  const NestingReport* r = s.nesting();
  if (!show_offender_ || r == nullptr || r->nested()) return;
  const bool outer_level = !s.current_inner();
  const RawMesh& outer = outer_level ? s.coarse() : s.original();
  const RawMesh& inner = outer_level ? s.original() : s.coarse();
  const double d = 0.03 * s.scene().silhouette_mesh.radius;
  auto magenta = [&] { o.colour(1.0f, 0.25f, 0.9f); };
  if (r->points_outside > 0) {
    const glm::dvec3 p(r->first_outside.position[0], r->first_outside.position[1], r->first_outside.position[2]);
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 e(0.0);
      e[k] = d;
      o.point(p - e), o.point(p + e), magenta();
    }
  }
  auto edge = [&](const RawMesh& m, const NestingReport::Edge& e) {
    if (e.a < 0 || e.b < 0) return;
    const std::size_t a = static_cast<std::size_t>(e.a), b = static_cast<std::size_t>(e.b);
    o.point({m.positions[3 * a], m.positions[3 * a + 1], m.positions[3 * a + 2]});
    o.point({m.positions[3 * b], m.positions[3 * b + 1], m.positions[3 * b + 2]});
    magenta();
  };
  if (r->edges_crossing > 0) edge(inner, r->first_crossing);
  if (r->outer_edges_crossing > 0) edge(outer, r->first_outer_crossing);
}

}  // namespace

std::unique_ptr<Panel> make_hull_panel() { return std::make_unique<HullPanel>(); }

}  // namespace silclip
