// silclip — the Contours panel: the viewport's silhouette joined into closed contours (paper 6:
// directed silhouette edges chained on their source vertex) and split into loops no longer than
// the loop length, with each contour drawn in the image plane. "Step through" walks the first two
// stages of the Stencil panel's step-through: the contours chained one at a time, then the loops
// of the decomposition one at a time (the current one and the eleven before it plotted; Space,
// PageUp and PageDown while the mouse is over the panel). Owns the buffer the extraction writes
// (room for every edge, kept, so a frame does not allocate and clear megabytes).
#include <algorithm>
#include <cstdio>
#include <numeric>

#include <glm/gtc/matrix_transform.hpp>

#include "panel.h"
#include "step_through.h"
#include "silhouette/flat_forest.h"
#include "stencil/contours.h"
#include "stencil/loop_decomposition.h"
#include "ui/layout.h"
#include "ui/plot.h"
#include "ui/table.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

class ContoursPanel final : public Panel {
 public:
  const char* name() const override { return "Contours"; }
  void ui(ui::Context& ctx, Session& s, SharedView& v) override;
  void save_options(PanelOptions& out) const override {
    out.emplace_back("step", stepping_ ? "1" : "0");
    out.emplace_back("speed", std::to_string(static_cast<int>(steps_.speed)));
  }
  void load_options(const PanelOptions& in) override {
    read_bool_option(in, "step", &stepping_);
    int speed = static_cast<int>(steps_.speed);
    read_int_option(in, "speed", 1, 60, &speed);
    steps_.speed = speed;
  }
  void model_replaced() override { steps_.pause(); }

 private:
  std::vector<std::uint64_t> edges_;  // the view's directed silhouette edges
  bool stepping_ = false;             // the plot shows the step-through's loops
  StepThrough steps_;                 // stages: contours chained, loops decomposed
};

void ContoursPanel::ui(ui::Context& ctx, Session& s, SharedView& v) {
  what_is_this(ctx, "6", "the silhouette chained into loops",
               "The silhouette edges chained end to start into closed contours, long ones halved into loops; each "
               "loop becomes a fan (the Stencil panel). Contours longer than the loop length are halved by chords that cancel in the winding number, so "
               "the stencil is unchanged and no fan has long thin triangles. Each loop is drawn in its own colour.");
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  if (!s.has_forest()) {  // no silhouette without it
    ui::text_wrapped_disabled(ctx, s.hull_note());
    return;
  }
  SilhouetteClippingScene& sc = s.scene();
  int max_loop = static_cast<int>(sc.max_loop_length);
  if (ui::slider_int(ctx, "loop length", &max_loop, 0, 512, max_loop < 3 ? "no decomposition" : "%d edges"))
    sc.max_loop_length = static_cast<std::size_t>(max_loop < 3 ? 0 : max_loop);

  // The viewport's eye, the same extraction as the frame (so the same edges).
  const int w = std::max(v.viewport_w, 1), h = std::max(v.viewport_h, 1);
  const RenderCamera cam = view_camera(v, w, h);
  const double eye_d[3] = {cam.eye.x, cam.eye.y, cam.eye.z};
  float eye[3];
  eye_to_local(sc.silhouette_mesh, eye_d, eye);
  std::vector<std::uint64_t>& edges = edges_;
  if (edges.size() < sc.silhouette_mesh.edge_count() + 1) edges.resize(sc.silhouette_mesh.edge_count() + 1);
  const std::size_t n = extract_silhouette(sc.forest, eye, edges.data());
  const Contours contours = build_contours(edges.data(), n);
  const Contours loops = sc.max_loop_length >= 3 ? decompose_loops(contours, sc.max_loop_length) : contours;
  char buf[300];
  std::snprintf(buf, sizeof buf, "%zu silhouette edges in %zu contours; %zu loops after decomposition", n,
                contours.loops(), loops.loops());
  ui::text(ctx, buf);

  ui::checkbox(ctx, "step through", &stepping_);
  ui::item_tooltip(ctx, "The contours one at a time as they are chained, then the loops of the decomposition");
  steps_.set_stages({contours.loops(), sc.max_loop_length >= 3 ? loops.loops() : 0});
  if (stepping_) {
    ui::same_line(ctx);
    const bool keys = ctx.shortcuts_available() && ctx.is_current_window_hovered();
    step_controls(ctx, steps_, v, keys, "the first contour", "the last loop", "contours");
    const bool chain = steps_.stage() == 0;
    const Contours& c = chain ? contours : loops;
    if (!steps_.empty())
      std::snprintf(buf, sizeof buf, "%s %zu of %zu (%zu edges)%s", chain ? "Contours chained: contour" : "Loops decomposed: loop",
                    steps_.index() + 1, c.loops(), c.loop_size(steps_.index()),
                    chain ? ", in the order the walk closes them" : ", in the order the fans are drawn");
    else
      std::snprintf(buf, sizeof buf, "no silhouette from this eye");
    const float text_top = ctx.current_window()->cursor_y;
    ui::text(ctx, buf);
    if (ctx.item_log_enabled) {  // where the step-through stands, for tests driving the window
      std::snprintf(buf, sizeof buf, "contours step %zu/%zu stage %d", steps_.position() + 1, steps_.total(),
                    steps_.stage());
      ctx.log_item(buf, {ctx.current_window()->content_rect.x0, text_top, ctx.current_window()->content_rect.x1,
                         ctx.current_window()->cursor_y});
    }
  }

  // The contours by length, longest first.
  std::vector<std::size_t> order(contours.loops());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return contours.loop_size(a) > contours.loop_size(b); });

  // Each contour in the image plane (x right, y up), the longest 12.
  const glm::dvec3 centre(sc.silhouette_mesh.centre[0], sc.silhouette_mesh.centre[1], sc.silhouette_mesh.centre[2]);
  const glm::mat4 mvp = camera_projection(cam, centre, sc.silhouette_mesh.radius) * camera_model_view(cam, glm::dvec3(0.0));
  const std::vector<double>& P = s.original().positions;
  ui::PlotAxes axes;
  axes.x_label = "image x (pixels)";
  axes.y_label = "image y";
  axes.legend = false;
  // The viewport's whole image, so the contours keep their shape and place (the plot's area is
  // about as wide as the panel: its height follows the viewport's aspect).
  axes.x_min = -0.5 * w, axes.x_max = 0.5 * w;
  axes.y_min = -0.5 * h, axes.y_max = 0.5 * h;
  const float pw = std::max(1.0f, ctx.current_window()->content_rect.width() - 4.0f * ctx.frame_height());
  const float ph = std::max(ctx.frame_height() * 6.0f, pw * static_cast<float>(h) / static_cast<float>(w) + 4.0f * ctx.frame_height());
  // What the plot shows: the longest 12 contours, or the step's loop and the eleven before it.
  const bool step_view = stepping_ && !steps_.empty();
  const Contours& shown = step_view && steps_.stage() == 1 ? loops : contours;
  std::vector<std::size_t> plotted;
  if (step_view)
    for (std::size_t k = steps_.index() + 1; k-- > 0 && plotted.size() < 12;) plotted.push_back(k);
  else
    plotted.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(order.size(), 12)));
  if (ui::begin_plot(ctx, "contours in the image plane", {0.0f, std::round(ph)}, axes)) {
    std::vector<float> xs, ys;
    for (std::size_t k = 0; k < plotted.size(); ++k) {
      const std::size_t c = plotted[k];
      xs.clear(), ys.clear();
      for (std::size_t i = 0; i <= shown.loop_size(c); ++i) {  // closed: back to the first vertex
        const std::uint32_t vi = shown.vertices[shown.loop_start[c] + i % shown.loop_size(c)];
        const glm::vec4 q = mvp * glm::vec4(static_cast<float>(P[3 * vi]), static_cast<float>(P[3 * vi + 1]),
                                            static_cast<float>(P[3 * vi + 2]), 1.0f);
        xs.push_back(q.x / q.w * static_cast<float>(w) * 0.5f);
        ys.push_back(q.y / q.w * static_cast<float>(h) * 0.5f);
      }
      std::snprintf(buf, sizeof buf, "%s %zu%s", &shown == &loops ? "loop" : "contour", c,
                    step_view && k == 0 ? " (this step)" : "");
      ui::plot_line(ctx, buf, xs.data(), ys.data(), static_cast<int>(xs.size()));
    }
    ui::end_plot(ctx);
  }

  const ui::WindowState& win = *ctx.current_window();
  const float th = std::max(6.0f * ctx.frame_height(), win.content_rect.y1 - win.cursor_y);
  if (ui::begin_table(ctx, "contour list", 3, {0.0f, th}, ui::kTableRowBg | ui::kTableBorders)) {
    ui::table_setup_column(ctx, "contour", 80.0f, ui::kColumnFixed);
    ui::table_setup_column(ctx, "edges");
    ui::table_setup_column(ctx, "loops after decomposition");
    ui::table_headers_row(ctx);
    ui::ListClipper clip(ctx, static_cast<int>(order.size()), ui::table_row_height(ctx));
    for (int r = clip.first(); r < clip.last(); ++r) {
      const std::size_t c = order[static_cast<std::size_t>(r)];
      const std::size_t len = contours.loop_size(c);
      ui::table_next_row(ctx);
      ui::table_next_column(ctx);
      std::snprintf(buf, sizeof buf, "%zu", c);
      ui::text(ctx, buf);
      ui::table_next_column(ctx);
      std::snprintf(buf, sizeof buf, "%zu", len);
      ui::text(ctx, buf);
      ui::table_next_column(ctx);
      std::snprintf(buf, sizeof buf, "%zu", loops_after_split(len, sc.max_loop_length));
      ui::text(ctx, buf);
    }
    clip.end();
    ui::end_table(ctx);
  }
}

}  // namespace

std::unique_ptr<Panel> make_contours_panel() { return std::make_unique<ContoursPanel>(); }

}  // namespace silclip
