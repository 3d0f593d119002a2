// silclip — the GL side of the application's panels: view textures and render_views().
#include <algorithm>
#include <chrono>
#include <cmath>

#include "stencil/winding_raster.h"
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

void count_forest_records(const FlatForest& f, ViewState& v) {
  if (v.forest_counted == &f && v.forest_nodes_before.size() == f.stream.size() + 1) return;
  v.forest_nodes_before.assign(f.stream.size() + 1, 0);
  v.forest_edges_before.assign(f.stream.size() + 1, 0);
  std::uint32_t nodes = 0, edges = 0;
  for (std::size_t u = 0; u < f.stream.size(); u = f.next_record(u)) {
    v.forest_nodes_before[u] = nodes++;
    v.forest_edges_before[u] = edges;
    edges += f.node_at(u).edge_count;
  }
  v.forest_nodes_before[f.stream.size()] = nodes;
  v.forest_edges_before[f.stream.size()] = edges;
  v.forest_counted = &f;
}

bool is_forest_node(const FlatForest& f, ViewState& v, long long unit) {
  if (unit < 0 || static_cast<std::size_t>(unit) >= f.stream.size()) return false;
  count_forest_records(f, v);
  // Every record but the first has nodes before it; units inside records have no count (0).
  return unit == 0 || v.forest_nodes_before[static_cast<std::size_t>(unit)] != 0;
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

namespace {


// The selected forest node over the viewport (paper 5, for teaching): its own edges yellow, the
// rest of its subtree's orange, and its two anchored cones — apexes af.o and ab.o, axis n and
// -n, half-angle theta — as 16 generators each out to the model's radius, front green, back red.
struct Overlay {
  glm::dvec3 origin;
  std::vector<float> seg, col;  // 6 floats a segment (relative to origin), 4 a colour
  void point(const glm::dvec3& world) {
    for (int k = 0; k < 3; ++k) seg.push_back(static_cast<float>(world[k] - origin[k]));
  }
  void colour(float r, float g, float b) { col.insert(col.end(), {r, g, b, 1.0f}); }
};

// The coarse hull's edges, cyan: where they dip behind the original's surface is where the
// nesting would fail (Hull panel).
void append_hull_edges(Session& s, Overlay& o) {
  const RawMesh& m = s.coarse();
  for (std::size_t f = 0; f < m.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = m.triangles[3 * f + k], b = m.triangles[3 * f + (k + 1) % 3];
      if (a > b) continue;  // each edge once (closed mesh: both half-edges exist)
      o.point({m.positions[3 * a], m.positions[3 * a + 1], m.positions[3 * a + 2]});
      o.point({m.positions[3 * b], m.positions[3 * b + 1], m.positions[3 * b + 2]});
      o.colour(0.3f, 0.85f, 0.95f);
    }
}

// The nesting check's first offender, magenta: a point of the inner surface outside the outer
// one (a cross), or an edge crossing the other surface.
void append_offender(Session& s, Overlay& o) {
  const NestingReport* r = s.nesting();
  if (r == nullptr || r->nested()) return;
  const bool outer_level = s.level() > 0;
  const RawMesh& outer = outer_level ? s.coarse() : s.original();
  const RawMesh& inner = outer_level ? s.original() : s.coarse();
  const double d = 0.03 * s.scene().silhouette_mesh.radius;
  auto magenta = [&] { o.colour(1.0f, 0.25f, 0.9f); };
  if (r->points_outside > 0) {
    const glm::dvec3 p(r->first_outside.position[0], r->first_outside.position[1], r->first_outside.position[2]);
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 e(0.0);
      e[k] = d;
      o.point(p - e), o.point(p + e), magenta();
    }
  }
  auto edge = [&](const RawMesh& m, const NestingReport::Edge& e) {
    if (e.a < 0 || e.b < 0) return;
    const std::size_t a = static_cast<std::size_t>(e.a), b = static_cast<std::size_t>(e.b);
    o.point({m.positions[3 * a], m.positions[3 * a + 1], m.positions[3 * a + 2]});
    o.point({m.positions[3 * b], m.positions[3 * b + 1], m.positions[3 * b + 2]});
    magenta();
  };
  if (r->edges_crossing > 0) edge(inner, r->first_crossing);
  if (r->outer_edges_crossing > 0) edge(outer, r->first_outer_crossing);
}

void append_forest_selection(Session& s, ViewState& v, Overlay& o) {
  SilhouetteClippingScene& sc = s.scene();
  const FlatForest& f = sc.forest;
  if (!is_forest_node(f, v, v.selected_node)) return;
  const std::size_t u = static_cast<std::size_t>(v.selected_node);
  const StreamNode& n = f.node_at(u);
  const glm::dvec3 centre(sc.silhouette_mesh.centre[0], sc.silhouette_mesh.centre[1], sc.silhouette_mesh.centre[2]);
  const std::vector<double>& P = s.original().positions;
  auto point = [&](const glm::dvec3& world) { o.point(world); };
  auto vertex = [&](std::uint32_t i) { point({P[3 * i], P[3 * i + 1], P[3 * i + 2]}); };
  auto colour = [&](float r, float g, float b) { o.colour(r, g, b); };
  // Edges of the subtree: the records in [u, skip).
  for (std::size_t c = u; c < n.skip; c = f.next_record(c)) {
    const StreamNode& m = f.node_at(c);
    for (std::uint32_t e = 0; e < m.edge_count; ++e) {
      vertex(f.edge_vertices[2 * (m.first_edge + e)]);
      vertex(f.edge_vertices[2 * (m.first_edge + e) + 1]);
      if (c == u) colour(1.0f, 0.9f, 0.2f);
      else colour(1.0f, 0.55f, 0.1f);
    }
  }
  const glm::dvec3 sa(n.scaled_axis[0], n.scaled_axis[1], n.scaled_axis[2]);
  const double len = glm::length(sa);
  if (len > 0.0) {
    const glm::dvec3 axis = sa / len;
    const double cos_t = std::min(1.0, 1.0 / len), sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
    const glm::dvec3 t1 = glm::normalize(std::abs(axis.x) < 0.9 ? glm::cross(axis, glm::dvec3(1, 0, 0))
                                                                 : glm::cross(axis, glm::dvec3(0, 1, 0)));
    const glm::dvec3 t2 = glm::cross(axis, t1);
    const double reach = sc.silhouette_mesh.radius;
    for (int side = 0; side < 2; ++side) {
      const float* a = side == 0 ? n.front_apex : n.back_apex;
      const glm::dvec3 apex = centre + glm::dvec3(a[0], a[1], a[2]);
      const glm::dvec3 dir = side == 0 ? axis : -axis;
      glm::dvec3 prev{};
      for (int k = 0; k <= 16; ++k) {
        const double phi = 2.0 * 3.14159265358979323846 * k / 16.0;
        const glm::dvec3 g = cos_t * dir + sin_t * (std::cos(phi) * t1 + std::sin(phi) * t2);
        const glm::dvec3 tip = apex + reach * g;
        if (k < 16) {
          point(apex), point(tip);
          side == 0 ? colour(0.3f, 0.9f, 0.4f) : colour(0.95f, 0.35f, 0.3f);
        }
        if (k > 0) {
          point(prev), point(tip);
          side == 0 ? colour(0.3f, 0.9f, 0.4f) : colour(0.95f, 0.35f, 0.3f);
        }
        prev = tip;
      }
    }
  }
}

// Everything the panels asked to see over the viewport, in one draw (depth test off: drawn on
// top, for teaching).
void draw_overlays(Session& s, ViewState& v, const RenderCamera& cam) {
  SilhouetteClippingScene& sc = s.scene();
  Overlay o;
  o.origin = sc.original_buffers.origin;
  if (v.show_hull_edges && s.level() != 0) append_hull_edges(s, o);
  if (v.show_offender) append_offender(s, o);
  if (v.show_selected_node) append_forest_selection(s, v, o);
  if (o.seg.empty()) return;
  upload_segments(sc.lines, o.seg.data(), o.seg.size() / 6, o.col.data());
  const glm::dvec3 centre(sc.silhouette_mesh.centre[0], sc.silhouette_mesh.centre[1], sc.silhouette_mesh.centre[2]);
  const glm::mat4 mvp = camera_projection(cam, centre, sc.view_radius) * camera_model_view(cam, o.origin);
  draw_segments(sc.lines, mvp, cam.width, cam.height, 1.0f, LineBlend::Over);
}

// The shared palette (stencil/winding_raster.h), 0 on the panels' dark grey.
void winding_colour(int n, std::uint8_t* p) {
  winding_number_colour(n, p);
  if (n == 0) p[0] = 28, p[1] = 30, p[2] = 34, p[3] = 255;
}

}  // namespace

void render_views(Session& s, ViewState& v) {
  if (!s.ready()) return;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::uint8_t> viewport_stencil;  // the viewport's winding numbers, in stencil mode
  if (v.viewport_visible && v.viewport_w > 0 && v.viewport_h > 0) {
    resize_view_texture(v.viewport, v.viewport_w, v.viewport_h);
    bind_offscreen_target(v.viewport.target);
    const RenderCamera cam = view_camera(v, v.viewport_w, v.viewport_h);
    v.stats = render_frame(s.scene(), v.mode, cam);
    if (v.mode == RenderMode::Stencil && !v.stats.fallback) {
      // Stencil mode colours nothing (render_frame leaves the winding numbers in the stencil):
      // the viewport shows them in the Stencil panel's false colour, rows bottom first as a
      // published texture has them. No overlays in this mode.
      viewport_stencil = read_stencil(v.viewport.target);
      std::vector<std::uint8_t> rgba(viewport_stencil.size() * 4);
      for (std::size_t i = 0; i < viewport_stencil.size(); ++i)
        winding_colour(static_cast<std::int8_t>(viewport_stencil[i]), &rgba[4 * i]);
      glBindTexture(GL_TEXTURE_2D, v.viewport.texture);
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, v.viewport.width, v.viewport.height, GL_RGBA, GL_UNSIGNED_BYTE,
                      rgba.data());
      glBindTexture(GL_TEXTURE_2D, 0);
    } else {
      draw_overlays(s, v, cam);
      publish_view_texture(v.viewport);
    }
  }
  if (v.stencil_visible && v.viewport_w > 0 && v.viewport_h > 0) {
    // The viewport's view in Stencil mode: the winding number of every pixel (paper 6).
    // The viewport in stencil mode has just made the same picture (same camera and size).
    resize_view_texture(v.stencil_view, v.viewport_w, v.viewport_h);
    std::vector<std::uint8_t> st = std::move(viewport_stencil);  // rows bottom first
    if (st.empty()) {
      bind_offscreen_target(v.stencil_view.target);
      render_frame(s.scene(), RenderMode::Stencil, view_camera(v, v.viewport_w, v.viewport_h));
      st = read_stencil(v.stencil_view.target);
    }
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
    std::vector<std::uint8_t> rgba(v.winding.size() * 4);
    for (std::size_t i = 0; i < v.winding.size(); ++i) winding_colour(v.winding[i], &rgba[4 * i]);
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
