// silclip — the Hull panel: the nested sequence of progressive hulls (paper 3), inner coarsest
// ... original ... outer coarsest, on one slider; what the current level is, and how tightly it
// encloses (or is enclosed by) the original.
#include <cmath>
#include <cstdio>

#include "ui/layout.h"
#include "ui/widgets.h"
#include "workbench_panels.h"

namespace silclip {

void panel_hull(ui::Context& ctx, Session& s, ViewState&) {
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  ProgressiveHull& h = s.hull();
  char buf[200];
  std::snprintf(buf, sizeof buf, "%d inner levels, original, %d outer levels", -h.min_level(), h.max_level());
  ui::text_disabled(ctx, buf);
  int level = s.level();
  // The slider runs from the coarsest inner hull (left) through the original (0) to the
  // coarsest outer hull (right); its text is the face count.
  std::snprintf(buf, sizeof buf, "%zu faces", h.faces_at_level(level));
  if (ui::slider_int(ctx, "level", &level, h.min_level(), h.max_level(), buf)) s.set_level(level);
  static const int kSteps[] = {200, 500, 2000, 10000};
  for (int i = 0; i < 4; ++i) {
    if (i) ui::same_line(ctx);
    std::snprintf(buf, sizeof buf, "outer %d", kSteps[i]);
    if (ui::button(ctx, buf)) s.set_level(h.level_for_faces(static_cast<std::size_t>(kSteps[i]), false));
  }
  for (int i = 0; i < 4; ++i) {
    if (i) ui::same_line(ctx);
    std::snprintf(buf, sizeof buf, "inner %d", kSteps[i]);
    if (ui::button(ctx, buf)) s.set_level(h.level_for_faces(static_cast<std::size_t>(kSteps[i]), true));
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
}

}  // namespace silclip
