// A bounded list of recently opened files, newest first, kept in a small text file (beside the
// layout file): what File ▸ Recent shows. The file is read with a size bound (it is input like
// any other) and written to a temporary name and renamed, so it is never half-written.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ui {

class RecentFiles {
 public:
  explicit RecentFiles(std::size_t capacity = 10) : capacity_(capacity == 0 ? 1 : capacity) {}
  // Puts `path` first (once: an older entry of the same path goes); the oldest beyond the
  // capacity are dropped. A path with a newline or a tab, or an empty one, is not kept.
  void add(const std::string& path);
  void remove(const std::string& path);
  const std::vector<std::string>& paths() const { return paths_; }
  std::size_t capacity() const { return capacity_; }

  // Reads `file` (a missing file is an empty list, true). False with *error for a file that is
  // not ours (no header), larger than 64 KiB or not a regular file; the list is then empty.
  // Lines beyond the capacity are ignored.
  bool load(const std::string& file, std::string* error);
  // Writes the list to `file` (its folder is created). False with *error when it cannot.
  bool save(const std::string& file, std::string* error) const;

 private:
  std::size_t capacity_;
  std::vector<std::string> paths_;
};

}  // namespace ui
