// silclip — the Hull panel: the nested sequence of progressive hulls (paper 3), inner coarsest
// ... original ... outer coarsest, on one slider; what the current level is, and how tightly it
// encloses (or is enclosed by) the original.
#include <cmath>
#include <cstdio>

#include "ui/layout.h"
#include "ui/widgets.h"
#include "workbench_panels.h"

namespace silclip {

void panel_hull(ui::Context& ctx, Session& s, ViewState& v) {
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
  ui::separator(ctx);
  const double ratio = s.original_volume() != 0.0 ? s.coarse_volume() / s.original_volume() : 0.0;
  std::snprintf(buf, sizeof buf, "%s hull, %zu faces, %zu vertices", level > 0 ? "outer" : level < 0 ? "inner" : "the original:",
                s.coarse().face_count(), s.coarse().vertex_count());
  ui::text(ctx, buf);
  std::snprintf(buf, sizeof buf, "volume %.6g, %.4f x the original's", s.coarse_volume(), ratio);
  ui::text(ctx, buf);
  std::snprintf(buf, sizeof buf, "built in %.2f s (outer %zu collapses, inner %zu)", s.hull_s,
                h.outer_stats().collapses, h.inner_stats().collapses);
  ui::text_disabled(ctx, buf);
  ui::checkbox(ctx, "hull edges over the viewport", &v.show_hull_edges);
  ui::separator(ctx);

  // The independent check (winding numbers, edge crossings; hull/nesting_check.h).
  if (level == 0) {
    ui::text_disabled(ctx, "the original: nothing to check");
  } else if (const NestingReport* r = s.nesting()) {
    std::snprintf(buf, sizeof buf, "%s (%.2f s)", r->nested() ? "nested" : "NOT nested", s.nesting_s);
    ui::text(ctx, buf);
    const std::string msg = r->message();
    ui::text_disabled(ctx, msg);
    ui::item_tooltip(ctx, msg);
    if (!r->nested()) ui::checkbox(ctx, "mark the first offender in the viewport", &v.show_offender);
  } else if (s.nesting_pending()) {
    ui::text_disabled(ctx, "checking the nesting...");
  } else {
    if (ui::button(ctx, level > 0 ? "Check that it encloses the original" : "Check that the original encloses it"))
      s.request_nesting_check();
  }
}

}  // namespace silclip
