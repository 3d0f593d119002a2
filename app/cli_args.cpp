#include "cli_args.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "mesh/input_error.h"

namespace silclip {

std::string CliArgs::value(const std::string& name, const std::string& fallback) const {
  auto it = values.find(name);
  return it == values.end() ? fallback : it->second;
}

long long CliArgs::integer(const std::string& name, long long fallback, long long lo, long long hi) const {
  auto it = values.find(name);
  if (it == values.end()) return fallback;
  const char* s = it->second.c_str();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s, &end, 10);
  if (it->second.empty() || *end != '\0' || errno == ERANGE)
    throw InputError(name + " expects a whole number, got '" + it->second + "'");
  if (v < lo || v > hi)
    throw InputError(name + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) +
                     ", got " + it->second);
  return v;
}

double CliArgs::number(const std::string& name, double fallback, double lo, double hi) const {
  auto it = values.find(name);
  if (it == values.end()) return fallback;
  const char* s = it->second.c_str();
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (it->second.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError(name + " expects a number, got '" + it->second + "'");
  if (v < lo || v > hi) {
    char range[64];
    std::snprintf(range, sizeof range, "%g and %g", lo, hi);  // 0.1, not 0.100000
    throw InputError(name + " must be between " + range + ", got " + it->second);
  }
  return v;
}

CliArgs parse_cli_args(const std::string& command, const std::vector<std::string>& args,
                       const std::vector<OptionSpec>& spec) {
  CliArgs out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i];
    if (a == "-o") a = "--output";
    if (a.size() < 2 || a[0] != '-' || a == "-") {
      out.positional.push_back(a);
      continue;
    }
    std::string name = a, inline_value;
    bool has_inline = false;
    if (auto eq = a.find('='); eq != std::string::npos) {
      name = a.substr(0, eq);
      inline_value = a.substr(eq + 1);
      has_inline = true;
    }
    const OptionSpec* s = nullptr;
    for (const auto& o : spec)
      if (o.name == name) s = &o;
    if (!s) throw InputError("unknown option " + name + " for '" + command + "'; see silclip " + command + " --help");
    if (s->takes_value) {
      if (has_inline) {
        out.values[name] = inline_value;
      } else {
        if (i + 1 >= args.size()) throw InputError(name + " needs a value; see silclip " + command + " --help");
        out.values[name] = args[++i];
      }
    } else {
      if (has_inline) throw InputError(name + " takes no value");
      out.flags.insert(name);
    }
  }
  return out;
}

void parse_xyz(const std::string& option, const std::string& text, double out[3]) {
  std::stringstream ss(text);
  std::string part;
  int k = 0;
  while (std::getline(ss, part, ',')) {
    if (k == 3) throw InputError(option + " wants three numbers x,y,z, got '" + text + "'");
    char* end = nullptr;
    out[k] = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(out[k]))
      throw InputError(option + " wants three finite numbers x,y,z, got '" + text + "'");
    ++k;
  }
  if (k != 3) throw InputError(option + " wants three numbers x,y,z, got '" + text + "'");
}

}  // namespace silclip

namespace silclip {

void parse_size_option(const CliArgs& a, int min_side, int* w, int* h) {
  if (!a.has("--size")) return;
  int x = 0, y = 0;
  char sep = 0, extra = 0;
  if (std::sscanf(a.value("--size").c_str(), "%d%c%d%c", &x, &sep, &y, &extra) != 3 || (sep != 'x' && sep != 'X') ||
      x < min_side || y < min_side || x > 16384 || y > 16384)
    throw InputError("--size expects WxH between " + std::to_string(min_side) + "x" + std::to_string(min_side) +
                     " and 16384x16384, got '" + a.value("--size") + "'");
  *w = x;
  *h = y;
}

std::string output_file_option(const CliArgs& a, const std::string& option, const std::string& command,
                               const std::string& extension) {
  const std::string path = a.value(option);
  std::string ext = path.size() >= extension.size() ? path.substr(path.size() - extension.size()) : "";
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != extension)
    throw InputError(option + " " + path + ": " + command + " writes " + extension);
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw InputError(option + " " + path + ": no directory " + parent.string());
  if (std::filesystem::is_directory(path, ec)) throw InputError(option + " " + path + " is a folder: name a file in it");
  return path;
}

}  // namespace silclip
