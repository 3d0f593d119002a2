// The UI context: one per application window. It holds the frame's input, the ID stack, the
// hot/active item, the windows' state and draw lists, and the font.
//
// A frame:
//   ctx.input.mouse_pos = ...; ctx.input.mouse_down[0] = ...;   // the platform fills input
//   ctx.begin_frame();
//   ui::begin_window(ctx, "Stats", {20, 20}, {300, 200});
//   if (ui::button(ctx, "Reset")) ...;
//   ui::end_window(ctx);
//   ctx.end_frame();
//   backend_draw(ctx.draw_data());
//
// Windows nest: a popup, a tooltip or a combo's list is begun inside the window that opens it
// (a stack of current windows; each has its own draw list and ID seed). Windows live in
// layers, drawn and hit-tested in this order, back to front:
//   kLayerDocked   windows placed by a dock space (ui/dock.h), behind everything floating
//   kLayerFloating ordinary windows; a press brings one to the front of this layer
//   kLayerPopup    popups (menus, combo lists), in the order they were opened
//   kLayerTooltip  tooltips, never hovered
//
// Hot/active rules (the heart of immediate-mode interaction):
//   * hot: the item under the mouse, in the window under the mouse, while no other item is
//     active. Recomputed every frame (hot_id() is 0 until an item claims it).
//   * active: a left press on the hot item makes it active. It stays active while the button
//     is held, wherever the mouse goes (a slider dragged past its end keeps dragging); the
//     release clears it. An active item that is not submitted in a frame is cleared at
//     end_frame. A press on no item makes a reserved "void" id active until release, so
//     dragging from empty space over a button does not make the button hot.
//   * duplicate ids among the items of one frame are counted (in every build type) and the
//     first duplicate's label kept: duplicate_id_count(), first_duplicate_label().
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "ui/draw_list.h"
#include "ui/font.h"
#include "ui/id.h"
#include "ui/id_set.h"
#include "ui/style.h"
#include "ui/types.h"
#include "ui/window_state.h"

namespace ui {

enum class Key : int {
  Tab, Left, Right, Up, Down, Home, End, Backspace, Delete, Enter, Escape, A, C, V, X,
  // The application's shortcuts: letters and digits by their position on a US keyboard
  // (pressed with or without Ctrl; a panel acts on them only while no text field edits,
  // Context::shortcuts_available), the function key F1, page up/down and the space bar.
  E, F, O, R, S, T, Digit1, Digit3, Digit7, F1, PageUp, PageDown, Space,
  Count
};
enum Layer : int { kLayerDocked = 0, kLayerFloating = 1, kLayerPopup = 2, kLayerTooltip = 3, kLayerCount = 4 };
enum MouseButton : int { kMouseLeft = 0, kMouseRight = 1, kMouseMiddle = 2, kMouseButtonCount = 3 };

// What the platform layer tells the context each frame. State fields (positions, held
// buttons and keys) persist until changed; per-frame fields (wheel, text, key_repeats) are
// emptied by end_frame. Pressed/released are derived by begin_frame from the change in the held
// state, plus the held keys' repeats.
struct Input {
  Vec2 mouse_pos{-1e30f, -1e30f};  // framebuffer pixels; far away when the mouse is outside
  bool mouse_down[kMouseButtonCount] = {};
  Vec2 wheel;                      // this frame's scroll, in lines (per-frame)
  bool key_down[static_cast<int>(Key::Count)] = {};
  bool ctrl = false, shift = false, alt = false;
  std::string text;                // characters typed this frame, UTF-8 (per-frame)
  std::uint8_t key_repeats[static_cast<int>(Key::Count)] = {};  // auto-repeats of held keys (per-frame)
  double time = 0.0;               // seconds, monotonic
  Vec2 display_size{1280.0f, 720.0f};  // framebuffer pixels
  float content_scale = 1.0f;      // 2 on a HiDPI screen: sizes and the font scale by it

  void set_key(Key k, bool down) { key_down[static_cast<int>(k)] = down; }
};

// The mouse cursor the UI wants this frame (the platform layer shows it).
enum class Cursor : int { Arrow, TextInput, Hand, ResizeEW, ResizeNS, ResizeAll, Count };

// The frame's output: the visible windows' draw lists, back to front.
struct DrawData {
  std::vector<const DrawList*> lists;
  Vec2 display_size;
  std::size_t total_vertices = 0;
  std::size_t total_indices = 0;
};

// What one item's hit test gives its widget this frame.
struct ItemInteraction {
  bool hovered = false;   // hot: under the mouse and nothing else active
  bool held = false;      // active and the left button still down
  bool pressed = false;   // became active this frame
  bool released = false;  // was active and the button went up this frame
  bool clicked = false;   // released while over the item
};

// The one text field being edited (a ctrl-clicked slider, an input number field).
struct TextEditState {
  Id id = 0;                 // 0: nothing is being edited
  std::string buffer;        // UTF-8
  std::size_t cursor = 0;    // byte offset into buffer, on a code point boundary
  bool select_all = false;   // the next edit replaces the whole buffer
  float scroll_x = 0.0f;     // pixels of the text scrolled out on the left (long text)
};

class Context {
 public:
  explicit Context(FontConfig font_config = {});

  Input input;
  Style style;                 // logical sizes; metrics() is this × content scale
  TextureId font_texture = 0;  // set by the backend once it has uploaded font().atlas_alpha()

  // --- platform hooks ---
  // Widgets set the cursor they want while hot or active; begin_frame resets it to Arrow.
  Cursor cursor = Cursor::Arrow;
  // The system clipboard, set by the platform layer (unset: copy and paste do nothing).
  std::function<std::string()> get_clipboard_text;
  std::function<void(const std::string&)> set_clipboard_text;

  void begin_frame();
  void end_frame();
  const DrawData& draw_data() const { return draw_data_; }
  std::uint64_t frame() const { return frame_; }
  float delta_time() const { return delta_time_; }

  // --- input, as seen this frame ---
  bool mouse_down(int button = kMouseLeft) const { return input.mouse_down[button]; }
  bool mouse_pressed(int button = kMouseLeft) const { return mouse_pressed_[button]; }
  bool mouse_released(int button = kMouseLeft) const { return mouse_released_[button]; }
  Vec2 mouse_pos() const { return input.mouse_pos; }
  Vec2 mouse_delta() const { return mouse_delta_; }
  bool key_down(Key k) const { return input.key_down[static_cast<int>(k)]; }
  bool key_pressed(Key k) const { return key_presses_[static_cast<int>(k)] != 0; }
  // Presses this frame, the held key's auto-repeats included: what an editing key acts on.
  int key_presses(Key k) const { return key_presses_[static_cast<int>(k)]; }
  // A key press goes to one taker a frame, as the wheel does: the first (a hovered slider's
  // arrow step) takes it, the window-wide shortcut after it finds it taken. True when `k` was
  // pressed this frame (auto-repeats count), shortcuts are available and nothing took it yet;
  // it is then taken. A text field does not call it (it reads key_presses itself).
  bool take_key(Key k) {
    if (!key_pressed(k) || key_taken_[static_cast<int>(k)] || !shortcuts_available()) return false;
    key_taken_[static_cast<int>(k)] = true;
    return true;
  }
  bool key_taken(Key k) const { return key_taken_[static_cast<int>(k)]; }

  // --- ID stack: ids are hashes of labels seeded by the top of the stack ---
  Id get_id(std::string_view label) const { return hash_label(label, id_stack_.back()); }
  Id get_id(int value) const { return hash_int(value, id_stack_.back()); }
  void push_id(std::string_view label) { id_stack_.push_back(get_id(label)); }
  void push_id(int value) { id_stack_.push_back(get_id(value)); }
  void push_id_seed(Id seed) { id_stack_.push_back(seed); }
  void pop_id();
  std::size_t id_stack_depth() const { return id_stack_.size(); }

  // --- items ---
  // Records that item `id` (labelled `label`) exists this frame; counts it when another item
  // already used the id this frame. Returns false for a duplicate.
  bool register_item(Id id, std::string_view label);
  // The hot/active rules above, for item `id` occupying `bb` in the current window.
  ItemInteraction interact(Id id, const Rect& bb);
  Id hot_id() const { return hot_id_; }
  Id active_id() const { return active_id_; }
  void set_active(Id id) { active_id_ = id, active_alive_ = id != 0; }
  void clear_active() { active_id_ = 0; }
  static constexpr Id kVoidId = 0x766f6964;  // active while a press on no item is held
  int duplicate_id_count() const { return duplicate_count_; }
  const std::string& first_duplicate_label() const { return first_duplicate_label_; }
  Id last_item_id() const;
  // True when the mouse is over the last item of the current window (and its clip rectangle)
  // and no other item is active: what a tooltip asks.
  bool is_item_hovered() const;

  // Scripted input against a real window (tests that drive the application with xdotool):
  // with item_log_enabled, every labelled item's rectangle this frame, in submission order
  // (widgets log themselves; custom items call log_item). Off by default: it costs a string a
  // widget.
  struct LoggedItem {
    std::string label;  // the shown text of the label ("Apply" for "Apply##left")
    Rect rect;
  };
  bool item_log_enabled = false;
  const std::vector<LoggedItem>& item_log() const { return item_log_; }
  void log_item(std::string_view label, const Rect& rect);
  // The label of the item registered last (widgets log it with their rectangle).
  std::string_view last_registered_label() const { return last_label_; }

  // The wheel goes to one scroll target a frame: the innermost one under the mouse asks first
  // (scroll regions end inside out; an image view or a plot zooms before its window scrolls).
  bool wheel_available() const { return !wheel_consumed_ && (input.wheel.x != 0.0f || input.wheel.y != 0.0f); }
  void consume_wheel() { wheel_consumed_ = true; }

  // --- text editing (one field at a time) ---
  TextEditState text_edit;
  void mark_text_edit_alive() { text_edit_alive_ = true; }
  // True while no text field edits: a plain letter, digit or arrow is then a shortcut, not text.
  bool shortcuts_available() const { return text_edit.id == 0; }

  // --- windows: state found by id, z-order back to front ---
  WindowState* find_window(Id id);
  const WindowState* find_window(Id id) const;
  // The window `id`, created at `pos` with `size` if new, in `layer`; made current (pushed on
  // the window stack), its id pushed as the seed of a fresh ID stack. Pair with
  // end_window_state, which returns to the enclosing window and its ID stack.
  WindowState& begin_window_state(Id id, Vec2 pos, Vec2 size, int layer = kLayerFloating);
  void end_window_state();
  WindowState* current_window() { return current() < 0 ? nullptr : &windows_[static_cast<std::size_t>(current())]; }
  const WindowState* current_window() const {
    return current() < 0 ? nullptr : &windows_[static_cast<std::size_t>(current())];
  }
  bool is_current_window_hovered() const { return current() >= 0 && current() == hovered_; }
  bool is_window_hovered(Id id) const { return hovered_ >= 0 && windows_[static_cast<std::size_t>(hovered_)].id == id; }
  // The window under the mouse (from last frame's rectangles), or 0.
  Id hovered_window_id() const { return hovered_ < 0 ? 0 : windows_[static_cast<std::size_t>(hovered_)].id; }
  // Front-most window of its layer (the one that last took a press).
  bool is_current_window_focused() const;
  void bring_window_to_front(Id id);
  std::size_t window_count() const { return windows_.size(); }
  std::size_t window_depth() const { return window_stack_.size(); }

  // The next begin_window uses this rectangle (a dock space places its windows this way).
  void set_next_window_rect(const Rect& r) { next_window_rect_ = r, has_next_window_rect_ = true; }
  bool take_next_window_rect(Rect* r) {
    if (!has_next_window_rect_) return false;
    *r = next_window_rect_;
    has_next_window_rect_ = false;
    return true;
  }

  // --- popups (ui/popup.h): a stack of open popups, each remembered by id ---
  struct OpenPopup {
    Id id = 0;
    Vec2 pos;              // where it opens (top-left), display pixels
    float min_width = 0;   // a combo's list is at least as wide as the combo
    std::uint64_t opened_frame = 0;
    Id window = 0;         // its window's id once begun
  };
  std::vector<OpenPopup>& popup_stack() { return popup_stack_; }
  // True for a popup that this frame's press (or Escape) closed: a press on the item that
  // opened it must not open it again in the same frame.
  bool popup_closed_this_frame(Id id) const;
  const std::vector<OpenPopup>& popup_stack() const { return popup_stack_; }

  // --- look ---
  const Font& font() const { return font_; }
  const Style& metrics() const { return metrics_; }
  // The height of a framed widget (button, slider): one text line plus vertical padding.
  float frame_height() const { return font_.line_height() + 2.0f * metrics_.frame_padding_y; }

 private:
  void bring_to_front(int window);
  int current() const { return window_stack_.empty() ? -1 : window_stack_.back().window; }

  FontConfig font_config_;
  Font font_;
  float font_scale_ = -1.0f;  // the content scale the font was built for (-1: not built)
  Style metrics_;

  std::uint64_t frame_ = 0;
  double prev_time_ = 0.0;
  float delta_time_ = 0.0f;
  bool prev_mouse_down_[kMouseButtonCount] = {};
  bool mouse_pressed_[kMouseButtonCount] = {};
  bool mouse_released_[kMouseButtonCount] = {};
  bool prev_key_down_[static_cast<int>(Key::Count)] = {};
  int key_presses_[static_cast<int>(Key::Count)] = {};
  bool key_taken_[static_cast<int>(Key::Count)] = {};
  Vec2 prev_mouse_pos_;
  bool has_prev_mouse_ = false;
  Vec2 mouse_delta_;

  std::vector<Id> id_stack_;  // invariant: never empty; [0] is kIdRootSeed

  Id hot_id_ = 0;
  Id active_id_ = 0;
  bool active_alive_ = false;  // the active item called interact() this frame
  bool text_edit_alive_ = false;
  IdSet frame_ids_;
  int duplicate_count_ = 0;
  std::string first_duplicate_label_;

  std::vector<WindowState> windows_;  // flat, found by id; indices are stable (never erased)
  std::vector<int> order_;            // indices into windows_, back to front, each once
  struct StackEntry {
    int window;                       // index into windows_
    std::vector<Id> saved_id_stack;   // the enclosing window's ID stack
  };
  std::vector<StackEntry> window_stack_;  // current window on top; empty between windows
  int hovered_ = -1;                  // topmost visible window under the mouse (last frame's rects)
  bool wheel_consumed_ = false;
  Rect next_window_rect_;
  bool has_next_window_rect_ = false;
  std::vector<OpenPopup> popup_stack_;
  std::vector<Id> closed_popups_;
  std::vector<LoggedItem> item_log_;
  std::string last_label_;

  DrawData draw_data_;
};

}  // namespace ui
