// silclip — the Forest panel: the search forest of anchored cones (paper 5) as the run time
// reads it, node by node: each node's own edges, its cone angle and subtree, and what the
// viewport's eye does with it — inside its front cone (every face below front-facing: skipped),
// inside its back cone (every face back-facing: skipped), or neither (its edges are tested and
// its children visited). The node selected (shared: the command line's --node sets it) is drawn
// over the viewport, its own edges yellow, the rest of its subtree orange and its two anchored
// cones green (front) and red (back). Option: show_node (0/1).
#include <cmath>
#include <cstdio>

#include "panel.h"
#include "silhouette/anchored_cones.h"
#include "silhouette/flat_forest.h"
#include "ui/layout.h"
#include "ui/tree.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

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
  if (len > 0.0) info.theta_deg = std::acos(std::min(1.0, 1.0 / len)) * 180.0 / 3.14159265358979323846;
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
  if (!open) return;
  if (!leaf && depth < 64)
    for (std::size_t c = f.next_record(u); c < n.skip; c = f.node_at(c).skip) show_node(ctx, f, c, eye, v, depth + 1);
  ui::tree_pop(ctx);
}

class ForestPanel final : public Panel {
 public:
  const char* name() const override { return "Forest"; }
  void ui(ui::Context& ctx, Session& s, SharedView& v) override;
  void overlay(Session& s, SharedView& v, Overlay& o) override;
  void save_options(PanelOptions& out) const override { out.emplace_back("show_node", show_node_ ? "1" : "0"); }
  void load_options(const PanelOptions& in) override { read_bool_option(in, "show_node", &show_node_); }

 private:
  bool show_node_ = true;  // the selected node's edges and cones over the viewport
  int page_ = 0;           // which hundred roots the list shows
};

void ForestPanel::ui(ui::Context& ctx, Session& s, SharedView& v) {
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  const FlatForest& f = s.scene().forest;
  v.forest_records.count(f);
  char buf[220];
  std::snprintf(buf, sizeof buf, "%zu nodes (%zu without cones), %zu roots, depth %zu, %zu edges, %.1f MB", f.nodes,
                f.nodes_without_cones, f.roots, f.max_depth, f.edges, static_cast<double>(f.bytes()) / 1e6);
  ui::text_disabled(ctx, buf);
  std::snprintf(buf, sizeof buf, "built with cost ratio k_a/k_e = %.3g (view --edge-cost; 1.33 is the paper's)",
                ForestBuildOptions{}.k_a / s.options().edge_cost);
  ui::text_disabled(ctx, buf);

  const RenderCamera cam = view_camera(v, std::max(v.viewport_w, 1), std::max(v.viewport_h, 1));
  const double eye_d[3] = {cam.eye.x, cam.eye.y, cam.eye.z};
  float eye[3];
  eye_to_local(s.scene().silhouette_mesh, eye_d, eye);

  // Roots in stream order, a page at a time (a forest has thousands).
  constexpr int kPage = 100;
  int& page = page_;
  const int pages = static_cast<int>((f.roots + kPage - 1) / kPage);
  if (pages > 1) {
    std::snprintf(buf, sizeof buf, "roots %d-%d of %zu", page * kPage, std::min<int>((page + 1) * kPage, static_cast<int>(f.roots)) - 1,
                  f.roots);
    ui::slider_int(ctx, "page", &page, 0, pages - 1, buf);
  }
  page = std::max(0, std::min(page, pages - 1));
  if (v.forest_records.is_node(f, v.selected_node)) {
    const NodeInfo i = node_info(f, v.forest_records, static_cast<std::size_t>(v.selected_node), eye);
    label(buf, sizeof buf, i);
    ui::text(ctx, std::string("selected ") + std::string(ui::label_display_text(buf)));
    ui::checkbox(ctx, "show it in the viewport (own edges yellow, subtree orange, front cone green, back red)",
                 &show_node_);
    ui::same_line(ctx);
    if (ui::button(ctx, "clear")) v.selected_node = -1;
  } else {
    ui::text_disabled(ctx, "click a node to show its edges and anchored cones in the viewport");
  }
  ui::separator(ctx);
  ui::begin_child(ctx, "roots", {0.0f, 0.0f}, false);
  int index = 0;
  for (std::size_t u = 0; u < f.stream.size(); u = f.node_at(u).skip, ++index) {
    if (index < page * kPage) continue;
    if (index >= (page + 1) * kPage) break;
    show_node(ctx, f, u, eye, v, 0);
  }
  ui::end_child(ctx);
}

void ForestPanel::overlay(Session& s, SharedView& v, Overlay& o) {
  if (!show_node_) return;
  SilhouetteClippingScene& sc = s.scene();
  const FlatForest& f = sc.forest;
  if (!v.forest_records.is_node(f, v.selected_node)) return;
  const std::size_t u = static_cast<std::size_t>(v.selected_node);
  const StreamNode& n = f.node_at(u);
  const glm::dvec3 centre(sc.silhouette_mesh.centre[0], sc.silhouette_mesh.centre[1], sc.silhouette_mesh.centre[2]);
  const std::vector<double>& P = s.original().positions;
  auto point = [&](const glm::dvec3& world) { o.point(world); };
  auto vertex = [&](std::uint32_t i) { point({P[3 * i], P[3 * i + 1], P[3 * i + 2]}); };
  auto colour = [&](float r, float g, float b) { o.colour(r, g, b); };
  // Edges of the subtree: the records in [u, skip).
  for (std::size_t c = u; c < n.skip; c = f.next_record(c)) {
    const StreamNode& m = f.node_at(c);
    for (std::uint32_t e = 0; e < m.edge_count; ++e) {
      vertex(f.edge_vertices[2 * (m.first_edge + e)]);
      vertex(f.edge_vertices[2 * (m.first_edge + e) + 1]);
      if (c == u) colour(1.0f, 0.9f, 0.2f);
      else colour(1.0f, 0.55f, 0.1f);
    }
  }
  // Its two anchored cones — apexes af.o and ab.o, axis n and -n, half-angle theta — as 16
  // generators each out to the model's radius.
  const glm::dvec3 sa(n.scaled_axis[0], n.scaled_axis[1], n.scaled_axis[2]);
  const double len = glm::length(sa);
  if (len > 0.0) {
    const glm::dvec3 axis = sa / len;
    const double cos_t = std::min(1.0, 1.0 / len), sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
    const glm::dvec3 t1 = glm::normalize(std::abs(axis.x) < 0.9 ? glm::cross(axis, glm::dvec3(1, 0, 0))
                                                                 : glm::cross(axis, glm::dvec3(0, 1, 0)));
    const glm::dvec3 t2 = glm::cross(axis, t1);
    const double reach = sc.silhouette_mesh.radius;
    for (int side = 0; side < 2; ++side) {
      const float* a = side == 0 ? n.front_apex : n.back_apex;
      const glm::dvec3 apex = centre + glm::dvec3(a[0], a[1], a[2]);
      const glm::dvec3 dir = side == 0 ? axis : -axis;
      glm::dvec3 prev{};
      for (int k = 0; k <= 16; ++k) {
        const double phi = 2.0 * 3.14159265358979323846 * k / 16.0;
        const glm::dvec3 g = cos_t * dir + sin_t * (std::cos(phi) * t1 + std::sin(phi) * t2);
        const glm::dvec3 tip = apex + reach * g;
        if (k < 16) {
          point(apex), point(tip);
          side == 0 ? colour(0.3f, 0.9f, 0.4f) : colour(0.95f, 0.35f, 0.3f);
        }
        if (k > 0) {
          point(prev), point(tip);
          side == 0 ? colour(0.3f, 0.9f, 0.4f) : colour(0.95f, 0.35f, 0.3f);
        }
        prev = tip;
      }
    }
  }
}

}  // namespace

std::unique_ptr<Panel> make_forest_panel() { return std::make_unique<ForestPanel>(); }

}  // namespace silclip
