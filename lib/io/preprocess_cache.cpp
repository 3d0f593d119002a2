#include "io/preprocess_cache.h"

#include "core/huge_pages.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>

#include <xxhash.h>

#include "core/atomic_file.h"
#include "core/bounded_file.h"
#include "core/input_error.h"

namespace silclip {

namespace fs = std::filesystem;

// An entry's header (all numbers in the machine's byte order):
//   "SILCACHE"                8 bytes
//   checksum                  u64: XXH3-64 of every byte after this field (header and payload)
//   version                   u32
//   kind, key, source length  u32 each
//   payload size              u64
//   kind, key, source         their bytes
//   payload
// The checksum covers the header too, so a byte changed anywhere after the magic is found.
namespace {

constexpr char kMagic[8] = {'S', 'I', 'L', 'C', 'A', 'C', 'H', 'E'};
constexpr std::size_t kFixedHeader = 8 + 8 + 4 * 4 + 8;  // 40
constexpr std::uint32_t kMaxKind = 32, kMaxKey = 64, kMaxSource = 4096;

struct Header {
  std::uint64_t checksum = 0;
  std::uint32_t version = 0, kind_len = 0, key_len = 0, source_len = 0;
  std::uint64_t payload = 0;
};

std::string fixed_header(const Header& h) {
  std::string s(kMagic, 8);
  auto put = [&s](const auto& v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(h.checksum);
  put(h.version);
  put(h.kind_len);
  put(h.key_len);
  put(h.source_len);
  put(h.payload);
  return s;
}

Header read_fixed_header(const char* p) {
  Header h;
  std::memcpy(&h.checksum, p + 8, 8);
  std::memcpy(&h.version, p + 16, 4);
  std::memcpy(&h.kind_len, p + 20, 4);
  std::memcpy(&h.key_len, p + 24, 4);
  std::memcpy(&h.source_len, p + 28, 4);
  std::memcpy(&h.payload, p + 32, 8);
  return h;
}

bool is_hex_key(std::string_view s) {
  return s.size() == 32 && std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

bool is_kind(std::string_view s) {
  return !s.empty() && s.size() <= kMaxKind &&
         std::all_of(s.begin(), s.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == '-'; });
}

// "<32 hex>.<kind>": an entry's file name (anything else in the folder is left alone).
bool entry_name(const std::string& name, std::string* key, std::string* kind) {
  if (name.size() < 34 || name[32] != '.' || !is_hex_key(std::string_view(name).substr(0, 32)) ||
      !is_kind(std::string_view(name).substr(33)))
    return false;
  if (key) *key = name.substr(0, 32);
  if (kind) *kind = name.substr(33);
  return true;
}

std::string hex128(const XXH128_hash_t& h) {
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                static_cast<unsigned long long>(h.low64));
  return buf;
}

struct EntryFile {
  fs::path path;
  std::string name, key, kind;
  std::uint64_t bytes = 0;
  std::int64_t mtime_ns = 0;
};

std::vector<EntryFile> entry_files(const std::string& folder) {
  std::vector<EntryFile> out;
  std::error_code ec;
  fs::directory_iterator it(folder, ec), end;
  if (ec) return out;
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    EntryFile e;
    e.name = it->path().filename().string();
    if (!entry_name(e.name, &e.key, &e.kind)) continue;
    struct stat st;
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;  // removed meanwhile
    e.path = it->path();
    e.bytes = static_cast<std::uint64_t>(st.st_size);
    e.mtime_ns = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    out.push_back(std::move(e));
  }
  return out;
}

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// Temporaries of writers that died before their rename (".tmp-<pid>-<k>-<entry name>", as
// core/atomic_file.h names them); a live writer's stays.
void remove_dead_temporaries(const std::string& folder) {
  std::error_code ec;
  fs::directory_iterator it(folder, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(".tmp-", 0) != 0) continue;
    char* after = nullptr;
    const long pid = std::strtol(name.c_str() + 5, &after, 10);
    if (after == name.c_str() + 5 || *after != '-' || process_alive(pid)) continue;
    std::error_code rm;
    fs::remove(it->path(), rm);
  }
}

}  // namespace

// --- the folder and the limit ------------------------------------------------------------

std::string default_cache_folder() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return std::string(xdg) + "/silclip/preprocess";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.cache/silclip/preprocess";
  return "";
}

std::uint64_t cache_limit_from_environment() {
  const char* v = std::getenv("SILCLIP_CACHE_LIMIT_MB");
  if (!v || !*v) return kDefaultCacheLimitBytes;
  std::uint64_t mb = 0;
  for (const char* p = v; *p; ++p) {
    if (*p < '0' || *p > '9' || mb > (UINT64_MAX >> 20) / 10)
      throw InputError(std::string("SILCLIP_CACHE_LIMIT_MB='") + v +
                       "' is not a whole number of MiB; set it to, for example, 2048 (or unset it for 2 GiB)");
    mb = mb * 10 + static_cast<std::uint64_t>(*p - '0');
  }
  if (mb > (UINT64_MAX >> 20)) throw InputError(std::string("SILCLIP_CACHE_LIMIT_MB='") + v + "' is too large");
  return mb << 20;
}

// --- keys ----------------------------------------------------------------------------------

namespace {
// Fields longer than this are hashed on their own (XXH3-128) and only their hash and length
// enter the key's bytes, so a million-face mesh is not copied to be hashed.
constexpr std::size_t kInlineField = 256;
}  // namespace

CacheKey::CacheKey(std::string_view kind) : kind_(kind) {
  add(kind);
  add(std::uint64_t{kCacheFormatVersion});
}

CacheKey& CacheKey::add(std::string_view bytes) {
  const std::uint64_t n = bytes.size();
  fields_.append(reinterpret_cast<const char*>(&n), 8);
  if (bytes.size() <= kInlineField) {
    fields_.append(bytes.data(), bytes.size());
  } else {
    const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
    fields_.append(reinterpret_cast<const char*>(&h.high64), 8);
    fields_.append(reinterpret_cast<const char*>(&h.low64), 8);
  }
  return *this;
}

CacheKey& CacheKey::add(std::uint64_t value) {
  return add(std::string_view(reinterpret_cast<const char*>(&value), sizeof value));
}

CacheKey& CacheKey::add(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, 8);
  return add(bits);
}

CacheKey& CacheKey::add_floats(const float* data, std::size_t count) {
  return add(std::string_view(reinterpret_cast<const char*>(data), count * sizeof(float)));
}
CacheKey& CacheKey::add_doubles(const double* data, std::size_t count) {
  return add(std::string_view(reinterpret_cast<const char*>(data), count * sizeof(double)));
}
CacheKey& CacheKey::add_u32s(const std::uint32_t* data, std::size_t count) {
  return add(std::string_view(reinterpret_cast<const char*>(data), count * sizeof(std::uint32_t)));
}

std::string CacheKey::hex() const { return hex128(XXH3_128bits(fields_.data(), fields_.size())); }

// --- the store -----------------------------------------------------------------------------

struct PreprocessCache::State {
  std::mutex lock;
  bool unwritable = false;  // a put() failed: the notice was given, every put() after it skipped
};

PreprocessCache::PreprocessCache(CacheOptions options) : options_(std::move(options)), state_(std::make_shared<State>()) {
  if (options_.folder.empty()) options_.folder = default_cache_folder();
}

bool PreprocessCache::enabled() const { return options_.enabled; }
const std::string& PreprocessCache::folder() const { return options_.folder; }

void PreprocessCache::notice(const std::string& line) const {
  if (options_.notice) options_.notice(line);
  else std::fprintf(stderr, "silclip: note: %s\n", line.c_str());
}

namespace {
// Reads n bytes at the descriptor's position; false when the file ends (or fails) first.
bool read_exactly(int fd, char* out, std::size_t n) {
  while (n > 0) {
    const ssize_t got = ::read(fd, out, n);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    out += got;
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};
}  // namespace

std::optional<std::string> PreprocessCache::get(const CacheKey& key) {
  if (!options_.enabled || options_.folder.empty()) return std::nullopt;
  const std::string name = key.hex() + "." + key.kind();
  const std::string path = options_.folder + "/" + name;
  // Read as any input file is (core/bounded_file.h): a regular file, checked on the open
  // descriptor; O_NONBLOCK, so a FIFO put in its place does not wait for a writer.
  Fd in;
  in.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (in.fd < 0) {
    if (errno == ENOENT || errno == ENOTDIR) return std::nullopt;  // a plain miss
    notice("cache entry " + name + " cannot be read (" + std::strerror(errno) + "); rebuilding");
    return std::nullopt;
  }
  struct stat st;
  if (::fstat(in.fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    notice("cache entry " + name + " is not a regular file; rebuilding");
    return std::nullopt;
  }
  auto bad = [&](const std::string& why) -> std::optional<std::string> {
    notice("cache entry " + name + " " + why + "; rebuilding");
    std::error_code ec;
    fs::remove(path, ec);
    return std::nullopt;
  };
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  char fixed[kFixedHeader];
  if (size < kFixedHeader || !read_exactly(in.fd, fixed, kFixedHeader))
    return bad("is truncated (" + std::to_string(size) + " bytes)");
  if (std::memcmp(fixed, kMagic, 8) != 0) return bad("is not a silclip cache entry");
  const Header h = read_fixed_header(fixed);
  const std::uint64_t rest = size - kFixedHeader;
  if (h.kind_len > kMaxKind || h.key_len > kMaxKey || h.source_len > kMaxSource ||
      std::uint64_t{h.kind_len} + h.key_len + h.source_len > rest ||
      h.payload != rest - h.kind_len - h.key_len - h.source_len)
    return bad("is truncated or has a bad size (" + std::to_string(size) + " bytes)");
  // The names and the payload straight into their strings: a large entry is copied once.
  std::string names(std::size_t{h.kind_len} + h.key_len + h.source_len, '\0');
  std::string payload;
  resize_on_huge_pages(payload, static_cast<std::size_t>(h.payload));
  char extra;
  if (!read_exactly(in.fd, &names[0], names.size()) || !read_exactly(in.fd, &payload[0], payload.size()) ||
      ::read(in.fd, &extra, 1) != 0)
    return bad("changed size while it was read");
  XXH3_state_t* xs = XXH3_createState();
  XXH3_64bits_reset(xs);
  XXH3_64bits_update(xs, fixed + 16, kFixedHeader - 16);
  XXH3_64bits_update(xs, names.data(), names.size());
  XXH3_64bits_update(xs, payload.data(), payload.size());
  const std::uint64_t sum = XXH3_64bits_digest(xs);
  XXH3_freeState(xs);
  if (sum != h.checksum) return bad("is corrupt (checksum)");
  if (h.version != options_.format_version)
    return bad("was written by cache format version " + std::to_string(h.version) + ", not " +
               std::to_string(options_.format_version));
  const std::string_view kind(names.data(), h.kind_len), stored_key(names.data() + h.kind_len, h.key_len);
  if (kind != key.kind() || stored_key != key.hex()) return bad("belongs to another key (a foreign file)");
  // A hit is a use: the entry becomes the most recently used.
  ::futimens(in.fd, nullptr);
  return payload;
}

bool PreprocessCache::put(const CacheKey& key, std::string_view payload, std::string_view source) {
  if (!options_.enabled) return false;
  {
    std::lock_guard<std::mutex> g(state_->lock);
    if (state_->unwritable) return false;
  }
  auto give_up = [&](const std::string& why) {
    std::lock_guard<std::mutex> g(state_->lock);
    if (!state_->unwritable) notice(why + "; going on without the cache");
    state_->unwritable = true;
    return false;
  };
  if (options_.folder.empty()) return give_up("no cache folder ($XDG_CACHE_HOME and $HOME are unset)");
  const std::string hex = key.hex(), name = hex + "." + key.kind();
  if (source.size() > kMaxSource) source = source.substr(0, kMaxSource);
  Header h;
  h.version = options_.format_version;
  h.kind_len = static_cast<std::uint32_t>(key.kind().size());
  h.key_len = static_cast<std::uint32_t>(hex.size());
  h.source_len = static_cast<std::uint32_t>(source.size());
  h.payload = payload.size();
  const std::uint64_t total = kFixedHeader + h.kind_len + h.key_len + h.source_len + payload.size();
  if (total > options_.limit_bytes) {
    notice("not cached: the " + key.kind() + " entry (" + byte_size_phrase(total) + ") is larger than the cache's limit (" +
           byte_size_phrase(options_.limit_bytes) + ")");
    return false;
  }
  std::string tail = key.kind() + hex + std::string(source);
  XXH3_state_t* xs = XXH3_createState();
  XXH3_64bits_reset(xs);
  std::string fixed = fixed_header(h);
  XXH3_64bits_update(xs, fixed.data() + 16, fixed.size() - 16);
  XXH3_64bits_update(xs, tail.data(), tail.size());
  XXH3_64bits_update(xs, payload.data(), payload.size());
  h.checksum = XXH3_64bits_digest(xs);
  XXH3_freeState(xs);
  fixed = fixed_header(h);

  std::error_code ec;
  fs::create_directories(options_.folder, ec);
  if (ec || !fs::is_directory(options_.folder, ec))
    return give_up("cannot make the cache folder " + options_.folder + " (" +
                   (ec ? ec.message() : std::string("not a folder")) + ")");
  try {
    write_file_atomically(options_.folder + "/" + name, [&](const std::string& tmp) {
      std::FILE* f = std::fopen(tmp.c_str(), "wb");
      if (!f) return false;
      bool ok = std::fwrite(fixed.data(), 1, fixed.size(), f) == fixed.size() &&
                std::fwrite(tail.data(), 1, tail.size(), f) == tail.size() &&
                std::fwrite(payload.data(), 1, payload.size(), f) == payload.size();
      ok = std::fclose(f) == 0 && ok;
      return ok;
    });
  } catch (const InputError& e) {
    return give_up(std::string("cannot write the cache (") + e.what() + ")");
  }
  trim();
  return true;
}

void PreprocessCache::reject(const CacheKey& key, const std::string& why) {
  const std::string name = key.hex() + "." + key.kind();
  notice("cache entry " + name + " " + why + "; rebuilding");
  if (!options_.enabled || options_.folder.empty()) return;
  std::error_code ec;
  fs::remove(options_.folder + "/" + name, ec);
}

void PreprocessCache::trim() {
  remove_dead_temporaries(options_.folder);
  std::vector<EntryFile> files = entry_files(options_.folder);
  std::uint64_t total = 0;
  for (const auto& f : files) total += f.bytes;
  if (total <= options_.limit_bytes) return;
  std::sort(files.begin(), files.end(), [](const EntryFile& a, const EntryFile& b) {
    return a.mtime_ns != b.mtime_ns ? a.mtime_ns < b.mtime_ns : a.name < b.name;
  });
  for (const auto& f : files) {
    if (total <= options_.limit_bytes) break;
    std::error_code ec;
    fs::remove(f.path, ec);
    total -= f.bytes;  // removed here or by another process meanwhile: gone either way
  }
}

std::vector<CacheEntryInfo> PreprocessCache::list() const {
  std::vector<CacheEntryInfo> out;
  if (!options_.enabled || options_.folder.empty()) return out;
  std::vector<EntryFile> files = entry_files(options_.folder);
  std::sort(files.begin(), files.end(), [](const EntryFile& a, const EntryFile& b) {
    return a.mtime_ns != b.mtime_ns ? a.mtime_ns > b.mtime_ns : a.name < b.name;
  });
  for (const auto& f : files) {
    CacheEntryInfo e;
    e.file = f.name;
    e.kind = f.kind;
    e.key = f.key;
    e.bytes = f.bytes;
    e.last_used_unix_s = f.mtime_ns / 1000000000;
    // The source from the header alone (the payload is not read: list is for people).
    std::FILE* in = std::fopen(f.path.c_str(), "rb");
    char fixed[kFixedHeader];
    if (in && std::fread(fixed, 1, kFixedHeader, in) == kFixedHeader && std::memcmp(fixed, kMagic, 8) == 0) {
      const Header h = read_fixed_header(fixed);
      if (h.kind_len <= kMaxKind && h.key_len <= kMaxKey && h.source_len <= kMaxSource &&
          std::fseek(in, static_cast<long>(h.kind_len + h.key_len), SEEK_CUR) == 0) {
        std::string src(h.source_len, '\0');
        if (std::fread(&src[0], 1, src.size(), in) == src.size()) e.source = src;
      }
    }
    if (in) std::fclose(in);
    out.push_back(std::move(e));
  }
  return out;
}

std::uint64_t PreprocessCache::total_bytes() const {
  std::uint64_t total = 0;
  if (!options_.enabled || options_.folder.empty()) return 0;
  for (const auto& f : entry_files(options_.folder)) total += f.bytes;
  return total;
}

std::size_t PreprocessCache::clear(std::uint64_t* bytes_freed) {
  std::size_t removed = 0;
  std::uint64_t bytes = 0;
  if (options_.enabled && !options_.folder.empty()) {
    for (const auto& f : entry_files(options_.folder)) {
      std::error_code ec;
      if (fs::remove(f.path, ec)) {
        ++removed;
        bytes += f.bytes;
      }
    }
    remove_dead_temporaries(options_.folder);
  }
  if (bytes_freed) *bytes_freed = bytes;
  return removed;
}

}  // namespace silclip
