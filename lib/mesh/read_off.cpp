// silclip — read_off: Geomview's OFF in its text form, with the [ST][C][N]OFF keywords.
//
//   [ST][C][N]OFF          keyword line; the counts may follow on the same line
//   V F [E]                vertex, face and (ignored) edge counts
//   x y z [nx ny nz] [r g b [a]] [s t]      V lines
//   n i0 .. i(n-1) [colour: 0, 1, 3 or 4 values, ignored]    F lines
//
// '#' starts a comment to the end of the line; blank lines are skipped. One vertex or face per
// line, so a line with too few or too many values is an error that names its line. Colours are
// 0..255 integers or 0..1 reals, decided once for the whole file (see finish_colors).
#include <algorithm>
#include <limits>
#include <vector>

#include "mesh/file_bytes.h"
#include "core/input_error.h"
#include "mesh/read_mesh.h"

namespace silclip {

namespace {

class OffLines {
 public:
  explicit OffLines(const std::string& bytes) : lc_(bytes) {}
  // The next line with something on it, its comment cut off.
  bool next(std::string_view& out) {
    std::string_view line;
    while (lc_.next(line)) {
      std::size_t hash = line.find('#');
      if (hash != std::string_view::npos) line = line.substr(0, hash);
      if (!TokenCursor(line).empty_rest()) {
        out = line;
        return true;
      }
    }
    return false;
  }
  std::size_t line() const { return lc_.line; }
  std::size_t bytes_left() const { return lc_.text.size() - std::min(lc_.pos, lc_.text.size()); }

 private:
  LineCursor lc_;
};

// Integer-looking colour tokens with a value above 1 mean the file uses 0..255 colours;
// otherwise they are 0..1 reals. One decision for the whole file, since "1 1 1" alone is
// ambiguous. A vertex without alpha (alpha_given 0) is opaque in either convention.
void finish_colors(std::vector<float>& colors, const std::vector<std::uint8_t>& alpha_given,
                   bool all_integer, double max_value) {
  const float scale = all_integer && max_value > 1.0 ? 1.0f / 255.0f : 1.0f;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    float v = colors[i] * scale;
    colors[i] = v >= 0.0f ? std::min(v, 1.0f) : 0.0f;  // NaN becomes 0
  }
  for (std::size_t i = 0; i < alpha_given.size(); ++i)
    if (!alpha_given[i]) colors[4 * i + 3] = 1.0f;
}

}  // namespace

RawMesh read_off(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  OffLines lines(bytes);
  std::string_view line, tok;
  // The record being read, named in messages; the string is built only when one is thrown.
  const char* record = nullptr;
  std::uint64_t record_index = 0;
  auto fail = [&](const std::string& what, const std::string& hint = {}) {
    std::string where = record ? record + (" " + std::to_string(record_index)) + ", " : std::string();
    throw_input_error(path, what, where + line_where(lines.line()), hint);
  };

  // Keyword.
  if (!lines.next(line)) throw_input_error(path, "no OFF keyword: the file holds only comments or blanks", "");
  TokenCursor head(line);
  head.next(tok);
  bool has_st = false, has_color = false, has_normal = false;
  {
    std::string_view k = tok;
    auto take = [&k](std::string_view prefix) {
      if (k.substr(0, prefix.size()) != prefix) return false;
      k.remove_prefix(prefix.size());
      return true;
    };
    has_st = take("ST");  // Geomview's order of prefixes: ST, C, N
    has_color = take("C");
    has_normal = take("N");
    if (k.size() > 3 && (k[0] == '4' || k[0] == 'n') && k.substr(k.size() - 3) == "OFF")
      fail("the " + quoted_token(tok) + " variant (4D or n-dimensional vertices) is not supported",
           "write 3D vertices with the keyword OFF");
    if (k != "OFF") {
      double number;
      fail("not an OFF file: the first word is " + quoted_token(tok) + ", expected OFF, COFF or NOFF",
           parse_double(tok, number) ? "add a first line 'OFF' before the counts"
                                     : "check the file type or its extension");
    }
  }

  // Counts, on the keyword line or the next one.
  TokenCursor counts = head;
  if (counts.empty_rest()) {
    if (!lines.next(line)) fail("truncated: no vertex and face counts after the keyword");
    counts = TokenCursor(line);
  }
  std::uint64_t nv = 0, nf = 0, ne = 0;
  {
    std::string_view a, b, c, extra;
    counts.next(a);
    if (a == "BINARY")
      fail("binary OFF is not supported", "convert it to text OFF, PLY or STL");
    if (!counts.next(b)) fail("the count line needs the vertex and face counts 'V F [E]'");
    bool has_e = counts.next(c);
    if (counts.next(extra)) fail("too many values on the count line, expected 'V F [E]'");
    if (!parse_uint64(a, nv)) fail("vertex count " + quoted_token(a) + " is not a non-negative integer");
    if (!parse_uint64(b, nf)) fail("face count " + quoted_token(b) + " is not a non-negative integer");
    if (has_e && !parse_uint64(c, ne)) fail("edge count " + quoted_token(c) + " is not a non-negative integer");
  }
  const std::string count_where = line_where(lines.line());
  if (nf == 0)
    throw_input_error(path, "no faces: the face count is 0", count_where,
                      "silclip needs a surface mesh, not a point cloud");
  // A vertex line is at least "0 0 0\n" (6 bytes), a face line at least "0\n" (2 bytes), so
  // counts that pass this need no more memory than a small multiple of the file's length. The
  // reservation of triangles counts faces of at least "3 0 1 2\n" (8 bytes), the smallest valid.
  // One byte of slack: the last line may lack its newline.
  const std::uint64_t left = lines.bytes_left() + 1;
  if (nv > left / 6)
    throw_input_error(path, "truncated: expected " + std::to_string(nv) + " vertices, found at most " +
                                std::to_string(left / 6) + " in the " + std::to_string(left - 1) +
                                " bytes after the counts",
                      count_where, "the counts do not match the file");
  if (nf > (left - 6 * nv) / 2)
    throw_input_error(path, "truncated: expected " + std::to_string(nf) + " faces, found at most " +
                                std::to_string((left - 6 * nv) / 2) + " in the bytes after the vertices",
                      count_where, "the counts do not match the file");
  if (nv > std::numeric_limits<std::uint32_t>::max())
    throw_input_error(path, "more than 2^32-1 vertices", count_where);

  RawMesh m;
  m.positions.resize(3 * nv);
  if (has_color) m.colors.resize(4 * nv);
  std::vector<std::uint8_t> alpha_given(has_color ? nv : 0);
  std::vector<float> vertex_normals(has_normal ? 3 * nv : 0);
  std::vector<float> vertex_uvs(has_st ? 2 * nv : 0);
  m.triangles.reserve(3 * std::min(nf, left / 8));

  // Vertices.
  const std::size_t base = 3 + (has_normal ? 3 : 0) + (has_st ? 2 : 0);
  bool colors_all_integer = true;
  double color_max = 0.0;
  for (std::uint64_t i = 0; i < nv; ++i) {
    record = nullptr;
    if (!lines.next(line))
      fail("truncated: expected " + std::to_string(nv) + " vertices, found " + std::to_string(i),
           "the file ends early");
    record = "vertex";
    record_index = i;
    double val[3 + 3 + 4 + 2 + 1];
    std::size_t n = 0;
    TokenCursor tc(line);
    std::int64_t as_int;
    bool integer_tokens[13] = {};
    while (tc.next(tok)) {
      if (n == 13) break;
      if (!parse_double(tok, val[n])) fail("unparsable number " + quoted_token(tok));
      integer_tokens[n] = parse_int64(tok, as_int);
      ++n;
    }
    std::size_t ncolor = 0;
    bool ok = n == base;
    if (has_color) {
      ncolor = n >= base ? n - base : 0;
      ok = ncolor == 3 || ncolor == 4;
    }
    if (!ok) {
      std::string expected = std::to_string(base) + (has_color ? " plus 3 or 4 colour" : "");
      fail("a vertex line with " + (n == 13 ? std::string("too many") : std::to_string(n)) +
               " values, expected " + expected,
           !has_color && (n == base + 3 || n == base + 4)
               ? "if the extra values are colours, the keyword should be COFF"
               : "");
    }
    std::copy_n(val, 3, &m.positions[3 * i]);
    std::size_t k = 3;
    if (has_normal) {
      for (int j = 0; j < 3; ++j) vertex_normals[3 * i + j] = float(val[k + j]);
      k += 3;
    }
    if (has_color) {
      float* c = &m.colors[4 * i];
      alpha_given[i] = ncolor == 4;
      for (std::size_t j = 0; j < ncolor; ++j) {
        c[j] = float(val[k + j]);
        colors_all_integer = colors_all_integer && integer_tokens[k + j];
        color_max = std::max(color_max, val[k + j]);
      }
      k += ncolor;
    }
    if (has_st) {
      vertex_uvs[2 * i] = float(val[k]);
      vertex_uvs[2 * i + 1] = float(val[k + 1]);
    }
  }
  if (has_color) finish_colors(m.colors, alpha_given, colors_all_integer, color_max);

  // Faces.
  for (std::uint64_t f = 0; f < nf; ++f) {
    record = nullptr;
    if (!lines.next(line))
      fail("truncated: expected " + std::to_string(nf) + " faces, found " + std::to_string(f),
           "the file ends early");
    record = "face";
    record_index = f;
    TokenCursor tc(line);
    tc.next(tok);
    std::int64_t n;
    if (!parse_int64(tok, n)) fail("unparsable corner count " + quoted_token(tok));
    if (n < 3)
      fail("a face with " + std::to_string(n) + " corners", "every face needs at least 3 corners");
    std::uint32_t first = 0, prev = 0;
    for (std::int64_t k = 0; k < n; ++k) {
      if (!tc.next(tok))
        fail("the face declares " + std::to_string(n) + " corners but its line has " + std::to_string(k) +
                 " indices");
      std::int64_t idx;
      if (!parse_int64(tok, idx)) fail("unparsable vertex index " + quoted_token(tok));
      if (idx < 0) fail("negative vertex index " + std::to_string(idx));
      if (std::uint64_t(idx) >= nv)
        fail("vertex index " + std::to_string(idx) + " out of range: the file has " + std::to_string(nv) +
             (nv == 1 ? " vertex" : " vertices") + ", numbered from 0");
      const std::uint32_t v = std::uint32_t(idx);
      // Fan (v0, v(k-1), vk): keeps the polygon's orientation.
      if (k == 0) first = v;
      if (k >= 2) {
        m.triangles.push_back(first);
        m.triangles.push_back(prev);
        m.triangles.push_back(v);
      }
      prev = v;
    }
    if (n > 3) ++m.polygons_triangulated;
    // An optional face colour: a colour-map index, or r g b [a]. Checked, not kept.
    int trailing = 0;
    double ignored;
    while (tc.next(tok)) {
      if (!parse_double(tok, ignored)) fail("unparsable number " + quoted_token(tok));
      if (++trailing > 4)
        fail("more values after the face's indices than a colour has",
             "check the corner count at the start of the line");
    }
  }
  record = nullptr;
  if (lines.next(line))
    fail("data after the last face: the counts declare " + std::to_string(nf) + (nf == 1 ? " face" : " faces"),
         "the counts do not match the file");

  const std::size_t corners = m.triangles.size();
  if (has_normal) {
    m.corner_normals.resize(3 * corners);
    for (std::size_t c = 0; c < corners; ++c)
      std::copy_n(&vertex_normals[3 * std::size_t(m.triangles[c])], 3, &m.corner_normals[3 * c]);
  }
  if (has_st) {
    m.corner_texcoords.resize(2 * corners);
    for (std::size_t c = 0; c < corners; ++c)
      std::copy_n(&vertex_uvs[2 * std::size_t(m.triangles[c])], 2, &m.corner_texcoords[2 * c]);
  }
  return m;
}

}  // namespace silclip
