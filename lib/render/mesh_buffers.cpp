#include "render/mesh_buffers.h"

#include <cmath>
#include <string>

#include "render/gl_program.h"

namespace silclip {

MeshBuffers upload_mesh(const double* positions, std::size_t vertex_count,
                        const std::uint32_t* triangles, std::size_t face_count,
                        const float* normals, const float* uvs) {
  for (std::size_t i = 0; i < 3 * face_count; ++i)
    if (triangles[i] >= vertex_count)
      throw GlError("cannot upload the mesh: face " + std::to_string(i / 3) + " uses vertex " +
                    std::to_string(triangles[i]) + " of " + std::to_string(vertex_count));

  MeshBuffers b;
  b.vertex_count = vertex_count;
  if (vertex_count > 0) {
    glm::dvec3 lo(positions[0], positions[1], positions[2]), hi = lo;
    for (std::size_t v = 1; v < vertex_count; ++v) {
      const glm::dvec3 p(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    b.bbox_min = lo;
    b.bbox_max = hi;
  } else {
    b.bbox_min = glm::dvec3(-1.0);
    b.bbox_max = glm::dvec3(1.0);
  }
  b.origin = 0.5 * (b.bbox_min + b.bbox_max);

  std::vector<float> rel(3 * vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v)
    for (int i = 0; i < 3; ++i)
      rel[3 * v + i] = static_cast<float>(positions[3 * v + i] - b.origin[i]);
  std::vector<float> computed;
  if (!normals) {
    computed.resize(3 * vertex_count);
    area_weighted_vertex_normals(positions, vertex_count, triangles, face_count, computed.data());
    normals = computed.data();
  }

  glGenVertexArrays(1, &b.vao);
  glBindVertexArray(b.vao);
  const GLsizeiptr vbytes = static_cast<GLsizeiptr>(3 * vertex_count * sizeof(float));
  glGenBuffers(1, &b.position_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, b.position_vbo);
  glBufferData(GL_ARRAY_BUFFER, vbytes, rel.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(kAttribPosition);
  glVertexAttribPointer(kAttribPosition, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glGenBuffers(1, &b.normal_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, b.normal_vbo);
  glBufferData(GL_ARRAY_BUFFER, vbytes, normals, GL_STATIC_DRAW);
  glEnableVertexAttribArray(kAttribNormal);
  glVertexAttribPointer(kAttribNormal, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  if (uvs) {
    glGenBuffers(1, &b.uv_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, b.uv_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(2 * vertex_count * sizeof(float)), uvs, GL_STATIC_DRAW);
    glEnableVertexAttribArray(kAttribUv);
    glVertexAttribPointer(kAttribUv, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  glGenBuffers(1, &b.index_ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.index_ebo);  // recorded in the VAO
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(3 * face_count * sizeof(std::uint32_t)), triangles,
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  b.index_count = static_cast<GLsizei>(3 * face_count);
  return b;
}

void destroy_mesh(MeshBuffers& b) {
  if (b.index_ebo) glDeleteBuffers(1, &b.index_ebo);
  if (b.normal_vbo) glDeleteBuffers(1, &b.normal_vbo);
  if (b.uv_vbo) glDeleteBuffers(1, &b.uv_vbo);
  if (b.position_vbo) glDeleteBuffers(1, &b.position_vbo);
  if (b.vao) glDeleteVertexArrays(1, &b.vao);
  b = MeshBuffers();
}

}  // namespace silclip
