// silclip — the preprocessing cache: what a model costs to prepare (its hull sequences, its
// forest, its silhouette levels, its bakes, the mesh as loaded) kept on disk between runs, so
// that a model opened again is ready in the time it takes to read it back.
//
// Where: `$XDG_CACHE_HOME/silclip/preprocess`, else `$HOME/.cache/silclip/preprocess`
// (default_cache_folder()); a CacheOptions::folder given by the caller (tests) replaces it.
//
// An entry is one file `<key>.<kind>` in that folder, written atomically (core/atomic_file.h:
// a temporary in the same folder, renamed), so a reader sees a whole entry or none, also while
// another process writes the same key. Its header says what it is and how to check it:
//   magic "SILCACHE", the cache format version (kCacheFormatVersion), the kind, the key, the
//   payload's size and its 64-bit XXH3 checksum.
// get() trusts nothing: a file that is too short, has another magic, version, kind or key,
// another size or a checksum that does not match is reported in one line through `notice`
// ("cache entry … is corrupt (checksum); rebuilding"), removed, and treated as a miss; the
// payload's own decoder (cache_formats.h) then checks every index before anything uses it.
//
// The key is a hash (XXH3-128, 32 hex digits) of everything that changes the result: the
// content (the mesh's arrays as loaded, or for a "mesh" entry the model file's bytes), the
// options, and kCacheFormatVersion; CacheKey builds it field by field.
//
// Size: after every put() the folder is trimmed to CacheOptions::limit_bytes by removing the
// least recently used entries (a hit refreshes an entry's modification time), and the
// temporaries of writers that died before their rename are removed. A single entry larger than
// the limit is not stored (a notice says so).
//
// Two processes preparing the same model at once each build it and each store it; the second
// rename replaces the first whole entry with an equal one, and neither reads a partial entry.
//
// Failure is never fatal: a folder that cannot be made or written (read-only, full disk) gives
// one notice for the cache's life and every put() after it is skipped; work goes on uncached.
// A disabled cache (`--no-cache`) reads and writes nothing, not even the folder.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace silclip {

// Bumped whenever any payload's layout changes: an entry of another format version is then
// refused with a notice and rebuilt. What each build gives has its own version beside its code
// (kHullBuildVersion, kForestBuildVersion, kLadderBuildVersion, kBakeVersion), which the keys
// hold: an entry an older build stored is then simply never asked for again, and the limit's
// least-recently-used trimming removes it in time.
constexpr std::uint32_t kCacheFormatVersion = 1;
constexpr std::uint64_t kDefaultCacheLimitBytes = std::uint64_t{2} << 30;  // 2 GiB

// $XDG_CACHE_HOME/silclip/preprocess, else $HOME/.cache/silclip/preprocess; "" when neither is set.
std::string default_cache_folder();

// A 128-bit key built from the fields that decide a result, in order.
class CacheKey {
 public:
  explicit CacheKey(std::string_view kind);  // starts with the kind and kCacheFormatVersion
  CacheKey& add(std::string_view bytes);     // length-prefixed, so ("ab","c") != ("a","bc")
  CacheKey& add(std::uint64_t value);
  CacheKey& add(double value);               // its bit pattern
  CacheKey& add_floats(const float* data, std::size_t count);
  CacheKey& add_doubles(const double* data, std::size_t count);
  CacheKey& add_u32s(const std::uint32_t* data, std::size_t count);
  std::string hex() const;                   // 32 lowercase hex digits
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::string fields_;  // hashed on hex(): each field's length, then its bytes, or for a field over
                        // 256 bytes its own XXH3-128 (a million-face mesh is hashed, not copied)
};

struct CacheOptions {
  bool enabled = true;                       // false: --no-cache
  std::string folder;                        // "" : default_cache_folder()
  std::uint64_t limit_bytes = kDefaultCacheLimitBytes;
  std::function<void(const std::string&)> notice;  // one line each; null: stderr "silclip: note: …"
  // The version written into (and expected in) each entry's header; another value is only for
  // tests that write an entry as another version would.
  std::uint32_t format_version = kCacheFormatVersion;
};

// The limit from $SILCLIP_CACHE_LIMIT_MB (a whole number of MiB, 0 stores nothing), else
// kDefaultCacheLimitBytes. Throws InputError (one line) for a value that is not such a number.
std::uint64_t cache_limit_from_environment();

struct CacheEntryInfo {
  std::string file;          // the entry's file name
  std::string kind;          // "hull", "forest", "ladder", "bake", "mesh", …
  std::string key;
  std::uint64_t bytes = 0;   // on disk
  std::int64_t last_used_unix_s = 0;
  std::string source;        // what it was built from, as the header records it ("bunny.obj, 69674 faces")
};

class PreprocessCache {
 public:
  explicit PreprocessCache(CacheOptions options = {});
  bool enabled() const;
  const std::string& folder() const;

  // The verified payload of `key`, or nullopt (missing, disabled, or found bad: notice + removed).
  std::optional<std::string> get(const CacheKey& key);
  // Stores `payload` under `key` (atomic; then trims to the limit). False when disabled, too
  // large, or the folder cannot be written (one notice the first time).
  bool put(const CacheKey& key, std::string_view payload, std::string_view source = {});

  // An entry whose payload failed its decoder (cache_formats.h): the notice ("cache entry … :
  // why; rebuilding") and the file removed.
  void reject(const CacheKey& key, const std::string& why);

  std::vector<CacheEntryInfo> list() const;  // most recently used first
  std::uint64_t total_bytes() const;
  // Removes every entry (and stale temporaries); returns how many entries were removed, and
  // their bytes in *bytes_freed when given.
  std::size_t clear(std::uint64_t* bytes_freed = nullptr);

 private:
  struct State;
  void notice(const std::string& line) const;
  void trim();
  CacheOptions options_;
  std::shared_ptr<State> state_;  // shared by copies: the one-notice flag, a lock for it
};

}  // namespace silclip
