// silclip fuzz target: the preprocessing cache's payload decoders (io/cache_formats.h) on
// arbitrary bytes, as a cache entry with a forged checksum would hand them over. The first byte
// chooses the payload (its value modulo 5: loaded mesh, progressive hull, forest, silhouette
// ladder, bake); the rest is the payload. What a decoder returns is then used as the program
// uses it — both ends of the hull sequence walked to and their meshes taken, every forest
// traversed from one eye into a buffer of its edge count plus one, as the renderer sizes it — so
// an index a decoder let through is found by the sanitizers.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/input_error.h"
#include "io/cache_formats.h"
#include "io/cached_preprocessing.h"

namespace {

void traverse(const silclip::FlatForest& forest) {
  std::vector<std::uint64_t> out(forest.edges + 1);
  const float eye[3] = {0.7f, 2.9f, -1.3f};
  silclip::extract_silhouette(forest, eye, out.data());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    switch (data[0] % 5) {
      case 0: {
        const silclip::LoadedMesh lm = silclip::decode_loaded_mesh(bytes);
        (void)lm;
        break;
      }
      case 1: {
        silclip::ProgressiveHull h = silclip::decode_progressive_hull(bytes);
        h.set_level(h.max_level());
        (void)h.mesh();
        h.set_level(h.min_level());
        (void)h.mesh();
        h.set_level(0);
        break;
      }
      case 2: {
        const silclip::ForestParts p = silclip::decode_forest_parts(bytes);
        traverse(p.forest);
        break;
      }
      case 3: {
        const silclip::SilhouetteLadder l = silclip::decode_silhouette_ladder(bytes);
        for (const auto& level : l.levels) traverse(level.forest);
        break;
      }
      default: {
        const silclip::BakeResult b = silclip::decode_bake_result(bytes);
        (void)b;
        break;
      }
    }
  } catch (const silclip::InputError&) {
  }
  return 0;
}
