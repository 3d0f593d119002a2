// silclip — a step-through of stages, each of a number of steps (the Stencil and Contours
// panels' walk through paper §6: the contours one at a time, the loops, the fans, the
// antialiasing). Forward and back step once and stop at either end; play advances at `speed`
// steps a second with the frame's time and stops at the end; to_start and to_end jump. A stage
// with no steps is passed over. The stages' sizes change with the view (set_stages): the
// position stays in its stage, its index clamped to the new size. step_controls is its row of
// buttons in a panel.
#pragma once
#include <cstddef>
#include <vector>

namespace ui {
class Context;
}

namespace silclip {

struct SharedView;

class StepThrough {
 public:
  // The number of steps of each stage, in order. Keeps the current stage (when it still has
  // steps; else the nearest later one with steps, or the last one with steps) and its index.
  void set_stages(const std::vector<std::size_t>& steps);
  std::size_t total() const;  // every stage's steps
  bool empty() const { return total() == 0; }
  // The position among all the steps, 0 .. total()-1 (0 when empty).
  std::size_t position() const;
  // The current stage and the step within it (0 .. its size - 1).
  int stage() const { return stage_; }
  std::size_t index() const { return index_; }
  std::size_t stage_size(int stage) const;

  // Each true when the position changed. forward at the end and back at the start stop there.
  bool forward();
  bool back();
  bool to_start();
  bool to_end();
  bool seek(std::size_t position);  // clamped to the steps

  // Play from here (from the start when at the end) or pause.
  void toggle_play();
  void pause() { playing_ = false, carry_ = 0.0; }
  bool playing() const { return playing_; }
  double speed = 4.0;  // steps a second while playing, > 0
  // Advances by dt seconds of play; true when the position changed. Stops at the end.
  bool tick(double dt);

 private:
  std::vector<std::size_t> steps_;
  int stage_ = 0;
  std::size_t index_ = 0;
  bool playing_ = false;
  double carry_ = 0.0;  // a part of a step played but not yet taken
};

// The step-through's buttons in one row: to the start, back, play/pause, forward, to the end and
// the speed, each with its tooltip; with `keys` also Space (play/pause), PageUp (back) and
// PageDown (forward), each taken (ui::Context::take_key) so one panel acts on a press. While it
// plays, advances by the frame's time and sets v.animating (the window draws the next frame at
// once instead of sleeping until input). `first` and `last` name the ends in the tooltips ("the
// first contour"). `log`: also logs the buttons for scripted input (--geometry) as "LOG start",
// "LOG back", "LOG play" (or "LOG pause" while it plays), "LOG on", "LOG end" and "LOG speed" (two panels' rows share their
// labels). Every panel's step-through (Hull, Forest, Contours, Stencil) is one of these.
void step_controls(ui::Context& ctx, StepThrough& s, SharedView& v, bool keys, const char* first, const char* last,
                   const char* log = nullptr);

}  // namespace silclip
