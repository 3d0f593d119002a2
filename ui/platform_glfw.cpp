#include "ui/platform_glfw.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <utility>

#include "ui/utf8.h"

namespace ui {
namespace {

// Window → platform, for the callbacks (the window user pointer belongs to the application).
std::vector<std::pair<GLFWwindow*, GlfwPlatform*>>& registry() {
  static std::vector<std::pair<GLFWwindow*, GlfwPlatform*>> table;
  return table;
}

GlfwPlatform* platform_of(GLFWwindow* w) {
  for (const auto& entry : registry())
    if (entry.first == w) return entry.second;
  return nullptr;
}

// -1: a key the UI does not use.
int key_slot(int glfw_key) {
  Key k;
  switch (glfw_key) {
    case GLFW_KEY_TAB: k = Key::Tab; break;
    case GLFW_KEY_LEFT: k = Key::Left; break;
    case GLFW_KEY_RIGHT: k = Key::Right; break;
    case GLFW_KEY_UP: k = Key::Up; break;
    case GLFW_KEY_DOWN: k = Key::Down; break;
    case GLFW_KEY_HOME: k = Key::Home; break;
    case GLFW_KEY_END: k = Key::End; break;
    case GLFW_KEY_BACKSPACE: k = Key::Backspace; break;
    case GLFW_KEY_DELETE: k = Key::Delete; break;
    case GLFW_KEY_ENTER: case GLFW_KEY_KP_ENTER: k = Key::Enter; break;
    case GLFW_KEY_ESCAPE: k = Key::Escape; break;
    // Letters by their position on a US keyboard (GLFW's key codes): the shortcuts Ctrl+A/C/V/X.
    case GLFW_KEY_A: k = Key::A; break;
    case GLFW_KEY_C: k = Key::C; break;
    case GLFW_KEY_V: k = Key::V; break;
    case GLFW_KEY_X: k = Key::X; break;
    case GLFW_KEY_E: k = Key::E; break;
    case GLFW_KEY_F: k = Key::F; break;
    case GLFW_KEY_O: k = Key::O; break;
    case GLFW_KEY_R: k = Key::R; break;
    case GLFW_KEY_S: k = Key::S; break;
    case GLFW_KEY_T: k = Key::T; break;
    case GLFW_KEY_1: case GLFW_KEY_KP_1: k = Key::Digit1; break;
    case GLFW_KEY_3: case GLFW_KEY_KP_3: k = Key::Digit3; break;
    case GLFW_KEY_7: case GLFW_KEY_KP_7: k = Key::Digit7; break;
    case GLFW_KEY_F1: k = Key::F1; break;
    case GLFW_KEY_PAGE_UP: k = Key::PageUp; break;
    case GLFW_KEY_PAGE_DOWN: k = Key::PageDown; break;
    case GLFW_KEY_SPACE: k = Key::Space; break;
    default: return -1;
  }
  return kMouseButtonCount + static_cast<int>(k);
}

// The static callbacks: ours first, then whatever the window had before install().
// on(args...) on the window's platform, then its previous callback `previous` with the same
// arguments when it had one.
using Previous = GlfwPlatform::PreviousCallbacks;
template <class... Args>
void forward(GLFWwindow* w, void (GlfwPlatform::*on)(Args...), void (*Previous::*previous)(GLFWwindow*, Args...),
             Args... args) {
  GlfwPlatform* p = platform_of(w);
  if (!p) return;
  (p->*on)(args...);
  if (const auto chained = p->previous().*previous) chained(w, args...);
}
void cb_cursor_pos(GLFWwindow* w, double x, double y) {
  forward(w, &GlfwPlatform::on_cursor_pos, &Previous::cursor_pos, x, y);
}
void cb_cursor_enter(GLFWwindow* w, int entered) {
  forward(w, &GlfwPlatform::on_cursor_enter, &Previous::cursor_enter, entered);
}
void cb_mouse_button(GLFWwindow* w, int button, int action, int mods) {
  forward(w, &GlfwPlatform::on_mouse_button, &Previous::mouse_button, button, action, mods);
}
void cb_scroll(GLFWwindow* w, double dx, double dy) {
  forward(w, &GlfwPlatform::on_scroll, &Previous::scroll, dx, dy);
}
void cb_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  forward(w, &GlfwPlatform::on_key, &Previous::key, key, scancode, action, mods);
}
void cb_char(GLFWwindow* w, unsigned int codepoint) {
  forward(w, &GlfwPlatform::on_char, &Previous::character, codepoint);
}
void cb_content_scale(GLFWwindow* w, float xs, float ys) {
  forward(w, &GlfwPlatform::on_content_scale, &Previous::content_scale, xs, ys);
}
void cb_focus(GLFWwindow* w, int focused) { forward(w, &GlfwPlatform::on_focus, &Previous::focus, focused); }

// A previous callback that is one of ours would call us again, forever.
template <typename F>
F unless_ours(F previous, F ours) {
  return previous == ours ? nullptr : previous;
}

}  // namespace

GlfwPlatform::~GlfwPlatform() { uninstall(); }

void GlfwPlatform::install(GLFWwindow* window, Context* ctx) {
  uninstall();
  if (!window || !ctx) return;
  // One platform per window: another one installed there steps aside first (so the chain of
  // previous callbacks never leads back into this file).
  if (GlfwPlatform* other = platform_of(window)) other->uninstall();
  window_ = window;
  ctx_ = ctx;
  registry().emplace_back(window, this);
  previous_.cursor_pos = unless_ours(glfwSetCursorPosCallback(window, cb_cursor_pos), &cb_cursor_pos);
  previous_.cursor_enter = unless_ours(glfwSetCursorEnterCallback(window, cb_cursor_enter), &cb_cursor_enter);
  previous_.mouse_button = unless_ours(glfwSetMouseButtonCallback(window, cb_mouse_button), &cb_mouse_button);
  previous_.scroll = unless_ours(glfwSetScrollCallback(window, cb_scroll), &cb_scroll);
  previous_.key = unless_ours(glfwSetKeyCallback(window, cb_key), &cb_key);
  previous_.character = unless_ours(glfwSetCharCallback(window, cb_char), &cb_char);
  previous_.content_scale =
      unless_ours(glfwSetWindowContentScaleCallback(window, cb_content_scale), &cb_content_scale);
  previous_.focus = unless_ours(glfwSetWindowFocusCallback(window, cb_focus), &cb_focus);

  ctx->get_clipboard_text = [window]() -> std::string {
    const char* s = glfwGetClipboardString(window);
    return s ? std::string(s) : std::string();
  };
  ctx->set_clipboard_text = [window](const std::string& s) { glfwSetClipboardString(window, s.c_str()); };

  float xs = 1.0f, ys = 1.0f;
  glfwGetWindowContentScale(window, &xs, &ys);
  on_content_scale(xs, ys);
  if (glfwGetWindowAttrib(window, GLFW_HOVERED)) {
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    on_cursor_pos(x, y);
  }
  queue_.clear();
  queued_mods_ = 0;
  shown_cursor_ = Cursor::Arrow;
}

void GlfwPlatform::uninstall() {
  if (!window_) return;
  glfwSetCursorPosCallback(window_, previous_.cursor_pos);
  glfwSetCursorEnterCallback(window_, previous_.cursor_enter);
  glfwSetMouseButtonCallback(window_, previous_.mouse_button);
  glfwSetScrollCallback(window_, previous_.scroll);
  glfwSetKeyCallback(window_, previous_.key);
  glfwSetCharCallback(window_, previous_.character);
  glfwSetWindowContentScaleCallback(window_, previous_.content_scale);
  glfwSetWindowFocusCallback(window_, previous_.focus);
  previous_ = PreviousCallbacks();
  auto& table = registry();
  table.erase(std::remove_if(table.begin(), table.end(),
                             [this](const std::pair<GLFWwindow*, GlfwPlatform*>& e) { return e.second == this; }),
              table.end());
  glfwSetCursor(window_, nullptr);
  for (GLFWcursor*& c : cursors_) {
    if (c) glfwDestroyCursor(c);
    c = nullptr;
  }
  cursors_created_ = false;
  if (ctx_) {
    ctx_->get_clipboard_text = nullptr;
    ctx_->set_clipboard_text = nullptr;
  }
  window_ = nullptr;
  ctx_ = nullptr;
  queue_.clear();
  queued_mods_ = 0;
}

bool* GlfwPlatform::slot_state(int slot) {
  if (slot < kMouseButtonCount) return &ctx_->input.mouse_down[slot];
  return &ctx_->input.key_down[slot - kMouseButtonCount];
}

void GlfwPlatform::new_frame() {
  if (!window_ || !ctx_) return;
  Input& in = ctx_->input;
  in.time = glfwGetTime();
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  in.display_size = {static_cast<float>(fw), static_cast<float>(fh)};
  in.content_scale = forced_scale_ > 0.0f ? forced_scale_ : window_scale_;

  // The queued events, oldest first, up to the first that must wait: a slot's second change (so
  // begin_frame sees every press and every release), text and an event that acts on text in
  // either order, or a second event that acts (a press, a repeat, a modifier change): the
  // widgets see one frame's input without its order. See the header.
  bool changed[kSlots] = {};
  bool acted = false, typed = false;  // this frame: an event that acts on text; characters
  std::size_t applied = 0;
  for (; applied < queue_.size(); ++applied) {
    const Event& e = queue_[applied];
    if (e.slot == kCharSlot) {
      if (acted) break;
      utf8_append(in.text, e.codepoint);
      typed = true;
      continue;
    }
    if (e.slot == kModSlot) {
      if (typed || acted) break;
      in.ctrl = (e.mods & kModCtrl) != 0;
      in.shift = (e.mods & kModShift) != 0;
      in.alt = (e.mods & kModAlt) != 0;
      acted = true;
      continue;
    }
    // Every press acts on text: a letter's press is only queued with Ctrl held (on_key).
    const bool acts = e.down;
    if (changed[e.slot] || (acts && (typed || acted))) break;
    bool* state = slot_state(e.slot);
    if (e.repeats > 0 && *state) {
      std::uint8_t& r = in.key_repeats[e.slot - kMouseButtonCount];
      r = static_cast<std::uint8_t>(std::min(255, r + e.repeats));
      changed[e.slot] = true;
      acted = true;
    } else if (*state != e.down) {  // (a repeat of a key not held, its press lost: a press)
      *state = e.down;
      changed[e.slot] = true;
      acted |= acts;
    }
  }
  queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(applied));

  // The cursor the UI asked for while building the previous frame (begin_frame resets it).
  if (ctx_->cursor != shown_cursor_) {
    if (!cursors_created_) {
      cursors_created_ = true;
      // A shape GLFW or the system lacks stays nullptr: the default arrow.
      cursors_[static_cast<int>(Cursor::Arrow)] = glfwCreateStandardCursor(GLFW_ARROW_CURSOR);
      cursors_[static_cast<int>(Cursor::TextInput)] = glfwCreateStandardCursor(GLFW_IBEAM_CURSOR);
      cursors_[static_cast<int>(Cursor::Hand)] = glfwCreateStandardCursor(GLFW_HAND_CURSOR);
      cursors_[static_cast<int>(Cursor::ResizeEW)] = glfwCreateStandardCursor(GLFW_HRESIZE_CURSOR);
      cursors_[static_cast<int>(Cursor::ResizeNS)] = glfwCreateStandardCursor(GLFW_VRESIZE_CURSOR);
#ifdef GLFW_RESIZE_ALL_CURSOR
      cursors_[static_cast<int>(Cursor::ResizeAll)] = glfwCreateStandardCursor(GLFW_RESIZE_ALL_CURSOR);
#else
      cursors_[static_cast<int>(Cursor::ResizeAll)] = glfwCreateStandardCursor(GLFW_CROSSHAIR_CURSOR);
#endif
    }
    const int c = static_cast<int>(ctx_->cursor);
    glfwSetCursor(window_, c >= 0 && c < static_cast<int>(Cursor::Count) ? cursors_[c] : nullptr);
    shown_cursor_ = ctx_->cursor;
  }
}

void GlfwPlatform::on_cursor_pos(double x, double y) {
  ++input_events_;
  if (!ctx_) return;
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fw, &fh);
  const double sx = ww > 0 ? static_cast<double>(fw) / ww : 1.0;
  const double sy = wh > 0 ? static_cast<double>(fh) / wh : 1.0;
  ctx_->input.mouse_pos = {static_cast<float>(x * sx), static_cast<float>(y * sy)};
}

void GlfwPlatform::on_cursor_enter(int entered) {
  ++input_events_;
  if (!ctx_ || entered) return;
  // Leaving: far away (Input's convention), so nothing stays hot; but not during a drag: the
  // window keeps getting positions while a button is held, and one frame at "far away" would
  // throw a dragged slider to its end.
  for (bool down : ctx_->input.mouse_down)
    if (down) return;
  for (const Event& e : queue_)
    if (e.slot >= 0 && e.slot < kMouseButtonCount && e.down) return;
  ctx_->input.mouse_pos = {-1e30f, -1e30f};
}

void GlfwPlatform::on_mouse_button(int button, int action, int mods) {
  ++input_events_;
  if (!ctx_) return;
  set_modifiers(mods);
  // GLFW's left, right, middle are 0, 1, 2, as ui::MouseButton's.
  if (button < 0 || button >= kMouseButtonCount) return;
  queue_modifiers();
  if (action == GLFW_PRESS || action == GLFW_RELEASE) queue_.push_back({button, action == GLFW_PRESS});
}

void GlfwPlatform::on_scroll(double dx, double dy) {
  ++input_events_;
  if (!ctx_) return;
  ctx_->input.wheel.x += static_cast<float>(dx);
  ctx_->input.wheel.y += static_cast<float>(dy);
}

void GlfwPlatform::set_modifiers(int mods) {
  // Another event's `mods` is the truth about the modifiers held: it corrects the per-key
  // tracking (a release that went to another window).
  const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0, shift = (mods & GLFW_MOD_SHIFT) != 0,
             alt = (mods & GLFW_MOD_ALT) != 0;
  if (!ctrl) left_ctrl_ = right_ctrl_ = false;
  if (!shift) left_shift_ = right_shift_ = false;
  if (!alt) left_alt_ = right_alt_ = false;
  if (ctrl && !left_ctrl_ && !right_ctrl_) left_ctrl_ = true;
  if (shift && !left_shift_ && !right_shift_) left_shift_ = true;
  if (alt && !left_alt_ && !right_alt_) left_alt_ = true;
}

void GlfwPlatform::queue_modifiers() {
  const std::uint8_t m = static_cast<std::uint8_t>(((left_ctrl_ || right_ctrl_) ? kModCtrl : 0) |
                                                   ((left_shift_ || right_shift_) ? kModShift : 0) |
                                                   ((left_alt_ || right_alt_) ? kModAlt : 0));
  if (m == queued_mods_) return;
  queued_mods_ = m;
  queue_.push_back({kModSlot, false, 0, m});
}

void GlfwPlatform::on_key(int key, int /*scancode*/, int action, int mods) {
  ++input_events_;
  if (!ctx_) return;
  // A modifier's own event carries the modifiers from before it on X11 (after it elsewhere),
  // so the modifier keys are tracked by themselves; other events take `mods` as they are.
  const bool down = action != GLFW_RELEASE;
  switch (key) {
    case GLFW_KEY_LEFT_CONTROL: left_ctrl_ = down; break;
    case GLFW_KEY_RIGHT_CONTROL: right_ctrl_ = down; break;
    case GLFW_KEY_LEFT_SHIFT: left_shift_ = down; break;
    case GLFW_KEY_RIGHT_SHIFT: right_shift_ = down; break;
    case GLFW_KEY_LEFT_ALT: left_alt_ = down; break;
    case GLFW_KEY_RIGHT_ALT: right_alt_ = down; break;
    default: {
      set_modifiers(mods);
      queue_modifiers();
      const int slot = key_slot(key);
      if (slot < 0) return;
      // The letters only matter with Ctrl (shortcuts): without it only a release is queued (a
      // Ctrl+letter press may be held), so typing and held letters do not fill the queue.
      const bool letter = key == GLFW_KEY_A || key == GLFW_KEY_C || key == GLFW_KEY_V || key == GLFW_KEY_X;
      if (letter && !(left_ctrl_ || right_ctrl_) && action != GLFW_RELEASE) return;
      if (action == GLFW_PRESS) {
        queue_.push_back({slot, true});
      } else if (action == GLFW_RELEASE) {
        queue_.push_back({slot, false});
      } else if (action == GLFW_REPEAT) {
        Event* last = queue_.empty() ? nullptr : &queue_.back();
        if (last && last->slot == slot && last->repeats > 0 && last->repeats < 255)
          ++last->repeats;
        else
          queue_.push_back({slot, true, 0, 0, 1});
      }
      return;
    }
  }
  queue_modifiers();
}

void GlfwPlatform::on_char(unsigned int codepoint) {
  ++input_events_;
  if (!ctx_ || codepoint < 0x20 || codepoint == 0x7f) return;
  queue_.push_back({kCharSlot, false, codepoint, 0});
}

void GlfwPlatform::on_content_scale(float xscale, float yscale) {
  ++input_events_;
  const float s = std::max(xscale, yscale);
  window_scale_ = s > 0.0f ? s : 1.0f;
}

void GlfwPlatform::on_focus(int focused) {
  ++input_events_;
  if (!ctx_ || focused) return;
  // The releases would go to another window: release everything held (queued, so a press
  // still waiting in the queue is seen first).
  for (int slot = 0; slot < kSlots; ++slot) queue_.push_back({slot, false});
  left_ctrl_ = right_ctrl_ = left_shift_ = right_shift_ = left_alt_ = right_alt_ = false;
  queue_modifiers();
}

}  // namespace ui
