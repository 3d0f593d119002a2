// silclip — the stencil setting and the antialiasing one step at a time (see stencil_steps.h).
#include "render/stencil_steps.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "geom/gilbert_closest_point.h"
#include "stencil/loop_decomposition.h"

namespace silclip {

namespace {

// render_frame's test: the technique needs the eye outside the original's convex hull.
double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

bool eye_inside_hull(const SilhouetteClippingScene& s, const glm::dvec3& eye) {
  const glm::dvec3 centre(s.silhouette_mesh.centre[0], s.silhouette_mesh.centre[1], s.silhouette_mesh.centre[2]);
  if (glm::length(eye - centre) > s.silhouette_mesh.radius) return false;
  const RawMesh& m = *s.original;
  std::vector<double> rel(m.positions.size());
  for (std::size_t i = 0; i < m.vertex_count(); ++i)
    for (int k = 0; k < 3; ++k) rel[3 * i + k] = m.positions[3 * i + k] - eye[k];
  return gilbert_closest_point(rel.data(), m.vertex_count(), 0, 256, 1e-12).origin_inside;
}

// A point relative to the buffers' origin into window pixels; false behind the eye.
bool to_window(const StencilSteps& st, const float* p, float* x, float* y) {
  const glm::vec4 q = st.mvp * glm::vec4(p[0], p[1], p[2], 1.0f);
  if (!(q.w > 1e-6f * std::max({std::fabs(q.x), std::fabs(q.y), 1e-30f}))) return false;
  *x = (q.x / q.w + 1.0f) * 0.5f * static_cast<float>(st.camera.width);
  *y = (q.y / q.w + 1.0f) * 0.5f * static_cast<float>(st.camera.height);
  return std::isfinite(*x) && std::isfinite(*y);
}

void push_segment(const StencilSteps& st, const float* a, const float* b, std::vector<float>& out) {
  float x0, y0, x1, y1;
  if (to_window(st, a, &x0, &y0) && to_window(st, b, &x1, &y1)) out.insert(out.end(), {x0, y0, x1, y1});
}

}  // namespace

StencilSteps compute_stencil_steps(SilhouetteClippingScene& s, const RenderCamera& cam) {
  StencilSteps st;
  st.camera = cam;
  const glm::dvec3 centre(s.silhouette_mesh.centre[0], s.silhouette_mesh.centre[1], s.silhouette_mesh.centre[2]);
  st.mvp = camera_projection(cam, centre, s.view_radius) * camera_model_view(cam, s.original_buffers.origin);
  for (int d = 0; d < 3; ++d) st.origin[d] = s.original_buffers.origin[d];
  st.fallback = eye_inside_hull(s, cam.eye);
  if (st.fallback) return st;
  auto t = std::chrono::steady_clock::now();
  const double eye_d[3] = {cam.eye.x, cam.eye.y, cam.eye.z};
  float eye[3];
  eye_to_local(s.silhouette_mesh, eye_d, eye);
  if (s.edge_buffer.size() < s.silhouette_mesh.edge_count() + 1) s.edge_buffer.resize(s.silhouette_mesh.edge_count() + 1);
  const std::size_t n = extract_silhouette(s.forest, eye, s.edge_buffer.data());
  st.silhouette_edges = n;
  st.cpu_extract_ms = ms_since(t);
  t = std::chrono::steady_clock::now();
  st.contours = build_contours(s.edge_buffer.data(), n);
  st.loops = s.max_loop_length >= 3 ? decompose_loops(st.contours, s.max_loop_length) : st.contours;
  st.cpu_contours_ms = ms_since(t);
  t = std::chrono::steady_clock::now();
  const double* origin = st.origin;
  const double* P = s.original->positions.data();
  st.positions = P;
  st.fans = build_fans(st.loops, P, origin);
  st.cpu_fans_ms = ms_since(t);
  st.segments.reserve(6 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t v : {directed_source(s.edge_buffer[i]), directed_target(s.edge_buffer[i])})
      for (int k = 0; k < 3; ++k) st.segments.push_back(static_cast<float>(P[3 * v + k] - origin[k]));
  return st;
}

std::vector<std::size_t> stencil_stage_steps(const StencilSteps& st) {
  if (st.fallback) return {0, 0, 0, 0, 1};
  return {st.contours.loops(), st.loops.loops(), st.fan_count(), 1, 1};
}

void draw_first_fans(SilhouetteClippingScene& s, const StencilSteps& st, std::size_t k) {
  glClearColor(0, 0, 0, 0);
  glClearDepth(1.0);
  glClearStencil(0);
  glStencilMask(0xFF);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  k = std::min(k, st.fan_count());
  if (k == 0) return;
  // The fans of loops [0, k) are the first loop_first_triangle[k] triangles.
  upload_fans(s.stencil, st.fans.triangles.data(), st.fans.loop_first_triangle[k]);
  draw_fans(s.stencil, st.mvp);
}

bool draw_antialiasing_alpha(SilhouetteClippingScene& s, const StencilSteps& st) {
  draw_first_fans(s, st, st.fan_count());
  const int w = st.camera.width, h = st.camera.height;
  const std::size_t n = st.segments.size() / 6;
  upload_segments(s.lines, st.segments.data(), n, nullptr);
  if (!make_stencil_mask(s, w, h)) return false;
  // render_frame's clipped-aa alpha, without the coarse hull that blends by it.
  const GLboolean alpha_only[4] = {GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE};
  draw_segments(s.lines, st.mvp, w, h, 0.0f, LineBlend::SilhouetteOutside, s.mask_texture);
  fill_where_stencil(s.stencil, glm::vec4(0, 0, 0, 1), alpha_only);
  draw_segments(s.lines, st.mvp, w, h, 0.0f, LineBlend::SilhouetteInside, s.mask_texture);
  return true;
}

std::vector<std::uint8_t> ramp_alone(const std::vector<std::uint8_t>& rgba) {
  std::vector<std::uint8_t> a(rgba.size() / 4);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::uint8_t v = rgba[4 * i + 3];
    a[i] = v == 255 ? 0 : v;
  }
  return a;
}

std::vector<float> fan_outline(const StencilSteps& st, std::size_t k) {
  std::vector<float> out;
  if (k >= st.fan_count()) return out;
  for (std::uint32_t t = st.fans.loop_first_triangle[k]; t < st.fans.loop_first_triangle[k + 1]; ++t) {
    const float* tri = &st.fans.triangles[9 * static_cast<std::size_t>(t)];
    push_segment(st, tri + 3, tri + 6, out);  // the loop's edge v_i -> v_{i+1}
    push_segment(st, tri, tri + 3, out);      // the spoke from the centre to v_i
  }
  return out;
}

std::vector<float> loop_outline(const StencilSteps& st, const Contours& c, std::size_t k) {
  std::vector<float> out;
  if (k >= c.loops() || !st.positions) return out;
  const std::uint32_t b = c.loop_start[k], e = c.loop_start[k + 1];
  auto relative = [&](std::uint32_t v, float* q) {
    for (int d = 0; d < 3; ++d) q[d] = static_cast<float>(st.positions[3 * static_cast<std::size_t>(v) + d] - st.origin[d]);
  };
  for (std::uint32_t i = b; i < e; ++i) {
    float p0[3], p1[3];
    relative(c.vertices[i], p0);
    relative(c.vertices[i + 1 < e ? i + 1 : b], p1);
    push_segment(st, p0, p1, out);
  }
  return out;
}

void draw_window_segments(std::vector<std::uint8_t>& img, int w, int h, const std::vector<float>& seg,
                          const std::uint8_t colour[4], int radius) {
  radius = std::max(0, std::min(radius, 8));
  for (std::size_t s = 0; s + 3 < seg.size(); s += 4) {
    const double x0 = seg[s], y0 = seg[s + 1], x1 = seg[s + 2], y1 = seg[s + 3];
    const double len = std::max(std::fabs(x1 - x0), std::fabs(y1 - y0));
    // Sampled once a pixel along the longer axis, at most the image's size across (a segment
    // far off-screen costs no more than one that crosses it).
    const int steps = static_cast<int>(std::min(len, 2.0 * (w + h))) + 1;
    for (int i = 0; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      const int xc = static_cast<int>(std::floor(x0 + t * (x1 - x0)));
      const int yc = static_cast<int>(std::floor(y0 + t * (y1 - y0)));
      for (int y = yc - radius; y <= yc + radius; ++y)
        for (int x = xc - radius; x <= xc + radius; ++x)
          if (x >= 0 && y >= 0 && x < w && y < h) std::copy_n(colour, 4, &img[4 * (static_cast<std::size_t>(h - 1 - y) * w + x)]);
    }
  }
}

}  // namespace silclip
