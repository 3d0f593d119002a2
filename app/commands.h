// silclip — the subcommands of the executable. Each takes its arguments (without the program
// and command names), returns the exit status, and throws InputError for bad usage or input
// (main prints the one line and exits with 2).
#pragma once
#include <string>
#include <vector>

namespace silclip {

using Args = std::vector<std::string>;

int cmd_info(const Args& args);
int cmd_view(const Args& args);
int cmd_hull(const Args& args);
int cmd_nesting(const Args& args);
int cmd_silhouette(const Args& args);
int cmd_render(const Args& args);
int cmd_bake(const Args& args);
int cmd_export(const Args& args);
int cmd_bench(const Args& args);
int cmd_ui_demo(const Args& args);
int cmd_cache(const Args& args);

// Each command's --help text, printed as it is: defined beside the command, in its cmd_*.cpp.
extern const char* const kInfoHelp;
extern const char* const kViewHelp;
extern const char* const kHullHelp;
extern const char* const kNestingHelp;
extern const char* const kSilhouetteHelp;
extern const char* const kRenderHelp;
extern const char* const kBakeHelp;
extern const char* const kExportHelp;
extern const char* const kBenchHelp;
extern const char* const kUiDemoHelp;
extern const char* const kCacheHelp;

struct CommandInfo {
  const char* name;
  const char* summary;
  const char* usage;  // the full --help text (kInfoHelp, ...)
  int (*run)(const Args&);
};

const std::vector<CommandInfo>& commands();

// MODEL (the one positional argument) loaded closed, as every technique command needs it:
// --close-holes and --split-vertices from the arguments, notices deferred (below).
struct CliArgs;
struct LoadedMesh;
LoadedMesh load_closed_model(const CliArgs& args);
LoadedMesh load_closed_model(const CliArgs& args, const std::string& path);  // another MODEL, same options

// Notices about the input (a repair made while loading), held until the command is past its
// checks, so that bad usage found after the load (--faces beyond the model) still ends with one
// line: main prints them when the command returns, or fails other than by bad input, and drops
// them on exit status 2; a command that reports progress prints them before its first line.
void defer_notice(const std::string& text);
void print_deferred_notices();
void drop_deferred_notices();

// Peak resident set size of this process in MiB (Linux: VmHWM), 0 when unknown.
double peak_rss_mb();

}  // namespace silclip
