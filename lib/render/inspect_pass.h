// silclip — InspectPass: a mesh with a colour per vertex, opaque or translucent, for the
// application's nesting inspector (the X-ray, the gap map, a collapse's constraint planes).
//
// Shaders: assets/shaders/inspect.vert, inspect.frag. A ColouredMesh is a MeshBuffers plus a
// colour buffer at attribute location 3 (RGBA float, linear), re-specified in place by
// set_colours (the gap map's colours change without a new upload of the geometry).
#pragma once
#include <epoxy/gl.h>

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "render/mesh_buffers.h"

namespace silclip {

constexpr GLuint kAttribColor = 3;

struct InspectPass {
  GLuint program = 0;
  GLint u_model_view = -1, u_projection = -1, u_normal_matrix = -1, u_alpha = -1, u_flat = -1;
};
InspectPass create_inspect_pass();  // throws GlError; GL 3.3 core context current
void destroy_inspect_pass(InspectPass& p);

struct ColouredMesh {
  MeshBuffers mesh;
  GLuint color_vbo = 0;
};
// Uploads the mesh with `rgba` (4 floats a vertex; null: opaque grey).
ColouredMesh upload_coloured_mesh(const double* positions, std::size_t vertex_count, const std::uint32_t* triangles,
                                  std::size_t face_count, const float* rgba);
void set_colours(ColouredMesh& m, const float* rgba);
void destroy_coloured_mesh(ColouredMesh& m);

struct InspectStyle {
  float alpha = 1.0f;        // times each vertex's alpha; < 1 blends over the target
  bool depth_test = true;
  bool depth_write = true;   // off for translucent surfaces
  bool flat = false;         // the colour unlit
  bool cull_back = false;
};
// Draws into the bound framebuffer; model_view = camera_model_view(camera, m.mesh.origin).
// Leaves blending off, depth test on, depth writes on and no program bound.
void draw_coloured(const InspectPass& p, const ColouredMesh& m, const glm::mat4& model_view, const glm::mat4& projection,
                   const InspectStyle& style);

}  // namespace silclip
