#include "ui/text_edit.h"

#include <cmath>

#include "ui/utf8.h"

namespace ui {
namespace {

bool accept(std::uint32_t cp, bool numeric) {
  if (cp < 0x20 || cp == 0x7F) return false;  // control characters come as keys
  if (!numeric) return true;
  return (cp >= '0' && cp <= '9') || cp == '.' || cp == '+' || cp == '-' || cp == 'e' || cp == 'E';
}

std::size_t next_boundary(const std::string& s, std::size_t i) {
  if (i >= s.size()) return s.size();
  const char* p = s.data() + i;
  utf8_decode(p, s.data() + s.size());
  return static_cast<std::size_t>(p - s.data());
}

}  // namespace

void text_edit_begin(Context& ctx, Id id, std::string_view initial) {
  TextEditState& te = ctx.text_edit;
  te.id = id;
  te.buffer.assign(initial.data(), initial.size());
  te.cursor = te.buffer.size();
  te.select_all = true;
  te.scroll_x = 0.0f;
  ctx.mark_text_edit_alive();
}

TextEditResult text_edit_field(Context& ctx, Id id, const Rect& frame, bool numeric) {
  TextEditState& te = ctx.text_edit;
  ctx.mark_text_edit_alive();
  // Keep the field an item so a press inside it is owned by it (not by what lies below).
  ctx.interact(id, frame);

  if (ctx.key_pressed(Key::Escape)) {
    te.id = 0;
    return TextEditResult::Cancelled;
  }
  auto clear_selection_for_edit = [&] {
    if (te.select_all) {
      te.buffer.clear();
      te.cursor = 0;
      te.select_all = false;
    }
  };
  // The clipboard (the only selection is all of the text): Ctrl+A selects all, Ctrl+C copies
  // the text, Ctrl+X cuts it when all is selected, Ctrl+V pastes at the cursor (filtered like
  // typing). Typed characters are ignored while Ctrl is down.
  std::string pasted;
  if (ctx.input.ctrl) {
    if (ctx.key_pressed(Key::A)) te.select_all = true;
    if ((ctx.key_pressed(Key::C) || ctx.key_pressed(Key::X)) && ctx.set_clipboard_text) ctx.set_clipboard_text(te.buffer);
    if (ctx.key_pressed(Key::X) && te.select_all) clear_selection_for_edit();
    if (ctx.key_pressed(Key::V) && ctx.get_clipboard_text) pasted = ctx.get_clipboard_text();
  }
  // Typed (or pasted) characters.
  const std::string& typed = ctx.input.ctrl ? pasted : ctx.input.text;
  for (const char *p = typed.data(), *end = p + typed.size(); p < end;) {
    const std::uint32_t cp = utf8_decode(p, end);
    if (!accept(cp, numeric)) continue;
    clear_selection_for_edit();
    std::string encoded;
    utf8_append(encoded, cp);
    te.buffer.insert(te.cursor, encoded);
    te.cursor += encoded.size();
  }
  // The editing keys act once per press, a held key's auto-repeats included.
  for (int i = ctx.key_presses(Key::Backspace); i > 0; --i) {
    if (te.select_all) {
      clear_selection_for_edit();
    } else if (te.cursor > 0) {
      const std::size_t prev = utf8_previous(te.buffer, te.cursor);
      te.buffer.erase(prev, te.cursor - prev);
      te.cursor = prev;
    }
  }
  for (int i = ctx.key_presses(Key::Delete); i > 0; --i) {
    if (te.select_all) {
      clear_selection_for_edit();
    } else if (te.cursor < te.buffer.size()) {
      te.buffer.erase(te.cursor, next_boundary(te.buffer, te.cursor) - te.cursor);
    }
  }
  for (int i = ctx.key_presses(Key::Left); i > 0; --i) {
    te.cursor = te.select_all ? 0 : utf8_previous(te.buffer, te.cursor);
    te.select_all = false;
  }
  for (int i = ctx.key_presses(Key::Right); i > 0; --i) {
    te.cursor = te.select_all ? te.buffer.size() : next_boundary(te.buffer, te.cursor);
    te.select_all = false;
  }
  if (ctx.key_pressed(Key::Home)) te.cursor = 0, te.select_all = false;
  if (ctx.key_pressed(Key::End)) te.cursor = te.buffer.size(), te.select_all = false;

  // Commit after this frame's typing: one slow frame can hold the last characters and Enter
  // together (a fast typist, or xdotool under load), and those characters belong to the value.
  if (ctx.key_pressed(Key::Enter) ||
      (ctx.mouse_pressed(kMouseLeft) && !frame.contains(ctx.mouse_pos()))) {
    te.id = 0;
    return TextEditResult::Committed;
  }

  // Draw: frame, selection, text, cursor bar.
  const Style& m = ctx.metrics();
  const Font& font = ctx.font();
  DrawList& dl = ctx.current_window()->draw_list;
  dl.add_rect_filled(frame, m.frame_bg_active, m.frame_rounding);
  // A text longer than the field scrolls so that the cursor stays in view (all of it selected:
  // its end), keeping the scroll while the cursor is visible.
  const float avail = std::max(1.0f, frame.width() - 2.0f * m.frame_padding_x);
  const float text_w = font.text_width(te.buffer);
  const float cursor_x = font.text_width(std::string_view(te.buffer).substr(0, te.cursor));
  if (te.select_all) {
    te.scroll_x = text_w - avail;
  } else {
    if (cursor_x - te.scroll_x > avail - 1.0f) te.scroll_x = cursor_x - avail + 1.0f;
    if (cursor_x < te.scroll_x) te.scroll_x = cursor_x;
  }
  te.scroll_x = std::round(std::clamp(te.scroll_x, 0.0f, std::max(0.0f, text_w - avail + 1.0f)));
  const Vec2 text_pos{frame.x0 + m.frame_padding_x - te.scroll_x, frame.y0 + m.frame_padding_y};
  dl.push_clip_rect(frame);
  if (te.select_all && !te.buffer.empty()) {
    dl.add_rect_filled({text_pos.x, text_pos.y, text_pos.x + font.text_width(te.buffer),
                        text_pos.y + font.line_height()},
                       m.text_selection);
  }
  dl.add_text(font, text_pos, m.text, te.buffer);
  if (!te.select_all) {
    const float x = std::round(text_pos.x + font.text_width(std::string_view(te.buffer).substr(0, te.cursor)));
    dl.add_rect_filled({x, text_pos.y, x + std::max(1.0f, std::round(ctx.input.content_scale)),
                        text_pos.y + font.line_height()},
                       m.text);
  }
  dl.pop_clip_rect();
  return TextEditResult::Editing;
}

}  // namespace ui
