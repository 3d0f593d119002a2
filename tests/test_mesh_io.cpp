// Reading OBJ and glTF/GLB into a RawMesh, writing OBJ/PLY, and every bad input the readers must
// answer with one InputError line. PLY/OFF/STL readers: test_read_ply_off_stl.cpp.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <functional>
#include <filesystem>
#include <fstream>

#include "core/input_error.h"
#include "mesh/read_mesh.h"
#include "mesh/write_mesh.h"
#include "test_support.h"

using namespace silclip;
using silclip_test::temp_dir;
using silclip_test::write_file;
using silclip_test::message_of;

namespace {

const char* kCubeObj =
    "# unit cube, quads\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

// --- a tiny glTF writer for the tests: one buffer as a base64 data URI -----------------------
std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

template <class T>
std::string bytes_of(const std::vector<T>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// A tetrahedron as glTF JSON: positions (float), indices (uint16), optional extra node matrix.
// position_count lets a test claim more vertices than the buffer holds.
std::string tetra_gltf(int mode = 4, int position_count = 4, const std::string& node_extra = "") {
  std::vector<float> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<std::uint16_t> idx = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  const std::string buf = bytes_of(p) + bytes_of(idx);
  return std::string("{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],") +
         "\"nodes\":[{\"mesh\":0" + node_extra + "}]," +
         "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,\"mode\":" +
         std::to_string(mode) + "}]}]," +
         "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":" + std::to_string(position_count) +
         ",\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[1,1,1]}," +
         "{\"bufferView\":1,\"componentType\":5123,\"count\":12,\"type\":\"SCALAR\"}]," +
         "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":48},"
         "{\"buffer\":0,\"byteOffset\":48,\"byteLength\":24}]," +
         "\"buffers\":[{\"byteLength\":" + std::to_string(buf.size()) +
         ",\"uri\":\"data:application/octet-stream;base64," + base64(buf) + "\"}]}";
}

}  // namespace

TEST(ReadObj, QuadCubeIsFannedIntoTwelveTriangles) {
  const std::string dir = temp_dir("obj_cube");
  RawMesh m = read_mesh_file(write_file(dir, "cube.obj", kCubeObj));
  EXPECT_EQ(m.vertex_count(), 8u);
  EXPECT_EQ(m.face_count(), 12u);
  EXPECT_EQ(m.polygons_triangulated, 6u);
  EXPECT_FALSE(m.has_colors());
  EXPECT_FALSE(m.has_texcoords());
}

TEST(ReadObj, ExtensionIsCaseInsensitive) {
  const std::string dir = temp_dir("obj_upper");
  EXPECT_EQ(read_mesh_file(write_file(dir, "CUBE.OBJ", kCubeObj)).face_count(), 12u);
}

TEST(ReadObj, PerCornerTexcoordsAndVertexColoursSurvive) {
  const std::string dir = temp_dir("obj_attrs");
  const std::string obj =
      "mtllib m.mtl\nusemtl skin\n"
      "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nv 0 0 1 1 1 0\n"
      "vt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\n"
      "f 1/1 3/3 2/2\nf 1/4 2/2 4/4\nf 1/1 4/4 3/3\nf 2/2 3/3 4/4\n";
  write_file(dir, "m.mtl", "newmtl skin\nmap_Kd skin.png\n");
  RawMesh m = read_mesh_file(write_file(dir, "t.obj", obj));
  ASSERT_TRUE(m.has_colors());
  ASSERT_TRUE(m.has_texcoords());
  EXPECT_EQ(m.corner_texcoords.size(), 4u * 3u * 2u);
  EXPECT_FLOAT_EQ(m.colors[4 * 1 + 1], 1.0f);  // vertex 2 is green
  EXPECT_FLOAT_EQ(m.colors[4 * 2 + 2], 1.0f);  // vertex 3 is blue
  // Face 2, corner 1 uses vt 4 = (0.5, 0.5): per corner, not per vertex (vertex 1 has vt 1 elsewhere).
  EXPECT_FLOAT_EQ(m.corner_texcoords[6 * 1 + 0], 0.5f);
  EXPECT_FLOAT_EQ(m.corner_texcoords[6 * 0 + 0], 0.0f);
  EXPECT_NE(m.texture_path.find("skin.png"), std::string::npos);
}

TEST(ReadObj, BadInputsAreOneLineInputErrors) {
  const std::string dir = temp_dir("obj_bad");
  struct Case {
    const char* name;
    std::string content;
    const char* expect;
  } cases[] = {
      {"empty.obj", "", "empty file"},
      {"garbage.obj", "hello world\nthis is not a mesh\n", "no vertices"},
      {"nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces"},
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "refers to vertex 9"},
      {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "vertex 2"},
      {"inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n", "non-finite"},
      {"binary.obj", std::string("v 0 0 0\0\0\0\x01", 11), "NUL"},
      {"twocorners.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "fewer than 3"},
  };
  for (const auto& c : cases) {
    const std::string path = write_file(dir, c.name, c.content);
    const std::string msg = message_of([&] { read_mesh_file(path); });
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.name << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << c.name << ": not one line: " << msg;
  }
}

TEST(ReadMesh, MissingFileFolderAndUnknownExtension) {
  const std::string dir = temp_dir("read_misc");
  EXPECT_NE(message_of([&] { read_mesh_file(dir + "/nope.obj"); }).find("no such file"), std::string::npos);
  EXPECT_NE(message_of([&] { read_mesh_file(dir); }).find("folder"), std::string::npos);
  const std::string txt = write_file(dir, "mesh.xyz", "1 2 3\n");
  EXPECT_NE(message_of([&] { read_mesh_file(txt); }).find("unsupported extension"), std::string::npos);
}

TEST(ReadMesh, APipeIsRefusedWithoutWaitingForAWriter) {
  const std::string dir = silclip_test::temp_dir("read_fifo");
  const std::string fifo = dir + "/pipe.obj";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // In a child with an alarm: a regression would wait for a writer forever, and then fails
  // here in 10 s instead of hanging the suite.
  EXPECT_EXIT(
      {
        ::alarm(10);
        try {
          read_mesh_file(fifo);
        } catch (const InputError& e) {
          std::_Exit(std::string(e.what()).find("not a regular file") != std::string::npos ? 0 : 3);
        }
        std::_Exit(4);
      },
      ::testing::ExitedWithCode(0), "");
  std::filesystem::remove(fifo);
}

TEST(ReadMesh, UnreadableFileIsReported) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads any file";
  const std::string dir = temp_dir("read_perm");
  const std::string p = write_file(dir, "locked.obj", kCubeObj);
  std::filesystem::permissions(p, std::filesystem::perms::none);
  EXPECT_NE(message_of([&] { read_mesh_file(p); }).find("cannot open"), std::string::npos);
}

TEST(ReadGltf, TetrahedronWithNodeTransform) {
  const std::string dir = temp_dir("gltf_tetra");
  // A translation of (10, 0, 0) and a uniform scale of 2.
  RawMesh m = read_mesh_file(write_file(dir, "t.gltf", tetra_gltf(4, 4, ",\"translation\":[10,0,0],\"scale\":[2,2,2]")));
  ASSERT_EQ(m.vertex_count(), 4u);
  ASSERT_EQ(m.face_count(), 4u);
  EXPECT_DOUBLE_EQ(m.positions[0], 10.0);
  EXPECT_DOUBLE_EQ(m.positions[3], 12.0);  // vertex 1 = (1,0,0) scaled then moved
}

TEST(ReadGltf, MirroringTransformKeepsFacesOutward) {
  const std::string dir = temp_dir("gltf_mirror");
  RawMesh plain = read_mesh_file(write_file(dir, "a.gltf", tetra_gltf()));
  RawMesh mirrored = read_mesh_file(write_file(dir, "b.gltf", tetra_gltf(4, 4, ",\"scale\":[-1,1,1]")));
  // Same corner order except the last two corners of every face swap.
  for (std::size_t f = 0; f < plain.face_count(); ++f) {
    EXPECT_EQ(plain.triangles[3 * f + 1], mirrored.triangles[3 * f + 2]);
    EXPECT_EQ(plain.triangles[3 * f + 2], mirrored.triangles[3 * f + 1]);
  }
}

TEST(ReadGltf, GlbContainerIsRead) {
  const std::string dir = temp_dir("gltf_glb");
  // Re-pack the JSON of tetra_gltf as GLB (JSON chunk only; the buffer stays a data URI).
  std::string json = tetra_gltf();
  while (json.size() % 4) json += ' ';
  std::string glb = "glTF";
  auto u32 = [&](std::uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + json.size()));
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534Au);  // "JSON"
  glb += json;
  RawMesh m = read_mesh_file(write_file(dir, "t.glb", glb));
  EXPECT_EQ(m.face_count(), 4u);
}

TEST(ReadGltf, BadInputs) {
  const std::string dir = temp_dir("gltf_bad");
  EXPECT_NE(message_of([&] { read_mesh_file(write_file(dir, "points.gltf", tetra_gltf(0))); }).find("no triangles"),
            std::string::npos);
  EXPECT_NE(message_of([&] { read_mesh_file(write_file(dir, "short.gltf", tetra_gltf(4, 400))); }).find("past the end"),
            std::string::npos);
  EXPECT_NE(message_of([&] { read_mesh_file(write_file(dir, "garbage.gltf", "{not json at all")); }).find("not a readable glTF"),
            std::string::npos);
  EXPECT_NE(message_of([&] { read_mesh_file(write_file(dir, "empty.glb", "")); }).find("empty file"), std::string::npos);
  EXPECT_NE(message_of([&] { read_mesh_file(write_file(dir, "trunc.glb", "glTF\x02\0\0\0")); }).find("not a readable glTF"),
            std::string::npos);
}

TEST(WriteMesh, ObjAndPlyRoundTripExactly) {
  const std::string dir = temp_dir("write_roundtrip");
  RawMesh m;
  m.positions = {0.1, 0.2, 0.3, 1e6 + 0.1, -2.5e-7, 3, 0, 1.0 / 3.0, 0, 0.7, 0.7, 0.7};
  m.triangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  for (const char* name : {"m.obj", "m.ply"}) {
    const std::string p = dir + "/" + name;
    write_mesh_file(p, m);
    RawMesh back = read_mesh_file(p);
    EXPECT_EQ(back.positions, m.positions) << name;
    EXPECT_EQ(back.triangles, m.triangles) << name;
  }
  EXPECT_THROW(write_mesh_file(dir + "/m.stl", m), InputError);
  EXPECT_THROW(write_mesh_file(dir + "/no/such/folder/m.obj", m), InputError);
  // No temporary files are left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().rfind(".tmp-", 0), std::string::npos) << e.path();
}
