// Tests of lib/bake/atlas_layout (paper §4): the tile atlas of the coarse hull and the texels each
// tile owns. Every check is made against an independent computation from corners_texel (point to
// triangle distance, barycentrics by solving the 2×2 system), never against texel_samples itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bake/atlas_layout.h"

using namespace silclip;

namespace {

struct Config {
  std::size_t faces;
  int texels;
  int gutter;
};

// 500 × 512 is the paper's bunny; the others cover an odd face count, one face, legs that are not a
// power of two (T = 200 → 20, T = 8 → 4), and wider gutters.
const Config kConfigs[] = {{500, 512, 2}, {499, 512, 2}, {1, 512, 2}, {37, 200, 2},
                           {64, 128, 2},  {9, 8, 2},     {25, 300, 3}, {12, 512, 5}};

struct Tri {
  double x[3], y[3];
};

Tri tile(const AtlasLayout& a, std::size_t f) {
  Tri t;
  for (int k = 0; k < 3; ++k) {
    t.x[k] = a.corners_texel[6 * f + 2 * k];
    t.y[k] = a.corners_texel[6 * f + 2 * k + 1];
  }
  return t;
}

// Barycentrics of (px, py) in t, by Cramer's rule on the 2×2 system.
void barycentric(const Tri& t, double px, double py, double b[3]) {
  const double ax = t.x[1] - t.x[0], ay = t.y[1] - t.y[0], bx = t.x[2] - t.x[0], by = t.y[2] - t.y[0];
  const double det = ax * by - ay * bx;
  const double qx = px - t.x[0], qy = py - t.y[0];
  b[1] = (qx * by - qy * bx) / det;
  b[2] = (ax * qy - ay * qx) / det;
  b[0] = 1.0 - b[1] - b[2];
}

double point_segment(double px, double py, double ax, double ay, double bx, double by) {
  const double ex = bx - ax, ey = by - ay;
  const double s = std::clamp(((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
  return std::hypot(px - ax - s * ex, py - ay - s * ey);
}

double point_triangle(const Tri& t, double px, double py) {
  double b[3];
  barycentric(t, px, py, b);
  if (b[0] >= 0 && b[1] >= 0 && b[2] >= 0) return 0.0;
  double d = 1e300;
  for (int k = 0; k < 3; ++k)
    d = std::min(d, point_segment(px, py, t.x[k], t.y[k], t.x[(k + 1) % 3], t.y[(k + 1) % 3]));
  return d;
}

// Owner of every texel (−1: none); counts every claim so that a double claim is seen.
struct OwnerMap {
  int width, height;
  std::vector<std::int32_t> owner;
  std::vector<std::uint8_t> claims;
  std::vector<std::int32_t> sample;  // index into the samples
};

OwnerMap owner_map(const AtlasLayout& a, const std::vector<TexelSample>& samples) {
  OwnerMap m{a.width, a.height, std::vector<std::int32_t>(std::size_t(a.width) * a.height, -1),
             std::vector<std::uint8_t>(std::size_t(a.width) * a.height, 0),
             std::vector<std::int32_t>(std::size_t(a.width) * a.height, -1)};
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TexelSample& s = samples[i];
    EXPECT_LT(s.x, std::uint32_t(a.width));
    EXPECT_LT(s.y, std::uint32_t(a.height));
    if (s.x >= std::uint32_t(a.width) || s.y >= std::uint32_t(a.height)) continue;
    const std::size_t p = std::size_t(s.y) * a.width + s.x;
    m.owner[p] = std::int32_t(s.face);
    m.sample[p] = std::int32_t(i);
    if (m.claims[p] < 255) ++m.claims[p];
  }
  return m;
}

}  // namespace

TEST(AtlasLayout, LegIsRoundSqrtTwoT) {
  EXPECT_EQ(build_atlas_layout(500, 512).leg, 32);  // the paper's bunny
  EXPECT_EQ(build_atlas_layout(500, 128).leg, 16);
  EXPECT_EQ(build_atlas_layout(10, 8).leg, 4);
  EXPECT_EQ(build_atlas_layout(10, 200).leg, 20);
  EXPECT_EQ(build_atlas_layout(10, 300).leg, 24);  // sqrt(600) = 24.49
}

TEST(AtlasLayout, CellsHalvesAndCorners) {
  for (const Config& cfg : kConfigs) {
    const AtlasLayout a = build_atlas_layout(cfg.faces, cfg.texels, cfg.gutter);
    ASSERT_EQ(a.face_count(), cfg.faces);
    const int L = a.leg, g = a.gutter, d = a.diagonal_offset, P = L + d + 2 * g;
    EXPECT_GT(d * std::sqrt(2.0), 2.0 * g) << "the diagonal gap must exceed two gutters";
    EXPECT_EQ(a.grid_width(), a.columns * P);
    EXPECT_EQ(a.grid_height(), a.rows * P);
    // Padded for mipmaps to a multiple of 2^(K-1), by less than that.
    const int align = 1 << std::max(a.mip_exact_levels - 1, 0);
    EXPECT_EQ(a.width % align, 0);
    EXPECT_EQ(a.height % align, 0);
    EXPECT_LT(a.width - a.columns * P, align);
    EXPECT_LT(a.height - a.rows * P, align);
    EXPECT_GE(a.columns * a.rows * 2, int(cfg.faces));
    EXPECT_LT((a.columns * a.rows - a.columns) * 2, int(cfg.faces)) << "a whole row of cells is empty";
    ASSERT_EQ(a.cell_faces.size(), 2u * a.columns * a.rows);
    for (std::size_t f = 0; f < cfg.faces; ++f) {
      const std::uint32_t c = a.cell[2 * f], r = a.cell[2 * f + 1];
      EXPECT_EQ(a.half[f], f % 2);  // no order given: face f in slot f
      std::uint32_t hc = 0, hr = 0;
      atlas_hilbert_cell(f / 2, a.columns, a.rows, &hc, &hr);
      EXPECT_EQ(c, hc);
      EXPECT_EQ(r, hr);
      EXPECT_EQ(a.cell_faces[2 * (r * std::uint32_t(a.columns) + c) + a.half[f]], f);
      const Tri t = tile(a, f);
      // Right angle at corner 0, legs of L along the axes, counter-clockwise in (x, y).
      const double e1x = t.x[1] - t.x[0], e1y = t.y[1] - t.y[0], e2x = t.x[2] - t.x[0], e2y = t.y[2] - t.y[0];
      EXPECT_EQ(e1x * e2x + e1y * e2y, 0.0);
      EXPECT_EQ(std::hypot(e1x, e1y), L);
      EXPECT_EQ(std::hypot(e2x, e2y), L);
      EXPECT_GT(e1x * e2y - e1y * e2x, 0.0);
      // Inside its cell's square, with the gutter around it; half 0 holds the cell's (min x, min y) corner.
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(t.x[k], double(c) * P + g);
        EXPECT_LE(t.x[k], double(c) * P + g + L + d);
        EXPECT_GE(t.y[k], double(r) * P + g);
        EXPECT_LE(t.y[k], double(r) * P + g + L + d);
        EXPECT_FLOAT_EQ(a.corners_uv[6 * f + 2 * k], float(t.x[k] / a.width));
        EXPECT_FLOAT_EQ(a.corners_uv[6 * f + 2 * k + 1], float(t.y[k] / a.height));
        EXPECT_GE(a.corners_uv[6 * f + 2 * k], 0.0f);
        EXPECT_LE(a.corners_uv[6 * f + 2 * k + 1], 1.0f);
      }
      if (a.half[f] == 0) {
        EXPECT_EQ(t.x[0], double(c) * P + g);
        EXPECT_EQ(t.y[0], double(r) * P + g);
      } else {
        EXPECT_EQ(t.x[0], double(c) * P + g + L + d);
        EXPECT_EQ(t.y[0], double(r) * P + g + L + d);
      }
    }
  }
}

// Cells along the Hilbert curve: every cell index a distinct grid position; consecutive cells
// 4-neighbours on power-of-two grids and mostly otherwise; not row-major.
TEST(AtlasLayout, HilbertCellsAreDistinctAndMostlyNeighbours) {
  struct Grid {
    std::uint32_t columns, rows;
    double min_adjacent;  // the fraction of consecutive pairs that must be 4-neighbours
  };
  for (const Grid& g : {Grid{1, 1, 1.0}, Grid{2, 2, 1.0}, Grid{4, 4, 1.0}, Grid{8, 8, 1.0}, Grid{16, 16, 1.0},
                        Grid{5, 4, 0.8}, Grid{7, 7, 0.8}, Grid{12, 11, 0.8}, Grid{23, 22, 0.8}, Grid{3, 2, 0.6}}) {
    const std::uint32_t n = g.columns * g.rows;
    std::vector<int> seen(n, 0);
    std::uint32_t adjacent = 0, row_major = 0, pc = 0, pr = 0;
    for (std::uint32_t k = 0; k < n; ++k) {
      std::uint32_t c = 99, r = 99;
      atlas_hilbert_cell(k, g.columns, g.rows, &c, &r);
      ASSERT_LT(c, g.columns);
      ASSERT_LT(r, g.rows);
      ++seen[r * g.columns + c];
      row_major += c == k % g.columns && r == k / g.columns;
      if (k > 0) adjacent += (c > pc ? c - pc : pc - c) + (r > pr ? r - pr : pr - r) == 1;
      pc = c, pr = r;
    }
    for (std::uint32_t p = 0; p < n; ++p) EXPECT_EQ(seen[p], 1) << g.columns << " x " << g.rows << ", position " << p;
    if (n > 1) {
      EXPECT_GE(adjacent, g.min_adjacent * (n - 1)) << g.columns << " x " << g.rows;
    }
    if (n >= 4) {
      EXPECT_LT(row_major, n) << g.columns << " x " << g.rows << " is row-major";
    }
    if (g.min_adjacent == 1.0) {
      EXPECT_EQ(adjacent, n - 1) << g.columns << " x " << g.rows;
    }
  }
  std::uint32_t c = 0, r = 0;
  EXPECT_THROW(atlas_hilbert_cell(12, 4, 3, &c, &r), std::invalid_argument);
}

// A face order moves faces between slots, not the slots: face order[s] sits where face s sits
// without one, in the same half, and cell_faces says so.
TEST(AtlasLayout, FaceOrderPlacesEachFaceInItsSlot) {
  for (const Config& cfg : kConfigs) {
    std::vector<std::uint32_t> order(cfg.faces);
    for (std::size_t i = 0; i < cfg.faces; ++i) order[i] = static_cast<std::uint32_t>(cfg.faces - 1 - i);
    std::shuffle(order.begin(), order.end(), std::mt19937(static_cast<unsigned>(cfg.faces)));
    const AtlasLayout plain = build_atlas_layout(cfg.faces, cfg.texels, cfg.gutter);
    const AtlasLayout a = build_atlas_layout(cfg.faces, cfg.texels, cfg.gutter, &order);
    EXPECT_EQ(a.width, plain.width);
    EXPECT_EQ(a.height, plain.height);
    EXPECT_EQ(a.columns, plain.columns);
    EXPECT_EQ(a.rows, plain.rows);
    ASSERT_EQ(a.face_count(), cfg.faces);
    std::size_t moved = 0;
    for (std::size_t s = 0; s < cfg.faces; ++s) {
      const std::uint32_t f = order[s];
      EXPECT_EQ(a.half[f], plain.half[s]);
      EXPECT_EQ(a.cell[2 * f], plain.cell[2 * s]);
      EXPECT_EQ(a.cell[2 * f + 1], plain.cell[2 * s + 1]);
      for (int k = 0; k < 6; ++k) {
        EXPECT_EQ(a.corners_texel[6 * f + k], plain.corners_texel[6 * s + k]);
        EXPECT_EQ(a.corners_uv[6 * f + k], plain.corners_uv[6 * s + k]);
      }
      EXPECT_EQ(a.cell_faces[2 * (a.cell[2 * f + 1] * std::uint32_t(a.columns) + a.cell[2 * f]) + a.half[f]], f);
      moved += f != s;
    }
    if (cfg.faces > 2) {
      EXPECT_GT(moved, 0u);
    }
    // The grid positions no slot reaches are empty in both halves.
    std::size_t filled = 0;
    for (const std::uint32_t f : a.cell_faces) filled += f != kNoAtlasFace;
    EXPECT_EQ(filled, cfg.faces);
  }
}

TEST(AtlasLayout, FaceOrderThatIsNoPermutationIsRefusedInOneLine) {
  const std::vector<std::uint32_t> short_order{0, 1, 2}, repeated{0, 1, 2, 2}, beyond{0, 1, 2, 4};
  for (const auto* order : {&short_order, &repeated, &beyond}) {
    std::string what;
    try {
      build_atlas_layout(4, 128, 2, order);
    } catch (const std::invalid_argument& e) {
      what = e.what();
    }
    EXPECT_NE(what.find("permutation"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  const std::vector<std::uint32_t> fine{3, 0, 2, 1};
  EXPECT_NO_THROW(build_atlas_layout(4, 128, 2, &fine));
}

TEST(AtlasLayout, InsideTexelsNumberAboutHalfLegSquared) {
  for (const Config& cfg : kConfigs) {
    const AtlasLayout a = build_atlas_layout(cfg.faces, cfg.texels, cfg.gutter);
    const std::vector<TexelSample> samples = texel_samples(a);
    std::vector<int> inside(cfg.faces, 0);
    for (const TexelSample& s : samples) inside[s.face] += s.inside;
    const double L = a.leg;
    const double boundary = (2.0 + std::sqrt(2.0)) * L / 2.0;  // half a texel along the perimeter
    for (std::size_t f = 0; f < cfg.faces; ++f)
      EXPECT_LE(std::abs(inside[f] - L * L / 2.0), boundary) << "face " << f << " leg " << L;
  }
  // The bunny's tile: 32 × 32 / 2 = 512 texels, 528 with the 16 centres on the hypotenuse.
  const AtlasLayout a = build_atlas_layout(2, 512);
  int inside = 0;
  for (const TexelSample& s : texel_samples(a)) inside += (s.face == 0) * s.inside;
  EXPECT_EQ(inside, 32 * 33 / 2);
}

// The capacity reserved up front holds every texel: the vector never grows (a doubling would
// be the bake's largest allocation).
TEST(AtlasLayout, ReservedCapacityHoldsEveryTexel) {
  for (const Config& cfg : kConfigs) {
    const AtlasLayout a = build_atlas_layout(cfg.faces, cfg.texels, cfg.gutter);
    const std::vector<TexelSample> s = texel_samples(a);
    EXPECT_LE(s.size(), texel_sample_capacity(a)) << cfg.faces << " faces, T " << cfg.texels;
    EXPECT_EQ(s.capacity(), texel_sample_capacity(a)) << cfg.faces << " faces, T " << cfg.texels;
  }
  for (const int texels : {2048, 8192, 120000}) {
    const AtlasLayout a = build_atlas_layout(3, texels);
    EXPECT_LE(texel_samples(a).size(), texel_sample_capacity(a)) << texels;
  }
}

TEST(AtlasLayout, NoTexelClaimedTwice) {
  for (const Config& cfg : kConfigs) {
    const AtlasLayout a = build_atlas_layout(cfg.faces, cfg.texels, cfg.gutter);
    const std::vector<TexelSample> samples = texel_samples(a);
    const OwnerMap m = owner_map(a, samples);
    std::size_t twice = 0;
    for (std::uint8_t c : m.claims) twice += c > 1;
    EXPECT_EQ(twice, 0u) << cfg.faces << " faces, T " << cfg.texels << ", gutter " << cfg.gutter;
  }
}

// Every texel whose centre is in the tile, or within `gutter` of it, is present for that face with
// the right inside flag; no other texel is; and its barycentrics give back its centre.
TEST(AtlasLayout, EveryTexelOfEveryTilePresentWithBarycentrics) {
  for (const Config& cfg : kConfigs) {
    const AtlasLayout a = build_atlas_layout(cfg.faces, cfg.texels, cfg.gutter);
    const std::vector<TexelSample> samples = texel_samples(a);
    const OwnerMap m = owner_map(a, samples);
    double worst = 0.0;
    std::size_t expected = 0;
    for (std::size_t f = 0; f < cfg.faces; ++f) {
      const Tri t = tile(a, f);
      const int x0 = int(std::floor(*std::min_element(t.x, t.x + 3))) - a.gutter - 2;
      const int x1 = int(std::ceil(*std::max_element(t.x, t.x + 3))) + a.gutter + 2;
      const int y0 = int(std::floor(*std::min_element(t.y, t.y + 3))) - a.gutter - 2;
      const int y1 = int(std::ceil(*std::max_element(t.y, t.y + 3))) + a.gutter + 2;
      for (int y = std::max(0, y0); y <= std::min(a.height - 1, y1); ++y)
        for (int x = std::max(0, x0); x <= std::min(a.width - 1, x1); ++x) {
          const double dist = point_triangle(t, x + 0.5, y + 0.5);
          const std::size_t p = std::size_t(y) * a.width + x;
          if (dist > a.gutter) {
            EXPECT_NE(m.owner[p], std::int32_t(f)) << "face " << f << " claims far texel " << x << "," << y;
            continue;
          }
          ++expected;
          ASSERT_EQ(m.owner[p], std::int32_t(f)) << "face " << f << " lacks texel " << x << "," << y
                                                 << " at distance " << dist;
          const TexelSample& s = samples[std::size_t(m.sample[p])];
          EXPECT_EQ(s.inside, dist == 0.0 ? 1 : 0) << "texel " << x << "," << y;
          double b[3];
          barycentric(t, x + 0.5, y + 0.5, b);
          double cx = 0, cy = 0;
          for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(s.b[k], b[k], 1e-6);
            cx += double(s.b[k]) * t.x[k];
            cy += double(s.b[k]) * t.y[k];
          }
          EXPECT_NEAR(double(s.b[0]) + s.b[1] + s.b[2], 1.0, 1e-6);
          worst = std::max({worst, std::abs(cx - (x + 0.5)), std::abs(cy - (y + 0.5))});
          if (!s.inside) {
            EXPECT_LT(std::min({s.b[0], s.b[1], s.b[2]}), 0.0f) << "gutter texel not extrapolated";
          }
        }
    }
    EXPECT_LE(worst, 1e-4) << "barycentrics do not reproduce the texel centres";
    EXPECT_EQ(samples.size(), expected) << "texels outside every tile's reach";
  }
}

// The key property: a bilinear lookup anywhere in a tile, corners included, reads only texels of
// that face (inside or gutter).
TEST(AtlasLayout, BilinearLookupReadsOnlyItsOwnTile) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (const Config& cfg : kConfigs) {
    if (cfg.gutter < 2) continue;  // the guarantee needs gutter >= 2 (header)
    const AtlasLayout a = build_atlas_layout(cfg.faces, cfg.texels, cfg.gutter);
    const std::vector<TexelSample> samples = texel_samples(a);
    const OwnerMap m = owner_map(a, samples);
    std::size_t bad = 0;
    // Face f's lookup at texel position (X, Y) reads texels floor(X − 0.5) and +1, the same in Y.
    auto check_texel = [&](std::size_t f, double X, double Y) {
      const int i = int(std::floor(X - 0.5)), j = int(std::floor(Y - 0.5));
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
          const int x = i + di, y = j + dj;
          const bool ok = x >= 0 && y >= 0 && x < a.width && y < a.height &&
                          m.owner[std::size_t(y) * a.width + x] == std::int32_t(f);
          if (!ok && ++bad < 10)
            ADD_FAILURE() << "face " << f << " at texel position " << X << "," << Y << " reads texel " << x
                          << "," << y;
        }
    };
    // At uv: floor(u·W − 0.5) and +1, the same in v, as GL_LINEAR does.
    auto check_uv = [&](std::size_t f, double u, double v) { check_texel(f, u * a.width, v * a.height); };
    for (std::size_t f = 0; f < cfg.faces; ++f) {
      const float* uv = &a.corners_uv[6 * f];
      for (int k = 0; k < 3; ++k) check_uv(f, uv[2 * k], uv[2 * k + 1]);
      for (int n = 0; n < 200; ++n) {
        double b1 = uni(rng), b2 = uni(rng);
        if (b1 + b2 > 1.0) b1 = 1.0 - b1, b2 = 1.0 - b2;
        if (n < 20) b2 = 1.0 - b1 - 1e-7;  // hug the hypotenuse, next to the other tile of the cell
        const double b0 = 1.0 - b1 - b2;
        check_uv(f, b0 * uv[0] + b1 * uv[2] + b2 * uv[4], b0 * uv[1] + b1 * uv[3] + b2 * uv[5]);
      }
    }
    // The worst points: a lookup exactly at a texel centre (x+0.5, y+0.5) on the hypotenuse reads
    // texel (x+1, y+1), whose centre is √2 from the tile. Every inside centre, in exact texel units.
    for (const TexelSample& s : samples)
      if (s.inside) check_texel(s.face, s.x + 0.5, s.y + 0.5);
    EXPECT_EQ(bad, 0u);
  }
}

TEST(AtlasLayout, ImageCloseToSquareAndNotWasteful) {
  const AtlasLayout a = build_atlas_layout(500, 512);
  const double tile_area = 500.0 * a.leg * a.leg / 2.0;
  const double image_area = double(a.width) * a.height;
  EXPECT_GT(tile_area / image_area, 0.5) << a.width << " x " << a.height;
  EXPECT_LE(double(std::max(a.width, a.height)) / std::min(a.width, a.height), 1.1);
  for (std::size_t faces : {1, 2, 3, 7, 50, 333, 1000, 5001}) {
    const AtlasLayout b = build_atlas_layout(faces, 128);
    const double aspect = double(std::max(b.width, b.height)) / std::min(b.width, b.height);
    EXPECT_LE(aspect, faces < 8 ? 2.0 : 1.35) << faces << " faces: " << b.width << " x " << b.height;
  }
}

TEST(AtlasLayout, JsonParsesAndHasEveryFace) {
  const AtlasLayout a = build_atlas_layout(37, 200);
  const nlohmann::json j = nlohmann::json::parse(atlas_layout_json(a));
  EXPECT_EQ(j.at("width").get<int>(), a.width);
  EXPECT_EQ(j.at("height").get<int>(), a.height);
  EXPECT_EQ(j.at("leg").get<int>(), a.leg);
  EXPECT_EQ(j.at("gutter").get<int>(), a.gutter);
  ASSERT_EQ(j.at("faces").size(), 37u);
  for (std::size_t f = 0; f < 37; ++f) {
    const nlohmann::json& face = j["faces"][f];
    EXPECT_EQ(face.at("cell")[0].get<std::uint32_t>(), a.cell[2 * f]);
    EXPECT_EQ(face.at("cell")[1].get<std::uint32_t>(), a.cell[2 * f + 1]);
    EXPECT_EQ(face.at("half").get<int>(), a.half[f]);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 2; ++c) {
        EXPECT_EQ(face.at("corners_texel")[k][c].get<float>(), a.corners_texel[6 * f + 2 * k + c]);
        EXPECT_EQ(face.at("corners_uv")[k][c].get<float>(), a.corners_uv[6 * f + 2 * k + c]);
      }
  }
}

// The default gutter rule (header): the smallest g for which (*) makes K = max(1, floor(log2(L/16)))
// levels exact; (*) itself, 1.5·2^k < g/√2 + 0.5, checked against its closed-form thresholds.
TEST(AtlasLayout, DefaultGutterFollowsTheLeg) {
  EXPECT_EQ(exact_mip_levels_for_gutter(0), 0);
  EXPECT_EQ(exact_mip_levels_for_gutter(1), 0);
  const int first_gutter[] = {2, 4, 8, 17, 34, 68};  // ceil-ish of √2·(1.5·2^(K−1) − 0.5)
  for (int K = 1; K <= 6; ++K) {
    EXPECT_EQ(exact_mip_levels_for_gutter(first_gutter[K - 1]), K);
    EXPECT_EQ(exact_mip_levels_for_gutter(first_gutter[K - 1] - 1), K - 1);
    EXPECT_LT(std::sqrt(2.0) * (1.5 * (1 << (K - 1)) - 0.5), first_gutter[K - 1]);
    EXPECT_GT(std::sqrt(2.0) * (1.5 * (1 << (K - 1)) - 0.5), first_gutter[K - 1] - 1);
  }
  EXPECT_EQ(auto_gutter(16), 2);
  EXPECT_EQ(auto_gutter(63), 2);
  EXPECT_EQ(auto_gutter(64), 4);
  EXPECT_EQ(auto_gutter(128), 8);
  EXPECT_EQ(auto_gutter(255), 8);
  EXPECT_EQ(auto_gutter(256), 17);
  EXPECT_EQ(auto_gutter(512), 34);
  // The default is that rule; an explicit gutter is kept.
  EXPECT_EQ(build_atlas_layout(10, 512).gutter, 2);
  EXPECT_EQ(build_atlas_layout(10, 8192).gutter, 8);
  EXPECT_EQ(build_atlas_layout(10, 8192).mip_exact_levels, 3);
  EXPECT_EQ(build_atlas_layout(10, 8192, 2).gutter, 2);
  EXPECT_EQ(build_atlas_layout(10, 8192, 2).mip_exact_levels, 1);
  // Never more exact levels than the pyramid has (one tile of legs 4 with a gutter of 68).
  const AtlasLayout tiny = build_atlas_layout(1, 8, 68);
  int levels = 1;
  while ((std::max(tiny.width, tiny.height) >> levels) > 0) ++levels;
  EXPECT_EQ(tiny.mip_exact_levels, std::min(6, levels));
}

TEST(AtlasLayout, BadInputThrows) {
  auto one_line = [](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_FALSE(what.empty());
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      return true;
    }
    return false;
  };
  EXPECT_TRUE(one_line([] { build_atlas_layout(0, 512); }));
  EXPECT_TRUE(one_line([] { build_atlas_layout(10, 7); }));
  EXPECT_TRUE(one_line([] { build_atlas_layout(10, -512); }));
  EXPECT_TRUE(one_line([] { build_atlas_layout(10, 512, -2); }));
  EXPECT_TRUE(one_line([] { build_atlas_layout(10, 1 << 30); }));             // one tile too wide
  EXPECT_TRUE(one_line([] { build_atlas_layout(std::size_t(1) << 40, 8); }));  // far too many faces
  EXPECT_TRUE(one_line([] { build_atlas_layout(400000, 512); }));           // 200000 cells of 39
  EXPECT_TRUE(one_line([] { build_atlas_layout(10, 512, 1 << 29); }));        // gutter too wide
  // The largest that fits: 16384 / 39 = 420 columns and rows.
  EXPECT_NO_THROW(build_atlas_layout(2 * 420 * 420, 512));
  EXPECT_FALSE(one_line([] { build_atlas_layout(10, 8, 0); }));
  EXPECT_TRUE(one_line([] { texel_samples(AtlasLayout{0, 0, 4, 2, 1, 1, 1, {1.0f}, {}, {0, 0}, {0}, 1, {}}); }));
  AtlasLayout no_leg = build_atlas_layout(2, 8);
  no_leg.leg = 0;
  EXPECT_TRUE(one_line([&] { texel_samples(no_leg); }));
}
