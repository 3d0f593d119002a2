// The single-line text field behind ctrl-click on a slider and the input number fields.
// Its state is Context::text_edit (one field edits at a time).
//
// Keys: typed characters insert at the cursor (with `numeric`, only 0-9 . + - e E);
// Backspace, Delete, Left, Right, Home, End edit and move; Enter commits; Escape cancels;
// a left press outside the field commits. Right after text_edit_begin the whole text is
// selected: the first typed character or Backspace/Delete replaces it. Ctrl+A selects all,
// Ctrl+C / Ctrl+X copy / cut through Context::set_clipboard_text, Ctrl+V pastes.
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

enum class TextEditResult { Editing, Committed, Cancelled };

// Starts editing field `id` with `initial` text, all selected.
void text_edit_begin(Context& ctx, Id id, std::string_view initial);

// One frame of field `id` (which must be ctx.text_edit.id) drawn in `frame`. On Committed the
// text is ctx.text_edit.buffer; on Committed or Cancelled the edit has ended (text_edit.id = 0).
TextEditResult text_edit_field(Context& ctx, Id id, const Rect& frame, bool numeric);

}  // namespace ui
