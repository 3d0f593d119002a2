// OBJ through tinyobjloader (double precision build), behind the checks it does not make:
// tinyobjloader reads "nan" as 0, drops faces with fewer than three corners with a warning
// and accepts indices past the vertex list, so each of those is caught here. The OBJ and its
// material libraries (mtllib) are read through core/bounded_file.h: regular files only,
// size-capped, so an mtllib naming a FIFO, /dev/zero or a folder is refused, not waited on.
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "core/bounded_file.h"
#include "core/input_error.h"
#include "mesh/file_bytes.h"
#include "mesh/read_mesh.h"

namespace silclip {

namespace {

// The positions of the "v" lines, parsed again with strtod: tinyobjloader's own number parser
// is not correctly rounded (a written double does not read back as itself) and reads "nan" as
// 0. A non-finite coordinate is rejected here, by vertex and line number.
std::vector<double> parse_vertex_lines(const std::string& path, const std::string& text) {
  std::vector<double> out;
  std::size_t line = 1, pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const char* s = text.c_str() + pos;
    while (*s == ' ' || *s == '\t') ++s;
    if (s[0] == 'v' && (s[1] == ' ' || s[1] == '\t')) {
      const char* c = s + 2;
      for (int k = 0; k < 3; ++k) {
        char* next = nullptr;
        const double x = std::strtod(c, &next);
        if (next == c || next > text.c_str() + end)
          throw InputError(path + ": vertex " + std::to_string(out.size() / 3 + 1) + " (line " +
                           std::to_string(line) + ") does not have three numeric coordinates");
        if (!std::isfinite(x))
          throw InputError(path + ": vertex " + std::to_string(out.size() / 3 + 1) + " (line " +
                           std::to_string(line) + ") has a non-finite coordinate; fix or remove it");
        out.push_back(x);
        c = next;
      }
    }
    pos = end + 1;
    ++line;
  }
  return out;
}

// Material libraries through the bounded reader. A missing library is a warning, as in
// tinyobjloader; one that is not a regular file, or too large, is a refusal, kept for read_obj
// to throw once tinyobjloader returns.
class BoundedMaterialReader : public tinyobj::MaterialReader {
 public:
  explicit BoundedMaterialReader(std::string base_dir) : base_dir_(std::move(base_dir)) {}
  bool operator()(const std::string& mat_id, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* mat_map, std::string* warn, std::string* err) override {
    const std::string file = base_dir_ + mat_id;
    if (!path_exists(file)) {
      if (warn) *warn += "Material file [ " + mat_id + " ] not found\n";
      return false;
    }
    try {
      std::istringstream in(read_regular_file(file, FileRole{"OBJ material library", kMaxMaterialFileBytes, true}));
      tinyobj::LoadMtl(mat_map, materials, &in, warn, err);
      return true;
    } catch (const std::exception& e) {
      if (refusal.empty()) refusal = e.what();
      if (err) *err += std::string(e.what()) + "\n";
      return false;
    }
  }
  std::string refusal;

 private:
  std::string base_dir_;
};

}  // namespace

RawMesh read_obj(const std::string& path) {
  const std::string text = read_file_bytes(path);
  if (std::memchr(text.data(), '\0', text.size()))
    throw InputError(path + ": not a text OBJ file (contains NUL bytes)");
  std::vector<double> exact_positions = parse_vertex_lines(path, text);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::string base_dir = std::filesystem::path(path).parent_path().string();
  if (!base_dir.empty()) base_dir += "/";
  BoundedMaterialReader material_reader(base_dir);
  std::istringstream stream(text);
  // No triangulation by tinyobjloader: polygons are fanned below so that corner attributes stay
  // in step with the corners and the count is reported.
  bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, &material_reader,
                             /*triangulate=*/false, /*default_vcols_fallback=*/false);
  if (!material_reader.refusal.empty()) throw InputError(material_reader.refusal);
  if (!ok) {
    std::string first = err.substr(0, err.find('\n'));
    throw InputError(path + ": not a readable OBJ file" + (first.empty() ? "" : " (" + first + ")"));
  }
  if (warn.find("Degenerated face") != std::string::npos)
    throw InputError(path + ": a face has fewer than 3 corners; remove it");

  RawMesh mesh;
  const std::size_t nv = attrib.vertices.size() / 3;
  if (nv == 0) throw InputError(path + ": no vertices (not an OBJ mesh, or an empty one)");
  if (exact_positions.size() != attrib.vertices.size())
    throw InputError(path + ": malformed vertex lines (read " + std::to_string(exact_positions.size() / 3) +
                     " of " + std::to_string(nv) + ")");
  mesh.positions = std::move(exact_positions);
  const bool has_colors = attrib.colors.size() == attrib.vertices.size() &&
                          std::any_of(attrib.colors.begin(), attrib.colors.end(),
                                      [](double c) { return c != 1.0; });
  if (has_colors) {
    mesh.colors.resize(nv * 4);
    for (std::size_t v = 0; v < nv; ++v) {
      for (int k = 0; k < 3; ++k)
        mesh.colors[4 * v + k] = static_cast<float>(std::clamp(attrib.colors[3 * v + k], 0.0, 1.0));
      mesh.colors[4 * v + 3] = 1.0f;
    }
  }

  const std::size_t ntex = attrib.texcoords.size() / 2, nnorm = attrib.normals.size() / 3;
  bool any_uv = false, any_normal = false;
  for (const auto& shape : shapes)
    for (const auto& idx : shape.mesh.indices) {
      any_uv |= idx.texcoord_index >= 0;
      any_normal |= idx.normal_index >= 0;
    }

  std::size_t face_number = 0;
  for (const auto& shape : shapes) {
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      ++face_number;
      const std::size_t n = shape.mesh.num_face_vertices[f];
      if (n < 3) throw InputError(path + ": face " + std::to_string(face_number) +
                                  " has fewer than 3 corners; remove it");
      const tinyobj::index_t* corners = &shape.mesh.indices[offset];
      offset += n;
      for (std::size_t k = 0; k < n; ++k) {
        const int v = corners[k].vertex_index;
        if (v < 0 || static_cast<std::size_t>(v) >= nv)
          throw InputError(path + ": face " + std::to_string(face_number) + " refers to vertex " +
                           std::to_string(static_cast<long long>(v) + 1) + " but the file has " +
                           std::to_string(nv) + " vertices");
        if (any_uv && corners[k].texcoord_index >= static_cast<int>(ntex))
          throw InputError(path + ": face " + std::to_string(face_number) +
                           " refers past the texture-coordinate list");
        if (any_normal && corners[k].normal_index >= static_cast<int>(nnorm))
          throw InputError(path + ": face " + std::to_string(face_number) +
                           " refers past the normal list");
      }
      if (n > 3) ++mesh.polygons_triangulated;
      // Fan about the first corner: (0, k, k+1).
      for (std::size_t k = 1; k + 1 < n; ++k) {
        const tinyobj::index_t tri[3] = {corners[0], corners[k], corners[k + 1]};
        for (const auto& c : tri) {
          mesh.triangles.push_back(static_cast<std::uint32_t>(c.vertex_index));
          if (any_uv) {
            const int t = c.texcoord_index;
            mesh.corner_texcoords.push_back(t >= 0 ? static_cast<float>(attrib.texcoords[2 * t]) : 0.f);
            mesh.corner_texcoords.push_back(t >= 0 ? static_cast<float>(attrib.texcoords[2 * t + 1]) : 0.f);
          }
          if (any_normal) {
            const int m = c.normal_index;
            for (int d = 0; d < 3; ++d)
              mesh.corner_normals.push_back(m >= 0 ? static_cast<float>(attrib.normals[3 * m + d]) : 0.f);
          }
        }
      }
    }
  }
  if (mesh.triangles.empty()) throw InputError(path + ": no faces (an OBJ mesh needs 'f' lines)");

  // The first material with a diffuse map gives the base-colour texture.
  for (const auto& m : materials) {
    if (!m.diffuse_texname.empty()) {
      std::filesystem::path tex(m.diffuse_texname);
      mesh.texture_path = tex.is_absolute() ? tex.string() : base_dir + tex.string();
      break;
    }
  }
  return mesh;
}

}  // namespace silclip
