// silclip — the preprocessing cache (io/preprocess_cache.h) as the commands use it: `--no-cache`
// turns it off, $SILCLIP_CACHE_LIMIT_MB sets its limit, its notices wait with the load's
// (commands.h, defer_notice), and each stage read back is counted, so that the command says in
// one note on stderr what came from the cache and `"cache": "hit" | "miss" | "off"` in its JSON
// ("hit" only when every stage came from the cache).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "io/preprocess_cache.h"
#include "mesh/load_mesh.h"

namespace silclip {

struct CliArgs;

class CommandCache {
 public:
  explicit CommandCache(const CliArgs& args);  // reads --no-cache; throws InputError for a bad limit
  PreprocessCache& store() { return cache_; }
  // Records a stage ("the hull sequence", "the forest", "the bake") as read back or built.
  void count(bool hit, const std::string& stage);
  // MODEL loaded closed as load_closed_model does, through the cache.
  LoadedMesh load_closed_model(const CliArgs& args);
  // outer_hull_mesh(original, faces) through the cache (the sequence to `faces` is the entry).
  RawMesh outer_hull_mesh(const RawMesh& original, std::size_t faces);
  // "hit", "miss" or "off"; and the one deferred note naming what came from the cache.
  std::string state() const;
  void note_hits() const;

 private:
  PreprocessCache cache_;
  std::vector<std::string> hits_;
  std::size_t misses_ = 0;
};

}  // namespace silclip
