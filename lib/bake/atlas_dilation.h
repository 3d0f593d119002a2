// silclip — dilation of the tile atlas (paper §4) and the mip levels it keeps exact.
//
// The bake writes only the texels some face owns (bake/atlas_layout.h: the tile and its gutter).
// A renderer that filters the atlas — bilinear lookups drawn small, MSAA's samples outside the
// triangle, every level of a mipmap pyramid — also reads the texels nobody owns, which would
// bleed black (colour) or a flat normal into the tiles. dilate_atlas fills each of those from
// the tile nearest to it, so that the image is a Voronoi partition of the tiles, each region
// extrapolating its own tile; atlas_mip_safety states which mip levels then stay exact.
//
// Nearest tile. The layout is a regular grid of cells two tiles each, so the nearest tile of a
// texel is found analytically in rings of cells around its own (layout.cell_faces: whichever
// faces the grid holds where), without jump flooding: a tile m + 1 rings away or more is
// farther than m·P + g (m whole cells between, and the far tile's own gutter), so the search
// stops at the first ring m whose best tile is nearer than that. Every point of a full cell is
// nearer to one of its own tiles than P + g: the 3 × 3 cells around it suffice; further rings
// only where cells lack tiles (the grid's empty tail, the padding).
// Distances are Euclidean from the texel centre to the closed tile (atlas_tile_distance, the
// ownership test's own), ties go to the lowest face.
#pragma once
#include <cstdint>
#include <vector>

#include "bake/atlas_layout.h"

namespace silclip {

// Every texel no face owns (atlas_layout.h's texel_samples) takes the value of an owned texel
// of its NEAREST tile (Euclidean distance from the texel centre to the closed tile), so the
// whole image is a Voronoi partition of the tiles, each region extrapolating its own tile.
// The texel copied is the owned one of that tile whose centre is nearest to the texel's closest
// point on the tile (the one containing that point, taken on the tile's side of an edge: owned
// when gutter >= 1; with gutter 0 the nearest owned texel of the 3 × 3 around it, if any).
// Owned texels are not changed. Exact, O(1) per texel, rows in parallel (geom/parallel_for).
void dilate_atlas(const AtlasLayout& layout, std::uint8_t* rgba);  // 4 bytes per texel, rows top first

// The face whose tile is nearest to the centre of texel (x, y) (ties: the lowest face), and the
// distance, for a layout from build_atlas_layout. The texel is owned by that face iff the
// distance is <= the gutter.
std::uint32_t atlas_nearest_tile(const AtlasLayout& layout, int x, int y, double* distance = nullptr);

// Box-filter mipmaps of the dilated atlas: level k + 1 has sides max(1, floor(side_k / 2)), each
// texel the mean of its (up to) 2 × 2 texels of level k (a last odd row or column is dropped),
// as glGenerateMipmap and three.js make them. A bilinear lookup at level k at uv (u, v) reads
// the level's texels floor(u·w_k − 0.5) + {0, 1} × floor(v·h_k − 0.5) + {0, 1}, clamped to the
// level (all four count as read, whatever their weights).
struct AtlasMipSafety {
  int exact_levels;                    // mip levels 0..exact_levels-1: a bilinear lookup anywhere
                                       // in a tile reads only texels of that tile's region
  std::vector<double> mixed_fraction;  // per level 0..log2(max side): fraction of the tiles'
                                       // interior area whose bilinear lookup at that level reads
                                       // another tile's region
};

// exact_levels: layout.mip_exact_levels, proved in atlas_layout.h ((*): footprint 1.5·2^k per
// axis against the distance g from a tile to its Voronoi boundary). mixed_fraction: counted at
// sample points, the centres of the texels whose centre lies in the closed tile and whose x and
// y are multiples of max(1, floor(leg / 32)) (every inside texel for legs below 64; about 500
// per tile above), a texel of level k "of the region of f" when every base texel it averages is
// nearest to tile f. Memory: about 1.4 bytes per texel of the atlas (the regions of levels >= 1).
AtlasMipSafety atlas_mip_safety(const AtlasLayout& layout);

}  // namespace silclip
