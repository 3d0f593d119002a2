#include "ui/demo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "ui/layout.h"
#include "ui/widgets.h"

namespace ui {
namespace {

// First positions of the demo's windows, packed in shelves: each window goes into the first
// row that has room left of the display's right edge (and is tall enough, unless it is the
// last row), else into a new row below; so none overlaps another while the display has room.
// A window for which there is no room left is cascaded from the top-left corner instead, so its
// title bar stays on screen. Sizes are logical pixels, scaled by the content scale like
// everything else. Only the first frame's placement matters (windows then stay where the user
// drags them).
class WindowFlow {
 public:
  explicit WindowFlow(const Context& ctx)
      : scale_(ctx.input.content_scale > 0.0f ? ctx.input.content_scale : 1.0f),
        margin_(std::round(12.0f * scale_)),
        display_(ctx.input.display_size) {}

  // The first position and the size of the next window of `logical_w` × `logical_h`.
  std::pair<Vec2, Vec2> next(float logical_w, float logical_h) {
    const Vec2 size{std::round(logical_w * scale_), std::round(logical_h * scale_)};
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      Row& r = rows_[i];
      const bool last = i + 1 == rows_.size();
      if (r.x + size.x <= display_.x && (last || size.y <= r.height)) return place(r, size);
    }
    const float y = rows_.empty() ? margin_ : rows_.back().y + rows_.back().height + margin_;
    if (!rows_.empty() && y + size.y > display_.y) {
      const float step = std::round(28.0f * scale_) * static_cast<float>(++cascaded_);
      return {{margin_ + step, margin_ + step}, size};
    }
    rows_.push_back({y, 0.0f, margin_});
    return place(rows_.back(), size);
  }

 private:
  struct Row {
    float y, height, x;  // x: where the next window in the row starts
  };
  std::pair<Vec2, Vec2> place(Row& r, Vec2 size) {
    const Vec2 pos{r.x, r.y};
    r.x += size.x + margin_;
    r.height = std::max(r.height, size.y);
    return {pos, size};
  }

  float scale_, margin_;
  Vec2 display_;
  std::vector<Row> rows_;
  int cascaded_ = 0;
};

// Text, buttons, checkboxes, same_line, indent and separators.
void demo_window_basic(Context& ctx, DemoState& s, std::pair<Vec2, Vec2> place) {
  begin_window(ctx, "Basic widgets", place.first, place.second);
  text(ctx, "Immediate-mode UI, drawn by ui::Gl3Renderer.");
  text_disabled(ctx, "text_disabled: greyed-out text");
  separator(ctx);

  if (button(ctx, "Click me")) ++s.clicks;
  same_line(ctx);
  if (button(ctx, "Reset")) s.clicks = 0;
  same_line(ctx);
  char buf[64];
  std::snprintf(buf, sizeof buf, "clicked %d times", s.clicks);
  text(ctx, buf);

  checkbox(ctx, "Show details", &s.show_details);
  checkbox(ctx, "Wireframe", &s.wireframe);
  if (s.show_details) {
    indent(ctx);
    text(ctx, "Indented under the checkbox.");
    text_disabled(ctx, s.wireframe ? "wireframe: on" : "wireframe: off");
    unindent(ctx);
  }
  separator(ctx);
  text(ctx, "Latin-1: caf\xc3\xa9, na\xc3\xafve, \xc2\xb1" "5 \xc2\xb0" "C");
  end_window(ctx);
}

// Sliders and number fields (ctrl-click a slider to type a value).
void demo_window_values(Context& ctx, DemoState& s, std::pair<Vec2, Vec2> place) {
  begin_window(ctx, "Sliders and inputs", place.first, place.second);
  slider_float(ctx, "opacity", &s.opacity, 0.0f, 1.0f, "%.2f");
  slider_float(ctx, "angle", &s.angle, -180.0f, 180.0f, "%.1f deg");
  slider_int(ctx, "faces", &s.faces, 4, 5000);
  slider_int(ctx, "level", &s.level, 0, 6);
  separator(ctx);
  input_float(ctx, "epsilon", &s.epsilon, "%.4f");
  input_int(ctx, "seed", &s.seed);
  text_disabled(ctx, "ctrl-click a slider to type; Enter commits");
  end_window(ctx);
}

// Frame time (the last frame and the mean over the history), draw data and font.
void demo_window_stats(Context& ctx, DemoState& s, std::pair<Vec2, Vec2> place) {
  const float dt = ctx.delta_time();
  if (ctx.frame() > 1) {
    s.frame_times[s.frame_count % DemoState::kFrameHistory] = dt;
    ++s.frame_count;
  }
  const int n = std::min(s.frame_count, DemoState::kFrameHistory);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += s.frame_times[i];
  const double mean = n > 0 ? sum / n : 0.0;

  begin_window(ctx, "Stats", place.first, place.second);
  char buf[160];
  std::snprintf(buf, sizeof buf, "frame %.2f ms", dt * 1000.0);
  text(ctx, buf);
  std::snprintf(buf, sizeof buf, "mean %.2f ms (%.0f fps) over %d frames", mean * 1000.0,
                mean > 0.0 ? 1.0 / mean : 0.0, n);
  text(ctx, buf);
  separator(ctx);
  // draw_data() is still the previous frame's until end_frame.
  const DrawData& dd = ctx.draw_data();
  std::snprintf(buf, sizeof buf, "%zu lists, %zu vertices, %zu indices", dd.lists.size(),
                dd.total_vertices, dd.total_indices);
  text(ctx, buf);
  std::snprintf(buf, sizeof buf, "display %.0f x %.0f, scale %.2f", ctx.input.display_size.x,
                ctx.input.display_size.y, ctx.input.content_scale);
  text(ctx, buf);
  const Font& f = ctx.font();
  std::snprintf(buf, sizeof buf, "font %.0f px, %s, atlas %d x %d", f.pixel_size(),
                f.is_bitmap() ? "bitmap" : "TrueType", f.atlas_width(), f.atlas_height());
  text(ctx, buf);
  end_window(ctx);
}

}  // namespace

void show_demo(Context& ctx, DemoState& state) {
  WindowFlow flow(ctx);
  demo_window_basic(ctx, state, flow.next(340.0f, 240.0f));
  demo_window_values(ctx, state, flow.next(360.0f, 215.0f));
  demo_window_stats(ctx, state, flow.next(330.0f, 155.0f));
}

}  // namespace ui
