// Popups and tooltips: windows begun inside the window that opens them, drawn above every
// floating window (Context's popup and tooltip layers).
//
// Popups (a combo's list, a menu):
//   if (ui::button(ctx, "Panels")) ui::open_popup(ctx, "panels");
//   if (ui::begin_popup(ctx, "panels")) { ...items...; ui::end_popup(ctx); }
// A popup stays open until a press lands outside it (and outside the popups it opened),
// Escape, close_current_popup, or a frame in which its begin_popup is not called. Open popups
// are a stack: a popup opened from inside another keeps its parent open. The popup's id comes
// from the ID stack where open_popup is called, so call both with the same label in the same
// scope. A press that closes a popup cannot reopen it in the same frame (the item that opened
// it toggles it): open on the press, not on the click.
//
// Tooltips: begin_tooltip/end_tooltip around any items, or set_tooltip(text), usually after an
// item when ctx.is_item_hovered(). Placed below-right of the mouse, kept on the display,
// sized to their content, never hovered.
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

// Opens popup `label` at the mouse (or at `pos` when given: x, y >= 0), at least `min_width`
// wide. Does nothing while it is open, or when this frame's press just closed it.
void open_popup(Context& ctx, std::string_view label, Vec2 pos = {-1.0f, -1.0f}, float min_width = 0.0f);
bool is_popup_open(const Context& ctx, std::string_view label);
// True when popup `label` is open: its window is begun (pair with end_popup only then).
bool begin_popup(Context& ctx, std::string_view label);
void end_popup(Context& ctx);
// Closes the popup being built (from inside its begin_popup/end_popup) and those it opened.
void close_current_popup(Context& ctx);

void begin_tooltip(Context& ctx);
// A tooltip with its top-left at `pos` instead of beside the mouse.
void begin_tooltip(Context& ctx, Vec2 pos);
void end_tooltip(Context& ctx);
void set_tooltip(Context& ctx, std::string_view text);

}  // namespace ui
