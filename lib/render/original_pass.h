// silclip — OriginalPass: the dense original mesh, Phong-shaded, with an optional wireframe
// overlay. The reference image every silhouette-clipped rendering is compared against.
//
// Shaders: assets/shaders/original.vert, original.frag. The wireframe is a second draw of the
// same buffers in glPolygonMode(GL_LINE) (core profile: GL_FRONT_AND_BACK only, width 1),
// with the surface pushed back by glPolygonOffset so the lines win the depth test; the lines
// are alpha-blended without touching destination alpha.
#pragma once
#include <epoxy/gl.h>

#include <glm/glm.hpp>

#include "render/mesh_buffers.h"

namespace silclip {

struct OriginalStyle {
  bool wireframe = false;  // overlay the triangle edges
  bool flat = false;       // per-face normals instead of the interpolated vertex normals
  glm::vec3 base_color{0.54f, 0.53f, 0.50f};  // linear; a neutral, slightly warm grey
  glm::vec3 back_color{0.55f, 0.20f, 0.16f};  // linear; back faces seen through holes
  glm::vec4 wire_color{0.06f, 0.07f, 0.09f, 0.55f};  // gamma-encoded, alpha = coverage
  // Blend the surface over the target by its destination alpha (colour = src·dst_a +
  // dst·(1 − dst_a), alpha kept): the silhouette-antialiasing composite (paper §6). Draw a
  // depth-only pass of the same mesh first so only the front-most fragment blends.
  bool blend_by_destination_alpha = false;
  // An object-space normal map (RGBA8 texture, n·0.5 + 0.5) read at the mesh's uv attribute
  // instead of the interpolated vertex normals: the coarse hull with the original's detail.
  GLuint normal_map = 0;
  // A colour map (RGBA8 texture, sRGB-encoded as images are) read at the same uv attribute as
  // the surface's albedo instead of base_color: the original's own texture, or the colour map
  // baked onto the coarse hull (paper §4). Lighting multiplies it as it does base_color.
  GLuint color_map = 0;
};

struct OriginalPass {
  GLuint program = 0;
  GLint u_model_view = -1, u_projection = -1, u_normal_matrix = -1;
  GLint u_mode = -1, u_flat = -1, u_base_color = -1, u_back_color = -1, u_wire_color = -1;
  GLint u_normal_mapped = -1, u_normal_map = -1;
  GLint u_color_mapped = -1, u_color_map = -1;
};

// Loads the shaders; throws GlError. Needs a current GL 3.3 core context.
OriginalPass create_original_pass();

// Draws `mesh` into the bound framebuffer with depth testing (the caller clears and sets the
// viewport). model_view maps the buffers' (origin-relative) positions to eye space:
// view_matrix(camera, mesh.origin). Leaves depth test on, blending and polygon offset off,
// polygon mode GL_FILL and no program bound.
void draw_original(const OriginalPass& pass, const MeshBuffers& mesh, const glm::mat4& model_view,
                   const glm::mat4& projection, const OriginalStyle& style);

void destroy_original_pass(OriginalPass& pass);

}  // namespace silclip
