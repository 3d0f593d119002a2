#include "viewer.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "io/image_io.h"
#include "render/gl_program.h"
#include "render/mesh_buffers.h"
#include "render/orbit_camera.h"
#include "render/original_pass.h"
#include "gl_context.h"

namespace silclip {
namespace {

// Background, gamma-encoded: a dark neutral slate that keeps the grey model readable.
constexpr float kClear[4] = {0.135f, 0.145f, 0.160f, 1.0f};
constexpr double kDoubleClickSeconds = 0.35;
constexpr double kDoubleClickPixels = 4.0;

// 185856 -> "185,856".
std::string with_thousands(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

// GPU time per frame from GL_TIME_ELAPSED queries, two in flight so reading never stalls.
struct FrameTimer {
  GLuint queries[2] = {0, 0};
  bool pending[2] = {false, false};
  int next = 0;
  double smoothed_ms = -1.0;

  void create() { glGenQueries(2, queries); }
  void destroy() {
    if (queries[0]) glDeleteQueries(2, queries);
    queries[0] = queries[1] = 0;
  }
  void begin() {
    collect(next, false);
    glBeginQuery(GL_TIME_ELAPSED, queries[next]);
  }
  void end() {
    glEndQuery(GL_TIME_ELAPSED);
    pending[next] = true;
    next ^= 1;
  }
  // Folds a finished query into the average; `wait` blocks until it is finished.
  bool collect(int i, bool wait) {
    if (!pending[i]) return false;
    GLint available = GL_FALSE;
    if (!wait) glGetQueryObjectiv(queries[i], GL_QUERY_RESULT_AVAILABLE, &available);
    if (!wait && !available) return false;
    GLuint64 ns = 0;
    glGetQueryObjectui64v(queries[i], GL_QUERY_RESULT, &ns);
    pending[i] = false;
    const double ms = static_cast<double>(ns) * 1e-6;
    smoothed_ms = smoothed_ms < 0 ? ms : 0.8 * smoothed_ms + 0.2 * ms;
    return true;
  }
  bool collect_all() {
    bool a = collect(next ^ 1, true);
    bool b = collect(next, true);
    return a || b;
  }
};

enum class Drag { none, orbit, pan };

struct Viewer {
  GLFWwindow* window = nullptr;
  std::string title;
  std::size_t faces = 0;
  const RawMesh* raw = nullptr;  // for framing on the actual vertices
  MeshBuffers mesh;
  OriginalPass pass;
  OriginalStyle style;
  OrbitCamera camera;
  FrameTimer timer;
  Drag drag = Drag::none;
  int drag_button = -1;
  double last_x = 0, last_y = 0;
  double last_click_time = -1e9, last_click_x = 0, last_click_y = 0;
  bool dirty = true;
  std::string shown_title;
};

double framebuffer_aspect(GLFWwindow* w) {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(w, &fw, &fh);
  return (fw > 0 && fh > 0) ? static_cast<double>(fw) / fh : 1.0;
}

// Draws one frame into the bound framebuffer, of size fw x fh pixels.
void draw_scene(Viewer& v, int fw, int fh) {
  glViewport(0, 0, fw, fh);
  glClearColor(kClear[0], kClear[1], kClear[2], kClear[3]);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const double aspect = static_cast<double>(fw) / std::max(fh, 1);
  const glm::mat4 model_view(view_matrix(v.camera, v.mesh.origin));
  const glm::mat4 projection(projection_matrix(v.camera, aspect));
  draw_original(v.pass, v.mesh, model_view, projection, v.style);
}

void update_title(Viewer& v) {
  std::string t = v.title + " \xE2\x80\x94 " + with_thousands(v.faces) + " faces";
  if (v.timer.smoothed_ms >= 0) {
    char buf[48];
    std::snprintf(buf, sizeof buf, " \xE2\x80\x94 %.2f ms", v.timer.smoothed_ms);
    t += buf;
  }
  if (v.style.wireframe) t += " \xE2\x80\x94 wireframe";
  if (v.style.flat) t += " \xE2\x80\x94 flat";
  if (t != v.shown_title) {
    glfwSetWindowTitle(v.window, t.c_str());
    v.shown_title = t;
  }
}

void present(Viewer& v) {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(v.window, &fw, &fh);
  if (fw <= 0 || fh <= 0) return;  // minimised
  v.timer.begin();
  draw_scene(v, fw, fh);
  v.timer.end();
  glfwSwapBuffers(v.window);
  v.dirty = false;
  update_title(v);
}

Viewer& viewer_of(GLFWwindow* w) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }

// Frames the model from the current direction (reset: from the default one) at this aspect.
void fit_view(Viewer& v, double aspect, bool reset) {
  if (reset) {
    v.camera.yaw = kDefaultYaw;
    v.camera.pitch = kDefaultPitch;
  }
  frame_points(v.camera, v.mesh.bbox_min, v.mesh.bbox_max, aspect, v.raw->positions.data(),
               v.raw->vertex_count());
  v.dirty = true;
}

void frame_model(Viewer& v) { fit_view(v, framebuffer_aspect(v.window), false); }

void on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
  Viewer& v = viewer_of(w);
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  if (action == GLFW_PRESS) {
    if (v.drag != Drag::none) return;  // a second button during a drag is ignored
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
      const double now = glfwGetTime();
      const bool double_click = now - v.last_click_time < kDoubleClickSeconds &&
                                std::abs(x - v.last_click_x) <= kDoubleClickPixels &&
                                std::abs(y - v.last_click_y) <= kDoubleClickPixels;
      v.last_click_time = double_click ? -1e9 : now;
      v.last_click_x = x;
      v.last_click_y = y;
      if (double_click) {
        frame_model(v);
        return;
      }
    }
    if (button == GLFW_MOUSE_BUTTON_LEFT && !(mods & GLFW_MOD_SHIFT))
      v.drag = Drag::orbit;
    else if (button == GLFW_MOUSE_BUTTON_LEFT || button == GLFW_MOUSE_BUTTON_RIGHT ||
             button == GLFW_MOUSE_BUTTON_MIDDLE)
      v.drag = Drag::pan;
    else
      return;
    v.drag_button = button;
    v.last_x = x;
    v.last_y = y;
  } else if (action == GLFW_RELEASE && button == v.drag_button) {
    v.drag = Drag::none;
    v.drag_button = -1;
  }
}

void on_cursor_pos(GLFWwindow* w, double x, double y) {
  Viewer& v = viewer_of(w);
  if (v.drag == Drag::none) return;
  const double dx = x - v.last_x, dy = y - v.last_y;
  v.last_x = x;
  v.last_y = y;
  int ww = 0, wh = 0;
  glfwGetWindowSize(w, &ww, &wh);
  const double height = std::max(wh, 1);
  if (v.drag == Drag::orbit) {
    // Half a turn per window height; dragging right spins the model right, dragging down
    // tips its top towards the viewer.
    const double k = M_PI / height;
    orbit(v.camera, -dx * k, dy * k);
  } else {
    pan(v.camera, dx, dy, height);
  }
  v.dirty = true;
}

void on_scroll(GLFWwindow* w, double /*xoffset*/, double yoffset) {
  Viewer& v = viewer_of(w);
  zoom(v.camera, yoffset);
  v.dirty = true;
}

void on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
  if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) glfwSetWindowShouldClose(w, GLFW_TRUE);
}

// Letters through the character callback, so they follow the keyboard layout.
void on_char(GLFWwindow* w, unsigned int codepoint) {
  Viewer& v = viewer_of(w);
  switch (codepoint) {
    case 'f': case 'F':
      frame_model(v);
      break;
    case 'r': case 'R':
      fit_view(v, framebuffer_aspect(w), true);
      break;
    case 'w': case 'W':
      v.style.wireframe = !v.style.wireframe;
      v.dirty = true;
      break;
    case 'n': case 'N':
      v.style.flat = !v.style.flat;
      v.dirty = true;
      break;
    default:
      break;
  }
}

void on_framebuffer_size(GLFWwindow* w, int, int) { viewer_of(w).dirty = true; }
void on_refresh(GLFWwindow* w) { present(viewer_of(w)); }

// A multisampled offscreen target of exactly w x h pixels, resolved into a single-sample one
// for glReadPixels: the screenshot does not depend on the window's size, visibility or
// position on the screen.
struct OffscreenTarget {
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0, resolve_fbo = 0, resolve_color = 0;
  int width = 0, height = 0, samples = 0;

  void create(int w, int h) {
    GLint max_samples = 0, max_size = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (w > max_size || h > max_size)
      throw GlError("cannot render a " + std::to_string(w) + "x" + std::to_string(h) +
                    " screenshot: this GL allows at most " + std::to_string(max_size) +
                    " pixels a side");
    width = w;
    height = h;
    samples = std::min(4, static_cast<int>(max_samples));
    glGenRenderbuffers(1, &msaa_color);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    glGenRenderbuffers(1, &msaa_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    glGenFramebuffers(1, &msaa_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
    check("multisampled");
    glGenRenderbuffers(1, &resolve_color);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glGenFramebuffers(1, &resolve_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              resolve_color);
    check("resolve");
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  }
  void check(const char* which) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "0x%04X", status);
      throw GlError(std::string("cannot make the ") + which + " offscreen framebuffer (status " +
                    buf + ")");
    }
  }
  // The resolved image, rows top first.
  std::vector<std::uint8_t> read_rgba() {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    std::vector<std::uint8_t> top_down(bottom_up.size());
    for (int y = 0; y < height; ++y)
      std::copy_n(&bottom_up[row * static_cast<std::size_t>(height - 1 - y)], row,
                  &top_down[row * static_cast<std::size_t>(y)]);
    return top_down;
  }
  void destroy() {
    if (resolve_fbo) glDeleteFramebuffers(1, &resolve_fbo);
    if (msaa_fbo) glDeleteFramebuffers(1, &msaa_fbo);
    GLuint rbs[3] = {msaa_color, msaa_depth, resolve_color};
    glDeleteRenderbuffers(3, rbs);
    *this = OffscreenTarget();
  }
};

int fail(const std::string& line) {
  std::fprintf(stderr, "%s\n", line.c_str());
  return 2;
}

}  // namespace

int run_viewer(const RawMesh& mesh, const std::string& title, const ViewerOptions& opts) {
  const bool shot = !opts.screenshot_path.empty();
  if (opts.width <= 0 || opts.height <= 0)
    return fail("bad window size " + std::to_string(opts.width) + "x" +
                std::to_string(opts.height) + ": give positive WxH");

  // A screenshot renders offscreen, so its hidden window needs no multisampled visual.
  const int win_w = shot ? std::min(opts.width, 256) : opts.width;
  const int win_h = shot ? std::min(opts.height, 256) : opts.height;
  std::string error;
  GlfwSession session;
  GLFWwindow* win = open_gl_window(win_w, win_h, title, !shot, shot ? 0 : 4, &error);
  if (!win) return fail(error);
  glfwSwapInterval(1);

  Viewer v;
  v.window = win;
  v.title = title;
  v.faces = mesh.face_count();
  v.raw = &mesh;
  int status = 0;
  OffscreenTarget target;
  try {
    v.pass = create_original_pass();
    v.mesh = upload_mesh(mesh.positions.data(), mesh.vertex_count(), mesh.triangles.data(),
                         mesh.face_count());
    v.timer.create();
    if (shot) {
      target.create(opts.width, opts.height);
      fit_view(v, static_cast<double>(opts.width) / opts.height, true);
      const int frames = std::max(opts.frames, 1);
      for (int i = 0; i < frames; ++i) {
        glBindFramebuffer(GL_FRAMEBUFFER, target.msaa_fbo);
        v.timer.begin();
        draw_scene(v, opts.width, opts.height);
        v.timer.end();
        glfwPollEvents();
      }
      const std::vector<std::uint8_t> pixels = target.read_rgba();
      const GLenum err = glGetError();
      if (err != GL_NO_ERROR) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "0x%04X", err);
        throw GlError(std::string("rendering the screenshot failed with GL error ") + buf);
      }
      write_image_rgba8(opts.screenshot_path, opts.width, opts.height, pixels.data());
    } else {
      glfwSetWindowUserPointer(win, &v);
      glfwSetMouseButtonCallback(win, on_mouse_button);
      glfwSetCursorPosCallback(win, on_cursor_pos);
      glfwSetScrollCallback(win, on_scroll);
      glfwSetKeyCallback(win, on_key);
      glfwSetCharCallback(win, on_char);
      glfwSetFramebufferSizeCallback(win, on_framebuffer_size);
      glfwSetWindowRefreshCallback(win, on_refresh);
      fit_view(v, framebuffer_aspect(win), true);
      std::fprintf(stderr,
                   "silclip: drag to orbit; right-, middle- or shift-drag to pan; wheel to zoom; "
                   "F or double-click frames, R resets, W wireframe, N flat shading, Esc quits\n");
      while (!glfwWindowShouldClose(win)) {
        if (v.dirty) present(v);
        // Redraw on demand; the timeout lets the title catch the last frame's GPU time.
        glfwWaitEventsTimeout(0.25);
        if (!v.dirty && v.timer.collect_all()) update_title(v);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    status = 2;
  }
  glfwSetWindowUserPointer(win, nullptr);
  target.destroy();
  v.timer.destroy();
  destroy_mesh(v.mesh);
  destroy_original_pass(v.pass);
  glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(win);
  return status;
}

}  // namespace silclip
