#include "ui/recent_files.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace ui {
namespace {
constexpr const char* kHeader = "silclip-recent-files\t1";
constexpr std::uintmax_t kMaxBytes = 64 * 1024;
bool keepable(const std::string& p) {
  return !p.empty() && p.size() <= 4096 && p.find('\n') == std::string::npos && p.find('\t') == std::string::npos &&
         p.find('\r') == std::string::npos;
}
}  // namespace

void RecentFiles::add(const std::string& path) {
  if (!keepable(path)) return;
  remove(path);
  paths_.insert(paths_.begin(), path);
  if (paths_.size() > capacity_) paths_.resize(capacity_);
}

void RecentFiles::remove(const std::string& path) {
  paths_.erase(std::remove(paths_.begin(), paths_.end(), path), paths_.end());
}

bool RecentFiles::load(const std::string& file, std::string* error) {
  namespace fs = std::filesystem;
  paths_.clear();
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || st.type() == fs::file_type::not_found) return true;  // none yet
  if (st.type() != fs::file_type::regular) {
    if (error) *error = file + ": not a regular file";
    return false;
  }
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec || size > kMaxBytes) {
    if (error) *error = file + ": larger than 64 KiB, not a list of recent files";
    return false;
  }
  std::ifstream in(file, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) {
    if (error) *error = file + ": not a list of recent files (no header)";
    return false;
  }
  while (std::getline(in, line) && paths_.size() < capacity_)
    if (keepable(line) && std::find(paths_.begin(), paths_.end(), line) == paths_.end()) paths_.push_back(line);
  return true;
}

bool RecentFiles::save(const std::string& file, std::string* error) const {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path parent = fs::path(file).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  std::string text = std::string(kHeader) + "\n";
  for (const std::string& p : paths_) text += p + "\n";
  const std::string tmp = file + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) {
      if (error) *error = "cannot write " + tmp;
      return false;
    }
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    if (error) *error = "cannot write " + file;
    return false;
  }
  return true;
}

}  // namespace ui
