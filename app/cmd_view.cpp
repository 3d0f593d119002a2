// silclip [view] [MODEL]: the desktop application. Until the dockable panels exist (issue 7),
// the model Phong-shaded with an orbit camera.
#include <cstdio>

#include "cli_args.h"
#include "commands.h"
#include "mesh/input_error.h"
#include "mesh/load_mesh.h"
#include "viewer.h"

namespace silclip {

int cmd_view(const Args& argv) {
  const CliArgs a = parse_cli_args("view", argv,
                                   {{"--close-holes", false}, {"--split-vertices", false}, {"--screenshot", true}, {"--size", true}});
  if (a.positional.size() > 1) throw InputError("view takes at most one MODEL; see silclip view --help");
  const std::string model = a.positional.empty() ? "builtin:knot" : a.positional[0];
  ViewerOptions opt;
  opt.screenshot_path = a.value("--screenshot");
  if (a.has("--size")) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(a.value("--size").c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
        w < 64 || h < 64 || w > 16384 || h > 16384)
      throw InputError("--size expects WxH between 64x64 and 16384x16384, got '" + a.value("--size") + "'");
    opt.width = w;
    opt.height = h;
  }
  LoadOptions lo;
  lo.close_holes = a.flag("--close-holes");
  lo.split_vertices = a.flag("--split-vertices");
  const LoadedMesh lm = load_mesh(model, lo);
  for (const auto& n : lm.report.notices) std::fprintf(stderr, "silclip: %s\n", n.c_str());
  if (!lm.report.topology.closed())
    std::fprintf(stderr, "silclip: note: %s: %s (silhouette clipping will need --close-holes)\n", model.c_str(),
                 describe_boundary_loops(lm.report.topology.boundary_loop_lengths()).c_str());
  return run_viewer(lm.mesh, model, opt);
}

}  // namespace silclip
