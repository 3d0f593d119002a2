// silclip — baking the original's look onto the coarse hull (paper §4): for every texel of the
// atlas (bake/atlas_layout.h), the point and interpolated normal of the coarse surface, a
// sample of the original there (bake/original_sampler.h: normal shooting, or the closest-point
// parametrisation of Cignoni et al. for comparison), and the original's attributes at that
// sample: its object-space normal (interpolated vertex normals), its vertex colour, its texture.
//
// Metrics, for comparing the samplers:
//  - fallback_fraction: texels where normal shooting hit nothing within the distance limit and
//    the closest point was used (always 0 for the closest-point sampler);
//  - discontinuities: pairs of horizontally or vertically neighbouring texels, both inside one
//    tile, whose samples on the original are farther apart than 4 × the expected spacing, that
//    is 4 × the distance between the two texels' points on the coarse surface (the tile step
//    mapped to the original). A parametric discontinuity of the paper's Figures 4 and 5.
//
// The atlas places the coarse faces in the order of bake/atlas_face_order.h (along a 3D Hilbert
// curve of their centroids), so neighbouring tiles in the image are mostly neighbouring faces.
//
// The normal and colour maps are dilated (bake/atlas_dilation.h): the texels no face owns hold
// their nearest tile's values, so mipmaps and MSAA read no black or flat normal; the debug map
// and `normals`, `positions` are not (zero where no face owns the texel).
//
// Memory. In texels n (texel_sample_capacity, an upper bound of the owned texels) and A =
// width·height (the image), the bake holds in turn: the texels (28n) with their coarse points and
// directions (24n) and a compact copy of where each texel is (4n); then, the texels freed, the
// points, directions, copy, the sampler's Embree scene (about kSamplerBytesPerFace per original
// face) and the hits (32n); then, the points, directions and scene freed, the copy and hits with
// the maps (4A each for normal, debug, colour; 12A each for normals and positions; 4A for the
// owner of each texel), until copy and hits are freed too. bake_peak_bytes is the largest of the
// three plus kBakeBaseBytes; the export's tangent-space map (4A) and its encoded PNGs and GLB
// come after the bake has freed its 36n (measured: no higher than the bake's peak).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bake/atlas_layout.h"
#include "core/cancellation.h"
#include "mesh/raw_mesh.h"

namespace silclip {

// As kHullBuildVersion (hull/progressive_hull.h), for the maps a bake gives.
constexpr std::uint32_t kBakeVersion = 1;

enum class BakeSampler { NormalShooting, ClosestPoint };

struct BakeOptions {
  int texels_per_face = 512;
  int gutter = kAutoGutter;  // texels around each tile; kAutoGutter: from the leg (atlas_layout.h)
  BakeSampler sampler = BakeSampler::NormalShooting;
  double max_distance = 0.05;  // normal shooting's reach, × the original's bounding-box diagonal
  const std::vector<std::uint8_t>* texture = nullptr;  // RGBA8 rows top first, for the colour map
  int texture_width = 0, texture_height = 0;
  // Set from another thread: the bake stops between its stages and between chunks of the
  // sampling (geom/parallel_for) and throws Cancelled. Null: never cancelled.
  const CancelFlag* cancel = nullptr;
  // Called on the calling thread at the end of each stage with the fraction done, in [0, 1] and
  // never decreasing: the texels' points on the hull 0.15, the sampler's hierarchy 0.25, the
  // sampling 0.85, the attributes 0.95, the metrics 1. Null: not called.
  std::function<void(double)> progress;
};

struct BakeResult {
  AtlasLayout layout;
  std::vector<std::uint8_t> normal_map;  // RGBA8, rows top first: n·0.5 + 0.5, alpha 255 where written
  std::vector<std::uint8_t> color_map;   // RGBA8 (empty when the original has no colours nor texture)
  std::vector<std::uint8_t> debug_map;   // RGBA8: inside grey, gutter blue, fallback red, discontinuity yellow
  std::vector<float> normals;            // 3 per texel (x + y·width), 0 where unwritten: the exact values
  std::vector<float> positions;          // 3 per texel: the sample on the original (0 where unwritten)
  std::size_t texels = 0, rays = 0, fallback_texels = 0, inside_texels = 0, discontinuities = 0;
  double fallback_fraction = 0, time_s = 0, sample_s = 0;
};

// The Embree scene of the original, its relative copy and its buffers, per face: an allowance
// above what the resident set grows by from a 500-face to a 185856-face original (builtin:knot
// baked at 8 texels: +6.8 MB, 37 bytes a face, Embree drawing on memory it reserved up front).
constexpr std::uint64_t kSamplerBytesPerFace = 160;
// What the process holds besides the bake while it runs: the program, the models, the hull
// (measured on builtin:knot; the hull's build, before the bake, may peak higher).
constexpr std::uint64_t kBakeBaseBytes = std::uint64_t{60} << 20;

// The bake's peak memory in bytes for this layout (Memory above), with a colour map or not, for
// an original of original_faces faces.
std::uint64_t bake_peak_bytes(const AtlasLayout& layout, bool color, std::size_t original_faces);

// The largest peak a bake may have: bake_peak_bytes above it is refused before any work.
// A fixed 8 GiB (about 75 bytes an image texel: 8 GiB allows about 10500² texels with a colour
// map, a 16384² atlas would need 20 GB): raise it here for a machine with more memory.
constexpr std::uint64_t kMaxBakeBytes = std::uint64_t{8} << 30;

// Whether a bake of `faces` faces at `texels_per_face` (gutter as BakeOptions::gutter, kAutoGutter
// for the rule) can run: an empty string, or one line saying why not — the atlas's side over
// kMaxAtlasSide, or its peak (bake_peak_bytes) over kMaxBakeBytes, with the real figures. Every
// caller (the commands, the window's bake and its export dialog) asks this, so one limit holds.
std::string bake_size_refusal(std::size_t faces, int texels_per_face, int gutter, bool color, std::size_t original_faces);

// original: the dense mesh (positions, triangles; optional per-vertex colours and per-corner
// texture coordinates); coarse: the hull to bake onto. Throws InputError on bad options,
// Cancelled when options.cancel is set.
BakeResult bake_maps(const RawMesh& original, const RawMesh& coarse, const BakeOptions& options);

}  // namespace silclip
