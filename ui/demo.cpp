#include "ui/demo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/color.h"
#include "ui/combo.h"
#include "ui/drag.h"
#include "ui/layout.h"
#include "ui/menu.h"
#include "ui/plot.h"
#include "ui/popup.h"
#include "ui/table.h"
#include "ui/tree.h"
#include "ui/widgets.h"

namespace ui {
namespace {

const char* const kPanelBasics = "Basics";
const char* const kPanelValues = "Values";
const char* const kPanelTree = "Tree";
const char* const kPanelTable = "Table";
const char* const kPanelImage = "Image";
const char* const kPanelPlots = "Plots";
const char* const kPanelStats = "Stats";
const char* const kPanelHelp = "Help";

// Text, buttons, checkboxes, radio buttons, tooltips, progress bars and colour swatches.
void panel_basics(Context& ctx, DemoState& s) {
  text(ctx, "Immediate-mode UI, drawn by ui::Gl3Renderer.");
  text_disabled(ctx, "text_disabled: greyed-out text");
  separator(ctx);
  if (button(ctx, "Click me")) ++s.clicks;
  item_tooltip(ctx, "A tooltip: hover any item that has one");
  same_line(ctx);
  if (button(ctx, "Reset")) s.clicks = 0;
  same_line(ctx);
  char buf[96];
  std::snprintf(buf, sizeof buf, "clicked %d times", s.clicks);
  text(ctx, buf);
  checkbox(ctx, "Show details", &s.show_details);
  checkbox(ctx, "Wireframe", &s.wireframe);
  if (s.show_details) {
    indent(ctx);
    text(ctx, "Indented under the checkbox.");
    text_disabled(ctx, s.wireframe ? "wireframe: on" : "wireframe: off");
    unindent(ctx);
  }
  separator(ctx);
  radio_button(ctx, "Original", &s.mode, 0);
  same_line(ctx);
  radio_button(ctx, "Coarse", &s.mode, 1);
  same_line(ctx);
  radio_button(ctx, "Clipped", &s.mode, 2);
  progress_bar(ctx, s.progress);
  progress_bar(ctx, 1.0f, {-1.0f, 0.0f}, "baked 512 x 512");
  color_swatch(ctx, "front##sw", rgba(90, 160, 255));
  same_line(ctx);
  color_swatch(ctx, "back##sw", rgba(255, 120, 80));
  same_line(ctx);
  color_swatch(ctx, "silhouette##sw", rgba(255, 230, 90, 128));
  text(ctx, "Latin-1: caf\xc3\xa9, na\xc3\xafve, \xc2\xb1" "5 \xc2\xb0" "C");

  if (s.showcase) {
    // Pinned beside the first button for the screenshot.
    const Rect r = ctx.current_window()->rect;
    begin_tooltip(ctx, {r.x0 + 150.0f * ctx.input.content_scale, r.y0 + 96.0f * ctx.input.content_scale});
    text(ctx, "A tooltip: hover any item that has one");
    end_tooltip(ctx);
  }
}

// Sliders, drags, number fields, a combo and a colour editor.
void panel_values(Context& ctx, DemoState& s) {
  slider_float(ctx, "opacity", &s.opacity, 0.0f, 1.0f, "%.2f");
  slider_float(ctx, "angle", &s.angle, -180.0f, 180.0f, "%.1f deg");
  slider_int(ctx, "faces", &s.faces, 4, 5000);
  slider_int(ctx, "level", &s.level, 0, 6);
  drag_float(ctx, "scale", &s.scale, 0.01f, 0.01f, 100.0f, "%.2f");
  drag_int(ctx, "offset", &s.offset, 0.25f);
  input_float(ctx, "epsilon", &s.epsilon, "%.4f");
  input_int(ctx, "seed", &s.seed);
  color_edit(ctx, "tint", s.tint);
  if (button(ctx, "Open a popup")) open_popup(ctx, "demo popup");
  if (begin_popup(ctx, "demo popup")) {
    text(ctx, "A popup: a press outside closes it");
    if (button(ctx, "Close")) close_current_popup(ctx);
    end_popup(ctx);
  }
  text_disabled(ctx, "ctrl-click a slider or drag to type");
  static const char* const kModes[] = {"original", "coarse", "clipped", "clipped-aa", "stencil", "silhouette"};
  combo(ctx, "mode", &s.render_mode, kModes, 6);
  if (s.showcase && ctx.frame() == 1) {
    const Rect r = ctx.current_window()->last_item;
    open_popup(ctx, "mode", {r.x0, r.y1}, item_width(ctx));
  }
}

// Collapsing headers and tree nodes (the forest panel's way of listing nodes).
void panel_tree(Context& ctx, DemoState&) {
  if (collapsing_header(ctx, "Anchored-cone forest", true)) {
    if (tree_node(ctx, "root 0: 1,204 edges", true)) {
      if (tree_node(ctx, "node 12: theta 41.2 deg", true)) {
        tree_node_ex(ctx, "leaf 97: 3 edges", kTreeNodeLeaf);
        tree_pop(ctx);
        tree_node_ex(ctx, "leaf 98: 5 edges", kTreeNodeLeaf | kTreeNodeSelected);
        tree_pop(ctx);
        tree_pop(ctx);
      }
      if (tree_node(ctx, "node 13: theta 12.9 deg")) {
        text(ctx, "(closed by default)");
        tree_pop(ctx);
      }
      tree_pop(ctx);
    }
    if (tree_node(ctx, "root 1: 877 edges")) tree_pop(ctx);
  }
  if (collapsing_header(ctx, "Hull sequence")) text(ctx, "levels 500 ... 69,674 faces");
}

// A 10,000-row table: only the visible rows are submitted.
void panel_table(Context& ctx, DemoState& s) {
  constexpr int kRows = 10000;
  // The rest of the panel, scrolling inside the table (its header stays in view).
  const WindowState& w = *ctx.current_window();
  const float h = std::max(4.0f * ctx.frame_height(), w.content_rect.y1 - w.cursor_y);
  if (!begin_table(ctx, "faces", 4, {0.0f, h}, kTableRowBg | kTableBorders)) return;
  table_setup_column(ctx, "level", 60.0f, kColumnFixed);
  table_setup_column(ctx, "faces");
  table_setup_column(ctx, "volume ratio");
  table_setup_column(ctx, "nested", 70.0f, kColumnFixed);
  table_headers_row(ctx);
  ListClipper clip(ctx, kRows, table_row_height(ctx));
  char buf[48];
  for (int i = clip.first(); i < clip.last(); ++i) {
    table_next_row(ctx);
    ctx.push_id(i);
    table_next_column(ctx);
    std::snprintf(buf, sizeof buf, "%d", i);
    if (selectable(ctx, buf, s.selected_row == i)) s.selected_row = i;
    table_next_column(ctx);
    std::snprintf(buf, sizeof buf, "%d", 69674 - 6 * i);
    text(ctx, buf);
    table_next_column(ctx);
    std::snprintf(buf, sizeof buf, "%.4f", 1.0 + 0.1 * std::exp(-i / 1500.0) * (1.0 + 0.2 * std::sin(i * 0.37)));
    text(ctx, buf);
    table_next_column(ctx);
    text(ctx, i % 97 == 13 ? "no" : "yes");
    ctx.pop_id();
  }
  clip.end();
  end_table(ctx);
}

// The image view: wheel zooms about the mouse, drag pans, double-click fits; the texel under
// the mouse is read out from the CPU copy.
void panel_image(Context& ctx, DemoState& s) {
  ImageReadout px;
  const float h = std::max(ctx.frame_height() * 4.0f, ctx.current_window()->content_rect.height() - 2.0f * ctx.frame_height());
  image_view(ctx, "demo image", s.image, s.image_w, s.image_h, {0.0f, std::round(h)}, &s.image_view, &px);
  char buf[128];
  if (px.valid && !s.image_rgba.empty()) {
    const std::uint8_t* p = &s.image_rgba[(static_cast<std::size_t>(px.y) * static_cast<std::size_t>(s.image_w) +
                                           static_cast<std::size_t>(px.x)) * 4];
    std::snprintf(buf, sizeof buf, "texel (%d, %d) = %u %u %u %u   zoom %.2fx", px.x, px.y, p[0], p[1], p[2], p[3],
                  static_cast<double>(s.image_view.zoom));
  } else {
    std::snprintf(buf, sizeof buf, "%d x %d, zoom %.2fx: wheel zooms, drag pans, double-click fits", s.image_w,
                  s.image_h, static_cast<double>(s.image_view.zoom));
  }
  text(ctx, buf);
}

// Speed against size, the paper's Figure 9 as measured here (docs/benchmarks.md), log-log.
void panel_plots(Context& ctx, DemoState&) {
  static const double kSil[] = {126, 574, 1848, 3026, 3416};
  static const double kTree[] = {1.7, 10.3, 38.1, 74.1, 104.8};
  static const double kBrute[] = {2.3, 13.6, 57.1, 123.2, 174.6};
  PlotAxes axes;
  axes.x_label = "silhouette edges";
  axes.y_label = "us per view";
  axes.log_x = axes.log_y = true;
  const float h = std::max(ctx.frame_height() * 6.0f, ctx.current_window()->content_rect.height() - 4.0f);
  if (begin_plot(ctx, "Extraction time (bunny hull levels)", {0.0f, std::round(h)}, axes)) {
    plot_line(ctx, "anchored-cone forest", kSil, kTree, 5);
    plot_scatter(ctx, "forest (points)", kSil, kTree, 5);
    plot_line(ctx, "brute force", kSil, kBrute, 5);
    end_plot(ctx);
  }
}

void panel_stats(Context& ctx, DemoState& s) {
  const float dt = ctx.delta_time();
  if (ctx.frame() > 1) {
    s.frame_times[s.frame_count % DemoState::kFrameHistory] = dt;
    ++s.frame_count;
  }
  const int n = std::min(s.frame_count, DemoState::kFrameHistory);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += s.frame_times[i];
  const double mean = n > 0 ? sum / n : 0.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "frame %.2f ms, mean %.2f ms over %d", dt * 1000.0, mean * 1000.0, n);
  text(ctx, buf);
  // draw_data() is still the previous frame's until end_frame.
  const DrawData& dd = ctx.draw_data();
  std::size_t cmds = 0;
  for (const DrawList* l : dd.lists) cmds += l->commands.size();
  std::snprintf(buf, sizeof buf, "%zu lists, %zu draw calls, %zu vertices", dd.lists.size(), cmds, dd.total_vertices);
  text(ctx, buf);
  std::snprintf(buf, sizeof buf, "display %.0f x %.0f, scale %.2f", ctx.input.display_size.x, ctx.input.display_size.y,
                ctx.input.content_scale);
  text(ctx, buf);
  const Font& f = ctx.font();
  std::snprintf(buf, sizeof buf, "font %.0f px, %s", f.pixel_size(), f.is_bitmap() ? "bitmap" : "TrueType");
  text(ctx, buf);
}

void panel_help(Context& ctx, DemoState&) {
  text(ctx, "Drag a tab out of its bar to float it; drag it onto");
  text(ctx, "a drop target to dock it; drag the gaps to resize.");
  text(ctx, "Panels > (un)check a panel to close or reopen it.");
  text(ctx, "The layout is saved when you change it.");
}

struct Panel {
  const char* name;
  void (*body)(Context&, DemoState&);
};
const Panel kPanels[] = {{kPanelBasics, panel_basics}, {kPanelValues, panel_values}, {kPanelTree, panel_tree},
                         {kPanelTable, panel_table},   {kPanelImage, panel_image},   {kPanelPlots, panel_plots},
                         {kPanelStats, panel_stats},   {kPanelHelp, panel_help}};

}  // namespace

std::vector<std::uint8_t> make_demo_image(int width, int height) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(std::max(0, width)) * static_cast<std::size_t>(std::max(0, height)) * 4);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(width);
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
      const float dx = u - 0.5f, dy = v - 0.5f;
      const float r = std::sqrt(dx * dx + dy * dy);
      const bool checker = ((x / 8) + (y / 8)) % 2 == 0;
      const bool ring = std::fabs(r - 0.3f) < 0.02f;
      std::uint8_t* p = &px[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4];
      p[0] = static_cast<std::uint8_t>(ring ? 255 : 40 + 180 * u);
      p[1] = static_cast<std::uint8_t>(ring ? 230 : 40 + 160 * v);
      p[2] = static_cast<std::uint8_t>(ring ? 90 : (checker ? 200 : 120));
      p[3] = 255;
    }
  }
  return px;
}

DemoState::DemoState() {
  dock.default_layout = demo_default_layout;
  demo_default_layout(dock);
}

void demo_default_layout(DockSpace& d) {
  // | Basics        | Plots              | Values       |
  // |---------------|--------------------|--------------|
  // | Tree          | Image   | Table    | Stats, Help  |
  d.clear();
  d.dock(kPanelBasics, 0);
  const int rest = d.split(0, DropSide::Right, 0.74f);
  d.dock(kPanelPlots, rest);
  const int right = d.split(d.leaf_of(kPanelPlots), DropSide::Right, 0.33f);
  d.dock(kPanelValues, right);
  const int tree = d.split(d.leaf_of(kPanelBasics), DropSide::Bottom, 0.36f);
  d.dock(kPanelTree, tree);
  const int bottom = d.split(d.leaf_of(kPanelPlots), DropSide::Bottom, 0.5f);
  d.dock(kPanelImage, bottom);
  const int table = d.split(d.leaf_of(kPanelImage), DropSide::Right, 0.5f);
  d.dock(kPanelTable, table);
  const int stats = d.split(d.leaf_of(kPanelValues), DropSide::Bottom, 0.36f);
  d.dock(kPanelHelp, stats);
  d.dock(kPanelStats, d.leaf_of(kPanelHelp));
}

void show_demo(Context& ctx, DemoState& s) {
  if (begin_main_menu_bar(ctx)) {
    if (begin_menu(ctx, "Panels")) {
      s.dock.panels_menu(ctx);
      end_menu(ctx);
    }
    if (begin_menu(ctx, "Help")) {
      text(ctx, "silclip ui-demo: every widget of ui/, docked.");
      text_disabled(ctx, "The layout file:");
      text_disabled(ctx, s.dock.autosave_path.empty() ? "(not saved)" : s.dock.autosave_path.c_str());
      end_menu(ctx);
    }
    end_main_menu_bar(ctx);
  }
  const float top = main_menu_bar_height(ctx);
  s.dock.begin(ctx, {0.0f, top, ctx.input.display_size.x, std::max(top, ctx.input.display_size.y)});
  for (const Panel& p : kPanels) {
    if (s.dock.begin_panel(ctx, p.name)) p.body(ctx, s);
    s.dock.end_panel(ctx);
  }
  s.dock.end(ctx);
}

}  // namespace ui
