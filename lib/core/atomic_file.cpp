#include "core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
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

// Parses ".tmp-<pid>-<counter>-<rest>"; true with *pid and *rest on a match.
bool parse_temporary_name(const std::string& name, long long* pid, std::string* rest) {
  const std::string prefix = ".tmp-";
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  std::size_t i = prefix.size();
  auto digits = [&](long long* out) {
    const std::size_t b = i;
    long long v = 0;
    while (i < name.size() && name[i] >= '0' && name[i] <= '9' && i - b < 12) v = v * 10 + (name[i++] - '0');
    if (i == b || i >= name.size() || name[i] != '-') return false;
    ++i;
    if (out) *out = v;
    return true;
  };
  if (!digits(pid) || !digits(nullptr)) return false;
  *rest = name.substr(i);
  return !rest->empty();
}

bool process_alive(long long pid) {
  if (pid <= 0 || pid > 0x7fffffff) return false;
  if (pid == ::getpid()) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;  // EPERM: alive, someone else's
}

// Removes the temporaries a killed write of `dest` left in `dir`: names of this scheme for the
// same file name whose process is gone. A live process's temporary (its write is running) is
// never touched; a PID reused by an unrelated process keeps its stale file until it exits.
void remove_stale_temporaries(const fs::path& dir, const std::string& dest_name) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    long long pid = 0;
    std::string rest;
    // The probe files of app/cli_args.cpp's folder check (".tmp-probe-<pid>-<k>") too.
    const bool probe = name.rfind(".tmp-probe-", 0) == 0 &&
                       parse_temporary_name(".tmp-" + name.substr(11) + "-x", &pid, &rest);
    if (!probe && (!parse_temporary_name(name, &pid, &rest) || rest != dest_name)) continue;
    if (process_alive(pid)) continue;
    std::error_code rm;
    if (it->is_regular_file(rm)) fs::remove(it->path(), rm);
  }
}

// fsync of a file by name: the data is on disk before the rename makes it the destination.
bool sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a file system that cannot sync
  ::close(fd);
  return ok;
}

// fsync of a folder: the rename itself is on disk. Best effort (some file systems refuse it).
void sync_folder(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

fs::path folder_of(const std::string& path) {
  fs::path dest(path);
  return dest.has_parent_path() ? dest.parent_path() : fs::path(".");
}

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
  remove_stale_temporaries(dir, dest.filename().string());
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
  if (!sync_file(tmp.string())) {
    const int err = errno;
    fs::remove(tmp, ec);
    throw InputError("cannot write " + path + ": " + std::strerror(err));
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
  sync_folder(folder_of(path));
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
  std::vector<fs::path> folders;
  for (const auto& s : staged_)
    if (std::find(folders.begin(), folders.end(), folder_of(s.second)) == folders.end())
      folders.push_back(folder_of(s.second));
  staged_.clear();
  for (const std::string& p : stale_)
    if (fs::is_regular_file(p, ec)) fs::remove(p, ec);
  stale_.clear();
  for (const fs::path& f : folders) sync_folder(f);
}

}  // namespace silclip
