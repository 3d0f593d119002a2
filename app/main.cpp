// silclip — the executable: subcommand dispatch, help, and the one place where bad input
// becomes a single line on stderr and exit status 2.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>

#include "cli_args.h"
#include "commands.h"
#include "mesh/load_mesh.h"
#include "core/input_error.h"

namespace silclip {

namespace {

const char* kInfoUsage =
    "usage: silclip info MODEL [--close-holes] [--split-vertices] [--weld-epsilon E] [--json]\n"
    "\n"
    "Reads MODEL (a .obj .ply .off .stl .gltf .glb file, or builtin:knot, builtin:holes3,\n"
    "builtin:sphere[?level=N]), cleans it and reports counts and validation: vertices, faces,\n"
    "edges, boundary loops and their lengths, components, genus, closed, oriented, manifold,\n"
    "the faces and vertices cleaning removed, volume and bounding box.\n"
    "\n"
    "  --close-holes      close each boundary loop with a fan around its centroid\n"
    "  --split-vertices   give each fan of faces at a non-manifold vertex its own vertex\n"
    "  --weld-epsilon E   also weld vertices closer than E x bounding-box diagonal (default 0:\n"
    "                     exactly coincident vertices only)\n"
    "  --json             print one JSON object on stdout instead of the text report\n"
    "\n"
    "Exit status 2 with one line on stderr when MODEL is unusable (missing, unreadable,\n"
    "non-manifold, inconsistently oriented, ...).\n";

const char* kViewUsage =
    "usage: silclip [view] [MODEL] [--close-holes] [--split-vertices] [--faces N] [--mode M]\n"
    "                   [--verify] [--node U] [--layout FILE] [--reset-layout] [--panel NAME]\n"
    "                   [--size WxH] [--scale S] [--edge-cost K] [--texture FILE]\n"
    "                   [--geometry FILE]\n"
    "                   [--screenshot FILE.png] [--frames N]\n"
    "\n"
    "Opens the desktop application on MODEL (default builtin:knot, which needs no file): every\n"
    "step of silhouette clipping in docked panels. Viewport: the picture (left drag orbits,\n"
    "right or middle drag pans, the wheel zooms), any render mode. Hull: the nested sequence of\n"
    "progressive hulls on one slider. Atlas: the maps baked onto the current hull, texel read-out.\n"
    "Stencil: the winding numbers of the view. Forest: the anchored cones, node by node, and what\n"
    "the eye does with each. Contours: the silhouette's loops. Stats: where the time goes. The\n"
    "hulls and the forest are built in the background (the panels say how far); drag tabs to\n"
    "rearrange the panels; the layout is saved after a change and restored at start. File opens\n"
    "another model (or drop a mesh file on the window) and saves the viewport (transparent\n"
    "background) or the whole window as silclip-MODEL-N.png.\n"
    "\n"
    "  --close-holes         close boundary loops first (silhouette clipping needs a closed mesh)\n"
    "  --split-vertices      give each fan of faces at a non-manifold vertex its own copy first\n"
    "                        (cow.obj needs it)\n"
    "  --texture FILE        the original's colour map, instead of the one the model names (for\n"
    "                        spot_triangulated.obj, whose OBJ names none)\n"
    "  --faces N             the outer hull level shown first (default 500 faces; the sequences\n"
    "                        go down to 200)\n"
    "  --mode M              the viewport's first mode: original, coarse, clipped, clipped-aa\n"
    "                        (default), stencil, contours\n"
    "  --layout FILE         the layout file (default $XDG_CONFIG_HOME/silclip/view-layout.txt, else\n"
    "                        ~/.config/silclip/view-layout.txt), written only after you change it\n"
    "  --reset-layout        start from the default layout\n"
    "  --panel NAME          bring this docked panel's tab to the front (Viewport, Hull, Stencil,\n"
    "                        Atlas, Forest, Contours, Stats)\n"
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
    "  --geometry FILE       for scripted input: write where the tabs and items are and the model's\n"
    "                        state whenever they change (tests/workbench_mouse.py)\n";

const char* kHullUsage =
    "usage: silclip hull MODEL --faces N [--inner] [--close-holes] [--split-vertices] [--verify]\n"
    "                    [--no-intersection-check] [--max-valence K] [--max-normal-change DEG]\n"
    "                    -o OUT.obj|OUT.ply [--json]\n"
    "\n"
    "Writes the progressive hull of MODEL with N faces (paper section 3): edge collapses by\n"
    "increasing volume, each merged vertex placed on or outside every face plane around it,\n"
    "so the hull encloses the original (or, with --inner, is enclosed by it).\n"
    "\n"
    "  --faces N                 the face count to reach (it stops earlier only if no valid\n"
    "                            collapse is left, and says so; an odd N gives N - 1, each\n"
    "                            collapse removing two faces)\n"
    "  --inner                   the inner hull instead of the outer one\n"
    "  --close-holes             close boundary loops first (the hull needs a closed mesh)\n"
    "  --split-vertices          give each fan at a non-manifold vertex its own vertex\n"
    "  --verify                  check the nesting independently (winding numbers and edge\n"
    "                            crossings); exit status 1 if it does not hold\n"
    "  --no-intersection-check   skip the local self-intersection test of each collapse\n"
    "  --max-valence K           refuse collapses that make a vertex of valence > K (default 0:\n"
    "                            no limit)\n"
    "  --max-normal-change DEG   refuse collapses that turn a face by more than DEG degrees\n"
    "                            (default 0: no limit)\n"
    "  -o FILE                   the hull, .obj or .ply, written atomically\n"
    "  --json                    print one JSON object: time_s, faces, vertices, volume,\n"
    "                            original_volume, collapses, refused, self_intersections,\n"
    "                            verified, peak_rss_mb\n";

const char* kSilhouetteUsage =
    "usage: silclip silhouette MODEL [--views K] [--seed S] [--orbit] [--adversarial A] [--faces N]\n"
    "                          [--close-holes] [--split-vertices] [--cluster-faces C]\n"
    "                          [--cone-estimate E] [--probability P] [--edge-cost K]\n"
    "                          [--compare-edge-cost K2] [--threads T] [--json]\n"
    "       silclip silhouette MODEL --eye x,y,z -o EDGES.obj [--faces N] [--close-holes] [--json]\n"
    "\n"
    "Builds the search forest of anchored cones over MODEL's edges (paper section 5) and\n"
    "extracts the silhouette for K random views (eye uniform on the sphere of 3 bounding\n"
    "radii, seeded), against brute force and against flat clusters of C faces. Reports the\n"
    "forest build, silhouette edges, tested edges and nodes, time per view and speed-up, and\n"
    "the views on which the forest's set differs from brute force (exit status 1 if any).\n"
    "With --eye, writes the silhouette of one view as OBJ polylines instead.\n"
    "\n"
    "  --views K          random views (default 1000)\n"
    "  --seed S           the views' seed (default 1)\n"
    "  --orbit            the K views one after the other on one great circle at 3R, a turn in\n"
    "                     K steps (what an interactive session sees), instead of random\n"
    "  --adversarial A    about A extra views built to be hard (on face planes, a hair off\n"
    "                     the surface, very far, on cone boundaries); checked, not timed\n"
    "                     (default 1000)\n"
    "  --faces N          use the outer progressive hull with N faces instead of MODEL\n"
    "  --cluster-faces C  faces per flat cluster in the comparison (default 128)\n"
    "  --cone-estimate E  how the build bounds a join's normal cone: support (default; a\n"
    "                     few extreme normals per node) or merged (the cone of two cones)\n"
    "  --probability P    the build's chance that a node is not culled: farfield (default;\n"
    "                     from its normal cone's angle) or sampled (128 eyes, exact cones)\n"
    "  --edge-cost K      the build's cost of an edge test, a node's cone test costing 4\n"
    "                     (default 0.25, what this code measures; the paper's ratio is 3):\n"
    "                     higher tests fewer edges and more nodes\n"
    "  --compare-edge-cost K2  also build the forest with edge cost K2 (3: the paper's) and\n"
    "                     time it in the same turns: JSON compared{nodes, tested_edges_avg,\n"
    "                     tested_nodes_avg, ns_per_view, speedup, mismatched_views, ...}\n"
    "  --threads T        threads for the cones (default 0: all cores)\n"
    "  --eye x,y,z        one view: the eye point, in the model's coordinates\n"
    "  -o EDGES.obj       with --eye: 'v' records, one 'l source target' per directed edge\n"
    "                     (left face front-facing), written atomically\n"
    "  --json             print one JSON object: build_s, forest{nodes, memory_mb, ...},\n"
    "                     silhouette_edges_avg, tested_edges_avg, tested_nodes_avg,\n"
    "                     tree_ns_per_view, brute_ns_per_view (medians), speedup,\n"
    "                     mismatched_views, adversarial_mismatched, flat{...}, peak_rss_mb\n";

const char* kRenderUsage =
    "usage: silclip render MODEL --mode M --eye x,y,z [--faces N] [--target x,y,z] [--fov DEG]\n"
    "                      [--size WxH] [--max-loop L] [--frames K] [--vertex-normals]\n"
    "                      [--texels T] [--close-holes] [--split-vertices] -o OUT.png [--json]\n"
    "\n"
    "Renders one headless image (paper sections 5 and 6) with a transparent background (alpha =\n"
    "coverage). M is one of\n"
    "  original     the dense mesh, Phong-shaded\n"
    "  coarse       the outer progressive hull with N faces, with its normal map, unclipped\n"
    "  clipped      the hull drawn where the stencil winding number of the original's\n"
    "               silhouette is non-zero\n"
    "  clipped-aa   the same, antialiased through the alpha buffer\n"
    "  stencil      the winding numbers, false-coloured, with a legend\n"
    "  contours     each contour loop of the silhouette in its own colour\n"
    "When the eye is inside the convex hull of the original the technique does not hold: the\n"
    "original is drawn and the JSON says fallback. An option the mode does not use (--faces with\n"
    "original, --max-loop with original and coarse, --texels with a mode that does not shade the\n"
    "hull) is still checked, then has no effect, so one command line serves every mode.\n"
    "\n"
    "  --faces N      the coarse hull's face count (needed by every mode but original)\n"
    "  --eye x,y,z    the eye point; --target x,y,z where it looks (default the box centre)\n"
    "  --fov DEG      vertical field of view (default 40); --size WxH (default 1024x1024)\n"
    "  --max-loop L   split contour loops longer than L edges (default 64; 0: never)\n"
    "  --frames K     draw the frame K times and report the median times (default 1)\n"
    "  --vertex-normals  shade the coarse hull by its vertex normals, not the normal map\n"
    "                 baked from the original (silclip bake); --texels T for that map (512)\n"
    "  -o OUT.png     written atomically\n"
    "  --json         times per stage (cpu_ms, gpu_ms from GL_TIME_ELAPSED), silhouette_edges,\n"
    "                 contours, loops, fan_triangles, fallback\n";

const char* kBakeUsage =
    "usage: silclip bake MODEL --faces N [--texels T] [--sampler normal|closest] [--texture FILE]\n"
    "                    [--max-distance F] [--close-holes] [--split-vertices] -o DIR [--json]\n"
    "\n"
    "Bakes the original's look onto its outer progressive hull with N faces (paper section 4):\n"
    "one right-triangle tile per coarse face in one atlas, each texel sampled by shooting along\n"
    "the coarse surface's interpolated normal (or, with --sampler closest, by the closest point,\n"
    "for comparison). Writes DIR/normal.png (object-space normals), DIR/color.png (when the model\n"
    "has vertex colours or a texture), DIR/debug.png (grey inside, blue gutter, red fallback,\n"
    "yellow where neighbouring texels sample far-apart points of the original),\n"
    "DIR/layout.json and DIR/coarse.obj (the hull with the atlas UVs), all together: written to\n"
    "temporary names first, renamed only once every one is written (an older color.png that this\n"
    "bake has no colour map for is removed).\n"
    "\n"
    "  --texels T         texels per face (default 512: tiles with legs of 32 texels)\n"
    "  --sampler S        normal (default: shoot along the interpolated normal, the paper's) or\n"
    "                     closest (the closest point of the original, for comparison)\n"
    "  --texture FILE     the original's texture (read from the model when it names one)\n"
    "  --max-distance F   normal shooting's reach, x bounding-box diagonal (default 0.05; not\n"
    "                     with --sampler closest)\n"
    "  --json             time_s, rays, rays_per_s, fallback_fraction, discontinuities, width, height\n";

const char* kExportUsage =
    "usage: silclip export MODEL --faces N [--texels T] [--sampler normal|closest] [--texture FILE]\n"
    "                      [--max-distance F] [--close-holes] [--split-vertices] -o OUT.glb [--json]\n"
    "\n"
    "The outer progressive hull with N faces and the maps baked from the original (as silclip\n"
    "bake makes them) in one binary glTF 2.0 file, for any glTF viewer or engine: the normal map\n"
    "in tangent space (each face has its own corners, NORMAL and TANGENT, so the conversion from\n"
    "the bake's object space is exact) as the material's normalTexture, the colour map (when the\n"
    "model has vertex colours or a texture) as its baseColorTexture, both PNG inside the file.\n"
    "The silhouette is not clipped: that needs the original at draw time (silclip render).\n"
    "Written atomically.\n"
    "\n"
    "  --texels T         texels per face (default 512)\n"
    "  --sampler S        normal (default, the paper's) or closest, as silclip bake\n"
    "  --texture FILE     the original's texture (read from the model when it names one)\n"
    "  --max-distance F   normal shooting's reach, x bounding-box diagonal (default 0.05; not\n"
    "                     with --sampler closest)\n"
    "  --json             faces, width, height, bytes, color_map, hull_s, bake_s, time_s\n";

const char* kBenchUsage =
    "usage: silclip bench [MODEL...] [--views K] [--seed S] [--adversarial A] [--faces N]\n"
    "                     [--levels N1,N2,...] [--size WxH] [--frames F] [--no-render]\n"
    "                     [--close-holes] [--split-vertices] [--json]\n"
    "\n"
    "The paper's tables for each MODEL (default builtin:knot builtin:holes3), as markdown on\n"
    "stdout (or one JSON object with --json; progress on stderr):\n"
    "  Table 2  the anchored-cone forest against brute force over K random views (as silclip\n"
    "           silhouette): tested edges and nodes, times, speed-up, mismatched views (must be 0;\n"
    "           the exit status is 1 otherwise);\n"
    "  Table 1  per frame, drawing the original against silhouette clipping with the N-face outer\n"
    "           hull and its baked normal map, from three eyes at 3 bounding radii;\n"
    "  speed against error  for outer hulls of each --levels size (one progressive hull): the\n"
    "           clipping's time per frame, the coverage error of the coarse hull alone and of\n"
    "           the clipped one (pixels whose coverage differs from the original's, per pixel of\n"
    "           the original's outline), and the hull's volume excess.\n"
    "The rendering tables need a display (xvfb-run -a without one); GPU times are GL_TIME_ELAPSED.\n"
    "\n"
    "  --views K       random views for Table 2 (default 1000); --seed S (default 1)\n"
    "  --adversarial A adversarial views also checked against brute force (default 200)\n"
    "  --faces N       the coarse hull of Table 1 (default 500)\n"
    "  --levels L      hull sizes for speed against error (default 100,200,500,1000,2000; sizes\n"
    "                  not below the model's face count are left out)\n"
    "  --size WxH      image size (default 512x512); --frames F frames per eye, median (default 10)\n"
    "  --no-render     Table 2 alone, no GL\n"
    "  --close-holes   for models with holes (the Stanford bunny), applied to every MODEL\n";

const char* kUiDemoUsage =
    "usage: silclip ui-demo [--layout FILE] [--reset-layout] [--screenshot FILE.png] [--size WxH]\n"
    "                       [--frames N] [--scale S]\n"
    "\n"
    "Opens a window with the demo of the UI toolkit (ui/demo.h): every widget there is, in\n"
    "panels docked under a menu bar. Drag a tab out of its bar to float a panel, onto one of the\n"
    "five drop targets of a panel to dock it there (centre: as a tab), drag the gaps between\n"
    "panels to resize; the x on a tab closes a panel, Panels reopens it or resets the layout.\n"
    "Ctrl-click a slider or a drag field to type a value. The layout is saved when you change it.\n"
    "\n"
    "  --layout FILE         the layout file (default $XDG_CONFIG_HOME/silclip/ui-demo-layout.txt,\n"
    "                        else ~/.config/silclip/ui-demo-layout.txt); read at start, written\n"
    "                        atomically after each change, never with the default layout\n"
    "  --reset-layout        start from the default layout (the file is replaced on the first change)\n"
    "  --geometry FILE       for scripted input: write where the tabs, drop targets and splitters are\n"
    "                        (ui::DockSpace::describe_geometry) whenever that changes\n"
    "  --size WxH            window size (default 1280x800)\n"
    "  --screenshot FILE     draw N frames offscreen at exactly WxH, save the last as PNG and exit;\n"
    "                        the default layout unless --layout is given; the layout is not saved\n"
    "  --frames N            with --screenshot, the frames drawn before the capture so that the\n"
    "                        layout settles (default 3); without, quit after N frames\n"
    "  --scale S             the content scale, 0.5 to 4, instead of the monitor's: HiDPI sizes\n"
    "                        and font on any screen\n";

}  // namespace

const std::vector<CommandInfo>& commands() {
  static const std::vector<CommandInfo> list = {
      {"view", "the desktop application (the default command)", kViewUsage, cmd_view},
      {"info", "counts and validation of a mesh", kInfoUsage, cmd_info},
      {"hull", "the progressive hull with N faces (outer or inner)", kHullUsage, cmd_hull},
      {"silhouette", "the anchored-cone forest: extraction statistics against brute force", kSilhouetteUsage,
       cmd_silhouette},
      {"bake", "normal and colour maps over the coarse hull's atlas", kBakeUsage, cmd_bake},
      {"export", "the coarse hull with its baked maps as binary glTF (.glb)", kExportUsage, cmd_export},
      {"bench", "the paper's Tables 1 and 2 and the speed-against-error report", kBenchUsage, cmd_bench},
      {"render", "a headless image: original, coarse, clipped, clipped-aa, stencil or contours", kRenderUsage,
       cmd_render},
      {"ui-demo", "the UI toolkit's widgets in docked panels (or --screenshot FILE.png)", kUiDemoUsage, cmd_ui_demo},
  };
  return list;
}

LoadedMesh load_closed_model(const CliArgs& a) { return load_closed_model(a, a.positional.at(0)); }

LoadedMesh load_closed_model(const CliArgs& a, const std::string& path) {
  LoadOptions lo;
  lo.close_holes = a.flag("--close-holes");
  lo.split_vertices = a.flag("--split-vertices");
  lo.require_closed = true;
  LoadedMesh lm = load_mesh(path, lo);
  for (const auto& n : lm.report.notices) defer_notice(n);
  return lm;
}

namespace {
std::vector<std::string>& deferred_notices() {
  static std::vector<std::string> list;
  return list;
}
}  // namespace

void defer_notice(const std::string& text) { deferred_notices().push_back(text); }

void print_deferred_notices() {
  for (const auto& n : deferred_notices()) std::fprintf(stderr, "silclip: %s\n", n.c_str());
  deferred_notices().clear();
}

void drop_deferred_notices() { deferred_notices().clear(); }

double peak_rss_mb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

}  // namespace silclip

namespace {

void print_help() {
  std::printf(
      "silclip — silhouette clipping (Sander, Gu, Gortler, Hoppe, Snyder, SIGGRAPH 2000)\n\n"
      "usage: silclip [COMMAND] [MODEL] [options]     (no command: the desktop application)\n\n"
      "commands:\n");
  for (const auto& c : silclip::commands()) std::printf("  %-12s %s\n", c.name, c.summary);
  std::printf(
      "\nMODEL is a mesh file (.obj .ply .off .stl .gltf .glb) or builtin:knot, builtin:holes3,\n"
      "builtin:sphere[?level=N]. 'silclip COMMAND --help' describes one command.\n");
}

bool wants_help(const silclip::Args& a) {
  for (const auto& s : a)
    if (s == "--help" || s == "-h") return true;
  return false;
}

int run(int argc, char** argv) {
  silclip::Args args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
    if (args.size() > 1 && args[0] == "help") args = {args[1], "--help"};
    else return print_help(), 0;
  }
  if (!args.empty() && args[0] == "--version") return std::printf("silclip 0.1.0\n"), 0;
  const silclip::CommandInfo* cmd = nullptr;
  if (!args.empty())
    for (const auto& c : silclip::commands())
      if (args[0] == c.name) cmd = &c;
  if (cmd) {
    args.erase(args.begin());
  } else if (!args.empty() && args[0][0] != '-' && args[0].rfind("builtin:", 0) != 0 &&
             !std::filesystem::exists(args[0])) {
    throw silclip::InputError("unknown command or missing file '" + args[0] + "'; see silclip --help");
  } else {
    cmd = &silclip::commands()[0];  // silclip [MODEL]: the application
  }
  if (wants_help(args)) return std::fputs(cmd->usage, stdout), 0;
  const int status = cmd->run(args);
  silclip::print_deferred_notices();
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const silclip::InputError& e) {
    silclip::drop_deferred_notices();
    std::fprintf(stderr, "silclip: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    silclip::drop_deferred_notices();
    std::fprintf(stderr, "silclip: out of memory (the input is too large for this machine)\n");
    return 2;
  } catch (const std::exception& e) {
    silclip::print_deferred_notices();
    std::fprintf(stderr, "silclip: internal error: %s (please report it)\n", e.what());
    return 1;
  }
}
