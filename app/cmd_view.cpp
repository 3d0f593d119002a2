// silclip [view] [MODEL]: the desktop application (app/workbench.h).
#include <filesystem>
#include <limits>

#include "cli_args.h"
#include "commands.h"
#include "core/input_error.h"
#include "ui/dock.h"
#include "workbench.h"

namespace silclip {

const char* const kViewHelp =
    "usage: silclip [view] [MODEL] [--close-holes] [--split-vertices] [--faces N] [--mode M]\n"
    "                   [--verify] [--node U] [--layout FILE] [--reset-layout] [--panel NAME]\n"
    "                   [--size WxH] [--scale S] [--edge-cost K] [--texture FILE]\n"
    "                   [--geometry FILE] [--hull FILE ...] [--set PANEL.KEY=VALUE ...]\n"
    "                   [--screenshot FILE.png [--viewport] [--supersample N]\n"
    "                   [--background transparent|solid]] [--frames N] [--no-cache]\n"
    "\n"
    "Opens the desktop application on MODEL (default builtin:knot, which needs no file): every\n"
    "step of silhouette clipping in docked panels. Viewport: the picture (left drag orbits,\n"
    "right or middle drag pans, the wheel zooms, a click picks a point, a double-click orbits\n"
    "about it; F1 lists every key), any render mode. Hull: the nested sequence of progressive\n"
    "hulls on one slider, its collapses stepped one at a time. Atlas: the maps baked onto the\n"
    "current hull (the viewport draws the hull with them), texel read-out. Stencil: the contours,\n"
    "the loops and the fans stepped one at a time into the winding numbers, then the alpha ramp.\n"
    "Forest: the anchored cones, and the traversal for the viewport's eye stepped node by node.\n"
    "Contours: the silhouette's loops. Stats: where the time goes.\n"
    "Nesting: where the hull leaves the original (X-ray, gap map, violations, one collapse). Slice:\n"
    "the inner hull's, the original's and the outer hull's sections by a plane. The outer\n"
    "hulls, the inner hulls and the forest are built at once in the background (the menu bar\n"
    "says how far each is, and cancels each) and kept in the preprocessing cache: a model opened\n"
    "again is read back, at the hull level it was last shown at. Drag tabs to\n"
    "rearrange the panels; the layout is saved after a change and restored at start. File opens\n"
    "another model (or drop a mesh file on the window) and saves the viewport (transparent\n"
    "background) or the whole window as silclip-MODEL-N.png.\n"
    "\n"
    "  --close-holes         close boundary loops first (silhouette clipping needs a closed mesh)\n"
    "  --split-vertices      give each fan of faces at a non-manifold vertex its own copy first\n"
    "                        (cow.obj needs it)\n"
    "  --texture FILE        the original's colour map, instead of the one the model names (for\n"
    "                        spot_triangulated.obj, whose OBJ names none)\n"
    "  --faces N             the outer hull level shown first (default: the level this model was\n"
    "                        last shown at, else 500 faces; the sequences go down to 200)\n"
    "  --no-cache            neither read nor write the preprocessing cache: the mesh, the hull\n"
    "                        sequences, the forest, the bakes and the last level shown are built\n"
    "                        (or chosen) afresh and kept nowhere\n"
    "  --mode M              the viewport's first mode: original, coarse, clipped, clipped-aa\n"
    "                        (default), stencil, contours\n"
    "  --layout FILE         the layout file (default $XDG_CONFIG_HOME/silclip/view-layout.txt, else\n"
    "                        ~/.config/silclip/view-layout.txt), written only after you change it\n"
    "  --reset-layout        start from the default layout\n"
    "  --panel NAME          bring this docked panel's tab to the front (Viewport, Hull, Stencil,\n"
    "                        Atlas, Forest, Contours, Stats, Nesting, Slice)\n"
    "  --verify              run the Hull panel's nesting check of the first level at start\n"
    "  --node U              select the forest node at stream unit U (as the Forest panel lists\n"
    "                        them): its edges and anchored cones are drawn over the viewport\n"
    "                        (-1, the default: none)\n"
    "  --edge-cost K         the forest build's cost of an edge test, a node's costing 4\n"
    "                        (default 0.25, the fastest here; 3, the paper's ratio, builds the\n"
    "                        deeper forest of small nodes the paper draws)\n"
    "  --size WxH            window size (default 1600x1000)\n"
    "  --scale S             the content scale, 0.5 to 4, instead of the monitor's\n"
    "  --screenshot FILE     wait until the model is ready, draw N frames offscreen at exactly\n"
    "                        WxH, save the last as PNG and exit (default layout unless --layout)\n"
    "  --frames N            with --screenshot, frames drawn once ready (default 3)\n"
    "  --viewport            with --screenshot: the viewport's picture alone at WxH, not the window\n"
    "  --supersample N       with --screenshot: the viewport alone, rendered at N times WxH (1 to 4)\n"
    "                        and box-filtered down; prints the seconds it took\n"
    "  --background B        with --viewport: transparent (default) or solid\n"
    "  --hull FILE           an external hull (another simplifier's, a cage, a hand edit) beside the\n"
    "                        built sequence, shown first; repeatable. It must load closed, manifold\n"
    "                        and outward; the Hull panel checks it, the Nesting panel inspects it\n"
    "  --set PANEL.KEY=VALUE a panel's option as the layout file keeps it (Nesting.view=1 X-ray,\n"
    "                        2 gap map; Nesting.collapse=1; Slice.axis=0..3 (x, y, z, free),\n"
    "                        Slice.at=0..1000, Slice.zoom=PERCENT, Slice.sweep=1; Atlas.shade=0\n"
    "                        the hull without its maps; Hull.step_through=1, Hull.speed=N;\n"
    "                        Viewport.view='--eye x,y,z --target x,y,z ...' (Copy view's flags);\n"
    "                        Viewport.adaptive=1 the silhouette from the coarsest hull level within\n"
    "                        Viewport.tau=PX pixels (0.1 to 8, default 0.5) of the original's;\n"
    "                        Viewport.scene=N the model and N-1 copies receding behind it)\n"
    "                        or for this run only, a step-through's place (Forest.step=K, the\n"
    "                        walk after K nodes, Forest.until=U at node U, Forest.play=1,\n"
    "                        Forest.speed=N; Stencil.step=K); repeatable\n"
    "  --geometry FILE       for scripted input: write where the tabs and items are and the model's\n"
    "                        state whenever they change (tests/workbench_mouse.py)\n";

int cmd_view(const Args& argv_in) {
  // --hull and --set may repeat: taken out here, the rest parsed as usual.
  std::vector<std::string> hulls, sets;
  Args argv;
  for (std::size_t i = 0; i < argv_in.size(); ++i) {
    const std::string& x = argv_in[i];
    for (const char* opt : {"--hull", "--set"}) {
      const std::string o = opt;
      std::vector<std::string>& into = o == "--hull" ? hulls : sets;
      if (x == o) {
        if (i + 1 >= argv_in.size() || argv_in[i + 1].empty())
          throw InputError(o + " expects " + (o == "--hull" ? "a hull file" : "PANEL.KEY=VALUE"));
        into.push_back(argv_in[++i]);
        goto next;
      }
      if (x.rfind(o + "=", 0) == 0) {
        into.push_back(x.substr(o.size() + 1));
        if (into.back().empty()) throw InputError(o + " expects " + (o == "--hull" ? "a hull file" : "PANEL.KEY=VALUE"));
        goto next;
      }
    }
    argv.push_back(x);
  next:;
  }
  const CliArgs a = parse_cli_args("view", argv,
                                   {{"--close-holes", false}, {"--split-vertices", false}, {"--faces", true}, {"--screenshot", true}, {"--size", true},
                                    {"--frames", true}, {"--scale", true}, {"--layout", true}, {"--reset-layout", false},
                                    {"--panel", true}, {"--mode", true}, {"--node", true},
                                    {"--verify", false}, {"--geometry", true}, {"--edge-cost", true}, {"--texture", true},
                                    {"--viewport", false}, {"--supersample", true}, {"--background", true},
                                    {"--no-cache", false}});
  if (a.positional.size() > 1) throw InputError("view takes at most one MODEL; see silclip view --help");
  WorkbenchOptions o;
  o.session.model = a.positional.empty() ? "builtin:knot" : a.positional[0];
  o.session.close_holes = a.flag("--close-holes");
  o.session.split_vertices = a.flag("--split-vertices");
  o.session.texture = a.value("--texture");
  o.session.faces = static_cast<std::size_t>(a.integer("--faces", 500, 4, 100000000));
  o.faces_given = o.session.faces_given = a.has("--faces");
  o.session.cache = !a.flag("--no-cache");
  o.session.edge_cost = a.number("--edge-cost", o.session.edge_cost, 0.01, 64.0);
  if (a.has("--screenshot")) o.screenshot = png_output_option(a, "--screenshot", "view");
  parse_size_option(a, 64, &o.width, &o.height);
  o.frames = a.integer("--frames", o.screenshot.empty() ? 0 : 3, 1, 1000000);
  o.scale = static_cast<float>(a.number("--scale", 0.0, 0.5, 4.0));
  o.panel = a.value("--panel");
  o.node = a.integer("--node", -1, -1, std::numeric_limits<int>::max());  // SharedView keeps an int
  o.verify = a.flag("--verify");
  if (a.has("--geometry")) {
    if (a.has("--screenshot")) throw InputError("--geometry is for an interactive window, not with --screenshot");
    o.geometry = a.value("--geometry");
  }
  if (a.has("--mode") && !parse_render_mode(a.value("--mode"), &o.mode))
    throw InputError("--mode is one of original, coarse, clipped, clipped-aa, stencil, contours; got '" +
                     a.value("--mode") + "'");
  o.reset_layout = a.flag("--reset-layout");
  if ((a.has("--viewport") || a.has("--supersample") || a.has("--background")) && o.screenshot.empty())
    throw InputError("--viewport, --supersample and --background go with --screenshot FILE.png");
  o.viewport_only = a.flag("--viewport") || a.has("--supersample") || a.has("--background");
  o.supersample = static_cast<int>(a.integer("--supersample", 1, 1, 4));
  if (a.has("--background")) {
    const std::string b = a.value("--background");
    if (b != "transparent" && b != "solid")
      throw InputError("--background is transparent or solid, got '" + b + "'");
    o.transparent = b == "transparent";
  }
  for (const std::string& h : hulls) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(h, ec))
      throw InputError("--hull " + h + ": " + (std::filesystem::exists(h, ec) ? "not a regular file" : "no such file"));
  }
  o.hulls = hulls;
  for (const std::string& kv : sets) {
    const std::size_t dot = kv.find('.'), eq = kv.find('=');
    if (dot == std::string::npos || eq == std::string::npos || dot == 0 || eq < dot + 2)
      throw InputError("--set expects PANEL.KEY=VALUE, got '" + kv + "'");
    o.panel_options.push_back({kv.substr(0, dot), kv.substr(dot + 1, eq - dot - 1), kv.substr(eq + 1)});
  }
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
