#include "ui/draw_list.h"

#include <cmath>

#include "ui/font.h"
#include "ui/utf8.h"

namespace ui {
namespace {

constexpr float kPi = 3.14159265358979f;

Vec2 normalized(Vec2 d) {
  const float len2 = d.x * d.x + d.y * d.y;
  if (len2 <= 1e-12f) return {0.0f, 0.0f};
  const float inv = 1.0f / std::sqrt(len2);
  return {d.x * inv, d.y * inv};
}

// The miter direction at a corner from the unit normals of its two edges: their average,
// lengthened so that the fringe keeps its width along both edges (capped for sharp corners).
Vec2 miter(Vec2 n0, Vec2 n1) {
  Vec2 dm{(n0.x + n1.x) * 0.5f, (n0.y + n1.y) * 0.5f};
  const float d2 = dm.x * dm.x + dm.y * dm.y;
  if (d2 > 1e-6f) {
    const float inv = std::min(1.0f / d2, 100.0f);
    dm = dm * inv;
  }
  return dm;
}

}  // namespace

int circle_segment_count(float radius) {
  constexpr float kMaxError = 0.3f;  // pixels between the chord and the true circle
  radius = std::max(radius, 1.0f);
  const float half_angle = std::acos(std::max(-1.0f, 1.0f - kMaxError / radius));
  const int n = static_cast<int>(std::ceil(kPi / half_angle));
  return std::clamp(n, 8, 128);
}

void DrawList::reset(TextureId font_texture, Vec2 white_uv, const Rect& clip) {
  vertices.clear();
  indices.clear();
  commands.clear();
  clip_stack_.assign(1, clip);
  texture_stack_.assign(1, font_texture);
  white_uv_ = white_uv;
  commands.push_back(DrawCommand{clip, font_texture, 0, 0, nullptr, nullptr});
}

void DrawList::finish() {
  if (!commands.empty() && commands.back().element_count == 0 && !commands.back().callback)
    commands.pop_back();
}

void DrawList::on_state_changed() {
  const Rect& clip = clip_stack_.back();
  const TextureId texture = texture_stack_.back();
  DrawCommand& last = commands.back();  // invariant: a drawing command (never a callback)
  if (last.element_count == 0) {
    if (commands.size() >= 2) {
      const DrawCommand& prev = commands[commands.size() - 2];
      if (!prev.callback && prev.clip == clip && prev.texture == texture) {
        commands.pop_back();  // `prev` ends at indices.size(): it simply goes on
        return;
      }
    }
    last.clip = clip;
    last.texture = texture;
    return;
  }
  if (last.clip == clip && last.texture == texture) return;
  commands.push_back(DrawCommand{clip, texture, static_cast<std::uint32_t>(indices.size()), 0,
                                 nullptr, nullptr});
}

void DrawList::push_clip_rect(const Rect& clip, bool intersect_with_current) {
  clip_stack_.push_back(intersect_with_current ? intersect(clip, clip_stack_.back()) : clip);
  on_state_changed();
}

void DrawList::pop_clip_rect() {
  if (clip_stack_.size() > 1) clip_stack_.pop_back();
  on_state_changed();
}

void DrawList::push_texture(TextureId texture) {
  texture_stack_.push_back(texture);
  on_state_changed();
}

void DrawList::pop_texture() {
  if (texture_stack_.size() > 1) texture_stack_.pop_back();
  on_state_changed();
}

void DrawList::add_callback(DrawCallback callback, void* user_data) {
  const DrawCommand cmd{clip_stack_.back(), texture_stack_.back(),
                        static_cast<std::uint32_t>(indices.size()), 0, callback, user_data};
  if (commands.back().element_count == 0)
    commands.back() = cmd;
  else
    commands.push_back(cmd);
  // Keep the invariant that the last command draws triangles.
  commands.push_back(DrawCommand{clip_stack_.back(), texture_stack_.back(),
                                 static_cast<std::uint32_t>(indices.size()), 0, nullptr, nullptr});
}

void DrawList::add_quad_uv(const Rect& r, Vec2 uv0, Vec2 uv1, Color color) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  vertices.push_back({r.x0, r.y0, uv0.x, uv0.y, color});
  vertices.push_back({r.x1, r.y0, uv1.x, uv0.y, color});
  vertices.push_back({r.x1, r.y1, uv1.x, uv1.y, color});
  vertices.push_back({r.x0, r.y1, uv0.x, uv1.y, color});
  const std::uint32_t quad[6] = {base, base + 1, base + 2, base, base + 2, base + 3};
  indices.insert(indices.end(), quad, quad + 6);
  commands.back().element_count += 6;
}

void DrawList::add_polyline(const Vec2* p, int count, Color color, bool closed, float thickness) {
  if (count < 2 || color_alpha(color) == 0) return;
  const int segments = closed ? count : count - 1;
  normals_.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < segments; ++i) {
    const Vec2 d = normalized(p[(i + 1) % count] - p[i]);
    normals_[i] = {d.y, -d.x};
  }
  if (!closed) normals_[count - 1] = normals_[count - 2];

  // Across the line at each point: fringe (alpha 0), core edge, core edge, fringe (alpha 0).
  // The core is thickness - 1 wide, each fringe 1 pixel: a 1-pixel line is a ridge whose
  // coverage integrates to one pixel.
  const float core = std::max(thickness - 1.0f, 0.0f) * 0.5f;
  const float outer = core + 1.0f;
  const Color clear = color & 0x00ffffffu;
  const Vec2 uv = white_uv_;
  const auto base = static_cast<std::uint32_t>(vertices.size());
  for (int i = 0; i < count; ++i) {
    const Vec2 n_prev = (closed || i > 0) ? normals_[(i + count - 1) % count] : normals_[0];
    const Vec2 dm = miter(n_prev, normals_[i]);
    const Vec2 a = p[i] + dm * outer, b = p[i] + dm * core, c = p[i] - dm * core,
               d = p[i] - dm * outer;
    vertices.push_back({a.x, a.y, uv.x, uv.y, clear});
    vertices.push_back({b.x, b.y, uv.x, uv.y, color});
    vertices.push_back({c.x, c.y, uv.x, uv.y, color});
    vertices.push_back({d.x, d.y, uv.x, uv.y, clear});
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t v0 = base + 4u * static_cast<std::uint32_t>(i);
    const std::uint32_t v1 = base + 4u * static_cast<std::uint32_t>((i + 1) % count);
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t tri[6] = {v0 + k, v0 + k + 1, v1 + k + 1, v0 + k, v1 + k + 1, v1 + k};
      indices.insert(indices.end(), tri, tri + 6);
    }
  }
  commands.back().element_count += 18u * static_cast<std::uint32_t>(segments);
}

void DrawList::add_convex_poly_filled(const Vec2* p, int count, Color color) {
  if (count < 3 || color_alpha(color) == 0) return;
  float area2 = 0.0f;
  for (int i = 0; i < count; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % count];
    area2 += a.x * b.y - b.x * a.y;
  }
  const float outward = area2 >= 0.0f ? 1.0f : -1.0f;
  normals_.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const Vec2 d = normalized(p[(i + 1) % count] - p[i]);
    normals_[i] = Vec2{d.y, -d.x} * outward;
  }
  // Inner vertices half a pixel inside the edge at full colour, outer ones half a pixel outside
  // at alpha 0: vertex 2i is inner, 2i + 1 outer.
  const Color clear = color & 0x00ffffffu;
  const Vec2 uv = white_uv_;
  const auto base = static_cast<std::uint32_t>(vertices.size());
  for (int i = 0; i < count; ++i) {
    const Vec2 dm = miter(normals_[(i + count - 1) % count], normals_[i]) * 0.5f;
    const Vec2 in = p[i] - dm, out = p[i] + dm;
    vertices.push_back({in.x, in.y, uv.x, uv.y, color});
    vertices.push_back({out.x, out.y, uv.x, uv.y, clear});
  }
  const auto n = static_cast<std::uint32_t>(count);
  for (std::uint32_t i = 2; i < n; ++i) {
    const std::uint32_t tri[3] = {base, base + 2 * (i - 1), base + 2 * i};
    indices.insert(indices.end(), tri, tri + 3);
  }
  for (std::uint32_t i0 = n - 1, i1 = 0; i1 < n; i0 = i1++) {
    const std::uint32_t q[6] = {base + 2 * i1, base + 2 * i0, base + 2 * i0 + 1,
                                base + 2 * i0 + 1, base + 2 * i1 + 1, base + 2 * i1};
    indices.insert(indices.end(), q, q + 6);
  }
  commands.back().element_count += 3 * (n - 2) + 6 * n;
}

void DrawList::path_arc(Vec2 center, float radius, float a0, float a1, int segments) {
  for (int i = 0; i <= segments; ++i) {
    const float a = a0 + (a1 - a0) * static_cast<float>(i) / static_cast<float>(segments);
    const Vec2 q{center.x + std::cos(a) * radius, center.y + std::sin(a) * radius};
    // Skip repeated points (touching arcs): a zero-length edge has no normal.
    if (!path_.empty() && std::fabs(path_.back().x - q.x) < 1e-3f &&
        std::fabs(path_.back().y - q.y) < 1e-3f)
      continue;
    path_.push_back(q);
  }
}

void DrawList::path_rect(const Rect& r, float rounding) {
  path_.clear();
  rounding = std::min({rounding, r.width() * 0.5f, r.height() * 0.5f});
  if (rounding < 0.5f) {
    path_.push_back({r.x0, r.y0});
    path_.push_back({r.x1, r.y0});
    path_.push_back({r.x1, r.y1});
    path_.push_back({r.x0, r.y1});
    return;
  }
  const int quarter = std::max(1, circle_segment_count(rounding) / 4);
  // Clockwise on screen (y down): top-left, top-right, bottom-right, bottom-left.
  path_arc({r.x0 + rounding, r.y0 + rounding}, rounding, kPi, 1.5f * kPi, quarter);
  path_arc({r.x1 - rounding, r.y0 + rounding}, rounding, 1.5f * kPi, 2.0f * kPi, quarter);
  path_arc({r.x1 - rounding, r.y1 - rounding}, rounding, 0.0f, 0.5f * kPi, quarter);
  path_arc({r.x0 + rounding, r.y1 - rounding}, rounding, 0.5f * kPi, kPi, quarter);
  if (path_.size() > 1 && std::fabs(path_.back().x - path_.front().x) < 1e-3f &&
      std::fabs(path_.back().y - path_.front().y) < 1e-3f)
    path_.pop_back();
}

void DrawList::add_line(Vec2 a, Vec2 b, Color color, float thickness) {
  const Vec2 pts[2] = {a, b};
  add_polyline(pts, 2, color, false, thickness);
}

void DrawList::add_rect(const Rect& r, Color color, float rounding, float thickness) {
  if (r.empty()) return;
  // The outline runs along pixel centres half a pixel inside the rectangle.
  path_rect({r.x0 + 0.5f, r.y0 + 0.5f, r.x1 - 0.5f, r.y1 - 0.5f}, rounding);
  add_polyline(path_.data(), static_cast<int>(path_.size()), color, true, thickness);
}

void DrawList::add_rect_filled(const Rect& r, Color color, float rounding) {
  if (r.empty() || color_alpha(color) == 0) return;
  if (std::min({rounding, r.width() * 0.5f, r.height() * 0.5f}) < 0.5f) {
    // Axis-aligned and (in practice) pixel-aligned: two triangles, no fringe needed.
    add_quad_uv(r, white_uv_, white_uv_, color);
    return;
  }
  path_rect(r, rounding);
  add_convex_poly_filled(path_.data(), static_cast<int>(path_.size()), color);
}

void DrawList::add_triangle(Vec2 a, Vec2 b, Vec2 c, Color color, float thickness) {
  const Vec2 pts[3] = {a, b, c};
  add_polyline(pts, 3, color, true, thickness);
}

void DrawList::add_triangle_filled(Vec2 a, Vec2 b, Vec2 c, Color color) {
  const Vec2 pts[3] = {a, b, c};
  add_convex_poly_filled(pts, 3, color);
}

int DrawList::path_circle(Vec2 center, float radius, int segments) {
  if (segments <= 0) segments = circle_segment_count(radius);
  path_.clear();
  for (int i = 0; i < segments; ++i) {
    const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
    path_.push_back({center.x + std::cos(a) * radius, center.y + std::sin(a) * radius});
  }
  return segments;
}

void DrawList::add_circle(Vec2 center, float radius, Color color, int segments, float thickness) {
  if (radius <= 0.0f) return;
  segments = path_circle(center, radius, segments);
  add_polyline(path_.data(), segments, color, true, thickness);
}

void DrawList::add_circle_filled(Vec2 center, float radius, Color color, int segments) {
  if (radius <= 0.0f) return;
  segments = path_circle(center, radius, segments);
  add_convex_poly_filled(path_.data(), segments, color);
}

void DrawList::add_image(TextureId texture, const Rect& r, Vec2 uv0, Vec2 uv1, Color tint) {
  const bool swap = texture != texture_stack_.back();
  if (swap) push_texture(texture);
  add_quad_uv(r, uv0, uv1, tint);
  if (swap) pop_texture();
}

void DrawList::add_text(const Font& font, Vec2 pos, Color color, std::string_view text) {
  if (text.empty() || color_alpha(color) == 0) return;
  const bool swap = texture_stack_.back() != texture_stack_.front();
  if (swap) push_texture(texture_stack_.front());
  const Rect clip = clip_stack_.back();
  // Whole-pixel pen positions: with no oversampling, glyph bitmaps then map 1:1 to pixels.
  const float x_start = std::round(pos.x);
  float x = x_start, y = std::round(pos.y);
  const char* p = text.data();
  const char* end = p + text.size();
  std::uint32_t prev = 0;
  while (p < end && y < clip.y1) {
    const std::uint32_t cp = utf8_decode(p, end);
    if (cp == '\n') {
      x = x_start;
      y += font.line_height();
      prev = 0;
      continue;
    }
    x += font.kerning(prev, cp);  // the same pen as Font::text_size, so measured text fits
    prev = cp;
    const Glyph& g = font.glyph(cp);
    if (g.visible()) {
      const float gx = std::round(x) + g.x0, gy = y + g.y0;
      const Rect quad{gx, gy, gx + (g.x1 - g.x0), gy + (g.y1 - g.y0)};
      if (quad.overlaps(clip)) add_quad_uv(quad, {g.u0, g.v0}, {g.u1, g.v1}, color);
    }
    x += g.advance;
  }
  if (swap) pop_texture();
}

}  // namespace ui
