// silclip [view] [MODEL]: the desktop application (app/workbench.h).
#include <filesystem>
#include <limits>

#include "cli_args.h"
#include "commands.h"
#include "core/input_error.h"
#include "ui/dock.h"
#include "workbench.h"

namespace silclip {

int cmd_view(const Args& argv) {
  const CliArgs a = parse_cli_args("view", argv,
                                   {{"--close-holes", false}, {"--split-vertices", false}, {"--faces", true}, {"--screenshot", true}, {"--size", true},
                                    {"--frames", true}, {"--scale", true}, {"--layout", true}, {"--reset-layout", false},
                                    {"--panel", true}, {"--mode", true}, {"--node", true},
                                    {"--verify", false}, {"--geometry", true}, {"--edge-cost", true}, {"--texture", true}});
  if (a.positional.size() > 1) throw InputError("view takes at most one MODEL; see silclip view --help");
  WorkbenchOptions o;
  o.session.model = a.positional.empty() ? "builtin:knot" : a.positional[0];
  o.session.close_holes = a.flag("--close-holes");
  o.session.split_vertices = a.flag("--split-vertices");
  o.session.texture = a.value("--texture");
  o.session.faces = static_cast<std::size_t>(a.integer("--faces", 500, 4, 100000000));
  o.faces_given = a.has("--faces");
  o.session.edge_cost = a.number("--edge-cost", o.session.edge_cost, 0.01, 64.0);
  if (a.has("--screenshot")) o.screenshot = png_output_option(a, "--screenshot", "view");
  parse_size_option(a, 64, &o.width, &o.height);
  o.frames = a.integer("--frames", o.screenshot.empty() ? 0 : 3, 1, 1000000);
  o.scale = static_cast<float>(a.number("--scale", 0.0, 0.5, 4.0));
  o.panel = a.value("--panel");
  o.node = a.integer("--node", -1, -1, std::numeric_limits<int>::max());  // ViewState keeps an int
  o.verify = a.flag("--verify");
  if (a.has("--geometry")) {
    if (a.has("--screenshot")) throw InputError("--geometry is for an interactive window, not with --screenshot");
    o.geometry = a.value("--geometry");
  }
  if (a.has("--mode") && !parse_render_mode(a.value("--mode"), &o.mode))
    throw InputError("--mode is one of original, coarse, clipped, clipped-aa, stencil, contours; got '" +
                     a.value("--mode") + "'");
  o.reset_layout = a.flag("--reset-layout");
  if (a.has("--layout")) {
    o.layout = a.value("--layout");
    std::error_code ec;
    if (o.layout.empty() || std::filesystem::is_directory(o.layout, ec))
      throw InputError("--layout expects a file, got '" + o.layout + "'");
  } else if (o.screenshot.empty()) {
    o.layout = ui::DockSpace::config_path("view-layout.txt");
  }
  return run_workbench(o);
}

}  // namespace silclip
