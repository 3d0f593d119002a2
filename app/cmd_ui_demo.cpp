// silclip ui-demo: the UI toolkit's demo windows (ui/demo.h) in a GLFW window, drawn by the GL 3
// backend (ui/backend_gl3.h) with input from ui/platform_glfw.h; or, with --screenshot, a few
// frames drawn offscreen and saved.
//
// The screenshot is drawn into an offscreen target of exactly WxH and read back from there,
// not from the window: the hidden window's default framebuffer need not exist (pixel
// ownership) and need not be WxH (the window scales to the monitor's content scale). The
// platform layer still runs every frame; only the display size is the target's.
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "cli_args.h"
#include "commands.h"
#include "gl_context.h"
#include "ui_frame.h"
#include "core/atomic_file.h"
#include "io/image_io.h"
#include "core/input_error.h"
#include "render/gl_program.h"
#include "render/offscreen_target.h"
#include "ui/backend_gl3.h"
#include "ui/demo.h"
#include "ui/platform_glfw.h"

namespace silclip {

namespace {

struct DemoOptions {
  std::string screenshot;  // "" : interactive
  std::string layout;      // the layout file; "" : none (screenshots use the default layout)
  std::string geometry;    // where to write the dock's geometry when it changes ("" : nowhere)
  bool reset_layout = false;
  int width = 1280, height = 800;
  long long frames = 0;    // screenshot: frames before the capture; interactive: 0 = until closed
  float scale = 0.0f;      // 0: the monitor's content scale
};

// The background behind the UI windows (opaque, so the PNG is too).
constexpr float kClear[4] = {0.23f, 0.25f, 0.29f, 1.0f};

// The UI's pieces, torn down while the window and its context still exist (the GlfwSession
// outlives this): the platform puts the window's callbacks back, the renderer frees its GL
// objects.
struct DemoApp {
  ui::Context ctx;
  ui::Gl3Renderer renderer;
  ui::GlfwPlatform platform;
  ui::DemoState state;

  GLuint image_texture = 0;

  ~DemoApp() {
    platform.uninstall();
    if (image_texture != 0) glDeleteTextures(1, &image_texture);
    renderer.shutdown();
  }

  // The renderer's GL objects, the platform's input on `win` at content scale `scale` (0: the
  // monitor's), the image; an InputError when the renderer cannot start.
  void start(GLFWwindow* win, float scale) {
    std::string error;
    if (!renderer.init(&error)) throw InputError(error);
    platform.install(win, &ctx);
    platform.force_content_scale(scale);
    make_image();
  }

  // The image panel's texture and its CPU copy (for the read-out); nearest filtering, so a
  // zoomed texel is a crisp square.
  void make_image() {
    state.image_w = 256;
    state.image_h = 192;
    state.image_rgba = ui::make_demo_image(state.image_w, state.image_h);
    image_texture = ui::create_texture_rgba8(state.image_w, state.image_h, state.image_rgba.data(), false);
    state.image = ui::Gl3Renderer::texture_id(image_texture);
  }

  // The saved layout when there is one (a bad file is reported and left alone: it is replaced
  // only once the user changes the layout), else the default; changes are saved to `path`.
  void use_layout(const std::string& path, bool reset) {
    state.dock.use_layout_file(path, reset, "ui-demo");
  }

  void build_frame() {
    ctx.begin_frame();
    renderer.update_font(ctx);  // after begin_frame (which rebuilds the font), before any window
    ui::show_demo(ctx, state);
    ctx.end_frame();
  }
};

void run_screenshot(GLFWwindow* win, const DemoOptions& o) {
  DemoApp app;
  app.start(win, o.scale);
  app.state.showcase = true;
  if (!o.layout.empty()) app.use_layout(o.layout, o.reset_layout);
  app.state.dock.autosave_path.clear();  // a screenshot never writes the layout
  std::vector<std::uint8_t> image;
  try {
    OffscreenTarget target = create_offscreen_target(o.width, o.height);
    for (long long f = 0; f < o.frames; ++f) {
      glfwPollEvents();
      app.platform.new_frame();
      app.ctx.input.display_size = {static_cast<float>(o.width), static_cast<float>(o.height)};
      app.build_frame();
      draw_ui_frame(app.renderer, app.ctx.draw_data(), target.fbo, o.width, o.height, kClear);
    }
    try {
      image = read_ui_frame(target);
    } catch (const GlError&) {
      destroy_offscreen_target(target);
      throw;
    }
    destroy_offscreen_target(target);
  } catch (const GlError& e) {
    throw InputError(e.what());
  }
  write_image_rgba8(o.screenshot, o.width, o.height, image.data());
  std::printf("ui-demo: %lld frames at %dx%d, content scale %.2f, %zu vertices -> %s\n", o.frames, o.width,
              o.height, app.ctx.input.content_scale, app.ctx.draw_data().total_vertices, o.screenshot.c_str());
}

void run_interactive(GLFWwindow* win, const DemoOptions& o) {
  DemoApp app;
  app.start(win, o.scale);
  app.use_layout(o.layout, o.reset_layout);
  glfwSwapInterval(1);
  std::string last_geometry;
  for (long long n = 0; !glfwWindowShouldClose(win) && (o.frames == 0 || n < o.frames); ++n) {
    glfwPollEvents();
    app.platform.new_frame();
    app.build_frame();
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(win, &fw, &fh);
    draw_ui_frame(app.renderer, app.ctx.draw_data(), 0, fw, fh, kClear);
    glfwSwapBuffers(win);
    if (!o.geometry.empty()) {
      // For scripted input (tests/ui_demo_mouse.py): rewritten, atomically, when it changes.
      std::string g = app.state.dock.describe_geometry(app.ctx);
      if (g != last_geometry) {
        write_text_atomically(o.geometry, g);
        last_geometry = std::move(g);
      }
    }
  }
  if (app.state.dock.changed() && !app.state.dock.autosave_path.empty()) {
    std::string error;
    if (!app.state.dock.save_to(app.state.dock.autosave_path, &error)) std::fprintf(stderr, "silclip ui-demo: %s\n", error.c_str());
  }
  if (!app.state.dock.last_error.empty()) std::fprintf(stderr, "silclip ui-demo: %s\n", app.state.dock.last_error.c_str());
}

}  // namespace

const char* const kUiDemoHelp =
    "usage: silclip ui-demo [--layout FILE] [--reset-layout] [--screenshot FILE.png] [--size WxH]\n"
    "                       [--frames N] [--scale S]\n"
    "\n"
    "Opens a window with the demo of the UI toolkit (ui/demo.h): every widget there is, in\n"
    "panels docked under a menu bar. Drag a tab out of its bar to float a panel, onto one of the\n"
    "five drop targets of a panel to dock it there (centre: as a tab), drag the gaps between\n"
    "panels to resize; the x on a tab closes a panel, Panels reopens it or resets the layout.\n"
    "Ctrl-click a slider or a drag field to type a value. The layout is saved when you change it.\n"
    "\n"
    "  --layout FILE         the layout file (default $XDG_CONFIG_HOME/silclip/ui-demo-layout.txt,\n"
    "                        else ~/.config/silclip/ui-demo-layout.txt); read at start, written\n"
    "                        atomically after each change, never with the default layout\n"
    "  --reset-layout        start from the default layout (the file is replaced on the first change)\n"
    "  --geometry FILE       for scripted input: write where the tabs, drop targets and splitters are\n"
    "                        (ui::DockSpace::describe_geometry) whenever that changes\n"
    "  --size WxH            window size (default 1280x800)\n"
    "  --screenshot FILE     draw N frames offscreen at exactly WxH, save the last as PNG and exit;\n"
    "                        the default layout unless --layout is given; the layout is not saved\n"
    "  --frames N            with --screenshot, the frames drawn before the capture so that the\n"
    "                        layout settles (default 3); without, quit after N frames\n"
    "  --scale S             the content scale, 0.5 to 4, instead of the monitor's: HiDPI sizes\n"
    "                        and font on any screen\n";

int cmd_ui_demo(const Args& argv) {
  const CliArgs a = parse_cli_args("ui-demo", argv,
                                   {{"--screenshot", true}, {"--size", true}, {"--frames", true}, {"--scale", true},
                                    {"--layout", true}, {"--reset-layout", false}, {"--geometry", true}});
  if (!a.positional.empty())
    throw InputError("ui-demo takes no MODEL, got '" + a.positional[0] + "'; see silclip ui-demo --help");
  DemoOptions o;
  if (a.has("--screenshot")) o.screenshot = png_output_option(a, "--screenshot", "ui-demo");
  parse_size_option(a, 64, &o.width, &o.height);
  o.frames = a.integer("--frames", o.screenshot.empty() ? 0 : 3, 1, 1000000);
  o.scale = static_cast<float>(a.number("--scale", 0.0, 0.5, 4.0));

  o.reset_layout = a.has("--reset-layout");
  if (a.has("--geometry")) {
    o.geometry = a.value("--geometry");
    if (!o.screenshot.empty()) throw InputError("--geometry is for an interactive window, not with --screenshot");
  }
  if (a.has("--layout")) {
    o.layout = a.value("--layout");
    if (o.layout.empty()) throw InputError("--layout expects a file path");
    std::error_code ec;
    if (std::filesystem::is_directory(o.layout, ec)) throw InputError("--layout " + o.layout + " is a directory");
  } else if (o.screenshot.empty()) {
    o.layout = ui::DockSpace::config_path("ui-demo-layout.txt");
  }

  const bool shot = !o.screenshot.empty();
  std::string error;
  GlfwSession session;
  // Hidden and small for a screenshot (it draws offscreen); no multisampling: the UI's
  // antialiasing is geometric.
  GLFWwindow* win = open_gl_window(shot ? std::min(o.width, 256) : o.width, shot ? std::min(o.height, 256) : o.height,
                                   "silclip ui-demo", !shot, 0, &error);
  if (!win) throw InputError(error);
  if (shot)
    run_screenshot(win, o);
  else
    run_interactive(win, o);
  glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(win);
  return 0;
}

}  // namespace silclip
