// silclip — offscreen target and read-back (see offscreen_target.h).
#include "render/offscreen_target.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "render/gl_program.h"

namespace silclip {

OffscreenTarget create_offscreen_target(int width, int height) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width < 1 || height < 1 || width > max_size || height > max_size)
    throw GlError("cannot render " + std::to_string(width) + "x" + std::to_string(height) +
                  ": this GL allows 1 to " + std::to_string(max_size) + " pixels a side");
  OffscreenTarget t;
  t.width = width;
  t.height = height;
  glGenRenderbuffers(1, &t.color);
  glBindRenderbuffer(GL_RENDERBUFFER, t.color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &t.depth_stencil);
  glBindRenderbuffer(GL_RENDERBUFFER, t.depth_stencil);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glGenFramebuffers(1, &t.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, t.depth_stencil);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04X", status);
    destroy_offscreen_target(t);
    throw GlError(std::string("cannot make the offscreen framebuffer (status ") + buf + ")");
  }
  glViewport(0, 0, width, height);
  return t;
}

void destroy_offscreen_target(OffscreenTarget& t) {
  if (t.fbo) glDeleteFramebuffers(1, &t.fbo);
  GLuint rb[2] = {t.color, t.depth_stencil};
  glDeleteRenderbuffers(2, rb);
  t = OffscreenTarget();
}

void bind_offscreen_target(const OffscreenTarget& t) {
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  glViewport(0, 0, t.width, t.height);
}

std::vector<std::uint8_t> read_rgba(const OffscreenTarget& t) {
  std::vector<std::uint8_t> p(static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
  return p;
}

std::vector<float> read_depth(const OffscreenTarget& t) {
  std::vector<float> p(static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, t.width, t.height, GL_DEPTH_COMPONENT, GL_FLOAT, p.data());
  return p;
}

std::vector<std::uint8_t> read_stencil(const OffscreenTarget& t) {
  std::vector<std::uint8_t> p(static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, t.width, t.height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, p.data());
  return p;
}

std::vector<std::uint8_t> flip_rows(const std::vector<std::uint8_t>& pixels, int width, int height, int channels) {
  const std::size_t row = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  std::vector<std::uint8_t> out(pixels.size());
  for (int y = 0; y < height; ++y)
    std::copy_n(&pixels[row * static_cast<std::size_t>(height - 1 - y)], row, &out[row * static_cast<std::size_t>(y)]);
  return out;
}

}  // namespace silclip
