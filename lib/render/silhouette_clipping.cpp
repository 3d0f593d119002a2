// silclip — one frame of silhouette clipping (see silhouette_clipping.h).
#include "render/silhouette_clipping.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "geom/gilbert_closest_point.h"
#include "mesh/mesh_measures.h"
#include "mesh/vertex_normals.h"
#include "silhouette/forest_builder.h"
#include "stencil/contours.h"
#include "stencil/fans.h"
#include "stencil/loop_decomposition.h"

namespace silclip {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// GL_TIME_ELAPSED around one pass; read after the frame.
struct GpuTimer {
  GLuint q = 0;
  void begin() {
    if (!q) glGenQueries(1, &q);
    glBeginQuery(GL_TIME_ELAPSED, q);
  }
  // glFinish inside the query: a pass is timed to completion, not to submission (llvmpipe, like
  // many drivers, runs the work lazily at the next flush).
  void end() {
    glFinish();
    glEndQuery(GL_TIME_ELAPSED);
  }
  double ms() {
    if (!q) return 0;
    GLuint64 ns = 0;
    glGetQueryObjectui64v(q, GL_QUERY_RESULT, &ns);
    glDeleteQueries(1, &q);
    q = 0;
    return static_cast<double>(ns) * 1e-6;
  }
};

bool eye_inside_convex_hull(const RawMesh& m, const glm::dvec3& eye) {
  std::vector<double> rel(m.positions.size());
  for (std::size_t i = 0; i < m.vertex_count(); ++i)
    for (int k = 0; k < 3; ++k) rel[3 * i + k] = m.positions[3 * i + k] - eye[k];
  return gilbert_closest_point(rel.data(), m.vertex_count(), 0, 256, 1e-12).origin_inside;
}

// A distinct, readable colour per loop (golden-ratio hues).
void loop_colour(std::size_t k, float rgba[4]) {
  const double h = std::fmod(0.61803398875 * static_cast<double>(k) + 0.1, 1.0) * 6.0;
  const double x = 1.0 - std::fabs(std::fmod(h, 2.0) - 1.0);
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0: r = 1, g = x; break;
    case 1: r = x, g = 1; break;
    case 2: g = 1, b = x; break;
    case 3: g = x, b = 1; break;
    case 4: r = x, b = 1; break;
    default: r = 1, b = x; break;
  }
  rgba[0] = static_cast<float>(0.15 + 0.85 * r);
  rgba[1] = static_cast<float>(0.15 + 0.85 * g);
  rgba[2] = static_cast<float>(0.15 + 0.85 * b);
  rgba[3] = 1.0f;
}

}  // namespace

const char* render_mode_name(RenderMode m) {
  switch (m) {
    case RenderMode::Original: return "original";
    case RenderMode::Coarse: return "coarse";
    case RenderMode::Clipped: return "clipped";
    case RenderMode::ClippedAA: return "clipped-aa";
    case RenderMode::Stencil: return "stencil";
    case RenderMode::Contours: return "contours";
  }
  return "?";
}

bool parse_render_mode(const std::string& name, RenderMode* m) {
  for (RenderMode r : {RenderMode::Original, RenderMode::Coarse, RenderMode::Clipped, RenderMode::ClippedAA,
                       RenderMode::Stencil, RenderMode::Contours})
    if (name == render_mode_name(r)) {
      *m = r;
      return true;
    }
  return false;
}

glm::mat4 camera_model_view(const RenderCamera& c, const glm::dvec3& origin) {
  const glm::dvec3 dir = c.target - c.eye;
  glm::dvec3 up = c.up;
  if (!(glm::length(glm::cross(dir, up)) >= 1e-6 * glm::length(dir) * glm::length(up))) up = glm::dvec3(0, 1, 0);
  if (glm::length(glm::cross(dir, up)) < 1e-6 * glm::length(dir)) up = glm::dvec3(0, 0, 1);
  return glm::mat4(glm::lookAt(c.eye - origin, c.target - origin, up));
}

glm::mat4 camera_projection(const RenderCamera& c, const glm::dvec3& centre, double radius) {
  // Depth along the view direction, not the distance to the centre: with the target off the
  // centre the sphere's nearest depth is smaller, and the distance would clip its near cap.
  const glm::dvec3 view = c.target - c.eye;
  const double len = glm::length(view);
  const double depth = len > 0.0 ? glm::dot(centre - c.eye, view / len) : glm::length(centre - c.eye);
  const double far_plane = std::max(depth + 1.02 * radius, 1e-6);
  const double near_plane = std::max(depth - 1.02 * radius, far_plane * 1e-4);
  return glm::mat4(glm::perspective(glm::radians(c.fov_y_deg),
                                    static_cast<double>(c.width) / static_cast<double>(std::max(c.height, 1)),
                                    near_plane, far_plane));
}

SceneForest build_scene_forest(const RawMesh& original, const ForestBuildOptions& options) {
  SceneForest f;
  f.silhouette_mesh = make_silhouette_mesh(original);
  f.forest = flatten_forest(f.silhouette_mesh, build_silhouette_forest(f.silhouette_mesh, options), 0, options.cancel);
  return f;
}

void create_scene(SilhouetteClippingScene& s, const RawMesh& original, const RawMesh& coarse, const BakeResult* bake) {
  create_scene(s, original, build_scene_forest(original), coarse, bake);
}

namespace {

// An RGBA8 texture of rows top first, so that t = 0 is the first row given; bilinear, no
// mipmaps. `wrap`: GL_REPEAT for a model's texture, GL_CLAMP_TO_EDGE for an atlas.
GLuint upload_map(const std::uint8_t* rgba, int width, int height, GLint wrap) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  // Bilinear, no mipmaps: the viewer draws the atlas's full-size level, which the gutters keep exact
  // (atlas_layout.h); the dilated texels between tiles (atlas_dilation.h) cover the rest.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
  glBindTexture(GL_TEXTURE_2D, 0);
  return t;
}

void delete_texture(GLuint* t) {
  if (*t) glDeleteTextures(1, t);
  *t = 0;
}

// The bounding sphere make_silhouette_mesh computes (box centre, largest distance to a vertex),
// for a scene whose silhouette mesh is not built yet.
void set_bounding_sphere(SilhouetteClippingScene& s, const RawMesh& m) {
  const BoundingBox b = bounding_box(m);
  double r2 = 0;
  for (int k = 0; k < 3; ++k) s.silhouette_mesh.centre[k] = b.centre()[k];
  const double* c = s.silhouette_mesh.centre;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const double dx = m.positions[3 * v] - c[0], dy = m.positions[3 * v + 1] - c[1], dz = m.positions[3 * v + 2] - c[2];
    r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
  }
  s.silhouette_mesh.radius = std::sqrt(r2);
  s.view_radius = s.silhouette_mesh.radius;
}

}  // namespace

void create_original_scene(SilhouetteClippingScene& s, const RawMesh& original, SceneTexture texture) {
  if (!scene_has_original(s)) {
    if (!texture.empty() && original.has_texcoords()) {
      // One vertex per corner (texture coordinates are per corner), smooth vertex normals kept;
      // t flipped, since the texture's first row (t = 0 in GL) is the image's top.
      const std::size_t nf = original.face_count();
      std::vector<float> vn(3 * original.vertex_count());
      area_weighted_vertex_normals(original.positions.data(), original.vertex_count(), original.triangles.data(), nf,
                                   vn.data());
      std::vector<double> pos(9 * nf);
      std::vector<float> nrm(9 * nf), uv(6 * nf);
      std::vector<std::uint32_t> tri(3 * nf);
      for (std::size_t c = 0; c < 3 * nf; ++c) {
        const std::uint32_t v = original.triangles[c];
        for (int k = 0; k < 3; ++k) pos[3 * c + k] = original.positions[3 * v + k], nrm[3 * c + k] = vn[3 * v + k];
        uv[2 * c] = original.corner_texcoords[2 * c];
        uv[2 * c + 1] = 1.0f - original.corner_texcoords[2 * c + 1];
        tri[c] = static_cast<std::uint32_t>(c);
      }
      s.original_buffers = upload_mesh(pos.data(), 3 * nf, tri.data(), nf, nrm.data(), uv.data());
      s.original_color_map = upload_map(texture.rgba, texture.width, texture.height, GL_REPEAT);
    } else {
      s.original_buffers = upload_mesh(original.positions.data(), original.vertex_count(), original.triangles.data(),
                                       original.face_count());
    }
  }
  if (!s.shading.program) s.shading = create_original_pass();
  if (s.silhouette_mesh.radius <= 0) set_bounding_sphere(s, original);
}

void set_scene_coarse(SilhouetteClippingScene& s, const RawMesh& coarse, const BakeResult* bake) {
  destroy_mesh(s.coarse_buffers);
  s.coarse_buffers = MeshBuffers{};
  delete_texture(&s.coarse_normal_map);
  delete_texture(&s.coarse_color_map);
  s.coarse = &coarse;
  // The depth range must hold the outer hull too, which reaches beyond the original's bounding
  // sphere: a near plane at the original's sphere cut the hull's nearest faces open.
  const double* c = s.silhouette_mesh.centre;
  double r2 = s.silhouette_mesh.radius * s.silhouette_mesh.radius;
  for (std::size_t v = 0; v < coarse.vertex_count(); ++v) {
    const double dx = coarse.positions[3 * v] - c[0], dy = coarse.positions[3 * v + 1] - c[1],
                 dz = coarse.positions[3 * v + 2] - c[2];
    r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
  }
  s.view_radius = std::sqrt(r2);
  if (bake && bake->layout.face_count() == coarse.face_count()) {
    // One vertex per corner (the atlas's uvs are per corner), smooth vertex normals kept.
    const std::size_t nf = coarse.face_count();
    std::vector<float> vn(3 * coarse.vertex_count());
    area_weighted_vertex_normals(coarse.positions.data(), coarse.vertex_count(), coarse.triangles.data(), nf, vn.data());
    std::vector<double> pos(9 * nf);
    std::vector<float> nrm(9 * nf), uv(6 * nf);
    std::vector<std::uint32_t> tri(3 * nf);
    for (std::size_t c = 0; c < 3 * nf; ++c) {
      const std::uint32_t v = coarse.triangles[c];
      for (int k = 0; k < 3; ++k) pos[3 * c + k] = coarse.positions[3 * v + k], nrm[3 * c + k] = vn[3 * v + k];
      uv[2 * c] = bake->layout.corners_uv[2 * c];
      uv[2 * c + 1] = bake->layout.corners_uv[2 * c + 1];  // rows top first, uploaded as t = 0 first
      tri[c] = static_cast<std::uint32_t>(c);
    }
    s.coarse_buffers = upload_mesh(pos.data(), 3 * nf, tri.data(), nf, nrm.data(), uv.data());
    s.coarse_normal_map = upload_map(bake->normal_map.data(), bake->layout.width, bake->layout.height, GL_CLAMP_TO_EDGE);
    if (!bake->color_map.empty())
      s.coarse_color_map = upload_map(bake->color_map.data(), bake->layout.width, bake->layout.height, GL_CLAMP_TO_EDGE);
  } else {
    s.coarse_buffers =
        upload_mesh(coarse.positions.data(), coarse.vertex_count(), coarse.triangles.data(), coarse.face_count());
  }
}

void create_scene(SilhouetteClippingScene& s, const RawMesh& original, SceneForest forest, const RawMesh& coarse,
                  const BakeResult* bake) {
  s.silhouette_mesh = std::move(forest.silhouette_mesh);
  s.forest = std::move(forest.forest);
  s.edge_buffer.assign(s.silhouette_mesh.edge_count() + 1, 0);
  create_original_scene(s, original);  // uploads only what create_original_scene did not
  set_scene_coarse(s, coarse, bake);
  s.original = &original;
  s.stencil = create_stencil_pass();
  s.lines = create_silhouette_lines_pass();
}

// Copies "stencil non-zero" of the bound framebuffer into scene.mask_texture; false when the
// bound framebuffer's stencil is not a renderbuffer that can be shared (the default one).
bool make_stencil_mask(SilhouetteClippingScene& s, int width, int height) {
  GLint target_fbo = 0, type = 0, rb = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_fbo);
  if (target_fbo == 0) return false;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
  if (type != GL_RENDERBUFFER) return false;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &rb);
  if (s.mask_width != width || s.mask_height != height || s.mask_depth_stencil != rb) {
    if (!s.mask_texture) glGenTextures(1, &s.mask_texture);
    glBindTexture(GL_TEXTURE_2D, s.mask_texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    if (!s.mask_fbo) glGenFramebuffers(1, &s.mask_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, s.mask_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, s.mask_texture, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, static_cast<GLuint>(rb));
    const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target_fbo));
    if (!ok) return false;
    s.mask_width = width, s.mask_height = height, s.mask_depth_stencil = rb;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, s.mask_fbo);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  const GLboolean all[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
  fill_where_stencil(s.stencil, glm::vec4(1, 1, 1, 1), all);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target_fbo));
  return true;
}

void destroy_scene(SilhouetteClippingScene& s) {
  if (s.mask_fbo) glDeleteFramebuffers(1, &s.mask_fbo);
  if (s.mask_texture) glDeleteTextures(1, &s.mask_texture);
  destroy_mesh(s.original_buffers);
  destroy_mesh(s.coarse_buffers);
  delete_texture(&s.coarse_normal_map);
  delete_texture(&s.coarse_color_map);
  delete_texture(&s.original_color_map);
  destroy_original_pass(s.shading);
  destroy_stencil_pass(s.stencil);
  destroy_silhouette_lines_pass(s.lines);
  s = SilhouetteClippingScene{};  // ready for create_original_scene of another model
}

namespace {

// The largest distance from `centre` to a corner of the buffers' box: a radius that holds them.
double box_reach(const MeshBuffers& b, const glm::dvec3& centre) {
  double r2 = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p((corner & 1) ? b.bbox_max.x : b.bbox_min.x, (corner & 2) ? b.bbox_max.y : b.bbox_min.y,
                       (corner & 4) ? b.bbox_max.z : b.bbox_min.z);
    r2 = std::max(r2, glm::dot(p - centre, p - centre));
  }
  return std::sqrt(r2);
}

}  // namespace

SilhouetteSource silhouette_source(const SilhouetteLevel& level) {
  if (level.forest.stream.empty() || level.mesh.face_count() == 0) return {};
  return {&level.silhouette_mesh, &level.forest, &level.mesh};
}

RenderCamera instance_camera(const RenderCamera& c, const glm::dvec3& offset) {
  RenderCamera out = c;
  out.eye -= offset;
  out.target -= offset;
  return out;
}

FrameStats render_frame(SilhouetteClippingScene& s, RenderMode mode, const RenderCamera& cam) {
  return render_frame(s, mode, cam, FrameOptions{});
}

FrameStats render_frame(SilhouetteClippingScene& s, RenderMode mode, const RenderCamera& cam, const FrameOptions& opt) {
  FrameStats st;
  const glm::dvec3 centre(s.silhouette_mesh.centre[0], s.silhouette_mesh.centre[1], s.silhouette_mesh.centre[2]);
  const MeshBuffers& coarse_buffers = opt.coarse_override ? *opt.coarse_override : s.coarse_buffers;
  const bool has_source = !opt.source.empty() && scene_is_complete(s);
  // The depth range holds the source and the hull drawn, which may reach beyond the scene's.
  double depth_radius = s.view_radius;
  if (has_source) {
    const SilhouetteMesh& m = *opt.source.mesh;
    depth_radius = std::max(depth_radius, glm::length(glm::dvec3(m.centre[0], m.centre[1], m.centre[2]) - centre) + m.radius);
  }
  if (opt.coarse_override) depth_radius = std::max(depth_radius, box_reach(*opt.coarse_override, centre));
  const glm::mat4 proj = camera_projection(cam, centre, depth_radius);
  const glm::mat4 mv_original = camera_model_view(cam, s.original_buffers.origin);
  const glm::mat4 mv_coarse = camera_model_view(cam, coarse_buffers.origin);
  OriginalStyle style;         // the original: its texture when it has one
  style.color_map = s.original_color_map;
  OriginalStyle coarse_style;  // the coarse hull: its normal and colour maps when it has them
  coarse_style.normal_map = opt.coarse_override ? opt.coarse_override_normal_map : s.coarse_normal_map;
  coarse_style.color_map = opt.coarse_override ? opt.coarse_override_color_map : s.coarse_color_map;

  glClearColor(0, 0, 0, 0);
  glClearDepth(1.0);
  glClearStencil(0);
  glStencilMask(0xFF);
  glClear((opt.clear_colour ? GL_COLOR_BUFFER_BIT : 0) | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  // Only the original so far (create_original_scene): it is the picture, whatever the mode.
  st.original_only = !scene_is_complete(s);
  // The silhouette's mesh for this frame: the source's, unless the eye is inside its convex hull.
  const SilhouetteMesh* sil_mesh = &s.silhouette_mesh;
  const FlatForest* forest = &s.forest;
  const RawMesh* sil_positions = s.original;
  if (mode != RenderMode::Original && mode != RenderMode::Coarse && !st.original_only) {
    const auto t = Clock::now();
    // Outside the bounding sphere (which holds every vertex, so the convex hull) needs no
    // Gilbert iteration: the usual case, and exact.
    auto inside_hull = [&](const SilhouetteMesh& m, const RawMesh& positions) {
      const glm::dvec3 c(m.centre[0], m.centre[1], m.centre[2]);
      return !(glm::length(cam.eye - c) > m.radius) && eye_inside_convex_hull(positions, cam.eye);
    };
    if (has_source) {
      // The source encloses the original, and so does its convex hull: outside it is outside both.
      st.adaptive_fallback = inside_hull(*opt.source.mesh, *opt.source.positions);
      if (!st.adaptive_fallback) {
        sil_mesh = opt.source.mesh;
        forest = opt.source.forest;
        sil_positions = opt.source.positions;
      }
    }
    if (!has_source || st.adaptive_fallback) st.fallback = inside_hull(s.silhouette_mesh, *s.original);
    st.cpu_hull_test_ms = ms_since(t);
  }
  // One mesh drawn whole and shaded, its GPU time into *gpu_ms: the original, or the coarse hull.
  auto draw_whole = [&](const MeshBuffers& buffers, const glm::mat4& mv, const OriginalStyle& with, double* gpu_ms) {
    GpuTimer g;
    g.begin();
    draw_original(s.shading, buffers, mv, proj, with);
    g.end();
    *gpu_ms = g.ms();
    return st;
  };
  if (mode == RenderMode::Original || st.fallback || st.original_only)
    return draw_whole(s.original_buffers, mv_original, style, &st.gpu_original_ms);
  st.hull_faces = static_cast<std::size_t>(coarse_buffers.index_count) / 3;
  if (mode == RenderMode::Coarse) return draw_whole(coarse_buffers, mv_coarse, coarse_style, &st.gpu_coarse_ms);

  // Per view on the CPU (paper §5, §6): silhouette, contours, loops, fans.
  if (s.edge_buffer.size() < sil_mesh->edge_count() + 1) s.edge_buffer.resize(sil_mesh->edge_count() + 1);
  auto t = Clock::now();
  const double eye_d[3] = {cam.eye.x, cam.eye.y, cam.eye.z};
  float eye[3];
  eye_to_local(*sil_mesh, eye_d, eye);
  ExtractionStats es;
  const std::size_t n = extract_silhouette(*forest, eye, s.edge_buffer.data(), &es);
  st.silhouette_edges = n;
  st.cpu_extract_ms = ms_since(t);
  st.tested_edges = es.tested_edges;
  st.tested_nodes = es.tested_nodes;
  st.silhouette_faces = sil_mesh->face_count();
  t = Clock::now();
  const Contours contours = build_contours(s.edge_buffer.data(), n);
  const Contours loops = s.max_loop_length >= 3 ? decompose_loops(contours, s.max_loop_length) : contours;
  st.contours = contours.loops();
  st.loops = loops.loops();
  st.cpu_contours_ms = ms_since(t);
  t = Clock::now();
  // The fans and lines are drawn with the original's buffers' origin and model-view, whatever
  // mesh their vertices come from.
  const double origin[3] = {s.original_buffers.origin.x, s.original_buffers.origin.y, s.original_buffers.origin.z};
  const Fans fans = build_fans(loops, sil_positions->positions.data(), origin);
  st.fan_triangles = fans.triangle_count();
  st.cpu_fans_ms = ms_since(t);

  const double* P = sil_positions->positions.data();
  auto segment = [&](std::uint32_t a, std::uint32_t b, std::vector<float>& out) {
    for (std::uint32_t v : {a, b})
      for (int k = 0; k < 3; ++k) out.push_back(static_cast<float>(P[3 * v + k] - origin[k]));
  };

  if (mode == RenderMode::Contours) {
    st.hull_faces = 0;
    std::vector<float> seg, col;
    for (std::size_t k = 0; k < contours.loops(); ++k) {
      float c[4];
      loop_colour(k, c);
      const std::uint32_t b = contours.loop_start[k], e = contours.loop_start[k + 1];
      for (std::uint32_t i = b; i < e; ++i) {
        segment(contours.vertices[i], contours.vertices[i + 1 < e ? i + 1 : b], seg);
        col.insert(col.end(), c, c + 4);
      }
    }
    upload_segments(s.lines, seg.data(), seg.size() / 6, col.data());
    GpuTimer g;
    g.begin();
    draw_segments(s.lines, proj * mv_original, cam.width, cam.height, 1.0f, LineBlend::Over);
    g.end();
    st.gpu_antialias_ms = g.ms();
    return st;
  }

  upload_fans(s.stencil, fans.triangles.data(), fans.triangle_count());
  GpuTimer g_stencil;
  g_stencil.begin();
  draw_fans(s.stencil, proj * mv_original);
  g_stencil.end();
  st.gpu_stencil_ms = g_stencil.ms();
  if (mode == RenderMode::Stencil) {
    st.hull_faces = 0;
    return st;
  }

  GpuTimer g_aa, g_coarse;
  if (mode == RenderMode::ClippedAA) {
    // Alpha: the antialiased silhouette lines (max), then 1 wherever the stencil is non-zero.
    std::vector<float> seg;
    seg.reserve(6 * n);
    for (std::size_t i = 0; i < n; ++i) segment(directed_source(s.edge_buffer[i]), directed_target(s.edge_buffer[i]), seg);
    upload_segments(s.lines, seg.data(), n, nullptr);
    g_aa.begin();
    // Alpha = the coverage of each pixel by the silhouette's interior (box filter): the ramp
    // outside the outline by MAX over alpha 0, then 1 wherever the stencil is non-zero, then
    // the ramp inside the outline by MIN (silhouette_lines_pass.h, aa_line.frag).
    const GLboolean alpha_only[4] = {GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE};
    if (!opt.clear_colour) {
      // The colour of what was drawn before stays; the alpha restarts at 0 for this instance.
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
      glClear(GL_COLOR_BUFFER_BIT);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    if (make_stencil_mask(s, cam.width, cam.height)) {
      draw_segments(s.lines, proj * mv_original, cam.width, cam.height, 0.0f, LineBlend::SilhouetteOutside,
                    s.mask_texture);
      fill_where_stencil(s.stencil, glm::vec4(0, 0, 0, 1), alpha_only);
      draw_segments(s.lines, proj * mv_original, cam.width, cam.height, 0.0f, LineBlend::SilhouetteInside,
                    s.mask_texture);
    } else {
      // The default framebuffer: no mask to read, so the paper's one-sided version (lines of
      // half-width 0 by MAX, then the interior at 1).
      draw_segments(s.lines, proj * mv_original, cam.width, cam.height, 0.0f, LineBlend::AlphaMax);
      fill_where_stencil(s.stencil, glm::vec4(0, 0, 0, 1), alpha_only);
    }
    g_aa.end();
    st.gpu_antialias_ms = g_aa.ms();
    // The coarse hull blended by destination alpha; a depth-only pass first so that only the
    // front-most fragment of each pixel blends.
    g_coarse.begin();
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    draw_original(s.shading, coarse_buffers, mv_coarse, proj, coarse_style);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    coarse_style.blend_by_destination_alpha = true;
    draw_original(s.shading, coarse_buffers, mv_coarse, proj, coarse_style);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    g_coarse.end();
    st.gpu_coarse_ms = g_coarse.ms();
    return st;
  }
  // Clipped: the coarse hull where the stencil is non-zero.
  g_coarse.begin();
  clip_to_stencil();
  draw_original(s.shading, coarse_buffers, mv_coarse, proj, coarse_style);
  stop_clipping();
  g_coarse.end();
  st.gpu_coarse_ms = g_coarse.ms();
  return st;
}

std::vector<RenderCamera> three_fixed_eyes(const RawMesh& mesh, int width, int height) {
  const BoundingBox b = bounding_box(mesh);
  const glm::dvec3 c(b.centre()[0], b.centre()[1], b.centre()[2]);
  const double r = 0.5 * b.diagonal();
  std::vector<RenderCamera> out;
  for (const glm::dvec3 d : {glm::dvec3(0.3, 0.5, 1.0), glm::dvec3(-1.0, 0.2, -0.4), glm::dvec3(0.1, -1.0, 0.3)}) {
    RenderCamera cam;
    cam.eye = c + 3.0 * r * glm::normalize(d);
    cam.target = c;
    cam.width = width, cam.height = height;
    out.push_back(cam);
  }
  return out;
}

FrameStats median_frame_stats(const std::vector<FrameStats>& runs) {
  if (runs.empty()) return {};
  FrameStats m = runs.back();
  std::vector<double> v(runs.size());
  for (double FrameStats::*field : {&FrameStats::cpu_extract_ms, &FrameStats::cpu_contours_ms, &FrameStats::cpu_fans_ms,
                                    &FrameStats::cpu_hull_test_ms, &FrameStats::gpu_original_ms, &FrameStats::gpu_stencil_ms,
                                    &FrameStats::gpu_coarse_ms, &FrameStats::gpu_antialias_ms}) {
    for (std::size_t i = 0; i < runs.size(); ++i) v[i] = runs[i].*field;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    m.*field = v[v.size() / 2];
  }
  return m;
}

}  // namespace silclip
