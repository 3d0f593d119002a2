#include "test_support.h"

#include "core/input_error.h"
#include "mesh/clean_mesh.h"
#include "mesh/mesh_measures.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace silclip_test {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const silclip::InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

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

void expect_one_line_error(const std::string& args, const std::string& fragment) {
  const auto r = run_silclip(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\nstderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << args << "\nstdout: " << r.out;
  ASSERT_FALSE(r.err.empty()) << args;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << ": not one line: " << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << args << ": " << r.err;
}

void expect_one_line_errors(const std::vector<UsageCase>& cases) {
  for (const UsageCase& c : cases) expect_one_line_error(c.args, c.fragment);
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

namespace silclip_test {

// A cube whose faces are n x n grids of coplanar triangles.
silclip::RawMesh gridded_cube(int n) {
  using namespace silclip;
  RawMesh m;
  auto vid = [&](double x, double y, double z) {
    m.positions.insert(m.positions.end(), {x, y, z});
    return static_cast<std::uint32_t>(m.vertex_count() - 1);
  };
  // Six faces; vertices are duplicated along the cube's edges and welded by clean_mesh.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      std::vector<std::uint32_t> ids((n + 1) * (n + 1));
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          double p[3];
          p[axis] = side;
          p[(axis + 1) % 3] = static_cast<double>(i) / n;
          p[(axis + 2) % 3] = static_cast<double>(j) / n;
          ids[i * (n + 1) + j] = vid(p[0], p[1], p[2]);
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          std::uint32_t a = ids[i * (n + 1) + j], b = ids[(i + 1) * (n + 1) + j], c = ids[(i + 1) * (n + 1) + j + 1],
                        d = ids[i * (n + 1) + j + 1];
          if (side == 1) m.triangles.insert(m.triangles.end(), {a, b, c, a, c, d});
          else m.triangles.insert(m.triangles.end(), {a, c, b, a, d, c});
        }
    }
  clean_mesh(m);
  if (signed_volume(m) < 0) flip_orientation(m);
  return m;
}

}  // namespace silclip_test
