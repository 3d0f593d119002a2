// The arithmetic of plot axes, free of any context or drawing: auto-fitted ranges, "nice" tick
// values and their labels, and the value <-> screen mapping (linear or log10).
#pragma once

#include <cstddef>
#include <vector>

namespace ui {

struct PlotRange {
  double lo = 0.0, hi = 1.0;  // invariant: lo < hi, finite (and lo > 0 on a log axis)
};

// The auto-fitted range of data spanning [data_lo, data_hi]: widened by `margin` (a fraction of
// the span, in log10 units on a log axis) on each side so no point lies on the border. Degenerate
// data gets a sensible span: one value v becomes v ± 10 % (± 1 for 0) on a linear axis and
// v / √10 .. v × √10 on a log axis; no data (data_lo > data_hi, or non-finite) gives [0, 1]
// (linear) or [1, 10] (log).
PlotRange plot_auto_range(double data_lo, double data_hi, bool log, double margin = 0.05);

// The "nice" linear tick step for `span` split into about `target` intervals: the 1, 2 or 5 ×
// 10^k nearest span / target on a log scale (so there are between target / √2.5 and √2.5 × target
// intervals). 0 for a non-positive or non-finite span.
double nice_tick_step(double span, int target);

struct AxisTicks {
  std::vector<double> major;  // ascending, inside [lo, hi]; labelled, with grid lines
  std::vector<double> minor;  // ascending, inside [lo, hi]; faint grid lines only
  int precision = 6;          // significant digits for %.*g labels of `major`
};

// Linear ticks: the multiples of nice_tick_step(hi - lo, target) in [lo, hi] (give or take a
// billionth of a step, so that a bound that is itself a multiple is a tick), each computed as
// k × m × 10^e (divided by 10^-e for e < 0) so it is the double nearest the decimal value (0.3,
// not 0.30000000000000004). precision is the fewest digits that tell neighbouring ticks apart.
// target < 1 counts as 1. lo >= hi or non-finite bounds give no ticks.
void linear_ticks(double lo, double hi, int target, AxisTicks* out);
// Log ticks (0 < lo < hi): the powers of ten in [lo, hi] (every n-th decade when there are more
// than `target`), minor ticks at 2..9 × 10^k when every decade is labelled. A range holding
// fewer than two powers of ten falls back to linear ticks (its labels are then 1/2/5 steps).
// target < 2 counts as 2.
void log_ticks(double lo, double hi, int target, AxisTicks* out);

// Formats `value` with %.*g into buf (always terminated), compacted: "1e-5" for "1e-05", "1e6"
// for "1e+06", "0" for -0. Returns the length written.
int format_tick(double value, int precision, char* buf, std::size_t size);

// One axis's value ↔ screen mapping: value lo maps to p0, hi to p1 (p1 < p0 for a y axis,
// since screen y grows downwards), linearly in the value or in log10 of it.
struct AxisMapping {
  double lo = 0.0, hi = 1.0;
  float p0 = 0.0f, p1 = 1.0f;
  bool log = false;
  // Screen coordinate of `v`; NaN for a value the axis cannot show (<= 0 on a log axis).
  // Clamped to within 1e5 pixels of the axis so that far-away values stay finite floats.
  float to_screen(double v) const;
  double to_value(float p) const;
};

}  // namespace ui
