// silclip — rasterize_winding: the stencil pass of paper §6 on the CPU, GL's conventions.
#include "stencil/winding_raster.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace silclip {

namespace {

struct Clip {
  double x, y, w;  // z plays no part: no depth clipping (GL_DEPTH_CLAMP), no depth test
};

struct Win {
  double x, y;
};

// Pixel indices i whose centre i + 0.5 lies in [lo, hi], clamped to [0, n-1]; empty when
// first > last. Done in double before any conversion, so huge or infinite bounds are safe.
inline void centre_range(double lo, double hi, int n, int* first, int* last) {
  const double f = std::max(std::ceil(lo - 0.5), 0.0);
  const double l = std::min(std::floor(hi - 0.5), static_cast<double>(n - 1));
  if (!(f <= l)) {  // also catches NaN
    *first = 1;
    *last = 0;
    return;
  }
  *first = static_cast<int>(f);
  *last = static_cast<int>(l);
}

// Marks the pixels whose centre lies within r of the segment a-b: the capsule's intersection with
// each pixel row is one interval (the capsule is convex), the union of the row's intervals with
// the two end discs and with the rectangle swept by the segment.
void mark_capsule(Win a, Win b, double r, int W, int H, std::uint8_t* near_edge) {
  int j0, j1;
  centre_range(std::min(a.y, b.y) - r, std::max(a.y, b.y) + r, H, &j0, &j1);
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy, len = std::sqrt(len2);
  for (int j = j0; j <= j1; ++j) {
    const double yc = j + 0.5;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const Win& e : {a, b}) {
      const double h = r * r - (yc - e.y) * (yc - e.y);
      if (h >= 0) {
        const double s = std::sqrt(h);
        lo = std::min(lo, e.x - s);
        hi = std::max(hi, e.x + s);
      }
    }
    if (len2 > 0 && dy != 0) {
      // |-dy (x - ax) + dx (yc - ay)| <= r len  and  0 <= dx (x - ax) + dy (yc - ay) <= len2,
      // each linear in x.
      const double q = dx * (yc - a.y);
      double x0 = a.x + (q - r * len) / dy, x1 = a.x + (q + r * len) / dy;
      double rlo = std::min(x0, x1), rhi = std::max(x0, x1);
      if (dx != 0) {
        const double p = dy * (yc - a.y);
        x0 = a.x + (0 - p) / dx;
        x1 = a.x + (len2 - p) / dx;
        rlo = std::max(rlo, std::min(x0, x1));
        rhi = std::min(rhi, std::max(x0, x1));
      } else if (!(dy * (yc - a.y) >= 0 && dy * (yc - a.y) <= len2)) {
        rlo = HUGE_VAL;  // the row misses the vertical segment's extent (the discs cover the ends)
      }
      if (rlo <= rhi) {
        lo = std::min(lo, rlo);
        hi = std::max(hi, rhi);
      }
    } else if (len2 > 0 && std::fabs(yc - a.y) <= r) {
      // Horizontal segment: the whole x-extent is within r of it on this row.
      lo = std::min(lo, std::min(a.x, b.x));
      hi = std::max(hi, std::max(a.x, b.x));
    }
    int i0, i1;
    centre_range(lo, hi, W, &i0, &i1);
    std::uint8_t* row = near_edge + static_cast<std::size_t>(j) * W;
    for (int i = i0; i <= i1; ++i) row[i] = 1;
  }
}

// Adds `sign` at every pixel centre strictly inside the counter-clockwise triangle (p0, p1, p2).
void fill_triangle(const Win p[3], int sign, int W, int H, std::int32_t* winding) {
  int j0, j1;
  centre_range(std::min({p[0].y, p[1].y, p[2].y}), std::max({p[0].y, p[1].y, p[2].y}), H, &j0, &j1);
  int ib0, ib1;
  centre_range(std::min({p[0].x, p[1].x, p[2].x}), std::max({p[0].x, p[1].x, p[2].x}), W, &ib0, &ib1);
  if (ib0 > ib1) return;
  // Edge k from p[k] to p[k+1]: E_k(q) = dx (q.y - a.y) - dy (q.x - a.x) > 0 inside.
  for (int j = j0; j <= j1; ++j) {
    const double yc = j + 0.5;
    double lo = -HUGE_VAL, hi = HUGE_VAL;
    bool empty = false;
    for (int k = 0; k < 3; ++k) {
      const Win a = p[k], b = p[(k + 1) % 3];
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double q = dx * (yc - a.y);
      if (dy == 0) {
        if (!(q > 0)) empty = true;
      } else if (dy > 0) {
        hi = std::min(hi, a.x + q / dy);  // E > 0  <=>  x < a.x + q / dy
      } else {
        lo = std::max(lo, a.x + q / dy);
      }
    }
    if (empty) continue;
    int i0, i1;
    centre_range(lo - 1.0, hi + 1.0, W, &i0, &i1);  // widened: the exact test below decides
    i0 = std::max(i0, ib0);
    i1 = std::min(i1, ib1);
    std::int32_t* row = winding + static_cast<std::size_t>(j) * W;
    for (int i = i0; i <= i1; ++i) {
      const double xc = i + 0.5;
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) {
        const Win a = p[k], b = p[(k + 1) % 3];
        inside = (b.x - a.x) * (yc - a.y) - (b.y - a.y) * (xc - a.x) > 0;
      }
      if (inside) row[i] += sign;
    }
  }
}

}  // namespace

WindingImage rasterize_winding(const float* triangles, std::size_t triangle_count, const float mvp[16], int width,
                               int height, double edge_margin_px) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw std::invalid_argument("rasterize_winding: viewport " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside 1..16384 in each direction");
  if (!(edge_margin_px >= 0) || !std::isfinite(edge_margin_px))
    throw std::invalid_argument("rasterize_winding: edge_margin_px must be finite and >= 0");
  WindingImage img;
  img.width = width;
  img.height = height;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  img.winding.assign(pixels, 0);
  img.near_edge.assign(pixels, 0);
  double m[16];
  for (int i = 0; i < 16; ++i) m[i] = mvp[i];
  const double hw = 0.5 * width, hh = 0.5 * height;

  for (std::size_t t = 0; t < triangle_count; ++t) {
    const float* v = triangles + 9 * t;
    Clip c[3];
    bool finite = true;
    double scale = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = v[3 * k], y = v[3 * k + 1], z = v[3 * k + 2];
      // Column-major: clip[r] = m[r] x + m[4 + r] y + m[8 + r] z + m[12 + r].
      c[k].x = m[0] * x + m[4] * y + m[8] * z + m[12];
      c[k].y = m[1] * x + m[5] * y + m[9] * z + m[13];
      c[k].w = m[3] * x + m[7] * y + m[11] * z + m[15];
      finite = finite && std::isfinite(c[k].x) && std::isfinite(c[k].y) && std::isfinite(c[k].w);
      scale = std::max({scale, std::fabs(c[k].x), std::fabs(c[k].y), std::fabs(c[k].w)});
    }
    if (!finite || scale == 0) continue;
    // Sutherland–Hodgman against w >= eps: a triangle gives 0, 3 or 4 vertices.
    const double eps = 1e-6 * scale;
    Clip poly[4];
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const Clip& a = c[k];
      const Clip& b = c[(k + 1) % 3];
      const bool ain = a.w > eps, bin = b.w > eps;
      if (ain) poly[n++] = a;
      if (ain != bin) {
        const double s = (eps - a.w) / (b.w - a.w);
        poly[n++] = Clip{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), eps};
      }
    }
    if (n < 3) continue;
    Win p[4];
    for (int k = 0; k < n; ++k) p[k] = Win{(poly[k].x / poly[k].w + 1.0) * hw, (poly[k].y / poly[k].w + 1.0) * hh};
    // The clipped polygon is convex: fan it from p[0].
    for (int f = 1; f + 1 < n; ++f) {
      Win tri[3] = {p[0], p[f], p[f + 1]};
      const double area2 = (tri[1].x - tri[0].x) * (tri[2].y - tri[0].y) - (tri[1].y - tri[0].y) * (tri[2].x - tri[0].x);
      if (area2 == 0 || !std::isfinite(area2)) continue;  // degenerate (or overflowed): counts 0
      const int sign = area2 > 0 ? 1 : -1;
      if (sign < 0) std::swap(tri[1], tri[2]);
      fill_triangle(tri, sign, width, height, img.winding.data());
      for (int k = 0; k < 3; ++k) mark_capsule(tri[k], tri[(k + 1) % 3], edge_margin_px, width, height, img.near_edge.data());
    }
  }
  return img;
}

}  // namespace silclip
