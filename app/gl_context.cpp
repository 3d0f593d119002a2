// silclip — GLFW window and GL 3.3 core context (see gl_context.h).
#include "gl_context.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <cstdlib>

namespace silclip {

namespace {

std::string g_glfw_error;  // the last GLFW error description (GLFW reports through a callback)

void on_glfw_error(int /*code*/, const char* description) {
  g_glfw_error = description ? description : "unknown GLFW error";
}

bool env_set(const char* name) {
  const char* v = std::getenv(name);
  return v && *v;
}

GLFWwindow* create_window(int w, int h, const std::string& title, bool visible, int samples) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  glfwWindowHint(GLFW_SAMPLES, samples);
  GLFWwindow* win = glfwCreateWindow(w, h, title.c_str(), nullptr, nullptr);
  if (!win && samples > 0) {
    glfwWindowHint(GLFW_SAMPLES, 0);
    win = glfwCreateWindow(w, h, title.c_str(), nullptr, nullptr);
  }
  return win;
}

}  // namespace

GLFWwindow* open_gl_window(int width, int height, const std::string& title, bool visible, int samples,
                           std::string* error) {
  g_glfw_error.clear();
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    if (!env_set("DISPLAY") && !env_set("WAYLAND_DISPLAY"))
      *error = "cannot open a window: no display (run under xvfb-run -a)";
    else
      *error = "cannot open a window: " + g_glfw_error + " (check DISPLAY, or run under xvfb-run -a)";
    return nullptr;
  }
  GLFWwindow* win = create_window(width, height, title, visible, samples);
  if (!win) {
    *error = "cannot create an OpenGL 3.3 core context: " +
             (g_glfw_error.empty() ? std::string("unknown error") : g_glfw_error) +
             " (update the graphics driver, or try LIBGL_ALWAYS_SOFTWARE=1)";
    return nullptr;
  }
  glfwMakeContextCurrent(win);
  if (!epoxy_is_desktop_gl() || epoxy_gl_version() < 33) {
    const int ver = epoxy_gl_version();
    glfwDestroyWindow(win);
    *error = "cannot create an OpenGL 3.3 core context: the driver gave " + std::to_string(ver / 10) + "." +
             std::to_string(ver % 10) + " (update the graphics driver, or try LIBGL_ALWAYS_SOFTWARE=1)";
    return nullptr;
  }
  return win;
}

GlfwSession::~GlfwSession() { glfwTerminate(); }

}  // namespace silclip
