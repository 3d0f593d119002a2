// silclip — the desktop application's panels: functions of (UI context, session, the panels'
// shared view state), called every frame inside DockSpace::begin_panel / end_panel. A panel that
// is closed or behind another tab is not called, so it costs nothing (its GL work included).
//
// GL work happens outside the UI build: a panel that needs a picture asks for it in ViewState
// during the frame, and render_views() (after ctx.end_frame, before the UI is drawn) renders
// into the textures the panels' images already name. Texture names never change while the
// window lives, so a list built this frame always draws what render_views() just made.
#pragma once

#include <epoxy/gl.h>

#include <cstdint>
#include <string>
#include <vector>

#include "render/offscreen_target.h"
#include "render/orbit_camera.h"
#include "render/silhouette_clipping.h"
#include "ui/context.h"
#include "ui/image_view.h"
#include "workbench_session.h"

namespace silclip {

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

struct ViewState {
  // --- the camera shared by every view of the model ---
  OrbitCamera orbit;
  bool framed = false;  // orbit framed to the model once it is ready

  // --- Viewport ---
  RenderMode mode = RenderMode::ClippedAA;
  bool viewport_visible = false;  // set by the panel each frame it is built
  int viewport_w = 0, viewport_h = 0;
  ViewTexture viewport;
  FrameStats stats;          // of the last viewport frame
  double render_ms = 0;      // CPU time of the last render_views()

  bool show_hull_edges = false;   // the coarse hull's edges over the viewport (Hull panel)
  bool show_offender = true;      // the nesting check's first offender, marked (Hull panel)

  // --- Stencil panel: the winding numbers of the viewport's view ---
  bool stencil_visible = false;
  ViewTexture stencil_view;               // rendered in Stencil mode at the viewport's size
  std::vector<std::int8_t> winding;       // rows top first, stencil_w x stencil_h
  int stencil_w = 0, stencil_h = 0;
  GLuint stencil_texture = 0;             // false colour of `winding`
  ui::ImageViewState stencil_image;
  int winding_min = 0, winding_max = 0;

  // --- Atlas panel ---
  int atlas_map = 0;                      // 0 normal, 1 colour, 2 debug
  int atlas_uploaded_level = 1 << 30, atlas_uploaded_map = -1;
  GLuint atlas_texture = 0;
  ui::ImageViewState atlas_image;

  // --- Contours panel: the view's directed silhouette edges (room for every edge; kept, so a
  // frame does not allocate and clear megabytes) ---
  std::vector<std::uint64_t> contour_edges;

  // --- Forest panel ---
  int selected_node = -1;  // stream unit of the selected forest node (-1: none)
  bool show_selected_node = true;  // its edges and cones over the viewport
  int forest_page = 0;     // which hundred roots the list shows
  // Per stream unit at each record start (and at the end): nodes and edges before it, so a
  // subtree's counts are two look-ups (it spans [unit, skip)). Built once per forest.
  std::vector<std::uint32_t> forest_nodes_before, forest_edges_before;
  const void* forest_counted = nullptr;

  // --- Stats ---
  // What each of the last frames took to make and show (UI, views, the UI drawn, the swap), the
  // wait for events excluded: the application sleeps while idle (workbench.cpp), so the time
  // between frames says nothing about their cost.
  static constexpr int kHistory = 240;
  float frame_ms[kHistory] = {};
  int frames = 0;
  float last_frame_ms = -1.0f;  // set by the main loop after each frame; < 0 before the first
};

// Fills v.forest_nodes_before / forest_edges_before for `f` (once per forest).
void count_forest_records(const FlatForest& f, ViewState& v);
// True when `unit` starts a node record of `f` (a --node given by hand may not).
bool is_forest_node(const FlatForest& f, ViewState& v, long long unit);

// The camera of the viewport for `v` of width x height.
RenderCamera view_camera(const ViewState& v, int width, int height);

// After ctx.end_frame: the pictures the visible panels asked for.
void render_views(Session& s, ViewState& v);
void destroy_views(ViewState& v);

// The panels. Names are the dock's panel names (workbench.cpp).
void panel_viewport(ui::Context& ctx, Session& s, ViewState& v);
void panel_hull(ui::Context& ctx, Session& s, ViewState& v);
void panel_stats(ui::Context& ctx, Session& s, ViewState& v);
void panel_atlas(ui::Context& ctx, Session& s, ViewState& v);
void panel_stencil(ui::Context& ctx, Session& s, ViewState& v);
void panel_forest(ui::Context& ctx, Session& s, ViewState& v);
void panel_contours(ui::Context& ctx, Session& s, ViewState& v);

}  // namespace silclip
