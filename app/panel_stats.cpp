// silclip — the Stats panel: where a frame's time goes (CPU per step of paper 5-6, GPU per pass)
// and the preprocessing, with the time each of the last frames took to make as a plot. Owns the
// frame-time history (the main loop reports each frame's time in SharedView::last_frame_ms).
#include <algorithm>
#include <cstdio>

#include "panel.h"
#include "ui/layout.h"
#include "ui/plot.h"
#include "ui/table.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

class StatsPanel final : public Panel {
 public:
  const char* name() const override { return "Stats"; }
  void ui(ui::Context& ctx, Session& s, SharedView& v) override;

 private:
  // What each of the last frames took to make and show (UI, views, the UI drawn, the swap), the
  // wait for events excluded: the application sleeps while idle (workbench.cpp), so the time
  // between frames says nothing about their cost.
  static constexpr int kHistory = 240;
  float frame_ms_[kHistory] = {};
  int frames_ = 0;
};

void StatsPanel::ui(ui::Context& ctx, Session& s, SharedView& v) {
  if (v.last_frame_ms >= 0.0f) frame_ms_[frames_++ % kHistory] = v.last_frame_ms;
  v.last_frame_ms = -1.0f;  // each frame once
  char buf[200];
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  std::snprintf(buf, sizeof buf, "%s: %zu faces; load %.2f s, hulls %.2f s, forest %.2f s, upload %.2f s",
                s.model_name.c_str(), s.original().face_count(), s.load_s, s.hull_s, s.forest_s, s.scene_s);
  ui::text_disabled(ctx, buf);
  const FrameStats& st = v.stats;
  if (ui::begin_table(ctx, "passes", 3, {}, ui::kTableRowBg)) {
    ui::table_setup_column(ctx, "step");
    ui::table_setup_column(ctx, "CPU ms", 0.6f);
    ui::table_setup_column(ctx, "GPU ms", 0.6f);
    ui::table_headers_row(ctx);
    struct Row {
      const char* name;
      double cpu, gpu;
    };
    const Row rows[] = {{"convex-hull test", st.cpu_hull_test_ms, 0},
                        {"extract silhouette (5)", st.cpu_extract_ms, 0},
                        {"contours (6)", st.cpu_contours_ms, 0},
                        {"fans (6)", st.cpu_fans_ms, 0},
                        {"original pass", 0, st.gpu_original_ms},
                        {"stencil pass", 0, st.gpu_stencil_ms},
                        {"coarse pass", 0, st.gpu_coarse_ms},
                        {"antialias pass", 0, st.gpu_antialias_ms}};
    for (const Row& r : rows) {
      ui::table_next_row(ctx);
      ui::table_next_column(ctx);
      ui::text(ctx, r.name);
      ui::table_next_column(ctx);
      std::snprintf(buf, sizeof buf, "%.3f", r.cpu);
      ui::text(ctx, r.cpu > 0 ? buf : "");
      ui::table_next_column(ctx);
      std::snprintf(buf, sizeof buf, "%.3f", r.gpu);
      ui::text(ctx, r.gpu > 0 ? buf : "");
    }
    ui::end_table(ctx);
  }
  std::snprintf(buf, sizeof buf, "views rendered in %.2f ms CPU (GPU times: GL_TIME_ELAPSED; llvmpipe is software GL)",
                v.render_ms);
  ui::text_disabled(ctx, buf);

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
  const float h = std::max(ctx.frame_height() * 5.0f, ctx.current_window()->content_rect.y1 - ctx.current_window()->cursor_y - 4.0f);
  if (n > 1 && ui::begin_plot(ctx, "time to make and show a frame (idle waits excluded)", {0.0f, h}, axes)) {
    ui::plot_line(ctx, "frame", xs, ys, n);
    ui::end_plot(ctx);
  }
}

}  // namespace

std::unique_ptr<Panel> make_stats_panel() { return std::make_unique<StatsPanel>(); }

}  // namespace silclip
