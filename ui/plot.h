// Line and scatter plots with axes, log scales and a legend (for "speed against error" charts).
//
//   ui::PlotAxes axes;
//   axes.x_label = "time (ms)";  axes.y_label = "max error";  axes.log_y = true;
//   if (ui::begin_plot(ctx, "Speed against error", {0, 0}, axes)) {
//     ui::plot_line(ctx, "progressive hull", ms, err, n);
//     ui::plot_scatter(ctx, "brute force", ms2, err2, n2);
//     ui::end_plot(ctx);
//   }
//
// Between begin_plot and end_plot the series are copied into the plot's buffer; end_plot fits
// the axes to all of them (unless the range is fixed), then lays out and draws the whole plot.
// Points are skipped (and a line is broken there, not bridged) when a coordinate is NaN or
// infinite, or is <= 0 on a log axis: no such value ever reaches the geometry.
//
// Restriction: plots do not nest and one plot is open at a time on a thread (the buffer is
// per thread, reused from frame to frame so that steady-state frames do not allocate).
//
// Look:
//   * ticks at "nice" values (1, 2 or 5 × 10^k on a linear axis; decades with 2..9 minor ticks
//     on a log axis), labelled compactly (%g, as few digits as the step needs, "1e-5" not
//     "1e-05"), with grid lines;
//   * the title centred on top, the y label above the y axis, the x label under the x ticks;
//   * series colours from an 8-colour palette (Okabe–Ito's colour-blind-safe set, the black
//     replaced by light grey for the dark background), in submission order;
//   * a legend in the corner of the plot area that hides the fewest points;
//   * the point nearest the mouse (within 8 pixels) is ringed and its values shown beside it.
//
// Draw commands: the plot adds at most 3 — what lies outside the data (background, grid, labels)
// continues the window's current command; the series get a command clipped to the plot area only
// when some point's mark could leave it (a fixed range cutting the data, or a plot so small that
// the auto-fit's 5 % padding is narrower than a marker); legend and read-out come after, in a
// command of the window's clip again.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ui/context.h"
#include "ui/plot_axis.h"

namespace ui {

struct PlotAxes {
  std::string_view x_label, y_label;  // copied by begin_plot
  bool log_x = false, log_y = false;
  // A fixed range when min < max, both finite (and > 0 on a log axis); otherwise the axis is
  // fitted to the data.
  double x_min = 0.0, x_max = 0.0;
  double y_min = 0.0, y_max = 0.0;
  bool legend = true;
};

// The colour of series `index` (index mod the palette's 8 colours).
Color plot_palette_color(int index);
constexpr int kPlotPaletteSize = 8;

// --- what the last end_plot laid out (for tests, and for callers wanting the hovered point) ---

struct PlotLegendEntry {
  std::string label;
  Color color = 0;
  bool scatter = false;
};

struct PlotResult {
  Rect frame;         // the whole item
  Rect area;          // the data area (inside the axes)
  AxisMapping x, y;   // x.lo..x.hi is the x range shown
  AxisTicks x_ticks, y_ticks;
  std::vector<PlotLegendEntry> legend;  // one per series with a non-empty shown label
  Rect legend_rect;   // empty when there is no legend
  bool clipped = false;  // the series needed a clip command
  int series_count = 0;
  int points_drawn = 0;    // valid points over all series
  int points_skipped = 0;  // NaN/inf, or <= 0 on a log axis
  // The point nearest the mouse, within 8 pixels, if any: its series (submission order), its
  // index in the arrays given to plot_line/plot_scatter, and its values.
  bool hovered = false;
  int hovered_series = -1, hovered_index = -1;
  double hovered_x = 0.0, hovered_y = 0.0;
};

// Begins a plot of `size` (x <= 0: the content width; y <= 0: 0.6 × the width, clamped to
// [8, 24] frame heights). The title gives the id and is shown when its shown part is not empty.
// Returns false (call neither plot_* nor end_plot then) without a window, or when the plot lies
// outside the clip rectangle.
bool begin_plot(Context& ctx, std::string_view title, Vec2 size, const PlotAxes& axes = {});

// A series of `count` points (xs[i], ys[i]); xs may be nullptr for x = 0, 1, 2, ... Copied.
// plot_line joins consecutive valid points; plot_scatter draws a marker on each.
void plot_line(Context& ctx, std::string_view label, const float* xs, const float* ys, int count);
void plot_line(Context& ctx, std::string_view label, const double* xs, const double* ys, int count);
void plot_scatter(Context& ctx, std::string_view label, const float* xs, const float* ys, int count);
void plot_scatter(Context& ctx, std::string_view label, const double* xs, const double* ys, int count);

// Fits, lays out and draws the plot. The result stays valid until the next begin_plot on this thread.
const PlotResult& end_plot(Context& ctx);

}  // namespace ui
