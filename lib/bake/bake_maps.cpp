// silclip — baking normal and colour maps over the atlas (see bake_maps.h).
#include "bake/bake_maps.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bake/original_sampler.h"
#include "core/input_error.h"
#include "mesh/vertex_normals.h"

namespace silclip {

namespace {

std::uint8_t unorm8(double x) { return static_cast<std::uint8_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); }

// Bilinear lookup with wrapping; (s, t) texture coordinates, t = 0 at the image's bottom row
// (the OBJ convention).
void sample_texture(const std::vector<std::uint8_t>& img, int w, int h, double s, double t, double rgba[4]) {
  const double x = (s - std::floor(s)) * w - 0.5, y = (1.0 - (t - std::floor(t))) * h - 0.5;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  for (int k = 0; k < 4; ++k) rgba[k] = 0;
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const int xi = ((x0 + dx) % w + w) % w, yi = ((y0 + dy) % h + h) % h;
      const double wgt = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
      const std::uint8_t* p = &img[4 * (static_cast<std::size_t>(yi) * w + xi)];
      for (int k = 0; k < 4; ++k) rgba[k] += wgt * p[k] / 255.0;
    }
}

}  // namespace

BakeResult bake_maps(const RawMesh& original, const RawMesh& coarse, const BakeOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(opt.max_distance > 0) || !std::isfinite(opt.max_distance))
    throw InputError("bake: the distance limit must be a positive number");
  BakeResult r;
  try {
    r.layout = build_atlas_layout(coarse.face_count(), opt.texels_per_face, opt.gutter);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("bake: ") + e.what());
  }
  const AtlasLayout& L = r.layout;
  const std::vector<TexelSample> samples = texel_samples(L);
  const std::size_t n = samples.size();
  r.texels = n;

  // The coarse surface at every texel: position and interpolated (area-weighted) vertex normal,
  // extrapolated over the gutter from the same face.
  std::vector<float> coarse_normals(3 * coarse.vertex_count());
  area_weighted_vertex_normals(coarse.positions.data(), coarse.vertex_count(), coarse.triangles.data(),
                               coarse.face_count(), coarse_normals.data());
  std::vector<float> points(3 * n), dirs(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 65536 == 0) throw_if_cancelled(opt.cancel);  // a background bake may run at a low priority
    const TexelSample& s = samples[i];
    for (int k = 0; k < 3; ++k) {
      double p = 0, d = 0;
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t v = coarse.triangles[3 * s.face + c];
        p += s.b[c] * coarse.positions[3 * v + k];
        d += s.b[c] * coarse_normals[3 * v + k];
      }
      points[3 * i + k] = static_cast<float>(p);
      dirs[3 * i + k] = static_cast<float>(d);
    }
  }

  auto report_progress = [&opt](double f) {
    if (opt.progress) opt.progress(f);
  };
  throw_if_cancelled(opt.cancel);
  report_progress(0.15);
  const auto t_sample = std::chrono::steady_clock::now();
  OriginalSampler sampler(original);
  throw_if_cancelled(opt.cancel);
  report_progress(0.25);
  std::vector<SampleHit> hits(n);
  if (opt.sampler == BakeSampler::NormalShooting) {
    sampler.shoot(points.data(), dirs.data(), n, static_cast<float>(opt.max_distance * sampler.bounding_diagonal()),
                  hits.data(), opt.cancel);
    r.rays = 2 * n;
  } else {
    sampler.closest(points.data(), n, hits.data(), opt.cancel);
  }
  r.sample_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_sample).count();
  report_progress(0.85);

  // The original's attributes at each sample.
  std::vector<float> orig_normals(3 * original.vertex_count());
  area_weighted_vertex_normals(original.positions.data(), original.vertex_count(), original.triangles.data(),
                               original.face_count(), orig_normals.data());
  const bool has_texture = opt.texture && !opt.texture->empty() && original.has_texcoords() && opt.texture_width > 0 &&
                           opt.texture_height > 0;
  const bool has_color = original.has_colors() || has_texture;
  const std::size_t W = static_cast<std::size_t>(L.width), H = static_cast<std::size_t>(L.height);
  r.normal_map.assign(4 * W * H, 0);
  r.debug_map.assign(4 * W * H, 0);
  r.normals.assign(3 * W * H, 0.0f);
  if (has_color) r.color_map.assign(4 * W * H, 0);
  r.positions.assign(3 * W * H, 0.0f);
  std::vector<float>& hit_pos = r.positions;
  std::vector<std::int64_t> owner(W * H, -1);  // face of the inside texel there
  for (std::size_t i = 0; i < n; ++i) {
    const TexelSample& s = samples[i];
    const SampleHit& h = hits[i];
    const std::size_t px = static_cast<std::size_t>(s.y) * W + s.x;
    if (h.face == 0xffffffffu) continue;
    const double b[3] = {1.0 - h.u - h.v, h.u, h.v};
    double nn[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = original.triangles[3 * h.face + c];
      for (int k = 0; k < 3; ++k) nn[k] += b[c] * orig_normals[3 * v + k];
    }
    const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
    if (len > 0)
      for (double& x : nn) x /= len;
    for (int k = 0; k < 3; ++k) {
      r.normals[3 * px + k] = static_cast<float>(nn[k]);
      r.normal_map[4 * px + k] = unorm8(0.5 * nn[k] + 0.5);
      hit_pos[3 * px + k] = h.position[k];
    }
    r.normal_map[4 * px + 3] = 255;
    if (has_color) {
      double c4[4] = {0, 0, 0, 0};
      if (has_texture) {
        double st[2] = {0, 0};
        for (int c = 0; c < 3; ++c)
          for (int k = 0; k < 2; ++k) st[k] += b[c] * original.corner_texcoords[6 * h.face + 2 * c + k];
        sample_texture(*opt.texture, opt.texture_width, opt.texture_height, st[0], st[1], c4);
      } else {
        for (int c = 0; c < 3; ++c)
          for (int k = 0; k < 4; ++k) c4[k] += b[c] * original.colors[4 * original.triangles[3 * h.face + c] + k];
      }
      for (int k = 0; k < 3; ++k) r.color_map[4 * px + k] = unorm8(c4[k]);
      r.color_map[4 * px + 3] = 255;
    }
    std::uint8_t* d = &r.debug_map[4 * px];
    if (h.fallback) {
      d[0] = 230, d[1] = 40, d[2] = 30;
    } else if (s.inside) {
      d[0] = d[1] = d[2] = 150;
    } else {
      d[0] = 40, d[1] = 90, d[2] = 220;
    }
    d[3] = 255;
    r.fallback_texels += h.fallback;
    if (s.inside) {
      ++r.inside_texels;
      owner[px] = s.face;
    }
  }
  r.fallback_fraction = n ? static_cast<double>(r.fallback_texels) / static_cast<double>(n) : 0.0;
  report_progress(0.95);

  // Discontinuities between neighbouring inside texels of one tile (bake_maps.h).
  std::vector<float> coarse_at(3 * W * H, 0.0f);
  for (std::size_t i = 0; i < n; ++i)
    if (samples[i].inside)
      for (int k = 0; k < 3; ++k) coarse_at[3 * (static_cast<std::size_t>(samples[i].y) * W + samples[i].x) + k] = points[3 * i + k];
  auto dist = [](const float* a, const float* b) {
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  };
  for (std::size_t y = 0; y < H; ++y)
    for (std::size_t x = 0; x < W; ++x) {
      const std::size_t p = y * W + x;
      if (owner[p] < 0) continue;
      for (const std::size_t q : {x + 1 < W ? p + 1 : p, y + 1 < H ? p + W : p}) {
        if (q == p || owner[q] != owner[p]) continue;
        const double spacing = dist(&coarse_at[3 * p], &coarse_at[3 * q]);
        if (dist(&hit_pos[3 * p], &hit_pos[3 * q]) > 4.0 * spacing) {
          ++r.discontinuities;
          for (const std::size_t t : {p, q}) {  // yellow in the debug map
            std::uint8_t* d = &r.debug_map[4 * t];
            d[0] = 250, d[1] = 220, d[2] = 30;
          }
        }
      }
    }
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report_progress(1.0);
  return r;
}

}  // namespace silclip
