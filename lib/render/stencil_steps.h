// silclip — the stencil setting and the antialiasing of paper §6 one step at a time, for the
// teaching views (the Stencil and Contours panels' step-through, `silclip render --mode stencil
// --fans K` and `--mode lines`).
//
// compute_stencil_steps does the per-view CPU work of render_frame (silhouette extraction with
// the forest, the contours, the loop decomposition at scene.max_loop_length, one fan per loop,
// relative to the original's buffer origin) and keeps every piece, so that a view can show the
// contours one by one, the loops one by one, the winding buffer after the first K fans, the
// silhouette lines' alpha ramp alone, and the frame. The fans and the matrix are exactly those
// render_frame draws, so the winding buffer after all the fans is the full stencil pass, pixel
// for pixel.
//
// Steps draw into the bound framebuffer (an offscreen target: the ramp needs the shareable
// stencil of one); they re-upload what they draw into the scene's buffers, which every frame
// overwrites, so a step may follow any other drawing of the same scene.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/silhouette_clipping.h"
#include "stencil/contours.h"
#include "stencil/fans.h"

namespace silclip {

struct StencilSteps {
  RenderCamera camera;
  bool fallback = false;            // eye inside the original's convex hull: no silhouette steps
  std::size_t silhouette_edges = 0;
  Contours contours;                // the silhouette edges chained into closed contours
  Contours loops;                   // the contours after loop decomposition (= contours when off)
  Fans fans;                        // one fan per loop, relative to the original's buffer origin
  std::vector<float> segments;      // the silhouette edges, 6 floats each, same origin
  glm::mat4 mvp{1.0f};              // projection × model view for that origin, as render_frame's
  double origin[3] = {0, 0, 0};     // the original's buffer origin
  const double* positions = nullptr;  // the original's vertices (3 doubles each), while it lives
  double cpu_extract_ms = 0, cpu_contours_ms = 0, cpu_fans_ms = 0;  // what making them took

  std::size_t fan_count() const { return fans.loops(); }
};

// The stages a teaching view walks through, in order, and how many steps each has for `steps`:
// one a contour, one a loop, one a fan (the winding buffer after fans [0, k]), the lines'
// alpha ramp, the final frame. With the eye inside the convex hull only the frame (the
// original is drawn instead).
enum StencilStage : int { kStageChain = 0, kStageDecompose, kStageFans, kStageRamp, kStageFinal, kStageCount };
std::vector<std::size_t> stencil_stage_steps(const StencilSteps& steps);

// The per-view pieces for `camera` (the scene's current max_loop_length). CPU only.
StencilSteps compute_stencil_steps(SilhouetteClippingScene& scene, const RenderCamera& camera);

// Clears the bound target (colour transparent, depth 1, stencil 0) and accumulates the fans of
// loops [0, k) in its stencil (k is clamped to the fan count), as render_frame's stencil pass
// does for all of them: afterwards the stencil holds their winding number mod 256.
void draw_first_fans(SilhouetteClippingScene& scene, const StencilSteps& steps, std::size_t k);

// Clears the bound target and leaves in its alpha what the antialiasing pass of the clipped-aa
// frame leaves there before the coarse hull blends by it (the ramp outside the outline by MAX,
// 1 wherever the stencil is non-zero, the ramp inside by MIN); the stencil holds every fan.
// False when the bound framebuffer's stencil cannot be shared (the default framebuffer).
bool draw_antialiasing_alpha(SilhouetteClippingScene& scene, const StencilSteps& steps);

// The silhouette lines' alpha ramp alone from that alpha (width*height bytes, any row order):
// the fractional values, where the lines set a pixel's coverage; 0 and 255 (outside, and the
// interior the stencil fills) become 0.
std::vector<std::uint8_t> ramp_alone(const std::vector<std::uint8_t>& rgba);

// Loop k's fan outline in window pixels (x right, y up from the bottom row, as GL's window
// coordinates): its boundary edges and the spokes to its centre, 4 floats a segment (x0, y0, x1,
// y1). Segments with an end behind the eye are left out. Empty when k is not a loop.
std::vector<float> fan_outline(const StencilSteps& steps, std::size_t k);
// Loop k of `c` (the contours or the loops of `steps`) in the same window pixels.
std::vector<float> loop_outline(const StencilSteps& steps, const Contours& c, std::size_t k);

// Draws window-pixel segments (as fan_outline gives them) 1 + 2·radius pixels wide into an RGBA8
// image of width x height whose rows run from the top (row 0 at the top, as a PNG): the outline
// over a false-colour picture (a picture shown shrunk needs a radius to stay visible). Clipped
// to the image.
void draw_window_segments(std::vector<std::uint8_t>& rgba_top_first, int width, int height,
                          const std::vector<float>& segments, const std::uint8_t colour[4], int radius = 0);

}  // namespace silclip
