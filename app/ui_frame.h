// silclip — putting a built UI frame on screen or into an image: the steps the ui-demo and the
// application share (clear, draw the draw data; read an offscreen target back for a screenshot).
#pragma once
#include <epoxy/gl.h>

#include <cstdint>
#include <vector>

#include "render/offscreen_target.h"
#include "ui/backend_gl3.h"

namespace silclip {

// Binds framebuffer `fbo` (0: the window's) with a width x height viewport, clears it to
// `clear` (RGBA) and draws `data`.
void draw_ui_frame(ui::Gl3Renderer& renderer, const ui::DrawData& data, GLuint fbo, int width, int height,
                   const float clear[4]);

// The target's pixels, rows top first (for write_image_rgba8), after glFinish; unbinds it.
// Throws GlError when GL reported an error while the frames were drawn.
std::vector<std::uint8_t> read_ui_frame(const OffscreenTarget& target);

}  // namespace silclip
