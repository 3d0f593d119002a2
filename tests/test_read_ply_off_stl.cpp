// Tests for read_ply, read_off and read_stl: a cube in every format and encoding, attributes
// kept, and every kind of bad input refused with an InputError that says what is wrong.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "mesh/raw_mesh.h"
#include "mesh/read_mesh.h"

using silclip::InputError;
using silclip::RawMesh;

namespace {

namespace fs = std::filesystem;

// One folder for this program's files, removed when the program ends.
const std::string& test_dir() {
  struct Dir {
    std::string path;
    Dir() {
      fs::path d = fs::temp_directory_path() /
                   ("silclip_test_read_ply_off_stl_" +
                    std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
      fs::create_directories(d);
      path = d.string();
    }
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

std::string write(const std::string& name, const std::string& bytes) {
  std::string path = (fs::path(test_dir()) / name).string();
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  return path;
}

// The message of the InputError that f throws, or a marker when it throws nothing or another type.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("<not an InputError: ") + e.what() + ">";
  }
  return "<no exception>";
}

// Reading `path` with `reader` throws InputError, whose one-line message begins with the path
// and contains `part`.
#define EXPECT_READ_ERROR(reader, path, part)                                             \
  do {                                                                                    \
    const std::string p_ = (path);                                                        \
    EXPECT_THROW(reader(p_), InputError);                                                 \
    const std::string m_ = error_of([&] { reader(p_); });                                 \
    EXPECT_NE(m_.find(part), std::string::npos) << "message: " << m_;                     \
    EXPECT_EQ(m_.rfind(p_ + ": ", 0), 0u) << "message: " << m_;                           \
    EXPECT_EQ(m_.find('\n'), std::string::npos) << "message: " << m_;                     \
  } while (0)

// --- the cube --------------------------------------------------------------------------------

const double kCubeV[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                             {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kCubeF[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                          {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};  // counter-clockwise from outside

// Signed volume of a triangle soup; 1 for the unit cube with outward faces.
double volume(const RawMesh& m) {
  double v = 0;
  for (std::size_t t = 0; t < m.face_count(); ++t) {
    const double* a = &m.positions[3 * m.triangles[3 * t]];
    const double* b = &m.positions[3 * m.triangles[3 * t + 1]];
    const double* c = &m.positions[3 * m.triangles[3 * t + 2]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6.0;
}

// The cube read from an indexed format: 8 vertices, 6 quads fanned into 12 triangles.
void expect_indexed_cube(const RawMesh& m) {
  ASSERT_EQ(m.vertex_count(), 8u);
  ASSERT_EQ(m.face_count(), 12u);
  EXPECT_EQ(m.polygons_triangulated, 6u);
  for (int v = 0; v < 8; ++v)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.positions[3 * v + k], kCubeV[v][k]);
  // The fan of (0 3 2 1) is (0 3 2) (0 2 1).
  const std::uint32_t first[6] = {0, 3, 2, 0, 2, 1};
  for (int k = 0; k < 6; ++k) EXPECT_EQ(m.triangles[k], first[k]);
  EXPECT_NEAR(volume(m), 1.0, 1e-12);
}

std::string ply_header(const std::string& format, const std::string& vertex_props,
                       const std::string& face_props = "property list uchar int vertex_indices\n",
                       std::size_t nv = 8, std::size_t nf = 6, const std::string& extra = "") {
  return "ply\nformat " + format + " 1.0\ncomment made by a test\nobj_info nothing\nelement vertex " +
         std::to_string(nv) + "\n" + vertex_props + "element face " + std::to_string(nf) + "\n" +
         face_props + extra + "end_header\n";
}

std::string cube_ply_ascii() {
  std::string s = ply_header("ascii", "property float x\nproperty float y\nproperty float z\n");
  for (auto& v : kCubeV) s += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
  for (auto& f : kCubeF)
    s += "4 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + " " +
         std::to_string(f[3]) + "\n";
  return s;
}

// Little byte writers with an explicit order.
struct Bytes {
  std::string s;
  bool big = false;
  void raw(const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    if (big)
      for (std::size_t i = n; i-- > 0;) s += c[i];
    else
      s.append(c, n);
  }
  void f32(float v) { raw(&v, 4); }
  void f64(double v) { raw(&v, 8); }
  void i32(std::int32_t v) { raw(&v, 4); }
  void u32(std::uint32_t v) { raw(&v, 4); }
  void u16(std::uint16_t v) { raw(&v, 2); }
  void u8(std::uint8_t v) { s += char(v); }
};

// A binary cube with colours, normals, an unknown vertex property, an unknown face list and an
// unknown element after the faces.
std::string cube_ply_binary(bool big) {
  std::string s = ply_header(
      big ? "binary_big_endian" : "binary_little_endian",
      "property double x\nproperty float y\nproperty float z\nproperty float quality\n"
      "property float nx\nproperty float ny\nproperty float nz\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\n",
      "property uchar flags\nproperty list uchar int vertex_indices\nproperty list ushort float extra\n",
      8, 6, "element edge 2\nproperty int a\nproperty int b\n");
  Bytes b;
  b.big = big;
  for (int v = 0; v < 8; ++v) {
    b.f64(kCubeV[v][0]);
    b.f32(float(kCubeV[v][1]));
    b.f32(float(kCubeV[v][2]));
    b.f32(0.5f);
    b.f32(0.0f), b.f32(0.0f), b.f32(1.0f);
    b.u8(255), b.u8(std::uint8_t(v * 10)), b.u8(0);
  }
  for (auto& f : kCubeF) {
    b.u8(7);
    b.u8(4);
    for (int k = 0; k < 4; ++k) b.i32(f[k]);
    b.u16(2);
    b.f32(1.5f), b.f32(2.5f);
  }
  for (int e = 0; e < 2; ++e) b.i32(e), b.i32(e + 1);
  return s + b.s;
}

std::string cube_off(const std::string& keyword = "OFF") {
  std::string s = keyword + "\n# a comment\n8 6 12\n";
  for (auto& v : kCubeV) s += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
  for (auto& f : kCubeF)
    s += "4 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + " " +
         std::to_string(f[3]) + "\n";
  return s;
}

// The 12 triangles of the cube as STL facets.
std::vector<std::array<int, 3>> cube_triangles() {
  std::vector<std::array<int, 3>> t;
  for (auto& f : kCubeF) {
    t.push_back({f[0], f[1], f[2]});
    t.push_back({f[0], f[2], f[3]});
  }
  return t;
}

std::string cube_stl_ascii() {
  std::string s = "solid cube\n";
  for (auto& t : cube_triangles()) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int k : t)
      s += "      vertex " + std::to_string(kCubeV[k][0]) + " " + std::to_string(kCubeV[k][1]) + " " +
           std::to_string(kCubeV[k][2]) + "\n";
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid cube\n";
}

std::string cube_stl_binary(const std::string& header_text) {
  std::string header = header_text;
  header.resize(80, ' ');
  Bytes b;
  b.s = header;
  auto tris = cube_triangles();
  b.u32(std::uint32_t(tris.size()));
  for (auto& t : tris) {
    b.f32(0), b.f32(0), b.f32(0);
    for (int k : t)
      for (int c = 0; c < 3; ++c) b.f32(float(kCubeV[k][c]));
    b.u16(0);
  }
  return b.s;
}

void expect_soup_cube(const RawMesh& m) {
  ASSERT_EQ(m.face_count(), 12u);
  ASSERT_EQ(m.vertex_count(), 36u);  // no shared corners in STL
  for (std::uint32_t c = 0; c < 36; ++c) EXPECT_EQ(m.triangles[c], c);
  EXPECT_NEAR(volume(m), 1.0, 1e-12);
}

// --- PLY -------------------------------------------------------------------------------------

TEST(ReadPly, AsciiCube) { expect_indexed_cube(silclip::read_ply(write("cube_ascii.ply", cube_ply_ascii()))); }

TEST(ReadPly, BinaryLittleEndianCubeWithColorsNormalsAndUnknownProperties) {
  RawMesh m = silclip::read_ply(write("cube_le.ply", cube_ply_binary(false)));
  expect_indexed_cube(m);
  ASSERT_TRUE(m.has_colors());
  ASSERT_EQ(m.colors.size(), 32u);
  EXPECT_FLOAT_EQ(m.colors[4 * 3 + 0], 1.0f);
  EXPECT_FLOAT_EQ(m.colors[4 * 3 + 1], 30.0f / 255.0f);
  EXPECT_FLOAT_EQ(m.colors[4 * 3 + 2], 0.0f);
  EXPECT_FLOAT_EQ(m.colors[4 * 3 + 3], 1.0f);
  ASSERT_TRUE(m.has_corner_normals());
  ASSERT_EQ(m.corner_normals.size(), 9u * 12u);
  EXPECT_FLOAT_EQ(m.corner_normals[2], 1.0f);
  EXPECT_FALSE(m.has_texcoords());
}

TEST(ReadPly, BinaryBigEndianCube) {
  RawMesh m = silclip::read_ply(write("cube_be.ply", cube_ply_binary(true)));
  expect_indexed_cube(m);
  EXPECT_FLOAT_EQ(m.colors[4 * 5 + 1], 50.0f / 255.0f);
}

TEST(ReadPly, CrLfHeaderAndIntegerCoordinatesAndTexcoords) {
  std::string s =
      "ply\r\nformat ascii 1.0\r\nelement vertex 4\r\nproperty int x\r\nproperty short y\r\n"
      "property uint z\r\nproperty float s\r\nproperty float t\r\nproperty float alpha\r\n"
      "element face 1\r\nproperty list int uint vertex_index\r\nend_header\r\n"
      "0 0 0 0 0 1\r\n1 0 0 1 0 1\r\n1 1 0 1 1 1\r\n0 1 0 0 1 1\r\n4 0 1 2 3\r\n";
  RawMesh m = silclip::read_ply(write("crlf.ply", s));
  ASSERT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.positions[3 * 2 + 1], 1.0);
  ASSERT_EQ(m.corner_texcoords.size(), 12u);
  // Second triangle (0 2 3): its last corner is vertex 3 with uv (0, 1).
  EXPECT_FLOAT_EQ(m.corner_texcoords[10], 0.0f);
  EXPECT_FLOAT_EQ(m.corner_texcoords[11], 1.0f);
  EXPECT_FALSE(m.has_colors());  // alpha alone is not a colour
}

TEST(ReadPly, PerFaceTexcoordsAndTextureFile) {
  std::string s =
      "ply\nformat ascii 1.0\ncomment TextureFile tex.png\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
      "property list uchar float texcoord\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 6 0 0 1 0 0 1\n";
  RawMesh m = silclip::read_ply(write("facetex.ply", s));
  ASSERT_EQ(m.corner_texcoords.size(), 6u);
  EXPECT_FLOAT_EQ(m.corner_texcoords[2], 1.0f);
  EXPECT_EQ(fs::path(m.texture_path).filename(), "tex.png");
  EXPECT_EQ(fs::path(m.texture_path).parent_path(), fs::path(test_dir()));
}

TEST(ReadPly, NonFiniteCoordinatesAreKeptForTheValidator) {
  std::string s = ply_header("ascii", "property float x\nproperty float y\nproperty float z\n",
                             "property list uchar int vertex_indices\n", 3, 1) +
                  "nan 0 0\n1 inf 0\n0 1 1e999\n3 0 1 2\n";
  RawMesh m = silclip::read_ply(write("nan.ply", s));
  EXPECT_TRUE(std::isnan(m.positions[0]));
  EXPECT_TRUE(std::isinf(m.positions[4]));
  EXPECT_TRUE(std::isinf(m.positions[8]));
}

TEST(ReadPly, BadInputs) {
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string idx = "property list uchar int vertex_indices\n";
  EXPECT_READ_ERROR(silclip::read_ply, test_dir() + "/missing.ply", "no such file");
  EXPECT_READ_ERROR(silclip::read_ply, test_dir(), "is a folder");
  EXPECT_READ_ERROR(silclip::read_ply, write("empty.ply", ""), "empty file");
  EXPECT_READ_ERROR(silclip::read_ply, write("garbage.ply", std::string("\x01\xff\x7fGARBAGE\0\0\x13", 12)),
                    "not a PLY file");
  EXPECT_READ_ERROR(silclip::read_ply, write("fmt.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n"),
                    "unknown format");
  EXPECT_READ_ERROR(silclip::read_ply, write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"),
                    "no end_header");
  EXPECT_READ_ERROR(silclip::read_ply, write("kw.ply", "ply\nformat ascii 1.0\nelephant 3\nend_header\n"),
                    "unknown header keyword");

  // Truncated lists, ascii.
  std::string ascii = cube_ply_ascii();
  EXPECT_READ_ERROR(silclip::read_ply, write("trunc_faces.ply", ascii.substr(0, ascii.size() - 20)),
                    "truncated: expected 6 faces, found 4");
  EXPECT_READ_ERROR(silclip::read_ply,
                    write("trunc_verts.ply", ply_header("ascii", xyz, idx, 9, 0) + "0 0 0\n1 1 1\n"),
                    "truncated");
  {
    // The body cut after 5 of the 8 vertex lines.
    std::size_t cut = ascii.find("end_header\n") + 11;
    for (int v = 0; v < 5; ++v) cut = ascii.find('\n', cut) + 1;
    EXPECT_READ_ERROR(silclip::read_ply, write("trunc_verts2.ply", ascii.substr(0, cut)),
                      "truncated: expected 8 vertices, found 5");
  }

  // Truncated, binary: the body cut inside the faces and inside the vertices.
  std::string le = cube_ply_binary(false);
  std::size_t body = le.find("end_header\n") + 11;
  EXPECT_READ_ERROR(silclip::read_ply, write("trunc_le_faces.ply", le.substr(0, le.size() - 60)),
                    "truncated");
  EXPECT_READ_ERROR(silclip::read_ply, write("trunc_le_verts.ply", le.substr(0, body + 100)), "truncated");
  EXPECT_READ_ERROR(silclip::read_ply, write("trailing_le.ply", le + "JUNK"), "after the last element");

  // A header of a billion vertices over a tiny body: refused before any allocation.
  {
    std::string huge = ply_header("binary_little_endian", xyz, idx, 1000000000, 1) + std::string(40, '\0');
    auto t0 = std::chrono::steady_clock::now();
    EXPECT_READ_ERROR(silclip::read_ply, write("huge.ply", huge), "truncated: expected 1000000000 vertices");
    std::string huge_ascii = ply_header("ascii", xyz, idx, 1000000000, 1) + "0 0 0\n3 0 0 0\n";
    EXPECT_READ_ERROR(silclip::read_ply, write("huge_ascii.ply", huge_ascii), "truncated");
    std::string huge_faces = ply_header("binary_little_endian", xyz, idx, 3, 4000000000u) + std::string(60, '\0');
    EXPECT_READ_ERROR(silclip::read_ply, write("huge_faces.ply", huge_faces), "truncated");
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, 1.0);
  }
  // A list count that runs past the end of the file (uint count, binary).
  {
    Bytes b;
    for (int i = 0; i < 9; ++i) b.f32(0);
    b.u32(0x7fffffff);
    for (int i = 0; i < 3; ++i) b.i32(i);
    EXPECT_READ_ERROR(silclip::read_ply,
                      write("hugelist.ply", ply_header("binary_little_endian", xyz,
                                                       "property list uint int vertex_indices\n", 3, 1) + b.s),
                      "truncated: a list of 2147483647 values runs past the end of the file");
  }

  const std::string tri = ply_header("ascii", xyz, idx, 3, 1) + "0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_READ_ERROR(silclip::read_ply, write("range.ply", tri + "3 0 1 3\n"), "vertex index 3 out of range");
  EXPECT_READ_ERROR(silclip::read_ply, write("range2.ply", tri + "3 0 1 3\n"), "3 vertices");
  EXPECT_READ_ERROR(silclip::read_ply, write("range3.ply", tri + "3 0 1 3\n"), "face 0");
  EXPECT_READ_ERROR(silclip::read_ply, write("neg.ply", tri + "3 0 -1 2\n"), "negative vertex index -1");
  EXPECT_READ_ERROR(silclip::read_ply, write("two.ply", tri + "2 0 1\n"), "a face with 2 corners");
  EXPECT_READ_ERROR(silclip::read_ply, write("nan_tok.ply", ply_header("ascii", xyz, idx, 3, 1) +
                                                               "0 0 0\n1 0x 0\n0 1 0\n3 0 1 2\n"),
                    "unparsable number '0x'");
  EXPECT_READ_ERROR(silclip::read_ply, write("nan_tok2.ply", tri + "3 0 1 2.0\n"), "unparsable integer");
  EXPECT_READ_ERROR(silclip::read_ply, write("extra.ply", tri + "3 0 1 2 7\n"), "more values");
  EXPECT_READ_ERROR(silclip::read_ply, write("short.ply", tri + "3 0 1\n"), "ends early");
  EXPECT_READ_ERROR(silclip::read_ply, write("after.ply", tri + "3 0 1 2\n3 0 1 2\n"), "data after the last element");
  EXPECT_READ_ERROR(silclip::read_ply, write("nofaces.ply", ply_header("ascii", xyz, idx, 3, 0) + "0 0 0\n1 0 0\n0 1 0\n"),
                    "no faces");
  EXPECT_READ_ERROR(silclip::read_ply, write("noface_el.ply", "ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
                                                                  "end_header\n0 0 0\n"),
                    "no faces");
  EXPECT_READ_ERROR(silclip::read_ply, write("noz.ply", ply_header("ascii", "property float x\nproperty float y\n", idx, 3, 1)),
                    "x, y, z");
  EXPECT_READ_ERROR(silclip::read_ply, write("uchar.ply", ply_header("ascii", xyz + "property uchar red\n", idx, 1, 1) +
                                                              "0 0 0 256\n3 0 0 0\n"),
                    "does not fit");
}

TEST(ReadPly, SeventyThousandFacesBinaryReadsInMilliseconds) {
  const int n = 188;  // (n-1)^2 * 2 = 69938 triangles
  std::string s = ply_header("binary_little_endian", "property float x\nproperty float y\nproperty float z\n",
                             "property list uchar int vertex_indices\n", std::size_t(n) * n,
                             std::size_t(n - 1) * (n - 1) * 2);
  Bytes b;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) b.f32(float(i)), b.f32(float(j)), b.f32(0);
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      int v = j * n + i;
      b.u8(3), b.i32(v), b.i32(v + 1), b.i32(v + n + 1);
      b.u8(3), b.i32(v), b.i32(v + n + 1), b.i32(v + n);
    }
  std::string path = write("grid.ply", s + b.s);
  auto t0 = std::chrono::steady_clock::now();
  RawMesh m = silclip::read_ply(path);
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(m.face_count(), 69938u);
  EXPECT_EQ(m.vertex_count(), std::size_t(n) * n);
  EXPECT_LT(ms, 250.0);  // a few ms in a release build; generous for debug and sanitizer builds
  std::printf("read_ply: 69938 binary faces in %.2f ms\n", ms);
}

// --- OFF -------------------------------------------------------------------------------------

TEST(ReadOff, Cube) { expect_indexed_cube(silclip::read_off(write("cube.off", cube_off()))); }

TEST(ReadOff, CountsOnTheKeywordLineAndFaceColours) {
  std::string s = "OFF 3 1 0 # counts here\n\n0 0 0\n1 0 0 # a comment\n0 1 0\n3 0 1 2 255 0 0\n";
  RawMesh m = silclip::read_off(write("sameline.off", s));
  EXPECT_EQ(m.face_count(), 1u);
  EXPECT_EQ(m.polygons_triangulated, 0u);
  EXPECT_FALSE(m.has_colors());
}

TEST(ReadOff, CoffByteAndUnitColours) {
  std::string bytes = "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0\n0 1 0 0 0 51 0\n3 0 1 2\n";
  RawMesh m = silclip::read_off(write("coff255.off", bytes));
  ASSERT_EQ(m.colors.size(), 12u);
  EXPECT_FLOAT_EQ(m.colors[0], 1.0f);
  EXPECT_FLOAT_EQ(m.colors[5], 1.0f);
  EXPECT_FLOAT_EQ(m.colors[7], 1.0f);  // no alpha: opaque
  EXPECT_FLOAT_EQ(m.colors[10], 0.2f);
  EXPECT_FLOAT_EQ(m.colors[11], 0.0f);

  std::string unit = "COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 0.5 0 1\n0 1 0 0 0 0.25 1\n3 0 1 2\n";
  m = silclip::read_off(write("coff1.off", unit));
  EXPECT_FLOAT_EQ(m.colors[0], 1.0f);
  EXPECT_FLOAT_EQ(m.colors[5], 0.5f);
  EXPECT_FLOAT_EQ(m.colors[10], 0.25f);
}

TEST(ReadOff, NoffNormals) {
  std::string s = "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 -1\n3 0 1 2\n";
  RawMesh m = silclip::read_off(write("noff.off", s));
  ASSERT_EQ(m.corner_normals.size(), 9u);
  EXPECT_FLOAT_EQ(m.corner_normals[8], -1.0f);
}

TEST(ReadOff, BadInputs) {
  const std::string tri = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_READ_ERROR(silclip::read_off, test_dir() + "/missing.off", "no such file");
  EXPECT_READ_ERROR(silclip::read_off, write("empty.off", ""), "empty file");
  EXPECT_READ_ERROR(silclip::read_off, write("garbage.off", std::string("\x89PNG\r\n\x1a\n\0\0", 10)), "not an OFF file");
  EXPECT_READ_ERROR(silclip::read_off, write("xoff.off", "XOFF\n3 1 0\n"), "expected OFF, COFF or NOFF");
  EXPECT_READ_ERROR(silclip::read_off, write("nokw.off", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "add a first line 'OFF'");
  EXPECT_READ_ERROR(silclip::read_off, write("4off.off", "4OFF\n3 1 0\n"), "not supported");
  EXPECT_READ_ERROR(silclip::read_off, write("binoff.off", "OFF BINARY\n"), "binary OFF");
  EXPECT_READ_ERROR(silclip::read_off, write("trv.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"),
                    "truncated: expected 3 vertices, found at most 2");
  EXPECT_READ_ERROR(silclip::read_off, write("trv2.off", "OFF\n3 1 0\n0.000000 0.000000 0.000000\n1.0 0.0 0.0\n"),
                    "truncated: expected 3 vertices, found 2");
  EXPECT_READ_ERROR(silclip::read_off, write("trf.off", cube_off().substr(0, cube_off().size() - 10)),
                    "truncated: expected 6 faces, found 5");
  EXPECT_READ_ERROR(silclip::read_off, write("huge.off", "OFF\n1000000000 1000000000 0\n0 0 0\n"), "truncated");
  EXPECT_READ_ERROR(silclip::read_off, write("range.off", tri + "3 0 1 3\n"), "vertex index 3 out of range");
  EXPECT_READ_ERROR(silclip::read_off, write("neg.off", tri + "3 0 -1 2\n"), "negative vertex index");
  EXPECT_READ_ERROR(silclip::read_off, write("two.off", tri + "2 0 1\n"), "a face with 2 corners");
  EXPECT_READ_ERROR(silclip::read_off, write("num.off", "OFF\n3 1 0\n0 0 0\n1 0 zero\n0 1 0\n3 0 1 2\n"),
                    "unparsable number 'zero'");
  EXPECT_READ_ERROR(silclip::read_off, write("num.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2x\n"),
                    "unparsable vertex index");
  EXPECT_READ_ERROR(silclip::read_off, write("count.off", "OFF\n3 one 0\n"), "face count 'one'");
  EXPECT_READ_ERROR(silclip::read_off, write("short.off", tri + "4 0 1 2\n"), "declares 4 corners");
  EXPECT_READ_ERROR(silclip::read_off, write("cols.off", "OFF\n3 1 0\n0 0 0 1 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                    "the keyword should be COFF");
  EXPECT_READ_ERROR(silclip::read_off, write("nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "no faces");
  EXPECT_READ_ERROR(silclip::read_off, write("after.off", tri + "3 0 1 2\n3 0 1 2\n"), "data after the last face");
  EXPECT_READ_ERROR(silclip::read_off, write("line.off", tri + "3 0 1 3\n"), "(face 0, line 6)");
}

// --- STL -------------------------------------------------------------------------------------

TEST(ReadStl, AsciiCube) { expect_soup_cube(silclip::read_stl(write("cube_ascii.stl", cube_stl_ascii()))); }

TEST(ReadStl, BinaryCube) { expect_soup_cube(silclip::read_stl(write("cube_bin.stl", cube_stl_binary("made by a test")))); }

TEST(ReadStl, BinaryCubeWhoseHeaderSaysSolid) {
  expect_soup_cube(silclip::read_stl(write("cube_solid.stl", cube_stl_binary("solid cube exported"))));
}

TEST(ReadStl, UppercaseKeywordsAndTwoSolids) {
  std::string one = "SOLID a\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 0 1 0\nENDLOOP\nENDFACET\nENDSOLID a\n";
  RawMesh m = silclip::read_stl(write("two.stl", one + one));
  EXPECT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.vertex_count(), 6u);
}

TEST(ReadStl, BadInputs) {
  EXPECT_READ_ERROR(silclip::read_stl, test_dir() + "/missing.stl", "no such file");
  EXPECT_READ_ERROR(silclip::read_stl, write("empty.stl", ""), "empty file");
  EXPECT_READ_ERROR(silclip::read_stl, write("tiny.stl", "garbage"), "not an STL file");
  {
    std::string garbage(300, '\0');
    for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = char((i * 7919u) >> 3);
    EXPECT_THROW(silclip::read_stl(write("garbage.stl", garbage)), InputError);
  }
  std::string bin = cube_stl_binary("binary");
  EXPECT_READ_ERROR(silclip::read_stl, write("trunc.stl", bin.substr(0, bin.size() - 70)),
                    "truncated: expected 12 facets, found 10");
  EXPECT_READ_ERROR(silclip::read_stl, write("count.stl", bin + std::string(120, '\0')), "does not match");
  EXPECT_READ_ERROR(silclip::read_stl, write("zero.stl", std::string(84, '\0')), "no faces");
  std::string ascii = cube_stl_ascii();
  EXPECT_READ_ERROR(silclip::read_stl, write("trunc_a.stl", ascii.substr(0, ascii.rfind("endsolid"))),
                    "truncated: the file ends where 'facet' or 'endsolid' should be");
  EXPECT_READ_ERROR(silclip::read_stl, write("trunc_b.stl", ascii.substr(0, ascii.find("vertex", 500) + 10)),
                    "truncated");
  EXPECT_READ_ERROR(silclip::read_stl, write("trunc_c.stl", ascii.substr(0, ascii.size() - 30)),
                    "expected 'vertex' or 'endloop', found 'end'");
  EXPECT_EQ(error_of([&] { silclip::read_stl(write("trunc_c.stl", ascii.substr(0, ascii.size() - 30))); })
                .find("binary"),
            std::string::npos);
  EXPECT_READ_ERROR(silclip::read_stl, write("num.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                                         "vertex 1 0 0\nvertex 0 1 zz\nendloop\nendfacet\nendsolid\n"),
                    "unparsable number 'zz' (facet 0, line 6)");
  EXPECT_READ_ERROR(silclip::read_stl, write("two.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                                         "vertex 1 0 0\nendloop\nendfacet\nendsolid\n"),
                    "a facet with 2 vertices");
  EXPECT_READ_ERROR(silclip::read_stl, write("kw.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertec 0 0 0\n"),
                    "expected 'vertex' or 'endloop'");
  EXPECT_READ_ERROR(silclip::read_stl, write("none.stl", "solid x\nendsolid x\n"), "no faces");
  // "solid" at the start but binary junk after, and a size that does not fit binary either.
  std::string fake = cube_stl_binary("solid pretending");
  EXPECT_READ_ERROR(silclip::read_stl, write("fake.stl", fake.substr(0, fake.size() - 7)),
                    "if this is a binary STL");
}

}  // namespace

namespace {

// Every prefix and many byte-mutated copies of valid files either read or throw InputError;
// nothing else escapes (and under the sanitizers nothing reads out of bounds).
template <class Reader>
void expect_only_input_errors(Reader reader, const std::string& name, const std::string& good) {
  const std::string path = (fs::path(test_dir()) / name).string();
  auto check = [&](const std::string& bytes, const char* what, std::size_t i) {
    write(name, bytes);
    try {
      reader(path);
    } catch (const InputError&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << " " << what << " " << i << ": " << e.what();
    }
  };
  // Every prefix through the header, then every 5th (and all of the last 16 bytes).
  for (std::size_t n = 0; n < good.size(); n += (n < 128 || n + 16 >= good.size()) ? 1 : 5)
    check(good.substr(0, n), "prefix", n);
  std::uint32_t rng = 12345;
  for (int t = 0; t < 150; ++t) {
    std::string bad = good;
    for (int k = 0; k < 3; ++k) {
      rng = rng * 1664525u + 1013904223u;
      std::size_t at = (rng >> 8) % bad.size();
      rng = rng * 1664525u + 1013904223u;
      bad[at] = char(rng >> 24);
    }
    check(bad, "mutation", std::size_t(t));
  }
}

TEST(ReadPlyOffStl, PrefixesAndMutationsOnlyEverThrowInputError) {
  expect_only_input_errors(silclip::read_ply, "fuzz_ascii.ply", cube_ply_ascii());
  expect_only_input_errors(silclip::read_ply, "fuzz_le.ply", cube_ply_binary(false));
  expect_only_input_errors(silclip::read_ply, "fuzz_be.ply", cube_ply_binary(true));
  expect_only_input_errors(silclip::read_off, "fuzz.off", cube_off());
  expect_only_input_errors(silclip::read_off, "fuzz_c.off",
                           "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0\n0 1 0 0 0 51 0\n3 0 1 2\n");
  expect_only_input_errors(silclip::read_stl, "fuzz_a.stl",
                           "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                           "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  expect_only_input_errors(silclip::read_stl, "fuzz_b.stl", cube_stl_binary("solid x"));
}

}  // namespace
