// silclip — the desktop application's panels. Each panel is a Panel: it owns its state, its UI,
// its GL work and its options, in one file (app/panel_<name>.cpp); the workbench holds the list
// the registry makes (panel_registry.cpp) and calls every panel the same way:
//
//   each frame, for each panel that is showing (open and its tab in front):
//     ui(ctx, session, shared)       inside DockSpace::begin_panel / end_panel: the widgets
//   after ctx.end_frame, before the UI is drawn, for each panel whose ui() ran this frame:
//     render_gl(session, shared)     the GL work its UI asked for (offscreen pictures, uploads)
//   any time the viewport is rendered, for every panel (showing or not):
//     draws_viewport(session, shared) true: the panel makes the viewport's picture itself
//                                    (the first panel that says so; draw_viewport then draws
//                                    it instead of the render mode: the inspector's X-ray and
//                                    gap map)
//     draw_3d(session, shared, cam)  surfaces it draws into the picture, depth-tested against it
//     overlay(session, shared, o)    the segments it draws over the viewport
//   release_gl()                     its GL objects, with the context current (the window closes)
//   model_replaced()                 another model replaced the session: forget the old one's
//   load_options                     its options as key=value pairs from the dock layout file,
//                                    once it is read (a value it cannot use keeps its default)
//   save_options                     the same, after each ui(): a change is saved with the layout
//
// A panel that is closed or behind another tab is not called (no ui(), no render_gl()), so it
// costs nothing; only its overlay, part of the viewport's picture, is still asked for. Texture names a panel's draw list names never change while the window lives:
// render_gl() re-specifies a texture's storage in place, so a list built this frame always draws
// what render_gl() just made.
//
// What the panels truly share is in SharedView: the camera, the render mode, the viewport's
// size and frame statistics, the selected forest node (the command line's --node, the Forest
// panel and its overlay), and per-frame hand-overs between panels' GL work.
//
// Adding a panel: a new file app/panel_<name>.cpp that defines `std::unique_ptr<Panel>
// make_<name>_panel()`, and its line in panel_registry.cpp's list.
#pragma once

#include <epoxy/gl.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "render/offscreen_target.h"
#include "render/orbit_camera.h"
#include "render/silhouette_clipping.h"
#include "ui/context.h"
#include "ui/dock.h"
#include "workbench_session.h"

namespace silclip {

// A panel's options: key=value pairs (keys [A-Za-z0-9_.-], values without tabs or newlines),
// stored with the dock layout (ui::DockSpace::panel_options, checked when the file is read).
using PanelOptions = ui::DockOptions;

// The value of `key` in `options`, or null.
const std::string* find_option(const PanelOptions& options, const std::string& key);
// Reads a 0/1 option into *value; a missing or malformed value leaves it unchanged.
void read_bool_option(const PanelOptions& options, const std::string& key, bool* value);
// Reads an integer option in [lo, hi] into *value; otherwise leaves it unchanged.
void read_int_option(const PanelOptions& options, const std::string& key, int lo, int hi, int* value);

// An offscreen render target plus a texture the UI can draw: render into `target`, blit the
// colour into `texture` (same name for the window's life; its storage follows the size).
struct ViewTexture {
  OffscreenTarget target;
  GLuint texture = 0, texture_fbo = 0;
  int width = 0, height = 0;
};
// Makes `v` width x height (creating it on first use). GL context current.
void resize_view_texture(ViewTexture& v, int width, int height);
// Copies the target's colour into the texture (rows stay bottom first: draw with v flipped).
void publish_view_texture(ViewTexture& v);
void destroy_view_texture(ViewTexture& v);
// A texture for CPU pixels (RGBA8, rows top first), created or re-specified in place.
void upload_rgba_texture(GLuint* texture, int width, int height, const std::uint8_t* rgba_top_first, bool nearest);
// The line at the top of every panel that says what its picture is, naming the paper's section:
// "§SECTION: TEXT", wrapped and dimmed, with the section's reference and `more` as its tooltip;
// `log`: its label for scripted input (--geometry), or null.
void what_is_this(ui::Context& ctx, const char* section, std::string_view text, std::string_view more = {},
                  const char* log = nullptr);
// The shared winding-number palette (stencil/winding_raster.h) with 0 on the panels' dark grey.
void winding_colour(int n, std::uint8_t* rgba);
// The legend of those colours for winding numbers lo .. hi (at least -1 .. 1, at most -4 .. 4),
// drawn at the top left of `picture` in the current window (app/winding_legend.cpp).
void draw_winding_legend(ui::Context& ctx, const ui::Rect& picture, int lo, int hi);

// Segments over the viewport: 6 floats a segment (relative to `origin`), 4 a colour. A segment
// is its two point()s, then its colour().
struct Overlay {
  glm::dvec3 origin{0.0};
  std::vector<float> seg, col;
  // Segments whose colour() is given while depth_test is true are depth-tested against the
  // picture (with a small bias towards the eye, so those on the drawn surface show: edges of a
  // surface, a picked face); the others are drawn on top (cones, offenders, sections: for
  // teaching). draw_viewport_extras clears it before asking each panel; a panel that draws on
  // the surface (the Hull panel's edges, the Viewport panel's pick) sets it around those.
  bool depth_test = false;
  std::vector<std::uint8_t> tested;  // per segment: depth-tested
  void point(const glm::dvec3& world) {
    for (int k = 0; k < 3; ++k) seg.push_back(static_cast<float>(world[k] - origin[k]));
  }
  void colour(float r, float g, float b) {
    col.insert(col.end(), {r, g, b, 1.0f});
    tested.push_back(depth_test ? 1 : 0);
  }
  bool empty() const { return seg.empty(); }
};

// Per stream unit at each record start (and at the end): nodes and edges before it, so a
// subtree's counts are two look-ups (it spans [unit, skip)). Built once per forest.
struct ForestRecords {
  std::vector<std::uint32_t> nodes_before, edges_before;
  const void* counted = nullptr;
  // Fills the tables for `f` (once per forest).
  void count(const FlatForest& f);
  // True when `unit` starts a node record of `f` (a --node given by hand may not).
  bool is_node(const FlatForest& f, long long unit);
  void forget() { counted = nullptr; }
};

class Panel;

struct SharedView {
  // --- the camera shared by every view of the model ---
  OrbitCamera orbit;
  bool framed = false;  // orbit framed to the model once it is ready
  RenderMode mode = RenderMode::ClippedAA;  // the viewport's

  // --- the viewport (set by the Viewport panel) ---
  int viewport_w = 0, viewport_h = 0;  // its picture's size, as last laid out
  FrameStats stats;                    // of the last viewport frame
  // The mouse over the viewport's picture, in its pixels (x right, y down from the top left);
  // -1 when it is not over it. Set by the Viewport panel's ui().
  float viewport_mouse_x = -1.0f, viewport_mouse_y = -1.0f;
  // Set by a panel for this frame's viewport: the camera frames this box (a violation clicked).
  bool frame_box = false;
  glm::dvec3 frame_lo{0.0}, frame_hi{0.0};
  double render_ms = 0;                // CPU time of the panels' GL work in the last frame
  // What each frame took to make and show, set by the main loop after it (< 0 before the first).
  float last_frame_ms = -1.0f;

  // --- the forest node selected (its stream unit; -1: none) ---
  int selected_node = -1;
  ForestRecords forest_records;

  // --- this frame only (the workbench clears them before the panels' UI) ---
  // The viewport's picture as published this frame (its read-back: File > Save the viewport);
  // fbo 0 when the Viewport panel is not showing.
  struct Picture {
    GLuint fbo = 0;
    int width = 0, height = 0;
  } viewport_picture;
  // A panel plays something this frame (the Hull panel's step-through): the window draws the
  // next frame soon instead of sleeping until an event.
  bool animating = false;

  // Every panel (for the overlays); set by the workbench.
  const std::vector<std::unique_ptr<Panel>>* panels = nullptr;
};

// The camera of the viewport of width x height.
RenderCamera view_camera(const SharedView& v, int width, int height);
// The `silclip render` command line that reproduces the viewport's picture (the Viewport
// panel's Copy): the model and its options, --mode, --faces, the camera (render/view_flags.h),
// --size of the picture, -o view.png. panel_viewport.cpp.
std::string viewport_render_command(const Session& s, const SharedView& v);

class Panel {
 public:
  virtual ~Panel() = default;
  // The dock's panel name (its tab's title and its key in the layout file).
  virtual const char* name() const = 0;
  virtual void ui(ui::Context& ctx, Session& s, SharedView& shared) = 0;
  virtual void render_gl(Session& /*s*/, SharedView& /*shared*/) {}
  virtual void overlay(Session& /*s*/, SharedView& /*shared*/, Overlay& /*o*/) {}
  virtual bool draws_viewport(const Session& /*s*/, const SharedView& /*shared*/) const { return false; }
  // Draws the whole picture into the bound target of camera.width x camera.height (cleared by
  // the caller to transparent, depth 1).
  virtual void draw_viewport(Session& /*s*/, SharedView& /*shared*/, const RenderCamera& /*camera*/) {}
  virtual void draw_3d(Session& /*s*/, SharedView& /*shared*/, const RenderCamera& /*camera*/) {}
  virtual void release_gl() {}
  virtual void model_replaced() {}
  virtual void save_options(PanelOptions& /*out*/) const {}
  virtual void load_options(const PanelOptions& /*in*/) {}
};

// The viewport's picture into the bound target of the camera's size (app/panel_viewport.cpp):
// made by the panel that draws it (draws_viewport: the Nesting panel's X-ray or gap map; its
// stats are empty, *painted set) or the scene in `mode`. The window's viewport and its
// screenshots (viewport_shot.h) both draw through these two.
FrameStats draw_viewport_picture(Session& s, SharedView& v, const RenderCamera& camera, RenderMode mode, bool* painted);
// Every panel's draw_3d, then their overlays: the segments on the surface (the Hull panel's
// edges, the pick's marks) depth-tested against the picture, the rest on top; lines
// `line_scale` pixels wide a pixel of the viewport (a supersampled shot passes its factor).
void draw_viewport_extras(Session& s, SharedView& v, const RenderCamera& camera, float line_scale);

// Every panel, in the order the workbench builds them each frame (panel_registry.cpp).
std::vector<std::unique_ptr<Panel>> make_panels();

}  // namespace silclip
