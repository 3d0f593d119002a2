// silclip — the executable: subcommand dispatch, the global help (each command's own --help
// text is beside it, in its cmd_*.cpp), and the one place where bad input becomes a single line
// on stderr and exit status 2.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <stdexcept>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "mesh/load_mesh.h"
#include "core/input_error.h"

namespace {

// Each stderr error line, cleaned once here, whatever threw it: the message quotes paths, uris
// and tokens from the input, which may hold anything. Line breaks (CR, LF, CR LF, and runs of
// them) fold into one space, so it stays one line; every other control byte, C1 controls
// included, and bytes that are not UTF-8 are written as \xHH, so no escape sequence reaches the
// terminal; a quoted input ('...') longer than kMaxQuoted characters and any run of more than
// kMaxToken characters without a space are cut with "..."; the whole line is cut at kMaxLine.
constexpr std::size_t kMaxQuoted = 96, kMaxToken = 160, kMaxLine = 1000;

std::string escape_bytes(const std::string& in) {
  std::string out;
  auto hex = [&out](unsigned char c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", c);
    out += buf;
  };
  for (std::size_t i = 0; i < in.size();) {
    const unsigned char c = static_cast<unsigned char>(in[i]);
    if (c == '\n' || c == '\r') {
      while (i < in.size() && (in[i] == '\n' || in[i] == '\r')) ++i;
      if (!out.empty() && out.back() != ' ') out += ' ';
      continue;
    }
    if (c == '\t') { out += ' '; ++i; continue; }
    if (c < 0x20 || c == 0x7f) { hex(c); ++i; continue; }
    if (c < 0x80) { out += static_cast<char>(c); ++i; continue; }
    // A well-formed UTF-8 sequence, not an overlong form, a surrogate or a C1 control, is kept.
    std::size_t n = c >= 0xf0 && c <= 0xf4 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
    bool ok = n > 0 && i + n <= in.size();
    std::uint32_t cp = n == 2 ? c & 0x1f : n == 3 ? c & 0x0f : c & 0x07;
    for (std::size_t k = 1; ok && k < n; ++k) {
      const unsigned char d = static_cast<unsigned char>(in[i + k]);
      ok = (d & 0xc0) == 0x80;
      cp = cp << 6 | (d & 0x3f);
    }
    ok = ok && cp >= 0xa0 && !(cp >= 0xd800 && cp <= 0xdfff) && cp <= 0x10ffff &&
         !(n == 3 && cp < 0x800) && !(n == 4 && cp < 0x10000);
    if (!ok) { hex(c); ++i; continue; }
    out.append(in, i, n);
    i += n;
  }
  return out;
}

std::string cut_long_parts(const std::string& in) {
  std::string out;
  std::size_t run = 0;        // characters since the last space
  bool quoted = false;
  std::size_t quoted_len = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const char c = in[i];
    // A quote opens after a space, '(' or '=' or at the start, and closes at the next quote.
    if (c == '\'' && !quoted && (i == 0 || in[i - 1] == ' ' || in[i - 1] == '(' || in[i - 1] == '=')) {
      quoted = true;
      quoted_len = 0;
    } else if (c == '\'' && quoted) {
      quoted = false;
    } else if (quoted && ++quoted_len > kMaxQuoted) {
      // Skip to the closing quote (or the end) and say that something was cut.
      std::size_t close = in.find('\'', i);
      out += "...";
      i = (close == std::string::npos ? in.size() : close) - 1;
      quoted_len = 0;
      continue;
    }
    if (c == ' ') run = 0;
    else if (++run > kMaxToken) {
      std::size_t space = in.find(' ', i);
      out += "...";
      i = (space == std::string::npos ? in.size() : space) - 1;
      run = 0;
      continue;
    }
    out += c;
  }
  if (out.size() > kMaxLine) {
    std::size_t keep = kMaxLine;
    while (keep > 0 && (static_cast<unsigned char>(out[keep]) & 0xc0) == 0x80) --keep;  // whole characters
    out = out.substr(0, keep) + "...";
  }
  return out;
}

void print_error_line(const std::string& text) {
  std::fprintf(stderr, "silclip: %s\n", cut_long_parts(escape_bytes(text)).c_str());
}

}  // namespace

namespace silclip {

const std::vector<CommandInfo>& commands() {
  static const std::vector<CommandInfo> list = {
      {"view", "the desktop application (the default command)", kViewHelp, cmd_view},
      {"info", "counts and validation of a mesh", kInfoHelp, cmd_info},
      {"hull", "the progressive hull with N faces (outer or inner)", kHullHelp, cmd_hull},
      {"nesting", "where a hull made anywhere leaves the original, by how much, tight and loose", kNestingHelp,
       cmd_nesting},
      {"silhouette", "the anchored-cone forest: extraction statistics against brute force", kSilhouetteHelp,
       cmd_silhouette},
      {"bake", "normal and colour maps over the coarse hull's atlas", kBakeHelp, cmd_bake},
      {"export", "the coarse hull with its baked maps as binary glTF (.glb)", kExportHelp, cmd_export},
      {"bench", "the paper's Tables 1 and 2 and the speed-against-error report", kBenchHelp, cmd_bench},
      {"render", "a headless image: original, coarse, clipped, clipped-aa, stencil or contours", kRenderHelp,
       cmd_render},
      {"ui-demo", "the UI toolkit's widgets in docked panels (or --screenshot FILE.png)", kUiDemoHelp, cmd_ui_demo},
      {"cache", "the preprocessing cache: list what it holds, or clear it", kCacheHelp, cmd_cache},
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
  for (const auto& n : deferred_notices()) print_error_line(n);  // cleaned like an error line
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
    print_error_line(e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    silclip::drop_deferred_notices();
    print_error_line("out of memory (the input is too large for this machine)");
    return 2;
  } catch (const std::length_error&) {
    // A size beyond what a container can hold comes from a count in the input.
    silclip::drop_deferred_notices();
    print_error_line("a count in the input is too large to hold (a corrupt or hostile file?)");
    return 2;
  } catch (const std::exception& e) {
    silclip::print_deferred_notices();
    print_error_line(std::string("internal error: ") + e.what() + " (please report it)");
    return 1;
  }
}
