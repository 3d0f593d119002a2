// silclip — the stencil pass of silhouette clipping (paper §6) and the passes that read it.
//
// The fans of the contour loops (stencil/fans.h) are drawn with colour, depth writes and the
// depth test off, and two-sided stencil in one pass: counter-clockwise (front-facing) triangles
// INCR_WRAP, clockwise ones DECR_WRAP. Afterwards the stencil holds, modulo 256, the winding
// number of the silhouette about each pixel (stencil/winding_raster.h is the CPU reference);
// non-zero is inside the original's silhouette.
#pragma once
#include <epoxy/gl.h>

#include <cstddef>

#include <glm/glm.hpp>

namespace silclip {

struct StencilPass {
  GLuint program = 0, vao = 0, vbo = 0, empty_vao = 0;
  GLint u_mvp = -1, u_fullscreen = -1, u_color = -1;
  GLsizei vertex_count = 0;
};

StencilPass create_stencil_pass();
void destroy_stencil_pass(StencilPass& p);
// 9 floats per triangle, positions relative to the origin the mvp expects.
void upload_fans(StencilPass& p, const float* triangles, std::size_t triangle_count);
// Accumulates the winding numbers into the bound target's stencil (the caller clears it).
// Leaves the stencil test off and the colour mask all on.
void draw_fans(const StencilPass& p, const glm::mat4& mvp);
// Writes `color` to the channels in `mask` wherever the stencil is not zero (the
// antialiasing pass's "alpha = 1 inside", and the stencil false-colour view).
void fill_where_stencil(const StencilPass& p, const glm::vec4& color, const GLboolean mask[4]);
// Sets the stencil test so that what is drawn next lands only where the stencil is not zero.
void clip_to_stencil();
void stop_clipping();

}  // namespace silclip
