#include "test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace silclip_test {

std::string temp_dir(const std::string& name) {
  fs::path p = fs::path(SILCLIP_TEST_TMP) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string write_file(const std::string& dir, const std::string& name, const std::string& bytes) {
  fs::path p = fs::path(dir) / name;
  std::ofstream f(p, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p.string();
}

std::string shared_model(const std::string& relative) {
  const char* dir = std::getenv("SILCLIP_DATA_DIR");
  if (!dir || !*dir) return "";
  fs::path p = fs::path(dir) / relative;
  return fs::exists(p) ? p.string() : "";
}

static std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

RunResult run_silclip(const std::string& args) {
  static int counter = 0;
  std::string dir = fs::path(SILCLIP_TEST_TMP).string();
  fs::create_directories(dir);
  std::string base = dir + "/run_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  std::string cmd = std::string("\"") + SILCLIP_BINARY + "\" " + args + " >" + base + ".out 2>" +
                    base + ".err </dev/null";
  int status = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  fs::remove(base + ".out");
  fs::remove(base + ".err");
  return r;
}

}  // namespace silclip_test
