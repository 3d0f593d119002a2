// silclip — an offscreen render target of any size: RGBA8 colour and DEPTH24_STENCIL8, single
// sample (the stencil holds exact winding numbers; multisampling would blur them), with
// read-back of colour, alpha, depth and stencil. Needs a current GL 3.3 core context.
#pragma once
#include <epoxy/gl.h>

#include <cstdint>
#include <vector>

namespace silclip {

struct OffscreenTarget {
  GLuint fbo = 0, color = 0, depth_stencil = 0;
  int width = 0, height = 0;
};

// Throws GlError when the size exceeds GL_MAX_RENDERBUFFER_SIZE or the framebuffer is incomplete.
OffscreenTarget create_offscreen_target(int width, int height);
void destroy_offscreen_target(OffscreenTarget& t);
// Binds it as the draw and read framebuffer and sets the viewport to all of it.
void bind_offscreen_target(const OffscreenTarget& t);

// Read-backs, rows bottom first (GL's order): RGBA8 (4 bytes a pixel), depth in [0, 1], stencil.
std::vector<std::uint8_t> read_rgba(const OffscreenTarget& t);
std::vector<float> read_depth(const OffscreenTarget& t);
std::vector<std::uint8_t> read_stencil(const OffscreenTarget& t);

// Rows flipped (bottom-first <-> top-first) for an image file; `channels` bytes a pixel.
std::vector<std::uint8_t> flip_rows(const std::vector<std::uint8_t>& pixels, int width, int height, int channels);

}  // namespace silclip
