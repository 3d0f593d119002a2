// silclip — the GL side of the application's panels: view textures and render_views().
#include <algorithm>
#include <chrono>

#include "workbench_panels.h"

namespace silclip {

void resize_view_texture(ViewTexture& v, int width, int height) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  if (v.texture != 0 && v.width == width && v.height == height) return;
  if (v.target.fbo != 0) destroy_offscreen_target(v.target);
  v.target = create_offscreen_target(width, height);
  if (v.texture == 0) glGenTextures(1, &v.texture);
  glBindTexture(GL_TEXTURE_2D, v.texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // Shown 1:1 in its panel: nearest keeps the silhouette's antialiasing as rendered.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  if (v.texture_fbo == 0) glGenFramebuffers(1, &v.texture_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, v.texture_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, v.texture, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  v.width = width;
  v.height = height;
}

void publish_view_texture(ViewTexture& v) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, v.target.fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, v.texture_fbo);
  glBlitFramebuffer(0, 0, v.width, v.height, 0, 0, v.width, v.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void destroy_view_texture(ViewTexture& v) {
  if (v.target.fbo != 0) destroy_offscreen_target(v.target);
  if (v.texture_fbo != 0) glDeleteFramebuffers(1, &v.texture_fbo);
  if (v.texture != 0) glDeleteTextures(1, &v.texture);
  v = ViewTexture{};
}

void upload_rgba_texture(GLuint* texture, int width, int height, const std::uint8_t* rgba_top_first, bool nearest) {
  if (*texture == 0) glGenTextures(1, texture);
  glBindTexture(GL_TEXTURE_2D, *texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Rows top first into a texture whose t = 0 row is the first given: the UI's uv (0, 0) is
  // the image's top-left, as ui::image_view expects.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba_top_first);
  const GLint filter = nearest ? GL_NEAREST : GL_LINEAR;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
}

RenderCamera view_camera(const ViewState& v, int width, int height) {
  RenderCamera c;
  c.eye = camera_eye(v.orbit);
  c.target = v.orbit.target;
  c.fov_y_deg = v.orbit.fov_y * 180.0 / 3.14159265358979323846;
  c.width = std::max(width, 1);
  c.height = std::max(height, 1);
  return c;
}

void render_views(Session& s, ViewState& v) {
  if (!s.ready()) return;
  const auto t0 = std::chrono::steady_clock::now();
  if (v.viewport_visible && v.viewport_w > 0 && v.viewport_h > 0) {
    resize_view_texture(v.viewport, v.viewport_w, v.viewport_h);
    bind_offscreen_target(v.viewport.target);
    v.stats = render_frame(s.scene(), v.mode, view_camera(v, v.viewport_w, v.viewport_h));
    publish_view_texture(v.viewport);
  }
  if (v.stencil_visible && v.viewport_w > 0 && v.viewport_h > 0) {
    // The viewport's view in Stencil mode: the winding number of every pixel (paper 6).
    resize_view_texture(v.stencil_view, v.viewport_w, v.viewport_h);
    bind_offscreen_target(v.stencil_view.target);
    render_frame(s.scene(), RenderMode::Stencil, view_camera(v, v.viewport_w, v.viewport_h));
    const std::vector<std::uint8_t> st = read_stencil(v.stencil_view.target);  // rows bottom first
    const int w = v.stencil_view.width, h = v.stencil_view.height;
    v.winding.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    int lo = 0, hi = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::int8_t n = static_cast<std::int8_t>(st[static_cast<std::size_t>(h - 1 - y) * w + x]);
        v.winding[static_cast<std::size_t>(y) * w + x] = n;
        lo = std::min<int>(lo, n), hi = std::max<int>(hi, n);
      }
    v.stencil_w = w, v.stencil_h = h, v.winding_min = lo, v.winding_max = hi;
    // False colour: 0 dark, positive warm, negative cool, brighter with |n|.
    std::vector<std::uint8_t> rgba(v.winding.size() * 4);
    for (std::size_t i = 0; i < v.winding.size(); ++i) {
      const int n = v.winding[i];
      const int a = std::min(std::abs(n), 4);
      std::uint8_t* p = &rgba[4 * i];
      if (n == 0) {
        p[0] = 28, p[1] = 30, p[2] = 34;
      } else if (n > 0) {
        p[0] = static_cast<std::uint8_t>(150 + 26 * a), p[1] = static_cast<std::uint8_t>(70 + 40 * a), p[2] = 40;
      } else {
        p[0] = 40, p[1] = static_cast<std::uint8_t>(90 + 30 * a), p[2] = static_cast<std::uint8_t>(150 + 26 * a);
      }
      p[3] = 255;
    }
    upload_rgba_texture(&v.stencil_texture, w, h, rgba.data(), true);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  v.render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void destroy_views(ViewState& v) {
  destroy_view_texture(v.viewport);
  destroy_view_texture(v.stencil_view);
  if (v.stencil_texture) glDeleteTextures(1, &v.stencil_texture);
  if (v.atlas_texture) glDeleteTextures(1, &v.atlas_texture);
  v.stencil_texture = v.atlas_texture = 0;
}

}  // namespace silclip
