// silclip — Google Benchmark of the UI toolkit (ui/): the CPU time to build one frame of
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

#include "ui/color.h"
#include "ui/combo.h"
#include "ui/context.h"
#include "ui/dock.h"
#include "ui/drag.h"
#include "ui/layout.h"
#include "ui/tree.h"
#include "ui/widgets.h"

namespace {

constexpr int kPanels = 8;
constexpr int kWidgets = 500;

struct PanelValues {
  float f[16] = {};
  int i[16] = {};
  bool b[16] = {};
};

// One panel's share of the 500 widgets, cycling through 14 kinds (text, button, checkbox,
// sliders, number field, separator, drag, radio, progress bar, tree node, combo, swatch,
// selectable).
void panel_body(ui::Context& ctx, int panel, PanelValues& v, int count) {
  static const char* const kModes[] = {"original", "coarse", "clipped", "clipped-aa"};
  char label[48];
  for (int k = 0; k < count; ++k) {
    const int slot = k % 16;
    switch (k % 14) {
      case 0: std::snprintf(label, sizeof label, "Panel %d, row %d: 1234 faces", panel, k); ui::text(ctx, label); break;
      case 1: std::snprintf(label, sizeof label, "Apply##%d", k); ui::button(ctx, label); break;
      case 2: std::snprintf(label, sizeof label, "Show edges##%d", k); ui::checkbox(ctx, label, &v.b[slot]); break;
      case 3: std::snprintf(label, sizeof label, "Ratio##%d", k); ui::slider_float(ctx, label, &v.f[slot], 0.0f, 1.0f); break;
      case 4: std::snprintf(label, sizeof label, "Level##%d", k); ui::slider_int(ctx, label, &v.i[slot], 0, 100); break;
      case 5: std::snprintf(label, sizeof label, "Scale##%d", k); ui::input_float(ctx, label, &v.f[slot]); break;
      case 6: ui::separator(ctx); break;
      case 7: std::snprintf(label, sizeof label, "Offset##%d", k); ui::drag_float(ctx, label, &v.f[slot], 0.01f); break;
      case 8: std::snprintf(label, sizeof label, "Mode %d", k); ui::radio_button(ctx, label, &v.i[slot], k); break;
      case 9: ui::progress_bar(ctx, v.f[slot]); break;
      case 10: std::snprintf(label, sizeof label, "node %d", k); if (ui::tree_node(ctx, label)) ui::tree_pop(ctx); break;
      case 11: std::snprintf(label, sizeof label, "Render##%d", k); ui::combo(ctx, label, &v.i[slot], kModes, 4); break;
      case 12: std::snprintf(label, sizeof label, "colour##%d", k); ui::color_swatch(ctx, label, ui::rgba(90, 160, 255)); break;
      default: std::snprintf(label, sizeof label, "row %d", k); ui::selectable(ctx, label, v.b[slot]); break;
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
  // Two rows of four equal leaves (dock() renumbers nodes: leaves are found again by panel).
  dock.dock("Panel 0", 0);
  dock.dock("Panel 4", dock.split(dock.leaf_of("Panel 0"), ui::DropSide::Bottom, 0.5f));
  for (int r = 0; r < 2; ++r) {
    for (int c = 1; c < 4; ++c) {
      const std::string left = "Panel " + std::to_string(4 * r + c - 1);
      const float share = static_cast<float>(4 - c) / static_cast<float>(5 - c);  // 3/4, 2/3, 1/2
      dock.dock("Panel " + std::to_string(4 * r + c), dock.split(dock.leaf_of(left), ui::DropSide::Right, share));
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
