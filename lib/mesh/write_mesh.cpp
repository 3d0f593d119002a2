#include "mesh/write_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/input_error.h"

namespace silclip {

namespace {
std::uint8_t to_byte(float c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.f, 1.f) * 255.f)); }
}  // namespace

void write_obj(const std::string& path, const RawMesh& m) {
  write_file_atomically(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return false;
    std::fprintf(f, "# silclip: %zu vertices, %zu faces\n", m.vertex_count(), m.face_count());
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const double* p = &m.positions[3 * v];
      if (m.has_colors())
        std::fprintf(f, "v %.17g %.17g %.17g %.6g %.6g %.6g\n", p[0], p[1], p[2], m.colors[4 * v],
                     m.colors[4 * v + 1], m.colors[4 * v + 2]);
      else
        std::fprintf(f, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
    }
    const bool uv = m.has_texcoords();
    if (uv)
      for (std::size_t c = 0; c < m.triangles.size(); ++c)
        std::fprintf(f, "vt %.9g %.9g\n", m.corner_texcoords[2 * c], m.corner_texcoords[2 * c + 1]);
    for (std::size_t t = 0; t < m.face_count(); ++t) {
      const std::uint32_t* v = &m.triangles[3 * t];
      if (uv)
        std::fprintf(f, "f %u/%zu %u/%zu %u/%zu\n", v[0] + 1, 3 * t + 1, v[1] + 1, 3 * t + 2, v[2] + 1, 3 * t + 3);
      else
        std::fprintf(f, "f %u %u %u\n", v[0] + 1, v[1] + 1, v[2] + 1);
    }
    const bool ok = std::ferror(f) == 0;
    return std::fclose(f) == 0 && ok;
  });
}

void write_ply(const std::string& path, const RawMesh& m, const std::vector<std::string>& comments) {
  write_file_atomically(path, [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) return false;
    f << "ply\nformat binary_little_endian 1.0\ncomment written by silclip\n";
    for (std::string c : comments) {
      std::replace(c.begin(), c.end(), '\n', ' ');
      std::replace(c.begin(), c.end(), '\r', ' ');
      f << "comment " << c << "\n";
    }
    f << "element vertex " << m.vertex_count() << "\n"
      << "property double x\nproperty double y\nproperty double z\n";
    if (m.has_colors()) f << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
    f << "element face " << m.face_count() << "\nproperty list uchar uint vertex_indices\nend_header\n";
    // The host is little endian (x86-64, aarch64); the format says so.
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      f.write(reinterpret_cast<const char*>(&m.positions[3 * v]), 3 * sizeof(double));
      if (m.has_colors()) {
        const std::uint8_t c[4] = {to_byte(m.colors[4 * v]), to_byte(m.colors[4 * v + 1]),
                                   to_byte(m.colors[4 * v + 2]), to_byte(m.colors[4 * v + 3])};
        f.write(reinterpret_cast<const char*>(c), 4);
      }
    }
    for (std::size_t t = 0; t < m.face_count(); ++t) {
      const std::uint8_t n = 3;
      f.write(reinterpret_cast<const char*>(&n), 1);
      f.write(reinterpret_cast<const char*>(&m.triangles[3 * t]), 3 * sizeof(std::uint32_t));
    }
    f.flush();
    return static_cast<bool>(f);
  });
}

void write_mesh_file(const std::string& path, const RawMesh& m) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj") return write_obj(path, m);
  if (ext == ".ply") return write_ply(path, m);
  throw InputError(path + ": cannot write '" + ext + "' meshes; use .obj or .ply");
}

}  // namespace silclip
