// Small value types shared by every part of the UI toolkit: 2-D points, axis-aligned
// rectangles, packed colours and the two handle types (item ids, texture ids).
//
// Coordinates are framebuffer pixels, origin at the top-left, y down. The content scale only
// changes how big things are drawn (style metrics, font size), never the unit.
#pragma once

#include <algorithm>
#include <cstdint>

namespace ui {

// Hash of a label on the ID stack (see id.h). 0 means "no item".
using Id = std::uint32_t;

// An opaque handle the backend gives to a texture (a GL name, a pointer). The draw list only
// compares and copies it.
using TextureId = std::uintptr_t;

// RGBA8 packed so that the bytes in memory are r, g, b, a on a little-endian machine:
// r | g << 8 | b << 16 | a << 24 (the layout of GL_RGBA / GL_UNSIGNED_BYTE vertex colours).
using Color = std::uint32_t;

constexpr Color rgba(unsigned r, unsigned g, unsigned b, unsigned a = 255) {
  return (r & 255u) | (g & 255u) << 8 | (b & 255u) << 16 | (a & 255u) << 24;
}
constexpr unsigned color_alpha(Color c) { return c >> 24; }
// The same colour with its alpha multiplied by `factor` in [0, 1].
constexpr Color color_scale_alpha(Color c, float factor) {
  return (c & 0x00ffffffu) | static_cast<Color>(static_cast<float>(c >> 24) * factor + 0.5f) << 24;
}

struct Vec2 {
  float x = 0.0f;
  float y = 0.0f;
};
constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator*(Vec2 a, float s) { return {a.x * s, a.y * s}; }
constexpr bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }

// Half-open rectangle [x0, x1) × [y0, y1). Invariant kept by every producer here:
// x0 <= x1 and y0 <= y1 (an empty rectangle has zero width or height, never negative).
struct Rect {
  float x0 = 0.0f;
  float y0 = 0.0f;
  float x1 = 0.0f;
  float y1 = 0.0f;

  constexpr float width() const { return x1 - x0; }
  constexpr float height() const { return y1 - y0; }
  constexpr bool empty() const { return x1 <= x0 || y1 <= y0; }
  constexpr bool contains(Vec2 p) const { return p.x >= x0 && p.x < x1 && p.y >= y0 && p.y < y1; }
  constexpr bool overlaps(const Rect& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};
constexpr bool operator==(const Rect& a, const Rect& b) {
  return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
}
constexpr bool operator!=(const Rect& a, const Rect& b) { return !(a == b); }

constexpr Rect rect_from_size(Vec2 pos, Vec2 size) {
  return {pos.x, pos.y, pos.x + size.x, pos.y + size.y};
}

// The common part of two rectangles; empty (but with x0 <= x1, y0 <= y1) when disjoint.
inline Rect intersect(const Rect& a, const Rect& b) {
  Rect r{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
  r.x1 = std::max(r.x1, r.x0);
  r.y1 = std::max(r.y1, r.y0);
  return r;
}

}  // namespace ui
