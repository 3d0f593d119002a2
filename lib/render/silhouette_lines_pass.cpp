// silclip — quads with analytic coverage for lines (see silhouette_lines_pass.h).
#include "render/silhouette_lines_pass.h"

#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "render/gl_program.h"

namespace silclip {

namespace {
constexpr int kFloatsPerVertex = 3 + 3 + 2 + 4;
}

SilhouetteLinesPass create_silhouette_lines_pass() {
  SilhouetteLinesPass p;
  p.program = load_program("aa_line.vert", "aa_line.frag");
  p.u_mvp = uniform_location(p.program, "u_mvp", "aa_line");
  p.u_viewport = uniform_location(p.program, "u_viewport", "aa_line");
  p.u_half_width = uniform_location(p.program, "u_half_width", "aa_line");
  p.u_side = uniform_location(p.program, "u_side", "aa_line");
  p.u_mask = uniform_location(p.program, "u_mask", "aa_line");
  glGenVertexArrays(1, &p.vao);
  glGenBuffers(1, &p.vbo);
  glGenBuffers(1, &p.ebo);
  glBindVertexArray(p.vao);
  glBindBuffer(GL_ARRAY_BUFFER, p.vbo);
  const GLsizei stride = kFloatsPerVertex * sizeof(float);
  const int sizes[4] = {3, 3, 2, 4};
  std::size_t offset = 0;
  for (GLuint a = 0; a < 4; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
    offset += static_cast<std::size_t>(sizes[a]) * sizeof(float);
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.ebo);
  glBindVertexArray(0);
  return p;
}

void destroy_silhouette_lines_pass(SilhouetteLinesPass& p) {
  if (p.program) glDeleteProgram(p.program);
  GLuint b[2] = {p.vbo, p.ebo};
  glDeleteBuffers(2, b);
  if (p.vao) glDeleteVertexArrays(1, &p.vao);
  p = SilhouetteLinesPass();
}

void upload_segments(SilhouetteLinesPass& p, const float* segments, std::size_t count, const float* colors) {
  std::vector<float> v;
  v.reserve(count * 4 * kFloatsPerVertex);
  std::vector<std::uint32_t> idx;
  idx.reserve(count * 6);
  const float corners[4][2] = {{0, 1}, {0, -1}, {1, 1}, {1, -1}};
  for (std::size_t s = 0; s < count; ++s) {
    const std::uint32_t base = static_cast<std::uint32_t>(4 * s);
    for (const auto& c : corners) {
      v.insert(v.end(), segments + 6 * s, segments + 6 * s + 6);
      v.push_back(c[0]);
      v.push_back(c[1]);
      if (colors)
        v.insert(v.end(), colors + 4 * s, colors + 4 * s + 4);
      else
        v.insert(v.end(), {1.0f, 1.0f, 1.0f, 1.0f});
    }
    // Corners 0 (p0, +n), 2 (p1, +n), 3 (p1, -n), 1 (p0, -n) around the quad.
    idx.insert(idx.end(), {base, base + 2, base + 3, base, base + 3, base + 1});
  }
  glBindVertexArray(p.vao);
  glBindBuffer(GL_ARRAY_BUFFER, p.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(std::uint32_t)), idx.data(),
               GL_STREAM_DRAW);
  glBindVertexArray(0);
  p.index_count = static_cast<GLsizei>(idx.size());
}

void draw_segments(const SilhouetteLinesPass& p, const glm::mat4& mvp, int width, int height, float half_width_px,
                   LineBlend blend, GLuint mask_texture, bool depth_test) {
  glUseProgram(p.program);
  glUniformMatrix4fv(p.u_mvp, 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform2f(p.u_viewport, static_cast<float>(width), static_cast<float>(height));
  glUniform1f(p.u_half_width, half_width_px);
  glUniform1i(p.u_mask, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, mask_texture);
  GLint depth_func = GL_LESS;
  if (depth_test) {
    glGetIntegerv(GL_DEPTH_FUNC, &depth_func);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  switch (blend) {
    case LineBlend::Over:
      glUniform1i(p.u_side, 0);
      glBlendEquationSeparate(GL_FUNC_ADD, GL_MAX);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE);
      break;
    case LineBlend::AlphaMax:
      glUniform1i(p.u_side, 0);
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
      glBlendEquation(GL_MAX);
      glBlendFunc(GL_ONE, GL_ONE);
      break;
    case LineBlend::SilhouetteOutside:
    case LineBlend::SilhouetteInside:
      glUniform1i(p.u_side, blend == LineBlend::SilhouetteOutside ? 1 : 2);
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
      glBlendEquation(blend == LineBlend::SilhouetteOutside ? GL_MAX : GL_MIN);
      glBlendFunc(GL_ONE, GL_ONE);
      break;
  }
  glBindVertexArray(p.vao);
  glDrawElements(GL_TRIANGLES, p.index_count, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBlendEquation(GL_FUNC_ADD);
  glDisable(GL_BLEND);
  if (depth_test) {
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(static_cast<GLenum>(depth_func));
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glUseProgram(0);
}

}  // namespace silclip
