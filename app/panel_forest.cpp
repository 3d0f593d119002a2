// silclip — the Forest panel: the search forest of anchored cones (paper 5) as the run time
// reads it, node by node: each node's own edges, its cone angle and subtree, and what the
// viewport's eye does with it — inside its front cone (every face below front-facing: skipped),
// inside its back cone (every face back-facing: skipped), or neither (its edges are tested and
// its children visited).
#include <cmath>
#include <cstdio>

#include "silhouette/anchored_cones.h"
#include "silhouette/flat_forest.h"
#include "ui/layout.h"
#include "ui/tree.h"
#include "ui/widgets.h"
#include "workbench_panels.h"

namespace silclip {
namespace {

struct NodeInfo {
  std::size_t unit;
  std::uint32_t edges, subtree_nodes, subtree_edges;
  double theta_deg;  // < 0: no cones (the normals surround the origin), never culled
  int verdict;       // 1: in the front cone, -1: in the back cone, 0: tested
};


NodeInfo node_info(const FlatForest& f, const ViewState& v, std::size_t u, const float eye[3]) {
  const StreamNode& n = f.node_at(u);
  NodeInfo info{u, n.edge_count, 0, 0, -1.0, 0};
  const double len = std::sqrt(double(n.scaled_axis[0]) * n.scaled_axis[0] + double(n.scaled_axis[1]) * n.scaled_axis[1] +
                               double(n.scaled_axis[2]) * n.scaled_axis[2]);
  if (len > 0.0) info.theta_deg = std::acos(std::min(1.0, 1.0 / len)) * 180.0 / 3.14159265358979323846;
  if (len > 0.0) {
    if (in_anchored_cone(n.front_apex, n.scaled_axis, eye, 1.0f)) info.verdict = 1;
    else if (in_anchored_cone(n.back_apex, n.scaled_axis, eye, -1.0f)) info.verdict = -1;
  }
  info.subtree_nodes = v.forest_nodes_before[n.skip] - v.forest_nodes_before[u];
  info.subtree_edges = v.forest_edges_before[n.skip] - v.forest_edges_before[u];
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
void show_node(ui::Context& ctx, const FlatForest& f, std::size_t u, const float eye[3], ViewState& v, int depth) {
  const NodeInfo info = node_info(f, v, u, eye);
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

}  // namespace

void panel_forest(ui::Context& ctx, Session& s, ViewState& v) {
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  const FlatForest& f = s.scene().forest;
  count_forest_records(f, v);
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
  int& page = v.forest_page;
  const int pages = static_cast<int>((f.roots + kPage - 1) / kPage);
  if (pages > 1) {
    std::snprintf(buf, sizeof buf, "roots %d-%d of %zu", page * kPage, std::min<int>((page + 1) * kPage, static_cast<int>(f.roots)) - 1,
                  f.roots);
    ui::slider_int(ctx, "page", &page, 0, pages - 1, buf);
  }
  page = std::max(0, std::min(page, pages - 1));
  if (is_forest_node(f, v, v.selected_node)) {
    const NodeInfo i = node_info(f, v, static_cast<std::size_t>(v.selected_node), eye);
    label(buf, sizeof buf, i);
    ui::text(ctx, std::string("selected ") + std::string(ui::label_display_text(buf)));
    ui::checkbox(ctx, "show it in the viewport (own edges yellow, subtree orange, front cone green, back red)",
                 &v.show_selected_node);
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

}  // namespace silclip
