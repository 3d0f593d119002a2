// silclip — the Hull panel: the nested sequence of progressive hulls (paper §3), inner coarsest
// ... original ... outer coarsest, on one slider; what the current level is, and how tightly it
// encloses (or is enclosed by) the original; its nesting check (a background job, cancellable).
// The slider steps one collapse with the arrow keys or the wheel and takes a typed face count
// (ctrl-click); a step-through shows the collapses one at a time (back, on, play at a speed;
// PageUp, PageDown and Space while the panel is in front), drawn over the viewport as the
// Nesting panel draws its collapse (collapse_view.h). Over the viewport also: the hull's edges
// and the check's first offender. Options: hull_edges, offender, step_through (0/1), speed
// (collapses a second).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "collapse_view.h"
#include "panel.h"
#include "step_through.h"
#include "ui/layout.h"
#include "ui/widgets.h"

namespace silclip {

// The level a typed face count lands on: a positive count on the outer sequence, a negative one
// (the slider's left half) on the inner; the level with exactly that many faces, else the first
// with fewer (a collapse removes two faces), clamped to the sequence; *said tells what was done
// when it is not exactly what was typed ("" when it is).
int level_for_typed_faces(const ProgressiveHull& h, double typed, std::size_t asked_coarsest, std::string* said) {
  said->clear();
  const bool inner = typed < 0;
  const double want = std::fabs(typed);
  const std::size_t full = h.faces_at_level(0);
  const int end = inner ? h.min_level() : h.max_level();
  const std::size_t coarsest = h.faces_at_level(end);
  char buf[256];
  if (want >= static_cast<double>(full)) {
    if (want > static_cast<double>(full)) {
      std::snprintf(buf, sizeof buf, "%.0f faces: more than the original's %zu, so the original", want, full);
      *said = buf;
    }
    return 0;
  }
  if (want < static_cast<double>(coarsest)) {
    std::snprintf(buf, sizeof buf, "%.0f faces: fewer than the %s sequence reaches; its coarsest, %zu faces", want,
                  inner ? "inner" : "outer", coarsest);
    *said = buf;
    const std::string why = h.why_stopped(inner, asked_coarsest);
    if (!why.empty()) *said += " (" + why + ")";
    return end;
  }
  const std::size_t n = static_cast<std::size_t>(std::floor(want));
  const int level = h.level_for_faces(n, inner);
  if (h.faces_at_level(level) != n || want != std::floor(want)) {
    std::snprintf(buf, sizeof buf, "no level has %g faces (a collapse removes two): %zu, the next with fewer", want,
                  h.faces_at_level(level));
    *said = buf;
  }
  return level;
}

namespace {

class HullPanel final : public Panel {
 public:
  const char* name() const override { return "Hull"; }
  void ui(ui::Context& ctx, Session& s, SharedView& v) override;
  void overlay(Session& s, SharedView& v, Overlay& o) override;
  void model_replaced() override {
    steps_.pause();
    step_ = {};
    step_key_ = kNoStep;
    said_.clear();
  }
  void save_options(PanelOptions& out) const override {
    out.emplace_back("hull_edges", show_hull_edges_ ? "1" : "0");
    out.emplace_back("offender", show_offender_ ? "1" : "0");
    out.emplace_back("step_through", step_through_ ? "1" : "0");
    out.emplace_back("speed", std::to_string(static_cast<int>(steps_.speed)));
  }
  void load_options(const PanelOptions& in) override {
    read_bool_option(in, "hull_edges", &show_hull_edges_);
    read_bool_option(in, "offender", &show_offender_);
    read_bool_option(in, "step_through", &step_through_);
    int speed = static_cast<int>(steps_.speed);
    read_int_option(in, "speed", 1, 60, &speed);
    steps_.speed = speed;
  }

 private:
  void slider(ui::Context& ctx, Session& s);
  void step_through(ui::Context& ctx, Session& s, SharedView& v);

  static constexpr int kNoStep = 1 << 30;
  bool show_hull_edges_ = false;  // the coarse hull's edges over the viewport
  bool show_offender_ = true;     // the nesting check's first offender, marked
  bool step_through_ = false;     // the collapse of the current level drawn over the viewport
  StepThrough steps_;             // the step-through's play and speed (collapses a second); the level is the position
  int side_ = 1;                  // the side stepped: +1 outer, -1 inner (the level's, or outer at the original)
  std::string said_;              // what the last typed value or step did, when not what was asked
  CollapseView step_;
  int step_key_ = kNoStep;
};

void HullPanel::slider(ui::Context& ctx, Session& s) {
  ProgressiveHull& h = s.hull();
  char buf[200];
  const int level = s.external() >= 0 ? 0 : s.level();
  // The slider runs from the coarsest inner hull (left) through the original (middle) to the
  // coarsest outer hull (right), geometric in the face count: each step of the grab divides
  // the faces by the same factor, so the coarse levels, where the hulls differ most, are not
  // squeezed into the last pixels. Its text, and what a ctrl-click types, is the face count
  // (negative: the inner side); an arrow key or the wheel over it is one collapse.
  const double full = static_cast<double>(h.faces_at_level(0));
  auto position_of = [&](int l) {
    const int end = l < 0 ? h.min_level() : h.max_level();
    if (l == 0 || end == 0) return 0.0;
    const double coarsest = static_cast<double>(h.faces_at_level(end));
    const double t = std::log(full / static_cast<double>(h.faces_at_level(l))) / std::log(full / coarsest);
    return l < 0 ? -t : t;
  };
  const double pos = position_of(level);
  std::snprintf(buf, sizeof buf, "%s%zu faces", level < 0 ? "inner, " : level > 0 ? "outer, " : "original, ",
                h.faces_at_level(level));
  char typed[64];
  std::snprintf(typed, sizeof typed, "%s%zu", level < 0 ? "-" : "", h.faces_at_level(level));
  const ui::SliderSteps r = ui::slider_steps(ctx, "hull", 0.5 * (pos + 1.0), buf, typed);
  ui::item_tooltip(ctx,
                   "drag: a level; Left/Right or the wheel: one collapse; ctrl-click: type a face count "
                   "(negative: the inner hull with that many faces)");
  if (r.dragged) {
    const double p = 2.0 * r.position - 1.0;
    const bool inner = p < 0.0;
    const int end = inner ? h.min_level() : h.max_level();
    const double coarsest = static_cast<double>(h.faces_at_level(end));
    const double faces = full * std::pow(coarsest / full, std::fabs(p));
    s.set_level(std::fabs(p) < 1e-4 ? 0 : h.level_for_faces(static_cast<std::size_t>(std::llround(faces)), inner));
    said_.clear();
  }
  if (r.step != 0) {
    const int to = std::max(h.min_level(), std::min(h.max_level(), level + r.step));
    if (to == level) said_ = r.step > 0 ? "the coarsest outer level: the slider's right end" : "the coarsest inner level: the slider's left end";
    else said_.clear();
    s.set_level(to);
  }
  if (r.typed) s.set_level(level_for_typed_faces(h, r.typed_value, s.options().coarsest, &said_));
  if (r.typed_invalid) said_ = "not a face count: type a number (negative for the inner side)";
}

void HullPanel::step_through(ui::Context& ctx, Session& s, SharedView& v) {
  ui::checkbox(ctx, "step through the collapses", &step_through_);
  ui::item_tooltip(ctx, "each collapse drawn over the viewport: the faces it removes (orange), those it makes (cyan), "
                        "the edge (red) and the merged vertex (white)");
  if (!step_through_) {
    steps_.pause();
    return;
  }
  if (s.external() >= 0) {
    steps_.pause();
    ui::text_wrapped_disabled(ctx, "an external hull is shown: choose a level of the sequence to step");
    return;
  }
  // The shared row (app/step_through.h) over the levels of one side: position k is the level
  // after k collapses, 0 the original; Space, PageUp and PageDown while the panel is in front.
  const ProgressiveHull& h = s.hull();
  const int level = s.level();
  if (level != 0) side_ = level > 0 ? 1 : -1;
  const int end = side_ > 0 ? h.max_level() : -h.min_level();
  steps_.set_stages({static_cast<std::size_t>(end) + 1});
  steps_.seek(static_cast<std::size_t>(std::abs(level)));
  const bool keys = ctx.shortcuts_available() && (ctx.is_current_window_hovered() || ctx.is_current_window_focused());
  step_controls(ctx, steps_, v, keys, "the original",
                side_ > 0 ? "the coarsest outer level" : "the coarsest inner level", "hull");
  const int want = side_ * static_cast<int>(steps_.position());
  if (want != level) {
    said_.clear();
    s.set_level(want);
  }
  if (want != 0 && std::abs(want) == end) {  // the coarsest level: say why the sequence ends there
    std::string note = std::string("the coarsest ") + (side_ > 0 ? "outer" : "inner") + " level: no collapse left";
    const std::string why = h.why_stopped(side_ < 0, s.options().coarsest);
    if (!why.empty()) note += " (" + why + ")";
    ui::text_wrapped_disabled(ctx, note);
  }
  const int now = s.level();
  if (now == 0) {
    ui::text_disabled(ctx, "the original: > makes the first outer collapse");
    step_key_ = kNoStep;
    return;
  }
  if (step_key_ != now) {
    step_ = compare_levels(s.mesh_at_level(now - (now > 0 ? 1 : -1)), s.coarse(), now);
    step_.original_volume = s.original_volume();
    step_key_ = now;
  }
  collapse_view_text(ctx, step_);
}

void HullPanel::ui(ui::Context& ctx, Session& s, SharedView& v) {
  what_is_this(ctx, "3", "the progressive hull, each level enclosing the next",
               "The original simplified by edge collapses that only add volume (outer) or only remove it (inner), so "
               "each level encloses the next: the slider walks the whole sequence, inner-coarsest ... original ... "
               "outer-coarsest, one collapse a step.");
  if (!s.ready()) {
    ui::text_wrapped_disabled(ctx, s.status());
    ui::checkbox(ctx, "step through the collapses", &step_through_);
    if (step_through_ || ctx.key_pressed(ui::Key::Space) || ctx.key_pressed(ui::Key::PageDown) ||
        ctx.key_pressed(ui::Key::PageUp))
      ui::text_wrapped_disabled(ctx, "the step-through waits for the hulls to be built");
    return;
  }
  ProgressiveHull& h = s.hull();
  char buf[400];
  std::snprintf(buf, sizeof buf, "%d inner levels, original, %d outer levels", -h.min_level(), h.max_level());
  ui::text_disabled(ctx, buf);
  if (!s.has_inner()) {  // still being built (it joins the slider when it comes), or cancelled
    const std::string note = s.hull_note();
    ui::text_wrapped_disabled(ctx, note.find("inner") != std::string::npos
                                       ? note
                                       : std::string("the inner hulls are still being built: they join the slider when they come"));
  }
  slider(ctx, s);
  // Shortcuts to the sizes a sequence holds: below the original, not below its coarsest level.
  const double full = static_cast<double>(h.faces_at_level(0));
  static const int kSteps[] = {200, 500, 2000, 10000};
  for (const bool inner : {false, true}) {
    const double coarsest = static_cast<double>(h.faces_at_level(inner ? h.min_level() : h.max_level()));
    bool first = true;
    for (const int step : kSteps) {
      if (step >= full || step < coarsest) continue;
      if (!first) ui::same_line(ctx);
      first = false;
      std::snprintf(buf, sizeof buf, "%s %d", inner ? "inner" : "outer", step);
      if (ui::button(ctx, buf)) s.set_level(h.level_for_faces(static_cast<std::size_t>(step), inner)), said_.clear();
    }
  }
  if (ui::button(ctx, "original")) s.set_level(0), said_.clear();
  if (!said_.empty()) ui::text_wrapped(ctx, said_);
  else if (!s.level_note().empty()) ui::text_wrapped(ctx, s.level_note());  // --faces the sequence cannot reach
  // A sequence that stopped above the faces it was built towards: said, with why.
  for (const bool inner : {false, true}) {
    const std::string why = h.why_stopped(inner, s.options().coarsest);
    if (!why.empty()) ui::text_wrapped_disabled(ctx, why);
  }
  // External hulls (--hull, File > Open a hull...): one place each beside the sequence.
  for (std::size_t i = 0; i < s.externals().size(); ++i) {
    const ExternalHull& e = s.externals()[i];
    std::snprintf(buf, sizeof buf, "%s, %zu faces%s%s##external%zu", e.name.c_str(), e.mesh.face_count(), e.note.empty() ? "" : ", ",
                  e.note.c_str(), i);
    if (ui::selectable(ctx, buf, s.external() == static_cast<int>(i))) s.select_external(static_cast<int>(i));
  }
  if (s.external_loading()) ui::text_disabled(ctx, "loading a hull...");
  if (!s.external_error().empty()) ui::text_wrapped(ctx, s.external_error());
  if (s.external() >= 0) {
    const bool outer = !s.current_inner();
    if (ui::radio_button(ctx, "it must enclose the original (outer)", outer)) s.set_external_outer(true);
    if (ui::radio_button(ctx, "it must be enclosed (inner)", !outer)) s.set_external_outer(false);
  }
  ui::separator(ctx);
  const int level = s.level();
  const double ratio = s.original_volume() != 0.0 ? s.coarse_volume() / s.original_volume() : 0.0;
  if (s.external() >= 0)
    std::snprintf(buf, sizeof buf, "%s hull %s, %zu faces, %zu vertices", s.current_inner() ? "inner" : "outer",
                  s.externals()[static_cast<std::size_t>(s.external())].name.c_str(), s.coarse().face_count(), s.coarse().vertex_count());
  else
    std::snprintf(buf, sizeof buf, "%s hull, %zu faces, %zu vertices", level > 0 ? "outer" : level < 0 ? "inner" : "the original:",
                  s.coarse().face_count(), s.coarse().vertex_count());
  ui::text_wrapped(ctx, buf);
  std::snprintf(buf, sizeof buf, "volume %.6g, %.4f times the original's", s.coarse_volume(), ratio);
  ui::text_wrapped(ctx, buf);
  std::snprintf(buf, sizeof buf, "outer %zu collapses %s %.2f s, inner %zu %s %.2f s, the two at once", h.outer_stats().collapses,
                s.outer_from_cache() ? "read from the cache in" : "built in", s.outer_s, h.inner_stats().collapses,
                s.inner_from_cache() ? "read from the cache in" : "built in", s.inner_s);
  ui::text_wrapped_disabled(ctx, buf);
  ui::checkbox(ctx, "hull edges over the viewport", &show_hull_edges_);
  step_through(ctx, s, v);
  ui::separator(ctx);

  // The independent check (winding numbers, edge crossings; hull/nesting_check.h).
  if (s.showing_original()) {
    ui::text_disabled(ctx, "the original: nothing to check");
  } else if (const NestingReport* r = s.nesting()) {
    std::snprintf(buf, sizeof buf, "%s (%.2f s)", r->nested() ? "nested" : "NOT nested", s.nesting_s);
    ui::text(ctx, buf);
    ui::text_wrapped_disabled(ctx, r->message());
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
  // On the surface: the hull's edges are on the hull (drawn in the coarse and clipped modes) or
  // outside the original (original mode); depth-tested, they show the front edges, not a blob
  // of every edge. The collapse and the offender are tested alike.
  o.depth_test = true;
  if (step_through_ && s.ready() && s.external() < 0 && step_key_ == s.level())
    collapse_view_overlay(step_, 0.02 * s.scene().silhouette_mesh.radius, o);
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
