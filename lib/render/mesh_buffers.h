// silclip — a triangle mesh in GPU buffers (one VAO: float positions, float normals, uint32
// indices); normals default to mesh/vertex_normals.h.
//
// Positions are uploaded relative to the centre of the bounding box (`origin`, kept in double)
// so that a model far from the world origin keeps its float precision; draw it with
// view_matrix(camera, buffers.origin) (render/orbit_camera.h).
//
// Attribute locations, fixed for every pass that draws a MeshBuffers:
//   0  vec3 position (relative to origin)
//   1  vec3 normal
#pragma once
#include <epoxy/gl.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/vertex_normals.h"

namespace silclip {

constexpr GLuint kAttribPosition = 0;
constexpr GLuint kAttribNormal = 1;
constexpr GLuint kAttribUv = 2;  // optional: texture coordinates (the coarse hull's atlas)

struct MeshBuffers {
  GLuint vao = 0, position_vbo = 0, normal_vbo = 0, uv_vbo = 0, index_ebo = 0;
  GLsizei index_count = 0;           // 3 per face
  std::size_t vertex_count = 0;
  glm::dvec3 origin{0.0};            // subtracted from every position before the float cast
  glm::dvec3 bbox_min{0.0}, bbox_max{0.0};  // world coordinates (unit box around 0 if empty)
};

// Uploads the mesh (normals: 3 * vertex_count floats, or null to compute them with
// area_weighted_vertex_normals). Indices must be < vertex_count (throws GlError otherwise).
// Needs a current GL 3.3 context.
MeshBuffers upload_mesh(const double* positions, std::size_t vertex_count,
                        const std::uint32_t* triangles, std::size_t face_count,
                        const float* normals = nullptr, const float* uvs = nullptr);

// Deletes the GL objects and clears b.
void destroy_mesh(MeshBuffers& b);

}  // namespace silclip
