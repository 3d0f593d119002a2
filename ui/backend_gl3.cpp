#include "ui/backend_gl3.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace ui {
namespace {

const char* const kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform mat4 u_projection;
out vec2 v_uv;
out vec4 v_color;
void main() {
  v_uv = a_uv;
  v_color = a_color;
  gl_Position = u_projection * vec4(a_pos, 0.0, 1.0);
}
)";

// The font texture is swizzled to (1, 1, 1, r), so text, shapes (the atlas' white texel) and
// RGBA images all take colour = vertex colour × texel.
const char* const kFragmentShader = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_texture;
out vec4 frag_color;
void main() {
  frag_color = v_color * texture(u_texture, v_uv);
}
)";

// A GL info log on one line (the commands report errors as one line).
std::string one_line(std::string log) {
  while (!log.empty() && (log.back() == '\n' || log.back() == '\r' || log.back() == ' ')) log.pop_back();
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log[i] == '\n' || log[i] == '\r') log.replace(i, 1, "; ");
  return log;
}

GLuint compile(GLenum type, const char* source, std::string* error) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, &log[0]);
  log.resize(std::char_traits<char>::length(log.c_str()));
  if (error)
    *error = std::string("ui: the ") + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
             " shader does not compile: " + one_line(log);
  glDeleteShader(shader);
  return 0;
}

// A clip coordinate (UI pixels × scale) to a whole framebuffer pixel boundary in [0, limit]:
// pixel i is inside [a, b) when its centre i + 0.5 is, i.e. for round(a) <= i < round(b).
// NaN maps to 0; huge values clamp before the conversion to int.
int pixel_edge(float v, int limit) {
  if (!(v > 0.0f)) return 0;
  if (v >= static_cast<float>(limit)) return limit;
  return static_cast<int>(std::floor(v + 0.5f));
}

// Everything render() changes, captured before and put back after.
struct GlStateBackup {
  GLint program = 0, vao = 0, array_buffer = 0, active_texture = 0, texture = 0, sampler = 0;
  GLint viewport[4] = {}, scissor_box[4] = {};
  GLint blend_src_rgb = 0, blend_dst_rgb = 0, blend_src_alpha = 0, blend_dst_alpha = 0;
  GLint blend_eq_rgb = 0, blend_eq_alpha = 0;
  GLint polygon_mode[2] = {GL_FILL, GL_FILL};
  GLboolean blend = 0, cull = 0, depth = 0, stencil = 0, scissor = 0, primitive_restart = 0;

  void save() {
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    glGetIntegerv(GL_SAMPLER_BINDING, &sampler);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_SCISSOR_BOX, scissor_box);
    glGetIntegerv(GL_BLEND_SRC_RGB, &blend_src_rgb);
    glGetIntegerv(GL_BLEND_DST_RGB, &blend_dst_rgb);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &blend_src_alpha);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &blend_dst_alpha);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &blend_eq_rgb);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blend_eq_alpha);
    glGetIntegerv(GL_POLYGON_MODE, polygon_mode);
    blend = glIsEnabled(GL_BLEND);
    cull = glIsEnabled(GL_CULL_FACE);
    depth = glIsEnabled(GL_DEPTH_TEST);
    stencil = glIsEnabled(GL_STENCIL_TEST);
    scissor = glIsEnabled(GL_SCISSOR_TEST);
    primitive_restart = glIsEnabled(GL_PRIMITIVE_RESTART);
  }

  static void set(GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); }

  void restore() const {
    glUseProgram(static_cast<GLuint>(program));
    glBindVertexArray(static_cast<GLuint>(vao));
    glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(array_buffer));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture));
    glBindSampler(0, static_cast<GLuint>(sampler));
    glActiveTexture(static_cast<GLenum>(active_texture));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    glScissor(scissor_box[0], scissor_box[1], scissor_box[2], scissor_box[3]);
    glBlendEquationSeparate(static_cast<GLenum>(blend_eq_rgb), static_cast<GLenum>(blend_eq_alpha));
    glBlendFuncSeparate(static_cast<GLenum>(blend_src_rgb), static_cast<GLenum>(blend_dst_rgb),
                        static_cast<GLenum>(blend_src_alpha), static_cast<GLenum>(blend_dst_alpha));
    glPolygonMode(GL_FRONT_AND_BACK, static_cast<GLenum>(polygon_mode[0]));
    set(GL_BLEND, blend);
    set(GL_CULL_FACE, cull);
    set(GL_DEPTH_TEST, depth);
    set(GL_STENCIL_TEST, stencil);
    set(GL_SCISSOR_TEST, scissor);
    set(GL_PRIMITIVE_RESTART, primitive_restart);
  }
};

// Tightly packed pixel rows for glTexImage2D, from client memory; the previous unpack state
// comes back when it goes out of scope.
struct UnpackState {
  GLint alignment = 4, row_length = 0, skip_rows = 0, skip_pixels = 0, buffer = 0, texture = 0;
  UnpackState() {
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row_length);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &skip_rows);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &skip_pixels);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &buffer);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  }
  ~UnpackState() {
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, row_length);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, skip_rows);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, skip_pixels);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(buffer));
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture));
  }
  UnpackState(const UnpackState&) = delete;
  UnpackState& operator=(const UnpackState&) = delete;
};

}  // namespace

Gl3Renderer::~Gl3Renderer() = default;

bool Gl3Renderer::init(std::string* error) {
  if (program_ != 0) return true;
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader, error);
  if (!vs) return false;
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader, error);
  if (!fs) {
    glDeleteShader(vs);
    return false;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDetachShader(program, vs);
  glDetachShader(program, fs);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, &log[0]);
    log.resize(std::char_traits<char>::length(log.c_str()));
    if (error) *error = "ui: the shaders do not link: " + one_line(log);
    glDeleteProgram(program);
    return false;
  }
  program_ = program;
  proj_location_ = glGetUniformLocation(program_, "u_projection");
  texture_location_ = glGetUniformLocation(program_, "u_texture");

  // The VAO records the attribute layout of DrawVertex and the element buffer binding; the
  // buffers' contents are replaced (orphaned) for every list.
  GLint last_vao = 0, last_array_buffer = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &last_vao);
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &last_array_buffer);
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  const GLsizei stride = sizeof(DrawVertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(DrawVertex, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(DrawVertex, u)));
  // Colour bytes are r, g, b, a in memory (types.h), normalised to [0, 1].
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                        reinterpret_cast<const void*>(offsetof(DrawVertex, color)));
  glBindVertexArray(static_cast<GLuint>(last_vao));
  glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(last_array_buffer));

  // The font texture, one opaque texel until update_font uploads the atlas (so shapes drawn
  // before then are still visible).
  {
    UnpackState unpack;
    glGenTextures(1, &font_texture_);
    glBindTexture(GL_TEXTURE_2D, font_texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    const GLint swizzle[4] = {GL_ONE, GL_ONE, GL_ONE, GL_RED};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    const std::uint8_t opaque = 255;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, 1, 1, 0, GL_RED, GL_UNSIGNED_BYTE, &opaque);
  }
  font_version_ = 0;
  return true;
}

void Gl3Renderer::update_font(Context& ctx) {
  if (font_texture_ == 0) return;
  ctx.font_texture = texture_id(font_texture_);
  const Font& font = ctx.font();
  // Version 0 is a font never built (the context builds it in its first begin_frame).
  if (font.version() == font_version_ || font.version() == 0) return;
  const int w = font.atlas_width(), h = font.atlas_height();
  if (w <= 0 || h <= 0 || font.atlas_alpha().size() < static_cast<std::size_t>(w) * static_cast<std::size_t>(h))
    return;
  UnpackState unpack;
  glBindTexture(GL_TEXTURE_2D, font_texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, w, h, 0, GL_RED, GL_UNSIGNED_BYTE, font.atlas_alpha().data());
  font_version_ = font.version();
  ++font_uploads_;
}

void Gl3Renderer::setup_state(const DrawData& data, int fb_width, int fb_height) {
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_PRIMITIVE_RESTART);
  glEnable(GL_SCISSOR_TEST);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glViewport(0, 0, fb_width, fb_height);

  // Orthographic projection of [0, W] × [0, H] (top-left origin, y down) onto clip space.
  const float w = data.display_size.x, h = data.display_size.y;
  const float projection[16] = {
      2.0f / w, 0.0f,      0.0f,  0.0f,  //
      0.0f,     -2.0f / h, 0.0f,  0.0f,  //
      0.0f,     0.0f,      -1.0f, 0.0f,  //
      -1.0f,    1.0f,      0.0f,  1.0f,
  };
  glUseProgram(program_);
  glUniformMatrix4fv(proj_location_, 1, GL_FALSE, projection);
  glUniform1i(texture_location_, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindSampler(0, 0);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
}

void Gl3Renderer::render(const DrawData& data, int fb_width, int fb_height) {
  if (program_ == 0 || fb_width <= 0 || fb_height <= 0) return;
  if (!(data.display_size.x > 0.0f) || !(data.display_size.y > 0.0f)) return;

  GlStateBackup saved;
  saved.save();
  setup_state(data, fb_width, fb_height);
  const float sx = static_cast<float>(fb_width) / data.display_size.x;
  const float sy = static_cast<float>(fb_height) / data.display_size.y;

  for (const DrawList* list : data.lists) {
    if (!list || list->commands.empty()) continue;
    // One upload per list: glBufferData with the data orphans the previous store, so the
    // driver need not wait for draws still reading it.
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(list->vertices.size() * sizeof(DrawVertex)),
                 list->vertices.data(), GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(list->indices.size() * sizeof(std::uint32_t)),
                 list->indices.data(), GL_STREAM_DRAW);
    GLuint bound_texture = 0;
    bool texture_bound = false;
    for (const DrawCommand& cmd : list->commands) {
      const int x0 = pixel_edge(cmd.clip.x0 * sx, fb_width), x1 = pixel_edge(cmd.clip.x1 * sx, fb_width);
      const int y0 = pixel_edge(cmd.clip.y0 * sy, fb_height), y1 = pixel_edge(cmd.clip.y1 * sy, fb_height);
      const bool empty = x1 <= x0 || y1 <= y0;
      // GL's scissor box has its origin at the bottom-left.
      if (empty)
        glScissor(0, 0, 0, 0);
      else
        glScissor(x0, fb_height - y1, x1 - x0, y1 - y0);
      if (cmd.callback) {
        // Called even with an empty clip (it may do more than draw); then our state again,
        // and the texture is rebound by the next draw.
        cmd.callback(*list, cmd);
        setup_state(data, fb_width, fb_height);
        texture_bound = false;
        continue;
      }
      if (empty || cmd.element_count == 0) continue;
      const GLuint texture = cmd.texture != 0 ? gl_texture(cmd.texture) : font_texture_;
      if (!texture_bound || texture != bound_texture) {
        glBindTexture(GL_TEXTURE_2D, texture);
        bound_texture = texture;
        texture_bound = true;
      }
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(cmd.element_count), GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(static_cast<std::uintptr_t>(cmd.element_offset) *
                                                   sizeof(std::uint32_t)));
    }
  }
  saved.restore();
}

void Gl3Renderer::shutdown() {
  if (font_texture_) glDeleteTextures(1, &font_texture_);
  if (ebo_) glDeleteBuffers(1, &ebo_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (program_) glDeleteProgram(program_);
  font_texture_ = ebo_ = vbo_ = vao_ = program_ = 0;
  proj_location_ = texture_location_ = -1;
  font_version_ = 0;
}

GLuint create_texture_rgba8(int width, int height, const std::uint8_t* rgba_top_row_first, bool linear) {
  UnpackState unpack;
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  // Row 0 of the upload is t = 0, which the UI's uv maps to the top: no flip.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba_top_row_first);
  return texture;
}

}  // namespace ui
