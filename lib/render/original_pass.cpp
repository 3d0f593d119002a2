#include "render/original_pass.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/gl_program.h"

namespace silclip {

OriginalPass create_original_pass() {
  const std::string name = "original.vert + original.frag";
  OriginalPass p;
  p.program = load_program("original.vert", "original.frag");
  try {
    p.u_model_view = uniform_location(p.program, "u_model_view", name);
    p.u_projection = uniform_location(p.program, "u_projection", name);
    p.u_normal_matrix = uniform_location(p.program, "u_normal_matrix", name);
    p.u_mode = uniform_location(p.program, "u_mode", name);
    p.u_flat = uniform_location(p.program, "u_flat", name);
    p.u_base_color = uniform_location(p.program, "u_base_color", name);
    p.u_back_color = uniform_location(p.program, "u_back_color", name);
    p.u_wire_color = uniform_location(p.program, "u_wire_color", name);
    p.u_normal_mapped = uniform_location(p.program, "u_normal_mapped", name);
    p.u_normal_map = uniform_location(p.program, "u_normal_map", name);
    p.u_color_mapped = uniform_location(p.program, "u_color_mapped", name);
    p.u_color_map = uniform_location(p.program, "u_color_map", name);
  } catch (...) {
    destroy_original_pass(p);
    throw;
  }
  return p;
}

void draw_original(const OriginalPass& pass, const MeshBuffers& mesh, const glm::mat4& model_view,
                   const glm::mat4& projection, const OriginalStyle& style) {
  if (mesh.index_count == 0) return;
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model_view)));
  glUseProgram(pass.program);
  glUniformMatrix4fv(pass.u_model_view, 1, GL_FALSE, glm::value_ptr(model_view));
  glUniformMatrix4fv(pass.u_projection, 1, GL_FALSE, glm::value_ptr(projection));
  glUniformMatrix3fv(pass.u_normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
  glUniform1i(pass.u_flat, style.flat ? 1 : 0);
  glUniform3fv(pass.u_base_color, 1, glm::value_ptr(style.base_color));
  glUniform3fv(pass.u_back_color, 1, glm::value_ptr(style.back_color));
  glUniform4fv(pass.u_wire_color, 1, glm::value_ptr(style.wire_color));
  glUniform1i(pass.u_normal_mapped, style.normal_map ? 1 : 0);
  glUniform1i(pass.u_normal_map, 0);
  glUniform1i(pass.u_color_mapped, style.color_map ? 1 : 0);
  glUniform1i(pass.u_color_map, 1);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, style.color_map);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, style.normal_map);
  glBindVertexArray(mesh.vao);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);  // open meshes show their back faces, tinted
  if (style.blend_by_destination_alpha) {
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_ZERO, GL_ONE);
  } else {
    glDisable(GL_BLEND);
  }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  if (style.wireframe) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  glUniform1i(pass.u_mode, 0);
  glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_BLEND);

  if (style.wireframe) {
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    glUniform1i(pass.u_mode, 1);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
}

void destroy_original_pass(OriginalPass& pass) {
  if (pass.program) glDeleteProgram(pass.program);
  pass = OriginalPass();
}

}  // namespace silclip
