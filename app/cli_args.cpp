#include "cli_args.h"

#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "core/input_error.h"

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
    const bool short_o = a == "-o";
    if (short_o) a = "--output";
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
    if (!s)
      throw InputError("unknown option " + (short_o ? std::string("-o") : name) + " for '" + command + "'; see silclip " +
                       command + " --help");
    if (s->takes_value) {
      if (has_inline) {
        out.values[name] = inline_value;
      } else {
        if (i + 1 >= args.size())
          throw InputError((short_o ? std::string("-o") : name) + " needs a value; see silclip " + command + " --help");
        out.values[name] = args[++i];
      }
    } else {
      if (has_inline) throw InputError(name + " takes no value");
      out.flags.insert(name);
    }
  }
  return out;
}

CliArgs parse_model_args(const std::string& command, const std::vector<std::string>& args,
                         const std::vector<OptionSpec>& spec, const std::string& what) {
  CliArgs out = parse_cli_args(command, args, spec);
  if (out.positional.size() != 1)
    throw InputError(command + " needs exactly one " + what + "; see silclip " + command + " --help");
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
  const std::string text = a.value("--size");
  // Each side's digits are range-checked as a number before it becomes an int (sscanf's %d on
  // a number beyond int is undefined behaviour).
  auto side = [](const std::string& t, long long& out) {
    if (t.empty() || t.size() > 9) return false;
    out = 0;
    for (char c : t) {
      if (c < '0' || c > '9') return false;
      out = out * 10 + (c - '0');
    }
    return true;
  };
  const std::size_t x_at = text.find_first_of("xX");
  long long x = 0, y = 0;
  if (x_at == std::string::npos || !side(text.substr(0, x_at), x) || !side(text.substr(x_at + 1), y) ||
      x < min_side || y < min_side || x > 16384 || y > 16384)
    throw InputError("--size expects WxH between " + std::to_string(min_side) + "x" + std::to_string(min_side) +
                     " and 16384x16384, got '" + text + "'");
  *w = static_cast<int>(x);
  *h = static_cast<int>(y);
}

namespace {
std::string shown(const std::string& option) { return option == "--output" ? "-o" : option; }
}  // namespace

void check_output_path(const std::string& option, const std::string& path) {
  const std::string o = shown(option);
  if (path.empty()) throw InputError(o + " needs a file name");
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw InputError(o + " " + path + ": folder " + parent.string() + " does not exist");
  if (std::filesystem::is_directory(path, ec)) throw InputError(o + " " + path + " is a folder: name a file in it");
  check_folder_takes_files(o + " " + path, parent.empty() ? std::string(".") : parent.string());
}

void check_folder_takes_files(const std::string& what, const std::string& folder) {
  // A folder that exists may still refuse new files (permissions, a read-only or special file
  // system, where access() says yes to root): a probe file says so now, with the reason. A name
  // already taken (a probe left by a killed run, a reused pid) is skipped, not a refusal.
  for (unsigned k = 0;; ++k) {
    const std::string probe =
        (std::filesystem::path(folder) / (".tmp-probe-" + std::to_string(::getpid()) + "-" + std::to_string(k))).string();
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd >= 0) {
      ::close(fd);
      ::unlink(probe.c_str());
      return;
    }
    const int err = errno;
    if (err == EEXIST && k < 64) continue;
    throw InputError(what + ": cannot write in " + folder + " (" + std::strerror(err) + ")");
  }
}

std::string output_file_option(const CliArgs& a, const std::string& option, const std::vector<std::string>& extensions,
                               const std::string& wrong_extension) {
  const std::string path = a.value(option);
  if (path.empty()) throw InputError(shown(option) + " needs a file name");
  bool known = false;
  for (const std::string& e : extensions) {
    std::string ext = path.size() >= e.size() ? path.substr(path.size() - e.size()) : "";
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    known |= ext == e;
  }
  if (!known) throw InputError(shown(option) + " " + path + ": " + wrong_extension);
  check_output_path(option, path);
  return path;
}

}  // namespace silclip
