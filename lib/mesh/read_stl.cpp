// silclip — read_stl: binary and ASCII STL.
//
// Binary: an 80-byte header, a little-endian uint32 facet count, then 50 bytes per facet
// (normal, three vertices as float32, a 16-bit attribute). Many binary files begin their header
// with "solid", so the encoding is decided by the size first: 84 + 50 * count == file size is
// binary whatever the header says; otherwise a file that starts with "solid" is ASCII.
//
// STL shares no vertices: every facet adds its own corners (welding is a later step). Facet
// normals and attribute bytes are not kept: they are often zero or stale, and the geometry
// defines the orientation.
#include <algorithm>
#include <limits>
#include <vector>

#include "mesh/file_bytes.h"
#include "core/input_error.h"
#include "mesh/read_mesh.h"

namespace silclip {

namespace {

constexpr std::uint64_t kBinaryHeader = 84;  // 80 header bytes + the uint32 facet count
constexpr std::uint64_t kBinaryFacet = 50;   // 12 float32 + uint16 attribute

bool starts_with_solid(const std::string& bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && is_space(bytes[i])) ++i;
  if (bytes.size() - i < 5 || !equals_ignore_case(std::string_view(bytes).substr(i, 5), "solid"))
    return false;
  return bytes.size() - i == 5 || is_space(bytes[i + 5]);
}

// Control bytes (other than whitespace) early in the file: it is not text, whatever it starts with.
bool looks_binary(const std::string& bytes) {
  const std::size_t n = std::min<std::size_t>(bytes.size(), 4096);
  for (std::size_t i = 0; i < n; ++i) {
    unsigned char c = static_cast<unsigned char>(bytes[i]);
    if ((c < 0x20 && !is_space(char(c))) || c == 0x7f) return true;
  }
  return false;
}

RawMesh read_binary(const std::string& path, const std::string& bytes, std::uint64_t count) {
  const std::string where = "byte 80, the facet count";
  if (count == 0) throw_input_error(path, "no faces: the binary STL declares 0 facets", where);
  if (kBinaryHeader + kBinaryFacet * count > bytes.size())
    throw_input_error(path, "truncated: expected " + std::to_string(count) + " facets, found " +
                                std::to_string((bytes.size() - kBinaryHeader) / kBinaryFacet),
                      where, "the file ends early, or it is not an STL file");
  // The size check above bounds count by the file's length, so 3 * count fits in uint32
  // (a 4 GiB file holds fewer than 86 million facets).
  RawMesh m;
  m.positions.resize(9 * count);
  m.triangles.resize(3 * count);
  const unsigned char* p = reinterpret_cast<const unsigned char*>(bytes.data()) + kBinaryHeader;
  double* out = m.positions.data();
  for (std::uint64_t f = 0; f < count; ++f, p += kBinaryFacet) {
    for (int k = 0; k < 9; ++k) out[k] = double(load_f32(p + 12 + 4 * k, false));
    out += 9;
  }
  for (std::size_t c = 0; c < m.triangles.size(); ++c) m.triangles[c] = std::uint32_t(c);
  return m;
}

// Whitespace-separated words across lines, with the line number of the last word.
class Words {
 public:
  explicit Words(std::string_view t) : t_(t) {}
  bool next(std::string_view& out) {
    while (pos_ < t_.size() && is_space(t_[pos_])) {
      if (t_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= t_.size()) return false;
    std::size_t b = pos_;
    while (pos_ < t_.size() && !is_space(t_[pos_])) ++pos_;
    out = t_.substr(b, pos_ - b);
    return true;
  }
  // Skips to the end of the current line (a solid's name).
  void skip_line() {
    while (pos_ < t_.size() && t_[pos_] != '\n') ++pos_;
  }
  std::size_t line() const { return line_; }

 private:
  std::string_view t_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

RawMesh read_ascii(const std::string& path, const std::string& bytes, const std::string& hint) {
  Words w(bytes);
  std::string_view tok;
  std::uint64_t facet = 0;
  bool in_facet = false;
  auto fail = [&](const std::string& what) {
    std::string where = in_facet ? "facet " + std::to_string(facet) + ", " : std::string();
    throw_input_error(path, what, where + line_where(w.line()), hint);
  };
  auto word = [&](const char* what_is_next) {
    if (!w.next(tok))
      fail(std::string("truncated: the file ends where ") + what_is_next + " should be");
    return tok;
  };
  auto expect = [&](const char* keyword) {
    std::string_view t = word(keyword);
    if (!equals_ignore_case(t, keyword))
      fail(std::string("expected '") + keyword + "', found " + quoted_token(t));
  };
  auto number = [&]() {
    std::string_view t = word("a number");
    double v;
    if (!parse_double(t, v)) fail("unparsable number " + quoted_token(t));
    return v;
  };

  RawMesh m;
  m.positions.reserve(9 * (bytes.size() / 256));  // a typical facet is about 250 bytes
  m.triangles.reserve(3 * (bytes.size() / 256));
  expect("solid");
  w.skip_line();
  for (;;) {
    std::string_view t = word("'facet' or 'endsolid'");
    if (equals_ignore_case(t, "endsolid")) {
      w.skip_line();
      if (!w.next(tok)) break;
      if (!equals_ignore_case(tok, "solid")) fail("expected 'solid' or the end of the file, found " + quoted_token(tok));
      w.skip_line();
      continue;
    }
    if (!equals_ignore_case(t, "facet")) fail("expected 'facet' or 'endsolid', found " + quoted_token(t));
    in_facet = true;
    expect("normal");
    for (int k = 0; k < 3; ++k) (void)number();
    expect("outer");
    expect("loop");
    const std::size_t first = m.vertex_count();
    for (;;) {
      std::string_view v = word("'vertex' or 'endloop'");
      if (equals_ignore_case(v, "endloop")) break;
      if (!equals_ignore_case(v, "vertex")) fail("expected 'vertex' or 'endloop', found " + quoted_token(v));
      for (int k = 0; k < 3; ++k) m.positions.push_back(number());
    }
    const std::size_t n = m.vertex_count() - first;
    if (n < 3) fail("a facet with " + std::to_string(n) + " vertices, a facet needs 3");
    if (m.vertex_count() > std::numeric_limits<std::uint32_t>::max()) fail("more than 2^32-1 vertices");
    // Fan over the loop; a standard facet has exactly 3 vertices and gives one triangle.
    for (std::size_t k = 1; k + 1 < n; ++k) {
      m.triangles.push_back(std::uint32_t(first));
      m.triangles.push_back(std::uint32_t(first + k));
      m.triangles.push_back(std::uint32_t(first + k + 1));
    }
    if (n > 3) ++m.polygons_triangulated;
    expect("endfacet");
    in_facet = false;
    ++facet;
  }
  if (m.triangles.empty()) throw_input_error(path, "no faces: the solid has no facets", line_where(w.line()));
  return m;
}

}  // namespace

RawMesh read_stl(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  const bool solid = starts_with_solid(bytes);
  if (bytes.size() >= kBinaryHeader) {
    const std::uint64_t count =
        load_u32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80, false);
    const std::uint64_t expected = kBinaryHeader + kBinaryFacet * count;
    if (expected == bytes.size()) return read_binary(path, bytes, count);
    if (!solid) {
      // Not ASCII, so binary. Fewer bytes than one facet after the last one are padding;
      // more mean the count is wrong, and reading only `count` facets would silently drop some.
      if (expected < bytes.size() && bytes.size() - expected >= kBinaryFacet)
        throw_input_error(path,
                          "the facet count " + std::to_string(count) +
                              " does not match the file size: it needs " + std::to_string(expected) +
                              " bytes, the file has " + std::to_string(bytes.size()),
                          "byte 80, the facet count",
                          "the count is wrong or the file has data after its facets");
      return read_binary(path, bytes, count);
    }
    return read_ascii(path, bytes,
                      looks_binary(bytes)
                          ? "if this is a binary STL, its facet count (" + std::to_string(count) +
                                ") does not match its size (" + std::to_string(bytes.size()) + " bytes)"
                          : std::string());
  }
  if (solid) return read_ascii(path, bytes, "");
  throw_input_error(path,
                    "not an STL file: " + std::to_string(bytes.size()) +
                        " bytes is too short for binary STL (84 at least) and it does not start with 'solid'",
                    "", "check the file type or its extension");
}

}  // namespace silclip
