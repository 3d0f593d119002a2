// The widgets: functions of (context, label, value) called every frame inside a window.
// Each lays itself out with layout_item, hit-tests with Context::interact (the hot/active
// rules), draws into the window's draw list and returns what happened this frame.
//
// Labels follow the ID conventions of id.h: "Apply##left" shows "Apply".
//
// Larger widgets have headers of their own: drag.h (drag fields), combo.h, tree.h (collapsing
// headers, tree nodes), color.h (swatches, colour editor), table.h (tables, list clipper).
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

// A line (or lines, split at '\n') of text.
void text(Context& ctx, std::string_view utf8);
void text_disabled(Context& ctx, std::string_view utf8);
// Text broken at spaces into lines no wider than the content width (a long message in a
// narrow panel); '\n' breaks too. wrapped_line_count: how many lines it makes at `width`.
void text_wrapped(Context& ctx, std::string_view utf8);
void text_wrapped_disabled(Context& ctx, std::string_view utf8);
int wrapped_line_count(const Context& ctx, std::string_view utf8, float width);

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
// Both sliders step with the Left/Right arrows while the mouse is over them (or they are held):
// 1 for slider_int, a hundredth of the range for slider_float (Context::take_key: the
// window-wide arrow keys then do nothing that frame).

// A slider whose value, steps and typed numbers are the caller's: a sequence of levels on a
// track that is not linear in them (a hull's faces on a geometric track). `position` in [0, 1]
// places the grab; `shown_text` is drawn on it; a ctrl-click turns it into a field that starts
// with `typed_text`. What the user did this frame comes back; the caller moves its value and
// passes the new position next frame.
struct SliderSteps {
  bool dragged = false;      // pressed or dragged to `position`, in [0, 1]
  double position = 0;
  int step = 0;              // Left/Right arrows (auto-repeats count) and, with wheel_steps,
                             // the wheel while hovered (up: +1): the steps asked for
  bool typed = false;        // Enter on the field: `typed_value`, the number as typed
  double typed_value = 0;
  bool typed_invalid = false;  // Enter on a field that holds no number
};
SliderSteps slider_steps(Context& ctx, std::string_view label, double position, std::string_view shown_text,
                         std::string_view typed_text, bool wheel_steps = true);

// A number field: a click starts editing (all selected), Enter commits, Escape cancels.
// True on the frame a committed value changed it.
bool input_float(Context& ctx, std::string_view label, float* value, const char* format = "%.3f");
bool input_int(Context& ctx, std::string_view label, int* value);

// A one-line text field (a path, a name): a click starts editing (all selected), Enter commits
// into *value, Escape cancels, a press elsewhere commits. True on the frame Enter (or that
// press) committed, changed or not: the caller acts on it ("open this path").
bool input_text(Context& ctx, std::string_view label, std::string* value);

// A horizontal line across the content width.
void separator(Context& ctx);

// A round button showing `active` with a dot; true on the frame it is clicked. The second
// form sets *value = v_button on a click (a group of them sharing `value` is exclusive).
bool radio_button(Context& ctx, std::string_view label, bool active);
bool radio_button(Context& ctx, std::string_view label, int* value, int v_button);

// A row of text that highlights when hovered or `selected`; true on the frame it is clicked.
// size.x <= 0: the content width (at least the text's); size.y <= 0: one text line. Its hit
// area extends half the vertical item spacing above and below, so stacked rows leave no gap.
// Inside a popup (a combo's list, a menu) a click also closes the popup.
bool selectable(Context& ctx, std::string_view label, bool selected, Vec2 size = {});

// A bar filled to `fraction` (clamped to [0, 1]; NaN shows empty) with `overlay` centred on it,
// or the percentage when `overlay` is empty. size.x < 0: the content width; 0: the default item
// width. size.y <= 0: a frame's height. Not an item (no id), but the last item for tooltips.
void progress_bar(Context& ctx, float fraction, Vec2 size = {-1.0f, 0.0f}, std::string_view overlay = "");

// After any item: shows `text` as a tooltip once the mouse has rested on the item for `delay`
// seconds (measured by Context::delta_time, i.e. ctx.input.time; 0: at once). True on the
// frames it is shown. One hover timer per window: moving to another item restarts it.
constexpr float kTooltipDelay = 0.4f;
bool item_tooltip(Context& ctx, std::string_view text, float delay = kTooltipDelay);

}  // namespace ui
