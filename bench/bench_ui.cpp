// silclip — Google Benchmark of the UI toolkit (issue 7): the CPU time to build one frame of
// 8 panels holding 500 widgets in all, and the draw calls (commands) each panel's list needs.
// Headless: no GL, the frame's draw data is built and counted, not drawn.
//   build/bin/silclip_bench --benchmark_filter=Ui --benchmark_repetitions=9
//
// Two arrangements: 8 docked panels on a 1600 × 1000 display (the application's case: rows
// below a panel's bottom are laid out and clipped, not drawn), and 8 floating panels tall
// enough that every widget is visible and drawn (the worst case for the same widgets).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "ui/context.h"
#include "ui/dock.h"
#include "ui/layout.h"
#include "ui/widgets.h"

namespace {

constexpr int kPanels = 8;
constexpr int kWidgets = 500;

struct PanelValues {
  float f[16] = {};
  int i[16] = {};
  bool b[16] = {};
};

// One panel's share of the 500 widgets, cycling through the kinds a panel of the application
// uses.
void panel_body(ui::Context& ctx, int panel, PanelValues& v, int count) {
  char label[48];
  for (int k = 0; k < count; ++k) {
    const int slot = k % 16;
    switch (k % 7) {
      case 0: std::snprintf(label, sizeof label, "Panel %d, row %d: 1234 faces", panel, k); ui::text(ctx, label); break;
      case 1: std::snprintf(label, sizeof label, "Apply##%d", k); ui::button(ctx, label); break;
      case 2: std::snprintf(label, sizeof label, "Show edges##%d", k); ui::checkbox(ctx, label, &v.b[slot]); break;
      case 3: std::snprintf(label, sizeof label, "Ratio##%d", k); ui::slider_float(ctx, label, &v.f[slot], 0.0f, 1.0f); break;
      case 4: std::snprintf(label, sizeof label, "Level##%d", k); ui::slider_int(ctx, label, &v.i[slot], 0, 100); break;
      case 5: std::snprintf(label, sizeof label, "Scale##%d", k); ui::input_float(ctx, label, &v.f[slot]); break;
      default: ui::separator(ctx); break;
    }
  }
}

int widgets_of(int panel) { return kWidgets / kPanels + (panel < kWidgets % kPanels ? 1 : 0); }

void report(benchmark::State& state, const ui::Context& ctx) {
  std::size_t max_cmds = 0, total_cmds = 0;
  for (const ui::DrawList* dl : ctx.draw_data().lists) {
    max_cmds = std::max(max_cmds, dl->commands.size());
    total_cmds += dl->commands.size();
  }
  state.counters["max_draw_calls_per_panel"] = static_cast<double>(max_cmds);
  state.counters["draw_calls"] = static_cast<double>(total_cmds);
  state.counters["vertices"] = static_cast<double>(ctx.draw_data().total_vertices);
  state.counters["lists"] = static_cast<double>(ctx.draw_data().lists.size());
}

void BM_UiFrameDocked8Panels500Widgets(benchmark::State& state) {
  ui::Context ctx;
  ctx.input.display_size = {1600.0f, 1000.0f};
  ctx.input.mouse_pos = {800.0f, 500.0f};
  ui::DockSpace dock;
  // Two rows of four leaves.
  const int bottom = dock.split(0, ui::DropSide::Bottom, 0.5f);
  int row[2] = {0, bottom};
  int name = 0;
  for (int r = 0; r < 2; ++r) {
    int leaf = row[r];
    for (int c = 0; c < 4; ++c) {
      dock.dock("Panel " + std::to_string(name++), leaf);
      if (c < 3) leaf = dock.split(dock.leaf_of("Panel " + std::to_string(name - 1)), ui::DropSide::Right, 1.0f - 1.0f / static_cast<float>(4 - c));
    }
  }
  PanelValues values[kPanels];
  std::string names[kPanels];
  for (int p = 0; p < kPanels; ++p) names[p] = "Panel " + std::to_string(p);
  for (auto _ : state) {
    ctx.begin_frame();
    dock.begin(ctx, {0.0f, 0.0f, 1600.0f, 1000.0f});
    for (int p = 0; p < kPanels; ++p) {
      if (dock.begin_panel(ctx, names[p])) panel_body(ctx, p, values[p], widgets_of(p));
      dock.end_panel(ctx);
    }
    dock.end(ctx);
    ctx.end_frame();
    ctx.input.time += 1.0 / 60.0;
    benchmark::DoNotOptimize(ctx.draw_data().total_vertices);
  }
  state.counters["leaves"] = static_cast<double>(std::count_if(dock.nodes().begin(), dock.nodes().end(),
                                                               [](const ui::DockNode& n) { return n.is_leaf(); }));
  report(state, ctx);
}
BENCHMARK(BM_UiFrameDocked8Panels500Widgets)->Unit(benchmark::kMicrosecond);

void BM_UiFrameFloating8Panels500WidgetsAllVisible(benchmark::State& state) {
  ui::Context ctx;
  ctx.input.display_size = {4000.0f, 2200.0f};
  ctx.input.mouse_pos = {100.0f, 100.0f};
  PanelValues values[kPanels];
  std::string names[kPanels];
  for (int p = 0; p < kPanels; ++p) names[p] = "Panel " + std::to_string(p);
  for (auto _ : state) {
    ctx.begin_frame();
    for (int p = 0; p < kPanels; ++p) {
      ui::begin_window(ctx, names[p], {500.0f * static_cast<float>(p), 0.0f}, {500.0f, 2200.0f});
      panel_body(ctx, p, values[p], widgets_of(p));
      ui::end_window(ctx);
    }
    ctx.end_frame();
    ctx.input.time += 1.0 / 60.0;
    benchmark::DoNotOptimize(ctx.draw_data().total_vertices);
  }
  report(state, ctx);
}
BENCHMARK(BM_UiFrameFloating8Panels500WidgetsAllVisible)->Unit(benchmark::kMicrosecond);

}  // namespace
