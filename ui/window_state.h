// What the context keeps for one window, found by the id of its title: the persistent part
// (position, size, per-item storage, its draw list's buffers) and the layout cursor that
// begin_window resets and the widgets advance.
#pragma once

#include <cstdint>
#include <string>

#include "ui/draw_list.h"
#include "ui/storage.h"
#include "ui/types.h"

namespace ui {

struct WindowState {
  // --- persistent, across frames ---
  Id id = 0;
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
};

}  // namespace ui
