// A draw list: the output of one window for one frame, in the form a GPU backend draws
// directly (Dear ImGui's ImDrawList, in plain arrays).
//
//   vertices  position (framebuffer pixels), uv (normalised), colour (rgba8, straight alpha)
//   indices   32-bit, triangles, absolute into `vertices`
//   commands  consecutive ranges of `indices` sharing one clip rectangle and one texture, or a
//             user callback (a panel hosting a 3-D viewport) that the backend calls instead of
//             drawing triangles
//
// Invariants, kept by every member function:
//   * commands tile `indices`: command i starts where command i-1 ends, and the last ends at
//     indices.size(); commands[k].element_offset + element_count <= indices.size().
//   * a new command begins whenever the clip rectangle or the texture changes (or a callback
//     is added); an empty trailing command takes the new state instead, and merges back into
//     the previous one when that already has the same state.
//   * every untextured primitive samples the font atlas at its white texel, so shapes and text
//     share one texture and therefore one command.
//   * antialiasing is geometric: edges get a 1-pixel fringe whose outer vertices have alpha 0
//     (no multisampling needed).
//
// Nothing here allocates once the arrays have grown to a frame's size: reset() keeps capacity.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "ui/types.h"

namespace ui {

class Font;
class DrawList;
struct DrawCommand;

// Called by the backend in place of drawing a command's triangles, with the backend's state
// set for that command's clip rectangle (scissor). `cmd.user_data` is the pointer given to
// add_callback.
using DrawCallback = void (*)(const DrawList& list, const DrawCommand& cmd);

struct DrawVertex {
  float x, y;   // framebuffer pixels
  float u, v;   // normalised texture coordinates
  Color color;  // rgba8
};

struct DrawCommand {
  Rect clip;                     // scissor rectangle, framebuffer pixels
  TextureId texture = 0;
  std::uint32_t element_offset = 0;  // first index in DrawList::indices
  std::uint32_t element_count = 0;   // number of indices (a multiple of 3)
  DrawCallback callback = nullptr;   // when set, element_count is 0
  void* user_data = nullptr;
};

class DrawList {
 public:
  std::vector<DrawVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<DrawCommand> commands;

  // Empties the list for a new frame: the base clip rectangle and the base texture (the font
  // atlas, whose texel at `white_uv` is opaque white) become the bottom of their stacks.
  void reset(TextureId font_texture, Vec2 white_uv, const Rect& clip);
  // Drops a trailing empty command (call once the frame's drawing is done).
  void finish();

  // Clip rectangle stack. push_clip_rect intersects with the current rectangle unless
  // `intersect_with_current` is false.
  void push_clip_rect(const Rect& clip, bool intersect_with_current = true);
  void pop_clip_rect();
  const Rect& clip_rect() const { return clip_stack_.back(); }

  void push_texture(TextureId texture);
  void pop_texture();
  TextureId texture() const { return texture_stack_.back(); }
  TextureId font_texture() const { return texture_stack_.front(); }
  Vec2 white_uv() const { return white_uv_; }

  // A command that runs `callback` (with the current clip rectangle) between the triangles
  // drawn before and after it.
  void add_callback(DrawCallback callback, void* user_data);

  // Primitives. Thickness is in pixels; rounding is a corner radius, clamped to half the
  // shorter side.
  void add_line(Vec2 a, Vec2 b, Color color, float thickness = 1.0f);
  void add_rect(const Rect& r, Color color, float rounding = 0.0f, float thickness = 1.0f);
  void add_rect_filled(const Rect& r, Color color, float rounding = 0.0f);
  void add_triangle(Vec2 a, Vec2 b, Vec2 c, Color color, float thickness = 1.0f);
  void add_triangle_filled(Vec2 a, Vec2 b, Vec2 c, Color color);
  // segments <= 0: chosen from the radius (max deviation from the true circle ≈ 0.3 px).
  void add_circle(Vec2 center, float radius, Color color, int segments = 0, float thickness = 1.0f);
  void add_circle_filled(Vec2 center, float radius, Color color, int segments = 0);
  // A textured quad from `texture`; starts a new command unless `texture` is current.
  void add_image(TextureId texture, const Rect& r, Vec2 uv0 = {0, 0}, Vec2 uv1 = {1, 1},
                 Color tint = rgba(255, 255, 255));
  // UTF-8 text with its top-left at `pos` ('\n' starts a new line). Glyphs entirely outside
  // the clip rectangle are skipped.
  void add_text(const Font& font, Vec2 pos, Color color, std::string_view text);

  // Antialiased polyline and convex polygon over `count` points (the building blocks of the
  // primitives above). A convex polygon may wind either way.
  void add_polyline(const Vec2* points, int count, Color color, bool closed, float thickness);
  void add_convex_poly_filled(const Vec2* points, int count, Color color);

 private:
  void on_state_changed();
  void add_quad_uv(const Rect& r, Vec2 uv0, Vec2 uv1, Color color);
  void path_rect(const Rect& r, float rounding);
  void path_arc(Vec2 center, float radius, float a0, float a1, int segments);
  // The circle's points into path_, `segments` of them (<= 0: circle_segment_count); their count.
  int path_circle(Vec2 center, float radius, int segments);

  std::vector<Rect> clip_stack_;
  std::vector<TextureId> texture_stack_;
  Vec2 white_uv_;
  std::vector<Vec2> path_;     // scratch for the shape being built
  std::vector<Vec2> normals_;  // scratch for the antialiasing fringe
};

// Number of segments for a circle of `radius` pixels (shared by arcs and circles).
int circle_segment_count(float radius);

}  // namespace ui
