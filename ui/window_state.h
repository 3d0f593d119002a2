// What the context keeps for one window, found by the id of its title: the persistent part
// (position, size, per-item storage, its draw list's buffers) and the layout cursor that
// begin_window resets and the widgets advance.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ui/draw_list.h"
#include "ui/storage.h"
#include "ui/types.h"

namespace ui {

// One level of the scroll-region stack: the window's body is the first, begin_child pushes
// more. Holds the enclosing level's layout cursor so end_child can restore it.
struct RegionFrame {
  Id id = 0;
  Rect outer;          // the region on screen, scrollbar included
  Rect inner;          // where items show (outer minus padding and scrollbar): the clip rectangle
  float origin_y = 0;  // top of the content: inner.y0 - scroll
  bool scrollbar = false;
  // the enclosing level's cursor
  Rect content_rect;
  float cursor_y = 0, indent = 0, line_y = 0, line_height = 0, same_line_x = -1;
  float cursor_max_x = 0, cursor_max_y = 0;
};

struct WindowState {
  // --- persistent, across frames ---
  Id id = 0;
  int layer = 1;            // ui::Layer, set by each begin
  unsigned flags = 0;       // ui::WindowFlags of the last begin
  bool no_bring_to_front = false;
  Vec2 content_extent;      // last frame: width and height of the body's items from its origin
  Vec2 content_extent_scratch;  // this frame's, copied to content_extent by end_window
  bool appearing = true;    // not shown last frame (auto-sized windows skip drawing this frame)
  std::string title;        // shown text of the title label
  Vec2 pos, size;           // set from begin_window's arguments on first use, then moved by the user
  std::uint64_t last_frame = 0;  // the frame it was last begun in (hidden when not this frame's)
  Vec2 drag_offset;         // mouse − pos when the title bar was pressed
  Storage storage;
  DrawList draw_list;

  // --- this frame, valid from begin_window on (and read next frame for hit-testing) ---
  Rect rect;          // the whole window
  Rect title_rect;    // empty without a title bar
  Rect content_rect;  // where items go, and their clip rectangle: rect minus title and padding

  // --- layout cursor; invariant: items never start left of content_rect.x0 + indent ---
  float cursor_y = 0;        // top of the next new line
  float indent = 0;          // offset of new lines from content_rect.x0
  float line_y = 0;          // top of the current line
  float line_height = 0;     // tallest item on the current line
  float same_line_x = -1;    // >= 0: the next item continues the current line at this x
  Rect last_item;            // rectangle of the last item laid out
  Id last_item_id = 0;       // its id (0 for items without one, like text)
  float cursor_max_x = 0;    // right and bottom edge of everything laid out in the current region
  float cursor_max_y = 0;
  std::vector<RegionFrame> regions;  // scroll regions, innermost last
  bool skip_drawing = false;         // laid out but not drawn this frame (see `appearing`)
};

}  // namespace ui
