// silclip — dilate_atlas, atlas_mip_safety: the atlas filled by nearest tile, and its exact mip
// levels (see atlas_dilation.h).
#include "bake/atlas_dilation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

#include "geom/parallel_for.h"

namespace silclip {

namespace {

constexpr std::uint32_t kMixed = 0xffffffffu;

// The faces of cells (c0..c1, r0..r1) (layout.cell_faces: any order of faces in the grid),
// nearest to (px, py); ties go to the lowest face. best / best_d carry the best so far.
inline void nearest_in_cells(const AtlasLayout& a, int c0, int c1, int r0, int r1, double px, double py,
                             std::uint32_t* best, double* best_d) {
  for (int r = std::max(r0, 0); r <= std::min(r1, a.rows - 1); ++r)
    for (int c = std::max(c0, 0); c <= std::min(c1, a.columns - 1); ++c)
      for (int h = 0; h < 2; ++h) {
        const std::uint32_t f = a.cell_faces[2 * (static_cast<std::size_t>(r) * a.columns + c) + h];
        if (f == kNoAtlasFace) continue;
        const double dist = atlas_tile_distance(a, f, px, py);
        if (dist < *best_d || (dist == *best_d && f < *best)) *best_d = dist, *best = f;
      }
}

}  // namespace

std::uint32_t atlas_nearest_tile(const AtlasLayout& a, int x, int y, double* distance) {
  const int P = a.pitch();
  const double px = x + 0.5, py = y + 0.5;
  const int c = std::min(x / P, a.columns - 1), r = std::min(y / P, a.rows - 1);
  // Rings of cells around (c, r), m = 0, 1, 2, ...: a tile of ring m + 1 or beyond is farther
  // than m·P + g (header), so the search stops once the best is nearer than that. A point of
  // the padding (its cell clamped to the grid) is farther still from every ring but its own.
  std::uint32_t best = kNoAtlasFace;
  double bd = HUGE_VAL;
  const int most = std::max(a.columns, a.rows);
  for (int m = 0; m <= most; ++m) {
    if (m == 0) {
      nearest_in_cells(a, c, c, r, r, px, py, &best, &bd);
    } else {
      nearest_in_cells(a, c - m, c + m, r - m, r - m, px, py, &best, &bd);  // top and bottom rows of the ring
      nearest_in_cells(a, c - m, c + m, r + m, r + m, px, py, &best, &bd);
      nearest_in_cells(a, c - m, c - m, r - m + 1, r + m - 1, px, py, &best, &bd);  // its sides
      nearest_in_cells(a, c + m, c + m, r - m + 1, r + m - 1, px, py, &best, &bd);
    }
    const double bound = static_cast<double>(m) * P + a.gutter;
    if (best != kNoAtlasFace && bd < bound) break;
  }
  if (distance) *distance = bd;
  return best;
}

void dilate_atlas(const AtlasLayout& a, std::uint8_t* rgba) {
  if (a.face_count() == 0 || a.width <= 0 || a.height <= 0) return;
  const int W = a.width, H = a.height, P = a.pitch();
  const double g = a.gutter;
  ParallelOptions po;
  po.chunk = 4;
  po.min_per_worker = 64;
  parallel_for(static_cast<std::size_t>(H), po, [&](std::size_t yi) {
    const int y = static_cast<int>(yi);
    for (int x = 0; x < W; ++x) {
      // Owned texels first: most texels are within g of one of their own cell's tiles.
      if (x < a.grid_width() && y < a.grid_height()) {
        const std::size_t k = static_cast<std::size_t>(y / P) * a.columns + static_cast<std::size_t>(x / P);
        bool owned = false;
        for (std::size_t h = 0; h < 2 && !owned; ++h) {
          const std::uint32_t f = a.cell_faces[2 * k + h];
          owned = f != kNoAtlasFace && atlas_tile_distance(a, f, x + 0.5, y + 0.5) <= g;
        }
        if (owned) continue;
      }
      double dist = 0;
      const std::uint32_t f = atlas_nearest_tile(a, x, y, &dist);
      if (dist <= g) continue;  // owned by a tile of a neighbouring cell
      double q[2];
      atlas_tile_closest_point(a, f, x + 0.5, y + 0.5, q);
      // Taken on the tile's side of an edge: nudged towards the centroid.
      const float* c = &a.corners_texel[6 * f];
      const double cx = (c[0] + c[2] + c[4]) / 3.0 - q[0], cy = (c[1] + c[3] + c[5]) / 3.0 - q[1];
      const double len = std::sqrt(cx * cx + cy * cy);
      const double nx = q[0] + (len > 0 ? 1e-6 * cx / len : 0), ny = q[1] + (len > 0 ? 1e-6 * cy / len : 0);
      const int sx0 = std::clamp(static_cast<int>(std::floor(nx)), 0, W - 1);
      const int sy0 = std::clamp(static_cast<int>(std::floor(ny)), 0, H - 1);
      int sx = -1, sy = -1;
      if (atlas_tile_distance(a, f, sx0 + 0.5, sy0 + 0.5) <= g) {
        sx = sx0, sy = sy0;
      } else {  // gutter 0: the nearest owned texel around the point, if any
        double best = HUGE_VAL;
        for (int yy = std::max(sy0 - 1, 0); yy <= std::min(sy0 + 1, H - 1); ++yy)
          for (int xx = std::max(sx0 - 1, 0); xx <= std::min(sx0 + 1, W - 1); ++xx) {
            if (atlas_tile_distance(a, f, xx + 0.5, yy + 0.5) > g) continue;
            const double dx = xx + 0.5 - q[0], dy = yy + 0.5 - q[1], d2 = dx * dx + dy * dy;
            if (d2 < best) best = d2, sx = xx, sy = yy;
          }
        if (sx < 0) continue;
      }
      std::memcpy(&rgba[4 * (static_cast<std::size_t>(y) * W + x)], &rgba[4 * (static_cast<std::size_t>(sy) * W + sx)], 4);
    }
  });
}

AtlasMipSafety atlas_mip_safety(const AtlasLayout& a) {
  AtlasMipSafety out;
  out.exact_levels = a.mip_exact_levels;
  const std::size_t n = a.face_count();
  if (n == 0 || a.width <= 0 || a.height <= 0) return out;
  int levels = 1;
  while ((std::max(a.width, a.height) >> levels) > 0) ++levels;

  // Regions of levels 1.. : the face every base texel of the level's texel is nearest to, or kMixed.
  std::vector<int> w(levels), h(levels);
  w[0] = a.width, h[0] = a.height;
  for (int k = 1; k < levels; ++k) w[k] = std::max(1, w[k - 1] / 2), h[k] = std::max(1, h[k - 1] / 2);
  std::vector<std::vector<std::uint32_t>> region(levels);
  ParallelOptions po;
  po.chunk = 4;
  po.min_per_worker = 64;
  for (int k = 1; k < levels; ++k) {
    region[k].assign(static_cast<std::size_t>(w[k]) * h[k], kMixed);
    std::uint32_t* dst = region[k].data();
    const std::uint32_t* src = k > 1 ? region[k - 1].data() : nullptr;
    const int ws = w[k - 1], hs = h[k - 1], wk = w[k];
    parallel_for(static_cast<std::size_t>(h[k]), po, [&, dst, src, ws, hs, wk](std::size_t j) {
      for (int i = 0; i < wk; ++i) {
        std::uint32_t id = kMixed;
        bool first = true;
        for (int yy = 2 * static_cast<int>(j); yy < std::min(2 * static_cast<int>(j) + 2, hs); ++yy)
          for (int xx = 2 * i; xx < std::min(2 * i + 2, ws); ++xx) {
            const std::uint32_t r = src ? src[static_cast<std::size_t>(yy) * ws + xx] : atlas_nearest_tile(a, xx, yy);
            if (first) id = r, first = false;
            else if (r != id) id = kMixed;
          }
        dst[j * wk + i] = id;
      }
    });
  }

  // Sample points per face; counts per level, summed over faces.
  const int step = std::max(1, a.leg / 32);
  std::vector<std::atomic<std::uint64_t>> mixed(levels);
  for (auto& m : mixed) m.store(0);
  std::atomic<std::uint64_t> samples{0};
  ParallelOptions pf;
  pf.chunk = 8;
  pf.min_per_worker = 16;
  parallel_chunks(n, pf, [&](std::size_t begin, std::size_t end, unsigned) {
    std::vector<std::uint64_t> local(levels, 0);
    std::uint64_t count = 0;
    for (std::size_t f = begin; f < end; ++f) {
      const float* c = &a.corners_texel[6 * f];
      const int x0 = static_cast<int>(std::min({c[0], c[2], c[4]})), x1 = static_cast<int>(std::max({c[0], c[2], c[4]}));
      const int y0 = static_cast<int>(std::min({c[1], c[3], c[5]})), y1 = static_cast<int>(std::max({c[1], c[3], c[5]}));
      for (int y = (y0 + step - 1) / step * step; y < y1; y += step)
        for (int x = (x0 + step - 1) / step * step; x < x1; x += step) {
          const double px = x + 0.5, py = y + 0.5;
          if (atlas_tile_distance(a, f, px, py) > 0) continue;  // centre not in the closed tile
          ++count;
          for (int k = 0; k < levels; ++k) {
            // floor(u·w_k − 0.5) with u·w_k = px·w_k / W, exact for a half-integer result.
            const int jx = static_cast<int>(std::floor(px * w[k] / a.width - 0.5));
            const int jy = static_cast<int>(std::floor(py * h[k] / a.height - 0.5));
            bool bad = false;
            for (int dy = 0; dy < 2 && !bad; ++dy)
              for (int dx = 0; dx < 2 && !bad; ++dx) {
                const int tx = std::clamp(jx + dx, 0, w[k] - 1), ty = std::clamp(jy + dy, 0, h[k] - 1);
                const std::uint32_t r =
                    k == 0 ? atlas_nearest_tile(a, tx, ty) : region[k][static_cast<std::size_t>(ty) * w[k] + tx];
                bad = r != f;
              }
            local[k] += bad;
          }
        }
    }
    for (int k = 0; k < levels; ++k) mixed[k] += local[k];
    samples += count;
  });
  const double total = static_cast<double>(samples.load());
  out.mixed_fraction.resize(levels);
  for (int k = 0; k < levels; ++k) out.mixed_fraction[k] = total > 0 ? static_cast<double>(mixed[k].load()) / total : 0.0;
  return out;
}

}  // namespace silclip
