// silclip — the texture atlas of the coarse hull (paper §4): one right-isosceles tile per face.
//
// Sander et al. §4 give every face of the coarse mesh a right-triangle tile of one size, pack
// the tiles two to a square in a single rectangular texture, and pad them so that bilinear
// filtering never mixes two tiles (512 texels per face for the bunny, 128 for denser hulls).
// This file is only the layout, without GL: where each face's tile lies and which texels it owns,
// with their barycentric coordinates. Filling those texels is the sampler's job.
//
// Coordinates. Texel (x, y) is the unit square [x, x+1] × [y, y+1]; its centre is (x+0.5, y+0.5).
// Row y = 0 is the image's top row, the first row written to a file. u = x / width and
// v = y / height, so v grows with rows: uv (0, 0) is the top-left corner of the image as it is
// viewed, as in glTF, and as in OpenGL when the rows are uploaded in the order they are written.
// A bilinear lookup at (u, v) reads texels floor(u·width − 0.5) + {0, 1} × floor(v·height − 0.5) + {0, 1}.
//
// Layout rule (T = texels_per_face, g = gutter, all lengths in texels):
//   leg       L = round(sqrt(2T)): a tile covers about L²/2 texels (T = 512 → L = 32, 128 → 16).
//   diagonal  d = floor(g·√2) + 1 (g = 2 → 3): the two tiles of a cell are pushed d texels apart
//             along both axes, so their hypotenuses are d·√2 > 2g apart (the gap along the diagonal).
//   cell      a square of L + d texels with a gutter of g on each side: cells are P = L + d + 2g apart.
//   grid      columns = ceil(sqrt(cells)), rows = ceil(cells / columns), cells = ceil(faces / 2), so
//             the grid of columns·P × rows·P texels is square or at most one row of cells short
//             (the image is the grid padded for mipmaps, below).
//   slots     face order[s] takes slot s (order: a permutation of the faces, by default the
//             identity); cell k holds slots 2k (half 0) and 2k + 1 (half 1), and cell k stands at
//             the k-th grid position (column c < columns, row r < rows) met along the 2D Hilbert
//             curve over the smallest power-of-two square covering the grid, positions outside
//             the grid skipped (atlas_hilbert_cell). Consecutive cells are then mostly
//             4-neighbours in the image, so with a spatially coherent order (bake/atlas_face_order.h)
//             a tile's neighbours in the atlas are mostly its neighbours on the surface, and the
//             coarse mip levels that mix neighbouring tiles (beyond the exact ones, below) mix
//             related colours. The grid positions after the last cell are empty: the Hilbert
//             curve's tail, wherever it lies in the grid. The proofs below (ownership, bilinear
//             safety, exact mip levels) concern only where tiles lie, not which face a tile
//             holds, so they hold for every order and every placement of the cells.
//   tiles     in cell (c, r), with o = (c·P + g, r·P + g) the top-left corner of its square:
//               half 0 (lower-left in u, v):  corner 0 = o,               1 = o + (L, 0),   2 = o + (0, L)
//               half 1 (upper-right):         corner 0 = o + (L+d, L+d),  1 = o + (d, L+d), 2 = o + (L+d, d)
//             Corner 0 is the right angle; corner k of the tile stands for corner k of the face.
//             Both halves are counter-clockwise in the (u, v) plane drawn with v pointing up
//             (clockwise in the image as viewed, row 0 on top). Corners are whole numbers: they lie
//             on texel edges, so no texel centre lies on a leg, and half-integer centres make every
//             inside / gutter test below exact (no ties).
//
// Texels owned (texel_samples). A face owns every texel whose centre lies in its closed tile
// (inside = 1), or within Euclidean distance g of the tile, along the legs, around the corners and
// along the diagonal side alike (inside = 0, a gutter texel). No texel is owned twice, so "the
// nearest tile" never has to be chosen: the two tiles of one cell are d·√2 > 2g apart, so no centre
// is within g of both; the squares of two different cells are separated by a strip at least 2g
// wide along x or y whose edges are whole numbers, so a half-integer centre is nearer than g to at
// most one of them. In particular no texel is inside one tile and in another tile's gutter.
//
// Bilinear safety. A lookup at a point p reads four texels whose centres lie in p + (−1, 1]², all
// within √2 of p. For p anywhere in the closed tile they are therefore owned by that face when
// g ≥ 2 (0.59 texel to spare for the GPU's subtexel rounding). g = 0 or 1 is accepted, but
// lookups near a tile's edges then read texels nobody owns.
//
// Mipmaps (levels k = 1, 2, … of a box-filtered pyramid: each texel the mean of 2 × 2, sizes
// halved and rounded down, as glGenerateMipmap and three.js do). The texels no face owns are
// filled by bake/atlas_dilation.h from the tile nearest to them, so every texel belongs to the
// Voronoi region of one tile. Level k is exact — a bilinear lookup at level k anywhere in a tile
// averages only texels of that tile's region — when
//     1.5 · 2^k < g / √2 + 0.5                                                     (*)
// and the image's sides are multiples of 2^k. Proof: with sides divisible by 2^k, level-k texel j
// is the mean of base texels [j·2^k, (j+1)·2^k) per axis, and a lookup at base point p reads
// level-k texels floor(p/2^k − 0.5) + {0, 1}: base texels whose centres c satisfy
// |c − p|∞ ≤ h − 0.5 with h = 1.5·2^k, so |c − p| ≤ √2(h − 0.5) =: r. Two distinct tiles are at
// least 2g apart (the cells' parallel legs exactly 2g, the diagonal d·√2 > 2g, all else farther).
// For p in tile f, dist(c, f) ≤ r and dist(c, f') ≥ 2g − r for every other tile f'; (*) is
// r < g, so f is strictly the nearest tile of c. The footprint stays within r < g of the tile,
// so inside the image (the outer cells keep g to the border): clamp and repeat alike.
// (*) gives g ≥ 2 for level 0, 4 for levels 0–1, 8 for 0–2, 17 for 0–3, 34 for 0–4, 68 for 0–5:
// g ≈ 2^K for K exact levels. So that the sides divide, the image is padded on the right and at
// the bottom to a multiple of 2^(K−1) (fewer than 2^(K−1) texels, owned by no face).
//
// Default gutter (kAutoGutter): the smallest g that makes K = max(1, floor(log2(L / 16))) levels
// exact, so mipmaps stay exact until the tile is 32 to 64 texels wide (leg at level K−1); g = 2
// for L < 64 (T up to 2016), 4 for L = 64…127, 8 for 128…255, 17 for 256…511, 34 for 512…1023.
// Chosen by measuring the image's growth against the levels gained (docs/benchmarks.md, "The
// atlas's gutter and its mip levels"): the image stays within about a third of gutter 2's, while
// every further level doubles g and costs about 3.4·g/L more pitch, for a level that only helps
// once the hull is drawn with its tiles under 32 texels wide, where a tile holds little detail.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace silclip {

struct AtlasLayout {
  int width = 0, height = 0;         // image size, texels: columns·pitch × rows·pitch, padded (above)
  int leg = 0, gutter = 2, columns = 0, rows = 0;
  int diagonal_offset = 0;           // d above: the shift between the two tiles of a cell
  std::vector<float> corners_texel;  // 6 per face: (x, y) of corners 0, 1, 2 in texel units
  std::vector<float> corners_uv;     // 6 per face: (u, v) = (x / width, y / height), in [0, 1]
  std::vector<std::uint32_t> cell;   // 2 per face: column, row (row 0 at the image's top)
  std::vector<std::uint8_t> half;    // per face: 0 = lower-left tile of its cell, 1 = upper-right
  int mip_exact_levels = 1;          // K above: levels 0..K−1 exact (never more than the pyramid has)
  // 2 per grid position (c + r·columns): the faces in halves 0 and 1 there, kNoAtlasFace where
  // none (the grid's empty tail, the second half of the last cell for an odd face count).
  std::vector<std::uint32_t> cell_faces;

  std::size_t face_count() const { return half.size(); }
  // The image's size without the padding: columns·pitch × rows·pitch.
  int grid_width() const { return columns * pitch(); }
  int grid_height() const { return rows * pitch(); }
  int pitch() const { return leg + diagonal_offset + 2 * gutter; }  // cells are this far apart
};

// The largest side of an atlas, in texels: every message about the atlas's size names this one.
constexpr int kMaxAtlasSide = 16384;
// `gutter` value meaning "choose it from the leg" (the default gutter rule above).
constexpr int kAutoGutter = -1;
// AtlasLayout::cell_faces where a grid position's half holds no face.
constexpr std::uint32_t kNoAtlasFace = 0xffffffffu;

// The grid position (column, row) of cell k on a columns × rows grid (k < columns·rows): the k-th
// position inside the grid along the 2D Hilbert curve over the smallest power-of-two square
// covering it (the layout rule's "slots"). O(columns·rows) per call: build_atlas_layout walks the
// curve once instead.
void atlas_hilbert_cell(std::uint64_t k, std::uint32_t columns, std::uint32_t rows, std::uint32_t* column,
                        std::uint32_t* row);

// The tile's leg for T texels per face: round(√(2T)).
int atlas_leg(int texels_per_face);
// The default gutter for a leg L (rule above).
int auto_gutter(int leg);
// The number of leading mip levels (*) makes exact for gutter g (1 for g = 2, 0 for g < 2),
// before the cap at the pyramid's depth.
int exact_mip_levels_for_gutter(int gutter);

// The layout above for `face_count` faces of `texels_per_face` texels each (T in the rule above),
// gutter kAutoGutter or an explicit g ≥ 0, faces in slots by `order` (order[s] = the face in slot
// s; null: the identity). corners_texel, corners_uv, cell and half stay indexed by face: the order
// changes only where each face's tile lies. Throws std::invalid_argument, with one line saying
// what to change, when face_count is 0, texels_per_face < 8 (legs shorter than 4 texels), gutter
// is negative (other than kAutoGutter), the image would be wider or taller than kMaxAtlasSide, or
// order is not a permutation of 0..face_count−1.
AtlasLayout build_atlas_layout(std::size_t face_count, int texels_per_face, int gutter = kAutoGutter,
                               const std::vector<std::uint32_t>* order = nullptr);

// Euclidean distance from the point (x, y), texel units, to face f's closed tile (0 inside).
// The same computation texel_samples uses to decide ownership. f < face_count().
double atlas_tile_distance(const AtlasLayout& layout, std::size_t f, double x, double y);
// The point of face f's closed tile nearest to (x, y), written to q[0], q[1].
void atlas_tile_closest_point(const AtlasLayout& layout, std::size_t f, double x, double y, double q[2]);

// One texel owned by one face. b: barycentric coordinates of the texel centre with respect to the
// tile's corners 0, 1, 2 (so of the face's corners): Σ b = 1, Σ b_k · corner_k = (x+0.5, y+0.5);
// negative for gutter texels (extrapolated). b1 = s/L and b2 = t/L, s and t the centre's
// coordinates along the legs from corner 0, rounded to a power-of-two grid fine enough for float
// (2^-23 when |b| < 2), so that b0 = 1 − b1 − b2 is exact: Σ b = 1 exactly in float, and
// Σ b_k · corner_k is within ~1e-7·L texels of the centre whatever the image size. Exact when L is
// a power of two.
struct TexelSample {
  std::uint32_t face;
  std::uint32_t x, y;
  float b[3];
  std::uint8_t inside;  // 1: centre in the closed tile; 0: gutter texel (within `gutter` outside)
};

// Every texel owned by some face (rule above), face by face, each face's texels row by row (y, then
// x). About (L²/2 + (2 + √2)·L·g + π·g²) texels per face (732 for 512 texels, gutter 2); the
// vector's capacity is texel_sample_capacity(layout), allocated once up front. Throws
// std::invalid_argument when the layout's arrays do not agree in size, or leg < 1 or gutter < 0.
std::vector<TexelSample> texel_samples(const AtlasLayout& layout);
// The capacity texel_samples reserves: an upper bound of its size (the per-face count above with
// g + 1 for g and 3.2 for π), so that the vector is allocated once; for memory estimates.
std::size_t texel_sample_capacity(const AtlasLayout& layout);

// The layout as one JSON object:
//   {"width", "height", "leg", "gutter", "diagonal_offset", "columns", "rows", "face_count",
//    "mip_exact_levels",
//    "uv_origin": "top_left",
//    "faces": [{"cell": [column, row], "half": 0|1,   (per face, in face order: cells along the
//                                                       Hilbert curve, not row-major)
//               "corners_texel": [[x, y] × 3], "corners_uv": [[u, v] × 3]}, ...]}
// uv written as x / width in double: read as float, it is exactly corners_uv.
std::string atlas_layout_json(const AtlasLayout& layout);

}  // namespace silclip
