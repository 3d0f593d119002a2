// Combo boxes: a framed box showing the current choice and an arrow; a press opens a list of
// choices in a popup just below it, at least as wide as the box.
//
//   if (ui::begin_combo(ctx, "Mode", modes[mode])) {
//     for (int i = 0; i < n; ++i) if (ui::selectable(ctx, modes[i], i == mode)) mode = i;
//     ui::end_combo(ctx);
//   }
//
// The list opens on the press (see popup.h: a press on the box while the list is open closes
// it and does not reopen it). A selectable clicked in the list closes it; a press outside it or
// Escape closes it without a choice. The list is auto-sized, so it is drawn from the frame after
// it opens.
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

// The box (label on its right); true while the list is open: then add its items and call
// end_combo. The list's popup has the label's id.
bool begin_combo(Context& ctx, std::string_view label, std::string_view preview);
void end_combo(Context& ctx);

// A combo over `count` fixed strings; *current is the chosen index (out of range: nothing
// shown). True on the frame a click chose a different item.
bool combo(Context& ctx, std::string_view label, int* current, const char* const items[], int count);

}  // namespace ui
