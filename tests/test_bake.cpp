// Tests of bake/bake_maps (paper §4): normals of a baked sphere against the analytic ones, every
// texel of every tile and its gutter written, the colour map against the texture, normal
// shooting against closest point on the shared models, and `silclip bake` as a user meets it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "bake/atlas_dilation.h"
#include "bake/atlas_face_order.h"
#include "bake/bake_maps.h"
#include "hull/progressive_hull.h"
#include "io/image_io.h"
#include "mesh/builtin_models.h"
#include "mesh/load_mesh.h"
#include "test_support.h"

using namespace silclip;

namespace {

// The outer hull of `faces` faces of the icosphere of `level`, and the maps baked from the sphere
// onto it at `texels` texels per face.
struct SphereBake {
  RawMesh coarse;
  BakeResult r;
};
SphereBake bake_sphere(int level, std::size_t faces, int texels) {
  const RawMesh fine = make_icosphere(level);
  SphereBake b;
  b.coarse = outer_hull_mesh(fine, faces);
  BakeOptions o;
  o.texels_per_face = texels;
  b.r = bake_maps(fine, b.coarse, o);
  return b;
}

}  // namespace

// The bake's atlas places the hull's faces in atlas_face_order, the same for every caller of
// BakeResult::layout (the commands, the export, the window).
TEST(BakeMaps, TheAtlasPlacesTheHullsFacesAlongTheHilbertOrder) {
  const SphereBake b = bake_sphere(3, 120, 32);
  const std::vector<std::uint32_t> order = atlas_face_order(b.coarse);
  const AtlasLayout expect = build_atlas_layout(b.coarse.face_count(), 32, kAutoGutter, &order);
  EXPECT_EQ(b.r.layout.cell, expect.cell);
  EXPECT_EQ(b.r.layout.half, expect.half);
  EXPECT_EQ(b.r.layout.corners_texel, expect.corners_texel);
  EXPECT_EQ(b.r.layout.cell_faces, expect.cell_faces);
  EXPECT_NE(b.r.layout.cell, build_atlas_layout(b.coarse.face_count(), 32).cell) << "the order changed nothing";
}

TEST(BakeMaps, SphereNormalsWithinTwoDegreesOfTheAnalyticOnes) {
  const SphereBake b = bake_sphere(5, 200, 128);
  const RawMesh& coarse = b.coarse;
  const BakeResult& r = b.r;
  ASSERT_GT(r.inside_texels, 100u * coarse.face_count() / 2);
  EXPECT_EQ(r.fallback_texels, 0u);
  // Every texel a tile or its gutter claims is written; the normal is the sphere's at the hit,
  // whose direction from the centre is the analytic normal.
  const std::vector<TexelSample> s = texel_samples(r.layout);
  double worst = 0;
  for (const TexelSample& t : s) {
    const std::size_t p = static_cast<std::size_t>(t.y) * r.layout.width + t.x;
    ASSERT_EQ(r.normal_map[4 * p + 3], 255) << "texel " << t.x << "," << t.y << " of face " << t.face << " unwritten";
    if (!t.inside) continue;
    // The analytic normal of the unit sphere at the sample is its direction from the centre.
    const float* n = &r.normals[3 * p];
    const float* c = &r.positions[3 * p];
    const double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const double cosang = (n[0] * c[0] + n[1] * c[1] + n[2] * c[2]) / len;
    worst = std::max(worst, std::acos(std::min(1.0, cosang)) * 180 / M_PI);
  }
  EXPECT_LT(worst, 2.0);
  std::printf("[ figure ] sphere bake: worst normal error %.3f degrees over %zu inside texels\n", worst, r.inside_texels);
}

TEST(BakeMaps, BilinearLookupsInsideATileReadWrittenTexelsOnly) {
  const SphereBake b = bake_sphere(4, 100, 64);
  const RawMesh& coarse = b.coarse;
  const BakeResult& r = b.r;
  std::mt19937 gen(4);
  std::uniform_real_distribution<double> u(0, 1);
  const int W = r.layout.width, H = r.layout.height;
  for (std::size_t f = 0; f < coarse.face_count(); ++f)
    for (int i = 0; i < 20; ++i) {
      double a = u(gen), b = u(gen);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const float* uv = &r.layout.corners_uv[6 * f];
      const double s = (1 - a - b) * uv[0] + a * uv[2] + b * uv[4], t = (1 - a - b) * uv[1] + a * uv[3] + b * uv[5];
      const int x0 = static_cast<int>(std::floor(s * W - 0.5)), y0 = static_cast<int>(std::floor(t * H - 0.5));
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int x = std::clamp(x0 + dx, 0, W - 1), y = std::clamp(y0 + dy, 0, H - 1);
          // The debug map is not dilated: alpha 255 exactly where the bake wrote.
          ASSERT_EQ(r.debug_map[4 * (static_cast<std::size_t>(y) * W + x) + 3], 255) << "face " << f;
        }
    }
}

// The normal and colour maps are dilated: no texel is left unwritten, owned texels keep the
// normal the bake found, and every other texel holds a value of an owned texel of its nearest tile.
TEST(BakeMaps, DilatedMapsHaveNoUnwrittenTexel) {
  const RawMesh fine = make_icosphere(3);
  RawMesh coloured = fine;
  coloured.colors.resize(4 * fine.vertex_count());
  for (std::size_t v = 0; v < fine.vertex_count(); ++v)
    for (int k = 0; k < 4; ++k) coloured.colors[4 * v + k] = k == 3 ? 1.0f : 0.5f + 0.5f * float(fine.positions[3 * v + k]);
  const RawMesh coarse = outer_hull_mesh(fine, 41);  // odd: the last cell has one tile
  BakeOptions o;
  o.texels_per_face = 200;
  o.gutter = 3;
  const BakeResult r = bake_maps(coloured, coarse, o);
  ASSERT_FALSE(r.color_map.empty());
  const AtlasLayout& a = r.layout;
  const std::size_t A = static_cast<std::size_t>(a.width) * a.height;
  std::vector<std::set<std::uint64_t>> values(a.face_count());  // rgb of normal and colour, per face
  auto key = [&](std::size_t p) {
    std::uint64_t k = 0;
    for (int c = 0; c < 3; ++c) k = k << 8 | r.normal_map[4 * p + c];
    for (int c = 0; c < 3; ++c) k = k << 8 | r.color_map[4 * p + c];
    return k;
  };
  std::vector<std::uint8_t> owned(A, 0);
  for (const TexelSample& s : texel_samples(a)) {
    const std::size_t p = std::size_t(s.y) * a.width + s.x;
    owned[p] = 1;
    values[s.face].insert(key(p));
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(r.normal_map[4 * p + k], std::lround(std::clamp(0.5 * r.normals[3 * p + k] + 0.5, 0.0, 1.0) * 255.0));
  }
  std::size_t unwritten = 0, foreign = 0, filled = 0;
  for (std::size_t p = 0; p < A; ++p) {
    unwritten += r.normal_map[4 * p + 3] != 255 || r.color_map[4 * p + 3] != 255;
    if (owned[p]) continue;
    ++filled;
    const std::uint32_t f = atlas_nearest_tile(a, int(p % a.width), int(p / a.width));
    foreign += values[f].count(key(p)) == 0;
  }
  EXPECT_GT(filled, A / 20);
  EXPECT_EQ(unwritten, 0u);
  EXPECT_EQ(foreign, 0u);
}

// The paper's claim (§4, Figures 4 and 5): in concave regions the closest point jumps where
// normal shooting does not. On the bunny at 500 faces it holds (~3x fewer). On fandisk it does
// not hold with silclip's hulls: at 500 faces the hull is within 0.4 % of the volume, so the
// closest point is nearly the identity, while at the sharp convex creases a normal line can
// pass the crease by; the figures are reported (docs/benchmarks.md, Baking), not asserted.
TEST(BakeMaps, NormalShootingHasFewerDiscontinuitiesThanClosestPointOnTheBunny) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  SILCLIP_REQUIRE_SHARED(fandisk, "fandisk.obj");
  LoadOptions lo;
  lo.close_holes = lo.require_closed = true;
  for (const std::string& path : {bunny, fandisk}) {
    const RawMesh m = load_mesh(path, lo).mesh;
    const RawMesh coarse = outer_hull_mesh(m, 500);
    BakeOptions o;
    o.texels_per_face = 128;
    const BakeResult shot = bake_maps(m, coarse, o);
    o.sampler = BakeSampler::ClosestPoint;
    const BakeResult closest = bake_maps(m, coarse, o);
    if (path == bunny) {
      EXPECT_LT(3 * shot.discontinuities, 2 * closest.discontinuities) << path;
    }
    std::printf("[ figure ] %s at 500 faces: discontinuities normal shooting %zu, closest point %zu; fallback %.4f\n",
                path.c_str(), shot.discontinuities, closest.discontinuities, shot.fallback_fraction);
  }
}

TEST(BakeMaps, SpotColourMapReproducesItsTexture) {
  SILCLIP_REQUIRE_SHARED(spot, "spot/spot_triangulated.obj");
  SILCLIP_REQUIRE_SHARED(tex, "spot/spot_texture.png");
  LoadOptions lo;
  lo.require_closed = true;
  const RawMesh m = load_mesh(spot, lo).mesh;
  const RawMesh coarse = outer_hull_mesh(m, 500);
  const ImageRGBA8 img = read_image_rgba8(tex);
  BakeOptions o;
  o.texels_per_face = 256;
  o.texture = &img.pixels;
  o.texture_width = img.width;
  o.texture_height = img.height;
  const BakeResult shot = bake_maps(m, coarse, o);
  ASSERT_FALSE(shot.color_map.empty());
  // Against the colour the closest-point sampler finds for the same texel: the two agree except
  // where closest point jumps across a concavity.
  o.sampler = BakeSampler::ClosestPoint;
  const BakeResult closest = bake_maps(m, coarse, o);
  double err = 0;
  std::size_t n = 0;
  for (const TexelSample& t : texel_samples(shot.layout)) {
    if (!t.inside) continue;
    const std::size_t p = 4 * (static_cast<std::size_t>(t.y) * shot.layout.width + t.x);
    for (int k = 0; k < 3; ++k) err += std::abs(shot.color_map[p + k] - closest.color_map[p + k]) / 255.0;
    n += 3;
  }
  const double mean = err / static_cast<double>(n);
  EXPECT_LT(mean, 0.05);
  std::printf("[ figure ] spot colour map: mean |normal shooting - closest point| = %.4f per channel\n", mean);
  // And it is the texture's colours, not a constant: the written texels span the texture's
  // range of greens (spot is cream with dark patches).
  int map_lo = 255, map_hi = 0, tex_lo = 255, tex_hi = 0;
  for (std::size_t i = 0; i < shot.color_map.size(); i += 4)
    if (shot.color_map[i + 3]) map_lo = std::min<int>(map_lo, shot.color_map[i + 1]), map_hi = std::max<int>(map_hi, shot.color_map[i + 1]);
  for (std::size_t i = 0; i < img.pixels.size(); i += 4)
    tex_lo = std::min<int>(tex_lo, img.pixels[i + 1]), tex_hi = std::max<int>(tex_hi, img.pixels[i + 1]);
  std::printf("[ figure ] spot colour map green range %d..%d, texture %d..%d\n", map_lo, map_hi, tex_lo, tex_hi);
  EXPECT_GT(map_hi - map_lo, (tex_hi - tex_lo) / 2);
}

// The estimate follows the allocations (bake_maps.h, Memory): more texels, a colour map, a larger
// original all cost more; the maps' stage dominates large atlases (36 bytes an image texel
// without colour, 40 with, plus 36 a texel owned).
TEST(BakePeakBytes, GrowsWithTheAtlasTheColourMapAndTheOriginal) {
  std::uint64_t last = 0;
  for (const int texels : {128, 512, 2048, 8192, 32768}) {
    const AtlasLayout a = build_atlas_layout(500, texels);
    const std::uint64_t b = bake_peak_bytes(a, false, 100000);
    EXPECT_GT(b, last) << texels;
    last = b;
    EXPECT_GT(bake_peak_bytes(a, true, 0), bake_peak_bytes(a, false, 0));  // the maps' stage
    EXPECT_GT(bake_peak_bytes(a, false, 10000000), b);
    const double A = double(a.width) * a.height, n = double(texel_sample_capacity(a));
    EXPECT_GE(double(bake_peak_bytes(a, true, 0)), 40.0 * A + 36.0 * n);
    EXPECT_LE(double(bake_peak_bytes(a, true, 0)), 40.0 * A + 36.0 * n + double(kBakeBaseBytes) + 1.0);
  }
  // The limit refuses what the side limit allows: a 16384-wide atlas would need far more.
  EXPECT_GT(bake_peak_bytes(build_atlas_layout(2 * 420 * 420, 512), true, 0), kMaxBakeBytes);
}

TEST(CliBake, WritesTheMapsAndLayout) {
  const std::string dir = silclip_test::temp_dir("cli_bake");
  const auto r = silclip_test::run_silclip("bake builtin:sphere --faces 100 --texels 64 -o " + dir + "/maps --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"time_s", "rays", "rays_per_s", "fallback_fraction", "discontinuities", "width", "height",
                        "gutter", "mip_exact_levels", "mip_mixed_fraction", "peak_estimate_mb"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["gutter"].get<int>(), 2);  // the default for legs of 11 texels
  EXPECT_EQ(j["mip_exact_levels"].get<int>(), 1);
  EXPECT_EQ(j["mip_mixed_fraction"][0].get<double>(), 0.0);
  // The estimate is an upper bound of what the bake holds, and not far above it.
  EXPECT_GT(j["peak_estimate_mb"].get<double>(), 0.0);
  const auto g8 = silclip_test::run_silclip("bake builtin:sphere --faces 100 --texels 64 --gutter 8 -o " + dir + "/g8 --json");
  ASSERT_EQ(g8.exit_code, 0) << g8.err;
  const auto j8 = nlohmann::json::parse(g8.out);
  EXPECT_EQ(j8["gutter"].get<int>(), 8);
  EXPECT_EQ(j8["mip_exact_levels"].get<int>(), 3);
  EXPECT_GT(j8["width"].get<int>(), j["width"].get<int>());
  for (const char* f : {"normal.png", "debug.png", "layout.json", "coarse.obj"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/maps/" + f)) << f;
  const ImageRGBA8 n = read_image_rgba8(dir + "/maps/normal.png");
  EXPECT_EQ(n.width, j["width"].get<int>());
  EXPECT_EQ(n.height, j["height"].get<int>());
}

TEST(CliBake, BadUsage) {
  const std::string dir = silclip_test::temp_dir("cli_bake_bad");
  silclip_test::write_file(dir, "afile", "not a folder\n");
  const std::vector<std::uint8_t> grey(16, 128);
  write_image_rgba8(dir + "/grey.png", 2, 2, grey.data());
  const std::vector<silclip_test::UsageCase> cases = {
      {"bake builtin:sphere -o " + dir + "/m", "--faces"},
      {"bake builtin:sphere --faces 100", "-o DIR"},
      {"bake builtin:sphere --faces 100 --sampler ray -o " + dir + "/m", "normal or closest"},
      {"bake builtin:sphere --faces 100 --sampler closest --max-distance 0.1 -o " + dir + "/m", "has none"},
      // Found before the hull: /proc takes no new file, whatever access() tells root.
      {"bake builtin:sphere --faces 100 -o /proc/silclip-test-m", "cannot write in /proc ("},
      {"bake builtin:sphere --faces 100 -o ''", "-o needs a folder name"},
      {"bake builtin:sphere --faces 100 --texels 2 -o " + dir + "/m", "--texels"},
      {"bake builtin:sphere --faces 100 -o " + dir + "/missing/m", "does not exist"},
      {"bake builtin:sphere --faces 100 --texture " + dir + "/none.png -o " + dir + "/m", "none.png"},
      {"bake builtin:sphere --faces 100 -o " + dir + "/afile/m", "is a file, not a folder"},
      // A folder that cannot be made (/sys refuses, whoever runs the test).
      {"bake builtin:sphere --faces 100 -o /sys/silclip-test-m", "/sys"},
      // Refused before the hull: a 13472 x 11776 atlas (gutter 68), whose bake would hold about 10 GiB.
      {"bake builtin:sphere --faces 100 --texels 1048576 -o " + dir + "/m", "over the limit of 8 GiB"},
      // Wider than the largest atlas: the one size limit, named.
      {"bake builtin:sphere --faces 5000 --texels 120000 -o " + dir + "/m", "over the largest side of 16384 texels"},
      {"bake builtin:sphere --faces 100 --gutter -3 -o " + dir + "/m", "--gutter"},
      {"bake builtin:sphere --faces 100 --gutter wide -o " + dir + "/m", "--gutter"},
      // A texture for a model without texture coordinates cannot be used: said, not ignored.
      {"bake builtin:sphere --faces 100 --texture " + dir + "/grey.png -o " + dir + "/m", "no texture coordinates"},
      // Two bad inputs: the options are reported before the folder, as they always were.
      {"bake builtin:sphere --faces 100 --sampler ray -o " + dir + "/missing/m", "normal or closest"},
  };
  silclip_test::expect_one_line_errors(cases);
  EXPECT_FALSE(std::filesystem::exists(dir + "/m"));
  // A folder where one of the files should go: refused before the bake, and none of the files
  // is written (the maps, layout and hull are one AtomicFileSet: all are staged before any is
  // renamed into place).
  std::filesystem::create_directories(dir + "/old/layout.json");
  const auto r = silclip_test::run_silclip("bake builtin:sphere --faces 100 -o " + dir + "/old");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("layout.json is a folder"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/old/normal.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/old/debug.png"));
  // A bake without a colour map into a folder that holds an older one removes it: a color.png
  // beside a layout it does not belong to would be read with the wrong atlas.
  std::filesystem::create_directories(dir + "/stale");
  silclip_test::write_file(dir, "stale/color.png", "an older bake's");
  const auto again = silclip_test::run_silclip("bake builtin:sphere --faces 100 -o " + dir + "/stale");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/stale/normal.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/stale/color.png"));
}
