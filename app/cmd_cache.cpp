// silclip cache: what the preprocessing cache holds (list) and emptying it (clear); and
// CommandCache, the cache as the preprocessing commands use it (command_cache.h).
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "command_cache.h"
#include "commands.h"
#include "core/bounded_file.h"
#include "core/input_error.h"
#include "io/cached_preprocessing.h"
#include "json_output.h"

namespace silclip {

namespace {

CacheOptions command_options(bool enabled) {
  CacheOptions o;
  o.enabled = enabled;
  o.limit_bytes = cache_limit_from_environment();
  o.notice = [](const std::string& line) { defer_notice("note: " + line); };
  return o;
}

std::string local_time(std::int64_t unix_s) {
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", &tm);
  return buf;
}

}  // namespace

CommandCache::CommandCache(const CliArgs& args) : cache_(command_options(!args.flag("--no-cache"))) {}

void CommandCache::count(bool hit, const std::string& stage) {
  if (!cache_.enabled()) return;
  if (hit) hits_.push_back(stage);
  else ++misses_;
}

LoadedMesh CommandCache::load_closed_model(const CliArgs& a) {
  LoadOptions lo;
  lo.close_holes = a.flag("--close-holes");
  lo.split_vertices = a.flag("--split-vertices");
  lo.require_closed = true;
  bool hit = false;
  LoadedMesh lm = load_mesh_cached(cache_, a.positional.at(0), lo, &hit);
  count(hit, "the model");
  for (const auto& n : lm.report.notices) defer_notice(n);
  return lm;
}

RawMesh CommandCache::outer_hull_mesh(const RawMesh& original, std::size_t faces) {
  if (faces >= original.face_count()) return original;  // as silclip::outer_hull_mesh
  HullOptions o;
  o.target_faces = faces;
  o.outer = true;
  o.inner = false;
  bool hit = false;
  ProgressiveHull h = build_hull_cached(cache_, original, o, &hit);
  count(hit, "the hull sequence");
  h.set_level(h.level_for_faces(faces, false));
  return h.mesh();
}

std::string CommandCache::state() const {
  if (!cache_.enabled()) return "off";
  return misses_ == 0 && !hits_.empty() ? "hit" : "miss";
}

void CommandCache::note_hits() const {
  if (hits_.empty()) return;
  std::string what;
  for (std::size_t i = 0; i < hits_.size(); ++i) what += (i ? ", " : "") + hits_[i];
  defer_notice("note: " + what + " from the cache (" + cache_.folder() + "; silclip cache clear empties it)");
}

const char* const kCacheHelp =
    "usage: silclip cache list [--json]\n"
    "       silclip cache clear [--json]\n"
    "\n"
    "The preprocessing cache: the hull sequences, forests, silhouette levels, bakes and loaded\n"
    "models the commands built, kept so that the same model with the same options is read back\n"
    "instead of built again. It lives in $XDG_CACHE_HOME/silclip/preprocess (else\n"
    "~/.cache/silclip/preprocess) and is kept under 2 GiB ($SILCLIP_CACHE_LIMIT_MB sets another\n"
    "limit) by removing the least recently used entries. Every entry is checked when read (size,\n"
    "checksum, format version); a bad one is said in one line and rebuilt. --no-cache on hull,\n"
    "silhouette, render, bake and export reads and writes nothing.\n"
    "\n"
    "  list     the entries, most recently used first: kind, size, last used, what it was built\n"
    "           from; the folder, the total and the limit\n"
    "  clear    removes every entry; says how many and the bytes freed\n"
    "  --json   one JSON object instead\n";

int cmd_cache(const Args& argv) {
  const CliArgs a = parse_cli_args("cache", argv, {{"--json", false}});
  if (a.positional.size() != 1 || (a.positional[0] != "list" && a.positional[0] != "clear"))
    throw InputError(std::string(a.positional.empty() ? "cache needs list or clear"
                                                      : "cache: unknown subcommand '" + a.positional[0] + "'") +
                     "; see silclip cache --help");
  CacheOptions o = command_options(true);
  o.notice = nullptr;
  PreprocessCache cache(o);
  if (cache.folder().empty())
    throw InputError("no cache folder: neither $XDG_CACHE_HOME nor $HOME is set");
  const bool json = a.flag("--json");
  nlohmann::ordered_json j;
  j["folder"] = cache.folder();
  if (a.positional[0] == "clear") {
    std::uint64_t freed = 0;
    const std::size_t removed = cache.clear(&freed);
    j["removed"] = removed;
    j["bytes_freed"] = freed;
    if (json) print_json(j);
    else
      std::printf("removed %zu cache entr%s (%s) from %s\n", removed, removed == 1 ? "y" : "ies",
                  byte_size_phrase(freed).c_str(), cache.folder().c_str());
    return 0;
  }
  const std::vector<CacheEntryInfo> entries = cache.list();
  std::uint64_t total = 0;
  for (const auto& e : entries) total += e.bytes;
  j["total_bytes"] = total;
  j["limit_bytes"] = o.limit_bytes;
  j["entries"] = nlohmann::ordered_json::array();
  for (const auto& e : entries)
    j["entries"].push_back({{"kind", e.kind},
                            {"bytes", e.bytes},
                            {"last_used_unix_s", e.last_used_unix_s},
                            {"source", e.source},
                            {"file", e.file}});
  if (json) {
    print_json(j);
    return 0;
  }
  std::printf("%s: %zu entr%s, %s of %s\n", cache.folder().c_str(), entries.size(), entries.size() == 1 ? "y" : "ies",
              byte_size_phrase(total).c_str(), byte_size_phrase(o.limit_bytes).c_str());
  for (const auto& e : entries)
    std::printf("  %-7s %10s  %s  %s\n", e.kind.c_str(), byte_size_phrase(e.bytes).c_str(),
                local_time(e.last_used_unix_s).c_str(), e.source.c_str());
  return 0;
}

}  // namespace silclip
