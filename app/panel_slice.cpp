// silclip — the Slice panel: a plane through the model, axis-aligned (x, y or z, its position on
// a slider across the bounding box) or free (its normal by two angles), and the cross-section
// curves of the inner hull, the original and the outer hull (geom/plane_section.h), drawn over
// the viewport and in the panel's own 2D view (ui/plot: the wheel zooms about the mouse), where
// the nesting reads directly: the original's curve between the inner's and the outer's.
// The hulls are those of the shown level's face count (an external hull stands for its side;
// the other side is the sequence's level of as many faces). "sweep" moves the plane a step a
// frame through the model. Options: axis (0-3), at (0-1000), show, sweep (0/1),
// zoom (% of the fitted view, about the sections' centre).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "geom/plane_section.h"
#include "mesh/mesh_measures.h"
#include "panel.h"
#include "ui/layout.h"
#include "ui/plot.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

class SlicePanel final : public Panel {
 public:
  const char* name() const override { return "Slice"; }
  void ui(ui::Context& ctx, Session& s, SharedView& v) override;
  void overlay(Session& s, SharedView& v, Overlay& o) override;
  void model_replaced() override {
    view_half_ = 0;
    fitted_for_area_ = false;
    inner_key_ = outer_key_ = kNone;
    section_valid_ = false;
    box_valid_ = false;
  }
  void save_options(PanelOptions& out) const override {
    out.emplace_back("axis", std::to_string(axis_));
    out.emplace_back("at", std::to_string(static_cast<int>(std::lround(at_ * 1000.0f))));
    out.emplace_back("show", show_ ? "1" : "0");
    out.emplace_back("sweep", sweep_ ? "1" : "0");
    out.emplace_back("zoom", std::to_string(static_cast<int>(std::lround(zoom_ * 100.0))));
  }
  void load_options(const PanelOptions& in) override {
    read_int_option(in, "axis", 0, 3, &axis_);
    int at = static_cast<int>(std::lround(at_ * 1000.0f));
    read_int_option(in, "at", 0, 1000, &at);
    at_ = at / 1000.0f;
    read_bool_option(in, "show", &show_);
    read_bool_option(in, "sweep", &sweep_);
    int zoom = static_cast<int>(std::lround(zoom_ * 100.0));
    read_int_option(in, "zoom", 10, 100000, &zoom);
    zoom_ = zoom / 100.0;
  }
  // For the tests: the last sections' segment counts (inner, original, outer) and their time.
  double last_section_ms = 0;

 private:
  static constexpr int kNone = std::numeric_limits<int>::min();
  void update(Session& s);
  SectionPlane plane(const Session& s) const;

  int axis_ = 2;            // 0 x, 1 y, 2 z, 3 free
  float at_ = 0.5f;         // across the box along the normal
  float yaw_ = 0.6f, pitch_ = 0.4f;  // the free plane's normal
  bool show_ = true;        // over the viewport (while the panel is showing)
  bool visible_ = false;    // its ui() ran this frame
  bool sweep_ = false;      // the position moves a step each frame

  bool box_valid_ = false;
  BoundingBox box_;
  int inner_key_ = kNone, outer_key_ = kNone;  // what inner_/outer_ are of (view keys)
  RawMesh inner_, outer_;
  bool section_valid_ = false;
  int sec_axis_ = -1, sec_inner_ = kNone, sec_outer_ = kNone;
  float sec_at_ = -1, sec_yaw_ = -1, sec_pitch_ = -1;
  PlaneSection sections_[3];  // inner, original, outer
  SectionPlane plane_;

  // The 2D view: centre (u, v) and half-width of what is shown.
  double view_u_ = 0, view_v_ = 0, view_half_ = 0;
  double zoom_ = 1.0;  // over the fitted view (the wheel; kept as an option, in %)
  ui::Rect plot_area_{};
  bool fitted_for_area_ = false;
};

SectionPlane SlicePanel::plane(const Session& /*s*/) const {
  const double lo[3] = {box_.min[0], box_.min[1], box_.min[2]}, hi[3] = {box_.max[0], box_.max[1], box_.max[2]};
  if (axis_ < 3) {
    // Inside the box by a hair, so the ends of the slider still cut something.
    const double t = 0.001 + 0.998 * at_;
    return axis_plane(axis_, lo[axis_] + t * (hi[axis_] - lo[axis_]));
  }
  const double n[3] = {std::cos(pitch_) * std::cos(yaw_), std::sin(pitch_), std::cos(pitch_) * std::sin(yaw_)};
  // Along n across the box's extent about its centre.
  double c[3], half = 0;
  for (int k = 0; k < 3; ++k) c[k] = 0.5 * (lo[k] + hi[k]), half += 0.5 * (hi[k] - lo[k]) * std::fabs(n[k]);
  const double t = (2.0 * at_ - 1.0) * half * 0.998;
  const double p[3] = {c[0] + t * n[0], c[1] + t * n[1], c[2] + t * n[2]};
  return point_normal_plane(p, n);
}

void SlicePanel::update(Session& s) {
  if (!box_valid_) {
    box_ = bounding_box(s.original());
    box_valid_ = true;
  }
  // The hulls of the shown level's face count, both sides.
  const std::size_t faces = s.coarse().face_count();
  const bool ext = s.external() >= 0;
  const bool ext_inner = ext && s.current_inner();
  const int in_level = s.showing_original() ? 0 : (ext ? (ext_inner ? kNone : s.hull().level_for_faces(faces, true))
                                                       : (s.level() < 0 ? s.level() : s.hull().level_for_faces(faces, true)));
  const int out_level = s.showing_original() ? 0 : (ext ? (!ext_inner ? kNone : s.hull().level_for_faces(faces, false))
                                                        : (s.level() > 0 ? s.level() : s.hull().level_for_faces(faces, false)));
  // An external hull's key also says its side (the user may change it).
  const int ext_key = -(2 * s.view_key() + (ext_inner ? 1 : 0)) - 1000000;
  const int in_key = in_level == kNone ? ext_key : in_level;
  const int out_key = out_level == kNone ? ext_key : out_level;
  if (inner_key_ != in_key) {
    inner_ = in_level == kNone ? s.coarse() : (in_level == s.level() && !ext ? s.coarse() : s.mesh_at_level(in_level));
    inner_key_ = in_key;
  }
  if (outer_key_ != out_key) {
    outer_ = out_level == kNone ? s.coarse() : (out_level == s.level() && !ext ? s.coarse() : s.mesh_at_level(out_level));
    outer_key_ = out_key;
  }
  if (section_valid_ && sec_axis_ == axis_ && sec_at_ == at_ && sec_yaw_ == yaw_ && sec_pitch_ == pitch_ &&
      sec_inner_ == inner_key_ && sec_outer_ == outer_key_)
    return;
  const auto t0 = std::chrono::steady_clock::now();
  plane_ = plane(s);
  const RawMesh* meshes[3] = {&inner_, &s.original(), &outer_};
  for (int i = 0; i < 3; ++i)
    sections_[i] = section_by_plane(meshes[i]->positions.data(), meshes[i]->vertex_count(), meshes[i]->triangles.data(),
                                    meshes[i]->face_count(), plane_);
  last_section_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  section_valid_ = true;
  sec_axis_ = axis_, sec_at_ = at_, sec_yaw_ = yaw_, sec_pitch_ = pitch_, sec_inner_ = inner_key_, sec_outer_ = outer_key_;
}

void SlicePanel::ui(ui::Context& ctx, Session& s, SharedView& /*v*/) {
  what_is_this(ctx, "3", "a plane's sections of the hulls and the original",
               "The sections of the inner hull, the original and the outer hull: three nested curves when the hulls "
               "are nested. The plane is perpendicular to the axis chosen, at the position given. Nested hulls give nested "
               "curves: the inner hull's inside the original's inside the outer hull's. A curve that crosses "
               "another is a place where a hull leaves the original (the Nesting panel says how far).");
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  visible_ = true;
  ui::radio_button(ctx, "x", &axis_, 0);
  ui::same_line(ctx);
  ui::radio_button(ctx, "y", &axis_, 1);
  ui::same_line(ctx);
  ui::radio_button(ctx, "z", &axis_, 2);
  ui::same_line(ctx);
  ui::radio_button(ctx, "free", &axis_, 3);
  ui::same_line(ctx);
  ui::checkbox(ctx, "over the viewport", &show_);
  ui::same_line(ctx);
  const double diag = box_valid_ ? box_.diagonal() : 1.0;
  if (ui::button(ctx, "Whole section")) view_u_ = view_v_ = 0, view_half_ = 0, zoom_ = 1.0;
  ui::slider_float(ctx, "position", &at_, 0.0f, 1.0f, "%.3f");
  ui::same_line(ctx);
  ui::checkbox(ctx, "sweep", &sweep_);
  ui::item_tooltip(ctx, "moves the plane through the model, a step a frame");
  if (sweep_) at_ = at_ >= 1.0f ? 0.0f : std::min(1.0f, at_ + 0.004f);
  if (axis_ == 3) {
    ui::slider_float(ctx, "normal yaw", &yaw_, -3.14159f, 3.14159f, "%.2f");
    ui::slider_float(ctx, "normal pitch", &pitch_, -1.5707f, 1.5707f, "%.2f");
  }
  update(s);
  char buf[240];
  std::snprintf(buf, sizeof buf, "inner %zu, original %zu, outer %zu segments (%.1f ms); the wheel zooms",
                sections_[0].size(), sections_[1].size(), sections_[2].size(), last_section_ms);
  ui::same_line(ctx);
  ui::text_disabled(ctx, buf);

  // The 2D view: the plane's (u, v) coordinates, equal scales, the wheel zooms about the mouse.
  double e1[3], e2[3];
  plane_basis(plane_, e1, e2);
  (void)diag;
  // The plane's origin: the projection of the box centre, so (0, 0) is the middle of the model.
  const auto c = box_.centre();
  double n[3];
  plane_.normal(n);
  double oc = 0;
  for (int k = 0; k < 3; ++k) oc += (c[k] - plane_.a[k]) * n[k];
  double origin[3];
  for (int k = 0; k < 3; ++k) origin[k] = c[k] - oc * n[k];
  if (view_half_ <= 0) {
    // Fit the three sections (the whole box's diagonal when there is none).
    double lo_u = 1e300, hi_u = -1e300, lo_v = 1e300, hi_v = -1e300;
    for (const PlaneSection& sec : sections_)
      for (std::size_t j = 0; j < 2 * sec.size(); ++j) {
        double u = 0, w = 0;
        for (int k = 0; k < 3; ++k) {
          const double d = sec.segments[3 * j + k] - origin[k];
          u += d * e1[k], w += d * e2[k];
        }
        lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u), lo_v = std::min(lo_v, w), hi_v = std::max(hi_v, w);
      }
    const double aspect = plot_area_.width() > 0 ? plot_area_.height() / plot_area_.width() : 0.5;
    if (hi_u >= lo_u) {
      view_u_ = 0.5 * (lo_u + hi_u), view_v_ = 0.5 * (lo_v + hi_v);
      view_half_ = 0.55 * std::max(hi_u - lo_u, (hi_v - lo_v) / aspect) / zoom_;
    } else {
      view_u_ = view_v_ = 0, view_half_ = 0.55 * box_.diagonal();
    }
    if (!(view_half_ > 0)) view_half_ = 1.0;
    fitted_for_area_ = plot_area_.width() > 0;
  }
  const ui::Vec2 m = ctx.mouse_pos();
  if (plot_area_.width() > 0 && ctx.is_current_window_hovered() && plot_area_.contains(m) && ctx.wheel_available()) {
    const double f = std::pow(0.8, static_cast<double>(ctx.input.wheel.y));
    const double aspect = plot_area_.height() / std::max(1.0f, plot_area_.width());
    const double mu = view_u_ + view_half_ * (2.0 * (m.x - plot_area_.x0) / plot_area_.width() - 1.0);
    const double mv = view_v_ + view_half_ * aspect * (1.0 - 2.0 * (m.y - plot_area_.y0) / plot_area_.height());
    view_u_ = mu + (view_u_ - mu) * f;
    view_v_ = mv + (view_v_ - mv) * f;
    view_half_ *= f;
    zoom_ = std::min(1000.0, std::max(0.1, zoom_ / f));
    ctx.consume_wheel();
  }
  ui::PlotAxes axes;
  axes.x_label = axis_ == 0 ? "y" : axis_ == 1 ? "z" : axis_ == 2 ? "x" : "u";
  axes.y_label = axis_ == 0 ? "z" : axis_ == 1 ? "x" : axis_ == 2 ? "y" : "v";
  const double aspect = plot_area_.width() > 0 ? plot_area_.height() / plot_area_.width() : 0.8;
  axes.x_min = view_u_ - view_half_, axes.x_max = view_u_ + view_half_;
  axes.y_min = view_v_ - view_half_ * aspect, axes.y_max = view_v_ + view_half_ * aspect;
  const float h = std::max(100.0f, ctx.current_window()->content_rect.y1 - ctx.current_window()->cursor_y - 4.0f);
  if (ui::begin_plot(ctx, "##section", {0.0f, h}, axes)) {
    static const char* const kNames[3] = {"inner hull", "original", "outer hull"};
    std::vector<double> us, vs;
    for (int i = 0; i < 3; ++i) {
      us.clear(), vs.clear();
      const PlaneSection& sec = sections_[i];
      us.reserve(3 * sec.size()), vs.reserve(3 * sec.size());
      for (std::size_t j = 0; j < sec.size(); ++j) {
        for (int e = 0; e < 2; ++e) {
          double u = 0, w = 0;
          for (int k = 0; k < 3; ++k) {
            const double d = sec.segments[6 * j + 3 * e + k] - origin[k];
            u += d * e1[k], w += d * e2[k];
          }
          us.push_back(u), vs.push_back(w);
        }
        us.push_back(std::nan("")), vs.push_back(std::nan(""));
      }
      ui::plot_line(ctx, kNames[i], us.data(), vs.data(), static_cast<int>(us.size()));
    }
    const ui::PlotResult& pr = ui::end_plot(ctx);
    plot_area_ = pr.area;
    if (!fitted_for_area_) view_half_ = 0;  // fitted before the view's size was known: fit again
    ctx.log_item("section view", pr.area);
  }
}

void SlicePanel::overlay(Session& s, SharedView& /*v*/, Overlay& o) {
  // Over the viewport while the panel is in front (its ui() ran this frame).
  const bool visible = visible_;
  visible_ = false;
  if (!show_ || !visible || !s.ready()) return;
  update(s);
  // The 2D view's colours (the plot palette, in submission order).
  for (int i = 0; i < 3; ++i) {
    const ui::Color pc = ui::plot_palette_color(i);
    const float col[3] = {(pc & 255u) / 255.0f, ((pc >> 8) & 255u) / 255.0f, ((pc >> 16) & 255u) / 255.0f};
    const PlaneSection& sec = sections_[i];
    for (std::size_t j = 0; j < sec.size(); ++j) {
      const double* q = &sec.segments[6 * j];
      o.point({q[0], q[1], q[2]});
      o.point({q[3], q[4], q[5]});
      o.colour(col[0], col[1], col[2]);
    }
  }
  // The plane's outline: a square across the box.
  double e1[3], e2[3];
  plane_basis(plane_, e1, e2);
  const auto c = box_.centre();
  double n[3];
  plane_.normal(n);
  double oc = 0;
  for (int k = 0; k < 3; ++k) oc += (c[k] - plane_.a[k]) * n[k];
  const glm::dvec3 origin(c[0] - oc * n[0], c[1] - oc * n[1], c[2] - oc * n[2]);
  const double r = 0.45 * box_.diagonal();
  const glm::dvec3 u(e1[0], e1[1], e1[2]), w(e2[0], e2[1], e2[2]);
  const glm::dvec3 corners[4] = {origin + r * (u + w), origin + r * (-u + w), origin + r * (-u - w), origin + r * (u - w)};
  for (int k = 0; k < 4; ++k) o.point(corners[k]), o.point(corners[(k + 1) % 4]), o.colour(0.8f, 0.8f, 0.3f);
}

}  // namespace

std::unique_ptr<Panel> make_slice_panel() { return std::make_unique<SlicePanel>(); }

}  // namespace silclip
