// silclip — build_atlas_layout, texel_samples (paper §4): the tile atlas and the texels it owns.
#include "bake/atlas_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

namespace silclip {

namespace {

// Distance from a point to the tile {s >= 0, t >= 0, s + t <= L}, the point given in leg
// coordinates (s along the leg from corner 0 to corner 1, t from corner 0 to corner 2).
inline double tile_distance(double s, double t, double L) {
  const double h = s + t - L;  // > 0 beyond the hypotenuse
  if (h > 0.0) {
    const double w = s - t;                                            // along the hypotenuse: ends at ±L
    if (w > L) return std::sqrt((s - L) * (s - L) + t * t);            // past corner 1
    if (w < -L) return std::sqrt(s * s + (t - L) * (t - L));           // past corner 2
    return h * 0.70710678118654752440;                                 // the tile lies in h <= 0
  }
  // On the legs' side of the hypotenuse the nearest tile point is (s, t) clamped to [0, L]²:
  // every tile point has s' >= 0, t' >= 0 and s', t' <= L.
  const double ds = s < 0.0 ? -s : (s > L ? s - L : 0.0);
  const double dt = t < 0.0 ? -t : (t > L ? t - L : 0.0);
  return std::sqrt(ds * ds + dt * dt);
}

// Leg coordinates (s, t) of (x, y) in face f's tile: s along the leg from corner 0 to corner 1,
// t from corner 0 to corner 2 (both axis-aligned, so exact for half-integer points).
inline void leg_coordinates(const AtlasLayout& layout, std::size_t f, double x, double y, double* s, double* t) {
  const float* c = &layout.corners_texel[6 * f];
  const double L = layout.leg;
  const double sx = (c[2] - c[0]) / L, sy = (c[3] - c[1]) / L, tx = (c[4] - c[0]) / L, ty = (c[5] - c[1]) / L;
  *s = (x - c[0]) * sx + (y - c[1]) * sy;
  *t = (x - c[0]) * tx + (y - c[1]) * ty;
}

// Position d along the 2D Hilbert curve over an n × n square (n a power of two) to (x, y): two
// bits of d per level, from the finest level up, each quadrant rotated or reflected so that the
// curve enters it where the previous quadrant left off. Consecutive d are 4-neighbours.
inline void hilbert_d2xy(std::uint64_t n, std::uint64_t d, std::uint64_t* x, std::uint64_t* y) {
  std::uint64_t px = 0, py = 0;
  for (std::uint64_t s = 1; s < n; s *= 2) {
    const std::uint64_t rx = 1 & (d / 2), ry = 1 & (d ^ rx);
    if (ry == 0) {  // the quadrant is traversed transposed (and reflected when rx = 1)
      if (rx == 1) px = s - 1 - px, py = s - 1 - py;
      std::swap(px, py);
    }
    px += s * rx;
    py += s * ry;
    d /= 4;
  }
  *x = px;
  *y = py;
}

inline std::uint64_t hilbert_side(std::uint64_t columns, std::uint64_t rows) {
  std::uint64_t n = 1;
  while (n < columns || n < rows) n *= 2;
  return n;
}

}  // namespace

void atlas_hilbert_cell(std::uint64_t k, std::uint32_t columns, std::uint32_t rows, std::uint32_t* column,
                        std::uint32_t* row) {
  const std::uint64_t n = hilbert_side(columns, rows);
  std::uint64_t seen = 0;
  for (std::uint64_t d = 0; d < n * n; ++d) {
    std::uint64_t x, y;
    hilbert_d2xy(n, d, &x, &y);
    if (x >= columns || y >= rows) continue;
    if (seen++ == k) {
      *column = static_cast<std::uint32_t>(x);
      *row = static_cast<std::uint32_t>(y);
      return;
    }
  }
  throw std::invalid_argument("atlas_hilbert_cell: cell " + std::to_string(k) + " is beyond the " +
                              std::to_string(columns) + " x " + std::to_string(rows) + " grid");
}

int atlas_leg(int texels_per_face) {
  return static_cast<int>(std::llround(std::sqrt(2.0 * static_cast<double>(texels_per_face))));
}

int exact_mip_levels_for_gutter(int gutter) {
  // Level k is exact when 1.5·2^k < g/√2 + 0.5 (header, (*)).
  const double reach = static_cast<double>(gutter) / std::sqrt(2.0) + 0.5;
  int k = 0;
  while (k < 30 && 1.5 * std::ldexp(1.0, k) < reach) ++k;
  return k;
}

int auto_gutter(int leg) {
  int want = 1;  // K = max(1, floor(log2(L / 16)))
  while (leg >= 16 * (1 << (want + 1)) && want < 20) ++want;
  int g = 2;
  while (exact_mip_levels_for_gutter(g) < want) ++g;
  return g;
}

double atlas_tile_distance(const AtlasLayout& layout, std::size_t f, double x, double y) {
  double s, t;
  leg_coordinates(layout, f, x, y, &s, &t);
  const double L = layout.leg;
  if (s >= 0.0 && t >= 0.0 && s + t <= L) return 0.0;
  return tile_distance(s, t, L);
}

void atlas_tile_closest_point(const AtlasLayout& layout, std::size_t f, double x, double y, double q[2]) {
  double s, t;
  leg_coordinates(layout, f, x, y, &s, &t);
  const double L = layout.leg;
  // Clamp to the tile in leg coordinates: beyond the hypotenuse project onto it (clamped to its
  // ends), else clamp to [0, L]² (the nearest point is then in the tile: header of tile_distance).
  if (s + t > L) {
    const double w = std::clamp(s - t, -L, L);  // along the hypotenuse
    s = 0.5 * (L + w);
    t = 0.5 * (L - w);
  } else {
    s = std::clamp(s, 0.0, L);
    t = std::clamp(t, 0.0, L);
  }
  const float* c = &layout.corners_texel[6 * f];
  q[0] = c[0] + s / L * (c[2] - c[0]) + t / L * (c[4] - c[0]);
  q[1] = c[1] + s / L * (c[3] - c[1]) + t / L * (c[5] - c[1]);
}

AtlasLayout build_atlas_layout(std::size_t face_count, int texels_per_face, int gutter,
                               const std::vector<std::uint32_t>* order) {
  if (face_count == 0)
    throw std::invalid_argument("build_atlas_layout: face_count is 0; the atlas needs at least one face");
  if (order) {
    bool ok = order->size() == face_count;
    std::vector<std::uint8_t> seen(ok ? face_count : 0, 0);
    for (std::size_t s = 0; ok && s < face_count; ++s) {
      const std::uint32_t f = (*order)[s];
      ok = f < face_count && !seen[f];
      if (ok) seen[f] = 1;
    }
    if (!ok)
      throw std::invalid_argument("build_atlas_layout: the face order is not a permutation of the " +
                                  std::to_string(face_count) + " faces; pass each face exactly once, or no order");
  }
  if (texels_per_face < 8)
    throw std::invalid_argument("build_atlas_layout: texels_per_face " + std::to_string(texels_per_face) +
                                " is below 8 (legs of at least 4 texels); pass 8 or more");
  if (gutter < 0 && gutter != kAutoGutter)
    throw std::invalid_argument("build_atlas_layout: gutter " + std::to_string(gutter) +
                                " is negative; pass 0 or more (2 keeps bilinear lookups inside a tile)");
  if (gutter > kMaxAtlasSide)
    throw std::invalid_argument("build_atlas_layout: gutter " + std::to_string(gutter) + " is wider than the largest atlas (" +
                                std::to_string(kMaxAtlasSide) + " texels); pass a smaller one");

  // §4: a right-isosceles tile of legs L covers about L²/2 texels.
  const std::int64_t leg = atlas_leg(texels_per_face);
  if (gutter == kAutoGutter) gutter = auto_gutter(static_cast<int>(leg));
  // Smallest whole d with d·√2 > 2g: the two hypotenuses of a cell are farther apart than two gutters.
  const std::int64_t diag = static_cast<std::int64_t>(std::floor(static_cast<double>(gutter) * std::sqrt(2.0))) + 1;
  const std::int64_t pitch = leg + diag + 2 * static_cast<std::int64_t>(gutter);

  // Two tiles per cell; columns = ceil(sqrt(cells)) (integer-corrected), rows = ceil(cells / columns).
  const std::uint64_t cells = (static_cast<std::uint64_t>(face_count) + 1) / 2;
  std::uint64_t columns = static_cast<std::uint64_t>(std::sqrt(static_cast<double>(cells)));
  while (columns * columns < cells) ++columns;
  while (columns > 1 && (columns - 1) * (columns - 1) >= cells) --columns;
  const std::uint64_t rows = (cells + columns - 1) / columns;

  // Padding for mipmaps: sides multiples of 2^(K-1), K the exact levels of (*) (header).
  const int exact = exact_mip_levels_for_gutter(gutter);
  const std::uint64_t align = std::uint64_t{1} << std::min(std::max(exact - 1, 0), 20);
  auto padded = [align](std::uint64_t side) { return (side + align - 1) / align * align; };
  const double grid_w = static_cast<double>(columns) * static_cast<double>(pitch);
  const double grid_h = static_cast<double>(rows) * static_cast<double>(pitch);
  const double max_side = static_cast<double>(kMaxAtlasSide);
  if (grid_w > max_side || grid_h > max_side ||
      static_cast<double>(padded(static_cast<std::uint64_t>(grid_w))) > max_side ||
      static_cast<double>(padded(static_cast<std::uint64_t>(grid_h))) > max_side) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f x %.0f", static_cast<double>(padded(static_cast<std::uint64_t>(grid_w))),
                  static_cast<double>(padded(static_cast<std::uint64_t>(grid_h))));
    throw std::invalid_argument("build_atlas_layout: " + std::to_string(face_count) + " faces of " +
                                std::to_string(texels_per_face) + " texels (gutter " + std::to_string(gutter) +
                                ") need a " + buf + " atlas, over the largest side of " +
                                std::to_string(kMaxAtlasSide) + " texels; use fewer faces or fewer texels per face");
  }

  AtlasLayout out;
  out.leg = static_cast<int>(leg);
  out.gutter = gutter;
  out.diagonal_offset = static_cast<int>(diag);
  out.columns = static_cast<int>(columns);
  out.rows = static_cast<int>(rows);
  out.width = static_cast<int>(padded(columns * static_cast<std::uint64_t>(pitch)));
  out.height = static_cast<int>(padded(rows * static_cast<std::uint64_t>(pitch)));
  {
    int levels = 1;  // the pyramid's depth: floor(log2(max side)) + 1
    while ((std::max(out.width, out.height) >> levels) > 0) ++levels;
    out.mip_exact_levels = std::min(exact, levels);
  }
  out.corners_texel.resize(6 * face_count);
  out.corners_uv.resize(6 * face_count);
  out.cell.resize(2 * face_count);
  out.half.resize(face_count);
  out.cell_faces.assign(2 * columns * rows, kNoAtlasFace);

  // Cell k at the k-th grid position along the Hilbert curve (header, "slots"): one walk.
  std::vector<std::uint32_t> cell_position(2 * cells);
  {
    const std::uint64_t n = hilbert_side(columns, rows);
    std::uint64_t k = 0;
    for (std::uint64_t dd = 0; dd < n * n && k < cells; ++dd) {
      std::uint64_t x, y;
      hilbert_d2xy(n, dd, &x, &y);
      if (x >= columns || y >= rows) continue;
      cell_position[2 * k] = static_cast<std::uint32_t>(x);
      cell_position[2 * k + 1] = static_cast<std::uint32_t>(y);
      ++k;
    }
  }

  const double L = static_cast<double>(leg), d = static_cast<double>(diag);
  const double W = out.width, H = out.height;
  for (std::size_t slot = 0; slot < face_count; ++slot) {
    const std::size_t f = order ? (*order)[slot] : slot;
    const std::uint64_t k = slot / 2;
    const std::uint32_t c = cell_position[2 * k], r = cell_position[2 * k + 1];
    const std::uint8_t h = static_cast<std::uint8_t>(slot % 2);
    out.cell_faces[2 * (static_cast<std::uint64_t>(r) * columns + c) + h] = static_cast<std::uint32_t>(f);
    const double ox = static_cast<double>(c) * static_cast<double>(pitch) + gutter;
    const double oy = static_cast<double>(r) * static_cast<double>(pitch) + gutter;
    // Corner 0 at the right angle; both halves counter-clockwise in (u, v) (header).
    double xy[6];
    if (h == 0) {
      const double t[6] = {ox, oy, ox + L, oy, ox, oy + L};
      std::copy(t, t + 6, xy);
    } else {
      const double t[6] = {ox + L + d, oy + L + d, ox + d, oy + L + d, ox + L + d, oy + d};
      std::copy(t, t + 6, xy);
    }
    for (int i = 0; i < 3; ++i) {
      out.corners_texel[6 * f + 2 * i] = static_cast<float>(xy[2 * i]);  // whole numbers < 2^24: exact
      out.corners_texel[6 * f + 2 * i + 1] = static_cast<float>(xy[2 * i + 1]);
      out.corners_uv[6 * f + 2 * i] = static_cast<float>(xy[2 * i] / W);
      out.corners_uv[6 * f + 2 * i + 1] = static_cast<float>(xy[2 * i + 1] / H);
    }
    out.cell[2 * f] = c;
    out.cell[2 * f + 1] = r;
    out.half[f] = h;
  }
  return out;
}

std::vector<TexelSample> texel_samples(const AtlasLayout& layout) {
  const std::size_t n = layout.face_count();
  if (layout.corners_texel.size() != 6 * n || layout.corners_uv.size() != 6 * n || layout.cell.size() != 2 * n ||
      (n > 0 && (layout.leg < 1 || layout.gutter < 0)))
    throw std::invalid_argument("texel_samples: the layout's arrays disagree in size or its leg or gutter is invalid; "
                                "build it with build_atlas_layout");
  std::vector<TexelSample> out;
  if (n == 0) return out;

  const double L = layout.leg, g = layout.gutter;
  // Barycentrics are rounded to multiples of q = 2^(e-24), where 2^e exceeds every |b| of a texel
  // within g of the tile (|b| <= 1 + 2(g+1)/L). All such multiples are floats, so b0 = 1 - b1 - b2
  // is exact and Σ b = 1 exactly: Σ b_k·corner_k = centre within q·L, whatever the image size.
  int e = 0;
  std::frexp(1.0 + 2.0 * (g + 1.0) / L, &e);
  const double to_grid = std::ldexp(1.0, 24 - e), from_grid = std::ldexp(1.0, e - 24);
  out.reserve(texel_sample_capacity(layout));

  for (std::size_t f = 0; f < n; ++f) {
    const float* c = &layout.corners_texel[6 * f];
    const double x0 = c[0], y0 = c[1], x1 = c[2], y1 = c[3], x2 = c[4], y2 = c[5];
    // Leg directions (unit, axis-aligned): s runs from corner 0 towards corner 1, t towards corner 2.
    const double sx = (x1 - x0) / L, sy = (y1 - y0) / L, tx = (x2 - x0) / L, ty = (y2 - y0) / L;

    // The tile's bounding box grown by the gutter, clamped to the image (it never needs clamping
    // for a layout from build_atlas_layout: the outer cells keep their gutter inside the image).
    const double lo_x = std::min({x0, x1, x2}) - g, hi_x = std::max({x0, x1, x2}) + g;
    const double lo_y = std::min({y0, y1, y2}) - g, hi_y = std::max({y0, y1, y2}) + g;
    const int ix0 = std::max(0, static_cast<int>(std::floor(lo_x - 0.5)));
    const int ix1 = std::min(layout.width - 1, static_cast<int>(std::ceil(hi_x - 0.5)));
    const int iy0 = std::max(0, static_cast<int>(std::floor(lo_y - 0.5)));
    const int iy1 = std::min(layout.height - 1, static_cast<int>(std::ceil(hi_y - 0.5)));

    for (int iy = iy0; iy <= iy1; ++iy) {
      const double py = iy + 0.5;
      for (int ix = ix0; ix <= ix1; ++ix) {
        const double px = ix + 0.5;
        // Leg coordinates: exact (half-integers), so the inside test has no rounding.
        const double s = (px - x0) * sx + (py - y0) * sy;
        const double t = (px - x0) * tx + (py - y0) * ty;
        const bool inside = s >= 0.0 && t >= 0.0 && s + t <= L;
        if (!inside && tile_distance(s, t, L) > g) continue;  // never equal to g: see the header
        const double b1 = std::nearbyint(s / L * to_grid) * from_grid;
        const double b2 = std::nearbyint(t / L * to_grid) * from_grid;
        TexelSample ts;
        ts.face = static_cast<std::uint32_t>(f);
        ts.x = static_cast<std::uint32_t>(ix);
        ts.y = static_cast<std::uint32_t>(iy);
        ts.b[0] = static_cast<float>(1.0 - b1 - b2);  // all three exact in float (above)
        ts.b[1] = static_cast<float>(b1);
        ts.b[2] = static_cast<float>(b2);
        ts.inside = inside ? 1 : 0;
        out.push_back(ts);
      }
    }
  }
  return out;
}

std::size_t texel_sample_capacity(const AtlasLayout& layout) {
  const double L = layout.leg, g = std::max(layout.gutter, 0);
  const double per_face = 0.5 * L * L + (2.0 + std::sqrt(2.0)) * L * (g + 1.0) + 3.2 * (g + 1.0) * (g + 1.0);
  return static_cast<std::size_t>(per_face * static_cast<double>(layout.face_count()));
}

std::string atlas_layout_json(const AtlasLayout& layout) {
  const std::size_t n = layout.face_count();
  nlohmann::json j;
  j["width"] = layout.width;
  j["height"] = layout.height;
  j["leg"] = layout.leg;
  j["gutter"] = layout.gutter;
  j["diagonal_offset"] = layout.diagonal_offset;
  j["columns"] = layout.columns;
  j["rows"] = layout.rows;
  j["face_count"] = n;
  j["mip_exact_levels"] = layout.mip_exact_levels;
  j["uv_origin"] = "top_left";
  nlohmann::json faces = nlohmann::json::array();
  const double W = layout.width > 0 ? layout.width : 1, H = layout.height > 0 ? layout.height : 1;
  for (std::size_t f = 0; f < n; ++f) {
    nlohmann::json texel = nlohmann::json::array(), uv = nlohmann::json::array();
    for (int i = 0; i < 3; ++i) {
      const double x = layout.corners_texel[6 * f + 2 * i], y = layout.corners_texel[6 * f + 2 * i + 1];
      texel.push_back({x, y});
      uv.push_back({x / W, y / H});
    }
    faces.push_back({{"cell", {layout.cell[2 * f], layout.cell[2 * f + 1]}},
                     {"half", layout.half[f]},
                     {"corners_texel", texel},
                     {"corners_uv", uv}});
  }
  j["faces"] = std::move(faces);
  return j.dump();
}

}  // namespace silclip
