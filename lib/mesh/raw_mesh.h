// silclip — RawMesh: a triangle soup as read from a file, before any validation.
//
// Readers produce it; clean_mesh and mesh_topology check it; only a validated RawMesh is turned
// into an OpenMesh TriMesh (to_trimesh.h), because OpenMesh's own readers silently repair or
// drop what they do not like. Flat arrays: the hot paths (baking, extraction, rendering) read
// these directly.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace silclip {

// A decoded image kept with the mesh (a glTF base-colour texture embedded in the file).
struct TextureImage {
  int width = 0, height = 0, channels = 0;  // 8 bits per channel
  std::vector<std::uint8_t> pixels;          // row-major, top row first
  bool empty() const { return pixels.empty(); }
};

struct RawMesh {
  std::vector<double> positions;          // x y z per vertex
  std::vector<std::uint32_t> triangles;   // 3 vertex indices per face, counter-clockwise from outside
  std::vector<float> colors;              // optional: r g b a per vertex, in [0,1]
  std::vector<float> corner_texcoords;    // optional: u v per corner (6 per face)
  std::vector<float> corner_normals;      // optional: x y z per corner (9 per face), as in the file
  std::string texture_path;               // optional: base-colour image file (absolute or cwd-relative)
  TextureImage texture;                   // optional: base-colour image decoded from the file itself
  std::size_t polygons_triangulated = 0;  // faces of more than 3 corners fanned into triangles

  std::size_t vertex_count() const { return positions.size() / 3; }
  std::size_t face_count() const { return triangles.size() / 3; }
  bool has_colors() const { return !colors.empty(); }
  bool has_texcoords() const { return !corner_texcoords.empty(); }
  bool has_corner_normals() const { return !corner_normals.empty(); }
};

}  // namespace silclip
