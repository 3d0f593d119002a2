#include "io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "mesh/input_error.h"

namespace fs = std::filesystem;

namespace silclip {

void write_file_atomically(const std::string& path,
                           const std::function<bool(const std::string&)>& write) {
  if (path.empty()) throw InputError("output path is empty: pass -o FILE");
  fs::path dest(path);
  fs::path dir = dest.has_parent_path() ? dest.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError("cannot write " + path + ": folder " + dir.string() + " does not exist");
  if (fs::is_directory(dest, ec))
    throw InputError("cannot write " + path + ": it is a folder; give a file name");
  static std::atomic<unsigned> counter{0};
  // Keep the real extension last: writers such as OpenImageIO choose the format from it.
  fs::path tmp = dir / (".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                        "-" + dest.filename().string());
  bool ok = false;
  std::string why;
  try {
    ok = write(tmp.string());
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (!ok || !fs::exists(tmp, ec)) {
    fs::remove(tmp, ec);
    throw InputError("cannot write " + path + (why.empty() ? std::string() : ": " + why));
  }
  if (std::rename(tmp.c_str(), dest.c_str()) != 0) {
    int err = errno;
    fs::remove(tmp, ec);
    throw InputError("cannot write " + path + ": " + std::strerror(err));
  }
}

void write_text_atomically(const std::string& path, const std::string& content) {
  write_file_atomically(path, [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    f.flush();
    return static_cast<bool>(f);
  });
}

}  // namespace silclip
