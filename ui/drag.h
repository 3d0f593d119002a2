// Drag fields: a framed number that a horizontal mouse drag changes, for values without a
// natural track (a scale factor, an offset) or ranges too wide for a slider.
//
// While the field is held, each pixel the mouse moves right adds `speed` (left subtracts);
// Shift makes it 10 times faster, Alt 10 times slower. Integers move in whole steps: the
// fraction of a step a slow drag has covered is carried to the next frame, so a drag of
// 1 / speed pixels always makes one step. With min < max the value is clamped to [min, max]
// (it stops at the bound and moves again as soon as the mouse turns back); otherwise it is
// unbounded. A ctrl-click or a double-click (two presses within detail::kDoubleClickTime)
// turns the field into a text field: Enter commits the typed value (clamped likewise), Escape
// cancels. The cursor shows ResizeEW while the field is hovered or held. True on the frames
// the value changed.
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

bool drag_float(Context& ctx, std::string_view label, float* value, float speed = 1.0f, float min = 0.0f,
                float max = 0.0f, const char* format = "%.3f");
bool drag_int(Context& ctx, std::string_view label, int* value, float speed = 1.0f, int min = 0, int max = 0,
              const char* format = "%d");

namespace detail {
// Both on doubles, the frame `frame_w` wide (<= 0: the default item width). `format` takes an
// int when `integer`.
bool drag_scalar(Context& ctx, std::string_view label, double* value, double speed, double min, double max,
                 const char* format, bool integer, float frame_w = 0.0f);
}  // namespace detail

}  // namespace ui
