// Windows and the layout of items inside them (rows top to bottom, same_line, indent,
// spacing). Every widget asks layout_item() for its rectangle; the cursor then moves down.
//
// Layout rules:
//   * a new line starts at x = content_rect.x0 + indent, y = the previous line's bottom plus
//     the vertical item spacing;
//   * same_line() puts the next item right of the last one, at the top of the same line; the
//     line is as tall as its tallest item;
//   * items are clipped to the window's content rectangle (a command of their own in the
//     window's draw list); items outside it are laid out but need not be drawn.
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

enum WindowFlags : unsigned {
  kWindowNone = 0,
  kWindowNoTitleBar = 1u << 0,
  kWindowNoMove = 1u << 1,       // the title bar does not drag the window
  kWindowNoResize = 1u << 2,     // no grip in the lower-right corner
  kWindowNoScrollbar = 1u << 3,  // content taller than the window is clipped, not scrolled
  kWindowAutoSize = 1u << 4,     // size follows last frame's content (popups, tooltips)
  kWindowDocked = 1u << 5,       // placed by a dock space: square, no title bar, no move/resize
  kWindowPopup = 1u << 6,        // in the popup layer (ui/popup.h)
  kWindowTooltip = 1u << 7,      // in the tooltip layer, never hovered
  kWindowNoBringToFront = 1u << 8,  // a press does not raise it (a dock space's host)
  kWindowNoBackground = 1u << 9,     // no fill, no border (overlays)
};
// A docked window keeps its title strip (unless kWindowNoTitleBar) but draws nothing there:
// the dock space draws its tab bar into WindowState::title_rect.

// Begins window `title` (the "##"/"###" conventions apply: its id is the title's hash). On the
// first frame it is created at `pos` with `size`; afterwards it keeps the position and size the
// user dragged it to (title bar; grip in the lower-right corner), unless
// Context::set_next_window_rect placed it. Draws the background, title bar and border, and
// begins the body: a scroll region with a vertical scrollbar when last frame's content was
// taller than the body. Windows nest (a popup inside the window that opened it). Always pair
// with end_window. Returns true (the window is visible).
bool begin_window(Context& ctx, std::string_view title, Vec2 pos, Vec2 size,
                  unsigned flags = kWindowNone);
void end_window(Context& ctx);

// --- scroll regions ---
// A child region of `size` (x <= 0: the content width; y <= 0: down to the bottom of the
// enclosing region) laid out as one item, with its own scroll offset and scrollbar. The wheel
// scrolls the innermost region under the mouse that can scroll. Pair with end_child.
void begin_child(Context& ctx, std::string_view label, Vec2 size, bool border = true);
void end_child(Context& ctx);
// The current region's scroll offset (pixels from the top) and its content height last frame.
float scroll_y(const Context& ctx);
float scroll_max_y(const Context& ctx);
void set_scroll_y(Context& ctx, float y);

// The rectangle of the next item of `size`, advancing the cursor. Needs a current window.
Rect layout_item(Context& ctx, Vec2 size);

// The next item continues the current line, `spacing` pixels right of the last item
// (negative: the style's horizontal item spacing).
void same_line(Context& ctx, float spacing = -1.0f);
// Ends a same_line run and adds an empty line of text height.
void new_line(Context& ctx);
// Vertical gap of the style's item spacing.
void spacing(Context& ctx);
// Moves the start of new lines right (left) by `width` (<= 0: the style's indent spacing).
void indent(Context& ctx, float width = 0.0f);
void unindent(Context& ctx, float width = 0.0f);

// Width available to the next item on a new line, and the default widget width.
float content_width(const Context& ctx);
float item_width(const Context& ctx);

}  // namespace ui
