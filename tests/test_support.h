// Shared helpers for the test programs: temporary files, the shared data folder, running the
// silclip executable.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "mesh/raw_mesh.h"

namespace silclip_test {

// A unit cube whose faces are n x n grids of coplanar triangles (12·n² faces), closed, outward.
silclip::RawMesh gridded_cube(int n);

// The message of the InputError that f throws, or "<no InputError>" when it throws none.
std::string message_of(const std::function<void()>& f);

// A fresh, empty directory for one test, under the build's tests/tmp.
std::string temp_dir(const std::string& name);
// Writes text (or bytes) to dir/name and returns the path.
std::string write_file(const std::string& dir, const std::string& name, const std::string& bytes);
// $SILCLIP_DATA_DIR/relative, or "" when the variable is unset or the file is missing.
std::string shared_model(const std::string& relative);

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};
// Runs the built silclip with the given argument string (shell-quoted by the caller).
RunResult run_silclip(const std::string& args);
// Runs it and expects what bad usage or input gets: exit status 2, nothing on stdout, one line
// on stderr that holds `fragment` (GoogleTest expectations).
void expect_one_line_error(const std::string& args, const std::string& fragment);
// A bad usage (the argument string) and what its error line holds.
struct UsageCase {
  std::string args, fragment;
};
// expect_one_line_error for every case, in order.
void expect_one_line_errors(const std::vector<UsageCase>& cases);

}  // namespace silclip_test

// Skips the current test when a shared model is not available.
#define SILCLIP_REQUIRE_SHARED(var, rel)                                              \
  const std::string var = silclip_test::shared_model(rel);                            \
  if (var.empty()) GTEST_SKIP() << "SILCLIP_DATA_DIR unset or " << rel << " missing"
