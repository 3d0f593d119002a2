// silclip — the first desktop window: the original mesh Phong-shaded under an orbit camera.
//
// Controls: left-drag orbits (turntable), right-drag / middle-drag / shift+left-drag pans,
// the wheel zooms towards the target, F or a double-click frames the model, R resets the
// view, W toggles the wireframe overlay, N toggles flat shading, Esc closes. The title shows
// the model name, its face count and the GPU time of the last frame.
#pragma once
#include <string>

#include "mesh/raw_mesh.h"

namespace silclip {

struct ViewerOptions {
  // When set: render `frames` frames offscreen at width x height (hidden window, 4x MSAA where
  // the GL has it), write the last one to this image (format from the extension) and return
  // 0 without waiting for input. Used by tests and by the documentation's figures.
  std::string screenshot_path;
  int width = 1280, height = 800;  // window size (screen units) or screenshot size (pixels)
  int frames = 3;
};

// Opens the window (OpenGL 3.3 core) and runs until it is closed. Returns 0, or 2 with one
// line on stderr when there is no display, no GLFW, no GL 3.3 core context, the shaders are
// missing or broken, or the screenshot cannot be written.
int run_viewer(const RawMesh& mesh, const std::string& title, const ViewerOptions& opts);

}  // namespace silclip
