// Tests of lib/bake/atlas_dilation (paper §4): the atlas filled by nearest tile, and the mip levels
// that stay exact. Nearest tiles are found by brute force over every face, mipmaps are built in
// double from per-face colours and looked up texel by texel: independent of the grid shortcuts and
// the region pyramid that atlas_dilation.cpp uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "bake/atlas_dilation.h"
#include "bake/atlas_layout.h"

using namespace silclip;

namespace {

struct Config {
  std::size_t faces;
  int texels;
  int gutter;
};

// Odd face counts (a last cell with one tile, an incomplete last row), one face, several gutters
// (0, 1, 2, 5, 9 and the default), legs from 4 to 32; 113 and 41 faces leave 7 and 4 grid
// positions empty (57 cells on 8 × 8, 21 on 5 × 5), a clump at the Hilbert curve's tail that
// is more than one cell across, so the nearest tile lies beyond the 5 × 5 cells around a texel.
const Config kConfigs[] = {{7, 128, 2}, {13, 200, 5}, {1, 512, 2},  {5, 8, 1},        {11, 72, 0},
                           {9, 50, 9},  {6, 128, 4},  {17, 98, kAutoGutter}, {3, 2100, kAutoGutter},
                           {113, 8, 2}, {113, 18, 0}, {41, 32, 1}};

// The layout with faces in index order, and with the faces shuffled (a seeded permutation): the
// dilation and its proofs hold whichever face sits in which cell.
std::vector<AtlasLayout> layouts_of(const Config& cfg) {
  std::vector<std::uint32_t> order(cfg.faces);
  for (std::size_t i = 0; i < cfg.faces; ++i) order[i] = static_cast<std::uint32_t>(i);
  std::shuffle(order.begin(), order.end(), std::mt19937(static_cast<unsigned>(cfg.faces)));
  return {build_atlas_layout(cfg.faces, cfg.texels, cfg.gutter), build_atlas_layout(cfg.faces, cfg.texels, cfg.gutter, &order)};
}

// Nearest tile of the texel centre over all faces, ties to the lowest face.
std::uint32_t brute_nearest(const AtlasLayout& a, int x, int y, double* dist) {
  std::uint32_t best = 0;
  double bd = HUGE_VAL;
  for (std::size_t f = 0; f < a.face_count(); ++f) {
    const double d = atlas_tile_distance(a, f, x + 0.5, y + 0.5);
    if (d < bd) bd = d, best = static_cast<std::uint32_t>(f);
  }
  *dist = bd;
  return best;
}

// Distance from the point to the triangle, computed independently of the layout's leg coordinates.
double point_triangle(const double* tx, const double* ty, double px, double py) {
  auto seg = [](double ax, double ay, double bx, double by, double px, double py) {
    const double vx = bx - ax, vy = by - ay;
    const double t = std::clamp(((px - ax) * vx + (py - ay) * vy) / (vx * vx + vy * vy), 0.0, 1.0);
    return std::hypot(px - ax - t * vx, py - ay - t * vy);
  };
  auto side = [&](int i, int j) { return (tx[j] - tx[i]) * (py - ty[i]) - (ty[j] - ty[i]) * (px - tx[i]); };
  const double s0 = side(0, 1), s1 = side(1, 2), s2 = side(2, 0);
  if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return 0.0;
  return std::min({seg(tx[0], ty[0], tx[1], ty[1], px, py), seg(tx[1], ty[1], tx[2], ty[2], px, py),
                   seg(tx[2], ty[2], tx[0], ty[0], px, py)});
}

}  // namespace

TEST(AtlasDilation, TileDistanceAgreesWithPointTriangleDistance) {
  const AtlasLayout a = build_atlas_layout(7, 128, 3);
  for (std::size_t f = 0; f < a.face_count(); ++f) {
    double tx[3], ty[3];
    for (int k = 0; k < 3; ++k) tx[k] = a.corners_texel[6 * f + 2 * k], ty[k] = a.corners_texel[6 * f + 2 * k + 1];
    for (int y = 0; y < a.height; y += 3)
      for (int x = 0; x < a.width; x += 3) {
        EXPECT_NEAR(atlas_tile_distance(a, f, x + 0.5, y + 0.5), point_triangle(tx, ty, x + 0.5, y + 0.5), 1e-9);
        double q[2];
        atlas_tile_closest_point(a, f, x + 0.5, y + 0.5, q);
        EXPECT_NEAR(point_triangle(tx, ty, q[0], q[1]), 0.0, 1e-9);
        EXPECT_NEAR(std::hypot(q[0] - x - 0.5, q[1] - y - 0.5), point_triangle(tx, ty, x + 0.5, y + 0.5), 1e-9);
      }
  }
}

TEST(AtlasDilation, NearestTileMatchesBruteForce) {
  for (const Config& cfg : kConfigs)
    for (const AtlasLayout& a : layouts_of(cfg)) {
    std::size_t wrong = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        double d0 = 0, d1 = 0;
        wrong += atlas_nearest_tile(a, x, y, &d0) != brute_nearest(a, x, y, &d1) || d0 != d1;
      }
    EXPECT_EQ(wrong, 0u) << cfg.faces << " faces, T " << cfg.texels << ", gutter " << a.gutter;
  }
}

// Owned texels hold their own index; after dilation every other texel holds the index of a texel
// owned by its nearest tile (brute force), the one nearest to the texel's closest point on that tile.
TEST(AtlasDilation, EveryTexelTakesAnOwnedTexelOfItsNearestTile) {
  for (const Config& cfg : kConfigs)
    for (const AtlasLayout& a : layouts_of(cfg)) {
    const std::size_t A = static_cast<std::size_t>(a.width) * a.height;
    std::vector<std::int64_t> owner(A, -1);
    for (const TexelSample& s : texel_samples(a)) owner[std::size_t(s.y) * a.width + s.x] = s.face;
    // Texel index + 1 in the 4 bytes of owned texels, 0 elsewhere.
    std::vector<std::uint8_t> img(4 * A, 0);
    for (std::size_t p = 0; p < A; ++p)
      if (owner[p] >= 0) {
        const std::uint32_t v = static_cast<std::uint32_t>(p + 1);
        std::memcpy(&img[4 * p], &v, 4);
      }
    const std::vector<std::uint8_t> before = img;
    dilate_atlas(a, img.data());
    std::size_t bad = 0, unfilled = 0;
    for (std::size_t p = 0; p < A; ++p) {
      if (owner[p] >= 0) {
        bad += std::memcmp(&img[4 * p], &before[4 * p], 4) != 0;  // owned texels unchanged
        continue;
      }
      std::uint32_t v = 0;
      std::memcpy(&v, &img[4 * p], 4);
      if (v == 0) {
        ++unfilled;
        continue;
      }
      const std::size_t src = v - 1;
      const int x = int(p % a.width), y = int(p / a.width);
      double dist = 0;
      const std::uint32_t f = brute_nearest(a, x, y, &dist);
      EXPECT_GT(dist, a.gutter);
      bad += owner[src] != std::int64_t(f);
      double q[2];
      atlas_tile_closest_point(a, f, x + 0.5, y + 0.5, q);
      const double sx = double(src % a.width) + 0.5, sy = double(src / a.width) + 0.5;
      // The texel containing the closest point: its centre within √2/2 of it (gutter >= 1).
      if (a.gutter >= 1) bad += std::hypot(sx - q[0], sy - q[1]) > std::sqrt(0.5) + 1e-9;
    }
    EXPECT_EQ(bad, 0u) << cfg.faces << " faces, T " << cfg.texels << ", gutter " << a.gutter;
    if (a.gutter >= 1) {
      EXPECT_EQ(unfilled, 0u) << cfg.faces << " faces, T " << cfg.texels << ", gutter " << a.gutter;
    }
  }
}

// Box-filtered mipmaps (floor halving) of the dilated per-face-colour map, in double; a lookup at
// every inside texel centre at every level; "mixed" when one of the four texels read is not
// exactly the face's colour (at the inside texel centres atlas_mip_safety samples).
TEST(AtlasDilation, MipSafetyMatchesBoxFilteredLookups) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const Config& cfg : kConfigs)
    for (const AtlasLayout& a : layouts_of(cfg)) {
    if (a.gutter < 1) continue;
    const std::size_t A = static_cast<std::size_t>(a.width) * a.height;
    std::vector<double> colour(3 * a.face_count());
    for (double& c : colour) c = u01(rng);
    // The dilated map, as faces: every texel takes its nearest tile's colour (the dilation test
    // above shows dilate_atlas does that).
    std::vector<std::vector<double>> level{std::vector<double>(3 * A)};
    std::vector<int> w{a.width}, h{a.height};
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        double d = 0;
        const std::uint32_t f = brute_nearest(a, x, y, &d);
        for (int k = 0; k < 3; ++k) level[0][3 * (std::size_t(y) * a.width + x) + k] = colour[3 * f + k];
      }
    while (w.back() > 1 || h.back() > 1) {
      const int ws = w.back(), hs = h.back(), wn = std::max(1, ws / 2), hn = std::max(1, hs / 2);
      std::vector<double> next(3 * std::size_t(wn) * hn, 0.0);
      const std::vector<double>& src = level.back();
      for (int j = 0; j < hn; ++j)
        for (int i = 0; i < wn; ++i) {
          int count = 0;
          for (int yy = 2 * j; yy < std::min(2 * j + 2, hs); ++yy)
            for (int xx = 2 * i; xx < std::min(2 * i + 2, ws); ++xx, ++count)
              for (int k = 0; k < 3; ++k) next[3 * (std::size_t(j) * wn + i) + k] += src[3 * (std::size_t(yy) * ws + xx) + k];
          for (int k = 0; k < 3; ++k) next[3 * (std::size_t(j) * wn + i) + k] /= count;
        }
      level.push_back(std::move(next));
      w.push_back(wn), h.push_back(hn);
    }
    const int levels = int(level.size());
    std::vector<double> mixed(levels, 0.0);
    double samples = 0;
    const int step = std::max(1, a.leg / 32);  // the sample points of atlas_mip_safety (header)
    for (const TexelSample& s : texel_samples(a)) {
      if (!s.inside || s.x % step != 0 || s.y % step != 0) continue;
      samples += 1;
      const double px = s.x + 0.5, py = s.y + 0.5;
      for (int k = 0; k < levels; ++k) {
        const int jx = int(std::floor(px * w[k] / a.width - 0.5)), jy = int(std::floor(py * h[k] / a.height - 0.5));
        bool bad = false;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int tx = std::clamp(jx + dx, 0, w[k] - 1), ty = std::clamp(jy + dy, 0, h[k] - 1);
            for (int c = 0; c < 3; ++c) bad = bad || level[k][3 * (std::size_t(ty) * w[k] + tx) + c] != colour[3 * s.face + c];
          }
        mixed[k] += bad;
      }
    }
    const AtlasMipSafety m = atlas_mip_safety(a);
    ASSERT_EQ(int(m.mixed_fraction.size()), levels) << cfg.faces << " faces, gutter " << a.gutter;
    EXPECT_EQ(m.exact_levels, a.mip_exact_levels);
    for (int k = 0; k < levels; ++k) {
      EXPECT_DOUBLE_EQ(m.mixed_fraction[k], mixed[k] / samples) << "level " << k << ", " << cfg.faces << " faces, gutter " << a.gutter;
      if (k < m.exact_levels) {
        EXPECT_EQ(mixed[k], 0.0) << "exact level " << k << " mixes, gutter " << a.gutter;
      }
      if (k > 0) {
        EXPECT_GE(m.mixed_fraction[k], m.mixed_fraction[k - 1]) << "level " << k << ", gutter " << a.gutter;
      }
    }
    if (a.face_count() > 1) {
      EXPECT_EQ(m.mixed_fraction.back(), 1.0);  // one texel holds every tile
    }
  }
}

// The proof's bound (*) is not loose by a whole level: the first level it does not promise mixes
// somewhere, for the default gutters at several legs.
TEST(AtlasDilation, ExactLevelsAreTheMostThatHold) {
  for (const int texels : {128, 512, 2048, 8192}) {
    const AtlasLayout a = build_atlas_layout(8, texels);
    const AtlasMipSafety m = atlas_mip_safety(a);
    for (int k = 0; k < m.exact_levels; ++k) EXPECT_EQ(m.mixed_fraction[k], 0.0) << texels << " texels, level " << k;
    ASSERT_LT(m.exact_levels, int(m.mixed_fraction.size()));
    EXPECT_GT(m.mixed_fraction[m.exact_levels], 0.0) << texels << " texels, level " << m.exact_levels;
  }
}
