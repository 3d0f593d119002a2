// silclip — the one way the executable gets an OpenGL 3.3 core context (GLFW): the desktop
// window, and the hidden window behind every headless command (render, screenshots).
#pragma once
#include <string>

struct GLFWwindow;

namespace silclip {

// Starts GLFW (once, until a GlfwSession ends it), creates a window with a 3.3 core context
// (multisampled when samples > 0 and the visual exists, else without) and makes it current. On
// failure returns nullptr and puts one line in *error: no display, no 3.3 core context, the
// version the driver gave.
GLFWwindow* open_gl_window(int width, int height, const std::string& title, bool visible, int samples,
                           std::string* error);

// Ends the GLFW session (destroys every window) when it goes out of scope.
struct GlfwSession {
  GlfwSession() = default;
  GlfwSession(const GlfwSession&) = delete;
  GlfwSession& operator=(const GlfwSession&) = delete;
  ~GlfwSession();
};

}  // namespace silclip
