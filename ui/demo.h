// The toolkit's demo: every widget there is, in panels docked under a main menu bar, for trying
// the toolkit by hand (silclip ui-demo), for screenshots and for the benchmark's sanity. Each
// panel is one function in demo.cpp; a new widget goes into the panel it belongs to, its state
// in DemoState.
//
// The default layout (demo_default_layout) shows every panel at once on a 1600 × 1000 display,
// with one leaf holding two tabs. The Panels menu closes and reopens panels and resets the
// layout; the layout is saved by the caller's DockSpace::autosave_path.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ui/context.h"
#include "ui/dock.h"
#include "ui/image_view.h"

namespace ui {

// A procedural RGBA8 image (rows top first) for the image panel: colour ramps, a checker and a
// ring, so zoom, pan and the read-out have something to show.
std::vector<std::uint8_t> make_demo_image(int width, int height);

struct DemoState {
  DockSpace dock;

  // Basics
  int clicks = 0;
  bool show_details = true;
  bool wireframe = false;
  int mode = 1;        // radio group
  float progress = 0.62f;

  // Values
  float opacity = 0.75f;
  float angle = 30.0f;
  int faces = 500;
  int level = 3;
  float epsilon = 0.001f;
  int seed = 42;
  float scale = 1.0f;  // drag
  int offset = 0;      // drag
  int render_mode = 2; // combo
  float tint[4] = {0.35f, 0.62f, 0.95f, 1.0f};

  // Table
  int selected_row = -1;

  // Image: the texture is the caller's (a GL name wrapped in a TextureId), the pixels its CPU
  // copy for the read-out.
  TextureId image = 0;
  int image_w = 0, image_h = 0;
  std::vector<std::uint8_t> image_rgba;
  ImageViewState image_view;

  // Stats: a ring of the last frame times, seconds.
  static constexpr int kFrameHistory = 120;
  float frame_times[kFrameHistory] = {};
  int frame_count = 0;  // frames recorded so far (the ring holds min(count, kFrameHistory))

  // For screenshots: open the combo's list and pin a tooltip on the first frames, so the
  // picture shows them too.
  bool showcase = false;

  DemoState();
};

// The layout built in code for a first run and for Panels ▸ Reset layout.
void demo_default_layout(DockSpace& dock);

// Submits the menu bar and the docked panels (between ctx.begin_frame and ctx.end_frame).
void show_demo(Context& ctx, DemoState& state);

}  // namespace ui
