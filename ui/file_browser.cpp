#include "ui/file_browser.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "ui/layout.h"
#include "ui/widgets.h"

namespace ui {

namespace fs = std::filesystem;

bool FileBrowser::matches(std::string_view name) const {
  if (extensions.empty()) return true;
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const std::string& e : extensions)
    if (lower.size() > e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0) return true;
  return false;
}

void FileBrowser::list(const std::string& dir) {
  entries.clear();
  not_shown = 0;
  scan_stopped = false;
  error.clear();
  std::error_code ec;
  fs::path p = dir.empty() ? fs::current_path(ec) : fs::path(dir);
  // A file, or a path that is not there (yet): the nearest folder above it that is.
  for (int up = 0; up < 64 && !p.empty() && !fs::is_directory(p, ec); ++up)
    p = p.has_filename() ? p.parent_path() : p.parent_path().parent_path();
  if (p.empty()) p = fs::current_path(ec);
  const fs::path abs = fs::weakly_canonical(fs::absolute(p, ec), ec);
  folder = (ec ? p : abs).string();
  std::vector<Entry> found;
  fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    error = "cannot read " + folder + ": " + ec.message();
    return;
  }
  std::size_t scanned = 0;
  for (const fs::directory_iterator end; it != end; it.increment(ec)) {
    if (ec) {
      error = "cannot read all of " + folder + ": " + ec.message();
      break;
    }
    if (++scanned > max_scanned) {
      scan_stopped = true;
      break;
    }
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;  // hidden
    std::error_code e2;
    const bool is_folder = it->is_directory(e2);
    if (!is_folder && !matches(name)) continue;
    found.push_back({name, is_folder});
  }
  std::sort(found.begin(), found.end(), [](const Entry& a, const Entry& b) {
    return a.folder != b.folder ? a.folder : a.name < b.name;
  });
  if (found.size() > max_shown) {
    not_shown = found.size() - max_shown;
    found.resize(max_shown);
  }
  entries = std::move(found);
}

bool file_browser(Context& ctx, std::string_view label, FileBrowser* b, std::string* path, float height) {
  if (b->folder.empty() && b->error.empty()) b->list(path ? *path : std::string());
  bool chosen = false;
  std::string go_to;
  text_disabled(ctx, b->folder);
  ctx.push_id(label);
  begin_child(ctx, label, {0.0f, height});
  if (!b->error.empty()) text_wrapped(ctx, b->error);
  if (fs::path(b->folder).has_parent_path() && fs::path(b->folder) != fs::path(b->folder).root_path())
    if (selectable(ctx, "../##up", false)) go_to = fs::path(b->folder).parent_path().string();
  for (std::size_t i = 0; i < b->entries.size(); ++i) {
    const FileBrowser::Entry& e = b->entries[i];
    ctx.push_id(static_cast<int>(i));
    if (selectable(ctx, e.folder ? e.name + "/" : e.name, path && *path == (fs::path(b->folder) / e.name).string())) {
      const std::string full = (fs::path(b->folder) / e.name).string();
      if (e.folder) {
        go_to = full;
      } else if (path) {
        *path = full;
        chosen = true;
      }
    }
    ctx.pop_id();
  }
  if (b->not_shown > 0) text_disabled(ctx, std::to_string(b->not_shown) + " more not shown: type the path");
  if (b->scan_stopped)
    text_disabled(ctx, "the folder holds more than " + std::to_string(b->max_scanned) + " entries: not all were read");
  if (b->entries.empty() && b->error.empty()) text_disabled(ctx, "(no folders or mesh files here)");
  end_child(ctx);
  ctx.pop_id();
  if (!go_to.empty()) {
    b->list(go_to);
    if (path) *path = b->folder + "/";
  }
  return chosen;
}

}  // namespace ui
