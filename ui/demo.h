// The toolkit's demo: a few floating windows that show every widget there is, for trying the
// toolkit by hand (silclip ui-demo) and for screenshots. Each window is one function in
// demo.cpp (demo_window_basic, ...); a new widget goes into the window it belongs to, or a new
// window with its own function, its state in DemoState.
#pragma once

#include <string>

#include "ui/context.h"

namespace ui {

// Everything the demo's widgets edit, kept by the caller across frames.
struct DemoState {
  // Basic
  int clicks = 0;
  bool show_details = true;
  bool wireframe = false;

  // Values
  float opacity = 0.75f;
  float angle = 30.0f;
  int faces = 500;
  int level = 3;
  float epsilon = 0.001f;
  int seed = 42;

  // Stats: a ring of the last frame times, seconds.
  static constexpr int kFrameHistory = 120;
  float frame_times[kFrameHistory] = {};
  int frame_count = 0;  // frames recorded so far (the ring holds min(count, kFrameHistory))
};

// Submits the demo's windows (call between ctx.begin_frame and ctx.end_frame). Their first
// positions flow left to right, top to bottom over the display, without overlapping.
void show_demo(Context& ctx, DemoState& state);

}  // namespace ui
