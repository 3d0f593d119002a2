#include "ui_frame.h"

#include <cstdio>
#include <string>

#include "render/gl_program.h"

namespace silclip {

void draw_ui_frame(ui::Gl3Renderer& renderer, const ui::DrawData& data, GLuint fbo, int width, int height,
                   const float clear[4]) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, width, height);
  glClearColor(clear[0], clear[1], clear[2], clear[3]);
  glClear(GL_COLOR_BUFFER_BIT);
  renderer.render(data, width, height);
}

std::vector<std::uint8_t> read_ui_frame(const OffscreenTarget& target) {
  glFinish();
  std::vector<std::uint8_t> image = flip_rows(read_rgba(target), target.width, target.height, 4);
  const GLenum err = glGetError();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (err != GL_NO_ERROR) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04X", err);
    throw GlError(std::string("drawing the UI failed with GL error ") + buf);
  }
  return image;
}

}  // namespace silclip
