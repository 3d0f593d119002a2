// silclip — what the mesh readers share: the whole file in memory, one-line errors, strict
// number parsing, a line cursor and endian-explicit loads.
//
// Every reader reads its file once with read_file_bytes and then only walks the bytes, so a
// count declared in a header can always be compared with the bytes that really follow it before
// anything is allocated from that count.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace silclip {

// The longest file a reader accepts. Larger files are refused before they are read.
constexpr std::uint64_t kMaxMeshFileBytes = std::uint64_t(4) << 30;  // 4 GiB

// The whole file, through core/bounded_file.h (regular files only, checked before any byte is
// read). Throws InputError for a missing or unreadable file, a folder, a FIFO or device, a file
// over kMaxMeshFileBytes and an empty file.
std::string read_file_bytes(const std::string& path);

// Throws InputError("<path>: <what> (<where>); <hint>"); where and hint are left out when empty.
// Control characters in any part become spaces, so the message is always one line.
[[noreturn]] void throw_input_error(const std::string& path, const std::string& what,
                                    const std::string& where, const std::string& hint = {});

// A token from the file, fit to quote in an error message: non-printable bytes become '?',
// long tokens are cut to 32 characters.
std::string quoted_token(std::string_view token);

// "line 12"
std::string line_where(std::size_t line);

// Strict parsing: the whole token must be the number, an optional leading '+' is allowed.
// parse_double accepts decimal and exponent forms, inf and nan; a finite literal too large for
// a double gives +-inf (the validator reports non-finite coordinates with their vertex number).
bool parse_double(std::string_view token, double& out);
bool parse_int64(std::string_view token, std::int64_t& out);
bool parse_uint64(std::string_view token, std::uint64_t& out);

// Case-insensitive ASCII comparison.
bool equals_ignore_case(std::string_view a, std::string_view b);

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// Splits text into lines at '\n'; a '\r' before it is dropped. Line numbers start at 1.
struct LineCursor {
  std::string_view text;
  std::size_t pos = 0;   // offset of the next line's first byte
  std::size_t line = 0;  // number of the line last returned

  explicit LineCursor(std::string_view t, std::size_t start = 0) : text(t), pos(start) {}
  bool at_end() const { return pos >= text.size(); }
  bool next(std::string_view& out) {
    if (pos >= text.size()) return false;
    const char* begin = text.data() + pos;
    const void* nl = std::memchr(begin, '\n', text.size() - pos);
    std::size_t len = nl ? std::size_t(static_cast<const char*>(nl) - begin) : text.size() - pos;
    pos += len + (nl ? 1 : 0);
    if (len > 0 && begin[len - 1] == '\r') --len;
    out = std::string_view(begin, len);
    ++line;
    return true;
  }
};

// Whitespace-separated tokens of one line.
struct TokenCursor {
  std::string_view s;
  std::size_t pos = 0;

  explicit TokenCursor(std::string_view line) : s(line) {}
  bool next(std::string_view& out) {
    while (pos < s.size() && is_space(s[pos])) ++pos;
    if (pos >= s.size()) return false;
    std::size_t b = pos;
    while (pos < s.size() && !is_space(s[pos])) ++pos;
    out = s.substr(b, pos - b);
    return true;
  }
  bool empty_rest() {
    while (pos < s.size() && is_space(s[pos])) ++pos;
    return pos >= s.size();
  }
  std::string_view rest() {
    empty_rest();
    return s.substr(pos);
  }
};

// Loads of unaligned values with an explicit byte order, independent of the host's.
inline std::uint16_t load_u16(const unsigned char* p, bool big_endian) {
  return big_endian ? std::uint16_t(p[0] << 8 | p[1]) : std::uint16_t(p[1] << 8 | p[0]);
}
inline std::uint32_t load_u32(const unsigned char* p, bool big_endian) {
  if (big_endian)
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
  return std::uint32_t(p[3]) << 24 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[1]) << 8 | p[0];
}
inline std::uint64_t load_u64(const unsigned char* p, bool big_endian) {
  std::uint64_t hi = load_u32(p + (big_endian ? 0 : 4), big_endian);
  std::uint64_t lo = load_u32(p + (big_endian ? 4 : 0), big_endian);
  return hi << 32 | lo;
}
inline float load_f32(const unsigned char* p, bool big_endian) {
  std::uint32_t u = load_u32(p, big_endian);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
inline double load_f64(const unsigned char* p, bool big_endian) {
  std::uint64_t u = load_u64(p, big_endian);
  double d;
  std::memcpy(&d, &u, 8);
  return d;
}

}  // namespace silclip
