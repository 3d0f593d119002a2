// The GLFW 3 platform layer of the UI toolkit: window events into ui::Input, the wanted cursor
// and the clipboard out.
//
//   ui::GlfwPlatform platform;
//   platform.install(window, &ctx);
//   each frame:  glfwPollEvents(); platform.new_frame(); ctx.begin_frame(); ...
//
// Units: GLFW reports the cursor in window coordinates ("screen" units); the UI works in
// framebuffer pixels, so positions are multiplied by framebuffer size / window size (2 on a
// Retina Mac, 1 on X11 and Windows, where HiDPI shows only in the content scale instead).
//
// No click is lost between two frames. The context derives "pressed" and "released" from the
// change of the held state between frames, so a press and its release that both arrive in one
// glfwPollEvents would otherwise never be seen. The callbacks therefore only queue button and
// key transitions; new_frame applies them in order, at most one change per button or key per
// frame, and leaves the rest for the next frames. A quick click is then down for one frame and
// up the next; two clicks between frames become two clicks over four frames. Held buttons cost
// no latency: the first change of each frame is applied at once. Key repeats (GLFW_REPEAT) of a
// held key are counted, not queued as transitions: consecutive repeats are one queued event,
// applied in one frame as Input::key_repeats, so a held Backspace deletes as fast as the system
// repeats (Context::key_presses) however slow the frames, and stops when the key is let go.
// Typed characters and modifier changes share the queue, because a frame's text, its keys and
// its Ctrl carry no order: a press that acts on text (a mouse button, an editing key, a
// Ctrl+letter, a held key's repeats) or a modifier change after characters in the same frame,
// or characters after one, or a second such event after one, waits for the next frame, so "ab",
// Backspace, "c" still edits to "ac", "ab", Ctrl+V still pastes after "ab", and a held Left then
// Backspace deletes where the cursor went, when one slow frame receives it all. Releases and plain letters
// (they only matter with Ctrl) never wait for text, so a held letter repeats at full rate.
// Once an event waits, every later one waits too: what reaches a frame is a prefix of the queue.
//
// Callbacks are chained: install() remembers the callbacks the window had and calls them after
// its own, so the application's handlers keep working. GLFW callbacks carry no user pointer
// besides the window's own (left to the application), so the window → platform association is
// kept in a small table here; one platform per window.
#pragma once

#include <cstdint>
#include <vector>

#include "ui/context.h"

struct GLFWwindow;
struct GLFWcursor;

namespace ui {

class GlfwPlatform {
 public:
  GlfwPlatform() = default;
  GlfwPlatform(const GlfwPlatform&) = delete;
  GlfwPlatform& operator=(const GlfwPlatform&) = delete;
  ~GlfwPlatform();  // uninstall()

  // Hooks `window`'s input callbacks (cursor position and enter/leave, mouse buttons, scroll,
  // keys, characters, focus, content scale) and the context's clipboard hooks, and reads the
  // current content scale. Losing the focus releases every held button and key (the window
  // would not see their release). GLFW must be initialised. Replaces an earlier installation.
  void install(GLFWwindow* window, Context* ctx);
  // Puts the previous callbacks back, clears the clipboard hooks and destroys the cursors.
  // Must run before the window is destroyed (and before glfwTerminate); the destructor calls
  // it, and it does nothing when nothing is installed.
  void uninstall();

  // Before ctx.begin_frame(): time (glfwGetTime), display size (glfwGetFramebufferSize), the
  // queued button and key changes, the content scale (or the forced one), and the cursor the
  // UI asked for in the previous frame.
  void new_frame();

  // > 0: input.content_scale is this whatever the monitor says (testing HiDPI on a normal
  // screen); 0: follow glfwGetWindowContentScale.
  void force_content_scale(float scale) { forced_scale_ = scale; }

  // For an application that sleeps while idle: how many window events the callbacks have seen
  // (any kind; a change means the user did something), and whether queued transitions or
  // characters still wait for the coming frames (those frames must run without waiting).
  std::uint64_t input_events() const { return input_events_; }
  bool input_queued() const { return !queue_.empty(); }

  GLFWwindow* window() const { return window_; }

  // --- called by the GLFW callbacks (public for them, not part of the API) ---
  struct Event {
    int slot;   // 0..2 mouse buttons, 3.. ui::Key; kCharSlot: a typed character; kModSlot: the
                // modifiers changed to `mods`
    bool down;
    std::uint32_t codepoint = 0;  // kCharSlot only
    std::uint8_t mods = 0;        // kModSlot only: kModCtrl | kModShift | kModAlt
    std::uint8_t repeats = 0;     // a key's slot, down: > 0 for that many auto-repeats (no transition)
  };
  static constexpr int kCharSlot = -1, kModSlot = -2;
  static constexpr std::uint8_t kModCtrl = 1, kModShift = 2, kModAlt = 4;
  void on_cursor_pos(double x, double y);
  void on_cursor_enter(int entered);
  void on_mouse_button(int button, int action, int mods);
  void on_scroll(double dx, double dy);
  void on_key(int key, int scancode, int action, int mods);
  void on_char(unsigned int codepoint);
  void on_content_scale(float xscale, float yscale);
  void on_focus(int focused);

  struct PreviousCallbacks {
    void (*cursor_pos)(GLFWwindow*, double, double) = nullptr;
    void (*cursor_enter)(GLFWwindow*, int) = nullptr;
    void (*mouse_button)(GLFWwindow*, int, int, int) = nullptr;
    void (*scroll)(GLFWwindow*, double, double) = nullptr;
    void (*key)(GLFWwindow*, int, int, int, int) = nullptr;
    void (*character)(GLFWwindow*, unsigned int) = nullptr;
    void (*content_scale)(GLFWwindow*, float, float) = nullptr;
    void (*focus)(GLFWwindow*, int) = nullptr;
  };
  const PreviousCallbacks& previous() const { return previous_; }

 private:
  static constexpr int kSlots = kMouseButtonCount + static_cast<int>(Key::Count);
  bool* slot_state(int slot);
  void set_modifiers(int mods);
  void queue_modifiers();  // a kModSlot event when the modifiers differ from the last queued

  GLFWwindow* window_ = nullptr;
  Context* ctx_ = nullptr;
  PreviousCallbacks previous_;
  std::vector<Event> queue_;       // transitions, characters, modifier changes not yet applied, oldest first
  std::uint8_t queued_mods_ = 0;   // the modifiers as of the newest queued event
  float forced_scale_ = 0.0f;
  std::uint64_t input_events_ = 0;
  float window_scale_ = 1.0f;      // from glfwGetWindowContentScale / its callback
  GLFWcursor* cursors_[static_cast<int>(Cursor::Count)] = {};
  bool cursors_created_ = false;
  Cursor shown_cursor_ = Cursor::Arrow;
  bool left_ctrl_ = false, right_ctrl_ = false, left_shift_ = false, right_shift_ = false;
  bool left_alt_ = false, right_alt_ = false;
};

}  // namespace ui
