#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/input_error.h"

namespace fs = std::filesystem;

namespace silclip {

namespace {

// Writes `path`'s content to a temporary name beside it and returns that name (removed again,
// and InputError thrown, on any failure).
std::string write_temporary(const std::string& path, const std::function<bool(const std::string&)>& write) {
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
  errno = 0;
  try {
    ok = write(tmp.string());
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (!ok && why.empty() && errno != 0) why = std::strerror(errno);
  // The writer's message names the temporary file: the user knows the destination.
  for (std::size_t at; !tmp.string().empty() && (at = why.find(tmp.string())) != std::string::npos;)
    why.replace(at, tmp.string().size(), path);
  if (!ok || !fs::exists(tmp, ec)) {
    fs::remove(tmp, ec);
    throw InputError("cannot write " + path + (why.empty() ? std::string() : ": " + why));
  }
  return tmp.string();
}

void rename_into_place(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    int err = errno;
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError("cannot write " + path + ": " + std::strerror(err));
  }
}

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<bool(const std::string&)>& write) {
  rename_into_place(write_temporary(path, write), path);
}

namespace {
std::function<bool(const std::string&)> text_writer(const std::string& content) {
  return [&content](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    f.flush();
    return static_cast<bool>(f);
  };
}
}  // namespace

void write_text_atomically(const std::string& path, const std::string& content) {
  write_file_atomically(path, text_writer(content));
}

AtomicFileSet::~AtomicFileSet() { discard(); }

void AtomicFileSet::discard() {
  std::error_code ec;
  for (const auto& s : staged_) fs::remove(s.first, ec);
  staged_.clear();
  stale_.clear();  // a set that failed replaces nothing, so it removes nothing either
}

void AtomicFileSet::stage(const std::string& path, const std::function<bool(const std::string&)>& write) {
  try {
    staged_.reserve(staged_.size() + 1);  // so that recording the written file cannot throw
    staged_.emplace_back(write_temporary(path, write), path);
  } catch (...) {
    discard();
    throw;
  }
}

void AtomicFileSet::stage_text(const std::string& path, const std::string& content) { stage(path, text_writer(content)); }

void AtomicFileSet::remove_on_commit(const std::string& path) { stale_.push_back(path); }

void AtomicFileSet::commit() {
  // Every destination checked before the first rename: a folder in the way fails the whole set.
  std::error_code ec;
  for (const auto& s : staged_)
    if (fs::is_directory(s.second, ec)) {
      const std::string path = s.second;
      discard();
      throw InputError("cannot write " + path + ": it is a folder; give a file name");
    }
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    try {
      rename_into_place(staged_[i].first, staged_[i].second);
    } catch (...) {
      staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(i + 1));
      discard();
      throw;
    }
  }
  staged_.clear();
  for (const std::string& p : stale_)
    if (fs::is_regular_file(p, ec)) fs::remove(p, ec);
  stale_.clear();
}

}  // namespace silclip
