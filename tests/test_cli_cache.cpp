// The preprocessing cache as a user meets it: a second `silclip hull` reads the sequence back
// (said on stderr and as "cache": "hit"), `--no-cache` touches nothing, `silclip cache list` and
// `clear`, a corrupt entry rebuilt with one note, a folder that cannot be written, two runs at once.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "test_support.h"

using silclip_test::run_silclip;
using silclip_test::temp_dir;
namespace fs = std::filesystem;

namespace {

// $XDG_CACHE_HOME for one test (this process and the silclip it runs), restored after.
class CacheHome {
 public:
  explicit CacheHome(const std::string& path) {
    const char* old = std::getenv("XDG_CACHE_HOME");
    had_ = old != nullptr;
    if (old) old_ = old;
    setenv("XDG_CACHE_HOME", path.c_str(), 1);
  }
  ~CacheHome() {
    if (had_) setenv("XDG_CACHE_HOME", old_.c_str(), 1);
    else unsetenv("XDG_CACHE_HOME");
  }

 private:
  bool had_ = false;
  std::string old_;
};

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

const std::string kModel = "builtin:sphere?level=3";

}  // namespace

TEST(CliCache, ASecondHullRunReadsTheSequenceBack) {
  const std::string dir = temp_dir("cli_cache_hit");
  CacheHome home(dir + "/xdg");
  const auto first = run_silclip("hull " + kModel + " --faces 100 --json -o " + dir + "/a.obj");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(nlohmann::json::parse(first.out)["cache"], "miss");
  EXPECT_EQ(first.err.find("from the cache"), std::string::npos) << first.err;
  const auto second = run_silclip("hull " + kModel + " --faces 100 --json -o " + dir + "/b.obj");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const auto j = nlohmann::json::parse(second.out);
  EXPECT_EQ(j["cache"], "hit");
  EXPECT_NE(second.err.find("the hull sequence from the cache"), std::string::npos) << second.err;
  EXPECT_EQ(read_all(dir + "/a.obj"), read_all(dir + "/b.obj")) << "the same hull, byte for byte";
  EXPECT_EQ(j["collapses"], nlohmann::json::parse(first.out)["collapses"]);
  // The entries are where the README says: $XDG_CACHE_HOME/silclip/preprocess.
  const auto list = run_silclip("cache list --json");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  const auto l = nlohmann::json::parse(list.out);
  EXPECT_EQ(l["folder"], dir + "/xdg/silclip/preprocess");
  std::set<std::string> kinds;
  std::uint64_t sum = 0;
  for (const auto& e : l["entries"]) {
    kinds.insert(e["kind"].get<std::string>());
    sum += e["bytes"].get<std::uint64_t>();
    EXPECT_TRUE(fs::exists(dir + "/xdg/silclip/preprocess/" + e["file"].get<std::string>()));
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"hull", "mesh"}));
  EXPECT_EQ(l["total_bytes"].get<std::uint64_t>(), sum);
  EXPECT_EQ(l["limit_bytes"].get<std::uint64_t>(), std::uint64_t{2} << 30);
  // Another target face count is another entry.
  const auto other = run_silclip("hull " + kModel + " --faces 200 --json -o " + dir + "/c.obj");
  EXPECT_EQ(nlohmann::json::parse(other.out)["cache"], "miss");
}

TEST(CliCache, NoCacheTouchesNothing) {
  const std::string dir = temp_dir("cli_cache_off");
  CacheHome home(dir + "/xdg");
  for (const std::string& cmd :
       {"hull " + kModel + " --faces 100 --no-cache --json -o " + dir + "/h.obj",
        "silhouette " + kModel + " --views 10 --adversarial 0 --faces 200 --no-cache --json",
        "bake " + kModel + " --faces 100 --texels 32 --no-cache --json -o " + dir + "/bake",
        "export " + kModel + " --faces 100 --texels 32 --no-cache --json -o " + dir + "/e.glb"}) {
    const auto r = run_silclip(cmd);
    ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["cache"], "off") << cmd;
  }
  EXPECT_FALSE(fs::exists(dir + "/xdg")) << "not even the folder";
}

TEST(CliCache, BakeAndExportHitToo) {
  const std::string dir = temp_dir("cli_cache_bake");
  CacheHome home(dir + "/xdg");
  const std::string bake = "bake " + kModel + " --faces 100 --texels 32 --json -o ";
  ASSERT_EQ(run_silclip(bake + dir + "/b1").exit_code, 0);
  const auto r = run_silclip(bake + dir + "/b2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["cache"], "hit");
  for (const char* f : {"normal.png", "debug.png", "layout.json", "coarse.obj"})
    EXPECT_EQ(read_all(dir + "/b1/" + f), read_all(dir + "/b2/" + f)) << f;
  const auto e = run_silclip("export " + kModel + " --faces 100 --texels 32 --json -o " + dir + "/e.glb");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(nlohmann::json::parse(e.out)["cache"], "hit") << "the bake's hull and maps are the same: " << e.err;
}

TEST(CliCache, ListAndClear) {
  const std::string dir = temp_dir("cli_cache_clear");
  CacheHome home(dir + "/xdg");
  auto empty = run_silclip("cache list");
  ASSERT_EQ(empty.exit_code, 0) << empty.err;
  EXPECT_NE(empty.out.find("0 entries"), std::string::npos) << empty.out;
  ASSERT_EQ(run_silclip("silhouette " + kModel + " --views 10 --adversarial 0 --json").exit_code, 0);
  const auto l = nlohmann::json::parse(run_silclip("cache list --json").out);
  ASSERT_EQ(l["entries"].size(), 2u);  // the model and its forest
  EXPECT_EQ(l["entries"][0]["kind"], "forest") << "most recently used first";
  const auto text = run_silclip("cache list");
  EXPECT_NE(text.out.find("forest"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("2 entries"), std::string::npos) << text.out;
  const auto c = run_silclip("cache clear --json");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto cj = nlohmann::json::parse(c.out);
  EXPECT_EQ(cj["removed"], 2);
  EXPECT_EQ(cj["bytes_freed"], l["total_bytes"]);
  EXPECT_TRUE(nlohmann::json::parse(run_silclip("cache list --json").out)["entries"].empty());
  const auto again = run_silclip("cache clear");
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("removed 0 cache entries"), std::string::npos) << again.out;
}

TEST(CliCache, BadUsageIsOneLine) {
  const std::string dir = temp_dir("cli_cache_usage");
  CacheHome home(dir + "/xdg");
  silclip_test::expect_one_line_errors({{"cache", "needs list or clear"},
                                        {"cache frob", "unknown subcommand 'frob'"},
                                        {"cache list clear", "unknown subcommand"},
                                        {"cache list --frob", "--frob"}});
  setenv("SILCLIP_CACHE_LIMIT_MB", "lots", 1);
  silclip_test::expect_one_line_error("hull " + kModel + " --faces 100 -o " + dir + "/h.obj", "SILCLIP_CACHE_LIMIT_MB");
  unsetenv("SILCLIP_CACHE_LIMIT_MB");
  EXPECT_FALSE(fs::exists(dir + "/h.obj"));
}

TEST(CliCache, ACorruptEntryIsRebuiltWithOneNote) {
  const std::string dir = temp_dir("cli_cache_corrupt");
  CacheHome home(dir + "/xdg");
  const std::string hull = "hull " + kModel + " --faces 100 --json -o ";
  ASSERT_EQ(run_silclip(hull + dir + "/a.obj").exit_code, 0);
  std::string entry;
  for (const auto& e : fs::directory_iterator(dir + "/xdg/silclip/preprocess"))
    if (e.path().extension() == ".hull") entry = e.path().string();
  ASSERT_FALSE(entry.empty());
  std::string bytes = read_all(entry);
  bytes[bytes.size() / 2] ^= 0x55;
  std::ofstream(entry, std::ios::binary | std::ios::trunc) << bytes;
  const auto r = run_silclip(hull + dir + "/b.obj");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["cache"], "miss");
  EXPECT_NE(r.err.find("is corrupt (checksum); rebuilding"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2) << "the note and the model's hit: " << r.err;
  EXPECT_EQ(read_all(dir + "/a.obj"), read_all(dir + "/b.obj"));
  EXPECT_EQ(nlohmann::json::parse(run_silclip(hull + dir + "/c.obj").out)["cache"], "hit");
}

TEST(CliCache, AFolderThatCannotBeWrittenIsOneNote) {
  const std::string dir = temp_dir("cli_cache_unwritable");
  const std::string file = silclip_test::write_file(dir, "a-file", "a file where the cache folder would be");
  CacheHome home(file);  // $XDG_CACHE_HOME/silclip cannot be made, whoever runs this
  const auto r = run_silclip("hull " + kModel + " --faces 100 --json -o " + dir + "/h.obj");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("going on without the cache"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["cache"], "miss");
  const auto fresh = run_silclip("hull " + kModel + " --faces 100 --no-cache -o " + dir + "/g.obj");
  ASSERT_EQ(fresh.exit_code, 0);
  EXPECT_EQ(read_all(dir + "/h.obj"), read_all(dir + "/g.obj"));
}

TEST(CliCache, TwoRunsAtOnceBothSucceedWithTheSameHull) {
  const std::string dir = temp_dir("cli_cache_concurrent");
  CacheHome home(dir + "/xdg");
  const std::string bin = std::string("\"") + SILCLIP_BINARY + "\"";
  const std::string one = bin + " hull builtin:sphere?level=4 --faces 200 -o " + dir;
  // Two processes preprocess the same model at the same time, then a third reads the entry.
  const std::string cmd = "(" + one + "/a.obj 2>" + dir + "/a.err & " + one + "/b.obj 2>" + dir +
                          "/b.err & wait) >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(read_all(dir + "/a.obj"), read_all(dir + "/b.obj"));
  EXPECT_EQ(read_all(dir + "/a.err").find("rebuilding"), std::string::npos) << "no half-written entry read";
  EXPECT_EQ(read_all(dir + "/b.err").find("rebuilding"), std::string::npos);
  const auto third = run_silclip("hull builtin:sphere?level=4 --faces 200 --json -o " + dir + "/c.obj");
  EXPECT_EQ(nlohmann::json::parse(third.out)["cache"], "hit");
  EXPECT_EQ(read_all(dir + "/a.obj"), read_all(dir + "/c.obj"));
}
