// silclip — whole-file reading, one-line errors and strict numbers for the mesh readers.
#include "mesh/file_bytes.h"

#include <charconv>
#include <limits>
#include <system_error>

#include "core/bounded_file.h"
#include "core/input_error.h"

namespace silclip {

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return s;
}

// Drops the optional '+' of a number; a second sign after it is left for the parser to refuse.
std::string_view without_plus(std::string_view t) {
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
  return t;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// For a finite literal that from_chars called out of range: true when it is too large (the
// result is +-inf), false when it is too small (the result is 0). The decimal exponent of the
// first non-zero digit decides.
bool literal_overflows(std::string_view t) {
  std::size_t i = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  long long lead = 0;  // decimal exponent of the first non-zero digit, +1
  bool seen_nonzero = false, after_point = false;
  for (; i < t.size(); ++i) {
    char c = t[i];
    if (c == '.') {
      after_point = true;
    } else if (is_digit(c)) {
      if (!seen_nonzero) {
        if (c != '0') {
          seen_nonzero = true;
          if (!after_point) lead = 1;
        } else if (after_point) {
          --lead;
        }
      } else if (!after_point) {
        ++lead;
      }
    } else {
      break;
    }
  }
  long long exp = 0;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    bool neg = false;
    if (i < t.size() && (t[i] == '-' || t[i] == '+')) neg = t[i++] == '-';
    for (; i < t.size() && is_digit(t[i]); ++i)
      if (exp < 100000) exp = exp * 10 + (t[i] - '0');
    if (neg) exp = -exp;
  }
  return lead + exp > 0;
}

}  // namespace

void throw_input_error(const std::string& path, const std::string& what, const std::string& where,
                       const std::string& hint) {
  std::string msg = path + ": " + what;
  if (!where.empty()) msg += " (" + where + ")";
  if (!hint.empty()) msg += "; " + hint;
  throw InputError(one_line(std::move(msg)));
}

std::string quoted_token(std::string_view token) {
  constexpr std::size_t kMax = 32;
  std::string s = "'";
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    unsigned char c = static_cast<unsigned char>(token[i]);
    s += (c >= 0x20 && c < 0x7f) ? char(c) : '?';
  }
  if (token.size() > kMax) s += "...";
  return s + "'";
}

std::string line_where(std::size_t line) { return "line " + std::to_string(line); }

std::string read_file_bytes(const std::string& path) {
  return read_regular_file(path, FileRole{"mesh file", kMaxMeshFileBytes});
}

bool parse_double(std::string_view token, double& out) {
  std::string_view t = without_plus(token);
  if (t.empty()) return false;
  const char* end = t.data() + t.size();
  auto r = std::from_chars(t.data(), end, out, std::chars_format::general);
  if (r.ptr != end) return false;
  if (r.ec == std::errc::result_out_of_range) {
    double mag = literal_overflows(t) ? std::numeric_limits<double>::infinity() : 0.0;
    out = t[0] == '-' ? -mag : mag;
    return true;
  }
  return r.ec == std::errc();
}

bool parse_int64(std::string_view token, std::int64_t& out) {
  std::string_view t = without_plus(token);
  if (t.empty()) return false;
  const char* end = t.data() + t.size();
  auto r = std::from_chars(t.data(), end, out, 10);
  return r.ec == std::errc() && r.ptr == end;
}

bool parse_uint64(std::string_view token, std::uint64_t& out) {
  std::string_view t = without_plus(token);
  if (t.empty() || t[0] == '-') return false;
  const char* end = t.data() + t.size();
  auto r = std::from_chars(t.data(), end, out, 10);
  return r.ec == std::errc() && r.ptr == end;
}

bool equals_ignore_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = char(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = char(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

}  // namespace silclip
