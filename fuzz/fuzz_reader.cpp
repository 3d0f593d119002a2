// silclip fuzz target: one mesh reader on arbitrary bytes. Built once per format, with
// SILCLIP_FUZZ_EXT (".obj", ".ply", ".off", ".stl", ".gltf", ".glb") choosing the reader through
// read_mesh_file's dispatch on the extension.
#include <cstddef>
#include <cstdint>

#include "core/input_error.h"
#include "fuzz_common.h"
#include "mesh/read_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = silclip_fuzz::as_file(data, size, SILCLIP_FUZZ_EXT);
  try {
    silclip::RawMesh m = silclip::read_mesh_file(path);
    (void)m;
  } catch (const silclip::InputError&) {
    // The one allowed outcome for bad input.
  }
  return 0;
}
