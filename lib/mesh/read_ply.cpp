// silclip — read_ply: PLY (Turk 1994) in ascii, binary_little_endian and binary_big_endian.
//
// The header is parsed first into elements and typed properties. Before anything is allocated
// from a declared count, the smallest body those counts can have is compared with the bytes
// that follow the header, so a header that lies about its counts is an error, not an
// allocation. The body is then read once, element by element, by one loop shared by the ascii
// and binary encodings (a "source" gives typed values and knows where it is for messages).
//
// Kept: vertex x y z (any numeric type), red green blue [alpha] (integer types scaled to [0,1]),
// nx ny nz and u v / s t / texture_u texture_v (per vertex, expanded per corner), face
// vertex_indices or vertex_index (fanned into triangles), MeshLab's per-face texcoord list and
// its "comment TextureFile". Everything else is read past, checked but unused.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <unordered_set>
#include <vector>

#include "mesh/file_bytes.h"
#include "core/input_error.h"
#include "mesh/read_mesh.h"

namespace silclip {

namespace {

enum class PlyType : std::uint8_t { i8, u8, i16, u16, i32, u32, f32, f64 };

bool ply_type_from_name(std::string_view n, PlyType& t) {
  struct Name { const char* name; PlyType type; };
  static const Name kNames[] = {
      {"char", PlyType::i8},    {"int8", PlyType::i8},     {"uchar", PlyType::u8},
      {"uint8", PlyType::u8},   {"short", PlyType::i16},   {"int16", PlyType::i16},
      {"ushort", PlyType::u16}, {"uint16", PlyType::u16},  {"int", PlyType::i32},
      {"int32", PlyType::i32},  {"uint", PlyType::u32},    {"uint32", PlyType::u32},
      {"float", PlyType::f32},  {"float32", PlyType::f32}, {"double", PlyType::f64},
      {"float64", PlyType::f64}};
  for (const Name& k : kNames)
    if (n == k.name) {
      t = k.type;
      return true;
    }
  return false;
}

std::size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::i8: case PlyType::u8: return 1;
    case PlyType::i16: case PlyType::u16: return 2;
    case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
    case PlyType::f64: return 8;
  }
  return 1;
}

bool is_integer(PlyType t) { return t != PlyType::f32 && t != PlyType::f64; }

// The range of an integer type, for checking ascii values against their declared type.
void integer_range(PlyType t, std::int64_t& lo, std::int64_t& hi) {
  switch (t) {
    case PlyType::i8: lo = -128; hi = 127; return;
    case PlyType::u8: lo = 0; hi = 255; return;
    case PlyType::i16: lo = -32768; hi = 32767; return;
    case PlyType::u16: lo = 0; hi = 65535; return;
    case PlyType::i32: lo = std::numeric_limits<std::int32_t>::min(); hi = std::numeric_limits<std::int32_t>::max(); return;
    case PlyType::u32: lo = 0; hi = std::numeric_limits<std::uint32_t>::max(); return;
    default: lo = std::numeric_limits<std::int64_t>::min(); hi = std::numeric_limits<std::int64_t>::max(); return;
  }
}

// What a property becomes in the mesh.
enum Slot : std::uint8_t {
  kSkip, kX, kY, kZ, kNx, kNy, kNz, kRed, kGreen, kBlue, kAlpha, kU, kV,  // vertex
  kIndices, kFaceUv,                                                    // face
  kSlotCount
};

Slot vertex_slot(std::string_view n) {
  struct Name { const char* name; Slot slot; };
  static const Name kNames[] = {
      {"x", kX},           {"y", kY},           {"z", kZ},
      {"nx", kNx},         {"ny", kNy},         {"nz", kNz},
      {"red", kRed},       {"green", kGreen},   {"blue", kBlue},   {"alpha", kAlpha},
      {"diffuse_red", kRed}, {"diffuse_green", kGreen}, {"diffuse_blue", kBlue},
      {"u", kU},           {"v", kV},           {"s", kU},         {"t", kV},
      {"texture_u", kU},   {"texture_v", kV},   {"texture_s", kU}, {"texture_t", kV}};
  for (const Name& k : kNames)
    if (n == k.name) return k.slot;
  return kSkip;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::f32;        // the value type; for a list, the type of its items
  PlyType count_type = PlyType::u8;   // lists only
  bool is_list = false;
  Slot slot = kSkip;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
  std::size_t line = 0;  // its header line
};

struct PlyHeader {
  enum Format { kNone, kAscii, kBinaryLE, kBinaryBE } format = kNone;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;
  std::size_t body_first_line = 0;  // line number of the body's first line (ascii)
  std::string texture_file;
};

// "1 face", "8 vertices", "2 'edge' elements"
std::string count_phrase(std::uint64_t n, const std::string& element) {
  std::string noun = element == "vertex" ? (n == 1 ? "vertex" : "vertices")
                     : element == "face" ? (n == 1 ? "face" : "faces")
                                         : "'" + element + (n == 1 ? "' element" : "' elements");
  return std::to_string(n) + " " + noun;
}

PlyHeader parse_header(const std::string& path, const std::string& bytes) {
  PlyHeader h;
  LineCursor lc(bytes);
  std::string_view line, tok;
  {
    lc.next(line);
    TokenCursor tc(line);
    if (!tc.next(tok) || tok != "ply" || !tc.empty_rest())
      throw_input_error(path, "not a PLY file: the first line is not 'ply'", line_where(1),
                        "check the file type or its extension");
  }
  auto fail = [&](const std::string& what, const std::string& hint = {}) {
    throw_input_error(path, what, "header " + line_where(lc.line), hint);
  };
  bool ended = false;
  std::unordered_set<std::string> element_names;
  while (lc.next(line)) {
    TokenCursor tc(line);
    if (!tc.next(tok)) continue;  // blank header line
    if (tok == "end_header") {
      if (!tc.empty_rest()) fail("unexpected text after end_header");
      ended = true;
      break;
    }
    if (tok == "comment") {
      std::string_view key;
      if (tc.next(key) && equals_ignore_case(key, "TextureFile")) h.texture_file = std::string(tc.rest());
      continue;
    }
    if (tok == "obj_info") continue;
    if (tok == "format") {
      if (h.format != PlyHeader::kNone) fail("a second format line");
      std::string_view fmt, version;
      if (!tc.next(fmt) || !tc.next(version) || !tc.empty_rest())
        fail("malformed format line, expected 'format <encoding> 1.0'");
      if (fmt == "ascii") h.format = PlyHeader::kAscii;
      else if (fmt == "binary_little_endian") h.format = PlyHeader::kBinaryLE;
      else if (fmt == "binary_big_endian") h.format = PlyHeader::kBinaryBE;
      else
        fail("unknown format " + quoted_token(fmt),
             "expected ascii, binary_little_endian or binary_big_endian");
      double v = 0;
      if (!parse_double(version, v) || v != 1.0)
        fail("unsupported PLY version " + quoted_token(version) + ", expected 1.0");
      continue;
    }
    if (tok == "element") {
      std::string_view name, count;
      if (!tc.next(name) || !tc.next(count) || !tc.empty_rest())
        fail("malformed element line, expected 'element <name> <count>'");
      PlyElement e;
      e.name = std::string(name);
      e.line = lc.line;
      if (!parse_uint64(count, e.count))
        fail("element count " + quoted_token(count) + " is not a non-negative integer");
      // A set, not a scan of the elements so far: a header of 200,000 elements stays linear.
      if (!element_names.insert(e.name).second) fail("a second element " + quoted_token(name));
      h.elements.push_back(std::move(e));
      continue;
    }
    if (tok == "property") {
      if (h.elements.empty()) fail("property before any element");
      PlyProperty p;
      std::string_view t1, t2, name;
      if (!tc.next(t1)) fail("malformed property line");
      if (t1 == "list") {
        p.is_list = true;
        if (!tc.next(t2) || !tc.next(tok) || !tc.next(name) || !tc.empty_rest())
          fail("malformed list property, expected 'property list <count type> <item type> <name>'");
        if (!ply_type_from_name(t2, p.count_type)) fail("unknown property type " + quoted_token(t2));
        if (!is_integer(p.count_type))
          fail("list count type " + quoted_token(t2) + " is not an integer type");
        if (!ply_type_from_name(tok, p.type)) fail("unknown property type " + quoted_token(tok));
      } else {
        if (!tc.next(name) || !tc.empty_rest())
          fail("malformed property line, expected 'property <type> <name>'");
        if (!ply_type_from_name(t1, p.type)) fail("unknown property type " + quoted_token(t1));
      }
      p.name = std::string(name);
      h.elements.back().props.push_back(std::move(p));
      continue;
    }
    fail("unknown header keyword " + quoted_token(tok),
         "expected format, element, property, comment, obj_info or end_header");
  }
  if (!ended)
    throw_input_error(path, "no end_header line", "header " + line_where(lc.line),
                      "the header is cut off or this is not a PLY file");
  if (h.format == PlyHeader::kNone) throw_input_error(path, "no format line in the header", "");
  h.body_offset = lc.pos;
  h.body_first_line = lc.line + 1;
  return h;
}

// Marks the properties that become mesh data. Sets element indices (or -1) and which optional
// attributes the vertex element carries.
struct PlyLayout {
  int vertex = -1, face = -1;
  bool colors = false, alpha = false, normals = false, uvs = false, face_uvs = false;
  PlyType slot_type[kSlotCount] = {};
};

PlyLayout assign_slots(const std::string& path, PlyHeader& h) {
  PlyLayout L;
  for (std::size_t i = 0; i < h.elements.size(); ++i) {
    if (h.elements[i].name == "vertex") L.vertex = int(i);
    if (h.elements[i].name == "face") L.face = int(i);
  }
  if (L.vertex < 0) throw_input_error(path, "no vertex element in the header", "");
  if (L.face < 0)
    throw_input_error(path, "no faces: the header has no face element", "",
                      "silclip needs a surface mesh, not a point cloud");

  bool seen[kSlotCount] = {};
  auto take = [&](PlyElement& e, PlyProperty& p, Slot s, bool want_list) {
    std::string where = "header " + line_where(e.line) + ", element " + e.name;
    if (seen[s]) throw_input_error(path, "a second property for " + quoted_token(p.name), where);
    if (p.is_list != want_list)
      throw_input_error(path, "property " + quoted_token(p.name) +
                                  (want_list ? " must be a list" : " must not be a list"),
                        where);
    seen[s] = true;
    p.slot = s;
    L.slot_type[s] = p.type;
  };
  PlyElement& ve = h.elements[std::size_t(L.vertex)];
  for (PlyProperty& p : ve.props) {
    Slot s = vertex_slot(p.name);
    if (s != kSkip) take(ve, p, s, false);
  }
  if (!seen[kX] || !seen[kY] || !seen[kZ])
    throw_input_error(path, "the vertex element lacks one of the properties x, y, z",
                      "header " + line_where(ve.line));
  L.colors = seen[kRed] && seen[kGreen] && seen[kBlue];
  L.alpha = seen[kAlpha];
  L.normals = seen[kNx] && seen[kNy] && seen[kNz];
  L.uvs = seen[kU] && seen[kV];

  PlyElement& fe = h.elements[std::size_t(L.face)];
  for (PlyProperty& p : fe.props) {
    if (p.name == "vertex_indices" || p.name == "vertex_index") {
      take(fe, p, kIndices, true);
      if (!is_integer(p.type))
        throw_input_error(path, "vertex indices of type float", "header " + line_where(fe.line),
                          "indices must have an integer type");
    } else if (p.name == "texcoord" && p.is_list) {
      take(fe, p, kFaceUv, true);
    }
  }
  if (!seen[kIndices])
    throw_input_error(path, "the face element has no vertex_indices list",
                      "header " + line_where(fe.line));
  L.face_uvs = seen[kFaceUv];
  L.uvs = L.uvs && !L.face_uvs;  // MeshLab's per-corner texcoords win over per-vertex ones
  return L;
}

// The fewest body bytes a record of e can take. Binary: a list holds at least its count; with
// `full_faces`, the index list of a face holds at least 3 items (a smaller face is an error, but
// one reported at its own element, so that bound only sizes reservations). Ascii: every value is
// at least one character and one separator (a space or the newline).
std::uint64_t min_record_bytes(const PlyElement& e, bool ascii, bool full_faces) {
  std::uint64_t n = 0;
  for (const PlyProperty& p : e.props) {
    std::uint64_t items = full_faces && p.slot == kIndices ? 3 : 0;
    if (ascii) n += 2 * (p.is_list ? 1 + items : 1);
    else n += p.is_list ? type_size(p.count_type) + items * type_size(p.type) : type_size(p.type);
  }
  return n;
}

// Refuses counts the body cannot hold. After this, count * (any per-record size) allocations
// are bounded by the file's own length.
void check_counts_against(const std::string& path, const PlyHeader& h, std::uint64_t body_bytes) {
  const bool ascii = h.format == PlyHeader::kAscii;
  std::uint64_t left = body_bytes + (ascii ? 1 : 0);  // the last ascii line may lack its newline
  for (const PlyElement& e : h.elements) {
    if (e.count == 0) continue;
    std::uint64_t rec = min_record_bytes(e, ascii, false);
    std::string where = "header " + line_where(e.line);
    if (rec == 0)
      throw_input_error(path, "element " + quoted_token(e.name) + " declares " +
                                  std::to_string(e.count) + " records but has no properties",
                        where);
    if (e.count > left / rec)
      throw_input_error(path, "truncated: expected " + count_phrase(e.count, e.name) +
                                  ", found at most " + std::to_string(left / rec) + " in the " +
                                  std::to_string(body_bytes) + " bytes after the header",
                        where, "the header's counts do not match the body");
    left -= e.count * rec;
  }
}

// Ascii body: one record per line, blank lines skipped, every token parsed strictly and checked
// against its declared type.
class AsciiSource {
 public:
  AsciiSource(const std::string& path, std::string_view body, std::size_t first_line)
      : path_(path), lines_(body), tokens_({}) {
    lines_.line = first_line - 1;
  }
  void begin(const PlyElement& e, std::uint64_t index) {
    element_ = &e;
    index_ = index;
    std::string_view line;
    while (lines_.next(line)) {
      tokens_ = TokenCursor(line);
      if (!tokens_.empty_rest()) return;
    }
    throw_input_error(path_, "truncated: expected " + count_phrase(e.count, e.name) +
                                 ", found " + std::to_string(index),
                      line_where(lines_.line), "the file ends early");
  }
  bool skip_element(const PlyElement&) { return false; }
  double real(PlyType t) {
    std::string_view tok = token();
    if (is_integer(t)) return double(integer_token(tok, t));
    double v;
    if (!parse_double(tok, v)) fail("unparsable number " + quoted_token(tok));
    return v;
  }
  std::int64_t integer(PlyType t) { return integer_token(token(), t); }
  void skip(PlyType t) { (void)real(t); }
  // A list's items are tokens of its own line, so a long count runs out of tokens, not memory.
  void need_list(std::int64_t, PlyType) {}
  void skip_list(std::int64_t n, PlyType t) {
    for (std::int64_t k = 0; k < n; ++k) skip(t);
  }
  void end() {
    if (!tokens_.empty_rest())
      fail("more values on the line than the header declares: " + quoted_token(tokens_.rest()));
  }
  void finish() {
    std::string_view line;
    while (lines_.next(line))
      if (!TokenCursor(line).empty_rest())
        throw_input_error(path_, "data after the last element", line_where(lines_.line),
                          "the header's counts do not match the body");
  }
  [[noreturn]] void fail(const std::string& what, const std::string& hint = {}) {
    throw_input_error(path_, what,
                      element_->name + " " + std::to_string(index_) + ", " + line_where(lines_.line),
                      hint);
  }

 private:
  std::string_view token() {
    std::string_view tok;
    if (!tokens_.next(tok))
      fail("the line ends early: fewer values than the header declares for a " + element_->name);
    return tok;
  }
  std::int64_t integer_token(std::string_view tok, PlyType t) {
    std::int64_t v, lo, hi;
    if (!parse_int64(tok, v)) fail("unparsable integer " + quoted_token(tok));
    integer_range(t, lo, hi);
    if (v < lo || v > hi) fail("value " + std::to_string(v) + " does not fit its declared type");
    return v;
  }

  const std::string& path_;
  LineCursor lines_;
  TokenCursor tokens_;
  const PlyElement* element_ = nullptr;
  std::uint64_t index_ = 0;
};

// Binary body: values are loaded in the file's byte order; every load is bounds-checked, so a
// list count larger than the rest of the file is a truncation error, not an overrun.
class BinarySource {
 public:
  BinarySource(const std::string& path, const std::string& bytes, std::size_t offset, bool big)
      : path_(path),
        base_(reinterpret_cast<const unsigned char*>(bytes.data())),
        p_(base_ + offset),
        end_(base_ + bytes.size()),
        big_(big) {}
  void begin(const PlyElement& e, std::uint64_t index) {
    element_ = &e;
    index_ = index;
  }
  // Skips an unused element whose records all have one size in one step.
  bool skip_element(const PlyElement& e) {
    std::uint64_t rec = 0;
    for (const PlyProperty& p : e.props) {
      if (p.is_list) return false;
      rec += type_size(p.type);
    }
    element_ = &e;
    std::uint64_t left = std::uint64_t(end_ - p_);
    if (e.count > left / rec) {
      index_ = left / rec;
      truncated();
    }
    p_ += e.count * rec;
    return true;
  }
  double real(PlyType t) {
    need(type_size(t));
    double v = 0;
    switch (t) {
      case PlyType::i8: v = double(std::int8_t(p_[0])); break;
      case PlyType::u8: v = double(p_[0]); break;
      case PlyType::i16: v = double(std::int16_t(load_u16(p_, big_))); break;
      case PlyType::u16: v = double(load_u16(p_, big_)); break;
      case PlyType::i32: v = double(std::int32_t(load_u32(p_, big_))); break;
      case PlyType::u32: v = double(load_u32(p_, big_)); break;
      case PlyType::f32: v = double(load_f32(p_, big_)); break;
      case PlyType::f64: v = load_f64(p_, big_); break;
    }
    p_ += type_size(t);
    return v;
  }
  std::int64_t integer(PlyType t) {
    need(type_size(t));
    std::int64_t v = 0;
    switch (t) {
      case PlyType::i8: v = std::int8_t(p_[0]); break;
      case PlyType::u8: v = p_[0]; break;
      case PlyType::i16: v = std::int16_t(load_u16(p_, big_)); break;
      case PlyType::u16: v = load_u16(p_, big_); break;
      case PlyType::i32: v = std::int32_t(load_u32(p_, big_)); break;
      case PlyType::u32: v = load_u32(p_, big_); break;
      default: break;  // float index types are refused with the header
    }
    p_ += type_size(t);
    return v;
  }
  void skip(PlyType t) {
    need(type_size(t));
    p_ += type_size(t);
  }
  // n is at most 2^32 and an item at most 8 bytes, so n * size cannot overflow.
  void need_list(std::int64_t n, PlyType t) {
    if (std::uint64_t(n) * type_size(t) > std::uint64_t(end_ - p_))
      fail("truncated: a list of " + std::to_string(n) + " values runs past the end of the file",
           "the file ends early or the list count is wrong");
  }
  void skip_list(std::int64_t n, PlyType t) {
    need_list(n, t);
    p_ += std::size_t(n) * type_size(t);
  }
  void end() {}
  void finish() {
    // Trailing whitespace (a final newline some writers add) is tolerated, anything else means
    // the header does not describe the body.
    for (const unsigned char* q = p_; q < end_; ++q)
      if (!is_space(char(*q)))
        throw_input_error(path_, std::to_string(end_ - p_) + " bytes after the last element",
                          "byte " + std::to_string(p_ - base_),
                          "the header's counts or types do not match the body");
  }
  [[noreturn]] void fail(const std::string& what, const std::string& hint = {}) {
    throw_input_error(path_, what,
                      element_->name + " " + std::to_string(index_) + ", byte " +
                          std::to_string(p_ - base_),
                      hint);
  }

 private:
  void need(std::size_t n) {
    if (std::size_t(end_ - p_) < n) truncated();
  }
  [[noreturn]] void truncated() {
    throw_input_error(path_, "truncated: expected " + count_phrase(element_->count, element_->name) +
                                 ", found " + std::to_string(index_),
                      "byte " + std::to_string(end_ - base_), "the file ends early");
  }

  const std::string& path_;
  const unsigned char* base_;
  const unsigned char* p_;
  const unsigned char* end_;
  bool big_;
  const PlyElement* element_ = nullptr;
  std::uint64_t index_ = 0;
};

float color_unit(double v, PlyType t) {
  if (t == PlyType::u16) v /= 65535.0;
  else if (is_integer(t)) v /= 255.0;
  if (!(v >= 0.0)) return 0.0f;  // also NaN
  return v > 1.0 ? 1.0f : float(v);
}

template <class Source>
void read_body(Source& src, const PlyHeader& h, const PlyLayout& L, RawMesh& m,
               std::vector<float>& vertex_normals, std::vector<float>& vertex_uvs) {
  const std::uint64_t nv = h.elements[std::size_t(L.vertex)].count;
  std::vector<std::uint32_t> corners;  // one face's indices, reused
  std::vector<float> face_uv;          // one face's texcoord list, reused
  auto list_length = [&](const PlyProperty& p) {
    std::int64_t n = src.integer(p.count_type);
    if (n < 0) src.fail("negative list length " + std::to_string(n));
    src.need_list(n, p.type);
    return n;
  };

  for (std::size_t ei = 0; ei < h.elements.size(); ++ei) {
    const PlyElement& e = h.elements[ei];
    const bool is_vertex = int(ei) == L.vertex, is_face = int(ei) == L.face;
    if (!is_vertex && !is_face && e.count > 0 && src.skip_element(e)) continue;
    for (std::uint64_t r = 0; r < e.count; ++r) {
      src.begin(e, r);
      if (is_vertex) {
        double val[kSlotCount] = {};
        val[kAlpha] = L.alpha ? 0.0 : 1.0;
        for (const PlyProperty& p : e.props) {
          if (p.is_list) {
            src.skip_list(list_length(p), p.type);
          } else if (p.slot == kSkip) {
            src.skip(p.type);
          } else {
            val[p.slot] = src.real(p.type);
          }
        }
        src.end();
        double* pos = &m.positions[3 * r];
        pos[0] = val[kX];
        pos[1] = val[kY];
        pos[2] = val[kZ];
        if (L.colors) {
          float* c = &m.colors[4 * r];
          c[0] = color_unit(val[kRed], L.slot_type[kRed]);
          c[1] = color_unit(val[kGreen], L.slot_type[kGreen]);
          c[2] = color_unit(val[kBlue], L.slot_type[kBlue]);
          c[3] = L.alpha ? color_unit(val[kAlpha], L.slot_type[kAlpha]) : 1.0f;
        }
        if (L.normals) {
          float* n = &vertex_normals[3 * r];
          n[0] = float(val[kNx]);
          n[1] = float(val[kNy]);
          n[2] = float(val[kNz]);
        }
        if (L.uvs) {
          vertex_uvs[2 * r] = float(val[kU]);
          vertex_uvs[2 * r + 1] = float(val[kV]);
        }
      } else if (is_face) {
        corners.clear();
        face_uv.clear();
        for (const PlyProperty& p : e.props) {
          if (!p.is_list) {
            src.skip(p.type);
            continue;
          }
          const std::int64_t n = list_length(p);
          if (p.slot == kIndices) {
            if (n < 3)
              src.fail("a face with " + std::to_string(n) + " corners",
                       "every face needs at least 3 corners");
            for (std::int64_t k = 0; k < n; ++k) {
              std::int64_t idx = src.integer(p.type);
              if (idx < 0) src.fail("negative vertex index " + std::to_string(idx));
              if (std::uint64_t(idx) >= nv)
                src.fail("vertex index " + std::to_string(idx) + " out of range: the file has " +
                         count_phrase(nv, "vertex") + ", numbered from 0");
              corners.push_back(std::uint32_t(idx));
            }
          } else if (p.slot == kFaceUv) {
            for (std::int64_t k = 0; k < n; ++k) face_uv.push_back(float(src.real(p.type)));
          } else {
            src.skip_list(n, p.type);
          }
        }
        src.end();
        if (L.face_uvs && face_uv.size() != 2 * corners.size())
          src.fail("texcoord list of " + std::to_string(face_uv.size()) + " values for " +
                   std::to_string(corners.size()) + " corners, expected 2 per corner");
        // Fan (c0, ck, ck+1): keeps the polygon's orientation.
        for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
          m.triangles.push_back(corners[0]);
          m.triangles.push_back(corners[k]);
          m.triangles.push_back(corners[k + 1]);
          if (L.face_uvs) {
            const std::size_t c[3] = {0, k, k + 1};
            for (std::size_t j : c) {
              m.corner_texcoords.push_back(face_uv[2 * j]);
              m.corner_texcoords.push_back(face_uv[2 * j + 1]);
            }
          }
        }
        if (corners.size() > 3) ++m.polygons_triangulated;
      } else {
        for (const PlyProperty& p : e.props) {
          if (p.is_list) {
            src.skip_list(list_length(p), p.type);
          } else {
            src.skip(p.type);
          }
        }
        src.end();
      }
    }
  }
  src.finish();
}

}  // namespace

RawMesh read_ply(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  PlyHeader h = parse_header(path, bytes);
  const PlyLayout L = assign_slots(path, h);
  const std::uint64_t body = bytes.size() - h.body_offset;
  check_counts_against(path, h, body);

  const std::uint64_t nv = h.elements[std::size_t(L.vertex)].count;
  const std::uint64_t nf = h.elements[std::size_t(L.face)].count;
  if (nv > std::numeric_limits<std::uint32_t>::max())
    throw_input_error(path, "more than 2^32-1 vertices",
                      "header " + line_where(h.elements[std::size_t(L.vertex)].line));
  if (nf == 0)
    throw_input_error(path, "no faces: the face element has count 0",
                      "header " + line_where(h.elements[std::size_t(L.face)].line),
                      "silclip needs a surface mesh, not a point cloud");

  // check_counts_against bounded nv and nf by the body's length, so these are file-sized; the
  // reservation of triangles assumes faces of 3 or more corners, which keeps it below 3 indices
  // per 4 body bytes however many faces the header declares.
  const std::uint64_t full_face =
      min_record_bytes(h.elements[std::size_t(L.face)], h.format == PlyHeader::kAscii, true);
  RawMesh m;
  m.positions.resize(3 * nv);
  if (L.colors) m.colors.resize(4 * nv);
  std::vector<float> vertex_normals(L.normals ? 3 * nv : 0);
  std::vector<float> vertex_uvs(L.uvs ? 2 * nv : 0);
  m.triangles.reserve(3 * std::min(nf, body / full_face));

  if (h.format == PlyHeader::kAscii) {
    AsciiSource src(path, std::string_view(bytes).substr(h.body_offset), h.body_first_line);
    read_body(src, h, L, m, vertex_normals, vertex_uvs);
  } else {
    BinarySource src(path, bytes, h.body_offset, h.format == PlyHeader::kBinaryBE);
    read_body(src, h, L, m, vertex_normals, vertex_uvs);
  }

  const std::size_t corners = m.triangles.size();
  if (L.normals) {
    m.corner_normals.resize(3 * corners);
    for (std::size_t c = 0; c < corners; ++c)
      std::copy_n(&vertex_normals[3 * std::size_t(m.triangles[c])], 3, &m.corner_normals[3 * c]);
  }
  if (L.uvs) {
    m.corner_texcoords.resize(2 * corners);
    for (std::size_t c = 0; c < corners; ++c)
      std::copy_n(&vertex_uvs[2 * std::size_t(m.triangles[c])], 2, &m.corner_texcoords[2 * c]);
  }
  if (!h.texture_file.empty()) {
    std::filesystem::path tex(h.texture_file);
    if (tex.is_relative()) tex = std::filesystem::path(path).parent_path() / tex;
    m.texture_path = tex.string();
  }
  return m;
}

}  // namespace silclip
