#include "mesh/read_mesh.h"

#include <algorithm>
#include <filesystem>

#include "core/bounded_file.h"
#include "core/input_error.h"
#include "mesh/file_bytes.h"

namespace silclip {

RawMesh read_mesh_file(const std::string& path, const ReadOptions& options) {
  namespace fs = std::filesystem;
  // Checked before the extension and before any reader opens it: opening a FIFO for reading
  // waits for a writer, forever (core/bounded_file.h).
  check_regular_file(path, FileRole{"mesh file", kMaxMeshFileBytes});
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj") return read_obj(path);
  if (ext == ".ply") return read_ply(path);
  if (ext == ".off") return read_off(path);
  if (ext == ".stl") return read_stl(path);
  if (ext == ".gltf" || ext == ".glb") return read_gltf(path, options);
  throw InputError(path + ": unsupported extension '" + ext +
                   "'; use .obj, .ply, .off, .stl, .gltf or .glb (or builtin:knot)");
}

}  // namespace silclip
