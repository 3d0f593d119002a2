#include "ui/plot_axis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace ui {
namespace {

constexpr double kTickSlack = 1e-9;      // of a step (or a decade): bounds that are ticks stay ticks
constexpr double kMaxScreenOffset = 1e5;  // pixels beyond the axis a mapped value may lie

// 10^e as the double nearest it: exact powers up to 10^22, a correctly rounded division below 1.
double pow10i(int e) {
  if (e >= 0 && e <= 22) {
    double p = 1.0;
    for (int i = 0; i < e; ++i) p *= 10.0;
    return p;
  }
  if (e < 0 && e >= -22) return 1.0 / pow10i(-e);
  return std::pow(10.0, e);
}

// k × 10^e, rounded once (0.3 rather than 3 × 0.1's 0.30000000000000004).
double scaled(double k, int e) { return e >= 0 ? k * pow10i(e) : k / pow10i(-e); }

// The nice step as mantissa (1, 2 or 5) × 10^exponent.
bool nice_step_parts(double span, int target, int* mantissa, int* exponent) {
  if (!(span > 0.0) || !std::isfinite(span)) return false;
  const double raw = span / std::max(target, 1);
  int e = static_cast<int>(std::floor(std::log10(raw)));
  // log10 may land a hair off at exact powers of ten; the slack keeps 1 × 10^e from becoming 2.
  // The mantissa nearest f on a log scale: the thresholds are the geometric means of 1, 2, 5, 10.
  const double f = raw / scaled(1.0, e);
  int m;
  if (f < std::sqrt(2.0))
    m = 1;
  else if (f < std::sqrt(10.0))
    m = 2;
  else if (f < std::sqrt(50.0))
    m = 5;
  else
    m = 1, ++e;
  *mantissa = m;
  *exponent = e;
  return true;
}

int floor_log10(double v) { return static_cast<int>(std::floor(std::log10(v))); }

}  // namespace

PlotRange plot_auto_range(double data_lo, double data_hi, bool log, double margin) {
  const bool have = std::isfinite(data_lo) && std::isfinite(data_hi) && data_lo <= data_hi &&
                    (!log || data_lo > 0.0);
  if (!have) return log ? PlotRange{1.0, 10.0} : PlotRange{0.0, 1.0};
  margin = std::isfinite(margin) ? std::max(margin, 0.0) : 0.0;
  if (log) {
    double l0 = std::log10(data_lo), l1 = std::log10(data_hi);
    if (l1 - l0 <= 0.0) {
      l0 -= 0.5;
      l1 += 0.5;
    } else {
      const double pad = (l1 - l0) * margin;
      l0 -= pad;
      l1 += pad;
    }
    return {std::pow(10.0, l0), std::pow(10.0, l1)};
  }
  double lo = data_lo, hi = data_hi;
  if (hi - lo <= 0.0) {
    const double d = lo == 0.0 ? 1.0 : std::fabs(lo) * 0.1;
    return {lo - d, hi + d};
  }
  const double pad = (hi - lo) * margin;
  return {lo - pad, hi + pad};
}

double nice_tick_step(double span, int target) {
  int m, e;
  return nice_step_parts(span, target, &m, &e) ? scaled(m, e) : 0.0;
}

void linear_ticks(double lo, double hi, int target, AxisTicks* out) {
  out->major.clear();
  out->minor.clear();
  out->precision = 6;
  int m, e;
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi) ||
      !nice_step_parts(hi - lo, target, &m, &e))
    return;
  const double step = scaled(m, e);
  const double k0 = std::ceil(lo / step - kTickSlack);
  const double k1 = std::floor(hi / step + kTickSlack);
  // The step is >= span / (√2.5 target), so there are at most √2.5 target + 1 ticks (the guard
  // is for spans so tiny against the bounds that k is not exact).
  if (!(k1 - k0 <= 4.0 * std::max(target, 1) + 4.0)) return;
  for (double k = k0; k <= k1; k += 1.0) out->major.push_back(scaled(k * m, e) + 0.0);  // +0: no -0

  // Digits: from the largest magnitude's leading digit down to the step's (which has one
  // significant digit), and never fewer than the integer digits below 10^6, since %g switches
  // to an exponent when the precision is smaller than the exponent.
  const int top = floor_log10(std::max(std::fabs(lo), std::fabs(hi)));
  int precision = std::max(1, top - e + 1);
  if (top >= 0 && top < 6) precision = std::max(precision, top + 1);
  out->precision = std::min(precision, 17);
}

void log_ticks(double lo, double hi, int target, AxisTicks* out) {
  out->major.clear();
  out->minor.clear();
  out->precision = 4;  // decades: "1000", then "1e4"; "0.001", then "1e-5"
  if (!(lo > 0.0 && lo < hi) || !std::isfinite(hi)) return;
  target = std::max(target, 2);
  const int d0 = static_cast<int>(std::ceil(std::log10(lo) - kTickSlack));
  const int d1 = static_cast<int>(std::floor(std::log10(hi) + kTickSlack));
  const int decades = d1 - d0 + 1;
  if (decades < 2) {
    linear_ticks(lo, hi, target, out);
    return;
  }
  const int stride = (decades + target - 1) / target;
  for (int d = d0; d <= d1; d += stride) out->major.push_back(scaled(1.0, d));
  if (stride != 1) return;
  // Minor ticks also in the partial decades below the first and above the last power of ten.
  for (int d = d0 - 1; d <= d1; ++d)
    for (int j = 2; j <= 9; ++j) {
      const double v = scaled(j, d);
      if (v >= lo && v <= hi) out->minor.push_back(v);
    }
}

int format_tick(double value, int precision, char* buf, std::size_t size) {
  if (size == 0) return 0;
  if (value == 0.0) value = 0.0;  // -0 prints as "-0"
  char tmp[64];
  std::snprintf(tmp, sizeof tmp, "%.*g", std::clamp(precision, 1, 17), value);
  // Compact the exponent: drop '+' and leading zeros.
  std::size_t n = 0;
  const char* p = tmp;
  for (; *p && *p != 'e'; ++p) tmp[n++] = *p;
  if (*p == 'e') {
    tmp[n++] = *p++;
    if (*p == '-') tmp[n++] = *p++;
    if (*p == '+') ++p;
    while (*p == '0' && p[1] != '\0') ++p;
    while (*p) tmp[n++] = *p++;
  }
  tmp[n] = '\0';
  const std::size_t len = std::min(n, size - 1);
  std::memcpy(buf, tmp, len);
  buf[len] = '\0';
  return static_cast<int>(len);
}

float AxisMapping::to_screen(double v) const {
  double t;
  if (log) {
    if (!(v > 0.0)) return std::numeric_limits<float>::quiet_NaN();
    const double l0 = std::log10(lo);
    t = (std::log10(v) - l0) / (std::log10(hi) - l0);
  } else {
    t = (v - lo) / (hi - lo);
  }
  const double p = p0 + t * (static_cast<double>(p1) - p0);
  const double pmin = std::min(p0, p1) - kMaxScreenOffset, pmax = std::max(p0, p1) + kMaxScreenOffset;
  return static_cast<float>(std::clamp(p, pmin, pmax));
}

double AxisMapping::to_value(float p) const {
  const double t = (static_cast<double>(p) - p0) / (static_cast<double>(p1) - p0);
  if (log) {
    const double l0 = std::log10(lo);
    return std::pow(10.0, l0 + t * (std::log10(hi) - l0));
  }
  return lo + t * (hi - lo);
}

}  // namespace ui
