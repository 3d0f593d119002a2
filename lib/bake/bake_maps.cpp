// silclip — baking normal and colour maps over the atlas (see bake_maps.h).
#include "bake/bake_maps.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "bake/atlas_dilation.h"
#include "bake/atlas_face_order.h"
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

std::uint64_t bake_peak_bytes(const AtlasLayout& layout, bool color, std::size_t original_faces) {
  const std::uint64_t n = texel_sample_capacity(layout);  // an upper bound of the texels
  const std::uint64_t A = static_cast<std::uint64_t>(layout.width) * static_cast<std::uint64_t>(layout.height);
  const std::uint64_t where = 4 * n, points = 6 * sizeof(float) * n, hits = sizeof(SampleHit) * n;
  const std::uint64_t coarse_points = sizeof(TexelSample) * n + points + where;
  const std::uint64_t sampling = where + points + hits + kSamplerBytesPerFace * original_faces;
  const std::uint64_t maps = (color ? 3 : 2) * 4 * A + 2 * 12 * A + 4 * A;  // RGBA8 maps, normals, positions, owner
  return kBakeBaseBytes + std::max({coarse_points, sampling, where + hits + maps});
}

std::string bake_size_refusal(std::size_t faces, int texels_per_face, int gutter, bool color, std::size_t original_faces) {
  AtlasLayout layout;
  try {
    layout = build_atlas_layout(faces, texels_per_face, gutter);
  } catch (const std::invalid_argument& e) {
    // The library names itself; the user needs only the reason.
    std::string why = e.what();
    const std::string self = "build_atlas_layout: ";
    if (why.rfind(self, 0) == 0) why.erase(0, self.size());
    const std::size_t advice = why.find("; use fewer");  // each caller says what to change
    return advice == std::string::npos ? why : why.substr(0, advice);
  }
  const std::uint64_t peak = bake_peak_bytes(layout, color, original_faces);
  if (peak <= kMaxBakeBytes) return {};
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%zu faces of %d texels (gutter %d) make a %d x %d atlas; baking it needs about %.1f GiB, over the "
                "limit of %.0f GiB (kMaxBakeBytes; the largest side is %d)",
                faces, texels_per_face, layout.gutter, layout.width, layout.height,
                static_cast<double>(peak) / (1u << 30), static_cast<double>(kMaxBakeBytes) / (1u << 30), kMaxAtlasSide);
  return buf;
}

BakeResult bake_maps(const RawMesh& original, const RawMesh& coarse, const BakeOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(opt.max_distance > 0) || !std::isfinite(opt.max_distance))
    throw InputError("bake: the distance limit must be a positive number");
  BakeResult r;
  try {
    // Faces along a 3D Hilbert curve, cells along a 2D one: neighbours in the atlas are mostly
    // neighbours on the hull, so the mip levels that mix tiles mix related ones.
    const std::vector<std::uint32_t> order = atlas_face_order(coarse);
    r.layout = build_atlas_layout(coarse.face_count(), opt.texels_per_face, opt.gutter, &order);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("bake: ") + e.what());
  }
  const AtlasLayout& L = r.layout;
  std::vector<TexelSample> samples = texel_samples(L);
  const std::size_t n = samples.size();
  r.texels = n;

  // The coarse surface at every texel: position and interpolated (area-weighted) vertex normal,
  // extrapolated over the gutter from the same face.
  std::vector<float> coarse_normals(3 * coarse.vertex_count());
  area_weighted_vertex_normals(coarse.positions.data(), coarse.vertex_count(), coarse.triangles.data(),
                               coarse.face_count(), coarse_normals.data());
  auto report_progress = [&opt](double f) {
    if (opt.progress) opt.progress(f);
  };
  // Each texel as its pixel index with the inside flag in bit 31 (indices < 2^28: sides of at
  // most kMaxAtlasSide), and where each face's texels begin: what the maps need of the samples.
  constexpr std::uint32_t kInsideBit = 0x80000000u;
  const std::size_t W = static_cast<std::size_t>(L.width), H = static_cast<std::size_t>(L.height);
  std::vector<std::uint32_t> where(n);
  std::vector<std::size_t> first(L.face_count() + 1, n);
  std::vector<SampleHit> hits;
  {
    // Points, directions and the sampler live only for the sampling (bake_maps.h, Memory).
    std::vector<float> points(3 * n), dirs(3 * n);
    for (std::size_t i = n; i-- > 0;) first[samples[i].face] = i;
    for (std::size_t f = L.face_count(); f-- > 0;) first[f] = std::min(first[f], first[f + 1]);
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
      where[i] = static_cast<std::uint32_t>(static_cast<std::size_t>(s.y) * W + s.x) | (s.inside ? kInsideBit : 0u);
    }
    std::vector<TexelSample>().swap(samples);  // freed before the sampler is built
    throw_if_cancelled(opt.cancel);
    report_progress(0.15);
    const auto t_sample = std::chrono::steady_clock::now();
    OriginalSampler sampler(original);
    throw_if_cancelled(opt.cancel);
    report_progress(0.25);
    hits.resize(n);
    if (opt.sampler == BakeSampler::NormalShooting) {
      sampler.shoot(points.data(), dirs.data(), n, static_cast<float>(opt.max_distance * sampler.bounding_diagonal()),
                    hits.data(), opt.cancel);
      r.rays = 2 * n;
    } else {
      sampler.closest(points.data(), n, hits.data(), opt.cancel);
    }
    r.sample_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_sample).count();
  }
  report_progress(0.85);

  // The original's attributes at each sample.
  std::vector<float> orig_normals(3 * original.vertex_count());
  area_weighted_vertex_normals(original.positions.data(), original.vertex_count(), original.triangles.data(),
                               original.face_count(), orig_normals.data());
  const bool has_texture = opt.texture && !opt.texture->empty() && original.has_texcoords() && opt.texture_width > 0 &&
                           opt.texture_height > 0;
  const bool has_color = original.has_colors() || has_texture;
  r.normal_map.assign(4 * W * H, 0);
  r.debug_map.assign(4 * W * H, 0);
  r.normals.assign(3 * W * H, 0.0f);
  if (has_color) r.color_map.assign(4 * W * H, 0);
  r.positions.assign(3 * W * H, 0.0f);
  std::vector<float>& hit_pos = r.positions;
  constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<std::uint32_t> owner(W * H, kNone);  // face of the inside texel there
  std::uint32_t face = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (first[face + 1] <= i) ++face;
    const bool inside = (where[i] & kInsideBit) != 0;
    const SampleHit& h = hits[i];
    const std::size_t px = where[i] & ~kInsideBit;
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
    } else if (inside) {
      d[0] = d[1] = d[2] = 150;
    } else {
      d[0] = 40, d[1] = 90, d[2] = 220;
    }
    d[3] = 255;
    r.fallback_texels += h.fallback;
    if (inside) {
      ++r.inside_texels;
      owner[px] = face;
    }
  }
  r.fallback_fraction = n ? static_cast<double>(r.fallback_texels) / static_cast<double>(n) : 0.0;
  std::vector<std::uint32_t>().swap(where);  // freed: the metrics need only the owners
  std::vector<SampleHit>().swap(hits);
  // The texels nobody owns take their nearest tile's values (mipmaps, MSAA: bake_maps.h).
  dilate_atlas(L, r.normal_map.data());
  if (has_color) dilate_atlas(L, r.color_map.data());
  report_progress(0.95);

  // Discontinuities between neighbouring inside texels of one tile (bake_maps.h). The expected
  // spacing is the coarse surface's step per texel along x and along y, constant over a face:
  // dP = (s_x·(V1 − V0) + t_x·(V2 − V0)) / L for a step in x (s, t the leg coordinates).
  const std::size_t faces = L.face_count();
  std::vector<double> step(2 * faces, 0.0);  // per face: the spacing along x, along y
  for (std::size_t f = 0; f < faces; ++f) {
    const float* c = &L.corners_texel[6 * f];
    const double leg = L.leg;
    const double sx = (c[2] - c[0]) / leg, sy = (c[3] - c[1]) / leg, tx = (c[4] - c[0]) / leg, ty = (c[5] - c[1]) / leg;
    const std::uint32_t* t = &coarse.triangles[3 * f];
    for (int axis = 0; axis < 2; ++axis) {
      const double ds = axis == 0 ? sx : sy, dt = axis == 0 ? tx : ty;
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        const double v0 = coarse.positions[3 * t[0] + k];
        const double dp = (ds * (coarse.positions[3 * t[1] + k] - v0) + dt * (coarse.positions[3 * t[2] + k] - v0)) / leg;
        d2 += dp * dp;
      }
      step[2 * f + axis] = std::sqrt(d2);
    }
  }
  auto dist = [](const float* a, const float* b) {
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  };
  for (std::size_t y = 0; y < H; ++y)
    for (std::size_t x = 0; x < W; ++x) {
      const std::size_t p = y * W + x;
      if (owner[p] == kNone) continue;
      for (int axis = 0; axis < 2; ++axis) {
        const std::size_t q = axis == 0 ? (x + 1 < W ? p + 1 : p) : (y + 1 < H ? p + W : p);
        if (q == p || owner[q] != owner[p]) continue;
        const double spacing = step[2 * owner[p] + axis];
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
