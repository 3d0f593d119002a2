#include "render/inspect_pass.h"

#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "render/gl_program.h"

namespace silclip {

InspectPass create_inspect_pass() {
  const std::string name = "inspect.vert + inspect.frag";
  InspectPass p;
  p.program = load_program("inspect.vert", "inspect.frag");
  try {
    p.u_model_view = uniform_location(p.program, "u_model_view", name);
    p.u_projection = uniform_location(p.program, "u_projection", name);
    p.u_normal_matrix = uniform_location(p.program, "u_normal_matrix", name);
    p.u_alpha = uniform_location(p.program, "u_alpha", name);
    p.u_flat = uniform_location(p.program, "u_flat", name);
  } catch (...) {
    destroy_inspect_pass(p);
    throw;
  }
  return p;
}

void destroy_inspect_pass(InspectPass& p) {
  if (p.program) glDeleteProgram(p.program);
  p = {};
}

ColouredMesh upload_coloured_mesh(const double* positions, std::size_t vertex_count, const std::uint32_t* triangles,
                                  std::size_t face_count, const float* rgba) {
  ColouredMesh m;
  m.mesh = upload_mesh(positions, vertex_count, triangles, face_count);
  glBindVertexArray(m.mesh.vao);
  glGenBuffers(1, &m.color_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.color_vbo);
  std::vector<float> grey;
  if (!rgba) {
    grey.assign(4 * vertex_count, 0.6f);
    for (std::size_t v = 0; v < vertex_count; ++v) grey[4 * v + 3] = 1.0f;
    rgba = grey.data();
  }
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(4 * vertex_count * sizeof(float)), rgba, GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(kAttribColor);
  glVertexAttribPointer(kAttribColor, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return m;
}

void set_colours(ColouredMesh& m, const float* rgba) {
  if (!m.color_vbo) return;
  glBindBuffer(GL_ARRAY_BUFFER, m.color_vbo);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(4 * m.mesh.vertex_count * sizeof(float)), rgba);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void destroy_coloured_mesh(ColouredMesh& m) {
  if (m.color_vbo) glDeleteBuffers(1, &m.color_vbo);
  m.color_vbo = 0;
  destroy_mesh(m.mesh);
}

void draw_coloured(const InspectPass& p, const ColouredMesh& m, const glm::mat4& model_view, const glm::mat4& projection,
                   const InspectStyle& style) {
  if (m.mesh.index_count == 0) return;
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model_view)));
  glUseProgram(p.program);
  glUniformMatrix4fv(p.u_model_view, 1, GL_FALSE, glm::value_ptr(model_view));
  glUniformMatrix4fv(p.u_projection, 1, GL_FALSE, glm::value_ptr(projection));
  glUniformMatrix3fv(p.u_normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
  glUniform1f(p.u_alpha, style.alpha);
  glUniform1i(p.u_flat, style.flat ? 1 : 0);
  if (style.depth_test) glEnable(GL_DEPTH_TEST);
  else glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(style.depth_write ? GL_TRUE : GL_FALSE);
  if (style.cull_back) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
  if (style.alpha < 1.0f) {
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    // Colour over the target; alpha: coverage, max of the two (the picture keeps its own).
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glDisable(GL_BLEND);
  }
  glBindVertexArray(m.mesh.vao);
  glDrawElements(GL_TRIANGLES, m.mesh.index_count, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glUseProgram(0);
}

}  // namespace silclip
