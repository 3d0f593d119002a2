// Hostile input: every file the command line names, and every file such a file names (glTF
// buffers and images, OBJ material libraries and maps, a PLY's TextureFile, --texture), gives
// exit status 2 and exactly one line on stderr — never a crash, a hang, an unbounded allocation
// or an internal error. Every input is generated here, small; sparse files, FIFOs and links to
// /dev/zero are made at test time. Each command runs under `timeout` (a hang fails in seconds
// instead of stopping the suite) and, outside sanitizer builds, under a 1 GiB address-space limit.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "test_support.h"

namespace fs = std::filesystem;
using silclip_test::temp_dir;
using silclip_test::write_file;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

struct Result {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs silclip with `args` (shell words, quoted by the caller) under a wall-clock limit and,
// outside sanitizer builds, an address-space limit: a hang is killed (exit 137) and an
// unbounded allocation fails (bad_alloc is exit 2 with "out of memory", which the callers
// refuse by checking their own message).
Result run_bounded(const std::string& args, int seconds = 20) {
  static int counter = 0;
  const std::string dir = temp_dir("hostile_runs_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string limit = kSanitized ? "" : "ulimit -v 1048576; ";
  const std::string cmd = "/bin/sh -c " + sh_quote(limit + "exec timeout -s KILL " + std::to_string(seconds) + " \"" +
                                                  SILCLIP_BINARY + "\" " + args) +
                          " >" + dir + "/out 2>" + dir + "/err </dev/null";
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(dir + "/out");
  r.err = slurp(dir + "/err");
  fs::remove_all(dir);
  return r;
}

// Exit status 2, nothing on stdout, exactly one line on stderr holding `fragment`, and no
// control byte but its final newline.
void expect_refusal(const std::string& args, const std::string& fragment, int seconds = 20) {
  const Result r = run_bounded(args, seconds);
  EXPECT_EQ(r.exit_code, 2) << args << "\nstderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << args << "\nstdout: " << r.out.substr(0, 400);
  ASSERT_FALSE(r.err.empty()) << args;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << ": not one line: " << r.err;
  for (std::size_t i = 0; i + 1 < r.err.size(); ++i)
    EXPECT_FALSE(static_cast<unsigned char>(r.err[i]) < 0x20 || r.err[i] == 0x7f)
        << args << ": control byte " << int(r.err[i]) << " at " << i;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << args << ": " << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("out of memory"), std::string::npos) << r.err;
}

template <class T>
std::string bytes_of(const std::vector<T>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// A closed tetrahedron: 4 float positions (48 bytes), 12 uint16 indices (24 bytes), 4 uv pairs
// (32 bytes): 104 bytes in one buffer.
std::string tetra_buffer() {
  std::vector<float> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<std::uint16_t> idx = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::vector<float> uv = {0, 0, 1, 0, 0, 1, 0.5f, 0.5f};
  return bytes_of(p) + bytes_of(idx) + bytes_of(uv);
}

struct GltfParts {
  std::string position_count = "4";
  std::string position_offset = "0";
  std::string index_count = "12";
  std::string buffer_uri = "t.bin";        // empty: the GLB's BIN chunk
  std::string buffer_length = "104";
  std::string nodes = "[{\"mesh\":0}]";
  std::string scene_nodes = "[0]";
  std::string images;                      // e.g. [{"uri":"x.png"}]; with it, uv and a material
  std::size_t image_view_bytes = 0;        // > 0: a fourth buffer view at byte 104 for an embedded image
};

std::string tetra_gltf(const GltfParts& g) {
  const bool textured = !g.images.empty();
  std::string buffer = "{\"byteLength\":" + g.buffer_length +
                       (g.buffer_uri.empty() ? std::string() : ",\"uri\":\"" + g.buffer_uri + "\"") + "}";
  std::string s = "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":" + g.scene_nodes + "}],";
  s += "\"nodes\":" + g.nodes + ",";
  s += std::string("\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0") +
       (textured ? ",\"TEXCOORD_0\":2" : "") + "},\"indices\":1" + (textured ? ",\"material\":0" : "") + "}]}],";
  s += "\"accessors\":[{\"bufferView\":0,\"byteOffset\":" + g.position_offset +
       ",\"componentType\":5126,\"count\":" + g.position_count + ",\"type\":\"VEC3\"}," +
       "{\"bufferView\":1,\"componentType\":5123,\"count\":" + g.index_count + ",\"type\":\"SCALAR\"}," +
       "{\"bufferView\":2,\"componentType\":5126,\"count\":4,\"type\":\"VEC2\"}],";
  s += "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":48},"
       "{\"buffer\":0,\"byteOffset\":48,\"byteLength\":24},{\"buffer\":0,\"byteOffset\":72,\"byteLength\":32}";
  if (g.image_view_bytes)
    s += ",{\"buffer\":0,\"byteOffset\":104,\"byteLength\":" + std::to_string(g.image_view_bytes) + "}";
  s += "],\"buffers\":[" + buffer + "]";
  if (textured)
    s += ",\"images\":" + g.images +
         ",\"textures\":[{\"source\":0}],\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}]";
  return s + "}";
}

void append_u32(std::string& s, std::uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

// A GLB of `json` (padded with spaces) and, when not empty, `bin` (padded with zeros).
std::string glb(std::string json, std::string bin) {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out = "glTF";
  append_u32(out, 2);
  append_u32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  append_u32(out, static_cast<std::uint32_t>(json.size()));
  append_u32(out, 0x4E4F534Au);
  out += json;
  if (!bin.empty()) {
    append_u32(out, static_cast<std::uint32_t>(bin.size()));
    append_u32(out, 0x004E4942u);
    out += bin;
  }
  return out;
}

// A PNG signature and IHDR of w x h RGB, then an IDAT that is not a valid zlib stream: enough
// for a header reader, undecodable as pixels.
std::string png_header_only(std::uint32_t w, std::uint32_t h) {
  auto be32 = [](std::string& s, std::uint32_t v) {
    for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xff);
  };
  std::string png = "\x89PNG\r\n\x1a\n";
  be32(png, 13);
  png += "IHDR";
  be32(png, w);
  be32(png, h);
  png += std::string("\x08\x02\x00\x00\x00", 5);
  be32(png, 0);  // CRC (unchecked by header readers)
  be32(png, 16);
  png += "IDAT";
  png += std::string(16, '\x55');
  be32(png, 0);
  return png;
}

const char* kTetraObj =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\n"
    "f 1/1 3/3 2/2\nf 1/1 2/2 4/4\nf 1/1 4/4 3/3\nf 2/2 3/3 4/4\n";

std::string tetra_ply(const std::string& extra_header) {
  return "ply\nformat ascii 1.0\n" + extra_header +
         "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "property float u\nproperty float v\n"
         "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n0 0 1 0.5 0.5\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}

// A sparse file of `bytes` (no disk blocks).
std::string sparse_file(const std::string& dir, const std::string& name, off_t bytes) {
  const std::string p = dir + "/" + name;
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  EXPECT_GE(fd, 0);
  EXPECT_EQ(::ftruncate(fd, bytes), 0);
  ::close(fd);
  return p;
}

std::string fifo(const std::string& dir, const std::string& name) {
  const std::string p = dir + "/" + name;
  fs::remove(p);
  EXPECT_EQ(::mkfifo(p.c_str(), 0600), 0);
  return p;
}

std::string zero_link(const std::string& dir, const std::string& name) {
  const std::string p = dir + "/" + name;
  fs::remove(p);
  fs::create_symlink("/dev/zero", p);
  return p;
}

}  // namespace

// --- glTF memory safety ------------------------------------------------------------------

TEST(HostileGltf, AccessorCountsNearTwoToTheSixtyFourAreRefused) {
  const std::string dir = temp_dir("hostile_gltf_count");
  write_file(dir, "t.bin", tetra_buffer());
  for (const char* count : {"4611686018427387904", "4611686018427387905", "9223372036854775807",
                            "18446744073709551615", "18446744073709551612"}) {
    GltfParts g;
    g.position_count = count;
    const std::string p = write_file(dir, std::string("c") + count + ".gltf", tetra_gltf(g));
    const Result r = run_bounded("info " + p);
    EXPECT_EQ(r.exit_code, 2) << count << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  }
}

TEST(HostileGltf, AccessorOffsetsNearTwoToTheSixtyFourAreRefused) {
  const std::string dir = temp_dir("hostile_gltf_offset");
  write_file(dir, "t.bin", tetra_buffer());
  for (const char* offset : {"4611686018427387904", "18446744073709551600", "18446744073709551615", "44"}) {
    GltfParts g;
    g.position_offset = offset;
    const std::string p = write_file(dir, std::string("o") + offset + ".gltf", tetra_gltf(g));
    const Result r = run_bounded("info " + p);
    EXPECT_EQ(r.exit_code, 2) << offset << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  }
}

TEST(HostileGltf, AHugeIndexCountIsAnInputError) {
  const std::string dir = temp_dir("hostile_gltf_indices");
  write_file(dir, "t.bin", tetra_buffer());
  for (const char* count : {"9223372036854775808", "2305843009213693952", "1152921504606846976", "13"}) {
    GltfParts g;
    g.index_count = count;
    const Result r = run_bounded("info " + write_file(dir, std::string("i") + count + ".gltf", tetra_gltf(g)));
    EXPECT_EQ(r.exit_code, 2) << count << ": " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
}

TEST(HostileGltf, DeepNestingIsRefusedBeforeTheJsonParser) {
  const std::string dir = temp_dir("hostile_gltf_nesting");
  const std::string deep = std::string(20000, '[') + std::string(20000, ']');
  expect_refusal("info " + write_file(dir, "deep.gltf", "{\"asset\":{\"version\":\"2.0\"},\"extras\":" + deep + "}"),
                 "nests");
  expect_refusal("info " + write_file(dir, "deep.glb", glb("{\"extras\":" + deep + "}", "")), "nests");
  // Brackets inside strings do not count.
  GltfParts g;
  write_file(dir, "t.bin", tetra_buffer());
  std::string ok = tetra_gltf(g);
  ok.insert(ok.size() - 1, ",\"extras\":{\"s\":\"" + std::string(5000, '[') + "\"}");
  EXPECT_EQ(run_bounded("info " + write_file(dir, "strings.gltf", ok)).exit_code, 0);
}

TEST(HostileGltf, AGlbBufferOfLengthZeroIsAnInputError) {
  const std::string dir = temp_dir("hostile_glb_zero");
  GltfParts g;
  g.buffer_uri = "";
  g.buffer_length = "0";
  expect_refusal("info " + write_file(dir, "zero.glb", glb(tetra_gltf(g), std::string(8, '\0'))), "zero.glb");
}

// --- glTF: the walk and the instancing are bounded ----------------------------------------

TEST(HostileGltf, ANodeDagOfTwoToTheFortyVisitsIsRefused) {
  const std::string dir = temp_dir("hostile_gltf_dag");
  write_file(dir, "t.bin", tetra_buffer());
  GltfParts g;
  std::string nodes = "[";
  for (int i = 0; i < 40; ++i) nodes += "{\"children\":[" + std::to_string(i + 1) + "," + std::to_string(i + 1) + "]},";
  nodes += "{\"mesh\":0}]";
  g.nodes = nodes;
  const std::string p = write_file(dir, "dag.gltf", tetra_gltf(g));
  EXPECT_LT(fs::file_size(p), 2000u);
  expect_refusal("info " + p, "node visits", 10);
  // A small DAG (each node listed twice, 4 deep: 16 instances of the mesh) is still read.
  std::string small = "[";
  for (int i = 0; i < 4; ++i) small += "{\"children\":[" + std::to_string(i + 1) + "," + std::to_string(i + 1) + "]},";
  small += "{\"mesh\":0}]";
  g.nodes = small;
  const Result r = run_bounded("info " + write_file(dir, "small.gltf", tetra_gltf(g)) + " --json");
  EXPECT_NE(r.exit_code, 1) << r.err;
  EXPECT_NE(r.exit_code, 137) << r.err;
}

// --- every file a model names: FIFOs, /dev/zero, sparse giants, folders -------------------

TEST(HostileSecondaryFiles, GltfBufferUris) {
  const std::string dir = temp_dir("hostile_gltf_buffers");
  fifo(dir, "pipe.bin");
  zero_link(dir, "zero.bin");
  sparse_file(dir, "huge.bin", off_t(3) << 30);
  fs::create_directories(dir + "/folder.bin");
  const std::pair<const char*, const char*> cases[] = {
      {"pipe.bin", "FIFO"}, {"zero.bin", "character device"}, {"huge.bin", "more than the 104 bytes"}, {"folder.bin", "folder"}};
  for (const auto& [uri, fragment] : cases) {
    GltfParts g;
    g.buffer_uri = uri;
    expect_refusal("info " + write_file(dir, std::string(uri) + ".gltf", tetra_gltf(g)), fragment, 10);
  }
  // A .gltf that names a FIFO as itself.
  expect_refusal("info " + fifo(dir, "model.gltf"), "FIFO", 10);
}

TEST(HostileSecondaryFiles, GltfImageUris) {
  const std::string dir = temp_dir("hostile_gltf_images");
  write_file(dir, "t.bin", tetra_buffer());
  fifo(dir, "pipe.png");
  zero_link(dir, "zero.png");
  sparse_file(dir, "huge.png", off_t(3) << 30);
  fs::create_directories(dir + "/folder.png");
  const std::pair<const char*, const char*> cases[] = {
      {"pipe.png", "FIFO"}, {"zero.png", "character device"}, {"huge.png", "more than"}, {"folder.png", "folder"}};
  for (const auto& [uri, fragment] : cases) {
    GltfParts g;
    g.images = std::string("[{\"uri\":\"") + uri + "\"}]";
    expect_refusal("info " + write_file(dir, std::string(uri) + ".gltf", tetra_gltf(g)), fragment, 10);
  }
}

TEST(HostileSecondaryFiles, ObjMaterialLibrariesAndMaps) {
  const std::string dir = temp_dir("hostile_obj_mtl");
  fifo(dir, "pipe.mtl");
  zero_link(dir, "zero.mtl");
  sparse_file(dir, "huge.mtl", off_t(3) << 30);
  fs::create_directories(dir + "/folder.mtl");
  const std::pair<const char*, const char*> cases[] = {
      {"pipe.mtl", "FIFO"}, {"zero.mtl", "character device"}, {"huge.mtl", "more than"}, {"folder.mtl", "folder"}};
  for (const auto& [mtl, fragment] : cases) {
    const std::string obj = std::string("mtllib ") + mtl + "\nusemtl m\n" + kTetraObj;
    expect_refusal("info " + write_file(dir, std::string(mtl) + ".obj", obj), fragment, 10);
  }
  // map_Kd naming each of them: read by bake, refused before the hull is built.
  fifo(dir, "pipe.png");
  zero_link(dir, "zero.png");
  sparse_file(dir, "huge.png", off_t(3) << 30);
  fs::create_directories(dir + "/folder.png");
  const std::pair<const char*, const char*> maps[] = {
      {"pipe.png", "FIFO"}, {"zero.png", "character device"}, {"huge.png", "more than"}, {"folder.png", "folder"}};
  for (const auto& [png, fragment] : maps) {
    const std::string name = std::string("m_") + png;
    write_file(dir, name + ".mtl", std::string("newmtl m\nmap_Kd ") + png + "\n");
    const std::string obj = "mtllib " + name + ".mtl\nusemtl m\n" + kTetraObj;
    expect_refusal("bake " + write_file(dir, name + ".obj", obj) + " --faces 4 -o " + dir + "/out_" + name, fragment,
                   20);
  }
}

TEST(HostileSecondaryFiles, PlyTextureFileAndTextureOption) {
  const std::string dir = temp_dir("hostile_ply_texture");
  fifo(dir, "pipe.png");
  zero_link(dir, "zero.png");
  sparse_file(dir, "huge.png", off_t(3) << 30);
  fs::create_directories(dir + "/folder.png");
  const std::string plain = write_file(dir, "plain.obj", kTetraObj);
  const std::pair<const char*, const char*> cases[] = {
      {"pipe.png", "FIFO"}, {"zero.png", "character device"}, {"huge.png", "more than"}, {"folder.png", "folder"}};
  for (const auto& [png, fragment] : cases) {
    const std::string ply = write_file(dir, std::string(png) + ".ply", tetra_ply(std::string("comment TextureFile ") + png + "\n"));
    expect_refusal("bake " + ply + " --faces 4 -o " + dir + "/out_ply", fragment, 20);
    expect_refusal("bake " + plain + " --faces 4 --texture " + dir + "/" + png + " -o " + dir + "/out_tex", fragment, 20);
  }
}

TEST(HostileSecondaryFiles, AGiantEmbeddedImageIsNotDecodedByInfo) {
  const std::string dir = temp_dir("hostile_glb_image");
  // A GLB whose image is a 16000 x 16000 PNG header (768 MB as pixels): info never decodes it.
  const std::string png = png_header_only(16000, 16000);
  std::string bin = tetra_buffer() + png;
  GltfParts g;
  g.buffer_uri = "";
  g.buffer_length = std::to_string(bin.size());
  g.images = "[{\"bufferView\":3,\"mimeType\":\"image/png\"}]";
  g.image_view_bytes = png.size();
  const std::string json = tetra_gltf(g);
  const std::string p = write_file(dir, "big.glb", glb(json, bin));
  const Result r = run_bounded("info " + p + " --json", 10);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"embedded\""), std::string::npos) << r.out;
  // A command that uses the texture refuses it by its pixel count, before decoding.
  expect_refusal("bake " + p + " --faces 4 -o " + dir + "/out", "pixels", 20);
}

TEST(HostileGltf, ABinChunkRunningPastTheFileIsRefused) {
  const std::string dir = temp_dir("hostile_glb_bin_chunk");
  GltfParts g;
  g.buffer_uri = "";
  const std::string good = glb(tetra_gltf(g), tetra_buffer());
  const std::size_t bin_at = 20 + (good[12] & 0xff) + 256 * (good[13] & 0xff);
  EXPECT_EQ(run_bounded("info " + write_file(dir, "good.glb", good)).exit_code, 0);
  // The payload's length grown by 4 and by 8: the chunk's header plus payload then end past
  // the declared length (a check without the 8-byte header lets the second one through).
  for (const std::uint32_t extra : {4u, 8u}) {
    std::string bad = good;
    std::uint32_t payload;
    std::memcpy(&payload, bad.data() + bin_at, 4);
    payload += extra;
    std::memcpy(&bad[bin_at], &payload, 4);
    expect_refusal("info " + write_file(dir, "bin" + std::to_string(extra) + ".glb", bad), "binary chunk");
  }
  // A second chunk cut inside its own header.
  std::string cut = good.substr(0, bin_at + 4);
  const std::uint32_t length = static_cast<std::uint32_t>(cut.size());
  std::memcpy(&cut[8], &length, 4);
  expect_refusal("info " + write_file(dir, "cut.glb", cut), "second chunk");
}

TEST(HostileGltf, AnImageViewPastItsBufferIsRefused) {
  const std::string dir = temp_dir("hostile_glb_image_view");
  // The image's buffer view starts inside the buffer and ends past it, or starts past it: the
  // image is never read out of its buffer.
  const std::string png = png_header_only(4, 4);
  const std::string bin = tetra_buffer() + png;
  for (const std::size_t view_bytes : {png.size() + 4096, std::size_t(1) << 31, png.size()}) {
    GltfParts g;
    g.buffer_uri = "";
    g.buffer_length = std::to_string(bin.size());
    g.images = "[{\"bufferView\":3,\"mimeType\":\"image/png\"}]";
    g.image_view_bytes = view_bytes;
    const std::string name = "view" + std::to_string(view_bytes) + ".glb";
    const std::string p = write_file(dir, name, glb(tetra_gltf(g), bin));
    if (view_bytes == png.size()) {
      // The same file with a view that fits is read.
      EXPECT_EQ(run_bounded("info " + p).exit_code, 0) << p;
    } else {
      expect_refusal("info " + p, "reaches past the end of its buffer");
    }
  }
}

// --- PLY: header checks are linear ---------------------------------------------------------

TEST(HostilePly, TwoHundredThousandElementsAreCheckedQuickly) {
  const std::string dir = temp_dir("hostile_ply_elements");
  std::string header;
  header.reserve(200000 * 20);
  for (int i = 0; i < 200000; ++i) header += "element e" + std::to_string(i) + " 0\n";
  const std::string ply = tetra_ply(header);
  const Result r = run_bounded("info " + write_file(dir, "many.ply", ply), 10);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  expect_refusal("info " + write_file(dir, "dup.ply", tetra_ply(header + "element e7 0\n")), "a second element", 10);
}

// --- numbers out of range before any cast ---------------------------------------------------

TEST(HostileNumbers, ATinyWeldEpsilonIsRefused) {
  expect_refusal("info builtin:sphere --weld-epsilon 1e-30", "weld epsilon");
  expect_refusal("info builtin:sphere --weld-epsilon 1e-300", "weld epsilon");
  expect_refusal("info builtin:sphere --weld-epsilon -0.5", "--weld-epsilon");
  EXPECT_EQ(run_bounded("info builtin:sphere --weld-epsilon 1e-6").exit_code, 0);
}

TEST(HostileNumbers, OptionNumbersBeyondTheirTypeAreRefused) {
  expect_refusal("render builtin:sphere --mode original --eye 0,0,3 --size 99999999999x4 -o x.png", "--size");
  expect_refusal("render builtin:sphere --mode original --eye 0,0,3 --size 4294967297x100 -o x.png", "--size");
  expect_refusal("hull builtin:sphere --faces 99999999999999999999999 -o x.obj", "--faces");
  expect_refusal("hull builtin:sphere --faces -9223372036854775808 -o x.obj", "--faces");
  expect_refusal("silhouette builtin:sphere --views 1e300", "--views");
  expect_refusal("bake builtin:sphere --faces 100 --texels 1e300 -o x", "--texels");
}

// --- the one-line contract ----------------------------------------------------------------

TEST(HostileMessages, APathWithANewlineGivesOneLine) {
  const std::string dir = temp_dir("hostile_newline");
  expect_refusal("info " + sh_quote(dir + "/two\nlines.obj"), "no such file");
  expect_refusal("info " + sh_quote(dir + "/cr\r\nlf.obj"), "no such file");
  // A file whose name holds a newline and whose content is garbage.
  expect_refusal("info " + sh_quote(write_file(dir, "bad\nname.ply", "not a ply")), "not a PLY file");
}

TEST(HostileMessages, EscapeAndCarriageReturnBytesNeverReachTheTerminal) {
  const std::string dir = temp_dir("hostile_escape");
  GltfParts g;
  g.buffer_uri = "\\u001b[31mred\\u001b]0;title\\u0007\\rover.bin";
  const Result r = run_bounded("info " + write_file(dir, "esc.gltf", tetra_gltf(g)));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\x07'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  expect_refusal("info " + sh_quote(dir + "/\x1b[2Jwipe\x9b" + "1m.obj"), "\\x1b");
}

TEST(HostileMessages, AMismatchedDataUriIsNotRepeatedInFull) {
  const std::string dir = temp_dir("hostile_data_uri");
  GltfParts g;
  const std::string payload(4000, 'A');
  g.buffer_uri = "data:application/octet-stream;base64," + payload;
  g.buffer_length = "104";
  const Result r = run_bounded("info " + write_file(dir, "uri.gltf", tetra_gltf(g)));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_LT(r.err.size(), 600u) << r.err;
}

// --- killed writes ---------------------------------------------------------------------------

namespace {

// A pid that is not alive: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t p = ::fork();
  if (p == 0) std::_Exit(0);
  int st = 0;
  ::waitpid(p, &st, 0);
  return p;
}

std::vector<std::string> temporaries_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(".tmp-", 0) == 0) out.push_back(n);
  }
  return out;
}

// Starts silclip with `args` (argv words), kills it with SIGKILL after `ms` milliseconds.
void run_and_kill(const std::vector<std::string>& args, int ms) {
  const pid_t p = ::fork();
  if (p == 0) {
    const int devnull = ::open("/dev/null", O_RDWR);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(SILCLIP_BINARY));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(SILCLIP_BINARY, argv.data());
    std::_Exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
  ::kill(p, SIGKILL);
  int st = 0;
  ::waitpid(p, &st, 0);
}

bool complete_glb(const std::string& path) {
  const std::string b = slurp(path);
  if (b.size() < 12 || b.compare(0, 4, "glTF") != 0) return false;
  std::uint32_t len = 0;
  std::memcpy(&len, b.data() + 8, 4);
  return len == b.size();
}

}  // namespace

TEST(HostileWrites, KilledWritesLeaveNoPartialDestinationAndTheNextWriteCleansUp) {
  const std::string dir = temp_dir("hostile_kill");
  const std::string glb_out = dir + "/out.glb", obj_out = dir + "/hull.obj", bake_out = dir + "/bake";
  fs::create_directories(bake_out);
  const std::vector<std::string> export_args = {"export", "builtin:sphere?level=3", "--faces", "200", "--texels", "64", "-o",
                                                glb_out};
  for (int ms : {30, 150, 400, 900}) {
    run_and_kill(export_args, ms);
    if (fs::exists(glb_out)) {
      EXPECT_TRUE(complete_glb(glb_out)) << "partial destination after " << ms << " ms";
    }
    run_and_kill({"hull", "builtin:sphere?level=3", "--faces", "100", "-o", obj_out}, ms);
    if (fs::exists(obj_out)) {
      const std::string t = slurp(obj_out);
      EXPECT_TRUE(!t.empty() && t.back() == '\n') << "partial hull after " << ms << " ms";
    }
    run_and_kill({"bake", "builtin:sphere?level=3", "--faces", "200", "--texels", "64", "-o", bake_out}, ms);
  }
  // Stale temporaries of dead processes, as a kill -9 mid-write leaves them, and one of a live
  // process (this one), which must stay.
  const pid_t dead = dead_pid();
  const std::string stale = ".tmp-" + std::to_string(dead) + "-0-out.glb";
  write_file(dir, stale, "glTF partial");
  const std::string stale_obj = ".tmp-" + std::to_string(dead) + "-3-hull.obj";
  write_file(dir, stale_obj, "v 0 0");
  write_file(dir, ".tmp-probe-" + std::to_string(dead) + "-0", "");
  const std::string live = ".tmp-" + std::to_string(::getpid()) + "-0-out.glb";
  write_file(dir, live, "in progress");

  const Result e = run_bounded("export 'builtin:sphere?level=3' --faces 200 --texels 64 -o " + glb_out, 120);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_TRUE(complete_glb(glb_out));
  const Result h = run_bounded("hull 'builtin:sphere?level=3' --faces 100 -o " + obj_out, 120);
  ASSERT_EQ(h.exit_code, 0) << h.err;
  const Result b = run_bounded("bake 'builtin:sphere?level=3' --faces 200 --texels 64 -o " + bake_out, 120);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  std::vector<std::string> left = temporaries_in(dir);
  for (const auto& n : temporaries_in(bake_out)) left.push_back("bake/" + n);
  EXPECT_EQ(left, std::vector<std::string>{live});
}
