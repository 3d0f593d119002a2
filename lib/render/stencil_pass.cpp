// silclip — fans into the stencil, and stencil-clipped drawing (see stencil_pass.h).
#include "render/stencil_pass.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/gl_program.h"

namespace silclip {

StencilPass create_stencil_pass() {
  StencilPass p;
  p.program = load_program("fan.vert", "fan.frag");
  p.u_mvp = uniform_location(p.program, "u_mvp", "fan");
  p.u_fullscreen = uniform_location(p.program, "u_fullscreen", "fan");
  p.u_color = uniform_location(p.program, "u_color", "fan");
  glGenVertexArrays(1, &p.vao);
  glGenBuffers(1, &p.vbo);
  glBindVertexArray(p.vao);
  glBindBuffer(GL_ARRAY_BUFFER, p.vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
  glGenVertexArrays(1, &p.empty_vao);
  return p;
}

void destroy_stencil_pass(StencilPass& p) {
  if (p.program) glDeleteProgram(p.program);
  if (p.vbo) glDeleteBuffers(1, &p.vbo);
  GLuint v[2] = {p.vao, p.empty_vao};
  glDeleteVertexArrays(2, v);
  p = StencilPass();
}

void upload_fans(StencilPass& p, const float* triangles, std::size_t triangle_count) {
  glBindBuffer(GL_ARRAY_BUFFER, p.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangle_count * 9 * sizeof(float)), triangles,
               GL_STREAM_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  p.vertex_count = static_cast<GLsizei>(3 * triangle_count);
}

void draw_fans(const StencilPass& p, const glm::mat4& mvp) {
  glUseProgram(p.program);
  glUniformMatrix4fv(p.u_mvp, 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform1i(p.u_fullscreen, 0);
  glUniform4f(p.u_color, 0, 0, 0, 0);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  // One pass, both windings: the paper's two culled passes folded into two-sided stencil.
  glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
  glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
  // No clipping at the near and far planes: the winding number must not depend on them (and
  // stencil/winding_raster.h, the CPU reference, clips at w = ε only).
  glEnable(GL_DEPTH_CLAMP);
  glBindVertexArray(p.vao);
  glDrawArrays(GL_TRIANGLES, 0, p.vertex_count);
  glBindVertexArray(0);
  glDisable(GL_DEPTH_CLAMP);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glDisable(GL_STENCIL_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glUseProgram(0);
}

void fill_where_stencil(const StencilPass& p, const glm::vec4& color, const GLboolean mask[4]) {
  glUseProgram(p.program);
  glUniform1i(p.u_fullscreen, 1);
  glUniform4fv(p.u_color, 1, glm::value_ptr(color));
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glColorMask(mask[0], mask[1], mask[2], mask[3]);
  clip_to_stencil();
  glBindVertexArray(p.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  stop_clipping();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glUseProgram(0);
}

void clip_to_stencil() {
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0x00);
  glStencilFunc(GL_NOTEQUAL, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
}

void stop_clipping() {
  glDisable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
}

}  // namespace silclip
