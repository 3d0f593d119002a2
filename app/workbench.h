// silclip — the desktop application: the model and every step of silhouette clipping in docked
// panels (ui/dock.h) under a menu bar. Viewport (the picture, orbit camera, render mode), Hull
// (the nested sequence slider), Atlas (the baked maps), Stencil (the winding numbers), Forest
// (the anchored cones per node), Contours (the extracted loops) and Stats (where the time goes).
// The layout is saved after a change and restored at start.
#pragma once

#include <string>
#include <vector>

#include "workbench_session.h"

namespace silclip {

struct WorkbenchOptions {
  SessionOptions session;
  std::string screenshot;          // "": interactive; else draw frames offscreen, save, exit
  int width = 1600, height = 1000;  // window (screen units) or screenshot (pixels)
  long long frames = 0;            // screenshot: frames after the model is ready; else 0 = until closed
  float scale = 0.0f;              // content scale (0: the monitor's)
  std::string layout;              // layout file ("": not saved)
  bool reset_layout = false;
  double wait_s = 600.0;           // screenshot: longest wait for the preprocessing
  std::string geometry;            // interactive: where the items are and the model's state, for
                                   // scripted input (tests/workbench_mouse.py); "": not written
  std::string panel;               // the tab to bring to front in its leaf ("": as the layout has it)
  RenderMode mode = RenderMode::ClippedAA;  // the viewport's first mode
  bool verify = false;             // run the Hull panel's nesting check once ready
  bool faces_given = false;        // --faces on the command line (checked against the model)
  long long node = -1;             // the forest node selected at start (its stream unit), -1: none
  std::vector<std::string> hulls;  // external hulls (--hull), checked before any window opens
  struct PanelOption {
    std::string panel, key, value;
  };
  std::vector<PanelOption> panel_options;  // --set: over the layout file's
  // --screenshot with --viewport: the viewport's picture alone at width x height, rendered at
  // `supersample` times that and box-filtered, on a transparent (or solid) background.
  bool viewport_only = false;
  int supersample = 1;
  bool transparent = true;
};

// The hull level a typed face count lands on (the Hull slider's ctrl-click, the export dialog):
// a positive count on the outer sequence, a negative one on the inner; the level with exactly
// that many faces, else the next with fewer (a collapse removes two), clamped to the sequence.
// *said tells what was done when it is not exactly what was typed (more faces than the
// original's, fewer than the sequence reaches and why it stopped there), "" when it is.
// `asked_coarsest`: the faces the sequence was built towards (SessionOptions::coarsest).
int level_for_typed_faces(const ProgressiveHull& h, double typed, std::size_t asked_coarsest, std::string* said);

// Returns 0; throws InputError (one line) for a display, GL or screenshot failure.
int run_workbench(const WorkbenchOptions& options);

}  // namespace silclip
