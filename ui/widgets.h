// The widgets: functions of (context, label, value) called every frame inside a window.
// Each lays itself out with layout_item, hit-tests with Context::interact (the hot/active
// rules), draws into the window's draw list and returns what happened this frame.
//
// Labels follow the ID conventions of id.h: "Apply##left" shows "Apply".
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

// A line (or lines, split at '\n') of text.
void text(Context& ctx, std::string_view utf8);
void text_disabled(Context& ctx, std::string_view utf8);

// True on the frame the left button is released over the button after a press on it.
bool button(Context& ctx, std::string_view label);

// Toggles *value on a click; true on the frame it changed.
bool checkbox(Context& ctx, std::string_view label, bool* value);

// Drag to set a value in [min, max] (clamped, also when dragged past either end). A
// ctrl-click turns the slider into a text field: Enter commits the typed value (clamped),
// Escape cancels. True on the frames the value changed. `format` is printf's, for the shown
// value ("%.3f", "%d").
bool slider_float(Context& ctx, std::string_view label, float* value, float min, float max,
                  const char* format = "%.3f");
bool slider_int(Context& ctx, std::string_view label, int* value, int min, int max,
                const char* format = "%d");

// A number field: a click starts editing (all selected), Enter commits, Escape cancels.
// True on the frame a committed value changed it.
bool input_float(Context& ctx, std::string_view label, float* value, const char* format = "%.3f");
bool input_int(Context& ctx, std::string_view label, int* value);

// A horizontal line across the content width.
void separator(Context& ctx);

}  // namespace ui
