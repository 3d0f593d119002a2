// silclip — the viewport's picture as an image of any size: rendered offscreen at size × ss
// (supersampling 1 to 4), every panel's 3D drawing and overlay in it as in the viewport, then
// box-filtered down to the size asked for, on a transparent or a solid background. Never the
// window: no menu, popup or panel is in it. What File ▸ Save the viewport, Ctrl+S and
// `view --screenshot --viewport --supersample N` write.
#pragma once

#include <cstdint>
#include <vector>

#include "panel.h"

namespace silclip {

struct ViewportShot {
  int width = 0, height = 0;  // the image's size
  int supersample = 1;        // 1 to 4: rendered at width·ss × height·ss
  bool transparent = true;    // else composited over `background`
  float background[4] = {0.12f, 0.13f, 0.15f, 1.0f};
};

// The box filter: `src` (sw × sh RGBA8, any row order) averaged over ss × ss blocks into
// (sw / ss) × (sh / ss), with premultiplied alpha (a transparent texel adds no colour); then, when
// `background` is given, composited over it (opaque result). Rows keep their order.
std::vector<std::uint8_t> box_downsample(const std::vector<std::uint8_t>& src, int sw, int sh, int ss,
                                         const float* background);

// The viewport's picture under the shared camera as `shot` asks, RGBA8 rows top first. Needs a
// ready session and the GL context; throws InputError when the size is beyond what the GL can
// render (width·ss or height·ss over its largest renderbuffer).
std::vector<std::uint8_t> render_viewport_shot(Session& s, SharedView& v, const ViewportShot& shot);

}  // namespace silclip
