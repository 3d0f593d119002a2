// silclip — what the application's panels share (panel.h): view textures, the winding palette,
// the forest's record tables, the viewport's camera and the options' readers.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cerrno>

#include "stencil/winding_raster.h"
#include "panel.h"
#include "ui/widgets.h"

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

void winding_colour(int n, std::uint8_t* p) {
  winding_number_colour(n, p);
  if (n == 0) p[0] = 28, p[1] = 30, p[2] = 34, p[3] = 255;
}

void ForestRecords::count(const FlatForest& f) {
  if (counted == &f && nodes_before.size() == f.stream.size() + 1) return;
  nodes_before.assign(f.stream.size() + 1, 0);
  edges_before.assign(f.stream.size() + 1, 0);
  std::uint32_t nodes = 0, edges = 0;
  for (std::size_t u = 0; u < f.stream.size(); u = f.next_record(u)) {
    nodes_before[u] = nodes++;
    edges_before[u] = edges;
    edges += f.node_at(u).edge_count;
  }
  nodes_before[f.stream.size()] = nodes;
  edges_before[f.stream.size()] = edges;
  counted = &f;
}

bool ForestRecords::is_node(const FlatForest& f, long long unit) {
  if (unit < 0 || static_cast<std::size_t>(unit) >= f.stream.size()) return false;
  count(f);
  // Every record but the first has nodes before it; units inside records have no count (0).
  return unit == 0 || nodes_before[static_cast<std::size_t>(unit)] != 0;
}

RenderCamera view_camera(const SharedView& v, int width, int height) {
  RenderCamera c;
  c.eye = camera_eye(v.orbit);
  c.target = v.orbit.target;
  c.up = camera_up(v.orbit);
  c.fov_y_deg = v.orbit.fov_y * 180.0 / 3.14159265358979323846;
  c.width = std::max(width, 1);
  c.height = std::max(height, 1);
  return c;
}

const std::string* find_option(const PanelOptions& options, const std::string& key) {
  for (const auto& kv : options)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

void read_bool_option(const PanelOptions& options, const std::string& key, bool* value) {
  const std::string* v = find_option(options, key);
  if (v && (*v == "0" || *v == "1")) *value = *v == "1";
}

void read_int_option(const PanelOptions& options, const std::string& key, int lo, int hi, int* value) {
  const std::string* v = find_option(options, key);
  if (!v || v->empty()) return;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(v->c_str(), &end, 10);
  if (errno == 0 && *end == '\0' && n >= lo && n <= hi) *value = static_cast<int>(n);
}

void what_is_this(ui::Context& ctx, const char* section, std::string_view text, std::string_view more,
                  const char* log) {
  ui::text_wrapped_disabled(ctx, "§" + std::string(section) + ": " + std::string(text));
  std::string tip = "§" + std::string(section) + ": section " + section +
                    " of Sander, Gu, Gortler, Hoppe and Snyder, Silhouette Clipping (SIGGRAPH 2000); "
                    "docs/technique.md teaches it step by step, with figures.";
  if (!more.empty()) tip += "\n\n" + std::string(more);
  ui::item_tooltip(ctx, tip);
  if (log && ctx.current_window()) ctx.log_item(log, ctx.current_window()->last_item);
}

}  // namespace silclip
