// silclip GL tests — the GL 3.3 core context a test makes current for its duration: the test
// program's own hidden 64x64 window, opened on first use and kept for the program's life (one
// for every file that uses it); the context current before (another test's) is current again
// after. `ok` is false when no context could be made (the reason is on stderr).
// gl_test_context_current() makes the same window current and leaves it so (for files whose
// tests only draw offscreen and never hand the context back).
#pragma once
#include <epoxy/gl.h>  // before GLFW

#include <GLFW/glfw3.h>

#include <cstdio>
#include <memory>
#include <string>

#include "gl_context.h"

namespace silclip_test {

struct GlTestContext {
  GLFWwindow* previous = nullptr;
  bool ok = false;
  GlTestContext() {
    static std::unique_ptr<silclip::GlfwSession> session;
    static GLFWwindow* own = nullptr;
    previous = glfwGetCurrentContext();
    if (!own) {
      if (!previous) session = std::make_unique<silclip::GlfwSession>();
      std::string error;
      own = silclip::open_gl_window(64, 64, "silclip GL test", false, 0, &error);
      if (!own) std::fprintf(stderr, "no GL context: %s\n", error.c_str());
    }
    if (own) glfwMakeContextCurrent(own);
    ok = own != nullptr;
  }
  ~GlTestContext() {
    if (previous) glfwMakeContextCurrent(previous);
  }
  GlTestContext(const GlTestContext&) = delete;
  GlTestContext& operator=(const GlTestContext&) = delete;
};

// The test window's context made current, for good; false without one.
inline bool gl_test_context_current() {
  GlTestContext c;
  c.previous = nullptr;  // nothing to give back to
  return c.ok;
}

}  // namespace silclip_test
