// silclip — the Forest panel: the search forest of anchored cones (paper 5) as the run time
// reads it, in two views.
//
// "step through": the extraction's walk for the viewport's eye, one node at a time
// (silhouette/forest_traversal_trace.h, the same walk, its totals the extraction's). Each step
// draws the current node's two anchored cones over the viewport (front green, back red) and
// marks it front-culled (its subtree's edges green: every face below faces the eye), back-culled
// (red: every face below faces away) or tested (its own edges blue, those found to be silhouette
// edges yellow); the nodes visited before stay in dimmer colours. Buttons: to start, back one,
// play/pause (a speed in steps a second), on one, to end; with the panel showing and no text
// field editing, Space plays or pauses, PageUp steps back and PageDown on. Stepping past either
// end stops there. The trace is made once per eye: an eye that moves (the camera orbits)
// restarts it at node 0, and the counter says so. The forest is the original's, so the hull
// level shown does not change the walk.
//
// "nodes": every node, roots a hundred at a time: its own edges, its cone angle and subtree,
// and what the viewport's eye does with it. The node selected (shared: the command line's
// --node sets it; a step selects the node it stands on) is drawn over the viewport, its own
// edges yellow, the rest of its subtree orange and its cones green and red.
//
// Options kept with the layout: show_node (0/1), view (0 step through, 1 nodes). Read for one
// run and not kept (--set; a step belongs to one eye): step (the number of nodes visited,
// clamped to the walk's end), until (a stream unit: step on until that node is visited),
// play (0/1), speed (steps a second, 1-200).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "panel.h"
#include "silhouette/anchored_cones.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_traversal_trace.h"
#include "step_through.h"
#include "ui/layout.h"
#include "ui/tree.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

constexpr double kPi = 3.14159265358979323846;

// --- the colours, over the viewport and in the legend ---
struct Hue {
  float r, g, b;
};
constexpr Hue kFrontHue{0.3f, 0.9f, 0.4f}, kBackHue{0.95f, 0.35f, 0.3f}, kTestedHue{0.35f, 0.65f, 1.0f},
    kFoundHue{1.0f, 0.88f, 0.15f}, kOwnHue{1.0f, 0.9f, 0.2f}, kSubtreeHue{1.0f, 0.55f, 0.1f};
// The nodes visited before the current one, blended over the picture: a skipped subtree
// faintly (it covers much of the model), a tested node's edges more, its silhouette edges
// nearly fully (the silhouette grows as the walk goes on).
constexpr float kCulledBefore = 0.16f, kTestedBefore = 0.45f, kFoundBefore = 0.8f;
constexpr float kDim = 0.42f;  // the legend's swatch for them

ui::Color ui_colour(Hue h, float k = 1.0f) {
  auto c = [k](float v) { return static_cast<unsigned>(std::lround(std::min(1.0f, v * k) * 255.0f)); };
  return ui::rgba(c(h.r), c(h.g), c(h.b));
}

// --- what the words mean (tooltips) ---
constexpr const char* kWhat = "which edges can be silhouette edges from this eye";
constexpr const char* kWhatTip =
    "Which edges can be silhouette edges from this eye: the walk skips whole clusters whose faces all face the eye\n"
    "or all face away - their anchored cones say when.\n\n"
    "A silhouette edge joins a face that faces the eye and one that faces away. The forest groups the\n"
    "edges into clusters (nodes); each node has two anchored cones. An eye inside the front cone sees\n"
    "every face below the node from the front, one inside the back cone sees every face from behind:\n"
    "either way no edge below can be a silhouette edge, and the walk skips the whole subtree. Otherwise\n"
    "it tests the node's own edges and goes on to its children. The forest is the original mesh's, so\n"
    "the hull level shown does not change the walk.";
constexpr const char* kNodeTip =
    "node U: the stream unit where the node's record starts (view --node U selects it)\n"
    "E edges: its own edges, tested when the walk reaches it and does not skip it\n"
    "B below: the edges of its subtree under it (its children's, their children's, ...)\n"
    "theta: the half-angle of its two anchored cones, in degrees (deg)\n"
    "front: skipped: the viewport's eye is inside its front cone (every face below faces the eye)\n"
    "back: skipped: the eye is inside its back cone (every face below faces away)\n"
    "tested: neither; its own edges are tested and its children visited\n"
    "no cones: its normals leave no cone (they surround a direction's opposite); never skipped";
constexpr const char* kStatsTip =
    "nodes: clusters of edges in the forest; without cones: nodes never skipped; roots: trees the\n"
    "walk goes through one after another; depth: the longest root-to-leaf path, in nodes; edges: the\n"
    "original's; MB: the forest's memory (10^6 bytes), node records and edge planes.\n"
    "k_a/k_e: what the build counted a node's cone test to cost against one edge test.";
constexpr const char* kCounterTip =
    "node k of K: k nodes of the walk's K visited so far (K is the number of node records the\n"
    "extraction reads from this eye, the count it reports as nodes tested)\n"
    "unit: the node's stream unit (the nodes view lists it); depth: 0 for a root\n"
    "front-culled / back-culled: the eye is inside its front / back cone: the subtree is skipped\n"
    "tested: its own edges are classified, and its children visited\n"
    "edges tested, found: own edges classified, and those that are silhouette edges, over the\n"
    "k nodes so far; at node K they equal the extraction's totals for this eye";

// --- laying out text, legends and rows ---

// Puts the next item beside the last one when `width` still fits on that line.
void next_in_flow(ui::Context& ctx, float width) {
  const ui::WindowState& w = *ctx.current_window();
  if (w.last_item.x1 + ctx.metrics().item_spacing_x + width <= w.content_rect.x1) ui::same_line(ctx);
}

float button_width(ui::Context& ctx, std::string_view shown) {
  return std::round(ctx.font().text_width(shown) + 2.0f * ctx.metrics().frame_padding_x);
}

// Text wrapped to the content width (ui::text_wrapped) with its tooltip (if any), logged for
// --geometry under `log` (if any).
void wrapped_text(ui::Context& ctx, std::string_view s, bool disabled, const char* tooltip, const char* log = nullptr) {
  disabled ? ui::text_wrapped_disabled(ctx, s) : ui::text_wrapped(ctx, s);
  if (tooltip) ui::item_tooltip(ctx, tooltip);
  if (log) ctx.log_item(log, ctx.current_window()->last_item);
}

// One legend entry: a swatch of the colour and its words, beside the last entry while it fits.
void legend_entry(ui::Context& ctx, ui::Color colour, std::string_view words, const char* tooltip, bool first) {
  const float h = ctx.font().line_height();
  const float sq = std::round(h * 0.7f), gap = ctx.metrics().inner_spacing_x;
  const float w = sq + gap + ctx.font().text_width(words);
  if (!first) next_in_flow(ctx, w);
  const ui::Rect r = ui::layout_item(ctx, {w, h});
  ui::DrawList& dl = ctx.current_window()->draw_list;
  const float y0 = std::round(r.y0 + (h - sq) * 0.5f);
  dl.add_rect_filled({r.x0, y0, r.x0 + sq, y0 + sq}, colour);
  dl.add_text(ctx.font(), {r.x0 + sq + gap, r.y0}, ctx.metrics().text, words);
  ctx.log_item(std::string("legend ") + std::string(words), r);
  ui::item_tooltip(ctx, tooltip);
}

// --- the nodes view ---

struct NodeInfo {
  std::size_t unit;
  std::uint32_t edges, subtree_nodes, subtree_edges;
  double theta_deg;  // < 0: no cones (the normals surround the origin), never culled
  int verdict;       // 1: in the front cone, -1: in the back cone, 0: tested
};

NodeInfo node_info(const FlatForest& f, const ForestRecords& rec, std::size_t u, const float eye[3]) {
  const StreamNode& n = f.node_at(u);
  NodeInfo info{u, n.edge_count, 0, 0, -1.0, 0};
  const double len = std::sqrt(double(n.scaled_axis[0]) * n.scaled_axis[0] + double(n.scaled_axis[1]) * n.scaled_axis[1] +
                               double(n.scaled_axis[2]) * n.scaled_axis[2]);
  if (len > 0.0) info.theta_deg = std::acos(std::min(1.0, 1.0 / len)) * 180.0 / kPi;
  if (len > 0.0) {
    if (in_anchored_cone(n.front_apex, n.scaled_axis, eye, 1.0f)) info.verdict = 1;
    else if (in_anchored_cone(n.back_apex, n.scaled_axis, eye, -1.0f)) info.verdict = -1;
  }
  info.subtree_nodes = rec.nodes_before[n.skip] - rec.nodes_before[u];
  info.subtree_edges = rec.edges_before[n.skip] - rec.edges_before[u];
  return info;
}

void label(char* buf, std::size_t size, const NodeInfo& i) {
  const char* verdict = i.verdict > 0 ? "front: skipped" : i.verdict < 0 ? "back: skipped" : "tested";
  if (i.theta_deg >= 0.0)
    std::snprintf(buf, size, "node %zu: %u edges, %u below, theta %.1f deg, %s###n%zu", i.unit, i.edges,
                  i.subtree_edges - i.edges, i.theta_deg, verdict, i.unit);
  else
    std::snprintf(buf, size, "node %zu: %u edges, %u below, no cones, tested###n%zu", i.unit, i.edges,
                  i.subtree_edges - i.edges, i.unit);
}

// A node and, while open, its children (children are the subtrees between its own edges' end
// and its skip offset).
void show_node(ui::Context& ctx, const FlatForest& f, std::size_t u, const float eye[3], SharedView& v, int depth) {
  const NodeInfo info = node_info(f, v.forest_records, u, eye);
  char buf[200];
  label(buf, sizeof buf, info);
  const StreamNode& n = f.node_at(u);
  const bool leaf = f.next_record(u) >= n.skip;
  unsigned flags = leaf ? ui::kTreeNodeLeaf : 0u;
  if (static_cast<int>(u) == v.selected_node) flags |= ui::kTreeNodeSelected;
  const bool open = ui::tree_node_ex(ctx, buf, flags);
  if (ctx.is_item_hovered() && ctx.mouse_pressed()) v.selected_node = static_cast<int>(u);
  ui::item_tooltip(ctx, kNodeTip);
  if (!open) return;
  if (!leaf && depth < 64)
    for (std::size_t c = f.next_record(u); c < n.skip; c = f.node_at(c).skip) show_node(ctx, f, c, eye, v, depth + 1);
  ui::tree_pop(ctx);
}

// --- over the viewport ---

// Segments relative to `origin`, with a colour each (as Overlay keeps them).
struct Segments {
  std::vector<float> seg, col;
  // Keep one edge in `stride` of those offered to add_record_edges (1: every one).
  std::size_t stride = 1, offered = 0;
  // alpha < 1: blended over the picture (the nodes visited before the current one).
  void add(const glm::dvec3& origin, const glm::dvec3& a, const glm::dvec3& b, Hue h, float alpha = 1.0f) {
    for (const glm::dvec3* p : {&a, &b})
      for (int i = 0; i < 3; ++i) seg.push_back(static_cast<float>((*p)[i] - origin[i]));
    col.insert(col.end(), {h.r, h.g, h.b, alpha});
  }
  void clear() { seg.clear(), col.clear(), stride = 1, offered = 0; }
};

// The drawing's context: the original's positions and the forest's local frame.
struct ModelFrame {
  const std::vector<double>& positions;
  glm::dvec3 centre;
  double radius;
  glm::dvec3 vertex(std::uint32_t i) const { return {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]}; }
};

// A node's two anchored cones — apexes af.o and ab.o, axis n and -n, half-angle theta — as 16
// generators each out to the model's radius, and the circle through their ends.
void add_cones(Segments& out, const glm::dvec3& origin, const ModelFrame& m, const StreamNode& n) {
  const glm::dvec3 sa(n.scaled_axis[0], n.scaled_axis[1], n.scaled_axis[2]);
  const double len = glm::length(sa);
  if (!(len > 0.0)) return;
  const glm::dvec3 axis = sa / len;
  const double cos_t = std::min(1.0, 1.0 / len), sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
  const glm::dvec3 t1 = glm::normalize(std::abs(axis.x) < 0.9 ? glm::cross(axis, glm::dvec3(1, 0, 0))
                                                               : glm::cross(axis, glm::dvec3(0, 1, 0)));
  const glm::dvec3 t2 = glm::cross(axis, t1);
  for (int side = 0; side < 2; ++side) {
    const float* a = side == 0 ? n.front_apex : n.back_apex;
    const glm::dvec3 apex = m.centre + glm::dvec3(a[0], a[1], a[2]);
    const glm::dvec3 dir = side == 0 ? axis : -axis;
    const Hue hue = side == 0 ? kFrontHue : kBackHue;
    glm::dvec3 prev{};
    for (int k = 0; k <= 16; ++k) {
      const double phi = 2.0 * kPi * k / 16.0;
      const glm::dvec3 g = cos_t * dir + sin_t * (std::cos(phi) * t1 + std::sin(phi) * t2);
      const glm::dvec3 tip = apex + m.radius * g;
      if (k < 16) out.add(origin, apex, tip, hue);
      if (k > 0) out.add(origin, prev, tip, hue);
      prev = tip;
    }
  }
}

// The edges of the records in [u, end) of the stream.
void add_record_edges(Segments& out, const glm::dvec3& origin, const ModelFrame& m, const FlatForest& f, std::size_t u,
                      std::size_t end, Hue hue, float alpha) {
  for (std::size_t c = u; c < end; c = f.next_record(c)) {
    const StreamNode& r = f.node_at(c);
    for (std::uint32_t e = 0; e < r.edge_count; ++e) {
      if (out.offered++ % out.stride != 0) continue;
      const std::size_t lane = r.first_edge + e;
      out.add(origin, m.vertex(f.edge_vertices[2 * lane]), m.vertex(f.edge_vertices[2 * lane + 1]), hue, alpha);
    }
  }
}

// One visit of the trace: a culled node's subtree in its cone's colour, a tested node's own
// edges blue and its silhouette edges yellow; `current` at full strength, else blended.
void add_visit(Segments& out, const glm::dvec3& origin, const ModelFrame& m, const FlatForest& f,
               const ForestTraversalTrace& t, const TraceVisit& v, bool current) {
  const StreamNode& n = f.node_at(v.unit);
  if (v.verdict != TraceVerdict::Tested) {
    add_record_edges(out, origin, m, f, v.unit, n.skip, v.verdict == TraceVerdict::FrontCulled ? kFrontHue : kBackHue,
                     current ? 1.0f : kCulledBefore);
    return;
  }
  add_record_edges(out, origin, m, f, v.unit, f.next_record(v.unit), kTestedHue, current ? 1.0f : kTestedBefore);
  for (std::uint32_t i = 0; i < v.found_count; ++i) {
    const std::uint64_t e = t.found[v.found_begin + i];
    out.add(origin, m.vertex(directed_source(e)), m.vertex(directed_target(e)), kFoundHue, current ? 1.0f : kFoundBefore);
  }
}

// --- the panel ---

class ForestPanel final : public Panel {
 public:
  const char* name() const override { return "Forest"; }
  void ui(ui::Context& ctx, Session& s, SharedView& v) override;
  void render_gl(Session& /*s*/, SharedView& /*v*/) override { shown_ = false; }
  void overlay(Session& s, SharedView& v, Overlay& o) override;
  void model_replaced() override {
    traced_ = false, traced_forest_ = nullptr, cache_valid_ = false;
    steps_.set_stages({});
    note_.clear();
  }
  void save_options(PanelOptions& out) const override {
    out.emplace_back("show_node", show_node_ ? "1" : "0");
    if (view_ != 0) out.emplace_back("view", std::to_string(view_));
  }
  void load_options(const PanelOptions& in) override {
    read_bool_option(in, "show_node", &show_node_);
    read_int_option(in, "view", 0, 1, &view_);
    int step = -1;
    read_int_option(in, "step", 0, 1 << 30, &step);
    if (step >= 0) pending_step_ = step, pending_until_ = -1;
    int until = -1;
    read_int_option(in, "until", 0, 1 << 30, &until);
    if (until >= 0) pending_until_ = until, pending_step_ = -1;
    read_bool_option(in, "play", &pending_play_);
    int speed = -1;
    read_int_option(in, "speed", 1, 200, &speed);
    if (speed > 0) steps_.speed = speed;
  }

 private:
  void step_ui(ui::Context& ctx, SharedView& v);
  void nodes_ui(ui::Context& ctx, Session& s, SharedView& v, const float eye[3]);
  // Retraces when the eye or the forest changed; applies a step the options asked for. True
  // when it retraced.
  bool update_trace(const FlatForest& f, const float eye[3], const double eye_world[3]);
  // After the position moved from `before`: the node selected follows it, the note goes.
  void moved_from(int before, SharedView& v);
  int step() const { return static_cast<int>(steps_.position()); }
  int visits() const { return static_cast<int>(trace_.visits.size()); }
  void rebuild_cache(Session& s, const glm::dvec3& origin);

  // options
  bool show_node_ = true;  // the selected node's edges and cones over the viewport
  int view_ = 0;           // 0: step through, 1: nodes
  int page_ = 0;           // which hundred roots the nodes view shows
  // the step-through
  ForestTraversalTrace trace_;
  double eye_world_[3] = {0, 0, 0};  // the eye it is of, in the model's coordinates
  bool traced_ = false;
  const FlatForest* traced_forest_ = nullptr;
  std::vector<std::size_t> tested_before_, found_before_;  // over the first k visits, k = 0..K
  StepThrough steps_;          // visits shown, 0 (not started) .. K (the walk's end); play, speed
  bool pending_play_ = false;  // option: play once the first trace is made
  int pending_step_ = -1;  // options: the step to show once the first trace is made
  long long pending_until_ = -1;
  std::string note_;       // why the walk is at node 0 (the eye moved), or where `until` failed
  bool shown_ = false;     // ui() ran this frame (render_gl clears it): draw the step
  // what the step draws, remade when the step, the trace or the origin changes
  Segments cache_;
  bool cache_valid_ = false;
  int cached_step_ = -1;
  glm::dvec3 cached_origin_{0.0};
};

bool ForestPanel::update_trace(const FlatForest& f, const float eye[3], const double eye_world[3]) {
  const bool same_eye = traced_ && trace_.eye[0] == eye[0] && trace_.eye[1] == eye[1] && trace_.eye[2] == eye[2];
  if (traced_ && same_eye && traced_forest_ == &f) return false;
  const bool moved = traced_ && traced_forest_ == &f;
  trace_ = trace_forest_traversal(f, eye);
  for (int k = 0; k < 3; ++k) eye_world_[k] = eye_world[k];
  traced_ = true, traced_forest_ = &f, cache_valid_ = false;
  tested_before_.assign(1, 0);
  found_before_.assign(1, 0);
  for (const TraceVisit& t : trace_.visits) {
    tested_before_.push_back(tested_before_.back() + t.edges_tested);
    found_before_.push_back(found_before_.back() + t.found_count);
  }
  int at = step();
  if (moved) {
    at = 0, steps_.pause();
    note_ = "the eye moved, so the trace restarted for the new eye";
  }
  if (pending_step_ >= 0) at = std::min(pending_step_, visits()), note_.clear();
  if (pending_until_ >= 0) {
    note_.clear();
    at = 0;
    for (int i = 0; i < visits(); ++i)
      if (trace_.visits[static_cast<std::size_t>(i)].unit == pending_until_) at = i + 1;
    if (at == 0)
      note_ = "node " + std::to_string(pending_until_) + " is not visited from this eye (not a node, or inside a skipped subtree)";
  }
  pending_step_ = -1, pending_until_ = -1;
  steps_.set_stages({static_cast<std::size_t>(visits()) + 1});
  steps_.seek(static_cast<std::size_t>(std::max(0, std::min(at, visits()))));
  if (pending_play_) steps_.toggle_play(), pending_play_ = false;
  return true;
}

void ForestPanel::moved_from(int before, SharedView& v) {
  const int now = step();
  note_.clear();
  if (now >= 1) v.selected_node = static_cast<int>(trace_.visits[static_cast<std::size_t>(now - 1)].unit);
  else if (before >= 1 && v.selected_node == static_cast<int>(trace_.visits[static_cast<std::size_t>(before - 1)].unit))
    v.selected_node = -1;
}

void ForestPanel::ui(ui::Context& ctx, Session& s, SharedView& v) {
  shown_ = true;
  what_is_this(ctx, "5", kWhat, kWhatTip, "forest what");
  if (!s.ready()) {
    wrapped_text(ctx, "The step-through and the node list wait for the forest: " + s.status(), true, nullptr,
                 "forest waiting");
    return;
  }
  if (!s.has_forest()) {
    wrapped_text(ctx, "No forest: " + s.hull_note(), true, nullptr, "forest waiting");
    return;
  }
  const FlatForest& f = s.scene().forest;
  v.forest_records.count(f);
  const RenderCamera cam = view_camera(v, std::max(v.viewport_w, 1), std::max(v.viewport_h, 1));
  const double eye_d[3] = {cam.eye.x, cam.eye.y, cam.eye.z};
  float eye[3];
  eye_to_local(s.scene().silhouette_mesh, eye_d, eye);
  // The first trace waits for the viewport to frame the model (its eye is the one to keep).
  if (v.framed) {
    const int selected_by_step = traced_ && step() >= 1 ? static_cast<int>(trace_.visits[static_cast<std::size_t>(step() - 1)].unit) : -1;
    if (update_trace(f, eye, eye_d)) {
      // The node the old step stood on is not the new walk's: unselect it (a node selected by
      // hand stays); a step the options asked for selects its node.
      if (selected_by_step >= 0 && v.selected_node == selected_by_step) v.selected_node = -1;
      if (step() >= 1) v.selected_node = static_cast<int>(trace_.visits[static_cast<std::size_t>(step() - 1)].unit);
    }
  }
  if (!traced_) {
    ui::text_disabled(ctx, "waiting for the viewport's eye");
    return;
  }

  {  // which view, and the forest's size beside it while it fits
    ui::radio_button(ctx, "step through", &view_, 0);
    ui::item_tooltip(ctx, "the walk for the viewport's eye, one node at a time");
    next_in_flow(ctx, ctx.frame_height() + ctx.font().text_width("nodes") + ctx.metrics().inner_spacing_x);
    ui::radio_button(ctx, "nodes", &view_, 1);
    ui::item_tooltip(ctx, "every node of the forest, its cones and what this eye does with it");
    char stats[160], tip[900];
    std::snprintf(stats, sizeof stats, "%zu nodes, %zu roots, depth %zu", f.nodes, f.roots, f.max_depth);
    std::snprintf(tip, sizeof tip,
                  "%zu nodes (%zu without cones), %zu roots, depth %zu, %zu edges, %.1f MB; built with the cost ratio "
                  "k_a/k_e = %.3g (view --edge-cost; 1.33 is the paper's)\n%s",
                  f.nodes, f.nodes_without_cones, f.roots, f.max_depth, f.edges, static_cast<double>(f.bytes()) / 1e6,
                  ForestBuildOptions{}.k_a / s.options().edge_cost, kStatsTip);
    next_in_flow(ctx, ctx.font().text_width(stats));
    ui::text_disabled(ctx, stats);
    ctx.log_item("forest stats", ctx.current_window()->last_item);
    ui::item_tooltip(ctx, tip);
  }
  if (view_ == 0) step_ui(ctx, v);
  else nodes_ui(ctx, s, v, eye);
}

void ForestPanel::step_ui(ui::Context& ctx, SharedView& v) {
  const int K = visits();
  // The shared row of controls (app/step_through.h); Space, PageUp and PageDown while the mouse
  // is over the panel or it was clicked last.
  const bool keys = ctx.shortcuts_available() && (ctx.is_current_window_hovered() || ctx.is_current_window_focused());
  const int before = step();
  step_controls(ctx, steps_, v, keys, "no node visited", "every node the walk visits from this eye", "forest");
  if (step() != before) moved_from(before, v);

  // The counter.
  char buf[320];
  const std::size_t k = static_cast<std::size_t>(step());
  if (step() == 0) {
    std::snprintf(buf, sizeof buf, "node 0 of %d: %s", K,
                  !note_.empty() ? note_.c_str() : "not started; > (or PageDown) visits the first root");
  } else {
    const TraceVisit& t = trace_.visits[k - 1];
    char what[160];
    if (t.verdict == TraceVerdict::Tested)
      std::snprintf(what, sizeof what, "tested: its %u edges, %u found", t.edges_tested, t.found_count);
    else
      std::snprintf(what, sizeof what, "%s: %u edges below skipped", t.verdict == TraceVerdict::FrontCulled ? "front-culled" : "back-culled",
                    t.skipped_edges);
    std::snprintf(buf, sizeof buf, "node %zu of %d: unit %u, depth %u, %s; edges tested %zu, found %zu so far%s", k, K, t.unit,
                  t.depth, what, tested_before_[k], found_before_[k], step() == K ? " (the end)" : "");
  }
  wrapped_text(ctx, buf, false, kCounterTip, "forest counter");
  // For scripted input: the counter in numbers, and the eye it is of.
  std::snprintf(buf, sizeof buf, "forest trace step %d of %d tested %zu found %zu playing %d restarted %d eye %.17g,%.17g,%.17g",
                step(), K, tested_before_[k], found_before_[k], steps_.playing() ? 1 : 0, step() == 0 && !note_.empty() ? 1 : 0,
                eye_world_[0], eye_world_[1], eye_world_[2]);
  ctx.log_item(buf, ctx.current_window()->last_item);

  // The legend.
  legend_entry(ctx, ui_colour(kFrontHue), "front cone, front-culled",
               "green: the current node's front cone, and a subtree skipped because the eye is inside it", true);
  legend_entry(ctx, ui_colour(kBackHue), "back cone, back-culled",
               "red: the current node's back cone, and a subtree skipped because the eye is inside it", false);
  legend_entry(ctx, ui_colour(kTestedHue), "tested", "blue: edges of a tested node, classified by their two faces", false);
  legend_entry(ctx, ui_colour(kFoundHue), "found", "yellow: tested edges found to be silhouette edges", false);
  legend_entry(ctx, ui_colour(kTestedHue, kDim), "visited before (fainter)",
               "the nodes visited before the current one keep their colours, fainter: a skipped subtree\n"
               "faintly, a tested node's edges more, the silhouette edges found nearly fully. Of the\n"
               "edges tested or skipped before, at most 8,000 are drawn (an even sample), so that a step\n"
               "draws within a frame", false);
}

void ForestPanel::nodes_ui(ui::Context& ctx, Session& s, SharedView& v, const float eye[3]) {
  const FlatForest& f = s.scene().forest;
  char buf[220];
  // Roots in stream order, a page at a time (a forest has thousands).
  constexpr int kPage = 100;
  const int pages = static_cast<int>((f.roots + kPage - 1) / kPage);
  if (pages > 1) {
    std::snprintf(buf, sizeof buf, "roots %d-%d of %zu", page_ * kPage, std::min<int>((page_ + 1) * kPage, static_cast<int>(f.roots)) - 1,
                  f.roots);
    ui::slider_int(ctx, "page", &page_, 0, pages - 1, buf);
  }
  page_ = std::max(0, std::min(page_, pages - 1));
  if (v.forest_records.is_node(f, v.selected_node)) {
    const NodeInfo i = node_info(f, v.forest_records, static_cast<std::size_t>(v.selected_node), eye);
    label(buf, sizeof buf, i);
    wrapped_text(ctx, std::string("selected ") + std::string(ui::label_display_text(buf)), false, kNodeTip, "forest selected");
    ui::checkbox(ctx, "show", &show_node_);
    ui::item_tooltip(ctx, "draw the selected node's edges and anchored cones over the viewport");
    next_in_flow(ctx, button_width(ctx, "clear"));
    if (ui::button(ctx, "clear")) v.selected_node = -1;
    ui::item_tooltip(ctx, "select no node");
    legend_entry(ctx, ui_colour(kOwnHue), "own", "yellow: the selected node's own edges", false);
    legend_entry(ctx, ui_colour(kSubtreeHue), "below", "orange: the edges below it (of the nodes in its subtree)", false);
    legend_entry(ctx, ui_colour(kFrontHue), "front", "green: its front anchored cone", false);
    legend_entry(ctx, ui_colour(kBackHue), "back", "red: its back anchored cone", false);
  } else {
    wrapped_text(ctx, "click a node to show its edges and anchored cones in the viewport", true, nullptr);
  }
  ui::separator(ctx);
  // The list takes what is left of the panel, two rows at least (the panel is small in the
  // default layout: three rows at 1280x800).
  const ui::WindowState& w = *ctx.current_window();
  const float rest = w.regions.back().inner.y1 - w.cursor_y;
  ui::begin_child(ctx, "roots", {0.0f, std::max(rest, 2.0f * ctx.frame_height())}, false);
  int index = 0;
  for (std::size_t u = 0; u < f.stream.size(); u = f.node_at(u).skip, ++index) {
    if (index < page_ * kPage) continue;
    if (index >= (page_ + 1) * kPage) break;
    show_node(ctx, f, u, eye, v, 0);
  }
  ui::end_child(ctx);
}

void ForestPanel::rebuild_cache(Session& s, const glm::dvec3& origin) {
  SilhouetteClippingScene& sc = s.scene();
  const FlatForest& f = sc.forest;
  const ModelFrame m{s.original().positions,
                     {sc.silhouette_mesh.centre[0], sc.silhouette_mesh.centre[1], sc.silhouette_mesh.centre[2]},
                     sc.silhouette_mesh.radius};
  cache_.clear();
  // A step must draw within a frame: software GL takes about 2 us a segment, so the nodes
  // visited before draw their found edges all and the rest (tested edges, skipped subtrees:
  // most of the model by the end) as an even sample of at most kBeforeSegments; the current
  // node draws all of its edges up to kCurrentSegments, a sample beyond.
  constexpr std::size_t kBeforeSegments = 8000, kCurrentSegments = 16000;
  const int at = step();
  std::size_t before = 0;
  for (int i = 0; i + 1 < at; ++i) {
    const TraceVisit& t = trace_.visits[static_cast<std::size_t>(i)];
    before += t.verdict == TraceVerdict::Tested ? t.edges_tested : t.skipped_edges;
  }
  cache_.stride = std::max<std::size_t>(1, (before + kBeforeSegments - 1) / kBeforeSegments);
  for (int i = 0; i + 1 < at; ++i) add_visit(cache_, origin, m, f, trace_, trace_.visits[static_cast<std::size_t>(i)], false);
  if (at >= 1) {
    const TraceVisit& cur = trace_.visits[static_cast<std::size_t>(at - 1)];
    const std::size_t edges = cur.verdict == TraceVerdict::Tested ? cur.edges_tested : cur.skipped_edges;
    cache_.stride = std::max<std::size_t>(1, (edges + kCurrentSegments - 1) / kCurrentSegments);
    cache_.offered = 0;
    add_visit(cache_, origin, m, f, trace_, cur, true);
    add_cones(cache_, origin, m, f.node_at(cur.unit));
  }
  cache_valid_ = true, cached_step_ = at, cached_origin_ = origin;
}

void ForestPanel::overlay(Session& s, SharedView& v, Overlay& o) {
  if (!s.has_forest()) return;
  SilhouetteClippingScene& sc = s.scene();
  const FlatForest& f = sc.forest;
  // The step, while the panel shows it.
  const bool stepping = shown_ && view_ == 0 && traced_ && traced_forest_ == &f && step() >= 1;
  int current = -1;
  if (stepping) {
    if (!cache_valid_ || cached_step_ != step() || cached_origin_ != o.origin) rebuild_cache(s, o.origin);
    o.seg.insert(o.seg.end(), cache_.seg.begin(), cache_.seg.end());
    o.col.insert(o.col.end(), cache_.col.begin(), cache_.col.end());
    current = static_cast<int>(trace_.visits[static_cast<std::size_t>(step() - 1)].unit);
  }
  // The node selected, unless it is the step's.
  if (!show_node_ || v.selected_node == current || !v.forest_records.is_node(f, v.selected_node)) return;
  const std::size_t u = static_cast<std::size_t>(v.selected_node);
  const StreamNode& n = f.node_at(u);
  const ModelFrame m{s.original().positions,
                     {sc.silhouette_mesh.centre[0], sc.silhouette_mesh.centre[1], sc.silhouette_mesh.centre[2]},
                     sc.silhouette_mesh.radius};
  Segments sel;
  add_record_edges(sel, o.origin, m, f, u, f.next_record(u), kOwnHue, 1.0f);
  add_record_edges(sel, o.origin, m, f, f.next_record(u), n.skip, kSubtreeHue, 1.0f);
  add_cones(sel, o.origin, m, n);
  o.seg.insert(o.seg.end(), sel.seg.begin(), sel.seg.end());
  o.col.insert(o.col.end(), sel.col.begin(), sel.col.end());
}

}  // namespace

std::unique_ptr<Panel> make_forest_panel() { return std::make_unique<ForestPanel>(); }

}  // namespace silclip
