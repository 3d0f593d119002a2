// The preprocessing cache: the store (io/preprocess_cache.h) trusts no file it reads, writes
// atomically, keeps its limit by least-recent use and survives a folder it cannot write; every
// stage through it (io/cached_preprocessing.h) gives on a hit exactly what a fresh build gives;
// the decoders (io/cache_formats.h) take hostile bytes without reading outside them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#define XXH_INLINE_ALL
#include <xxhash.h>

#include "core/input_error.h"
#include "io/cache_formats.h"
#include "io/cached_preprocessing.h"
#include "io/preprocess_cache.h"
#include "mesh/load_mesh.h"
#include "test_support.h"

using namespace silclip;
using namespace std::string_literals;
namespace fs = std::filesystem;

namespace {

struct Notices {
  std::vector<std::string> lines;
  std::function<void(const std::string&)> sink() {
    return [this](const std::string& s) { lines.push_back(s); };
  }
};

CacheOptions options_in(const std::string& folder, Notices* notices, std::uint64_t limit = kDefaultCacheLimitBytes) {
  CacheOptions o;
  o.folder = folder;
  o.limit_bytes = limit;
  if (notices) o.notice = notices->sink();
  return o;
}

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

void write_all(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The single entry file of `kind` in folder.
std::string entry_of(const std::string& folder, const std::string& kind) {
  std::string found;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == "." + kind) {
      EXPECT_TRUE(found.empty()) << "two " << kind << " entries";
      found = e.path().string();
    }
  return found;
}

// An entry's bytes with a valid checksum again (bytes 8..16: XXH3-64 of everything after them):
// what a writer that knows the format, but not the payload's rules, could leave behind.
void rewrite_with_checksum(const std::string& path, std::string bytes) {
  const std::uint64_t sum = XXH3_64bits(bytes.data() + 16, bytes.size() - 16);
  std::memcpy(&bytes[8], &sum, 8);
  write_all(path, bytes);
}

CacheOptions disabled() {
  CacheOptions o;
  o.enabled = false;
  return o;
}

std::string payload_of(std::size_t n, char fill) { return std::string(n, fill); }

RawMesh sphere(int level) { return load_mesh("builtin:sphere?level=" + std::to_string(level)).mesh; }

template <class T>
std::string_view bytes_of(const std::vector<T>& v) {
  return std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

}  // namespace

// --- the store -----------------------------------------------------------------------------

TEST(PreprocessCache, KeysSeparateTheirFields) {
  EXPECT_NE(CacheKey("hull").add("ab").add("c").hex(), CacheKey("hull").add("a").add("bc").hex());
  EXPECT_NE(CacheKey("hull").add("x").hex(), CacheKey("forest").add("x").hex());
  EXPECT_NE(CacheKey("hull").add(1.0).hex(), CacheKey("hull").add(-1.0).hex());
  EXPECT_EQ(CacheKey("hull").add(std::uint64_t{7}).hex(), CacheKey("hull").add(std::uint64_t{7}).hex());
  const std::string long_a(1000, 'a');
  std::string long_b = long_a;
  long_b[999] = 'b';
  EXPECT_NE(CacheKey("hull").add(long_a).hex(), CacheKey("hull").add(long_b).hex());
  const std::string h = CacheKey("hull").hex();
  ASSERT_EQ(h.size(), 32u);
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos);
}

TEST(PreprocessCache, DefaultFolderFollowsXdgThenHome) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const std::string saved = xdg ? xdg : "";
  setenv("XDG_CACHE_HOME", "/tmp/xdg-test", 1);
  EXPECT_EQ(default_cache_folder(), "/tmp/xdg-test/silclip/preprocess");
  unsetenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (home && *home) {
    EXPECT_EQ(default_cache_folder(), std::string(home) + "/.cache/silclip/preprocess");
  }
  if (xdg) setenv("XDG_CACHE_HOME", saved.c_str(), 1);
}

TEST(PreprocessCache, LimitFromEnvironment) {
  setenv("SILCLIP_CACHE_LIMIT_MB", "16", 1);
  EXPECT_EQ(cache_limit_from_environment(), std::uint64_t{16} << 20);
  setenv("SILCLIP_CACHE_LIMIT_MB", "16x", 1);
  EXPECT_NE(silclip_test::message_of([] { cache_limit_from_environment(); }).find("SILCLIP_CACHE_LIMIT_MB"),
            std::string::npos);
  unsetenv("SILCLIP_CACHE_LIMIT_MB");
  EXPECT_EQ(cache_limit_from_environment(), kDefaultCacheLimitBytes);
}

TEST(PreprocessCache, PutThenGetGivesThePayload) {
  const std::string dir = silclip_test::temp_dir("cache_roundtrip");
  Notices n;
  PreprocessCache cache(options_in(dir + "/c", &n));
  const CacheKey key = CacheKey("hull").add("model bytes");
  EXPECT_FALSE(cache.get(key).has_value());  // missing: a plain miss, no notice
  const std::string payload = "payload\0with a zero"s;
  ASSERT_TRUE(cache.put(key, payload, "test.obj, 12 faces"));
  const auto back = cache.get(key);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, payload);
  EXPECT_FALSE(cache.get(CacheKey("hull").add("other bytes")).has_value());
  const auto list = cache.list();
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].kind, "hull");
  EXPECT_EQ(list[0].key, key.hex());
  EXPECT_EQ(list[0].source, "test.obj, 12 faces");
  EXPECT_EQ(list[0].bytes, cache.total_bytes());
  EXPECT_TRUE(n.lines.empty());
  std::uint64_t freed = 0;
  EXPECT_EQ(cache.clear(&freed), 1u);
  EXPECT_EQ(freed, list[0].bytes);
  EXPECT_FALSE(cache.get(key).has_value());
}

TEST(PreprocessCache, EveryCorruptedByteIsDetected) {
  const std::string dir = silclip_test::temp_dir("cache_corrupt");
  Notices n;
  PreprocessCache cache(options_in(dir, &n));
  const CacheKey key = CacheKey("forest").add("m");
  std::string payload;
  for (int i = 0; i < 200; ++i) payload += static_cast<char>(i * 7);
  ASSERT_TRUE(cache.put(key, payload, "src"));
  const std::string path = entry_of(dir, "forest");
  const std::string good = read_all(path);
  for (std::size_t at = 0; at < good.size(); ++at) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    write_all(path, bad);
    n.lines.clear();
    EXPECT_FALSE(cache.get(key).has_value()) << "byte " << at;
    ASSERT_EQ(n.lines.size(), 1u) << "byte " << at;
    EXPECT_NE(n.lines[0].find("rebuilding"), std::string::npos) << n.lines[0];
    EXPECT_FALSE(fs::exists(path)) << "a bad entry is removed";
  }
  write_all(path, good);
  EXPECT_EQ(cache.get(key).value_or(""), payload);
}

TEST(PreprocessCache, TruncationAtAnyLengthIsDetected) {
  const std::string dir = silclip_test::temp_dir("cache_truncated");
  Notices n;
  PreprocessCache cache(options_in(dir, &n));
  const CacheKey key = CacheKey("bake").add("m");
  ASSERT_TRUE(cache.put(key, payload_of(5000, 'q'), "src"));
  const std::string path = entry_of(dir, "bake");
  const std::string good = read_all(path);
  for (std::size_t len = 0; len < good.size(); len += (len < 200 ? 1 : 97)) {
    write_all(path, good.substr(0, len));
    n.lines.clear();
    EXPECT_FALSE(cache.get(key).has_value()) << len;
    EXPECT_EQ(n.lines.size(), 1u) << len;
  }
  write_all(path, good + "x");  // one byte too many: not this entry either
  EXPECT_FALSE(cache.get(key).has_value());
}

TEST(PreprocessCache, AnotherVersionIsAMissWithANotice) {
  const std::string dir = silclip_test::temp_dir("cache_version");
  Notices n;
  CacheOptions old_options = options_in(dir, &n);
  old_options.format_version = kCacheFormatVersion + 1;
  const CacheKey key = CacheKey("hull").add("m");
  ASSERT_TRUE(PreprocessCache(old_options).put(key, "old layout", "src"));
  PreprocessCache current(options_in(dir, &n));
  EXPECT_FALSE(current.get(key).has_value());
  ASSERT_EQ(n.lines.size(), 1u);
  EXPECT_NE(n.lines[0].find("version"), std::string::npos) << n.lines[0];
  ASSERT_TRUE(current.put(key, "new layout", "src"));
  EXPECT_EQ(current.get(key).value_or(""), "new layout");
}

TEST(PreprocessCache, AForeignFileUnderAnEntrysNameIsRefused) {
  const std::string dir = silclip_test::temp_dir("cache_foreign");
  Notices n;
  PreprocessCache cache(options_in(dir, &n));
  const CacheKey a = CacheKey("hull").add("a"), b = CacheKey("hull").add("b");
  ASSERT_TRUE(cache.put(a, "payload of a", "src"));
  fs::copy_file(dir + "/" + a.hex() + ".hull", dir + "/" + b.hex() + ".hull");
  EXPECT_FALSE(cache.get(b).has_value());
  ASSERT_EQ(n.lines.size(), 1u);
  EXPECT_NE(n.lines[0].find("another key"), std::string::npos) << n.lines[0];
  write_all(dir + "/" + b.hex() + ".hull", "not a cache entry at all, but long enough to have a header");
  n.lines.clear();
  EXPECT_FALSE(cache.get(b).has_value());
  EXPECT_EQ(n.lines.size(), 1u);
  EXPECT_EQ(cache.get(a).value_or(""), "payload of a");
}

TEST(PreprocessCache, EvictionKeepsTheLimitAndDropsTheLeastRecentlyUsed) {
  const std::string dir = silclip_test::temp_dir("cache_evict");
  Notices n;
  PreprocessCache cache(options_in(dir, &n, 10000));
  const CacheKey a = CacheKey("hull").add("a"), b = CacheKey("hull").add("b"), c = CacheKey("hull").add("c"),
                 d = CacheKey("hull").add("d");
  const auto now = fs::file_time_type::clock::now();
  int age = 300;
  for (const CacheKey* k : {&a, &b, &c}) {
    ASSERT_TRUE(cache.put(*k, payload_of(3000, 'x'), "src"));
    fs::last_write_time(dir + "/" + k->hex() + ".hull", now - std::chrono::seconds(age));  // a, b, c: oldest first
    age -= 100;
  }
  EXPECT_EQ(cache.list().size(), 3u);
  ASSERT_TRUE(cache.get(a).has_value());  // a is used: now the most recent
  EXPECT_EQ(cache.list().front().key, a.hex());
  ASSERT_TRUE(cache.put(d, payload_of(3000, 'y'), "src"));
  EXPECT_LE(cache.total_bytes(), 10000u);
  EXPECT_TRUE(cache.get(a).has_value());
  EXPECT_FALSE(fs::exists(dir + "/" + b.hex() + ".hull")) << "b was the least recently used";
  EXPECT_TRUE(cache.get(c).has_value());
  EXPECT_TRUE(cache.get(d).has_value());
  // An entry larger than the whole limit is not stored, and evicts nothing.
  n.lines.clear();
  EXPECT_FALSE(cache.put(CacheKey("hull").add("e"), payload_of(20000, 'z'), "src"));
  EXPECT_EQ(n.lines.size(), 1u);
  EXPECT_EQ(cache.list().size(), 3u);
}

TEST(PreprocessCache, ConcurrentWritersNeverExposeAPartialEntry) {
  const std::string dir = silclip_test::temp_dir("cache_threads");
  Notices n;  // only touched on a bad entry, which must not happen
  const CacheKey key = CacheKey("forest").add("same model");
  constexpr std::size_t kBytes = 1 << 20;
  std::atomic<int> bad{0}, seen{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      PreprocessCache cache(options_in(dir, nullptr));
      for (int i = 0; i < 6; ++i) {
        cache.put(key, payload_of(kBytes, static_cast<char>('a' + t)), "src");
        for (int r = 0; r < 3; ++r) {
          const auto got = cache.get(key);
          if (!got) continue;
          ++seen;
          if (got->size() != kBytes || got->find_first_not_of((*got)[0]) != std::string::npos) ++bad;
        }
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(bad.load(), 0);
  EXPECT_GT(seen.load(), 0);
  // Nothing is left but the one entry: no temporary of a finished writer.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);
}

TEST(PreprocessCache, TwoProcessesWritingOneKeyNeverExposeAPartialEntry) {
  const std::string dir = silclip_test::temp_dir("cache_processes");
  const CacheKey key = CacheKey("hull").add("same model");
  constexpr std::size_t kBytes = 1 << 20;
  auto work = [&](char fill) {
    PreprocessCache cache(options_in(dir, nullptr));
    int bad = 0;
    for (int i = 0; i < 8; ++i) {
      cache.put(key, payload_of(kBytes, fill), "src");
      const auto got = cache.get(key);
      if (got && (got->size() != kBytes || got->find_first_not_of((*got)[0]) != std::string::npos)) ++bad;
    }
    return bad;
  };
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(work('c') == 0 ? 0 : 1);
  const int parent_bad = work('p');
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(parent_bad, 0);
  const auto last = PreprocessCache(options_in(dir, nullptr)).get(key);
  ASSERT_TRUE(last.has_value());
  EXPECT_TRUE((*last)[0] == 'c' || (*last)[0] == 'p');
}

TEST(PreprocessCache, TemporariesOfDeadWritersAreRemoved) {
  const std::string dir = silclip_test::temp_dir("cache_stale");
  PreprocessCache cache(options_in(dir, nullptr));
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);  // a writer killed before its rename
  const std::string entry = CacheKey("hull").add("x").hex() + ".hull";
  const std::string dead = silclip_test::write_file(dir, ".tmp-" + std::to_string(child) + "-0-" + entry, "half");
  const std::string live = silclip_test::write_file(dir, ".tmp-" + std::to_string(::getpid()) + "-7-" + entry, "mine");
  ASSERT_TRUE(cache.put(CacheKey("hull").add("another"), "payload", "src"));  // any put trims the folder
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live)) << "a live writer's temporary is never touched";
  EXPECT_EQ(cache.list().size(), 1u) << "temporaries are not entries";
  fs::remove(live);
}

TEST(PreprocessCache, AFolderThatCannotBeWrittenGivesOneNoticeAndCorrectResults) {
  const std::string dir = silclip_test::temp_dir("cache_unwritable");
  const std::string file = silclip_test::write_file(dir, "a-file", "not a folder");
  Notices n;
  PreprocessCache cache(options_in(file + "/silclip/preprocess", &n));  // fails for root too
  EXPECT_FALSE(cache.put(CacheKey("hull").add("a"), "x", "src"));
  EXPECT_FALSE(cache.put(CacheKey("hull").add("b"), "y", "src"));
  EXPECT_EQ(n.lines.size(), 1u) << "one notice for the cache's life";
  EXPECT_FALSE(cache.get(CacheKey("hull").add("a")).has_value());
  const RawMesh original = sphere(2);
  HullOptions ho;
  ho.target_faces = 40;
  bool hit = true;
  const ProgressiveHull cached = build_hull_cached(cache, original, ho, &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(cached.to_bytes(), ProgressiveHull::build(original, ho).to_bytes());
  EXPECT_EQ(n.lines.size(), 1u);
}

TEST(PreprocessCache, ADisabledCacheTouchesNothing) {
  const std::string dir = silclip_test::temp_dir("cache_disabled");
  CacheOptions o = options_in(dir + "/never", nullptr);
  o.enabled = false;
  PreprocessCache cache(o);
  EXPECT_FALSE(cache.enabled());
  EXPECT_FALSE(cache.put(CacheKey("hull").add("a"), "x", "src"));
  EXPECT_FALSE(cache.get(CacheKey("hull").add("a")).has_value());
  HullOptions ho;
  ho.target_faces = 40;
  build_hull_cached(cache, sphere(1), ho);
  build_forest_cached(cache, sphere(1), ForestBuildOptions{});
  EXPECT_TRUE(cache.list().empty());
  EXPECT_FALSE(fs::exists(dir + "/never"));
}

// --- every stage through the cache: a hit is the build, bit for bit -------------------------

TEST(CachedPreprocessing, HullHitIsTheFreshBuild) {
  const std::string dir = silclip_test::temp_dir("cached_hull");
  Notices n;
  PreprocessCache cache(options_in(dir, &n));
  const RawMesh original = sphere(3);
  HullOptions ho;
  ho.target_faces = 100;
  ho.inner = true;
  bool hit = true;
  const ProgressiveHull first = build_hull_cached(cache, original, ho, &hit);
  EXPECT_FALSE(hit);
  int progress_calls = 0;
  ho.progress = [&](double f) { progress_calls += f == 1.0; };
  ProgressiveHull second = build_hull_cached(cache, original, ho, &hit);
  EXPECT_TRUE(hit);
  EXPECT_EQ(progress_calls, 1);
  const ProgressiveHull fresh = ProgressiveHull::build(original, ho);
  EXPECT_EQ(second.to_bytes(), fresh.to_bytes());
  EXPECT_EQ(second.outer_stats().collapses, first.outer_stats().collapses);
  EXPECT_EQ(second.inner_stats().refused.total(), first.inner_stats().refused.total());
  EXPECT_EQ(second.outer_stats().time_s, first.outer_stats().time_s);
  second.set_level(second.level_for_faces(100, false));
  ProgressiveHull fresh_walk = ProgressiveHull::build(original, ho);
  fresh_walk.set_level(second.level());
  EXPECT_EQ(second.mesh().positions, fresh_walk.mesh().positions);
  EXPECT_EQ(second.mesh().triangles, fresh_walk.mesh().triangles);
  // Another option is another entry.
  ho.target_faces = 200;
  build_hull_cached(cache, original, ho, &hit);
  EXPECT_FALSE(hit);
  EXPECT_TRUE(n.lines.empty());
}

TEST(CachedPreprocessing, ForestHitIsTheFreshBuild) {
  const std::string dir = silclip_test::temp_dir("cached_forest");
  Notices n;
  PreprocessCache cache(options_in(dir, &n));
  const RawMesh original = sphere(3);
  ForestBuildOptions fo;
  fo.spatial_chunks = 4;
  bool hit = true;
  const ForestParts first = build_forest_cached(cache, original, fo, &hit);
  EXPECT_FALSE(hit);
  const ForestParts back = build_forest_cached(cache, original, fo, &hit);
  EXPECT_TRUE(hit);
  EXPECT_TRUE(back.mesh.centroids.empty());
  EXPECT_EQ(bytes_of(back.forest.stream), bytes_of(first.forest.stream));
  EXPECT_EQ(back.forest.edge_vertices, first.forest.edge_vertices);
  EXPECT_EQ(back.forest.nodes, first.forest.nodes);
  EXPECT_EQ(bytes_of(back.mesh.planes), bytes_of(first.mesh.planes));
  EXPECT_EQ(back.mesh.edge_faces, first.mesh.edge_faces);
  EXPECT_EQ(back.mesh.edge_vertices, first.mesh.edge_vertices);
  EXPECT_EQ(std::memcmp(back.mesh.centre, first.mesh.centre, sizeof first.mesh.centre), 0);
  EXPECT_EQ(bytes_of(back.bounds.nodes), bytes_of(first.bounds.nodes));
  EXPECT_EQ(bytes_of(back.bounds.group_spheres), bytes_of(first.bounds.group_spheres));
  EXPECT_EQ(bytes_of(back.bounds.chunks), bytes_of(first.bounds.chunks));
  EXPECT_FALSE(back.bounds.chunks.empty());
  // The fresh build, without the cache, is the same stream (the build is deterministic).
  const ForestParts fresh = build_forest_cached(*std::make_unique<PreprocessCache>(disabled()), original, fo);
  EXPECT_EQ(bytes_of(back.forest.stream), bytes_of(fresh.forest.stream));
  // And it extracts the same silhouette.
  const double eye[3] = {0.3, 2.5, -1.7};
  float local[3];
  eye_to_local(back.mesh, eye, local);
  std::vector<std::uint64_t> a(back.forest.edges + 1), b(fresh.forest.edges + 1);
  const std::size_t na = extract_silhouette(back.forest, local, a.data());
  const std::size_t nb = extract_silhouette(fresh.forest, local, b.data());
  ASSERT_EQ(na, nb);
  EXPECT_GT(na, 0u);
  EXPECT_TRUE(std::equal(a.begin(), a.begin() + na, b.begin()));
  EXPECT_TRUE(n.lines.empty());
}

TEST(CachedPreprocessing, LadderHitIsTheFreshBuild) {
  const std::string dir = silclip_test::temp_dir("cached_ladder");
  PreprocessCache cache(options_in(dir, nullptr));
  const RawMesh original = sphere(3);
  HullOptions ho;
  ho.target_faces = 80;
  ProgressiveHull hull = ProgressiveHull::build(original, ho);
  SilhouetteLadderOptions lo;
  lo.coarsest_faces = 80;
  bool hit = true;
  const SilhouetteLadder first = build_ladder_cached(cache, original, hull, lo, &hit);
  EXPECT_FALSE(hit);
  const SilhouetteLadder back = build_ladder_cached(cache, original, hull, lo, &hit);
  EXPECT_TRUE(hit);
  ASSERT_EQ(back.levels.size(), first.levels.size());
  ASSERT_GE(back.levels.size(), 3u);
  EXPECT_EQ(back.deviations(), first.deviations());
  EXPECT_EQ(back.note, first.note);
  for (std::size_t i = 0; i < back.levels.size(); ++i) {
    EXPECT_EQ(back.levels[i].hull_level, first.levels[i].hull_level);
    EXPECT_EQ(back.levels[i].mesh.positions, first.levels[i].mesh.positions);
    EXPECT_EQ(bytes_of(back.levels[i].forest.stream), bytes_of(first.levels[i].forest.stream));
    EXPECT_EQ(back.levels[i].forest.edge_vertices, first.levels[i].forest.edge_vertices);
    EXPECT_EQ(bytes_of(back.levels[i].silhouette_mesh.planes), bytes_of(first.levels[i].silhouette_mesh.planes));
  }
  // Another hull sequence is another ladder.
  ho.target_faces = 200;
  ProgressiveHull other = ProgressiveHull::build(original, ho);
  build_ladder_cached(cache, original, other, lo, &hit);
  EXPECT_FALSE(hit);
}

TEST(CachedPreprocessing, BakeHitIsTheFreshBuild) {
  const std::string dir = silclip_test::temp_dir("cached_bake");
  PreprocessCache cache(options_in(dir, nullptr));
  const RawMesh original = sphere(3);
  const RawMesh coarse = outer_hull_mesh(original, 60);
  BakeOptions bo;
  bo.texels_per_face = 32;
  bool hit = true;
  const BakeResult first = bake_maps_cached(cache, original, coarse, bo, &hit);
  EXPECT_FALSE(hit);
  const BakeResult back = bake_maps_cached(cache, original, coarse, bo, &hit);
  EXPECT_TRUE(hit);
  EXPECT_EQ(back.normal_map, first.normal_map);
  EXPECT_EQ(back.debug_map, first.debug_map);
  EXPECT_EQ(back.color_map, first.color_map);
  EXPECT_EQ(bytes_of(back.normals), bytes_of(first.normals));
  EXPECT_EQ(bytes_of(back.positions), bytes_of(first.positions));
  EXPECT_EQ(bytes_of(back.layout.corners_uv), bytes_of(first.layout.corners_uv));
  EXPECT_EQ(back.layout.width, first.layout.width);
  EXPECT_EQ(back.texels, first.texels);
  const BakeResult fresh = bake_maps(original, coarse, bo);
  EXPECT_EQ(back.normal_map, fresh.normal_map);
  bo.texels_per_face = 50;
  bake_maps_cached(cache, original, coarse, bo, &hit);
  EXPECT_FALSE(hit);
}

TEST(CachedPreprocessing, MeshHitIsTheLoadAndFollowsTheFile) {
  const std::string dir = silclip_test::temp_dir("cached_mesh");
  PreprocessCache cache(options_in(dir + "/c", nullptr));
  const std::string obj = silclip_test::write_file(
      dir, "t.obj", "mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  silclip_test::write_file(dir, "t.mtl", "newmtl a\nKd 1 0 0\n");
  LoadOptions lo;
  lo.require_closed = true;
  bool hit = true;
  const LoadedMesh first = load_mesh_cached(cache, obj, lo, &hit);
  EXPECT_FALSE(hit);
  const LoadedMesh back = load_mesh_cached(cache, obj, lo, &hit);
  EXPECT_TRUE(hit);
  EXPECT_EQ(back.mesh.positions, first.mesh.positions);
  EXPECT_EQ(back.mesh.triangles, first.mesh.triangles);
  EXPECT_EQ(back.report.source, first.report.source);
  EXPECT_EQ(back.report.topology.genus, first.report.topology.genus);
  EXPECT_EQ(back.report.volume, first.report.volume);
  EXPECT_EQ(back.report.notices, first.report.notices);
  // The material library it names changed: a miss.
  silclip_test::write_file(dir, "t.mtl", "newmtl a\nKd 0 1 0\n");
  load_mesh_cached(cache, obj, lo, &hit);
  EXPECT_FALSE(hit);
  load_mesh_cached(cache, obj, lo, &hit);
  EXPECT_TRUE(hit);
  // The model itself changed: a miss, and the new mesh.
  silclip_test::write_file(dir, "t.obj",
                           "v 0 0 0\nv 2 0 0\nv 0 2 0\nv 0 0 2\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const LoadedMesh changed = load_mesh_cached(cache, obj, lo, &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(changed.mesh.positions[3], 2.0);
  // Another option: another entry.
  lo.close_holes = true;
  load_mesh_cached(cache, obj, lo, &hit);
  EXPECT_FALSE(hit);
  // A built-in is keyed by its name.
  load_mesh_cached(cache, "builtin:sphere?level=1", lo, &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(load_mesh_cached(cache, "builtin:sphere?level=1", lo, &hit).mesh.face_count(), 80u);
  EXPECT_TRUE(hit);
}

TEST(CachedPreprocessing, AnEntryItsDecoderRefusesIsRebuiltWithANotice) {
  const std::string dir = silclip_test::temp_dir("cached_decoder_refuses");
  Notices n;
  PreprocessCache cache(options_in(dir, &n));
  const RawMesh original = sphere(2);
  const ForestParts first = build_forest_cached(cache, original, ForestBuildOptions{});
  const std::string path = entry_of(dir, "forest");
  std::string bytes = read_all(path);
  // The first edge's face index, far out of range, under a valid checksum: only the decoder sees it.
  const std::size_t payload_at = bytes.size() - encode_forest_parts(first).size();
  const std::size_t edge_faces_at = payload_at + 8 + 24 + 8 + 8 + 8 + first.mesh.planes.size() * 4 + 8;
  const std::uint32_t huge = 0x7fffffff;
  std::memcpy(&bytes[edge_faces_at], &huge, 4);
  rewrite_with_checksum(path, bytes);
  bool hit = true;
  const ForestParts rebuilt = build_forest_cached(cache, original, ForestBuildOptions{}, &hit);
  EXPECT_FALSE(hit);
  ASSERT_EQ(n.lines.size(), 1u);
  EXPECT_NE(n.lines[0].find("face index out of range"), std::string::npos) << n.lines[0];
  EXPECT_EQ(bytes_of(rebuilt.forest.stream), bytes_of(first.forest.stream));
  build_forest_cached(cache, original, ForestBuildOptions{}, &hit);
  EXPECT_TRUE(hit) << "the rebuilt entry replaced the bad one";
}

// --- the decoders on hostile bytes ------------------------------------------------------------

namespace {
// Every byte of `bytes` changed in turn (for a large payload a dense sample), and every
// truncation: the decoder returns or throws InputError, never reads outside (ASan) or crashes.
template <class Decode>
void mutate_every_byte(const std::string& bytes, Decode decode) {
  const std::size_t step = bytes.size() > 20000 ? bytes.size() / 5000 : 1;
  for (std::size_t at = 0; at < bytes.size(); at += step)
    for (unsigned char x : {0x01, 0x80, 0xff}) {
      std::string bad = bytes;
      bad[at] = static_cast<char>(static_cast<unsigned char>(bad[at]) ^ x);
      try {
        decode(bad);
      } catch (const InputError&) {
      }
    }
  for (std::size_t len = 0; len < bytes.size(); len += step) {
    EXPECT_THROW(decode(bytes.substr(0, len)), InputError) << len;
  }
  EXPECT_THROW(decode(bytes + "x"), InputError);
}
}  // namespace

TEST(CacheFormats, DecodersTakeHostileBytes) {
  const RawMesh original = sphere(1);
  const LoadedMesh lm = load_mesh("builtin:sphere?level=1");
  mutate_every_byte(encode_loaded_mesh(lm), [](const std::string& s) { decode_loaded_mesh(s); });
  HullOptions ho;
  ho.target_faces = 20;
  ho.inner = true;
  mutate_every_byte(encode_progressive_hull(ProgressiveHull::build(original, ho)),
                    [](const std::string& s) { decode_progressive_hull(s); });
  PreprocessCache off(disabled());
  ForestBuildOptions fo;
  fo.spatial_chunks = 2;
  const ForestParts parts = build_forest_cached(off, original, fo);
  mutate_every_byte(encode_forest_parts(parts), [](const std::string& s) {
    // What a traversal of a decoded forest reads must lie inside it.
    const ForestParts p = decode_forest_parts(s);
    std::vector<std::uint64_t> out(p.forest.edges + 1);  // as the renderer sizes it
    const float eye[3] = {0.5f, 3.0f, 1.0f};
    extract_silhouette(p.forest, eye, out.data());
  });
  ProgressiveHull hull = ProgressiveHull::build(sphere(2), ho);
  SilhouetteLadderOptions lo;
  lo.coarsest_faces = 20;
  mutate_every_byte(encode_silhouette_ladder(build_silhouette_ladder(sphere(2), hull, lo)),
                    [](const std::string& s) { decode_silhouette_ladder(s); });
  BakeOptions bo;
  bo.texels_per_face = 8;
  mutate_every_byte(encode_bake_result(bake_maps(original, outer_hull_mesh(original, 20), bo)),
                    [](const std::string& s) { decode_bake_result(s); });
}

TEST(CacheFormats, RoundTripsAreExact) {
  const LoadedMesh lm = load_mesh("builtin:sphere?level=2");
  const LoadedMesh back = decode_loaded_mesh(encode_loaded_mesh(lm));
  EXPECT_EQ(encode_loaded_mesh(back), encode_loaded_mesh(lm));
  const std::string kinds[] = {encode_loaded_mesh(lm)};
  // A payload of one kind is never read as another.
  EXPECT_THROW(decode_progressive_hull(kinds[0]), InputError);
  EXPECT_THROW(decode_forest_parts(kinds[0]), InputError);
  EXPECT_THROW(decode_bake_result(kinds[0]), InputError);
  EXPECT_THROW(decode_silhouette_ladder(kinds[0]), InputError);
}

TEST(CacheFormats, TheFuzzSeedsDecode) {
  // tests/fuzz_corpus/cache_entry: byte 0 the payload's kind (fuzz/fuzz_cache_entry.cpp), then a
  // real payload of that kind, which its decoder takes.
  const fs::path dir = fs::path(SILCLIP_SCRIPTS_DIR) / ".." / "tests" / "fuzz_corpus" / "cache_entry";
  std::size_t seeds = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string s = read_all(e.path().string());
    ASSERT_FALSE(s.empty());
    const std::string_view payload = std::string_view(s).substr(1);
    const std::string name = e.path().filename().string();
    switch (s[0]) {
      case 0: EXPECT_NO_THROW(decode_loaded_mesh(payload)) << name; break;
      case 1: EXPECT_NO_THROW(decode_progressive_hull(payload)) << name; break;
      case 2: EXPECT_NO_THROW(decode_forest_parts(payload)) << name; break;
      case 3: EXPECT_NO_THROW(decode_silhouette_ladder(payload)) << name; break;
      default: EXPECT_NO_THROW(decode_bake_result(payload)) << name; break;
    }
    ++seeds;
  }
  EXPECT_GE(seeds, 5u);
}
