// silclip — a step-through of stages (see step_through.h).
#include "step_through.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "panel.h"
#include "ui/layout.h"
#include "ui/widgets.h"

namespace silclip {

std::size_t StepThrough::total() const {
  std::size_t n = 0;
  for (std::size_t s : steps_) n += s;
  return n;
}

std::size_t StepThrough::stage_size(int stage) const {
  return stage >= 0 && static_cast<std::size_t>(stage) < steps_.size() ? steps_[static_cast<std::size_t>(stage)] : 0;
}

std::size_t StepThrough::position() const {
  if (empty()) return 0;
  std::size_t p = 0;
  for (int s = 0; s < stage_; ++s) p += steps_[static_cast<std::size_t>(s)];
  return p + index_;
}

void StepThrough::set_stages(const std::vector<std::size_t>& steps) {
  steps_ = steps;
  if (empty()) {
    stage_ = 0, index_ = 0;
    pause();
    return;
  }
  const int n = static_cast<int>(steps_.size());
  stage_ = std::min(std::max(stage_, 0), n - 1);
  if (steps_[static_cast<std::size_t>(stage_)] == 0) {
    int s = stage_;
    while (s < n && steps_[static_cast<std::size_t>(s)] == 0) ++s;
    if (s == n) {  // none later: the last stage with steps, at its end
      s = stage_;
      while (steps_[static_cast<std::size_t>(s)] == 0) --s;
      index_ = steps_[static_cast<std::size_t>(s)] - 1;
    } else {
      index_ = 0;
    }
    stage_ = s;
  }
  index_ = std::min(index_, steps_[static_cast<std::size_t>(stage_)] - 1);
}

bool StepThrough::seek(std::size_t p) {
  if (empty()) return false;
  p = std::min(p, total() - 1);
  if (p == position()) return false;
  int s = 0;
  while (p >= steps_[static_cast<std::size_t>(s)]) p -= steps_[static_cast<std::size_t>(s++)];
  stage_ = s, index_ = p;
  return true;
}

bool StepThrough::forward() { return !empty() && position() + 1 < total() && seek(position() + 1); }
bool StepThrough::back() { return !empty() && position() > 0 && seek(position() - 1); }
bool StepThrough::to_start() { return seek(0); }
bool StepThrough::to_end() { return !empty() && seek(total() - 1); }

void StepThrough::toggle_play() {
  if (playing_) {
    pause();
    return;
  }
  if (empty()) return;
  if (position() + 1 >= total()) to_start();
  playing_ = true;
  carry_ = 0.0;
}

bool StepThrough::tick(double dt) {
  if (!playing_ || empty()) return false;
  carry_ += std::max(0.0, dt) * std::max(speed, 1e-3);
  const double whole = std::floor(carry_);
  carry_ -= whole;
  const std::size_t last = total() - 1, here = position();
  const std::size_t to = whole >= static_cast<double>(last - here) ? last : here + static_cast<std::size_t>(whole);
  const bool moved = seek(to);
  if (to == last) pause();
  return moved;
}

void step_controls(ui::Context& ctx, StepThrough& s, SharedView& v, bool keys, const char* first, const char* last,
                   const char* log) {
  auto logged = [&](const char* what) {
    if (log && ctx.current_window()) ctx.log_item(std::string(log) + " " + what, ctx.current_window()->last_item);
  };
  if (ui::button(ctx, "|<")) s.to_start(), s.pause();
  logged("start");
  ui::item_tooltip(ctx, std::string("To the start: ") + first);
  ui::same_line(ctx);
  if (ui::button(ctx, "<") || (keys && ctx.take_key(ui::Key::PageUp))) s.back(), s.pause();
  logged("back");
  ui::item_tooltip(ctx, "One step back (PageUp); stops at the start");
  ui::same_line(ctx);
  if (ui::button(ctx, s.playing() ? "Pause###play" : "Play###play") || (keys && ctx.take_key(ui::Key::Space)))
    s.toggle_play();
  logged(s.playing() ? "pause" : "play");
  ui::item_tooltip(ctx, "Play the steps at the speed beside, or pause (Space); playing stops at the end");
  ui::same_line(ctx);
  if (ui::button(ctx, ">") || (keys && ctx.take_key(ui::Key::PageDown))) s.forward(), s.pause();
  logged("on");
  ui::item_tooltip(ctx, "One step on (PageDown); stops at the end");
  ui::same_line(ctx);
  if (ui::button(ctx, ">|")) s.to_end(), s.pause();
  logged("end");
  ui::item_tooltip(ctx, std::string("To the end: ") + last);
  int speed = static_cast<int>(s.speed);
  if (ui::slider_int(ctx, "speed", &speed, 1, 60, "%d steps/s")) s.speed = speed;
  logged("speed");
  ui::item_tooltip(ctx, "Steps a second while playing (steps/s: steps per second)");
  if (s.playing()) {
    s.tick(ctx.delta_time());
    v.animating = true;  // the next frame comes at once, not at the next input
  }
}

}  // namespace silclip
