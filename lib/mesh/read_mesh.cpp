#include "mesh/read_mesh.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/input_error.h"

namespace silclip {

RawMesh read_mesh_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, not a mesh file");
  // Before any open: opening a FIFO for reading waits for a writer, forever.
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": not a regular file (a pipe or a device?)");
  if (!std::ifstream(path, std::ios::binary)) throw InputError(path + ": cannot open for reading (permissions?)");
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj") return read_obj(path);
  if (ext == ".ply") return read_ply(path);
  if (ext == ".off") return read_off(path);
  if (ext == ".stl") return read_stl(path);
  if (ext == ".gltf" || ext == ".glb") return read_gltf(path);
  throw InputError(path + ": unsupported extension '" + ext +
                   "'; use .obj, .ply, .off, .stl, .gltf or .glb (or builtin:knot)");
}

}  // namespace silclip
