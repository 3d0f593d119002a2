#include "workbench.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <thread>

#include "background_job.h"
#include "bake_inputs.h"

#include "commands.h"
#include "gl_context.h"
#include "ui_frame.h"
#include "core/atomic_file.h"
#include "io/baked_hull_gltf.h"
#include "io/cached_preprocessing.h"
#include "io/image_io.h"
#include "core/input_error.h"
#include "render/gl_program.h"
#include "ui/backend_gl3.h"
#include "ui/dock.h"
#include "ui/layout.h"
#include "ui/menu.h"
#include "ui/platform_glfw.h"
#include "ui/combo.h"
#include "ui/widgets.h"
#include "panel.h"
#include "ui/file_browser.h"
#include "ui/popup.h"
#include "ui/recent_files.h"
#include "viewport_shot.h"

namespace silclip {
namespace {

constexpr float kClear[4] = {0.12f, 0.13f, 0.15f, 1.0f};

// The key and mouse map, as the help window (F1) lists it: what, then the keys or the mouse.
// The viewport's part acts while the mouse is over its picture (or no widget is active); every
// key waits while a text field is being typed into.
struct KeyLine {
  const char* what;
  const char* how;
};
constexpr KeyLine kViewportKeys[] = {
    {"orbit (turntable; T toggles a free orbit)", "left drag"},
    {"pan", "right or middle drag"},
    {"zoom (bounded)", "wheel"},
    {"pick: the read-out of the point under the mouse", "click"},
    {"set the orbit pivot at the point under the mouse", "double-click"},
    {"frame the model (or the picked item)", "F"},
    {"reset the view", "R or Home"},
    {"front / right / top view", "1 / 3 / 7"},
    {"back / left / bottom view", "Ctrl+1 / Ctrl+3 / Ctrl+7"},
    {"clear the pick", "Escape"},
};
constexpr KeyLine kWindowKeys[] = {
    {"open a model", "Ctrl+O"},
    {"save the viewport as PNG", "Ctrl+S"},
    {"save the window as PNG (no menu or popup in it)", "Ctrl+Shift+S"},
    {"export the hull as glTF (a dialog: level, texels)", "Ctrl+E"},
    {"this help", "F1"},
    {"the hull level one collapse left / right (a slider under the mouse: its step)", "Left / Right"},
    {"the hull level one collapse (the slider under the mouse)", "wheel over the hull slider"},
    {"type a value into a slider (the hull's: faces)", "Ctrl+click on it"},
    {"play / pause the step-through of the panel under the mouse (or clicked last)", "Space"},
    {"step it back / on", "PageUp / PageDown"},
    {"rearrange the panels", "drag a tab; drag the gaps between panels"},
};

// | Viewport            | Hull              |
// |                     | Stencil, Atlas    |
// |---------------------| Forest, Contours, |
// | Stats, Slice        | Nesting           |
// A registered panel not named here is one more tab beside Forest and Contours. The Slice
// panel's 2D view wants the width of the Stats leaf.
void default_layout(ui::DockSpace& d, const std::vector<std::string>& panels) {
  d.clear();
  d.dock("Viewport", 0);
  d.dock("Hull", d.split(d.leaf_of("Viewport"), ui::DropSide::Right, 0.36f));
  d.dock("Stats", d.split(d.leaf_of("Viewport"), ui::DropSide::Bottom, 0.3f));
  d.dock("Slice", d.leaf_of("Stats"));
  d.select("Stats");
  d.dock("Atlas", d.split(d.leaf_of("Hull"), ui::DropSide::Bottom, 0.64f));
  d.dock("Stencil", d.leaf_of("Atlas"));
  d.dock("Contours", d.split(d.leaf_of("Stencil"), ui::DropSide::Bottom, 0.5f));
  d.dock("Forest", d.leaf_of("Contours"));
  for (const std::string& p : panels)
    if (d.leaf_of(p) < 0) d.dock(p, d.leaf_of("Forest"));
  d.select("Forest");
}

std::vector<std::string> panel_names(const std::vector<std::unique_ptr<Panel>>& panels) {
  std::vector<std::string> names;
  for (const auto& p : panels) names.emplace_back(p->name());
  return names;
}

struct App {
  ui::Context ctx;
  ui::Gl3Renderer renderer;
  ui::GlfwPlatform platform;
  ui::DockSpace dock;
  std::vector<std::unique_ptr<Panel>> panels = make_panels();
  std::vector<bool> shown;  // this frame: the panels whose ui() ran (their render_gl() follows)
  SharedView shared;
  Session* session = nullptr;

  App() { shared.panels = &panels; }
  ~App() {
    finish_export();
    platform.uninstall();
    for (auto& p : panels) p->release_gl();
    if (session) session->release_gl();
    for (auto& r : retired) r->release_gl();
    renderer.shutdown();
  }

  // Each panel's options from the layout file (after the layout is loaded); the options as they
  // now stand are the baseline a later change is measured against.
  void load_panel_options() {
    for (auto& p : panels) {
      p->load_options(dock.panel_options(p->name()));
      PanelOptions o;
      p->save_options(o);
      dock.set_panel_options(p->name(), std::move(o), false);
    }
  }

  bool verify_pending = false;  // --verify: ask for the nesting check once the model is ready
  bool node_check_pending = false;  // --node: is it a node of the forest? (known once ready)
  std::string node_error;           // why --node was refused, when it was

  // The File menu's dialogs and the question a dropped file asks: a small floating window at
  // the top of the display.
  void begin_dialog(const char* title) {
    const float s = ctx.input.content_scale > 0.0f ? ctx.input.content_scale : 1.0f;
    ui::begin_window(ctx, title, {ctx.input.display_size.x * 0.5f - 300.0f * s, 120.0f * s}, {600.0f * s, 150.0f * s},
                     ui::kWindowNoResize);
  }
  // File ▸ Open: a small floating window with the path (files can also be dropped on the window).
  bool open_dialog = false;
  std::string open_path;
  ui::FileBrowser browser;
  void show_open_dialog() {
    const float s = ctx.input.content_scale > 0.0f ? ctx.input.content_scale : 1.0f;
    ui::begin_window(ctx, "Open a model", {ctx.input.display_size.x * 0.5f - 300.0f * s, 60.0f * s},
                     {600.0f * s, 440.0f * s}, ui::kWindowNoResize);
    ui::text_wrapped_disabled(ctx, "A mesh file (.obj .ply .off .stl .gltf .glb) or builtin:...; holes are closed. "
                                   "Type a path, or choose a file below.");
    bool go = ui::input_text(ctx, "path", &open_path);
    if (ui::button(ctx, "Open")) go = true;
    ui::same_line(ctx);
    if (ui::button(ctx, "Cancel")) open_dialog = false;
    if (browser.extensions.empty()) browser.extensions = {".obj", ".ply", ".off", ".stl", ".gltf", ".glb"};
    if (ui::file_browser(ctx, "files", &browser, &open_path, 250.0f * s)) go = true;
    ui::end_window(ctx);
    if (go && !open_path.empty()) {
      dropped.push_back(open_path);
      open_dialog = false;
    }
  }

  // File > Recent: the models opened last, kept beside the layout file.
  ui::RecentFiles recent{10};
  std::string recent_path;  // "" : not kept (no layout file)
  void note_opened(const std::string& path) {
    recent.add(path);
    std::string e;
    if (!recent_path.empty() && !recent.save(recent_path, &e)) saved_message = "recent files not kept: " + e;
  }
  void open_recent(const std::string& path) {
    std::error_code ec;
    if (path.rfind("builtin:", 0) != 0 && !std::filesystem::exists(path, ec)) {
      saved_message = "not opened: " + path + " is no longer there (taken off File > Recent)";
      recent.remove(path);
      std::string e;
      if (!recent_path.empty()) recent.save(recent_path, &e);
      return;
    }
    dropped.push_back(path);
  }

  // F1: the key and mouse map.
  bool help_open = false;
  void show_help() {
    const float s = ctx.input.content_scale > 0.0f ? ctx.input.content_scale : 1.0f;
    // Two columns: the keys or the mouse, then what they do; as wide as the longest of each.
    float how_w = 0.0f, what_w = 0.0f;
    for (const KeyLine* table : {kViewportKeys, kWindowKeys})
      for (std::size_t i = 0, n = table == kViewportKeys ? std::size(kViewportKeys) : std::size(kWindowKeys); i < n; ++i) {
        how_w = std::max(how_w, ctx.font().text_width(table[i].how));
        what_w = std::max(what_w, ctx.font().text_width(table[i].what));
      }
    const float gap = 2.0f * ctx.metrics().item_spacing_x;
    const float w = std::min(ctx.input.display_size.x - 20.0f * s, how_w + what_w + 2.0f * gap + 40.0f * s);
    ui::begin_window(ctx, "Keys and mouse (F1)", {std::max(0.0f, ctx.input.display_size.x * 0.5f - w * 0.5f), 80.0f * s},
                     {w, 600.0f * s});
    auto table = [&](const char* title, const KeyLine* lines, std::size_t n) {
      ui::text(ctx, title);
      for (std::size_t i = 0; i < n; ++i) {
        ui::text_disabled(ctx, lines[i].how);
        ui::same_line(ctx, how_w + gap - ctx.font().text_width(lines[i].how));
        ui::text(ctx, lines[i].what);
      }
    };
    table("The viewport (the mouse over its picture):", kViewportKeys, std::size(kViewportKeys));
    ui::separator(ctx);
    table("The window (while no text field is being typed into):", kWindowKeys, std::size(kWindowKeys));
    ui::separator(ctx);
    if (ui::button(ctx, "Close##help")) help_open = false;
    ui::end_window(ctx);
  }

  // File > Screenshot options: the size, the supersampling and the background of a saved
  // viewport.
  bool shot_dialog = false;
  bool shot_viewport_size = true;  // the viewport's own size, else shot_w x shot_h
  int shot_w = 1600, shot_h = 1000, shot_ss = 1;
  bool shot_transparent = true;
  void show_shot_dialog() {
    const float s = ctx.input.content_scale > 0.0f ? ctx.input.content_scale : 1.0f;
    ui::begin_window(ctx, "Screenshot options", {ctx.input.display_size.x * 0.5f - 300.0f * s, 120.0f * s},
                     {600.0f * s, 260.0f * s}, ui::kWindowNoResize);
    ui::checkbox(ctx, "the viewport's size", &shot_viewport_size);
    if (!shot_viewport_size) {
      if (ui::input_int(ctx, "width", &shot_w)) shot_w = std::max(16, std::min(8192, shot_w));
      if (ui::input_int(ctx, "height", &shot_h)) shot_h = std::max(16, std::min(8192, shot_h));
    }
    ui::text(ctx, "supersampling");
    for (int k = 1; k <= 4; ++k) {
      ui::same_line(ctx);
      const std::string label = std::to_string(k) + "x##ss";
      ui::radio_button(ctx, label, &shot_ss, k);
    }
    ui::item_tooltip(ctx, "rendered at the size times this, then each block of pixels averaged (box filter)");
    if (ui::radio_button(ctx, "transparent background", shot_transparent)) shot_transparent = true;
    ui::same_line(ctx);
    if (ui::radio_button(ctx, "solid background", !shot_transparent)) shot_transparent = false;
    if (ui::button(ctx, "Save the viewport##shot")) save_request = SaveRequest::Viewport;
    ui::same_line(ctx);
    if (ui::button(ctx, "Save the window##shot")) save_request = SaveRequest::Window;
    ui::same_line(ctx);
    if (ui::button(ctx, "Close##shot")) shot_dialog = false;
    ui::end_window(ctx);
  }

  // File > Export with options (Ctrl+E): the level and the texels per face, then the bake and
  // the file as one background job, its progress and Cancel in the dialog.
  bool export_dialog = false;
  int export_faces = 0, export_texels = 512;
  std::string export_note;
  void show_export_dialog() {
    const float s = ctx.input.content_scale > 0.0f ? ctx.input.content_scale : 1.0f;
    ui::begin_window(ctx, "Export as glTF", {ctx.input.display_size.x * 0.5f - 300.0f * s, 120.0f * s},
                     {600.0f * s, 230.0f * s}, ui::kWindowNoResize);
    if (!session->ready()) {
      ui::text_wrapped_disabled(ctx, "waits for the hulls: " + session->status());
    } else {
      const ProgressiveHull& h = session->hull();
      if (export_faces <= 0) export_faces = static_cast<int>(session->coarse().face_count());
      ui::input_int(ctx, "faces (outer hull)", &export_faces);
      ui::input_int(ctx, "texels per face", &export_texels);
      export_texels = std::max(8, std::min(1 << 16, export_texels));
      std::string said;
      const int level = level_for_typed_faces(h, std::max(1, export_faces), session->options().coarsest, &said);
      const double atlas = static_cast<double>(h.faces_at_level(level)) * export_texels;
      char buf[200];
      std::snprintf(buf, sizeof buf, "level %d: %zu faces, an atlas of about %.1f megatexels", level, h.faces_at_level(level),
                    atlas / 1e6);
      ui::text_disabled(ctx, buf);
      if (!said.empty()) ui::text_wrapped_disabled(ctx, said);
      if (export_job.running()) {
        ui::progress_bar(ctx, static_cast<float>(export_job.fraction()), {-1.0f, 0.0f}, export_job.phase());
        if (ui::button(ctx, "Cancel##exportjob")) export_job.cancel();
      } else if (const std::string too_large = bake_size_refusal(h.faces_at_level(level), export_texels, kAutoGutter,
                                                                  true, session->original().face_count());
                 !too_large.empty()) {
        ui::text_wrapped(ctx, "too large to bake: " + too_large + "; fewer faces or texels");
      } else if (ui::button(ctx, "Export##dialog")) {
        start_export_job(level, export_texels);
      }
    }
    if (!export_note.empty()) ui::text_wrapped(ctx, export_note);
    if (ui::button(ctx, "Close##export")) export_dialog = false;
    ui::end_window(ctx);
  }
  // The export of `level` with `texels` per face: the level's mesh and a copy of the original
  // go to the job, which bakes (cancellable between chunks), builds the file in memory and writes
  // it atomically; the slider may move meanwhile.
  void start_export_job(int level, int texels) {
    if (export_job.running()) return;
    const std::string path = next_output_path(".glb");
    auto coarse = std::make_shared<const RawMesh>(session->mesh_at_level(level));
    auto original = std::make_shared<const RawMesh>(session->original());
    const std::string texture_file = session->options().texture;
    const std::string name = model_base_name();
    CacheOptions co;  // the bake read back when this level was exported or shown with these texels before
    co.enabled = session->options().cache;
    co.folder = session->options().cache_folder;
    export_note = "exporting " + path;
    saved_message = export_note;
    export_job.start([path, coarse, original, texture_file, texels, name, co](const CancelFlag& cancel, JobProgress& progress) {
      progress.set(0.0, "baking the maps");
      ImageRGBA8 texture;
      try {  // the colour map's texture as the session read it; without it, no colour map
        texture = texture_file.empty() ? texture_of_model(*original) : read_image_rgba8(texture_file);
      } catch (const std::exception&) {
        texture = {};
      }
      BakeOptions bo;
      bo.texels_per_face = texels;
      use_texture(texture, &bo);
      bo.cancel = &cancel;
      bo.progress = [&progress](double f) { progress.set(0.8 * f); };  // the bake's stages: 0 .. 0.8
      PreprocessCache cache(co);
      const BakeResult r = bake_maps_cached(cache, *original, *coarse, bo);
      throw_if_cancelled(&cancel);
      progress.set(0.8, "writing " + path);
      const std::string glb = baked_hull_glb(*coarse, r, name);
      throw_if_cancelled(&cancel);  // nothing is written for an export cancelled by now
      write_text_atomically(path, glb);
      return "saved " + path;
    });
  }
  // File ▸ Open a hull: the same for a hull file, loaded and judged in the background; the Hull
  // panel lists it beside the sequence, or says why it was not taken.
  bool hull_dialog = false;
  std::string hull_path;
  void show_hull_dialog() {
    begin_dialog("Open a hull");
    ui::text_disabled(ctx, "A closed, outward hull of this model (.obj .ply .off .stl .gltf .glb).");
    bool go = ui::input_text(ctx, "hull path", &hull_path);
    if (ui::button(ctx, "Open##hull")) go = true;
    ui::same_line(ctx);
    if (ui::button(ctx, "Cancel##hull")) hull_dialog = false;
    ui::end_window(ctx);
    if (go && !hull_path.empty()) {
      session->open_external_hull(hull_path);
      hull_dialog = false;
    }
  }

  // A file dropped on the window while a model is shown: a new model, or a hull of this one?
  // (Dropped before the model is ready, it opens as a model.)
  std::string dropped_file;
  void show_drop_question() {
    begin_dialog("A file was dropped");
    ui::text(ctx, std::filesystem::path(dropped_file).filename().string());
    if (ui::button(ctx, "Open it as a new model")) {
      dropped.push_back(dropped_file);
      dropped_file.clear();
    }
    ui::same_line(ctx);
    if (ui::button(ctx, "Check it as a hull of this model")) {
      session->open_external_hull(dropped_file);
      dropped_file.clear();
    }
    ui::same_line(ctx);
    if (ui::button(ctx, "Cancel##drop")) dropped_file.clear();
    ui::end_window(ctx);
  }

  // Files to open as a model (File ▸ Open, a drop): the last one is opened next frame.
  std::vector<std::string> dropped;
  // Sessions replaced while a job of theirs still runs: every job cancelled, kept until the jobs
  // have ended (the build within a step, a bake or nesting check within a chunk of its work),
  // then freed; nothing waits for them.
  std::vector<std::unique_ptr<Session>> retired;
  // A job of the current or a replaced session still runs: freeing them would wait for it.
  bool sessions_working() const {
    bool running = session->any_work_running();
    for (const auto& r : retired) running = running || r->any_work_running();
    return running;
  }
  void cancel_sessions() {
    session->cancel();
    for (auto& r : retired) r->cancel();
  }

  // Opens `path` in place of the current model (holes closed and non-manifold vertices split,
  // since a dropped scan often has both); on failure the current model stays and the menu bar
  // says why.
  void open_dropped(GLFWwindow* win, const SessionOptions& base, std::unique_ptr<Session>& current) {
    if (dropped.empty()) return;
    const std::string path = dropped.back();
    dropped.clear();
    SessionOptions so = base;
    so.model = path;
    so.close_holes = true;
    so.split_vertices = true;
    so.texture.clear();  // --texture was the first model's
    so.faces_given = false;  // and --faces: this one opens at the level it was last shown at
    std::unique_ptr<Session> next;
    try {
      next = std::make_unique<Session>(so);
    } catch (const std::exception& e) {
      drop_deferred_notices();
      saved_message = std::string("cannot open: ") + e.what();
      return;
    }
    print_deferred_notices();
    next->start();
    current->cancel();  // its jobs would only compete with the new model's
    if (current->any_work_running()) {
      retired.push_back(std::move(current));
    } else {
      current->release_gl();
      current.reset();
    }
    current = std::move(next);
    session = current.get();
    shared.framed = false;
    shared.selected_node = -1;
    shared.forest_records.forget();
    for (auto& p : panels) p->model_replaced();
    saved_message.clear();
    export_pending = false;  // it was for the model just replaced
    export_faces = 0;
    note_opened(path);
    glfwSetWindowTitle(win, ("silclip - " + path).c_str());
  }

  void free_retired() {
    for (std::size_t i = 0; i < retired.size();) {
      if (retired[i]->any_work_running()) {
        ++i;
        continue;
      }
      retired[i]->release_gl();
      retired.erase(retired.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }

  // File ▸ Save …: done after the frame is drawn (the window) or from the viewport's texture.
  enum class SaveRequest { None, Viewport, Window } save_request = SaveRequest::None;
  std::string saved_message;  // shown in the menu bar: where the last image went, or why not

  // silclip-<model>-<n>.png in the working folder, the first n not taken.
  std::string model_base_name() const {
    std::string base = std::filesystem::path(session->model_name).stem().string();
    for (char& c : base)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
    return base;
  }

  // silclip-<model>-<n><extension> in the working folder, the first n not taken.
  std::string next_output_path(const char* extension) const {
    const std::string base = model_base_name();
    for (int n = 1;; ++n) {
      const std::string p = "silclip-" + base + "-" + std::to_string(n) + extension;
      std::error_code ec;
      if (!std::filesystem::exists(p, ec)) return p;
    }
  }

  // Reads back and writes what was asked for; `fb_w` x `fb_h` is the window's framebuffer
  // (bound, just drawn).
  // For scripted input: the dock's geometry, every logged item ("item x0 y0 x1 y1 label") and
  // the state a test checks ("state key value").
  std::string geometry_text() const {
    std::string g = dock.describe_geometry(ctx);
    char buf[320];
    for (const ui::Context::LoggedItem& it : ctx.item_log()) {
      std::snprintf(buf, sizeof buf, "item %.0f %.0f %.0f %.0f ", static_cast<double>(it.rect.x0),
                    static_cast<double>(it.rect.y0), static_cast<double>(it.rect.x1), static_cast<double>(it.rect.y1));
      g += buf;
      for (char c : it.label) g += c == '\n' ? ' ' : c;  // one line a record, whatever the label
      g += '\n';
    }
    const Session& s = *session;
    std::snprintf(buf, sizeof buf, "state ready %d\n", s.ready() ? 1 : 0);
    g += buf;
    g += "state model " + s.model_name + "\n";
    if (!s.ready()) g += "state status " + s.status() + "\n";
    g += "state cache " + s.cache_summary() + "\n";
    if (s.ready()) {
      std::snprintf(buf, sizeof buf, "state level %d\nstate faces %zu\nstate yaw %.4f\nstate pitch %.4f\nstate distance %.6g\n",
                    s.level(), s.coarse().face_count(), shared.orbit.yaw, shared.orbit.pitch, shared.orbit.distance);
      g += buf;
      const NestingReport* r = s.nesting();
      g += std::string("state nested ") + (r ? (r->nested() ? "yes" : "no") : "-") + "\n";
      g += std::string("state baked ") + (s.bake() ? "yes" : "no") + "\n";
      g += "state external " + std::to_string(s.external()) + " of " + std::to_string(s.externals().size()) + "\n";
      g += "state external_error " + s.external_error() + "\n";
      const HullInspection* in = s.inspection();
      g += "state inspected " + (in ? std::to_string(in->regions.size()) + " regions" : std::string("-")) + "\n";
    }
    g += "state saved " + saved_message + "\n";
    g += std::string("state help ") + (help_open ? "1" : "0") + "\n";
    g += "state recent " + std::to_string(recent.paths().size()) + "\n";
    for (const std::string& r : recent.paths()) g += "state recent_file " + r + "\n";
    g += "state browser " + browser.folder + "\n";
    g += "state open_path " + open_path + "\n";
    g += "state retired " + std::to_string(retired.size()) + "\n";  // replaced models still working
    return g;
  }

  // The frame being built is for "Save the window": no menu or popup open, no dialog, the mouse
  // over nothing (no tooltip), so the image is the panels alone.
  bool clean_frame = false;
  void save_if_asked(int fb_w, int fb_h) {
    if (save_request == SaveRequest::None) return;
    if (save_request == SaveRequest::Window && !clean_frame) return;  // the next frame is drawn clean
    const SaveRequest what = save_request;
    save_request = SaveRequest::None;
    try {
      std::vector<std::uint8_t> px;
      int w = 0, h = 0;
      if (what == SaveRequest::Window) {
        w = fb_w, h = fb_h;
        px.resize(static_cast<std::size_t>(w) * h * 4);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        px = flip_rows(px, w, h, 4);
      } else {
        ViewportShot shot;
        shot.width = shot_viewport_size && shared.viewport_w > 0 ? shared.viewport_w : shot_w;
        shot.height = shot_viewport_size && shared.viewport_h > 0 ? shared.viewport_h : shot_h;
        shot.supersample = shot_ss;
        shot.transparent = shot_transparent;
        std::copy(kClear, kClear + 4, shot.background);
        px = render_viewport_shot(*session, shared, shot);
        w = shot.width, h = shot.height;
      }
      const std::string path = next_output_path(".png");
      write_image_rgba8(path, w, h, px.data());
      saved_message = "saved " + path;
    } catch (const std::exception& e) {
      saved_message = std::string("not saved: ") + e.what();
    }
  }

  // File ▸ Export: the current hull level with its bake as binary glTF, once the level is baked
  // (the bake is started here when no panel asked for it yet). The tangent-space map, the PNGs
  // and the write (0.1–0.3 s at 500–1000 faces) are a background job with copies of the hull and
  // its bake, so the window stays responsive and the slider may move meanwhile. Cancelled, it
  // writes nothing (the file is made in memory, then written atomically).
  bool export_pending = false;
  BackgroundJob<std::string> export_job;  // its result: the menu bar's message

  // An export in flight at the window's close is given up to a second to write the file asked
  // for (0.1–0.3 s at 500–1000 faces), then cancelled; true when it is no longer running.
  bool finish_export() {
    for (int i = 0; i < 200 && export_job.running() && !export_job.finished(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    export_job.cancel();
    return !export_job.running() || export_job.finished();
  }
  bool export_in_flight() const { return export_pending || export_job.running(); }
  void cancel_export() {
    if (export_pending) {
      export_pending = false;
      saved_message = "export cancelled";
    }
    export_job.cancel();
  }

  void export_when_baked() {
    switch (export_job.poll()) {
      case BackgroundJob<std::string>::Outcome::Done: saved_message = export_note = *export_job.take_result(); break;
      case BackgroundJob<std::string>::Outcome::Failed: saved_message = export_note = "not exported: " + export_job.error(); break;
      case BackgroundJob<std::string>::Outcome::Cancelled: saved_message = export_note = "export cancelled"; break;
      case BackgroundJob<std::string>::Outcome::None: break;
    }
    if (!export_pending || !session->ready() || export_job.running()) return;
    const BakeResult* bake = session->bake();
    if (!bake) {
      if (session->bake_failed()) {
        export_pending = false;
        saved_message = "not exported: " + session->status();
        return;
      }
      session->request_bake();
      saved_message = "exporting: baking the hull's " + std::to_string(session->coarse().face_count()) + " faces";
      return;
    }
    export_pending = false;
    const std::string path = next_output_path(".glb");
    auto coarse = std::make_shared<const RawMesh>(session->coarse());
    auto maps = std::make_shared<const BakeResult>(*bake);
    const std::string name = model_base_name();
    saved_message = "exporting " + path;
    export_job.start([path, coarse, maps, name](const CancelFlag& cancel, JobProgress& progress) {
      progress.set(0.0, "exporting " + path);
      const std::string glb = baked_hull_glb(*coarse, *maps, name);
      throw_if_cancelled(&cancel);  // nothing is written for an export cancelled by now
      write_text_atomically(path, glb);
      return "saved " + path;
    });
  }

  // The menu bar's status: every job running (the build, the bake, a nesting check, an
  // inspection, a hull loading, the export), each with its Cancel button and its fraction done
  // (or its seconds, when the job cannot say), then the model's status while it is prepared,
  // else the last message. Each button comes before its text, so it stays where it is while the
  // text beside it changes (phase, fraction).
  void menu_bar_status() {
    static const char* const kCancel[] = {"Cancel##outer", "Cancel##inner", "Cancel##forest", "Cancel##bake",
                                          "Cancel##nesting", "Cancel##inspection", "Cancel##hull", "Cancel##ladder"};
    bool build_shown = false;
    for (const Session::JobInfo& j : session->jobs()) {
      char tail[48];
      if (j.fraction >= 0.0)
        std::snprintf(tail, sizeof tail, " (%.0f %%)", 100.0 * j.fraction);
      else
        std::snprintf(tail, sizeof tail, " (%.0f s)", j.elapsed_s);
      ui::same_line(ctx, 3.0f * ctx.metrics().item_spacing_x);
      if (ui::button(ctx, kCancel[static_cast<int>(j.kind)])) {
        session->cancel_job(j.kind);
        if (j.kind == Session::JobKind::Bake && export_pending) cancel_export();  // it waited for this bake
      }
      ui::menu_bar_text(ctx, j.what + tail);
      build_shown = build_shown || j.kind == Session::JobKind::OuterHull || j.kind == Session::JobKind::InnerHull ||
                    j.kind == Session::JobKind::Forest;
    }
    if (!session->ready()) {
      if (!build_shown) ui::menu_bar_text(ctx, session->status());
      return;
    }
    if (export_in_flight()) {
      ui::same_line(ctx, 3.0f * ctx.metrics().item_spacing_x);
      if (ui::button(ctx, "Cancel##export")) {
        if (export_pending && session->bake_pending()) session->cancel_bake();
        cancel_export();
      }
      ui::menu_bar_text(ctx, saved_message + (export_job.running() ? " (" + std::to_string(static_cast<int>(export_job.elapsed_s())) + " s)" : std::string()));
      return;
    }
    ui::menu_bar_text(ctx, saved_message);
  }

  // The window-wide keys (after the panels: a slider under the mouse has taken its arrow keys).
  void window_keys() {
    using ui::Key;
    if (ctx.input.ctrl && ctx.take_key(Key::O)) open_dialog = true;
    if (ctx.input.ctrl && ctx.take_key(Key::S))
      save_request = ctx.input.shift ? SaveRequest::Window : SaveRequest::Viewport;
    if (ctx.input.ctrl && ctx.take_key(Key::E)) export_dialog = true, export_faces = 0;
    if (ctx.take_key(Key::F1)) help_open = !help_open;
    int step = 0;
    if (ctx.take_key(Key::Left)) step -= ctx.key_presses(Key::Left);
    if (ctx.take_key(Key::Right)) step += ctx.key_presses(Key::Right);
    if (step != 0 && session->ready()) {
      const int from = session->external() >= 0 ? 0 : session->level();
      session->set_level(from + step);
    }
  }

  void build_frame(GLFWwindow* win) {
    clean_frame = save_request == SaveRequest::Window;
    const ui::Vec2 mouse = ctx.input.mouse_pos;
    const bool held = ctx.input.mouse_down[0] || ctx.input.mouse_down[1] || ctx.input.mouse_down[2];
    if (clean_frame && !held) ctx.input.mouse_pos = {-1e30f, -1e30f};
    ctx.begin_frame();
    if (clean_frame) ctx.popup_stack().clear();
    if (clean_frame && !held) ctx.input.mouse_pos = mouse;  // the next frame sees the mouse where it is
    renderer.update_font(ctx);
    session->poll();
    export_when_baked();
    if (verify_pending && session->ready()) {
      session->request_nesting_check();
      verify_pending = false;
    }
    if (node_check_pending && session->ready() && session->has_forest()) {
      node_check_pending = false;
      const FlatForest& f = session->scene().forest;
      const long long u = shared.selected_node;
      if (u >= 0 && !shared.forest_records.is_node(f, u)) {
        // The nearest records before and after: what the user probably meant.
        long long before = std::min<long long>(u, static_cast<long long>(f.stream.size()) - 1), after = u + 1;
        while (before > 0 && !shared.forest_records.is_node(f, before)) --before;
        while (after < static_cast<long long>(f.stream.size()) && !shared.forest_records.is_node(f, after)) ++after;
        const bool has_after = after < static_cast<long long>(f.stream.size());
        node_error = "--node " + std::to_string(u) +
                     " is not a node of this forest (nodes are the stream units the Forest panel lists; the nearest " +
                     (has_after ? "are " + std::to_string(before) + " and " + std::to_string(after)
                                : "is " + std::to_string(before) + ", the last") +
                     ")";
        saved_message = node_error;
        shared.selected_node = -1;
      }
    }
    shared.viewport_picture = {};
    shared.animating = false;
    if (ui::begin_main_menu_bar(ctx)) {
      if (ui::begin_menu(ctx, "File")) {
        if (ui::menu_item(ctx, "Open a model...", "Ctrl+O")) open_dialog = true;
        if (ui::menu_item(ctx, "Open a hull...", "")) hull_dialog = true;
        if (ui::menu_item(ctx, "Save the viewport as PNG", "Ctrl+S")) save_request = SaveRequest::Viewport;
        if (ui::menu_item(ctx, "Save the window as PNG", "Ctrl+Shift+S")) save_request = SaveRequest::Window;
        if (ui::menu_item(ctx, "Screenshot options...", "")) shot_dialog = true;
        if (ui::menu_item(ctx, "Export the hull as glTF (.glb)", "")) export_pending = true;
        if (ui::menu_item(ctx, "Export with options...", "Ctrl+E")) export_dialog = true, export_faces = 0;
        if (!recent.paths().empty()) {
          ui::separator(ctx);
          ui::text_disabled(ctx, "Recent");
          for (std::size_t i = 0; i < recent.paths().size(); ++i) {
            const std::string& r = recent.paths()[i];
            const std::string shown = std::filesystem::path(r).filename().string();
            if (ui::menu_item(ctx, (shown.empty() ? r : shown) + "##recent" + std::to_string(i), "")) {
              open_recent(r);
              break;  // the list may have changed
            }
            ui::item_tooltip(ctx, r);
          }
          ui::separator(ctx);
        }
        if (ui::menu_item(ctx, "Quit", "")) glfwSetWindowShouldClose(win, GLFW_TRUE);
        ui::end_menu(ctx);
      }
      if (ui::begin_menu(ctx, "Panels")) {
        dock.panels_menu(ctx);
        ui::end_menu(ctx);
      }
      if (ui::begin_menu(ctx, "Help")) {
        if (ui::menu_item(ctx, "Keys and mouse", "F1")) help_open = true;
        ui::end_menu(ctx);
      }
      menu_bar_status();
      ui::end_main_menu_bar(ctx);
    }
    const float top = ui::main_menu_bar_height(ctx);
    dock.begin(ctx, {0.0f, top, ctx.input.display_size.x, std::max(top, ctx.input.display_size.y)});
    shown.assign(panels.size(), false);
    for (std::size_t i = 0; i < panels.size(); ++i) {
      Panel& p = *panels[i];
      if (dock.begin_panel(ctx, p.name())) {
        p.ui(ctx, *session, shared);
        shown[i] = true;
      }
      dock.end_panel(ctx);
      if (shown[i]) {  // an option changed by its UI is saved with the layout
        PanelOptions o;
        p.save_options(o);
        dock.set_panel_options(p.name(), std::move(o));
      }
    }
    window_keys();
    dock.end(ctx);
    if (!clean_frame) {
      if (open_dialog) show_open_dialog();
      if (hull_dialog) show_hull_dialog();
      if (!dropped_file.empty()) show_drop_question();
      if (shot_dialog) show_shot_dialog();
      if (export_dialog) show_export_dialog();
      if (help_open) show_help();
    }
    ctx.end_frame();
    // The GL work the showing panels asked for, before the UI that names their textures is drawn.
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < panels.size(); ++i)
      if (shown[i]) panels[i]->render_gl(*session, shared);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (session->ready())
      shared.render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
};

void use_layout(App& app, const std::string& path, bool reset) {
  const std::vector<std::string> names = panel_names(app.panels);
  app.dock.default_layout = [names](ui::DockSpace& d) { default_layout(d, names); };
  default_layout(app.dock, names);
  app.dock.use_layout_file(path, reset, "silclip");
  // A layout file written before a panel existed does not name it: the panel starts closed
  // (the Panels menu opens it) rather than floating over the others.
  ui::DockSpace probe;
  std::string error;
  if (!reset && !path.empty() && probe.load_from(path, &error)) {
    std::ifstream in(path, std::ios::binary);  // read just now by load_from: a small text file
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const std::string& n : names)
      if (text.find("\t" + n + "\t") == std::string::npos && text.find("\t" + n + "\n") == std::string::npos)
        app.dock.set_open(n, false);
  }
  app.load_panel_options();
  // The recent files beside the layout file (none kept without one).
  if (!path.empty()) {
    app.recent_path = (std::filesystem::path(path).parent_path() / "recent-files.txt").string();
    std::string error;
    if (!app.recent.load(app.recent_path, &error)) app.saved_message = "recent files not read: " + error;
  }
}

void select_tab(App& app, const std::string& panel) {
  if (panel.empty()) return;
  if (!app.dock.select(panel)) {
    std::string names;
    for (const std::string& n : panel_names(app.panels)) names += (names.empty() ? "" : ", ") + n;
    throw InputError("--panel " + panel + ": not a docked panel (" + names + ")");
  }
}

// --set PANEL.KEY=VALUE: each over the panel's options from the layout file; a value the panel
// cannot use keeps its default (as from the file), an unknown panel or a malformed pair is an
// InputError.
void set_panel_options(App& app, const std::vector<WorkbenchOptions::PanelOption>& options) {
  for (const WorkbenchOptions::PanelOption& po : options) {
    Panel* panel = nullptr;
    for (auto& p : app.panels)
      if (po.panel == p->name()) panel = p.get();
    if (!panel) {
      std::string names;
      for (const std::string& n : panel_names(app.panels)) names += (names.empty() ? "" : ", ") + n;
      throw InputError("--set " + po.panel + "." + po.key + ": not a panel (" + names + ")");
    }
    if (!ui::DockSpace::valid_option_key(po.key) || !ui::DockSpace::valid_option_value(po.value))
      throw InputError("--set " + po.panel + "." + po.key + "=" + po.value + ": not a valid option");
    PanelOptions current = app.dock.panel_options(po.panel);
    bool found = false;
    for (auto& kv : current)
      if (kv.first == po.key) kv.second = po.value, found = true;
    if (!found) current.emplace_back(po.key, po.value);
    panel->load_options(current);
    PanelOptions saved;
    panel->save_options(saved);
    app.dock.set_panel_options(po.panel, std::move(saved), false);
  }
}

// Leaves the process while a job still runs after it was cancelled (nothing a job makes would be
// kept): `message` (if any) as the one line of a failure.
[[noreturn]] void leave_now(const char* message) {
  if (message) std::fprintf(stderr, "silclip: %s\n", message);
  std::fflush(nullptr);
  std::_Exit(message ? 2 : 0);
}

}  // namespace

int run_workbench(const WorkbenchOptions& o) {
  // Loads now: a bad model fails before any window opens.
  std::unique_ptr<Session> current = std::make_unique<Session>(o.session);
  Session& first = *current;
  // As hull, bake, render and export: an explicit --faces beyond the model is refused (a model
  // opened later from the File menu starts at the nearest level instead).
  if (o.faces_given && o.session.faces > first.original_faces())
    throw InputError("--faces must be between 4 and " + std::to_string(first.original_faces()) + " (the faces of " +
                     o.session.model + "), got " + std::to_string(o.session.faces));
  // External hulls: each loaded and judged now, so a bad one fails before any window opens.
  for (const std::string& path : o.hulls) {
    try {
      first.add_external_hull(load_external_hull(path, first.original_faces(), 0.0));
    } catch (const InputError& e) {
      throw InputError(std::string("--hull ") + e.what());
    }
  }
  const bool shot = !o.screenshot.empty();
  std::string error;
  GlfwSession glfw;
  GLFWwindow* win = open_gl_window(shot ? std::min(o.width, 256) : o.width, shot ? std::min(o.height, 256) : o.height,
                                   "silclip - " + o.session.model, !shot, 0, &error);
  if (!win) throw InputError(error);
  {
    App app;
    app.session = current.get();
    app.shared.mode = o.mode;
    app.shared.selected_node = static_cast<int>(o.node);
    app.verify_pending = o.verify;
    app.node_check_pending = o.node >= 0;
    if (!app.renderer.init(&error)) throw InputError(error);
    app.platform.install(win, &app.ctx);
    app.platform.force_content_scale(o.scale);
    use_layout(app, o.layout, o.reset_layout);
    set_panel_options(app, o.panel_options);
    select_tab(app, o.panel);
    first.start();  // nothing above can fail from here on without waiting for it
    if (!shot) app.note_opened(o.session.model);
    print_deferred_notices();  // the first model's, once the checks above have passed
    if (shot) {
      Session& session = first;
      app.dock.autosave_path.clear();
      std::vector<std::uint8_t> image;
      std::string shot_timing;
      std::chrono::steady_clock::time_point viewport_t0, viewport_t1;
      try {
        OffscreenTarget target = create_offscreen_target(o.width, o.height);
        const auto t0 = std::chrono::steady_clock::now();
        long long after_ready = 0;
        bool was_idle = false;
        std::vector<double> frame_ms, render_ms;  // of the frames counted: the whole frame, the panels' GL work
        auto frame_t0 = std::chrono::steady_clock::now();
        while (after_ready < o.frames) {
          frame_t0 = std::chrono::steady_clock::now();
          glfwPollEvents();
          app.platform.new_frame();
          app.ctx.input.display_size = {static_cast<float>(o.width), static_cast<float>(o.height)};
          app.build_frame(win);
          if (session.stage() == Session::Stage::Failed) throw InputError(session.status());
          if (!app.node_error.empty()) throw InputError(app.node_error);
          // Counted once the model is ready and no bake a panel asked for is pending (nor the
          // silhouette levels, with Viewport.adaptive on), from the second such frame on (the
          // first made the panels' textures).
          const bool idle = session.ready() && !session.busy() && !session.bake_pending() && !session.nesting_pending() &&
                            !session.inspection_pending() && !session.external_loading() && !app.verify_pending &&
                            !(session.adaptive() && session.ladder_pending());
          if (idle && was_idle) {
            ++after_ready;
            frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_t0).count());
            render_ms.push_back(app.shared.render_ms);
          }
          else if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > o.wait_s)
            leave_now(("the model was not ready within " + std::to_string(static_cast<int>(o.wait_s)) + " s").c_str());
          else if (!idle)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
          was_idle = idle;
          draw_ui_frame(app.renderer, app.ctx.draw_data(), target.fbo, o.width, o.height, kClear);
          if (idle && was_idle && !frame_ms.empty()) {  // the frame's whole time, its picture drawn
            glFinish();
            frame_ms.back() = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_t0).count();
          }
        }
        image = read_ui_frame(target);
        if (o.viewport_only) {
          // The viewport's picture alone, timed from the render to the file written below.
          ViewportShot vs;
          vs.width = o.width, vs.height = o.height, vs.supersample = o.supersample, vs.transparent = o.transparent;
          std::copy(kClear, kClear + 4, vs.background);
          viewport_t0 = std::chrono::steady_clock::now();
          image = render_viewport_shot(session, app.shared, vs);
          viewport_t1 = std::chrono::steady_clock::now();
        }
        if (!frame_ms.empty()) {
          auto median = [](std::vector<double> v) {
            std::sort(v.begin(), v.end());
            return v[v.size() / 2];
          };
          shot_timing = "view: per frame (median of " + std::to_string(frame_ms.size()) + "): " +
                        std::to_string(median(frame_ms)).substr(0, 6) + " ms the whole frame, " +
                        std::to_string(median(render_ms)).substr(0, 6) + " ms the panels' GL work\n";
        }
        destroy_offscreen_target(target);
      } catch (const GlError& e) {
        session.cancel();
        if (session.any_work_running()) leave_now(e.what());
        throw InputError(e.what());
      } catch (const InputError& e) {
        session.cancel();
        if (session.any_work_running()) leave_now(e.what());
        throw;
      }
      write_image_rgba8(o.screenshot, o.width, o.height, image.data());
      if (session.first_clipped_s >= 0)
        std::printf("view: first clipped frame after %.2f s, %s faces (%s); cache: %s\n", session.first_clipped_s,
                     with_commas(session.original_faces()).c_str(), session.preparation_summary().c_str(),
                     session.cache_summary().c_str());
      std::printf("view: %s, %lld frames at %dx%d -> %s\n", o.session.model.c_str(), o.frames, o.width, o.height,
                  o.screenshot.c_str());
      if (o.viewport_only)
        std::printf("view: the viewport alone at %dx%d, %dx supersampled (rendered at %dx%d), %s background: %.3f s "
                    "from the render to the file written (%.3f s the render and the filter, %.3f s the PNG)\n",
                    o.width, o.height, o.supersample, o.width * o.supersample, o.height * o.supersample,
                    o.transparent ? "transparent" : "solid",
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - viewport_t0).count(),
                    std::chrono::duration<double>(viewport_t1 - viewport_t0).count(),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - viewport_t1).count());
      for (std::size_t i = 0; i < session.externals().size(); ++i) {
        const ExternalHull& e = session.externals()[i];
        std::printf("view: hull %s: %zu faces, %s%s%s\n", e.path.c_str(), e.mesh.face_count(), e.outer ? "outer" : "inner",
                    e.note.empty() ? "" : ", ", e.note.c_str());
      }
      if (const NestingReport* r = session.nesting()) {
        if (session.external() >= 0)
          std::printf("view: hull %s (%zu faces): %s\n", session.externals()[static_cast<std::size_t>(session.external())].path.c_str(),
                      session.coarse().face_count(), r->message().c_str());
        else
          std::printf("view: level %d (%zu faces): %s\n", session.level(), session.coarse().face_count(), r->message().c_str());
      }
      std::fputs(shot_timing.c_str(), stdout);
      if (const SilhouetteLadder* l = session.ladder())  // waited for with Viewport.adaptive on
        std::printf("view: %zu silhouette levels, %zu to %zu faces, built in %.1f s%s%s\n", l->levels.size(),
                    l->levels.front().faces, l->levels.back().faces, session.ladder_s, l->note.empty() ? "" : ": ",
                    l->note.c_str());
      if (const BakeResult* b = session.bake())
        std::printf("view: level %d baked: %dx%d atlas, normal%s map\n", session.level(), b->layout.width, b->layout.height,
                    b->color_map.empty() ? "" : " and colour");
    } else {
      glfwSwapInterval(1);
      app.ctx.item_log_enabled = !o.geometry.empty();
      glfwSetWindowUserPointer(win, &app);
      glfwSetDropCallback(win, [](GLFWwindow* w, int count, const char** paths) {
        App* a = static_cast<App*>(glfwGetWindowUserPointer(w));
        if (count <= 0) return;
        if (a->session->ready())
          a->dropped_file = paths[count - 1];  // asked in the next frame
        else
          for (int i = 0; i < count; ++i) a->dropped.emplace_back(paths[i]);
      });
      std::string last_geometry;
      // An error here (GL, an unwritable --geometry) is reported at once, not after the
      // background work it would otherwise wait for.
      try {
        std::uint64_t seen_events = app.platform.input_events();
        int frames_since_input = 0, seen_w = 0, seen_h = 0;
        for (long long n = 0; !glfwWindowShouldClose(win) && (o.frames == 0 || n < o.frames); ++n) {
          // A frame only when something may have changed: the user did something in the last
          // few frames (an immediate-mode UI settles over two or three) or input still waits
          // in the queue, then at once; background work to collect (hulls, forest, a bake, a
          // nesting check, an export, a replaced model's build), a few times a second for the
          // progress text; otherwise sleep until an event, waking four times a second for
          // tooltips. An idle window then costs nothing instead of a core (llvmpipe) or the GPU.
          const bool preparing = app.session->stage() != Session::Stage::Ready && app.session->stage() != Session::Stage::Failed;
          const bool working = preparing || app.session->any_work_pending() || !app.retired.empty() ||
                               app.export_in_flight() || app.verify_pending ||
                               app.save_request != App::SaveRequest::None;
          if (frames_since_input < 3 || app.platform.input_queued() || n == 0) glfwPollEvents();
          else glfwWaitEventsTimeout(app.shared.animating ? 1.0 / 60.0 : working ? 0.1 : 0.25);
          // A resized window settles over frames like input does (the dock lays out again).
          int size_w = 0, size_h = 0;
          glfwGetFramebufferSize(win, &size_w, &size_h);
          if (app.platform.input_events() != seen_events || size_w != seen_w || size_h != seen_h) {
            seen_events = app.platform.input_events();
            seen_w = size_w, seen_h = size_h;
            frames_since_input = 0;
          } else {
            ++frames_since_input;
          }
          const auto frame_start = std::chrono::steady_clock::now();
          app.open_dropped(win, o.session, current);
          app.free_retired();
          app.platform.new_frame();
          app.build_frame(win);
          int fw = 0, fh = 0;
          glfwGetFramebufferSize(win, &fw, &fh);
          draw_ui_frame(app.renderer, app.ctx.draw_data(), 0, fw, fh, kClear);
          app.save_if_asked(fw, fh);
          glfwSwapBuffers(win);
          app.shared.last_frame_ms =
              std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
          if (!o.geometry.empty()) {
            std::string g = app.geometry_text();
            if (g != last_geometry) {
              write_text_atomically(o.geometry, g);
              last_geometry = std::move(g);
            }
          }
        }
      } catch (const std::exception& e) {
        const bool exported = app.finish_export();
        app.cancel_sessions();
        if (!exported || app.sessions_working()) leave_now(e.what());
        throw;
      }
      if (app.dock.changed() && !app.dock.autosave_path.empty()) {
        std::string e;
        if (!app.dock.save_to(app.dock.autosave_path, &e)) std::fprintf(stderr, "silclip: %s\n", e.c_str());
      }
      glfwSetDropCallback(win, nullptr);
      // Closed while hulls, a forest, a bake, a nesting check or an export are still running (the
      // layout is saved above): the export has a second to write its file, every other job is
      // cancelled; one still running after a short grace (a builder finishing its step, a bake
      // finishing its chunk) is not waited for.
      const bool exported = app.finish_export();
      app.cancel_sessions();
      for (int i = 0; i < 20 && app.sessions_working(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (!exported || app.sessions_working()) leave_now(nullptr);
    }
  }
  glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(win);
  return 0;
}

}  // namespace silclip
