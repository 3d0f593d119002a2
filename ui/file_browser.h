// A file browser for an Open dialog: one folder's listing (its subfolders, then the files whose
// names end in one of the extensions asked for), a click on a folder enters it, ".." goes up,
// a click on a file chooses it. Reading a folder is bounded: at most `max_scanned` entries are
// read (a folder of a million files does not stall the window) and at most `max_shown` are
// listed, the rest counted and said. A folder that cannot be read is said, not thrown.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "ui/context.h"

namespace ui {

struct FileBrowser {
  std::vector<std::string> extensions;  // lower case with the dot (".obj"); empty: every file
  std::size_t max_shown = 200, max_scanned = 20000;

  struct Entry {
    std::string name;
    bool folder = false;
  };
  // The folder listed (absolute, normal form) and its listing, as last read by list().
  std::string folder;
  std::vector<Entry> entries;      // folders first, then files, each by name; at most max_shown
  std::size_t not_shown = 0;       // matching entries beyond max_shown
  bool scan_stopped = false;       // the folder has more than max_scanned entries: not all read
  std::string error;               // why the folder could not be read ("" when it could)

  // Reads `dir` ("" : the working folder) into the fields above. A path to a file lists its
  // folder.
  void list(const std::string& dir);
  // True when `name` ends in one of the extensions (case-insensitive).
  bool matches(std::string_view name) const;
};

// The listing of `b` (listed first from *path's folder, or the working folder) in a scrolled
// child `height` pixels tall. A click on a folder lists it (and sets *path to it); a click on a
// file sets *path to it and returns true (a double purpose: the dialog's path field shows it,
// and the caller may open it at once).
bool file_browser(Context& ctx, std::string_view label, FileBrowser* b, std::string* path, float height);

}  // namespace ui
