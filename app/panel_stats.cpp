// silclip — the Stats panel: where a frame's time goes (CPU per step of paper 5-6, GPU per pass)
// and the preprocessing, with the time each of the last frames took to make as a plot. Owns the
// frame-time history (the main loop reports each frame's time in SharedView::last_frame_ms) and
// the silhouette history: per viewport frame drawn while the camera moved, the edges extracted
// and the extraction's CPU time, each frame marked adaptive (a coarser silhouette level of the
// session's ladder) or full resolution (the original's forest), plotted as two series.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "panel.h"
#include "ui/layout.h"
#include "ui/plot.h"
#include "ui/table.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

// A tooltip's text broken into lines of about 72 characters at spaces (tooltips do not wrap).
std::string wrapped(const char* text) {
  std::string out;
  std::size_t line = 0;
  for (const char* p = text; *p; ++p) {
    if (*p == ' ' && line >= 72) {
      out += '\n';
      line = 0;
      continue;
    }
    out += *p;
    ++line;
  }
  return out;
}

void tip(ui::Context& ctx, const char* text) { ui::item_tooltip(ctx, wrapped(text)); }

class StatsPanel final : public Panel {
 public:
  const char* name() const override { return "Stats"; }
  void ui(ui::Context& ctx, Session& s, SharedView& v) override;
  void save_options(PanelOptions& out) const override { out.emplace_back("plot", std::to_string(plot_)); }
  void load_options(const PanelOptions& in) override { read_int_option(in, "plot", 0, 1, &plot_); }

 private:
  // What each of the last frames took to make and show (UI, views, the UI drawn, the swap), the
  // wait for events excluded: the application sleeps while idle (workbench.cpp), so the time
  // between frames says nothing about their cost.
  static constexpr int kHistory = 240;
  float frame_ms_[kHistory] = {};
  int frames_ = 0;

  // The silhouette history: the last kEdgeHistory viewport frames drawn while the camera moved.
  // A frame's stats arrive in the next frame's ui() (the viewport renders after the panels' UI),
  // so the camera compared is the one of the frame before.
  static constexpr int kEdgeHistory = 400;
  struct EdgeSample {
    float edges = 0, extract_ms = 0;
    bool adaptive = false;
  };
  EdgeSample edge_samples_[kEdgeHistory] = {};
  int edge_count_ = 0;
  RenderCamera seen_[2];  // the camera at the last two ui() calls: [0] the last one
  int seen_count_ = 0;
  float plot_x_[kEdgeHistory] = {}, plot_edges_[2][kEdgeHistory] = {}, plot_ms_[2][kEdgeHistory] = {};  // the series as plotted
  void record_silhouette(const Session& s, const SharedView& v);
  void steps(ui::Context& ctx, const SharedView& v, float height);
  void plots(ui::Context& ctx, float width, float height);
  int plot_ = 0;  // 0: the silhouette's edges and extraction time, 1: the frame's time (option "plot")
  void silhouette_plots(ui::Context& ctx, float width, float height);
};

bool same_camera(const RenderCamera& a, const RenderCamera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fov_y_deg == b.fov_y_deg && a.width == b.width &&
         a.height == b.height;
}

void StatsPanel::record_silhouette(const Session& s, const SharedView& v) {
  const RenderCamera now = view_camera(v, v.viewport_w, v.viewport_h);
  // v.stats was drawn with seen_[0]'s camera; it moved when that differs from seen_[1]'s.
  const bool moved = seen_count_ >= 2 && !same_camera(seen_[0], seen_[1]);
  const FrameStats& st = v.stats;
  const bool extracted = v.mode != RenderMode::Original && v.mode != RenderMode::Coarse && !st.fallback && !st.original_only;
  if (moved && extracted && s.ready()) {
    const AdaptiveFrame& a = s.adaptive_frame();
    EdgeSample& e = edge_samples_[edge_count_++ % kEdgeHistory];
    e.edges = static_cast<float>(st.silhouette_edges);
    e.extract_ms = static_cast<float>(st.cpu_extract_ms);
    e.adaptive = a.applied && a.level > 0;
  }
  seen_[1] = seen_[0];
  seen_[0] = now;
  seen_count_ = std::min(seen_count_ + 1, 2);
}

// Two plots side by side: edges extracted and extraction time, adaptive frames and full-resolution
// frames as two series (each broken where the other takes over).
void StatsPanel::silhouette_plots(ui::Context& ctx, float width, float height) {
  const int n = std::min(edge_count_, kEdgeHistory);
  if (n < 2) {
    ui::text_disabled(ctx, "move the camera: the edges extracted and their time per frame are plotted here");
    return;
  }
  float* xs = plot_x_;
  float(*edges)[kEdgeHistory] = plot_edges_;
  float(*ms)[kEdgeHistory] = plot_ms_;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < n; ++i) {
    const int f = edge_count_ - n + i;
    const EdgeSample& e = edge_samples_[f % kEdgeHistory];
    xs[i] = static_cast<float>(f);
    for (int k = 0; k < 2; ++k) {
      const bool mine = e.adaptive == (k == 0);
      edges[k][i] = mine ? e.edges : nan;
      ms[k][i] = mine ? e.extract_ms : nan;
    }
  }
  ui::PlotAxes axes;
  axes.x_label = "frame (camera moving)";
  axes.log_y = true;
  axes.y_label = "edges";
  if (ui::begin_plot(ctx, "silhouette edges extracted", {width, height}, axes)) {
    ui::plot_line(ctx, "adaptive", xs, edges[0], n);
    ui::plot_line(ctx, "full resolution", xs, edges[1], n);
    ui::end_plot(ctx);
  }
  tip(ctx, "Per viewport frame drawn while the camera moved (the last 400): the silhouette edges found. Adaptive: "
           "extracted from a coarser level of the progressive hull (Viewport: adaptive), whose outline is within tau "
           "pixels of the original's; full resolution: from the original's forest.");
  ui::same_line(ctx);
  axes.y_label = "ms";
  if (ui::begin_plot(ctx, "extraction time (CPU)", {width, height}, axes)) {
    ui::plot_line(ctx, "adaptive", xs, ms[0], n);
    ui::plot_line(ctx, "full resolution", xs, ms[1], n);
    ui::end_plot(ctx);
  }
  tip(ctx, "The same frames: milliseconds of the forest's extraction (paper 5) on the CPU, adaptive against full resolution.");
}

void StatsPanel::ui(ui::Context& ctx, Session& s, SharedView& v) {
  if (v.last_frame_ms >= 0.0f) frame_ms_[frames_++ % kHistory] = v.last_frame_ms;
  record_silhouette(s, v);
  v.last_frame_ms = -1.0f;  // each frame once
  char buf[200];
  what_is_this(ctx, "5-6, Table 1", "where the frame's time went",
               "Split as the paper's Table 1: CPU per step, GPU per pass (hover a step's name). Silhouette clipping draws a coarse hull clipped to the original's exact outline. Per frame: the forest of anchored "
                        "cones finds the silhouette edges (5), they are joined into contours and loops, each loop becomes a fan of "
                        "triangles (6) whose winding numbers in the stencil mark the inside of the outline, then the hull is drawn "
                        "where they are non-zero. Table 1 of the paper compares this against drawing the original.");
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  std::snprintf(buf, sizeof buf, "%s: %zu faces; ", s.model_name.c_str(), s.original().face_count());
  ui::text_wrapped_disabled(ctx, buf + s.preparation_summary());
  tip(ctx, "The preprocessing, once per model: load (and close holes), the progressive hulls outer and inner (paper 3) "
                        "and the forest of anchored cones (5), the three built at once, then the upload of the scene to "
                        "the GPU. Each part read back from the preprocessing cache says so.");
  const std::string cached = s.cache_summary();
  if (!cached.empty()) {
    ui::text_wrapped_disabled(ctx, "cache: " + cached);
    tip(ctx, "The preprocessing cache ($XDG_CACHE_HOME/silclip/preprocess, else ~/.cache/silclip/preprocess): a "
                          "model opened again is read back instead of built, and opens at the hull level it was last "
                          "shown at. silclip view --no-cache reads and writes nothing; silclip cache clear empties it.");
  }
  // A wide panel: the steps on the left, the plots on the right, each the panel's height left; a
  // narrow one: the steps, then the plots under them (the panel scrolls).
  const ui::WindowState& win = *ctx.current_window();
  const float line = ctx.font().line_height() + ctx.metrics().item_spacing_y;
  const float avail_w = ui::content_width(ctx);
  const float avail_h = std::max(8.0f * line, win.content_rect.y1 - win.cursor_y - 2.0f);
  if (avail_w >= 30.0f * ctx.frame_height()) {
    const float left_w = std::floor(0.42f * avail_w);
    ui::begin_child(ctx, "##steps", {left_w, avail_h}, false);
    steps(ctx, v, avail_h);
    ui::end_child(ctx);
    ui::same_line(ctx);
    ui::begin_child(ctx, "##plots", {avail_w - left_w - ctx.metrics().item_spacing_x, avail_h}, false);
    plots(ctx, ui::content_width(ctx), avail_h - 4.0f);
    ui::end_child(ctx);
  } else {
    steps(ctx, v, std::max(9.0f * line, 0.5f * avail_h));
    plots(ctx, avail_w, std::max(10.0f * ctx.frame_height(), 0.5f * avail_h - 4.0f));
  }
}

// The table of the steps (its rows scroll inside it) and the two lines under it, `height` in all.
void StatsPanel::steps(ui::Context& ctx, const SharedView& v, float height) {
  char buf[200];
  const FrameStats& st = v.stats;
  const float line = ctx.font().line_height() + ctx.metrics().item_spacing_y;
  const float rows_h = std::max(5.0f * line, height - 2.0f * line - 4.0f);
  if (ui::begin_table(ctx, "passes", 3, {0.0f, rows_h}, ui::kTableRowBg)) {
    ui::table_setup_column(ctx, "step");
    ui::table_setup_column(ctx, "CPU ms", 0.6f);
    ui::table_setup_column(ctx, "GPU ms", 0.6f);
    ui::table_headers_row(ctx);
    tip(ctx, "Milliseconds of the last viewport frame: CPU by a steady clock, GPU by GL_TIME_ELAPSED per pass; an empty "
                          "cell is a step this mode does not run.");
    struct Row {
      const char* name;
      double cpu, gpu;
      const char* tip;
    };
    const Row rows[] = {
        {"convex-hull test", st.cpu_hull_test_ms, 0,
         "Is the eye inside the original's convex hull? There a contour can wrap the eye and the fans lose their meaning, "
         "so the frame falls back to drawing the original (Gilbert's algorithm; free when the eye is outside the bounding sphere)."},
        {"extract silhouette (5)", st.cpu_extract_ms, 0,
         "(5): paper section 5. The forest of anchored cones is walked: a node whose cones hold the eye is skipped with all its "
         "edges; the other nodes' edges are tested. Its output: the silhouette edges."},
        {"contours (6)", st.cpu_contours_ms, 0,
         "(6): paper section 6. The silhouette edges joined end to end into closed contours, then long contours cut into loops "
         "of at most 64 edges (fewer, thinner fan triangles)."},
        {"fans (6)", st.cpu_fans_ms, 0,
         "Fans (6): each loop becomes a fan of triangles from its centroid; drawn into the stencil with +1/-1 by facing, "
         "they leave the winding number of the outline at every pixel."},
        {"original pass", 0, st.gpu_original_ms,
         "GPU: drawing the original itself - the Original mode, or the fallback (eye inside the convex hull)."},
        {"stencil pass", 0, st.gpu_stencil_ms, "GPU: the fans drawn into the stencil buffer (winding numbers)."},
        {"coarse pass", 0, st.gpu_coarse_ms,
         "GPU: the coarse hull drawn with its normal map where the stencil is non-zero (clipped), or whole (Coarse mode)."},
        {"antialias pass", 0, st.gpu_antialias_ms,
         "GPU: the silhouette edges drawn as antialiased lines into alpha, then the hull blended by it (paper 6, clipped-aa); "
         "in Contours mode, the loops' lines."}};
    for (const Row& r : rows) {
      ui::table_next_row(ctx);
      ui::table_next_column(ctx);
      ui::text(ctx, r.name);
      tip(ctx, r.tip);
      ui::table_next_column(ctx);
      std::snprintf(buf, sizeof buf, "%.3f", r.cpu);
      ui::text(ctx, r.cpu > 0 ? buf : "");
      ui::table_next_column(ctx);
      std::snprintf(buf, sizeof buf, "%.3f", r.gpu);
      ui::text(ctx, r.gpu > 0 ? buf : "");
    }
    ui::end_table(ctx);
  }
  std::snprintf(buf, sizeof buf, "%zu silhouette edges, %zu contours, %zu loops, %zu fan triangles%s", st.silhouette_edges,
                st.contours, st.loops, st.fan_triangles, st.fallback ? "; fallback: the original drawn" : "");
  ui::text_disabled(ctx, buf);
  tip(ctx, "Edges: the original's edges between a front and a back face for this eye. Contours: those edges joined "
                        "into closed chains. Loops: the contours cut into pieces of at most 64 edges, each drawn as one fan. "
                        "Fallback: the eye is inside the original's convex hull, where fans cannot clip, so the original is drawn.");
  std::snprintf(buf, sizeof buf, "views rendered in %.2f ms CPU (GPU times: GL_TIME_ELAPSED; llvmpipe is software GL)",
                v.render_ms);
  ui::text_disabled(ctx, buf);
  tip(ctx, "CPU time of every panel's GL work this frame (the viewport and any offscreen picture). GPU times are "
                        "measured per pass with GL_TIME_ELAPSED queries around a glFinish; under llvmpipe (software GL) the "
                        "'GPU' is the CPU too.");
}

// A choice of plot, then the plot(s) in width x height: the frame's time, or the silhouette's
// edges and their extraction time side by side.
void StatsPanel::plots(ui::Context& ctx, float width, float height) {
  ui::radio_button(ctx, "silhouette edges and extraction time", &plot_, 0);
  ui::same_line(ctx);
  ui::radio_button(ctx, "frame time", &plot_, 1);
  const float h = std::max(6.0f * ctx.frame_height(), height - ctx.frame_height() - ctx.metrics().item_spacing_y);
  if (plot_ == 0) {
    silhouette_plots(ctx, std::floor(0.5f * (width - ctx.metrics().item_spacing_x)), h);
    return;
  }

  const int n = std::min(frames_, kHistory);
  float xs[kHistory], ys[kHistory];
  for (int i = 0; i < n; ++i) {
    const int f = frames_ - n + i;
    xs[i] = static_cast<float>(f);
    ys[i] = frame_ms_[f % kHistory];
  }
  ui::PlotAxes axes;
  axes.x_label = "frame";
  axes.y_label = "ms";
  axes.legend = false;
  if (n > 1 && ui::begin_plot(ctx, "time to make and show a frame (idle waits excluded)", {width, h}, axes)) {
    ui::plot_line(ctx, "frame", xs, ys, n);
    ui::end_plot(ctx);
  }
}

}  // namespace

std::unique_ptr<Panel> make_stats_panel() { return std::make_unique<StatsPanel>(); }

}  // namespace silclip
