// silclip — the coarse hull with its baked maps as glTF 2.0 (`silclip export`): one binary
// .glb, or a .gltf with its .bin and PNG files beside it; one level or several levels of detail.
//
// Each level is one mesh with one primitive and one material: every face has its own three
// corners (flat frames, so the tangent-space normal map converts the bake exactly:
// bake/tangent_space_map.h), with POSITION, NORMAL, TANGENT and TEXCOORD_0 (the atlas's uv,
// origin top left as glTF has it); the normal map as the material's normalTexture and, when the
// bake has one, the colour map as its baseColorTexture (metallic 0, roughness 0.7: a matte
// surface). Both maps are PNG at zlib's best compression, RGB when opaque (io/png_encode.h):
// inside the GLB's binary chunk, or files beside the .gltf (URIs relative, percent-encoded).
// Positions are stored relative to the level's bounding-box centre, which becomes its node's
// translation (in double), so a model far from the origin keeps float precision.
//
// Sampler: magFilter LINEAR, clamped; minFilter LINEAR, or LINEAR_MIPMAP_LINEAR when the export
// asks for mipmaps (BakedHullExport::mipmaps). Both maps are mip-ready whichever it says, for
// engines that build mipmaps anyway: every texel no tile owns holds its nearest tile's value
// (bake/atlas_dilation.h), the gutters keep the first AtlasLayout::mip_exact_levels levels
// exact (bake/atlas_layout.h), and neighbouring tiles hold neighbouring faces (Hilbert order),
// so the coarser levels mix related texels. They still mix tiles there, and measured in
// three.js against a supersampled close-up (docs/benchmarks.md, "Exports in a real engine") a
// view without mipmaps is closer at every size; so LINEAR is the default.
//
// Levels of detail (finest first). MsftLod: one scene holding the finest level's node, whose
// "extensions": {"MSFT_lod": {"ids": [the coarser levels' nodes, finer to coarser]}} and
// "extras": {"MSFT_screencoverage": [c_0, c_1, ...]}; the coarser nodes are in no scene, as the
// extension wants; extensionsUsed lists MSFT_lod (not required: an engine without it draws the
// finest level). c_i is the fraction of the screen's height that the finest level's bounding
// sphere (radius R: half its box's diagonal) covers when level i's one-sided deviation d_i
// from the original (the largest distance from the level's surface to the original's) spans
// 0.5 px on a 1080-px-high screen: c_i = R / (d_i · 1080), capped at 1 (d_i = 0: 1). Level i is
// meant for coverages at or below c_i. Nodes: one node per level, each the only node of its
// own scene (scene i = level i, the default scene the finest), for engines without the
// extension. asset.extras records the provenance: the source model's file name, per level the
// faces asked for and built and the deviation, texels per face, gutter, sampler, silclip's
// version.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "bake/bake_maps.h"
#include "mesh/raw_mesh.h"

namespace silclip {

struct BakedHullLevel {
  const RawMesh* hull = nullptr;      // the coarse hull of this level
  const BakeResult* bake = nullptr;   // its bake
  std::size_t faces_requested = 0;    // what was asked for (0: the hull's own count)
  double deviation = -1;              // one-sided distance hull -> original (< 0: unknown)
};

enum class GltfLodLayout { MsftLod, Nodes };

struct BakedHullExport {
  std::string name;                   // the meshes' and nodes' name (non-printable bytes become '_')
  std::vector<BakedHullLevel> levels; // finest first; at least one
  GltfLodLayout lod = GltfLodLayout::MsftLod;
  // Provenance, for asset.extras (empty or negative: left out).
  std::string source;                 // the source model's file name
  int texels_per_face = -1, gutter = -1;
  std::string sampler;                // "normal" or "closest"
  bool mipmaps = false;               // minFilter LINEAR_MIPMAP_LINEAR instead of LINEAR
  int png_level = 9;                  // zlib's level for the maps (io/png_encode.h)
};

// One file of the export: where it goes and its bytes.
struct GltfFile {
  std::string path;
  std::string bytes;
};

// The files for `path`: .glb gives [path]; .gltf gives [path, STEM.bin, STEM_normal.png,
// STEM_color.png when the bake has one], with STEM_<faces>_normal.png ... per level when there
// are several. Throws InputError when a bake does not belong to its hull (another face count,
// maps of another size), the levels are empty, the extension is neither, or a PNG cannot be
// encoded.
std::vector<GltfFile> baked_hull_gltf_files(const BakedHullExport& e, const std::string& path);

// The same, written as one set (core/atomic_file.h AtomicFileSet): all files or none.
// Returns them (with their bytes) for the caller's report.
std::vector<GltfFile> write_baked_hull_gltf(const BakedHullExport& e, const std::string& path);

// One level as the GLB file's bytes (what the window's export writes). name as above.
std::string baked_hull_glb(const RawMesh& coarse, const BakeResult& bake, const std::string& name);

// The coverage hint above: R / (d · 1080) capped at 1, and 1 when d <= 0.
double lod_screen_coverage(double bounding_radius, double deviation);

}  // namespace silclip
