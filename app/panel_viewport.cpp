// silclip — the Viewport panel: the model through silhouette clipping (or any reference mode)
// under the orbit camera, with every panel's overlay (Panel::overlay) drawn over it; the picture
// is rendered by render_gl() into a texture at the panel's size. Owns the picture, the pick and
// the view field; the camera, the mode and the frame's statistics are shared (SharedView).
//
// Mouse and keys (docs/ui.md, "The viewport: mouse and keys"): left drag orbits (turntable, or
// free orbit after T), right or middle drag pans, the wheel zooms (bounded by the camera's
// range), a click picks the surface point under the mouse (read-out; the forest node holding
// its edge is selected), a double-click sets the orbit pivot there, F frames the model (or the
// pick), R or Home resets the view, 1 / 3 / 7 the front / right / top views (Ctrl: back / left /
// bottom), Escape clears the pick. Keys act only while no text field edits and the mouse is
// over the picture or no widget is active.
//
// Picking: a ray from the eye through the pixel against the original and the current hull
// (geom/surface_pick.h, each over a copy of its mesh built by a background job once per model
// or hull level), the surface visible in the current mode kept: the original in original,
// stencil and contours modes and in the convex-hull fallback; the hull in coarse mode; in the
// clipped modes the hull where the ray meets the original (inside its silhouette), nothing
// elsewhere. The hover read-out is the same pick at most 20 times a second while the mouse
// moves; an idle frame picks nothing.
//
// Adaptive (the "adaptive" checkbox and the tau slider, saved with the layout as Viewport.adaptive
// and Viewport.tau): the silhouette is extracted from the coarsest level of the session's ladder
// whose deviation projects to at most tau pixels for this camera (Session::set_adaptive), capped
// at the hull level shown; a line over the picture says which levels the frame used and the
// projected error, or in one line why the original's silhouette was used instead.
#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "background_job.h"
#include "geom/surface_pick.h"
#include "panel.h"
#include "render/view_flags.h"
#include "silhouette/forest_edge_owner.h"
#include "ui/backend_gl3.h"
#include "ui/combo.h"
#include "ui/layout.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

// What a pick found.
struct Pick {
  bool valid = false;      // a ray was cast (the model was ready)
  bool hit = false;        // it met the visible surface
  bool on_hull = false;    // the visible surface was the hull (else the original)
  int hull_key = INT_MIN;  // the hull level it was made on
  std::uint32_t face = 0;
  glm::dvec3 point{0.0};
  FaceFeatures features;
  bool other_known = false;    // the other surface's index was ready
  double other_distance = 0;   // to the other surface
  glm::dvec3 other_point{0.0};
  long long node = -1;         // the forest node holding the original's nearest edge
  std::uint32_t node_edge[2] = {0, 0};
  std::string text;            // the read-out's first line (all of it when nothing was hit)
  std::string text2;           // its second line: the other surface, the forest node
};

struct OriginalIndex {
  std::unique_ptr<SurfacePicker> picker;
  ForestEdgeOwner owner;
};

class ViewportPanel final : public Panel {
 public:
  const char* name() const override { return "Viewport"; }

  void ui(ui::Context& ctx, Session& s, SharedView& v) override {
    s.set_adaptive(adaptive_, tau_);
    if (s.ready()) s.set_scene_instances(scene_);
    controls(ctx, s, v);
    ui::WindowState& w = *ctx.current_window();
    const float top = w.cursor_y;
    const ui::Rect area{w.content_rect.x0, top, w.content_rect.x1, std::max(top + 1.0f, w.content_rect.y1)};
    const ui::Rect r = ui::layout_item(ctx, {area.width(), area.height()});
    v.viewport_w = static_cast<int>(r.width());
    v.viewport_h = static_cast<int>(r.height());
    if (!s.drawable()) {
      ui::WindowState& ww = *ctx.current_window();
      const std::string status = s.status();
      ww.draw_list.add_text(ctx.font(), {r.x0 + 10.0f, r.y0 + 10.0f}, ctx.metrics().text_disabled, status);
      return;
    }
    const double aspect = r.height() > 0 ? r.width() / r.height() : 1.0;
    if (!v.framed) {
      reset_view(s, v, aspect);
      v.framed = true;
    }
    if (!pending_view_.empty()) {  // --set Viewport.view=...: once the model's range is known
      restore_view(v, pending_view_);
      pending_view_.clear();
    }
    if (s.ready()) poll_indexes(s);

    // Mouse: an item over the picture owns presses on it.
    const ui::Id id = ctx.get_id("##viewport");
    ctx.log_item("viewport", r);
    const ui::ItemInteraction it = ctx.interact(id, r);
    const bool over = ctx.is_current_window_hovered() && r.contains(ctx.mouse_pos());
    v.viewport_mouse_x = over ? ctx.mouse_pos().x - r.x0 : -1.0f;
    v.viewport_mouse_y = over ? ctx.mouse_pos().y - r.y0 : -1.0f;
    camera_mouse(ctx, v, r, it, over);
    if (v.frame_box) {  // a panel asked to look at a box (a violation clicked)
      look_at_box(v.orbit, v.frame_lo, v.frame_hi, aspect);
      v.frame_box = false;
    }
    if (ctx.shortcuts_available() && (over || ctx.active_id() == 0)) camera_keys(ctx, s, v, aspect);
    if (s.ready()) pick_mouse(ctx, s, v, r, it, over);

    // The texture's rows are bottom first: flip v.
    if (picture_.texture != 0)
      w.draw_list.add_image(ui::Gl3Renderer::texture_id(picture_.texture), r, {0.0f, 1.0f}, {1.0f, 0.0f});
    if (!s.ready()) {  // the original as loaded, while its hulls and forest are built
      w.draw_list.add_text(ctx.font(), {r.x0 + 10.0f, r.y0 + 10.0f}, ctx.metrics().text_disabled, s.picture_note());
      return;
    }
    // A part of the preparation cancelled or failed: what the picture lacks (the forest: no clipping).
    const std::string lacks = s.hull_note();
    if (!lacks.empty())
      w.draw_list.add_text(ctx.font(), {r.x0 + 10.0f, r.y1 - 10.0f - ctx.frame_height()}, ctx.metrics().text_disabled, lacks);
    // Stencil mode: which colour is which winding number (the Stencil panel's palette).
    if (picture_.texture != 0 && v.mode == RenderMode::Stencil && !v.stats.fallback) {
      bool painted = false;  // the Nesting panel's X-ray or gap map is shown instead
      if (v.panels)
        for (const std::unique_ptr<Panel>& p : *v.panels) painted = painted || p->draws_viewport(s, v);
      if (!painted) draw_winding_legend(ctx, r, -2, 2);
    }
    readouts(ctx, s, v, r);
  }

  void render_gl(Session& s, SharedView& v) override {
    // The picture as it stands is what File > Save the viewport reads, ready or not.
    if (picture_.texture_fbo != 0) v.viewport_picture = {picture_.texture_fbo, picture_.width, picture_.height};
    if (!s.drawable() || v.viewport_w <= 0 || v.viewport_h <= 0) return;
    resize_view_texture(picture_, v.viewport_w, v.viewport_h);
    v.viewport_picture = {picture_.texture_fbo, picture_.width, picture_.height};
    bind_offscreen_target(picture_.target);
    const RenderCamera cam = view_camera(v, v.viewport_w, v.viewport_h);
    if (!s.ready()) {  // the original alone until the scene is ready
      // Drawn again only when the view changed: while a large model is prepared the window's
      // frames (the jobs' progress) would otherwise redraw the same picture, taking the cores
      // from the jobs.
      const OriginalView key{cam.eye, cam.target, cam.up, cam.fov_y_deg, cam.width, cam.height, &s};
      if (original_drawn_ && key == original_view_) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return;
      }
      v.stats = s.draw(v.mode, cam);
      publish_view_texture(picture_);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      original_drawn_ = true;
      original_view_ = key;
      return;
    }
    original_drawn_ = false;
    bool painted = false;
    v.stats = draw_viewport_picture(s, v, cam, v.mode, &painted);
    if (!painted && v.mode == RenderMode::Stencil && !v.stats.fallback) {
      // Stencil mode colours nothing (render_frame leaves the winding numbers in the stencil):
      // the viewport shows them in the Stencil panel's false colour, rows bottom first as a
      // published texture has them. No overlays in this mode.
      const std::vector<std::uint8_t> stencil = read_stencil(picture_.target);
      std::vector<std::uint8_t> rgba(stencil.size() * 4);
      for (std::size_t i = 0; i < stencil.size(); ++i) winding_colour(static_cast<std::int8_t>(stencil[i]), &rgba[4 * i]);
      glBindTexture(GL_TEXTURE_2D, picture_.texture);
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, picture_.width, picture_.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
      glBindTexture(GL_TEXTURE_2D, 0);
    } else {
      draw_viewport_extras(s, v, cam, 1.0f);
      publish_view_texture(picture_);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  // The pick's marks: its face (white), the nearest edge (magenta), a light blue cross at the
  // point, and the segment to the other surface's nearest point (white); the hovered face in
  // grey-blue.
  void overlay(Session& s, SharedView& /*v*/, Overlay& o) override {
    if (!s.ready()) return;
    o.depth_test = true;  // the pick's marks lie on the surface picked
    const double size = 0.02 * s.scene().silhouette_mesh.radius;
    auto face_outline = [&](const Pick& p, float r, float g, float b) {
      const SurfacePicker* sp = p.on_hull ? hull_.get() : (original_ ? original_->picker.get() : nullptr);
      if (!sp || std::size_t{p.face} >= sp->face_count()) return;
      const std::uint32_t* t = &sp->triangles()[3 * std::size_t{p.face}];
      for (int k = 0; k < 3; ++k) {
        o.point(vertex(*sp, t[k]));
        o.point(vertex(*sp, t[(k + 1) % 3]));
        o.colour(r, g, b);
      }
    };
    if (hover_.hit && current(s, hover_) && !(pick_.hit && hover_.face == pick_.face && hover_.on_hull == pick_.on_hull))
      face_outline(hover_, 0.55f, 0.7f, 0.95f);
    if (!pick_.hit || !current(s, pick_)) return;
    face_outline(pick_, 1.0f, 1.0f, 1.0f);
    const SurfacePicker* sp = pick_.on_hull ? hull_.get() : original_->picker.get();
    if (sp) {
      o.point(vertex(*sp, pick_.features.edge[0]));
      o.point(vertex(*sp, pick_.features.edge[1]));
      o.colour(1.0f, 0.3f, 0.9f);
    }
    const glm::dvec3 axes[3] = {{size, 0, 0}, {0, size, 0}, {0, 0, size}};
    for (const glm::dvec3& a : axes) {
      o.point(pick_.point - a);
      o.point(pick_.point + a);
      o.colour(0.4f, 0.8f, 1.0f);
    }
    if (pick_.other_known && pick_.other_distance > 0) {
      const bool was = o.depth_test;
      o.depth_test = false;  // often inside the drawn surface (the original under the hull)
      o.point(pick_.point);
      o.point(pick_.other_point);
      o.colour(1.0f, 1.0f, 1.0f);
      o.depth_test = was;
    }
  }

  void release_gl() override { destroy_view_texture(picture_); }

  void model_replaced() override {
    original_drawn_ = false;
    // The jobs read copies only; cancelled, their results are dropped.
    original_job_.cancel();
    hull_job_.cancel();
    original_.reset();
    hull_.reset();
    hull_key_ = hull_job_key_ = INT_MIN;
    original_started_ = false;
    pick_ = hover_ = Pick{};
  }

  void load_options(const PanelOptions& in) override {
    // view: a view string (render/view_flags.h) put on the camera once the model is ready
    // (`silclip view --set Viewport.view=...`); not saved, the camera is not part of the layout.
    if (const std::string* view = find_option(in, "view")) pending_view_ = *view;
    read_bool_option(in, "adaptive", &adaptive_);
    read_int_option(in, "scene", 0, Session::kMaxSceneInstances, &scene_);
    if (const std::string* t = find_option(in, "tau")) {  // px, kTauMin..kTauMax; anything else keeps the default
      char* end = nullptr;
      const double x = std::strtod(t->c_str(), &end);
      if (end && *end == '\0' && !t->empty() && std::isfinite(x) && x >= kTauMin && x <= kTauMax) tau_ = x;
    }
  }
  void save_options(PanelOptions& out) const override {
    out.emplace_back("adaptive", adaptive_ ? "1" : "0");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", tau_);
    out.emplace_back("tau", buf);
    out.emplace_back("scene", std::to_string(scene_));
  }

 private:
  static glm::dvec3 vertex(const SurfacePicker& sp, std::uint32_t i) {
    const double* p = &sp.positions()[3 * std::size_t{i}];
    return {p[0], p[1], p[2]};
  }
  bool current(const Session& s, const Pick& p) const { return !p.on_hull || p.hull_key == hull_key_of(s); }
  static int hull_key_of(const Session& s) { return s.view_key(); }

  // ---- the controls above the picture ---------------------------------------------------------

  // The tau slider's track is logarithmic: kTauMin at the left end, kTauMax at the right.
  static constexpr double kTauMin = 0.1, kTauMax = 8.0;
  static double tau_position(double tau) { return std::log(tau / kTauMin) / std::log(kTauMax / kTauMin); }
  static double tau_at(double position) { return kTauMin * std::pow(kTauMax / kTauMin, std::clamp(position, 0.0, 1.0)); }

  // The adaptive row: the checkbox, the tau slider, and what the ladder is (said here once).
  void adaptive_controls(ui::Context& ctx, const Session& s) {
    ui::checkbox(ctx, "adaptive", &adaptive_);
    ui::item_tooltip(ctx, "View-adaptive silhouette levels: the silhouette is extracted from the coarsest outer level of\n"
                          "the progressive hull whose deviation from the original projects to at most tau pixels for this\n"
                          "camera (an upper bound), instead of the original. Far away a level of a few thousand faces gives\n"
                          "the same outline within tau. The hull drawn stays the level shown, with its bake; a level coarser\n"
                          "than it is never used (the hull must enclose the silhouette mesh). The levels are built in the\n"
                          "background once the model is ready.");
    ui::same_line(ctx);
    char shown[48], typed[32];
    std::snprintf(shown, sizeof shown, "tau %.2g px", tau_);
    std::snprintf(typed, sizeof typed, "%.4g", tau_);
    const ui::SliderSteps r = ui::slider_steps(ctx, "tau##adaptive", tau_position(tau_), shown, typed);
    ui::item_tooltip(ctx, "tau: the largest error allowed along the outline, in pixels (0.1 to 8, a logarithmic track);\n"
                          "Left/Right or the wheel: one step (40 across the track); ctrl-click: type it");
    if (r.dragged) tau_ = tau_at(r.position);
    if (r.step != 0) tau_ = tau_at(tau_position(tau_) + r.step / 40.0);
    if (r.typed) tau_ = std::clamp(std::isfinite(r.typed_value) ? r.typed_value : 0.5, kTauMin, kTauMax);
    ui::same_line(ctx);
    // Short, to fit beside the slider; the tooltip says the rest.
    char buf[300];
    std::string more;
    const SilhouetteLadder* ladder = s.ready() ? s.ladder() : nullptr;
    if (!s.ready()) {
      std::snprintf(buf, sizeof buf, "levels: after the hulls");
    } else if (ladder && ladder->levels.size() >= 2) {
      std::snprintf(buf, sizeof buf, "levels: %zu, %s to %s faces", ladder->levels.size(),
                    with_commas(ladder->levels.front().faces).c_str(), with_commas(ladder->levels.back().faces).c_str());
      char m[200];
      std::snprintf(m, sizeof m, "the silhouette levels: built in %.1f s, their forests %.1f MB", s.ladder_s,
                    static_cast<double>(ladder->forest_bytes()) / (1024.0 * 1024.0));
      more = m;
      for (std::size_t k = 0; k < ladder->levels.size(); ++k) {
        std::snprintf(m, sizeof m, "\nlevel %zu: %s faces (hull level %d), deviation %.3g%% of the radius", k,
                      with_commas(ladder->levels[k].faces).c_str(), ladder->levels[k].hull_level,
                      100.0 * ladder->levels[k].deviation / std::max(ladder->radius, 1e-300));
        more += m;
      }
      if (!ladder->note.empty()) more += "\n" + ladder->note;
    } else if (ladder) {
      std::snprintf(buf, sizeof buf, "levels: the original alone");
      more = ladder->note;
    } else if (s.ladder_pending()) {
      std::snprintf(buf, sizeof buf, "levels: building, %.0f %%", 100.0 * s.ladder_fraction());
    } else {
      std::snprintf(buf, sizeof buf, "levels: %s",
                    s.ladder_error().empty() ? "built when adaptive is turned on" : s.ladder_error().c_str());
      if (s.ladder_error() == "cancelled") more = "turn adaptive off and on to build them again";
    }
    ui::text_disabled(ctx, buf);
    if (!more.empty()) ui::item_tooltip(ctx, more);
    ctx.log_item(std::string("adaptive-levels: ") + buf + (more.empty() ? "" : "; " + more), ctx.current_window()->last_item);
  }

  // The scene option on the buttons' row: off, or that many instances receding behind the model.
  void scene_controls(ui::Context& ctx, SharedView& v) {
    ui::same_line(ctx, 3.0f * ctx.metrics().item_spacing_x);
    ui::text_disabled(ctx, "scene:");
    ui::item_tooltip(ctx, "The model and copies of it receding behind it, to about 100 times its distance (a golden-angle\n"
                          "spiral along -Z; turned on, the view is the front one from three times as far), drawn far to\n"
                          "near; with adaptive on each copy takes the silhouette level its own distance allows. Picking and\n"
                          "the panels' overlays are of the model itself. The stencil mode draws the model alone.");
    static const int kCounts[] = {0, 16, 64, 256};
    for (int c : kCounts) {
      ui::same_line(ctx);
      char label[32];
      std::snprintf(label, sizeof label, c == 0 ? "off##scene" : "%d##scene", c);
      if (ui::radio_button(ctx, label, scene_ == c)) {
        // Turned on: the front view from three times as far, where the copies show around the model.
        if (scene_ == 0 && c > 0) {
          set_axis_view(v.orbit, AxisView::Front, false);
          zoom(v.orbit, -std::log(3.0) / 0.15);
        }
        scene_ = c;
      }
    }
  }

  // The line over the picture in a scene: how many instances took which silhouette level.
  static std::string scene_line(const Session& s) {
    const std::vector<AdaptiveFrame>& frames = s.scene_frames();
    if (frames.empty()) return {};
    char buf[200];
    if (!s.adaptive()) {
      std::snprintf(buf, sizeof buf, "scene of %zu instances: every silhouette from the original (adaptive is off)",
                    frames.size());
      return buf;
    }
    std::snprintf(buf, sizeof buf, "scene of %zu instances, tau %.2g px; silhouette levels (faces: instances):",
                  frames.size(), s.tau_px());
    std::string line = buf;
    const SilhouetteLadder* ladder = s.ladder();
    const std::size_t levels = ladder ? ladder->levels.size() : 1;
    std::vector<std::size_t> count(levels, 0);
    std::size_t refused = 0;
    for (const AdaptiveFrame& f : frames) {
      if (f.applied && f.level < levels) ++count[f.level];
      else ++refused;
    }
    bool first = true;
    for (std::size_t k = 0; k < levels; ++k) {
      if (count[k] == 0) continue;
      std::snprintf(buf, sizeof buf, "%s %s: %zu", first ? "" : ",", with_commas(ladder->levels[k].faces).c_str(), count[k]);
      line += buf;
      first = false;
    }
    if (refused > 0) {  // near, inside a level's hull, the ladder not built: the model's own says why
      std::snprintf(buf, sizeof buf, "%s the original's, adaptive not applying: %zu", first ? "" : ";", refused);
      line += buf;
      if (!frames.front().applied && !frames.front().reason.empty()) line += " (the model's: " + frames.front().reason + ")";
    }
    return line;
  }

  // The line over the picture: the levels this frame used and the projected error, or why not.
  static std::string adaptive_line(const Session& s) {
    if (!s.scene_frames().empty()) return scene_line(s);
    const AdaptiveFrame& f = s.adaptive_frame();
    if (!f.asked) return {};
    char buf[400];
    std::snprintf(buf, sizeof buf, "adaptive, tau %.2g px: ", s.tau_px());
    std::string line = buf;
    if (!f.applied) return line + f.reason;
    const SilhouetteLadder* ladder = s.ladder();
    const std::size_t n = ladder ? ladder->levels.size() : 0;
    if (f.level == 0)
      std::snprintf(buf, sizeof buf, "silhouette from the original (%s faces)", with_commas(f.faces).c_str());
    else
      std::snprintf(buf, sizeof buf, "silhouette from level %zu of %zu (%s faces), error %.2g px", f.level,
                    n > 0 ? n - 1 : 0, with_commas(f.faces).c_str(), f.error_px);
    line += buf;
    if (f.capped)
      std::snprintf(buf, sizeof buf, "; hull: the level shown (%s faces), which caps the silhouette (the view allows level %zu)",
                    with_commas(f.hull_faces).c_str(), f.wanted);
    else
      std::snprintf(buf, sizeof buf, "; hull: the level shown (%s faces)", with_commas(f.hull_faces).c_str());
    return line + buf;
  }

  void controls(ui::Context& ctx, Session& s, SharedView& v) {
    static const char* const kModes[] = {"original", "coarse", "clipped", "clipped-aa", "stencil", "contours"};
    int mode = static_cast<int>(v.mode);
    if (ui::combo(ctx, "mode", &mode, kModes, 6)) v.mode = static_cast<RenderMode>(mode);
    ui::same_line(ctx);
    ui::text_disabled(ctx, "§6: the picture, in the mode chosen");
    ui::item_tooltip(ctx, "§6: section 6 of Sander, Gu, Gortler, Hoppe and Snyder, Silhouette Clipping (SIGGRAPH 2000).\n\n"
                          "clipped-aa (the default): the coarse hull with its baked maps, drawn where the stencil's\n"
                          "winding number of the original's silhouette is non-zero, its outline antialiased through\n"
                          "alpha. original: the dense mesh. coarse: the hull unclipped. clipped: without the\n"
                          "antialiasing. stencil: the winding numbers (legend). contours: the loops in their colours.");
    const double aspect = v.viewport_h > 0 ? static_cast<double>(v.viewport_w) / v.viewport_h : 1.0;
    if (ui::button(ctx, "Frame (F)") && s.ready()) frame(s, v, aspect);
    ui::same_line(ctx);
    if (ui::button(ctx, "Reset (R)") && s.ready()) reset_view(s, v, aspect);
    ui::same_line(ctx);
    if (ui::button(ctx, v.orbit.free_orbit ? "Free orbit (T)##orbit" : "Turntable (T)##orbit"))
      set_free_orbit(v.orbit, !v.orbit.free_orbit);
    ui::same_line(ctx);
    if (ui::button(ctx, "Copy view") && s.ready()) {
      const std::string cmd = viewport_render_command(s, v);
      if (ctx.set_clipboard_text) ctx.set_clipboard_text(cmd);
      view_message_ = ctx.set_clipboard_text ? "copied: " + cmd : "no clipboard here: " + cmd;
      if (v.mode != RenderMode::Original && (s.current_inner() || s.external() >= 0))
        view_message_ += " (render draws the outer hull of that many faces; this view shows " +
                         std::string(s.external() >= 0 ? "an external" : "an inner") + " hull)";
      view_refused_ = false;
    }
    scene_controls(ctx, v);
    adaptive_controls(ctx, s);
    // Every row is there on every frame (empty when it has nothing to say), so the picture
    // keeps its size while messages come and go; the read-outs are drawn over the picture.
    char buf[400];
    bool painted = false;  // a panel makes the picture (the Nesting panel's X-ray or gap map)
    if (v.panels)
      for (const std::unique_ptr<Panel>& p : *v.panels) painted = painted || p->draws_viewport(s, v);
    const FrameStats& st = v.stats;
    if (!s.ready()) {
      ui::text(ctx, " ");
    } else if (painted) {
      ui::text(ctx, "the Nesting panel's X-ray or gap map (the mode is back once it is off)");
    } else if (st.fallback) {
      // One line that fits the panel; the hover says the rest.
      ui::text(ctx, "eye inside the convex hull: the fans would wrap it, so the original is drawn (zoom out, F)");
      ui::item_tooltip(ctx,
                       "Silhouette clipping needs the eye outside the original's convex hull (paper section 6): the "
                       "fans from the eye to the silhouette's loops would wrap around it and the stencil's winding "
                       "numbers mean nothing. The original is drawn instead, unclipped.");
    } else {
      std::snprintf(buf, sizeof buf, "%zu silhouette edges, %zu contours, %zu loops, %zu fan triangles",
                    st.silhouette_edges, st.contours, st.loops, st.fan_triangles);
      ui::text(ctx, buf);
    }
    // The view field: paste a copied view (or the flags alone) and press Enter; what the last
    // Copy or restore said beside it.
    if (ui::input_text(ctx, "view", &view_text_) && !view_text_.empty() && s.ready()) restore_view(v, view_text_);
    ui::same_line(ctx);
    const std::string line = view_message_.empty() ? " " : (view_refused_ ? "view refused: " : "") + view_message_;
    ui::text(ctx, line);
    if (!view_message_.empty()) ctx.log_item("view-message: " + line, ctx.current_window()->last_item);
  }

  // The read-outs over the picture's bottom left, each line on a dark band: the camera (short;
  // Copy gives every digit), the pick (two lines) and the face under the mouse.
  void readouts(ui::Context& ctx, const Session& s, const SharedView& v, const ui::Rect& r) {
    char buf[400];
    const glm::dvec3 e = camera_eye(v.orbit), t = v.orbit.target;
    std::snprintf(buf, sizeof buf, "eye %.5g,%.5g,%.5g  target %.5g,%.5g,%.5g  fov %.4g  %dx%d  %s", e.x, e.y, e.z,
                  t.x, t.y, t.z, v.orbit.fov_y / kRadiansPerDegree, v.viewport_w, v.viewport_h,
                  v.orbit.free_orbit ? "free orbit" : "turntable");
    const std::string camera = buf;
    const std::string pick_line =
        "pick: " + (pick_.valid ? pick_.text : std::string("click the picture to pick a point (double-click: orbit about it)"));
    std::string hover;
    if (hover_.valid && hover_.hit) {
      std::snprintf(buf, sizeof buf, "under the mouse: %s face %u", hover_.on_hull ? "hull" : "original", hover_.face);
      hover = buf;
    }
    const std::string adaptive = adaptive_line(s);
    const struct {
      const std::string* text;
      bool dim;
    } lines[] = {{&adaptive, false}, {&camera, true}, {&pick_line, false}, {&pick_.text2, false}, {&hover, true}};
    const ui::Font& font = ctx.font();
    const float lh = font.line_height(), pad = 4.0f;
    int n = 0;
    for (const auto& l : lines) n += !l.text->empty();
    float y = r.y1 - pad - n * (lh + 2.0f);
    ui::DrawList& dl = ctx.current_window()->draw_list;
    dl.push_clip_rect(r);
    for (const auto& l : lines) {
      if (l.text->empty()) continue;
      const std::string shown = l.text == &pick_.text2 ? "  " + *l.text : *l.text;
      const ui::Rect band{r.x0 + pad, y, std::min(r.x1, r.x0 + 2 * pad + font.text_width(shown)), y + lh + 2.0f};
      dl.add_rect_filled(band, ui::rgba(20, 22, 26, 190), 2.0f);
      dl.add_text(font, {band.x0 + pad * 0.5f, y + 1.0f}, l.dim ? ctx.metrics().text_disabled : ctx.metrics().text, shown);
      if (l.text == &pick_line) ctx.log_item(pick_line + (pick_.text2.empty() ? "" : "; " + pick_.text2), band);
      if (l.text == &adaptive) ctx.log_item("adaptive: " + adaptive, band);
      if (l.text == &camera && ctx.item_log_enabled) {  // for scripted input (tests/viewer_mouse.py): every digit
        const std::string flags = format_view_flags(view_flags_of(v.orbit, v.viewport_w, v.viewport_h));
        ctx.log_item("camera: " + flags + (v.orbit.free_orbit ? " free 1" : " free 0") + " node " +
                         std::to_string(v.selected_node),
                     band);
      }
      y += lh + 2.0f;
    }
    dl.pop_clip_rect();
  }

  // Puts a view string on the camera, or says why not.
  void restore_view(SharedView& v, const std::string& text) {
    ViewFlags f;
    std::string why;
    if (!parse_view_flags(text, &f, &why) || !apply_view_flags(v.orbit, f, &why)) {
      view_message_ = why;
      view_refused_ = true;
      return;
    }
    RenderMode m;
    if (!f.mode.empty() && parse_render_mode(f.mode, &m)) v.mode = m;
    view_message_ = "view restored";
    if (f.width > 0 && (f.width != v.viewport_w || f.height != v.viewport_h))
      view_message_ += " (it was " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                       "; the picture keeps the panel's size)";
    view_refused_ = false;
  }

  // ---- the camera ----------------------------------------------------------------------------

  static void model_box(const Session& s, glm::dvec3* lo, glm::dvec3* hi) {
    const double* c = s.view_centre();
    const double rad = s.view_radius();
    const glm::dvec3 centre(c[0], c[1], c[2]);
    *lo = centre - glm::dvec3(rad * 0.62);
    *hi = centre + glm::dvec3(rad * 0.62);
  }
  static void reset_view(const Session& s, SharedView& v, double aspect) {
    glm::dvec3 lo, hi;
    model_box(s, &lo, &hi);
    reset_camera(v.orbit, lo, hi, aspect);
  }
  // F: the pick (a box about its point, a tenth of the model's radius), else the whole model
  // from the current direction.
  void frame(const Session& s, SharedView& v, double aspect) {
    if (pick_.hit && current(s, pick_)) {
      const glm::dvec3 half(0.1 * v.orbit.scene_radius);
      look_at_box(v.orbit, pick_.point - half, pick_.point + half, aspect);
      return;
    }
    glm::dvec3 lo, hi;
    model_box(s, &lo, &hi);
    frame_bounds(v.orbit, lo, hi, aspect);
  }

  void camera_mouse(ui::Context& ctx, SharedView& v, const ui::Rect& r, const ui::ItemInteraction& it, bool over) {
    const ui::Vec2 d = ctx.mouse_delta();
    if (it.pressed) press_ = ctx.mouse_pos(), dragged_ = false;
    if (it.held && !(d == ui::Vec2{})) {
      const ui::Vec2 m = ctx.mouse_pos();
      if (std::abs(m.x - press_.x) + std::abs(m.y - press_.y) > 3.0f) dragged_ = true;
      orbit(v.orbit, -0.008 * d.x, 0.008 * d.y);
    }
    if (over && (ctx.mouse_down(ui::kMouseRight) || ctx.mouse_down(ui::kMouseMiddle)) && !(d == ui::Vec2{}))
      pan(v.orbit, d.x, d.y, r.height());
    if (over && ctx.wheel_available() && ctx.input.wheel.y != 0.0f) {
      zoom(v.orbit, ctx.input.wheel.y);
      ctx.consume_wheel();
    }
    if (it.held && dragged_) ctx.cursor = ui::Cursor::ResizeAll;
  }

  void camera_keys(ui::Context& ctx, const Session& s, SharedView& v, double aspect) {
    const bool ctrl = ctx.input.ctrl;
    if (ctx.key_pressed(ui::Key::F) && !ctrl) frame(s, v, aspect);
    if ((ctx.key_pressed(ui::Key::R) && !ctrl) || ctx.key_pressed(ui::Key::Home)) reset_view(s, v, aspect);
    if (ctx.key_pressed(ui::Key::T) && !ctrl) set_free_orbit(v.orbit, !v.orbit.free_orbit);
    if (ctx.key_pressed(ui::Key::Digit1)) set_axis_view(v.orbit, AxisView::Front, ctrl);
    if (ctx.key_pressed(ui::Key::Digit3)) set_axis_view(v.orbit, AxisView::Right, ctrl);
    if (ctx.key_pressed(ui::Key::Digit7)) set_axis_view(v.orbit, AxisView::Top, ctrl);
    if (ctx.key_pressed(ui::Key::Escape) && pick_.valid) {
      if (pick_.node >= 0 && v.selected_node == pick_.node) v.selected_node = -1;
      pick_ = Pick{};
    }
  }

  // ---- picking -------------------------------------------------------------------------------

  // Starts the indexes' builds (the original once per model, the hull once per level) and
  // takes their results.
  void poll_indexes(Session& s) {
    if (original_job_.poll() == BackgroundJob<OriginalIndex>::Outcome::Done)
      original_ = original_job_.take_result();
    if (!original_started_ && !original_job_.running()) {
      original_started_ = true;
      auto pos = std::make_shared<std::vector<double>>(s.original().positions);
      auto tri = std::make_shared<std::vector<std::uint32_t>>(s.original().triangles);
      auto forest = std::make_shared<FlatForest>(s.scene().forest);
      original_job_.start([pos, tri, forest](const CancelFlag& cancel, JobProgress& progress) {
        progress.set(0.0, "picking index");
        OriginalIndex ix;
        ix.picker = std::make_unique<SurfacePicker>(std::move(*pos), std::move(*tri), 0, &cancel);
        throw_if_cancelled(&cancel);
        ix.owner = ForestEdgeOwner(*forest);
        return ix;
      });
    }
    if (hull_job_.poll() == BackgroundJob<SurfacePicker>::Outcome::Done) {
      hull_ = hull_job_.take_result();
      hull_key_ = hull_job_key_;
    }
    const int key = hull_key_of(s);
    if (key != hull_key_ && !hull_job_.running()) {
      if (hull_key_ != INT_MIN) hull_.reset();
      hull_key_ = INT_MIN;
      hull_job_key_ = key;
      auto pos = std::make_shared<std::vector<double>>(s.coarse().positions);
      auto tri = std::make_shared<std::vector<std::uint32_t>>(s.coarse().triangles);
      hull_job_.start([pos, tri](const CancelFlag& cancel, JobProgress&) {
        return SurfacePicker(std::move(*pos), std::move(*tri), 0, &cancel);
      });
    } else if (key != hull_job_key_ && hull_job_.running()) {
      hull_job_.cancel();  // a level built meanwhile: this one is no longer wanted
    }
  }

  void pick_mouse(ui::Context& ctx, const Session& s, SharedView& v, const ui::Rect& r,
                  const ui::ItemInteraction& it, bool over) {
    const double now = ctx.input.time;
    const double x = ctx.mouse_pos().x - r.x0, y = ctx.mouse_pos().y - r.y0;
    if (it.clicked && !dragged_) {
      const bool twice = now - last_click_time_ < 0.4 && std::abs(ctx.mouse_pos().x - last_click_.x) < 6.0f &&
                         std::abs(ctx.mouse_pos().y - last_click_.y) < 6.0f;
      pick_ = pick_at(s, v, r, x, y);
      if (pick_.hit && pick_.node >= 0) v.selected_node = static_cast<int>(pick_.node);
      if (twice && pick_.hit) {
        set_pivot(v.orbit, pick_.point);
        pick_.text += "; orbit pivot set here";
      }
      last_click_time_ = twice ? -1.0 : now;
      last_click_ = ctx.mouse_pos();
    }
    // Hover: while the mouse moves over the picture and nothing is dragged, 20 times a second.
    const bool moved = !(ctx.mouse_delta() == ui::Vec2{});
    if (over && moved && !it.held && now - last_hover_time_ >= 0.05) {
      hover_ = pick_at(s, v, r, x, y);
      last_hover_time_ = now;
    } else if (!over) {
      hover_ = Pick{};
    }
  }

  Pick pick_at(const Session& s, const SharedView& v, const ui::Rect& r, double x, double y) const {
    Pick p;
    p.valid = true;
    if (!original_) {
      p.text = "the picking index is still being built";
      return p;
    }
    glm::dvec3 o, d;
    pixel_ray(v.orbit, r.width(), r.height(), x, y, &o, &d);
    const double od[3] = {o.x, o.y, o.z}, dd[3] = {d.x, d.y, d.z};
    const SurfaceHit ho = original_->picker->cast(od, dd);
    const bool hull_ready = hull_ && hull_key_ == hull_key_of(s);
    const SurfaceHit hh = hull_ready ? hull_->cast(od, dd) : SurfaceHit{};
    bool painted = false;
    if (v.panels)
      for (const std::unique_ptr<Panel>& q : *v.panels) painted = painted || q->draws_viewport(s, v);
    // The surface the picture shows at this pixel.
    const RenderMode m = v.mode;
    const bool original_shown = painted || v.stats.fallback || m == RenderMode::Original || m == RenderMode::Stencil ||
                                m == RenderMode::Contours;
    SurfaceHit hit;
    if (original_shown) {
      hit = ho;
    } else if (m == RenderMode::Coarse) {
      hit = hh, p.on_hull = true;
    } else {  // clipped: the hull, inside the original's silhouette
      if (ho.hit()) hit = hh, p.on_hull = true;
    }
    p.hull_key = hull_key_of(s);
    if (!hit.hit()) {
      p.text = !original_shown && !hull_ready ? "the hull's picking index is still being built"
                                             : "nothing here (the background)";
      return p;
    }
    p.hit = true;
    p.face = hit.face;
    p.point = {hit.point[0], hit.point[1], hit.point[2]};
    const SurfacePicker& own = p.on_hull ? *hull_ : *original_->picker;
    p.features = own.features(hit.face, hit.point);
    // The other surface: its distance; the original's nearest edge: the forest node.
    std::uint32_t orig_face = hit.face;
    glm::dvec3 orig_point = p.point;
    if (p.on_hull) {
      double q[3];
      p.other_distance = original_->picker->distance(hit.point, q, &orig_face);
      p.other_point = {q[0], q[1], q[2]};
      p.other_known = std::isfinite(p.other_distance);
      orig_point = p.other_point;
    } else if (hull_ready && !s.showing_original()) {
      double q[3];
      p.other_distance = hull_->distance(hit.point, q);
      p.other_point = {q[0], q[1], q[2]};
      p.other_known = std::isfinite(p.other_distance);
    }
    const double op[3] = {orig_point.x, orig_point.y, orig_point.z};
    const FaceFeatures of = p.on_hull ? original_->picker->features(orig_face, op) : p.features;
    p.node = original_->owner.node_of(of.edge[0], of.edge[1]);
    p.node_edge[0] = of.edge[0], p.node_edge[1] = of.edge[1];
    char buf[600];
    const double radius = s.scene().silhouette_mesh.radius;
    std::string other;
    if (p.other_known) {
      char o2[160];
      std::snprintf(o2, sizeof o2, "; %.4g to the %s (%.3g%% of the radius)", p.other_distance,
                    p.on_hull ? "original" : "hull", 100.0 * p.other_distance / std::max(radius, 1e-300));
      other = o2;
    } else if (!p.on_hull && s.showing_original()) {
      other = "; the hull level is the original itself";
    }
    std::string node;
    if (p.node >= 0)
      node = "; forest node " + std::to_string(p.node) + " holds edge " + std::to_string(p.node_edge[0]) + "-" +
             std::to_string(p.node_edge[1]) + (p.on_hull ? " (the original's nearest)" : "");
    std::snprintf(buf, sizeof buf, "%s face %u at %.5g,%.5g,%.5g; nearest vertex %u, edge %u-%u",
                  p.on_hull ? "hull" : "original", p.face, p.point.x, p.point.y, p.point.z, p.features.vertex,
                  p.features.edge[0], p.features.edge[1]);
    p.text = buf;
    p.text2 = (other.empty() ? "" : other.substr(2)) + (other.empty() || node.empty() ? "" : "; ") +
              (node.empty() ? "" : node.substr(2));
    return p;
  }

  ViewTexture picture_;
  // The view the original alone was last drawn for (before the scene is ready).
  struct OriginalView {
    glm::dvec3 eye, target, up;
    double fov = 0;
    int width = 0, height = 0;
    const Session* session = nullptr;
    bool operator==(const OriginalView& o) const {
      return eye == o.eye && target == o.target && up == o.up && fov == o.fov && width == o.width &&
             height == o.height && session == o.session;
    }
  };
  bool original_drawn_ = false;
  OriginalView original_view_;

  // Adaptive silhouette levels (saved: Viewport.adaptive, Viewport.tau).
  bool adaptive_ = false;
  double tau_ = 0.5;
  int scene_ = 0;  // instances in the scene (Viewport.scene); 0: the model alone

  // The view field and what the last Copy or restore said.
  std::string view_text_, view_message_, pending_view_;
  bool view_refused_ = false;

  // The mouse: the press that may become a click, and the last click (double-click).
  ui::Vec2 press_{}, last_click_{-1e9f, -1e9f};
  bool dragged_ = false;
  double last_click_time_ = -1.0, last_hover_time_ = -1.0;

  // The picking indexes (background builds of copies) and the picks.
  BackgroundJob<OriginalIndex> original_job_;
  BackgroundJob<SurfacePicker> hull_job_;
  std::unique_ptr<OriginalIndex> original_;
  std::unique_ptr<SurfacePicker> hull_;
  bool original_started_ = false;
  int hull_key_ = INT_MIN, hull_job_key_ = INT_MIN;
  Pick pick_, hover_;
};

}  // namespace

std::unique_ptr<Panel> make_viewport_panel() { return std::make_unique<ViewportPanel>(); }

FrameStats draw_viewport_picture(Session& s, SharedView& v, const RenderCamera& cam, RenderMode mode, bool* painted) {
  Panel* painter = nullptr;
  if (v.panels)
    for (const std::unique_ptr<Panel>& p : *v.panels)
      if (!painter && p->draws_viewport(s, v)) painter = p.get();
  if (painted) *painted = painter != nullptr;
  if (!painter) return s.draw(mode, cam);
  glViewport(0, 0, cam.width, cam.height);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  painter->draw_viewport(s, v, cam);
  return {};
}

// Every panel's surfaces, then the segments they draw over the viewport: those on the surface
// (those a panel gives with Overlay::depth_test set) depth-tested against the picture, moved towards the eye by 0.3 % of the
// model's radius along their eye rays (which leaves their image unchanged and keeps those on
// the drawn surface in front of it), the others in a second draw on top.
void draw_viewport_extras(Session& s, SharedView& v, const RenderCamera& cam, float line_scale) {
  if (v.panels)
    for (const std::unique_ptr<Panel>& p : *v.panels) p->draw_3d(s, v, cam);
  SilhouetteClippingScene& sc = s.scene();
  Overlay o;
  o.origin = sc.original_buffers.origin;
  if (v.panels)
    for (const std::unique_ptr<Panel>& p : *v.panels) {
      o.depth_test = false;  // each panel says which of its segments lie on the surface
      p->overlay(s, v, o);
    }
  if (o.empty()) return;
  const std::size_t n = o.seg.size() / 6;
  if (o.tested.size() != n || o.col.size() != 4 * n) o.tested.assign(n, 0);  // a panel broke the pattern
  const glm::dvec3 centre(sc.silhouette_mesh.centre[0], sc.silhouette_mesh.centre[1], sc.silhouette_mesh.centre[2]);
  const glm::mat4 mvp = camera_projection(cam, centre, sc.view_radius) * camera_model_view(cam, o.origin);
  const glm::dvec3 eye = cam.eye - o.origin;
  const double bias = 0.003 * sc.silhouette_mesh.radius;
  for (int pass = 1; pass >= 0; --pass) {
    std::vector<float> seg, col;
    for (std::size_t i = 0; i < n; ++i) {
      if (o.tested[i] != pass) continue;
      for (int e = 0; e < 2; ++e) {
        glm::dvec3 q(o.seg[6 * i + 3 * e], o.seg[6 * i + 3 * e + 1], o.seg[6 * i + 3 * e + 2]);
        if (pass == 1) {
          const glm::dvec3 to_eye = eye - q;
          const double len = glm::length(to_eye);
          if (len > 0) q += to_eye * (std::min(bias, 0.5 * len) / len);
        }
        seg.insert(seg.end(), {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)});
      }
      col.insert(col.end(), o.col.begin() + 4 * static_cast<std::ptrdiff_t>(i),
                 o.col.begin() + 4 * static_cast<std::ptrdiff_t>(i) + 4);
    }
    if (seg.empty()) continue;
    upload_segments(sc.lines, seg.data(), seg.size() / 6, col.data());
    draw_segments(sc.lines, mvp, cam.width, cam.height, line_scale, LineBlend::Over, 0, pass == 1);
  }
}

std::string viewport_render_command(const Session& s, const SharedView& v) {
  const SessionOptions& so = s.options();
  std::string model = so.model;
  if (model.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./:=+,@%-") !=
      std::string::npos) {  // quoted for a POSIX shell (builtin:sphere?level=3 has a glob character)
    std::string q = "'";
    for (char c : model) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    model = q + "'";
  }
  std::string cmd = "silclip render " + model;
  if (so.close_holes) cmd += " --close-holes";
  if (so.split_vertices) cmd += " --split-vertices";
  const bool original = v.mode == RenderMode::Original;
  const long long faces = original ? -1 : static_cast<long long>(s.coarse().face_count());
  cmd += " " + format_view_flags(view_flags_of(v.orbit, v.viewport_w, v.viewport_h, render_mode_name(v.mode), faces));
  // render bakes the normal map unless told not to: say so when the viewport draws without it.
  const bool shades_hull = v.mode == RenderMode::Coarse || v.mode == RenderMode::Clipped || v.mode == RenderMode::ClippedAA;
  if (shades_hull && (!s.use_normal_map || s.bake() == nullptr)) cmd += " --vertex-normals";
  if (shades_hull && s.use_normal_map && s.bake() != nullptr && so.bake_texels != 512)
    cmd += " --texels " + std::to_string(so.bake_texels);
  cmd += " -o view.png";
  return cmd;
}

}  // namespace silclip
