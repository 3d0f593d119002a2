// silclip — the Nesting panel: the inspector of where the hull shown (a level of the sequence or
// an external hull, Hull panel) leaves the original, by how much, where it is tight and where
// it is loose, and why a collapse put a vertex where it did.
//  * View: X-ray (the hull translucent over the original, or the original translucent over an
//    inner hull, the original's wrong-side parts in red through it) or the gap map (the hull
//    coloured by its signed distance to the original, a colour bar in absolute units and % of
//    the bounding-box diagonal, the value under the mouse). Either replaces the viewport's
//    render mode while on (Panel::draws_viewport).
//  * The inspection (hull/nesting_inspection.h through workbench_inspect.h, a background job:
//    progress, Cancel): its figures and every violation region, largest first (by excursion,
//    then area); a click frames the camera on it.
//  * The sequence plots: the volume ratio and the largest gap to the original (% of the
//    diagonal) against faces for both sequences (log faces; a background job over a copy of the
//    hull), the current level marked on the first; a click moves the slider there.
//  * One collapse: for the current level, the collapsed edge, its neighbourhood before (orange)
//    and after (cyan), the merged vertex, the planes of its linear program (the faces of the
//    neighbourhood before, translucent) and the volume it added; step by one collapse.
// Options: view (0 none, 1 X-ray, 2 gap map), collapse, plot (0/1).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_inverse.hpp>

#include "collapse_view.h"
#include "hull/one_sided_distance.h"
#include "mesh/mesh_measures.h"
#include "panel.h"
#include "render/inspect_pass.h"
#include "ui/layout.h"
#include "ui/plot.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

// The gap map's ramp for t in [0, 1] (tight: dark blue ... loose: yellow), linear RGB.
void gap_colour(double t, float* c) {
  static const float kStops[5][3] = {{0.02f, 0.05f, 0.35f}, {0.0f, 0.35f, 0.85f}, {0.0f, 0.75f, 0.65f},
                                     {0.75f, 0.85f, 0.1f}, {1.0f, 0.95f, 0.6f}};
  t = std::min(1.0, std::max(0.0, t)) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const float f = static_cast<float>(t - i);
  for (int k = 0; k < 3; ++k) c[k] = kStops[i][k] + f * (kStops[i + 1][k] - kStops[i][k]);
}
constexpr float kWrong[3] = {0.9f, 0.05f, 0.05f};  // the wrong side, linear

ui::Color to_ui(const float* c) {
  auto g = [](float x) { return static_cast<unsigned>(std::lround(255.0 * std::pow(std::min(1.0f, std::max(0.0f, x)), 1.0 / 2.2))); };
  return ui::rgba(g(c[0]), g(c[1]), g(c[2]));
}

// The volume ratio and the largest gap (the farthest of a level's vertices, centroids and
// samples from the original, in % of its bounding-box diagonal) along both sequences, sampled
// geometrically in the faces.
struct SequenceCurve {
  std::vector<double> outer_faces, outer_ratio, inner_faces, inner_ratio;
  std::vector<double> outer_gap, inner_gap;
  std::vector<int> outer_levels, inner_levels;
};

class NestingPanel final : public Panel {
 public:
  const char* name() const override { return "Nesting"; }
  void ui(ui::Context& ctx, Session& s, SharedView& v) override;
  void overlay(Session& s, SharedView& v, Overlay& o) override;
  bool draws_viewport(const Session& s, const SharedView&) const override {
    return view_ != 0 && s.ready() && !s.showing_original();
  }
  void draw_viewport(Session& s, SharedView& v, const RenderCamera& cam) override;
  void draw_3d(Session& s, SharedView& v, const RenderCamera& cam) override;
  void release_gl() override { free_gl(); }
  void model_replaced() override {
    free_gl_later_ = true;
    if (curve_job_.running()) curve_job_.cancel();
    curve_.reset();
    step_ = {};
    step_key_ = 1 << 30;
  }
  void save_options(PanelOptions& out) const override {
    out.emplace_back("view", std::to_string(view_));
    out.emplace_back("collapse", show_collapse_ ? "1" : "0");
    out.emplace_back("plot", curve_wanted_ ? "1" : "0");
  }
  void load_options(const PanelOptions& in) override {
    read_int_option(in, "view", 0, 2, &view_);
    read_bool_option(in, "collapse", &show_collapse_);
    read_bool_option(in, "plot", &curve_wanted_);
  }

 private:
  void free_gl() {
    if (pass_.program) destroy_inspect_pass(pass_);
    destroy_coloured_mesh(original_);
    destroy_coloured_mesh(original_red_);
    destroy_coloured_mesh(hull_);
    destroy_coloured_mesh(planes_);
    original_key_ = hull_key_ = planes_key_ = kNone;
    free_gl_later_ = false;
  }
  void prepare_gl(Session& s);
  void pick(Session& s, SharedView& v);
  void sequence_plot(ui::Context& ctx, Session& s);
  void collapse_ui(ui::Context& ctx, Session& s);

  static constexpr long long kNone = -(1ll << 40);
  int view_ = 0;  // 0 none, 1 X-ray, 2 gap map
  bool show_collapse_ = false;
  bool free_gl_later_ = false;

  InspectPass pass_;
  ColouredMesh original_, original_red_, hull_, planes_;
  // What the buffers show: the session's view key, whether the inspection's colours are in.
  long long original_key_ = kNone, hull_key_ = kNone, planes_key_ = kNone;
  const Session* uploaded_for_ = nullptr;
  int hull_view_ = -1;  // the view the hull's colours are for

  // Under the mouse (the gap map's read-out).
  bool picked_ = false;
  glm::dvec3 pick_point_{0.0};
  double pick_gap_ = 0;

  // The sequence plot.
  BackgroundJob<SequenceCurve> curve_job_;
  std::unique_ptr<SequenceCurve> curve_;
  bool curve_wanted_ = false;

  int selected_region_ = -1;

  // One collapse.
  CollapseView step_;
  int step_key_ = 1 << 30;
};

void NestingPanel::ui(ui::Context& ctx, Session& s, SharedView& v) {
  what_is_this(ctx, "3", "where the hull leaves the original, how tight it is",
               "An outer hull must enclose the original (an inner one be enclosed by it) for silhouette clipping to "
               "cover the original's outline from every eye. The X-ray draws the original's faces on the wrong side "
               "through the hull (red); the gap map colours the hull by its distance to the original, blue tight to "
               "yellow loose; the violation regions are the wrong-side faces joined through shared edges, deepest "
               "first (a click frames one); one collapse shows the faces before and after an edge collapse.");
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  char buf[320];
  const bool inner = s.current_inner();
  if (s.external() >= 0)
    std::snprintf(buf, sizeof buf, "%s hull %s, %zu faces", inner ? "inner" : "outer",
                  s.externals()[static_cast<std::size_t>(s.external())].name.c_str(), s.coarse().face_count());
  else if (s.showing_original())
    std::snprintf(buf, sizeof buf, "the original: choose a hull level or an external hull (Hull panel)");
  else
    std::snprintf(buf, sizeof buf, "%s hull, level %d, %zu faces", inner ? "inner" : "outer", s.level(), s.coarse().face_count());
  ui::text(ctx, buf);
  ui::radio_button(ctx, "normal view", &view_, 0);
  ui::same_line(ctx);
  ui::radio_button(ctx, "X-ray", &view_, 1);
  ui::same_line(ctx);
  ui::radio_button(ctx, "gap map", &view_, 2);
  collapse_ui(ctx, s);
  ui::separator(ctx);

  const HullInspection* r = s.inspection();
  if (!s.showing_original()) {
    if (!r && !s.inspection_pending() && (view_ != 0)) s.request_inspection();
    if (r) {
      std::snprintf(buf, sizeof buf, "inspected in %.2f s", s.inspection_s);
      ui::text_disabled(ctx, buf);
      ui::text_disabled(ctx, r->summary());
      ui::item_tooltip(ctx, r->summary());
    } else if (s.inspection_pending()) {
      ui::progress_bar(ctx, static_cast<float>(s.inspection_fraction()), {-1.0f, 0.0f}, s.inspection_phase());
      if (ui::button(ctx, "Cancel##inspect")) s.cancel_inspection();
    } else if (ui::button(ctx, "Inspect the nesting")) {
      s.request_inspection();
    }
  }

  // The gap map's colour bar: tight (0) to the largest gap, the wrong side in red.
  if (view_ == 2 && r) {
    const ui::Rect bar = ui::layout_item(ctx, {ui::content_width(ctx), 14.0f * std::max(1.0f, ctx.input.content_scale)});
    ctx.log_item("colour bar", bar);
    ui::DrawList& dl = ctx.current_window()->draw_list;
    const float red_w = bar.width() * 0.08f;
    dl.add_rect_filled({bar.x0, bar.y0, bar.x0 + red_w, bar.y1}, to_ui(kWrong));
    const int n = 48;
    for (int i = 0; i < n; ++i) {
      float c[3];
      gap_colour((i + 0.5) / n, c);
      const float x0 = bar.x0 + red_w + (bar.width() - red_w) * i / n, x1 = bar.x0 + red_w + (bar.width() - red_w) * (i + 1) / n;
      dl.add_rect_filled({x0, bar.y0, x1 + 0.5f, bar.y1}, to_ui(c));
    }
    const double d = r->diagonal > 0 ? 100.0 / r->diagonal : 0.0;
    std::snprintf(buf, sizeof buf, "wrong side | %.3g (%.2f %%) ... %.3g (%.2f %% of the diagonal; largest %.3g, %.2f %%)",
                  r->gap_min, r->gap_min * d, std::max(r->gap_p98, r->gap_min), std::max(r->gap_p98, r->gap_min) * d, r->gap_max,
                  r->gap_max * d);
    ui::text_disabled(ctx, buf);
    std::snprintf(buf, sizeof buf, "the hull's distance to the original: tight (blue) to loose (yellow), the wrong side red");
    ui::text_disabled(ctx, buf);
    pick(s, v);
    if (picked_) {
      std::snprintf(buf, sizeof buf, "under the mouse: %s %.4g (%.3f %% of the diagonal)", pick_gap_ < 0 ? "wrong side by" : "gap",
                    std::fabs(pick_gap_), std::fabs(pick_gap_) * d);
      ui::text(ctx, buf);
    } else {
      ui::text_disabled(ctx, "under the mouse: (move the mouse over the hull in the viewport)");
    }
  }

  // The violation regions, largest first.
  if (r) {
    ui::separator(ctx);
    std::snprintf(buf, sizeof buf, "%zu violation regions%s", r->regions.size(), r->regions.empty() ? "" : ", deepest first (click: frame it)");
    ui::text(ctx, buf);
    // Every region, in a scrolled list of at most ten rows.
    const double d = r->diagonal > 0 ? 100.0 / r->diagonal : 0.0;
    const float row = ctx.frame_height() + ctx.metrics().item_spacing_y;
    if (!r->regions.empty()) {
      ui::begin_child(ctx, "regions", {0.0f, row * static_cast<float>(std::min<std::size_t>(r->regions.size(), 10)) + 8.0f});
      for (std::size_t i = 0; i < r->regions.size(); ++i) {
        const InspectionRegion& g = r->regions[i];
        std::snprintf(buf, sizeof buf, "#%zu  out by %.3g (%.2f %%), area %.3g, %zu faces##region%zu", i + 1, g.excursion,
                      g.excursion * d, g.area, g.faces, i);
        if (ui::selectable(ctx, buf, selected_region_ == static_cast<int>(i))) {
          selected_region_ = static_cast<int>(i);
          const double pad = std::max(4.0 * g.excursion, 0.04 * r->diagonal);
          v.frame_lo = glm::dvec3(g.lo[0], g.lo[1], g.lo[2]) - glm::dvec3(pad);
          v.frame_hi = glm::dvec3(g.hi[0], g.hi[1], g.hi[2]) + glm::dvec3(pad);
          v.frame_box = true;
        }
      }
      ui::end_child(ctx);
    }
  }
  ui::separator(ctx);
  sequence_plot(ctx, s);
}

void NestingPanel::sequence_plot(ui::Context& ctx, Session& s) {
  switch (curve_job_.poll()) {
    case BackgroundJob<SequenceCurve>::Outcome::Done: curve_ = curve_job_.take_result(); break;
    default: break;
  }
  if (!curve_ && !curve_job_.running()) {
    if (!curve_wanted_) {
      if (ui::button(ctx, "Plot the volume ratio and the gap along the sequences")) curve_wanted_ = true;
      return;
    }
    // The worker walks a copy of the hull: the slider's hull stays the main thread's.
    auto hull = std::make_shared<ProgressiveHull>(s.hull());
    auto original = std::make_shared<const RawMesh>(s.original());
    const double v0 = s.original_volume();
    curve_job_.start([hull, original, v0](const CancelFlag& cancel, JobProgress& progress) {
      SequenceCurve c;
      ProgressiveHull& h = *hull;
      const SurfaceDistance to_original(*original, 0, &cancel);
      const double diagonal = bounding_box(*original).diagonal();
      for (const bool inner : {false, true}) {
        const int end = inner ? h.min_level() : h.max_level();
        const double full = static_cast<double>(h.faces_at_level(0));
        const double coarsest = static_cast<double>(h.faces_at_level(end));
        int last = 1 << 30;
        for (int i = 0; i <= 48; ++i) {
          throw_if_cancelled(&cancel);
          progress.set((inner ? 0.5 : 0.0) + i / 98.0, "volume and gap along the sequences");
          const double faces = full * std::pow(coarsest / full, i / 48.0);
          const int l = i == 0 ? 0 : h.level_for_faces(static_cast<std::size_t>(std::llround(faces)), inner);
          if (l == last) continue;
          last = l;
          h.set_level(l);
          const RawMesh level = h.mesh();
          const double ratio = v0 != 0 ? signed_volume(level) / v0 : 0.0;
          const double gap = one_sided_distance(level, to_original, 1, 1, 0, &cancel).max;
          (inner ? c.inner_faces : c.outer_faces).push_back(static_cast<double>(h.face_count()));
          (inner ? c.inner_ratio : c.outer_ratio).push_back(ratio);
          (inner ? c.inner_gap : c.outer_gap).push_back(diagonal > 0 ? 100.0 * gap / diagonal : 0.0);
          (inner ? c.inner_levels : c.outer_levels).push_back(l);
        }
      }
      return c;
    });
  }
  if (curve_job_.running()) {
    ui::progress_bar(ctx, static_cast<float>(curve_job_.fraction()), {-1.0f, 0.0f}, "volume and gap along the sequences");
    if (ui::button(ctx, "Cancel##curve")) {
      curve_job_.cancel();
      curve_wanted_ = false;
    }
    return;
  }
  if (!curve_) return;
  // A click on a curve's point moves the slider to that level.
  auto go_to_clicked_level = [&](const ui::PlotResult& pr) {
    if (!pr.hovered || !ctx.mouse_pressed() || pr.hovered_series > 1) return;
    const std::vector<int>& levels = pr.hovered_series == 0 ? curve_->outer_levels : curve_->inner_levels;
    if (pr.hovered_index >= 0 && pr.hovered_index < static_cast<int>(levels.size())) s.set_level(levels[pr.hovered_index]);
  };
  ui::PlotAxes axes;
  axes.x_label = "faces";
  axes.y_label = "volume / original's";
  axes.log_x = true;
  if (ui::begin_plot(ctx, "Volume ratio along the sequences (click: go there)", {0.0f, 0.0f}, axes)) {
    const SequenceCurve& c = *curve_;
    ui::plot_line(ctx, "outer", c.outer_faces.data(), c.outer_ratio.data(), static_cast<int>(c.outer_faces.size()));
    ui::plot_line(ctx, "inner", c.inner_faces.data(), c.inner_ratio.data(), static_cast<int>(c.inner_faces.size()));
    const double cur_x = static_cast<double>(s.coarse().face_count());
    const double cur_y = s.original_volume() != 0 ? s.coarse_volume() / s.original_volume() : 0.0;
    ui::plot_scatter(ctx, "current", &cur_x, &cur_y, 1);
    const ui::PlotResult& pr = ui::end_plot(ctx);
    ctx.log_item("sequence plot", pr.area);
    go_to_clicked_level(pr);
  }
  ui::PlotAxes gap_axes;
  gap_axes.x_label = "faces";
  gap_axes.y_label = "largest gap, % of the diagonal";
  gap_axes.log_x = true;
  if (ui::begin_plot(ctx, "Largest gap to the original along the sequences (click: go there)", {0.0f, 0.0f}, gap_axes)) {
    const SequenceCurve& c = *curve_;
    ui::plot_line(ctx, "outer", c.outer_faces.data(), c.outer_gap.data(), static_cast<int>(c.outer_faces.size()));
    ui::plot_line(ctx, "inner", c.inner_faces.data(), c.inner_gap.data(), static_cast<int>(c.inner_faces.size()));
    const ui::PlotResult& pr = ui::end_plot(ctx);
    ctx.log_item("gap plot", pr.area);
    go_to_clicked_level(pr);
  }
}

void NestingPanel::collapse_ui(ui::Context& ctx, Session& s) {
  ui::checkbox(ctx, "one collapse, step by step", &show_collapse_);
  if (!show_collapse_) return;
  if (s.external() >= 0 || s.level() == 0) {
    ui::text_disabled(ctx, "a level of the built sequence: choose one on the Hull slider");
    return;
  }
  const int level = s.level();
  if (step_key_ != level) {
    const int step = level > 0 ? 1 : -1;
    const RawMesh before = s.mesh_at_level(level - step);
    step_ = compare_levels(before, s.coarse(), level);
    step_.original_volume = s.original_volume();
    step_key_ = level;
  }
  collapse_view_text(ctx, step_);
  const int toward = level > 0 ? 1 : -1;
  if (ui::button(ctx, "< one collapse back")) s.set_level(level - toward);
  ui::same_line(ctx);
  if (ui::button(ctx, "one collapse on >")) s.set_level(level + toward);
}

void NestingPanel::pick(Session& s, SharedView& v) {
  picked_ = false;
  const HullInspection* r = s.inspection();
  if (!r || v.viewport_mouse_x < 0 || v.viewport_w <= 0 || v.viewport_h <= 0) return;
  const RenderCamera cam = view_camera(v, v.viewport_w, v.viewport_h);
  const SilhouetteClippingScene& sc = s.scene();
  const glm::dvec3 centre(sc.silhouette_mesh.centre[0], sc.silhouette_mesh.centre[1], sc.silhouette_mesh.centre[2]);
  const glm::dmat4 mvp = glm::dmat4(camera_projection(cam, centre, sc.view_radius)) * glm::dmat4(camera_model_view(cam, glm::dvec3(0.0)));
  const glm::dmat4 inv = glm::inverse(mvp);
  const double nx = 2.0 * (v.viewport_mouse_x + 0.5) / v.viewport_w - 1.0, ny = 1.0 - 2.0 * (v.viewport_mouse_y + 0.5) / v.viewport_h;
  glm::dvec4 a = inv * glm::dvec4(nx, ny, -1.0, 1.0), b = inv * glm::dvec4(nx, ny, 1.0, 1.0);
  const glm::dvec3 o = glm::dvec3(a) / a.w, e = glm::dvec3(b) / b.w, d = e - o;
  const RawMesh& m = r->display;
  if (r->display_gap.size() != m.vertex_count()) return;
  double best = 1e300;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const std::uint32_t* t = &m.triangles[3 * f];
    const glm::dvec3 p0(m.positions[3 * t[0]], m.positions[3 * t[0] + 1], m.positions[3 * t[0] + 2]);
    const glm::dvec3 p1(m.positions[3 * t[1]], m.positions[3 * t[1] + 1], m.positions[3 * t[1] + 2]);
    const glm::dvec3 p2(m.positions[3 * t[2]], m.positions[3 * t[2] + 1], m.positions[3 * t[2] + 2]);
    const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0, pv = glm::cross(d, e2);
    const double det = glm::dot(e1, pv);
    if (std::fabs(det) < 1e-300) continue;
    const glm::dvec3 tv = o - p0;
    const double u = glm::dot(tv, pv) / det;
    if (u < 0 || u > 1) continue;
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double w = glm::dot(d, qv) / det;
    if (w < 0 || u + w > 1) continue;
    const double tt = glm::dot(e2, qv) / det;
    if (tt < 0 || tt >= best) continue;
    best = tt;
    pick_point_ = o + tt * d;
    pick_gap_ = (1 - u - w) * r->display_gap[t[0]] + u * r->display_gap[t[1]] + w * r->display_gap[t[2]];
    picked_ = true;
  }
}

void NestingPanel::prepare_gl(Session& s) {
  if (free_gl_later_ || uploaded_for_ != &s) free_gl();
  uploaded_for_ = &s;
  if (!pass_.program) pass_ = create_inspect_pass();
  const HullInspection* r = s.inspection();
  const long long key = s.view_key() * 2 + (r ? 1 : 0);
  if (original_key_ != key) {
    // The original grey with its wrong-side vertices red; and, for the pass through the hull,
    // only its faces with a wrong-side corner (the rest of the original is not drawn twice).
    const RawMesh& o = s.original();
    std::vector<float> c(4 * o.vertex_count());
    for (std::size_t i = 0; i < o.vertex_count(); ++i) {
      const bool wrong = r && i < r->wrong_side.size() && r->wrong_side[i];
      for (int k = 0; k < 3; ++k) c[4 * i + k] = wrong ? kWrong[k] : 0.52f;
      c[4 * i + 3] = 1.0f;
    }
    if (original_.mesh.vao == 0)
      original_ = upload_coloured_mesh(o.positions.data(), o.vertex_count(), o.triangles.data(), o.face_count(), c.data());
    else
      set_colours(original_, c.data());
    std::vector<double> p;
    std::vector<std::uint32_t> t, index(o.vertex_count(), UINT32_MAX);
    if (r && r->wrong_side.size() == o.vertex_count())
      for (std::size_t f = 0; f < o.face_count(); ++f) {
        const std::uint32_t* q = &o.triangles[3 * f];
        if (!r->wrong_side[q[0]] && !r->wrong_side[q[1]] && !r->wrong_side[q[2]]) continue;
        for (int k = 0; k < 3; ++k) {
          if (index[q[k]] == UINT32_MAX) {
            index[q[k]] = static_cast<std::uint32_t>(p.size() / 3);
            p.insert(p.end(), {o.positions[3 * q[k]], o.positions[3 * q[k] + 1], o.positions[3 * q[k] + 2]});
          }
          t.push_back(index[q[k]]);
        }
      }
    std::vector<float> red(4 * (p.size() / 3));
    for (std::size_t i = 0; i < p.size() / 3; ++i) std::copy(kWrong, kWrong + 3, &red[4 * i]), red[4 * i + 3] = 1.0f;
    destroy_coloured_mesh(original_red_);
    if (!t.empty()) original_red_ = upload_coloured_mesh(p.data(), p.size() / 3, t.data(), t.size() / 3, red.data());
    original_key_ = key;
  }
  if (hull_key_ != key) {
    // The gap map draws the inspection's finer mesh; the X-ray the hull itself.
    const bool gap = view_ == 2 && r && r->display_gap.size() == r->display.vertex_count();
    const RawMesh& h = gap ? r->display : s.coarse();
    std::vector<float> c(4 * h.vertex_count());
    // The ramp from the smallest gap to the 98th percentile (a few loose corners would leave
    // the rest of the hull in one colour), what lies above at the ramp's top.
    const double top = gap ? std::max(r->gap_p98, r->gap_min) : 1.0;
    const double lo = gap ? r->gap_min : 0.0, span = gap && top > r->gap_min ? top - r->gap_min : 1.0;
    for (std::size_t i = 0; i < h.vertex_count(); ++i) {
      float* q = &c[4 * i];
      if (gap) {
        if (r->display_gap[i] < 0) std::copy(kWrong, kWrong + 3, q);
        else gap_colour((r->display_gap[i] - lo) / span, q);
      } else {
        q[0] = 0.25f, q[1] = 0.55f, q[2] = 0.95f;  // X-ray: the hull in blue
      }
      q[3] = 1.0f;
    }
    destroy_coloured_mesh(hull_);
    hull_ = upload_coloured_mesh(h.positions.data(), h.vertex_count(), h.triangles.data(), h.face_count(), c.data());
    hull_key_ = key;
    hull_view_ = view_;
  }
}

void NestingPanel::draw_viewport(Session& s, SharedView& /*v*/, const RenderCamera& cam) {
  if (!s.inspection() && !s.inspection_pending()) s.request_inspection();
  if (hull_view_ != view_) hull_key_ = kNone;
  prepare_gl(s);
  const SilhouetteClippingScene& sc = s.scene();
  const glm::dvec3 centre(sc.silhouette_mesh.centre[0], sc.silhouette_mesh.centre[1], sc.silhouette_mesh.centre[2]);
  const glm::mat4 proj = camera_projection(cam, centre, sc.view_radius);
  const glm::mat4 mv_o = camera_model_view(cam, original_.mesh.origin), mv_h = camera_model_view(cam, hull_.mesh.origin);
  const bool inner = s.current_inner();
  InspectStyle opaque, glass;
  glass.alpha = 0.35f;
  glass.depth_write = false;
  InspectStyle through = glass;
  through.alpha = 0.85f;
  through.depth_test = false;
  if (view_ == 1) {
    if (!inner) {
      draw_coloured(pass_, original_, mv_o, proj, opaque);
      draw_coloured(pass_, hull_, mv_h, proj, glass);
    } else {
      draw_coloured(pass_, hull_, mv_h, proj, opaque);
      InspectStyle g = glass;
      g.alpha = 0.3f;
      draw_coloured(pass_, original_, mv_o, proj, g);
    }
    // The wrong side, through everything.
    if (original_red_.mesh.vao)
      draw_coloured(pass_, original_red_, camera_model_view(cam, original_red_.mesh.origin), proj, through);
  } else {
    if (!inner) {
      // The hull alone: where the original comes out through it, the hull's own points are
      // inside the original, on the wrong side, red (70,000 faces of the original not drawn:
      // the frame costs half as much on software GL).
      draw_coloured(pass_, hull_, mv_h, proj, opaque);
    } else {
      draw_coloured(pass_, hull_, mv_h, proj, opaque);
      InspectStyle g = glass;
      g.alpha = 0.25f;
      draw_coloured(pass_, original_, mv_o, proj, g);
    }
  }
}

void NestingPanel::draw_3d(Session& s, SharedView& /*v*/, const RenderCamera& cam) {
  // The planes of the shown collapse's linear program: each constraint face, enlarged about its
  // centroid, translucent.
  if (!show_collapse_ || !step_.valid || step_key_ != s.level() || s.external() >= 0 || !s.ready()) return;
  if (free_gl_later_ || uploaded_for_ != &s) free_gl();
  uploaded_for_ = &s;
  if (!pass_.program) pass_ = create_inspect_pass();
  if (planes_key_ != step_key_) {
    std::vector<double> p;
    std::vector<std::uint32_t> t;
    std::vector<float> c;
    const std::size_t n = step_.before.size() / 3;
    for (std::size_t f = 0; f < n; ++f) {
      const glm::dvec3 g = (step_.before[3 * f] + step_.before[3 * f + 1] + step_.before[3 * f + 2]) / 3.0;
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3 q = g + 2.5 * (step_.before[3 * f + k] - g);
        p.insert(p.end(), {q.x, q.y, q.z});
        t.push_back(static_cast<std::uint32_t>(3 * f + k));
        float col[3];
        gap_colour(static_cast<double>(f) / std::max<std::size_t>(1, n - 1), col);
        c.insert(c.end(), {col[0], col[1], col[2], 1.0f});
      }
    }
    destroy_coloured_mesh(planes_);
    planes_ = upload_coloured_mesh(p.data(), p.size() / 3, t.data(), n, c.data());
    planes_key_ = step_key_;
  }
  const SilhouetteClippingScene& sc = s.scene();
  const glm::dvec3 centre(sc.silhouette_mesh.centre[0], sc.silhouette_mesh.centre[1], sc.silhouette_mesh.centre[2]);
  InspectStyle st;
  st.alpha = 0.3f;
  st.depth_write = false;
  st.flat = true;
  draw_coloured(pass_, planes_, camera_model_view(cam, planes_.mesh.origin), camera_projection(cam, centre, sc.view_radius), st);
}

void NestingPanel::overlay(Session& s, SharedView& /*v*/, Overlay& o) {
  if (!s.ready()) return;
  const double d = 0.02 * s.scene().silhouette_mesh.radius;
  auto cross = [&](const glm::dvec3& p, float r, float g, float b, double size) {
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 e(0.0);
      e[k] = size;
      o.point(p - e), o.point(p + e), o.colour(r, g, b);
    }
  };
  if (view_ == 2 && picked_) cross(pick_point_, 1.0f, 1.0f, 1.0f, d);
  // The selected violation's deepest point, yellow.
  const HullInspection* r = s.inspection();
  if (r && selected_region_ >= 0 && selected_region_ < static_cast<int>(r->regions.size())) {
    const double* p = r->regions[static_cast<std::size_t>(selected_region_)].point;
    cross(glm::dvec3(p[0], p[1], p[2]), 1.0f, 0.9f, 0.1f, d);
  }
  if (show_collapse_ && step_.valid && step_key_ == s.level() && s.external() < 0) collapse_view_overlay(step_, d, o);
}

}  // namespace

std::unique_ptr<Panel> make_nesting_panel() { return std::make_unique<NestingPanel>(); }

}  // namespace silclip
