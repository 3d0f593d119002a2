// The dock layout's text file: one record a line, fields separated by tabs (panel names may
// hold spaces, never tabs or newlines):
//
//   silclip-ui-layout	1
//   node	<index>	<parent>	split	<X|Y>	<ratio>	<child0>	<child1>
//   node	<index>	<parent>	leaf	<selected>
//   tab	<leaf index>	<panel>                          (in tab order)
//   panel	<open 0|1>	<x>	<y>	<w>	<h>	<floating 0|1>	<name>	<home>
//   option	<panel>	<key>	<value>                     (the application's, per panel)
//
// Nodes are numbered 0..n-1 with the root 0. Reading checks every index, the parent/child
// agreement, that each node is reached once from the root, ratios in (0, 1), tabs on leaves
// only and each panel in one leaf, option keys and values of the allowed form (DockOptions) and
// each key once per panel; any failure rejects the whole file (nothing is changed, the options
// included).
// Lines starting with '#' and blank lines are ignored; unknown record types are an error
// (a newer file is not half-read).
// Bounds: a layout is read only from a regular file (a FIFO, a device or a folder is refused
// before it is opened: opening a FIFO waits for a writer), at most 1 MiB of it, and it names at
// most kMaxLayoutTabs tabs and as many panel records (a frame's docking work grows with the
// panels: 80,000 of them in a valid 1 MiB file took seconds a frame).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

#include <unistd.h>

#include "ui/dock.h"

namespace ui {
namespace {

constexpr std::size_t kMaxLayoutTabs = 1024;
constexpr std::size_t kMaxLayoutBytes = std::size_t{1} << 20;

bool regular_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && !ec;
}

std::vector<std::string> split_tabs(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t t = line.find('\t', start);
    out.emplace_back(line.substr(start, t == std::string_view::npos ? std::string_view::npos : t - start));
    if (t == std::string_view::npos) break;
    start = t + 1;
  }
  return out;
}

bool parse_int(const std::string& s, long lo, long hi, int* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || v < lo || v > hi) return false;
  *out = static_cast<int>(v);
  return true;
}

bool parse_float(const std::string& s, float* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v) || std::fabs(v) > 1e7) return false;
  *out = static_cast<float>(v);
  return true;
}

bool valid_name(const std::string& s) {
  return !s.empty() && s.size() <= 256 && s.find_first_of("\t\r\n") == std::string::npos;
}

}  // namespace

bool DockSpace::valid_option_key(std::string_view key) {
  if (key.empty() || key.size() > 64) return false;
  for (const char c : key)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-'))
      return false;
  return true;
}

bool DockSpace::valid_option_value(std::string_view value) {
  return value.size() <= 1024 && value.find_first_of("\t\r\n") == std::string_view::npos;
}

const DockOptions& DockSpace::panel_options(std::string_view panel) const {
  static const DockOptions kNone;
  for (const auto& p : options_)
    if (p.first == panel) return p.second;
  return kNone;
}

bool DockSpace::set_panel_options(std::string_view panel, DockOptions options, bool user_change) {
  if (!valid_name(std::string(panel))) return false;
  for (std::size_t i = 0; i < options.size(); ++i) {
    if (!valid_option_key(options[i].first) || !valid_option_value(options[i].second)) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (options[j].first == options[i].first) return false;
  }
  for (auto& p : options_) {
    if (p.first != panel) continue;
    if (p.second == options) return true;
    p.second = std::move(options);
    if (user_change) changed_ = true;
    return true;
  }
  if (options.empty()) return true;
  options_.emplace_back(std::string(panel), std::move(options));
  if (user_change) changed_ = true;
  return true;
}

std::string DockSpace::serialize() const {
  std::ostringstream out;
  out << "silclip-ui-layout\t1\n";
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const DockNode& n = nodes_[i];
    if (n.is_leaf()) {
      out << "node\t" << i << '\t' << n.parent << "\tleaf\t" << n.selected << '\n';
    } else {
      char ratio[32];
      std::snprintf(ratio, sizeof ratio, "%.6f", static_cast<double>(n.ratio));
      out << "node\t" << i << '\t' << n.parent << "\tsplit\t" << (n.axis == DockAxis::X ? 'X' : 'Y') << '\t'
          << ratio << '\t' << n.child[0] << '\t' << n.child[1] << '\n';
    }
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    for (const std::string& t : nodes_[i].tabs) out << "tab\t" << i << '\t' << t << '\n';
  for (const DockPanel& p : panels_) {
    out << "panel\t" << (p.open ? 1 : 0) << '\t' << p.floating.x0 << '\t' << p.floating.y0 << '\t'
        << p.floating.width() << '\t' << p.floating.height() << '\t' << (p.closed_floating ? 1 : 0) << '\t' << p.name
        << '\t' << p.home << '\n';
  }
  for (const auto& p : options_)
    for (const auto& kv : p.second) out << "option\t" << p.first << '\t' << kv.first << '\t' << kv.second << '\n';
  return out.str();
}

bool DockSpace::deserialize(std::string_view text, std::string* error) {
  auto fail = [&](int line, const std::string& why) {
    if (error) *error = "line " + std::to_string(line) + ": " + why;
    return false;
  };
  std::vector<DockNode> nodes;
  std::vector<bool> defined;
  std::vector<DockPanel> panels;
  struct Tab {
    int leaf;
    std::string name;
    int line;
  };
  std::vector<Tab> tabs;
  std::vector<std::pair<std::string, DockOptions>> options;
  bool header = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = split_tabs(line);
    if (!header) {
      if (f.size() != 2 || f[0] != "silclip-ui-layout") return fail(line_no, "not a silclip UI layout file");
      if (f[1] != "1") return fail(line_no, "layout version " + f[1] + " is not supported (expected 1)");
      header = true;
      continue;
    }
    if (f[0] == "node") {
      int index, parent;
      if (f.size() < 5 || !parse_int(f[1], 0, 4095, &index) || !parse_int(f[2], -1, 4095, &parent))
        return fail(line_no, "bad node record");
      if (static_cast<std::size_t>(index) >= nodes.size()) nodes.resize(static_cast<std::size_t>(index) + 1), defined.resize(nodes.size());
      if (defined[static_cast<std::size_t>(index)]) return fail(line_no, "node " + f[1] + " defined twice");
      defined[static_cast<std::size_t>(index)] = true;
      DockNode& n = nodes[static_cast<std::size_t>(index)];
      n.parent = parent;
      if (f[3] == "leaf") {
        if (f.size() != 5 || !parse_int(f[4], 0, 4095, &n.selected)) return fail(line_no, "bad leaf record");
      } else if (f[3] == "split") {
        if (f.size() != 8 || (f[4] != "X" && f[4] != "Y") || !parse_float(f[5], &n.ratio) || !(n.ratio > 0.0f) ||
            !(n.ratio < 1.0f) || !parse_int(f[6], 1, 4095, &n.child[0]) || !parse_int(f[7], 1, 4095, &n.child[1]))
          return fail(line_no, "bad split record (axis X or Y, ratio in (0, 1), two child indices)");
        n.axis = f[4] == "X" ? DockAxis::X : DockAxis::Y;
      } else {
        return fail(line_no, "node kind must be leaf or split");
      }
    } else if (f[0] == "tab") {
      Tab t;
      if (f.size() != 3 || !parse_int(f[1], 0, 4095, &t.leaf) || !valid_name(f[2])) return fail(line_no, "bad tab record");
      t.name = f[2];
      t.line = line_no;
      if (tabs.size() == kMaxLayoutTabs) return fail(line_no, "more than " + std::to_string(kMaxLayoutTabs) + " tabs");
      tabs.push_back(std::move(t));
    } else if (f[0] == "panel") {
      DockPanel p;
      int open, closed_floating;
      float x, y, w, h;
      if (f.size() != 9 || !parse_int(f[1], 0, 1, &open) || !parse_float(f[2], &x) || !parse_float(f[3], &y) ||
          !parse_float(f[4], &w) || !parse_float(f[5], &h) || w < 0.0f || h < 0.0f ||
          !parse_int(f[6], 0, 1, &closed_floating) || !valid_name(f[7]) || (!f[8].empty() && !valid_name(f[8])))
        return fail(line_no, "bad panel record");
      p.open = open != 0;
      p.floating = {x, y, x + w, y + h};
      p.closed_floating = closed_floating != 0;
      p.name = f[7];
      p.home = f[8];
      if (panels.size() == kMaxLayoutTabs)
        return fail(line_no, "more than " + std::to_string(kMaxLayoutTabs) + " panel records");
      for (const DockPanel& q : panels)
        if (q.name == p.name) return fail(line_no, "panel \"" + p.name + "\" listed twice");
      panels.push_back(std::move(p));
    } else if (f[0] == "option") {
      if (f.size() != 4 || !valid_name(f[1]) || !valid_option_key(f[2]) || !valid_option_value(f[3]))
        return fail(line_no, "bad option record (panel, key of letters, digits, '_', '.' or '-', value)");
      DockOptions* of = nullptr;
      for (auto& p : options)
        if (p.first == f[1]) of = &p.second;
      if (!of) {
        options.emplace_back(f[1], DockOptions{});
        of = &options.back().second;
      }
      for (const auto& kv : *of)
        if (kv.first == f[2]) return fail(line_no, "option \"" + f[2] + "\" of panel \"" + f[1] + "\" given twice");
      of->emplace_back(f[2], f[3]);
    } else {
      return fail(line_no, "unknown record \"" + f[0] + "\"");
    }
  }
  if (!header) return fail(line_no, "empty file");
  if (nodes.empty()) return fail(line_no, "no nodes");
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (!defined[i]) return fail(line_no, "node " + std::to_string(i) + " missing");
  if (nodes[0].parent != -1) return fail(line_no, "node 0 must be the root (parent -1)");
  // Structure: every node reached once from the root, parents agree with children.
  std::vector<int> seen(nodes.size(), 0);
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    if (++seen[static_cast<std::size_t>(i)] > 1) return fail(line_no, "node " + std::to_string(i) + " reached twice");
    const DockNode& n = nodes[static_cast<std::size_t>(i)];
    for (int c : n.child) {
      if (c < 0) continue;
      if (static_cast<std::size_t>(c) >= nodes.size())
        return fail(line_no, "node " + std::to_string(i) + ": child " + std::to_string(c) + " missing");
      if (nodes[static_cast<std::size_t>(c)].parent != i)
        return fail(line_no, "node " + std::to_string(i) + ": child " + std::to_string(c) + " does not name it as parent");
      stack.push_back(c);
    }
  }
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (!seen[i]) return fail(line_no, "node " + std::to_string(i) + " is not reachable from the root");
  std::set<std::string> docked;
  for (const Tab& t : tabs) {
    if (static_cast<std::size_t>(t.leaf) >= nodes.size() || !nodes[static_cast<std::size_t>(t.leaf)].is_leaf())
      return fail(t.line, "tab on a node that is not a leaf");
    if (!docked.insert(t.name).second) return fail(t.line, "panel \"" + t.name + "\" docked twice");
    nodes[static_cast<std::size_t>(t.leaf)].tabs.push_back(t.name);
  }
  for (std::size_t i = 1; i < nodes.size(); ++i)
    if (nodes[i].is_leaf() && nodes[i].tabs.empty()) return fail(line_no, "leaf " + std::to_string(i) + " has no tabs");
  // Docked panels without a panel record are registered, open.
  for (const std::string& name : docked) {
    bool known = false;
    for (const DockPanel& p : panels) known = known || p.name == name;
    if (!known) {
      DockPanel p;
      p.name = name;
      panels.push_back(std::move(p));
    }
  }
  // A docked panel is open (a file saying otherwise would leave a leaf showing nothing).
  for (DockPanel& p : panels)
    if (docked.count(p.name)) p.open = true, p.closed_floating = false;
  for (DockNode& n : nodes)
    if (n.is_leaf()) n.selected = n.tabs.empty() ? 0 : std::min(n.selected, static_cast<int>(n.tabs.size()) - 1);
  nodes_ = std::move(nodes);
  panels_ = std::move(panels);
  options_ = std::move(options);
  drag_panel_.clear();
  tab_press_panel_.clear();
  normalize();
  layout(0, area_);
  changed_ = false;
  return true;
}

bool DockSpace::save_to(const std::string& path, std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) {
    if (error) *error = "cannot create " + target.parent_path().string() + ": " + ec.message();
    return false;
  }
  // A temporary file beside the target, renamed over it: a reader sees the old layout or
  // the new one, never half of one.
  const std::string tmp = path + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << serialize();
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      if (error) *error = "cannot write " + tmp;
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    if (error) *error = "cannot rename " + tmp + " to " + path + ": " + why;
    return false;
  }
  changed_ = false;
  return true;
}

bool DockSpace::is_layout_file(const std::string& path) {
  if (!regular_file(path)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  // The header is the first record; comments before it are few: 4 KiB are plenty, and no more
  // is read (a huge file without a newline is not swallowed).
  std::string head(4096, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  std::size_t pos = 0;
  while (pos < head.size()) {
    std::size_t nl = head.find('\n', pos);
    if (nl == std::string::npos) nl = head.size();
    std::string_view line(head.data() + pos, nl - pos);
    pos = nl + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line[0] == '#') continue;
    return line.substr(0, 18) == "silclip-ui-layout\t";
  }
  return false;
}

void DockSpace::use_layout_file(const std::string& path, bool reset, const char* program) {
  if (path.empty()) return;
  std::error_code ec;
  // An empty file holds nothing to lose (a layout whose write was cut short, a touched file).
  if (!reset && std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > 0 && !ec) {
    if (!is_layout_file(path)) {
      std::fprintf(stderr,
                   "%s: %s is not a silclip UI layout file; using the default layout and not saving it there "
                   "(--reset-layout replaces the file)\n",
                   program, path.c_str());
      autosave_path.clear();
      return;
    }
    std::string error;
    if (!load_from(path, &error))
      std::fprintf(stderr, "%s: %s; using the default layout (the file is replaced once you change the layout)\n",
                   program, error.c_str());
  }
  autosave_path = path;
}

bool DockSpace::load_from(const std::string& path, std::string* error) {
  if (!regular_file(path)) {
    if (error) *error = path + ": not a regular file, not a layout file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = "cannot read " + path;
    return false;
  }
  // At most 1 MiB + 1 bytes are read (a device or a huge file is refused, not swallowed).
  constexpr std::size_t kMax = kMaxLayoutBytes;
  std::string text(kMax + 1, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMax) {
    if (error) *error = path + ": larger than 1 MiB, not a layout file";
    return false;
  }
  std::string why;
  if (!deserialize(text, &why)) {
    if (error) *error = path + ": " + why;
    return false;
  }
  return true;
}

std::string DockSpace::config_path(std::string_view file) {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg != nullptr && xdg[0] == '/') return std::string(xdg) + "/silclip/" + std::string(file);
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] != '\0') return std::string(home) + "/.config/silclip/" + std::string(file);
  return {};
}

}  // namespace ui
