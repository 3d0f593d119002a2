// silclip fuzz targets — what every target shares: the input bytes as a file with the right
// extension (the readers take paths), and the contract that bad input is an InputError.
//
// Each process writes its inputs to one private folder under $TMPDIR (or /tmp), removed at
// exit. Any exception other than InputError escapes LLVMFuzzerTestOneInput, which libFuzzer
// reports as a crash, as it does a sanitizer finding, a timeout or an allocation beyond
// -malloc_limit_mb.
#pragma once
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace silclip_fuzz {

inline const std::string& work_dir() {
  // Never destroyed: the exit handler that removes the folder runs after static destructors.
  static const std::string* dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    auto* d = new std::string(std::string(tmp && *tmp ? tmp : "/tmp") + "/silclip-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(*d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(work_dir(), ec);
    });
    return d;
  }();
  return *dir;
}

// Writes the bytes to <work dir>/input<ext> and returns the path.
inline std::string as_file(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  const std::string path = work_dir() + "/input" + ext;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace silclip_fuzz
