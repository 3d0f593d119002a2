// silclip fuzz target: the whole loading pipeline (read, clean, weld, topology, vertex splitting,
// hole closing, orientation) on arbitrary bytes. The first byte chooses the format (its low
// three bits) and the options (--close-holes, --split-vertices, a weld epsilon); the rest is
// the file.
#include <cstddef>
#include <cstdint>

#include "core/input_error.h"
#include "fuzz_common.h"
#include "mesh/load_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* kExt[] = {".obj", ".ply", ".off", ".stl", ".gltf", ".glb", ".obj", ".ply"};
  const std::uint8_t control = data[0];
  const std::string path = silclip_fuzz::as_file(data + 1, size - 1, kExt[control & 7]);
  silclip::LoadOptions o;
  o.close_holes = control & 0x08;
  o.split_vertices = control & 0x10;
  o.require_closed = control & 0x20;
  o.weld_epsilon = (control & 0x40) ? 1e-6 : 0.0;
  o.decode_textures = control & 0x80;
  try {
    silclip::LoadedMesh lm = silclip::load_mesh(path, o);
    (void)lm;
  } catch (const silclip::InputError&) {
  }
  return 0;
}
