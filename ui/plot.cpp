#include "ui/plot.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ui/layout.h"

namespace ui {
namespace {

constexpr float kHoverRadius = 8.0f;    // logical pixels: how near the mouse a point is "hovered"
constexpr float kMarkerRadius = 3.0f;   // logical pixels
constexpr float kLineThickness = 1.5f;  // logical pixels
constexpr int kMarkerSegments = 12;

// Okabe & Ito's colour-blind-safe palette; its black is light grey here (dark background).
constexpr Color kPalette[kPlotPaletteSize] = {
    rgba(86, 180, 233),  rgba(230, 159, 0),   rgba(0, 158, 115),  rgba(213, 94, 0),
    rgba(240, 228, 66),  rgba(204, 121, 167), rgba(0, 114, 178),  rgba(200, 200, 200)};

// A submitted point. index is its position in the caller's arrays; -1 marks a break (a skipped
// point between two valid ones), which lines do not bridge.
struct PlotPoint {
  double x, y;
  int index;
};

struct Series {
  std::string label;  // shown text
  Color color = 0;
  bool scatter = false;
  std::size_t first = 0, count = 0;  // a range of PlotBuffer::points
};

// Everything between begin_plot and end_plot. Buffers keep their capacity across frames, and
// series_ holds series_count live entries (the rest keep their strings' storage for reuse).
struct PlotBuffer {
  bool open = false;
  const Context* ctx = nullptr;
  Id id = 0;
  ItemInteraction it;
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false, legend = true;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  std::vector<Series> series;
  int series_count = 0;
  std::vector<PlotPoint> points;
  std::vector<Vec2> scratch;
  PlotResult result;
};

thread_local PlotBuffer g_plot;

bool fixed_range(double lo, double hi, bool log) {
  return std::isfinite(lo) && std::isfinite(hi) && lo < hi && (!log || lo > 0.0);
}

template <typename T>
void add_series(Context& ctx, std::string_view label, const T* xs, const T* ys, int count, bool scatter) {
  PlotBuffer& b = g_plot;
  assert(b.open && b.ctx == &ctx && "plot_* outside begin_plot/end_plot");
  if (!b.open || b.ctx != &ctx) return;
  if (static_cast<std::size_t>(b.series_count) == b.series.size()) b.series.emplace_back();
  Series& s = b.series[static_cast<std::size_t>(b.series_count)];
  s.label.assign(label_display_text(label));
  s.color = plot_palette_color(b.series_count);
  s.scatter = scatter;
  s.first = b.points.size();
  ++b.series_count;
  for (int i = 0; ys && i < count; ++i) {
    const double x = xs ? static_cast<double>(xs[i]) : static_cast<double>(i);
    const double y = static_cast<double>(ys[i]);
    const bool valid = std::isfinite(x) && std::isfinite(y) && (!b.log_x || x > 0.0) && (!b.log_y || y > 0.0);
    if (valid) {
      b.points.push_back({x, y, i});
    } else {
      ++b.result.points_skipped;
      if (b.points.size() > s.first && b.points.back().index >= 0) b.points.push_back({0.0, 0.0, -1});
    }
  }
  s.count = b.points.size() - s.first;
}

// A faint 1-pixel line across the area at each tick (vertical for x, horizontal for y).
void draw_grid(DrawList& dl, const Rect& area, const AxisMapping& map, const std::vector<double>& ticks,
               bool vertical, Color color) {
  for (double t : ticks) {
    const float p = std::round(map.to_screen(t));
    if (vertical) {
      const float x = std::clamp(p, area.x0, area.x1 - 1.0f);
      dl.add_rect_filled({x, area.y0, x + 1.0f, area.y1}, color);
    } else {
      const float y = std::clamp(p, area.y0, area.y1 - 1.0f);
      dl.add_rect_filled({area.x0, y, area.x1, y + 1.0f}, color);
    }
  }
}

float max_label_width(const Font& font, const AxisTicks& ticks) {
  float w = 0.0f;
  char buf[48];
  for (double t : ticks.major) {
    format_tick(t, ticks.precision, buf, sizeof buf);
    w = std::max(w, font.text_width(buf));
  }
  return w;
}

void compute_ticks(const AxisMapping& map, int target, AxisTicks* out) {
  if (map.log)
    log_ticks(map.lo, map.hi, target, out);
  else
    linear_ticks(map.lo, map.hi, target, out);
}

// The legend's box: in the corner of the area covering the fewest points (ties: top-right,
// top-left, bottom-right, bottom-left).
Rect place_legend(const PlotBuffer& b, const Rect& area, Vec2 size, float inset) {
  const Rect corners[4] = {
      {area.x1 - inset - size.x, area.y0 + inset, area.x1 - inset, area.y0 + inset + size.y},
      {area.x0 + inset, area.y0 + inset, area.x0 + inset + size.x, area.y0 + inset + size.y},
      {area.x1 - inset - size.x, area.y1 - inset - size.y, area.x1 - inset, area.y1 - inset},
      {area.x0 + inset, area.y1 - inset - size.y, area.x0 + inset + size.x, area.y1 - inset}};
  int counts[4] = {0, 0, 0, 0};
  for (const PlotPoint& p : b.points) {
    if (p.index < 0) continue;
    const Vec2 s{b.result.x.to_screen(p.x), b.result.y.to_screen(p.y)};
    for (int c = 0; c < 4; ++c) counts[c] += corners[c].contains(s);
  }
  const int best = static_cast<int>(std::min_element(counts, counts + 4) - counts);
  return corners[best];
}

void draw_marker(DrawList& dl, Vec2 p, float radius, Color color) {
  dl.add_circle_filled(p, radius, color, kMarkerSegments);
}

}  // namespace

Color plot_palette_color(int index) {
  const int i = index % kPlotPaletteSize;
  return kPalette[i < 0 ? i + kPlotPaletteSize : i];
}

bool begin_plot(Context& ctx, std::string_view title, Vec2 size, const PlotAxes& axes) {
  WindowState* w = ctx.current_window();
  if (!w) return false;
  PlotBuffer& b = g_plot;
  assert(!b.open && "plots do not nest: end_plot first");
  const Id id = ctx.get_id(title);
  ctx.register_item(id, title);
  if (size.x <= 0.0f) size.x = content_width(ctx);
  if (size.y <= 0.0f) {
    const float fh = ctx.frame_height();
    size.y = std::round(std::clamp(size.x * 0.6f, 8.0f * fh, 24.0f * fh));
  }
  const Rect frame = layout_item(ctx, size);
  w->last_item = frame;
  w->last_item_id = id;
  if (!frame.overlaps(w->draw_list.clip_rect()) || frame.empty()) return false;

  b.open = true;
  b.ctx = &ctx;
  b.id = id;
  b.it = ctx.interact(id, frame);
  b.title.assign(label_display_text(title));
  b.x_label.assign(axes.x_label);
  b.y_label.assign(axes.y_label);
  b.log_x = axes.log_x;
  b.log_y = axes.log_y;
  b.legend = axes.legend;
  b.x_min = axes.x_min, b.x_max = axes.x_max, b.y_min = axes.y_min, b.y_max = axes.y_max;
  b.series_count = 0;
  b.points.clear();
  PlotResult& r = b.result;
  r.frame = frame;
  r.points_skipped = 0;
  r.points_drawn = 0;
  r.clipped = false;
  r.hovered = false;
  r.hovered_series = r.hovered_index = -1;
  r.hovered_x = r.hovered_y = 0.0;
  return true;
}

void plot_line(Context& ctx, std::string_view label, const float* xs, const float* ys, int count) {
  add_series(ctx, label, xs, ys, count, false);
}
void plot_line(Context& ctx, std::string_view label, const double* xs, const double* ys, int count) {
  add_series(ctx, label, xs, ys, count, false);
}
void plot_scatter(Context& ctx, std::string_view label, const float* xs, const float* ys, int count) {
  add_series(ctx, label, xs, ys, count, true);
}
void plot_scatter(Context& ctx, std::string_view label, const double* xs, const double* ys, int count) {
  add_series(ctx, label, xs, ys, count, true);
}

const PlotResult& end_plot(Context& ctx) {
  PlotBuffer& b = g_plot;
  PlotResult& r = b.result;
  assert(b.open && b.ctx == &ctx && "end_plot without begin_plot");
  WindowState* w = ctx.current_window();
  if (!b.open || b.ctx != &ctx || !w) return r;
  b.open = false;
  const Style& m = ctx.metrics();
  const Font& font = ctx.font();
  const float scale = ctx.input.content_scale > 0.0f ? ctx.input.content_scale : 1.0f;
  const float lh = font.line_height();
  const float pad = std::round(2.0f * m.frame_padding_y);
  const float gap = std::round(m.frame_padding_y);  // between tick labels and the area
  const Rect frame = r.frame;
  DrawList& dl = w->draw_list;
  r.series_count = b.series_count;

  // --- ranges: the fixed ones, else fitted to every valid point of every series ---
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const PlotPoint& p : b.points) {
    if (p.index < 0) continue;
    ++r.points_drawn;
    xlo = std::min(xlo, p.x), xhi = std::max(xhi, p.x);
    ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
  }
  const PlotRange xr = fixed_range(b.x_min, b.x_max, b.log_x) ? PlotRange{b.x_min, b.x_max}
                                                               : plot_auto_range(xlo, xhi, b.log_x);
  const PlotRange yr = fixed_range(b.y_min, b.y_max, b.log_y) ? PlotRange{b.y_min, b.y_max}
                                                               : plot_auto_range(ylo, yhi, b.log_y);

  // --- layout: rows above (title, y label), rows below (x ticks, x label), y tick labels left ---
  float top = frame.y0 + pad;
  const float title_y = top;
  if (!b.title.empty()) top += lh;
  const float y_label_y = top;
  if (!b.y_label.empty()) top += lh;
  top += std::round(lh * 0.5f);  // room for the top y tick label's upper half
  float bottom = frame.y1 - pad;
  if (!b.x_label.empty()) bottom -= lh;
  const float x_label_y = bottom;
  bottom -= lh + gap;
  bottom = std::max(bottom, top);
  Rect area{frame.x0, std::round(top), frame.x1, std::round(bottom)};

  r.y = AxisMapping{yr.lo, yr.hi, area.y1, area.y0, b.log_y};
  compute_ticks(r.y, std::max(2, static_cast<int>(area.height() / (2.5f * lh))), &r.y_ticks);
  area.x0 = std::round(std::min(frame.x0 + pad + max_label_width(font, r.y_ticks) + gap, frame.x1));
  area.x1 = std::round(std::max(area.x0, frame.x1 - std::max(pad, lh)));
  r.x = AxisMapping{xr.lo, xr.hi, area.x0, area.x1, b.log_x};
  // x tick count: start at one per 5 lines of width, then fewer until the labels fit.
  int x_target = std::max(2, static_cast<int>(area.width() / (5.0f * lh)));
  for (int attempt = 0; attempt < 4; ++attempt) {
    compute_ticks(r.x, x_target, &r.x_ticks);
    const float need = (max_label_width(font, r.x_ticks) + lh) * static_cast<float>(r.x_ticks.major.size());
    if (need <= area.width() || x_target <= 2) break;
    x_target = std::max(2, std::min(x_target - 1, static_cast<int>(x_target * area.width() / need)));
  }
  r.area = area;

  // --- background, grid, labels: outside the data, in the window's current command ---
  dl.add_rect_filled(area, m.frame_bg);
  draw_grid(dl, area, r.x, r.x_ticks.minor, true, rgba(255, 255, 255, 12));
  draw_grid(dl, area, r.y, r.y_ticks.minor, false, rgba(255, 255, 255, 12));
  draw_grid(dl, area, r.x, r.x_ticks.major, true, rgba(255, 255, 255, 34));
  draw_grid(dl, area, r.y, r.y_ticks.major, false, rgba(255, 255, 255, 34));
  char buf[160];
  // A label that would overlap the previous one is left out (the ticks of a log axis crowd
  // towards the top of each decade); its grid line stays.
  float last_y = 1e30f;
  for (double t : r.y_ticks.major) {
    format_tick(t, r.y_ticks.precision, buf, sizeof buf);
    const float tw = font.text_width(buf);
    const float y = r.y.to_screen(t) - lh * 0.5f;
    if (std::fabs(y - last_y) < lh) continue;
    dl.add_text(font, {area.x0 - gap - tw, y}, m.text_disabled, buf);
    last_y = y;
  }
  float last_right = -1e30f;
  for (double t : r.x_ticks.major) {
    format_tick(t, r.x_ticks.precision, buf, sizeof buf);
    const float tw = font.text_width(buf);
    const float x = std::clamp(r.x.to_screen(t) - tw * 0.5f, frame.x0, std::max(frame.x0, frame.x1 - tw));
    if (x < last_right + lh * 0.5f) continue;
    dl.add_text(font, {x, area.y1 + gap}, m.text_disabled, buf);
    last_right = x + tw;
  }
  if (!b.title.empty()) {
    const float tw = font.text_width(b.title);
    dl.add_text(font, {std::max(frame.x0, (area.x0 + area.x1 - tw) * 0.5f), title_y}, m.text, b.title);
  }
  if (!b.y_label.empty()) dl.add_text(font, {frame.x0 + pad, y_label_y}, m.text, b.y_label);
  if (!b.x_label.empty()) {
    const float tw = font.text_width(b.x_label);
    dl.add_text(font, {std::max(frame.x0, (area.x0 + area.x1 - tw) * 0.5f), x_label_y}, m.text, b.x_label);
  }

  // --- series: clipped to the area only when some mark could leave it ---
  const float marker_r = kMarkerRadius * scale;
  const float thickness = kLineThickness * scale;
  const float reach = std::max(marker_r, thickness * 0.5f) + 1.0f;  // + the 1-pixel AA fringe
  const Rect safe{area.x0 + reach, area.y0 + reach, area.x1 - reach, area.y1 - reach};
  bool need_clip = false;
  for (const PlotPoint& p : b.points) {
    if (p.index < 0) continue;
    const float sx = r.x.to_screen(p.x), sy = r.y.to_screen(p.y);
    if (!(sx >= safe.x0 && sx <= safe.x1 && sy >= safe.y0 && sy <= safe.y1)) {
      need_clip = true;
      break;
    }
  }
  r.clipped = need_clip && !area.empty();
  if (r.clipped) dl.push_clip_rect(area);
  if (!area.empty()) {
    for (int si = 0; si < b.series_count; ++si) {
      const Series& s = b.series[static_cast<std::size_t>(si)];
      b.scratch.clear();
      for (std::size_t k = s.first; k <= s.first + s.count; ++k) {
        const bool end_of_run = k == s.first + s.count || b.points[k].index < 0;
        if (end_of_run) {
          if (!s.scatter && b.scratch.size() >= 2)
            dl.add_polyline(b.scratch.data(), static_cast<int>(b.scratch.size()), s.color, false, thickness);
          b.scratch.clear();
          continue;
        }
        const Vec2 sp{r.x.to_screen(b.points[k].x), r.y.to_screen(b.points[k].y)};
        if (s.scatter)
          draw_marker(dl, sp, marker_r, s.color);
        else
          b.scratch.push_back(sp);
      }
    }
  }
  if (r.clipped) dl.pop_clip_rect();

  // --- the hovered point: the nearest within the hover radius ---
  const Vec2 mouse = ctx.mouse_pos();
  if (b.it.hovered && area.contains(mouse)) {
    float best = kHoverRadius * scale;
    best *= best;
    for (int si = 0; si < b.series_count; ++si) {
      const Series& s = b.series[static_cast<std::size_t>(si)];
      for (std::size_t k = s.first; k < s.first + s.count; ++k) {
        const PlotPoint& p = b.points[k];
        if (p.index < 0) continue;
        const float dx = r.x.to_screen(p.x) - mouse.x, dy = r.y.to_screen(p.y) - mouse.y;
        const float d2 = dx * dx + dy * dy;
        if (d2 > best) continue;
        best = d2;
        r.hovered = true;
        r.hovered_series = si;
        r.hovered_index = p.index;
        r.hovered_x = p.x;
        r.hovered_y = p.y;
      }
    }
  }

  // --- legend ---
  int entries = 0;
  for (int si = 0; si < b.series_count; ++si) entries += !b.series[static_cast<std::size_t>(si)].label.empty();
  r.legend.resize(b.legend ? static_cast<std::size_t>(entries) : 0u);
  r.legend_rect = Rect{area.x0, area.y0, area.x0, area.y0};
  if (!r.legend.empty()) {
    const float swatch = std::round(lh * 1.2f);
    float label_w = 0.0f;
    for (std::size_t si = 0, e = 0; si < static_cast<std::size_t>(b.series_count); ++si) {
      const Series& s = b.series[si];
      if (s.label.empty()) continue;
      r.legend[e].label = s.label;
      r.legend[e].color = s.color;
      r.legend[e].scatter = s.scatter;
      ++e;
      label_w = std::max(label_w, font.text_width(s.label));
    }
    const Vec2 box{std::round(2.0f * gap + swatch + m.inner_spacing_x + label_w),
                   std::round(2.0f * gap + lh * static_cast<float>(r.legend.size()))};
    r.legend_rect = place_legend(b, area, box, pad);
    const Rect& lr = r.legend_rect;
    dl.add_rect_filled(lr, rgba(20, 22, 26, 215), m.frame_rounding);
    dl.add_rect(lr, m.border, m.frame_rounding);
    float y = lr.y0 + gap;
    for (const PlotLegendEntry& e : r.legend) {
      const Vec2 mid{lr.x0 + gap + swatch * 0.5f, y + lh * 0.5f};
      if (e.scatter)
        draw_marker(dl, mid, marker_r, e.color);
      else
        dl.add_line({lr.x0 + gap, mid.y}, {lr.x0 + gap + swatch, mid.y}, e.color, 2.0f * scale);
      dl.add_text(font, {lr.x0 + gap + swatch + m.inner_spacing_x, y}, m.text, e.label);
      y += lh;
    }
  }
  dl.add_rect(area, m.border);

  // --- the hovered point's read-out, beside the mouse and kept inside the frame ---
  if (r.hovered) {
    const Series& s = b.series[static_cast<std::size_t>(r.hovered_series)];
    const Vec2 p{r.x.to_screen(r.hovered_x), r.y.to_screen(r.hovered_y)};
    dl.add_circle(p, marker_r + 2.0f * scale, m.text, 0, 1.5f * scale);
    if (s.label.empty())
      std::snprintf(buf, sizeof buf, "%.5g, %.5g", r.hovered_x, r.hovered_y);
    else
      std::snprintf(buf, sizeof buf, "%s\n%.5g, %.5g", s.label.c_str(), r.hovered_x, r.hovered_y);
    const Vec2 ts = font.text_size(buf);
    const float off = std::round(12.0f * scale);
    float bx = mouse.x + off, by = mouse.y + off;
    if (bx + ts.x + 2.0f * gap > frame.x1) bx = mouse.x - off - ts.x - 2.0f * gap;
    if (by + ts.y + 2.0f * gap > frame.y1) by = mouse.y - off - ts.y - 2.0f * gap;
    const Rect box{std::round(bx), std::round(by), std::round(bx + ts.x + 2.0f * gap),
                   std::round(by + ts.y + 2.0f * gap)};
    dl.add_rect_filled(box, rgba(20, 22, 26, 235), m.frame_rounding);
    dl.add_rect(box, s.color, m.frame_rounding);
    dl.add_text(font, {box.x0 + gap, box.y0 + gap}, m.text, buf);
  }
  return r;
}

}  // namespace ui
