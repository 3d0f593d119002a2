// silclip — the executable: subcommand dispatch, the global help (each command's own --help
// text is beside it, in its cmd_*.cpp), and the one place where bad input becomes a single line
// on stderr and exit status 2.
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

const std::vector<CommandInfo>& commands() {
  static const std::vector<CommandInfo> list = {
      {"view", "the desktop application (the default command)", kViewHelp, cmd_view},
      {"info", "counts and validation of a mesh", kInfoHelp, cmd_info},
      {"hull", "the progressive hull with N faces (outer or inner)", kHullHelp, cmd_hull},
      {"silhouette", "the anchored-cone forest: extraction statistics against brute force", kSilhouetteHelp,
       cmd_silhouette},
      {"bake", "normal and colour maps over the coarse hull's atlas", kBakeHelp, cmd_bake},
      {"export", "the coarse hull with its baked maps as binary glTF (.glb)", kExportHelp, cmd_export},
      {"bench", "the paper's Tables 1 and 2 and the speed-against-error report", kBenchHelp, cmd_bench},
      {"render", "a headless image: original, coarse, clipped, clipped-aa, stencil or contours", kRenderHelp,
       cmd_render},
      {"ui-demo", "the UI toolkit's widgets in docked panels (or --screenshot FILE.png)", kUiDemoHelp, cmd_ui_demo},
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
