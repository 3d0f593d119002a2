// Tests of the glTF export: bake/tangent_space_map (the frames, and the baked normals recovered
// by glTF's own reconstruction rule), io/baked_hull_gltf (the GLB read back by tinygltf: its
// accessors, material, images, and positions kept exact far from the origin), and
// `silclip export` as a user meets it.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "bake/bake_maps.h"
#include "bake/atlas_dilation.h"
#include "bake/tangent_space_map.h"
#include "hull/progressive_hull.h"
#include "io/baked_hull_gltf.h"
#include "io/image_io.h"
#include "io/png_encode.h"
#include "mesh/builtin_models.h"
#include "core/input_error.h"
#include "mesh/load_mesh.h"
#include "test_support.h"

using namespace silclip;

namespace {

double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
void cross3(const double* a, const double* b, double* c) {
  c[0] = a[1] * b[2] - a[2] * b[1], c[1] = a[2] * b[0] - a[0] * b[2], c[2] = a[0] * b[1] - a[1] * b[0];
}

RawMesh sphere_model() {
  LoadOptions lo;
  lo.require_closed = true;
  return load_mesh("builtin:sphere", lo).mesh;
}

// glTF 2.0's reconstruction: n = normalize(x·T + y·B + z·N), B = cross(N, T)·w, (x, y, z) = 2·rgb − 1.
void gltf_normal(const std::uint8_t* rgb, const float* N, const float* T, double* n) {
  const double nd[3] = {N[0], N[1], N[2]}, td[3] = {T[0], T[1], T[2]};
  double b[3];
  cross3(nd, td, b);
  double c[3];
  for (int k = 0; k < 3; ++k) c[k] = 2.0 * rgb[k] / 255.0 - 1.0;
  for (int k = 0; k < 3; ++k) n[k] = c[0] * td[k] + c[1] * T[3] * b[k] + c[2] * nd[k];
  const double len = std::sqrt(dot3(n, n));
  for (int k = 0; k < 3; ++k) n[k] /= len;
}

// T along dP/du and B = cross(N, T)·w along −dP/dv (toward the image's top row, glTF's "+Y
// up"): for each edge from corner 0, the edge's component along T has the sign of its step in
// u, along B the opposite sign of its step in v.
void expect_frame_follows_uv(const RawMesh& mesh, const AtlasLayout& L, const FaceTangentFrames& fr, std::size_t f) {
  const float* N = &fr.normal[3 * f];
  const float* T = &fr.tangent[4 * f];
  const double n[3] = {N[0], N[1], N[2]}, t[3] = {T[0], T[1], T[2]};
  EXPECT_NEAR(dot3(n, n), 1.0, 1e-6);
  EXPECT_NEAR(dot3(t, t), 1.0, 1e-6);
  EXPECT_NEAR(dot3(n, t), 0.0, 1e-6);
  ASSERT_TRUE(T[3] == 1.0f || T[3] == -1.0f);
  double p[3][3], uv[3][2];
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 3; ++k) p[c][k] = mesh.positions[3 * mesh.triangles[3 * f + c] + k];
    for (int k = 0; k < 2; ++k) uv[c][k] = L.corners_uv[6 * f + 2 * c + k];
  }
  double b[3];
  cross3(n, t, b);
  for (double& x : b) x *= T[3];
  for (int c = 1; c < 3; ++c) {
    const double e[3] = {p[c][0] - p[0][0], p[c][1] - p[0][1], p[c][2] - p[0][2]};
    const double du = uv[c][0] - uv[0][0], dv = uv[c][1] - uv[0][1];
    if (std::fabs(du) > 1e-9) {
      EXPECT_GT(dot3(e, t) * du, 0) << "face " << f << " corner " << c;
    }
    if (std::fabs(dv) > 1e-9) {
      EXPECT_LT(dot3(e, b) * dv, 0) << "face " << f << " corner " << c;
    }
  }
}

tinygltf::Model read_glb(const std::string& bytes) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<unsigned int>(bytes.size()));
  EXPECT_TRUE(ok) << err;
  EXPECT_TRUE(warn.empty()) << warn;
  return model;
}

// The colour type in a PNG's IHDR chunk (byte 25 of the file): 2 RGB, 6 RGBA.
int png_colour_type(const unsigned char* png) {
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (std::memcmp(png, signature, 8) != 0 || std::memcmp(png + 12, "IHDR", 4) != 0) return -1;
  return png[25];
}

template <typename T>
std::vector<T> accessor_data(const tinygltf::Model& m, int index, int components) {
  const tinygltf::Accessor& a = m.accessors.at(index);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  std::vector<T> out(a.count * components);
  std::memcpy(out.data(), m.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset, out.size() * sizeof(T));
  return out;
}

}  // namespace

TEST(TangentSpaceMap, FramesAreOrthonormalAndFollowTheAtlasUv) {
  const RawMesh coarse = outer_hull_mesh(sphere_model(), 200);
  const AtlasLayout L = build_atlas_layout(coarse.face_count(), 128);
  const FaceTangentFrames fr = face_tangent_frames(coarse, L);
  for (std::size_t f = 0; f < coarse.face_count(); ++f) expect_frame_follows_uv(coarse, L, fr, f);
}

TEST(TangentSpaceMap, AMirroredTileFlipsTheHandedness) {
  // One face, two layouts: the tile as built, and with the tile's corners 1 and 2 swapped (a
  // mirrored map). w changes sign, and both frames still follow their uv.
  RawMesh tri;
  tri.positions = {0, 0, 0, 2, 0, 0, 0, 1, 0};
  tri.triangles = {0, 1, 2};
  AtlasLayout L = build_atlas_layout(1, 64);
  const FaceTangentFrames a = face_tangent_frames(tri, L);
  expect_frame_follows_uv(tri, L, a, 0);
  std::swap(L.corners_uv[2], L.corners_uv[4]);
  std::swap(L.corners_uv[3], L.corners_uv[5]);
  const FaceTangentFrames b = face_tangent_frames(tri, L);
  expect_frame_follows_uv(tri, L, b, 0);
  EXPECT_EQ(a.tangent[3], -b.tangent[3]);
  EXPECT_NEAR(a.normal[2], 1.0f, 1e-7);
}

TEST(TangentSpaceMap, GltfsReconstructionGivesBackTheBakedNormals) {
  const RawMesh original = sphere_model();
  const RawMesh coarse = outer_hull_mesh(original, 200);
  BakeOptions o;
  o.texels_per_face = 128;
  const BakeResult r = bake_maps(original, coarse, o);
  const FaceTangentFrames fr = face_tangent_frames(coarse, r.layout);
  const std::vector<std::uint8_t> map = tangent_space_normal_map(r.layout, r.normals, fr);
  ASSERT_EQ(map.size(), r.normal_map.size());
  double worst = 0;
  std::size_t checked = 0, perturbed = 0;
  for (const TexelSample& s : texel_samples(r.layout)) {
    const std::size_t px = static_cast<std::size_t>(s.y) * r.layout.width + s.x;
    const double baked[3] = {r.normals[3 * px], r.normals[3 * px + 1], r.normals[3 * px + 2]};
    if (dot3(baked, baked) == 0) continue;
    double n[3];
    gltf_normal(&map[4 * px], &fr.normal[3 * s.face], &fr.tangent[4 * s.face], n);
    worst = std::max(worst, std::acos(std::min(1.0, dot3(n, baked))));
    ++checked;
    perturbed += map[4 * px] != 128 || map[4 * px + 1] != 128;
  }
  ASSERT_GT(checked, r.layout.face_count() * 64);
  // 8 bits per channel: at most about half a step (1/255) off per component.
  EXPECT_LT(worst * 180 / M_PI, 0.6);
  // The sphere's smooth normals differ from the flat faces': the map is not flat.
  EXPECT_GT(perturbed, checked / 2);
}

TEST(BakedHullGltf, TheGlbReadsBackWithItsAttributesMaterialAndMaps) {
  RawMesh original = sphere_model();
  // Vertex colours, so that the bake has a colour map.
  original.colors.resize(4 * original.vertex_count());
  for (std::size_t v = 0; v < original.vertex_count(); ++v)
    for (int k = 0; k < 4; ++k)
      original.colors[4 * v + k] = k == 3 ? 1.0f : static_cast<float>(0.5 + 0.5 * original.positions[3 * v + k]);
  const RawMesh coarse = outer_hull_mesh(original, 120);
  BakeOptions o;
  o.texels_per_face = 64;
  const BakeResult r = bake_maps(original, coarse, o);
  ASSERT_FALSE(r.color_map.empty());
  const std::string glb = baked_hull_glb(coarse, r, "sphere");
  ASSERT_EQ(glb.compare(0, 4, "glTF"), 0);
  const tinygltf::Model m = read_glb(glb);
  ASSERT_EQ(m.meshes.size(), 1u);
  ASSERT_EQ(m.meshes[0].primitives.size(), 1u);
  const tinygltf::Primitive& p = m.meshes[0].primitives[0];
  for (const char* a : {"POSITION", "NORMAL", "TANGENT", "TEXCOORD_0"}) ASSERT_TRUE(p.attributes.count(a)) << a;
  const std::size_t nf = coarse.face_count();
  EXPECT_EQ(m.accessors[p.attributes.at("POSITION")].count, 3 * nf);
  EXPECT_EQ(m.accessors[p.attributes.at("POSITION")].minValues.size(), 3u);  // required by glTF
  // Positions: the node's translation plus the stored floats give the hull's corners back.
  ASSERT_EQ(m.nodes.size(), 1u);
  ASSERT_EQ(m.nodes[0].translation.size(), 3u);
  const std::vector<float> pos = accessor_data<float>(m, p.attributes.at("POSITION"), 3);
  for (std::size_t c = 0; c < 3 * nf; ++c)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(pos[3 * c + k] + m.nodes[0].translation[k], coarse.positions[3 * coarse.triangles[c] + k], 1e-6);
  // The material: normal map and base colour, both PNG in the binary chunk, decoded by tinygltf.
  ASSERT_EQ(m.materials.size(), 1u);
  const tinygltf::Material& mat = m.materials[0];
  ASSERT_GE(mat.normalTexture.index, 0);
  ASSERT_GE(mat.pbrMetallicRoughness.baseColorTexture.index, 0);
  const FaceTangentFrames fr = face_tangent_frames(coarse, r.layout);
  std::vector<std::uint8_t> expect_normal = tangent_space_normal_map(r.layout, r.normals, fr);
  dilate_atlas(r.layout, expect_normal.data());  // the file's map is dilated for mipmaps
  const auto check_image = [&](int texture, const std::vector<std::uint8_t>& expect) {
    const tinygltf::Image& img = m.images.at(m.textures.at(texture).source);
    EXPECT_EQ(img.mimeType, "image/png");
    EXPECT_GE(img.bufferView, 0);
    ASSERT_EQ(img.width, r.layout.width);
    ASSERT_EQ(img.height, r.layout.height);
    ASSERT_GE(img.component, 3);
    // Both maps are opaque: the PNG holds RGB, and its RGB is the map's, byte for byte.
    const std::size_t n = static_cast<std::size_t>(img.width) * img.height, c = img.component;
    ASSERT_EQ(img.image.size(), c * n);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) differ += img.image[c * i + k] != expect[4 * i + k];
    EXPECT_EQ(differ, 0u) << "the PNG is not the map";
    const tinygltf::BufferView& v = m.bufferViews.at(img.bufferView);
    EXPECT_EQ(png_colour_type(m.buffers.at(v.buffer).data.data() + v.byteOffset), 2) << "opaque maps are RGB";
  };
  check_image(mat.normalTexture.index, expect_normal);
  check_image(mat.pbrMetallicRoughness.baseColorTexture.index, r.color_map);
  const tinygltf::Sampler& s = m.samplers.at(m.textures.at(mat.normalTexture.index).sampler);
  EXPECT_EQ(s.minFilter, TINYGLTF_TEXTURE_FILTER_LINEAR);  // no mipmaps unless asked for (--mipmaps)
  EXPECT_EQ(s.magFilter, TINYGLTF_TEXTURE_FILTER_LINEAR);
  EXPECT_EQ(s.wrapS, TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE);
}

TEST(BakedHullGltf, FarFromTheOriginThePositionsKeepTheirPrecision) {
  RawMesh coarse = outer_hull_mesh(sphere_model(), 100);
  for (std::size_t v = 0; v < coarse.vertex_count(); ++v) coarse.positions[3 * v] += 1e6, coarse.positions[3 * v + 2] -= 3e6;
  BakeResult fake;
  fake.layout = build_atlas_layout(coarse.face_count(), 16);
  fake.normals.assign(3 * static_cast<std::size_t>(fake.layout.width) * fake.layout.height, 0.0f);
  const tinygltf::Model m = read_glb(baked_hull_glb(coarse, fake, "far"));
  const tinygltf::Primitive& p = m.meshes[0].primitives[0];
  const std::vector<float> pos = accessor_data<float>(m, p.attributes.at("POSITION"), 3);
  double worst = 0;
  for (std::size_t c = 0; c < pos.size() / 3; ++c)
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::fabs(pos[3 * c + k] + m.nodes[0].translation[k] - coarse.positions[3 * coarse.triangles[c] + k]));
  // Float positions at 1e6 would be 0.06 apart; relative to the centre they stay within 1e-6 of
  // the unit sphere's size.
  EXPECT_LT(worst, 1e-6);
}

TEST(BakedHullGltf, ABakeOfAnotherHullIsRefused) {
  const RawMesh coarse = outer_hull_mesh(sphere_model(), 100);
  BakeResult other;
  other.layout = build_atlas_layout(50, 16);
  EXPECT_THROW(baked_hull_glb(coarse, other, "x"), InputError);
  BakeResult wrong_maps;  // the right layout, maps of another size
  wrong_maps.layout = build_atlas_layout(coarse.face_count(), 16);
  wrong_maps.normals.assign(3, 0.0f);
  EXPECT_THROW(baked_hull_glb(coarse, wrong_maps, "x"), InputError);
}

TEST(BakedHullGltf, NamesAreWrittenAsPrintableAscii) {
  // A name made of a file name's bytes, not UTF-8: nlohmann would throw on it.
  const RawMesh coarse = outer_hull_mesh(sphere_model(), 100);
  BakeResult fake;
  fake.layout = build_atlas_layout(coarse.face_count(), 16);
  fake.normals.assign(3 * static_cast<std::size_t>(fake.layout.width) * fake.layout.height, 0.0f);
  const tinygltf::Model m = read_glb(baked_hull_glb(coarse, fake, "caf\xe9\n"));
  EXPECT_EQ(m.meshes.at(0).name, "caf__");
  EXPECT_EQ(read_glb(baked_hull_glb(coarse, fake, "")).meshes.at(0).name, "silclip");
}

TEST(CliExport, WritesAGlbThatSilclipReadsBack) {
  const std::string dir = silclip_test::temp_dir("cli_export");
  const auto r = silclip_test::run_silclip("export builtin:sphere --faces 100 --texels 64 -o " + dir + "/s.glb --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"faces", "width", "height", "bytes", "color_map", "hull_s", "bake_s", "time_s", "peak_rss_mb"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["faces"].get<int>(), 100);
  ASSERT_TRUE(std::filesystem::exists(dir + "/s.glb"));
  EXPECT_EQ(std::filesystem::file_size(dir + "/s.glb"), j["bytes"].get<std::size_t>());
  // No temporary file left beside it.
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  const auto info = silclip_test::run_silclip("info " + dir + "/s.glb --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["faces"].get<int>(), 100);
}

TEST(CliExport, BadUsage) {
  const std::string dir = silclip_test::temp_dir("cli_export_bad");
  const std::vector<silclip_test::UsageCase> cases = {
      {"export builtin:sphere -o " + dir + "/s.glb", "--faces"},
      {"export builtin:sphere --faces 100", "-o OUT.glb or OUT.gltf"},
      {"export builtin:sphere --faces 100 -o " + dir + "/s.obj", "writes .glb or .gltf"},
      {"export builtin:sphere --faces 100 -o " + dir + "/missing/s.glb", "does not exist"},
      {"export builtin:sphere --faces 100 --sampler ray -o " + dir + "/s.glb", "normal or closest"},
      {"export builtin:sphere --faces 2 -o " + dir + "/s.glb", "--faces"},
      {"export " + dir + "/none.obj --faces 100 -o " + dir + "/s.glb", "none.obj"},
      {"export builtin:sphere --faces 100 -o " + dir, "writes .glb"},
      // Too large an atlas is refused before the hull is built.
      {"export builtin:knot --faces 100000 --texels 1048576 -o " + dir + "/k.glb", "16384"},
  };
  silclip_test::expect_one_line_errors(cases);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  // A folder named like the output: refused before any work, and left alone.
  std::filesystem::create_directory(dir + "/d.glb");
  const auto r = silclip_test::run_silclip("export builtin:sphere --faces 100 -o " + dir + "/d.glb");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is a folder"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/d.glb"));
}

TEST(CliExport, AFileNameThatIsNotUtf8) {
  // Linux file names are bytes: the mesh's name in the GLB and the JSON on stdout stay valid.
  const std::string dir = silclip_test::temp_dir("cli_export_name");
  const auto obj = silclip_test::run_silclip("hull builtin:sphere --faces 200 -o " + dir + "/s.obj");
  ASSERT_EQ(obj.exit_code, 0) << obj.err;
  const std::string odd = dir + "/caf\xe9 \xff.obj";
  std::filesystem::rename(dir + "/s.obj", odd);
  const auto r = silclip_test::run_silclip("export '" + odd + "' --faces 100 --texels 32 -o " + dir + "/s.glb --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NO_THROW(nlohmann::json::parse(r.out));
  std::ifstream f(dir + "/s.glb", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const tinygltf::Model m = read_glb(bytes);
  ASSERT_EQ(m.meshes.size(), 1u);
  EXPECT_EQ(m.meshes[0].name, "caf_ _");
}

namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

std::vector<std::string> file_names(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The triangles of a node's mesh (one primitive, unindexed corners).
std::size_t node_faces(const tinygltf::Model& m, int node) {
  const tinygltf::Primitive& p = m.meshes.at(m.nodes.at(node).mesh).primitives.at(0);
  return m.accessors.at(p.attributes.at("POSITION")).count / 3;
}

// A 12 x 8 torus (192 faces, genus 1) as OBJ in dir; returns its path.
std::string torus_obj(const std::string& dir) {
  std::string obj;
  const int n = 12, m = 8;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m, rho = 1.0 + 0.4 * std::cos(v);
      obj += "v " + std::to_string(rho * std::cos(u)) + " " + std::to_string(rho * std::sin(u)) + " " +
             std::to_string(0.4 * std::sin(v)) + "\n";
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const int a = i * m + j + 1, b = (i + 1) % n * m + j + 1, c = (i + 1) % n * m + (j + 1) % m + 1,
                d = i * m + (j + 1) % m + 1;
      obj += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\nf " +
             std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
    }
  return silclip_test::write_file(dir, "torus.obj", obj);
}

const char* const kLodModel = "builtin:sphere?level=4";  // 5,120 faces

}  // namespace

TEST(PngEncode, OpaqueImagesAreRgbAndEveryImageDecodesToItsPixels) {
  const std::string dir = silclip_test::temp_dir("png_encode");
  const int w = 33, h = 17;
  std::vector<std::uint8_t> px(4 * w * h);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(i * 37 + 11);
  const std::string opaque = encode_png_rgba8(w, h, px.data());
  EXPECT_EQ(png_colour_type(reinterpret_cast<const unsigned char*>(opaque.data())), 2);
  px[4 * 5 + 3] = 254;  // one texel not opaque: RGBA
  const std::string alpha = encode_png_rgba8(w, h, px.data());
  EXPECT_EQ(png_colour_type(reinterpret_cast<const unsigned char*>(alpha.data())), 6);
  for (const std::string* png : {&opaque, &alpha}) {
    const std::string path = silclip_test::write_file(dir, png == &opaque ? "o.png" : "a.png", *png);
    const ImageRGBA8 back = read_image_rgba8(path);
    ASSERT_EQ(back.width, w);
    ASSERT_EQ(back.height, h);
    EXPECT_EQ(back.file_channels, png == &opaque ? 3 : 4);
    std::vector<std::uint8_t> expect = px;
    if (png == &opaque) expect[4 * 5 + 3] = 255;
    EXPECT_TRUE(back.pixels == expect);
  }
  EXPECT_THROW(encode_png_rgba8(0, 4, px.data()), InputError);
}

TEST(BakedHullGltf, AColourMapWithAlphaStaysRgba) {
  const RawMesh coarse = outer_hull_mesh(sphere_model(), 100);
  BakeResult fake;
  fake.layout = build_atlas_layout(coarse.face_count(), 16);
  const std::size_t n = static_cast<std::size_t>(fake.layout.width) * fake.layout.height;
  fake.normals.assign(3 * n, 0.0f);
  fake.color_map.assign(4 * n, 200);  // alpha 200: translucent where written
  fake.normals[3 * 7 + 2] = 1.0f;      // one texel written
  const tinygltf::Model unwritten_only = read_glb(baked_hull_glb(coarse, fake, "a"));
  fake.normals[3 * 7 + 2] = 0.0f;
  const tinygltf::Image& c0 = unwritten_only.images.at(1);
  EXPECT_EQ(png_colour_type(unwritten_only.buffers[0].data.data() + unwritten_only.bufferViews.at(c0.bufferView).byteOffset), 6);
  // Alpha below 255 on texels the bake never wrote only: the map counts as opaque, RGB.
  for (std::size_t i = 0; i < n; ++i) fake.color_map[4 * i + 3] = i == 7 ? 255 : 0;
  fake.normals[3 * 7 + 2] = 1.0f;
  const tinygltf::Model opaque = read_glb(baked_hull_glb(coarse, fake, "a"));
  EXPECT_EQ(png_colour_type(opaque.buffers[0].data.data() + opaque.bufferViews.at(opaque.images.at(1).bufferView).byteOffset), 2);
  fake.color_map.assign(4 * n, 200);
  for (std::size_t i = 0; i < n; ++i) fake.normals[3 * i + 2] = 1.0f;  // every texel written, alpha 200
  const tinygltf::Model m = read_glb(baked_hull_glb(coarse, fake, "a"));
  ASSERT_EQ(m.images.size(), 2u);
  const tinygltf::Image& color = m.images.at(m.textures.at(m.materials[0].pbrMetallicRoughness.baseColorTexture.index).source);
  const tinygltf::BufferView& v = m.bufferViews.at(color.bufferView);
  EXPECT_EQ(png_colour_type(m.buffers[0].data.data() + v.byteOffset), 6);
  const tinygltf::Image& normal = m.images.at(m.textures.at(m.materials[0].normalTexture.index).source);
  EXPECT_EQ(png_colour_type(m.buffers[0].data.data() + m.bufferViews.at(normal.bufferView).byteOffset), 2);
}

TEST(CliExport, LodFileHoldsEveryLevelAsMsftLodAlternatives) {
  const std::string dir = silclip_test::temp_dir("cli_export_lod");
  const auto r = silclip_test::run_silclip(std::string("export ") + kLodModel +
                                           " --lod 100,400,1600 --texels 32 -o " + dir + "/l.glb --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["levels"].size(), 3u);
  const std::size_t expect_faces[3] = {1600, 400, 100};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(j["levels"][i]["faces_requested"].get<std::size_t>(), expect_faces[i]);
    EXPECT_EQ(j["levels"][i]["faces"].get<std::size_t>(), expect_faces[i]);
    EXPECT_GT(j["levels"][i]["deviation"].get<double>(), 0);
  }
  EXPECT_EQ(j["lod"], "MSFT_lod");
  const tinygltf::Model m = read_glb(read_bytes(dir + "/l.glb"));
  ASSERT_EQ(m.meshes.size(), 3u);
  ASSERT_EQ(m.materials.size(), 3u);
  ASSERT_EQ(m.images.size(), 3u);  // a normal map per level; the sphere has no colours
  ASSERT_EQ(m.nodes.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(node_faces(m, i), expect_faces[i]);
    // Each level its own material and its own map, of its own atlas's size.
    const tinygltf::Mesh& mesh = m.meshes.at(m.nodes[i].mesh);
    EXPECT_EQ(mesh.primitives[0].material, i);
    const tinygltf::Image& img = m.images.at(m.textures.at(m.materials.at(i).normalTexture.index).source);
    EXPECT_EQ(img.width, j["levels"][i]["width"].get<int>());
  }
  // The finest node is the scene's only node and names the coarser ones, finer to coarser.
  ASSERT_EQ(m.scenes.size(), 1u);
  EXPECT_EQ(m.scenes[0].nodes, std::vector<int>{0});
  ASSERT_TRUE(m.nodes[0].extensions.count("MSFT_lod"));
  const tinygltf::Value& ids = m.nodes[0].extensions.at("MSFT_lod").Get("ids");
  ASSERT_TRUE(ids.IsArray());
  ASSERT_EQ(ids.ArrayLen(), 2u);
  EXPECT_EQ(ids.Get(0).GetNumberAsInt(), 1);
  EXPECT_EQ(ids.Get(1).GetNumberAsInt(), 2);
  const tinygltf::Value& cov = m.nodes[0].extras.Get("MSFT_screencoverage");
  ASSERT_TRUE(cov.IsArray());
  ASSERT_EQ(cov.ArrayLen(), 3u);
  double previous = 2;
  for (int i = 0; i < 3; ++i) {
    const double c = cov.Get(i).GetNumberAsDouble();
    EXPECT_GT(c, 0);
    EXPECT_LE(c, 1);
    EXPECT_LT(c, previous) << "coarser levels are for smaller coverages";
    EXPECT_NEAR(c, j["levels"][i]["screen_coverage"].get<double>(), 1e-12);
    previous = c;
  }
  EXPECT_NE(std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), "MSFT_lod"), m.extensionsUsed.end());
  EXPECT_TRUE(m.extensionsRequired.empty());
  // --lod-nodes: one node per level, each the only node of its own scene, no extension.
  const auto n = silclip_test::run_silclip(std::string("export ") + kLodModel +
                                           " --lod 100,400,1600 --lod-nodes --texels 32 -o " + dir + "/n.glb --json");
  ASSERT_EQ(n.exit_code, 0) << n.err;
  const tinygltf::Model mn = read_glb(read_bytes(dir + "/n.glb"));
  ASSERT_EQ(mn.scenes.size(), 3u);
  EXPECT_EQ(mn.defaultScene, 0);
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(mn.scenes[i].nodes.size(), 1u);
    EXPECT_EQ(node_faces(mn, mn.scenes[i].nodes[0]), expect_faces[i]);
    EXPECT_TRUE(mn.nodes[i].extensions.empty());
  }
  EXPECT_TRUE(mn.extensionsUsed.empty());
  // silclip reads the file's default scene: the finest level.
  const auto info = silclip_test::run_silclip("info " + dir + "/l.glb --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["faces"].get<int>(), 1600);
}

TEST(CliExport, GltfSetIsReadBackBySilclipAndTinygltf) {
  const std::string dir = silclip_test::temp_dir("cli_export_gltf");
  // A name with a space: the URIs are percent-encoded, the files keep the name.
  const auto r = silclip_test::run_silclip("export builtin:sphere --faces 100 --texels 64 --mipmaps -o '" + dir + "/a b.gltf' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(file_names(dir), (std::vector<std::string>{"a b.bin", "a b.gltf", "a b_normal.png"}));
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 3u);
  std::size_t total = 0;
  for (const auto& f : j["files"]) {
    EXPECT_EQ(std::filesystem::file_size(f["path"].get<std::string>()), f["bytes"].get<std::size_t>());
    total += f["bytes"].get<std::size_t>();
  }
  EXPECT_EQ(j["bytes"].get<std::size_t>(), total);
  const std::string json = read_bytes(dir + "/a b.gltf");
  EXPECT_NE(json.find("\"a%20b.bin\""), std::string::npos);
  EXPECT_NE(json.find("\"a%20b_normal.png\""), std::string::npos);
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadASCIIFromFile(&m, &err, &warn, dir + "/a b.gltf")) << err;
  EXPECT_TRUE(warn.empty()) << warn;
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].width, j["width"].get<int>());
  EXPECT_EQ(m.images[0].height, j["height"].get<int>());
  EXPECT_EQ(node_faces(m, 0), 100u);
  EXPECT_EQ(m.samplers.at(0).minFilter, TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR);  // --mipmaps
  const auto info = silclip_test::run_silclip("info '" + dir + "/a b.gltf' --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["faces"].get<int>(), 100);
  // The same as .gltf with levels: a map per level, named by its face count.
  const auto l = silclip_test::run_silclip(std::string("export ") + kLodModel + " --lod 100,400 --texels 32 -o " + dir + "/l.gltf");
  ASSERT_EQ(l.exit_code, 0) << l.err;
  for (const char* f : {"l.gltf", "l.bin", "l_400_normal.png", "l_100_normal.png"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
}

TEST(CliExport, ThePngLevelTradesBytesForTimeWithTheSamePixels) {
  const std::string dir = silclip_test::temp_dir("cli_export_png_level");
  const std::string base = "export builtin:sphere --faces 200 --texels 512 -o " + dir;
  for (const std::string level : {"0", "6", "9"}) {
    const auto r = silclip_test::run_silclip(base + "/l" + level + ".gltf --png-level " + level);
    ASSERT_EQ(r.exit_code, 0) << level << ": " << r.err;
  }
  // Level 0 stores the maps, 6 and 9 compress them (9 the most); the pixels are the same.
  const std::uintmax_t stored = std::filesystem::file_size(dir + "/l0_normal.png");
  const std::uintmax_t six = std::filesystem::file_size(dir + "/l6_normal.png");
  const std::uintmax_t nine = std::filesystem::file_size(dir + "/l9_normal.png");
  EXPECT_GT(stored, 2 * six);
  EXPECT_GE(six, nine);
  const ImageRGBA8 a = read_image_rgba8(dir + "/l0_normal.png"), b = read_image_rgba8(dir + "/l6_normal.png"),
                   c = read_image_rgba8(dir + "/l9_normal.png");
  EXPECT_EQ(a.pixels, c.pixels);
  EXPECT_EQ(b.pixels, c.pixels);
  const std::vector<silclip_test::UsageCase> cases = {
      {base + "/bad.glb --png-level 10", "--png-level"},
      {base + "/bad.glb --png-level -1", "--png-level"},
      {base + "/bad.glb --png-level fast", "--png-level"},
  };
  silclip_test::expect_one_line_errors(cases);
}

TEST(CliExport, AssetExtrasRecordWhereTheFileCameFrom) {
  const std::string dir = silclip_test::temp_dir("cli_export_extras");
  const auto r = silclip_test::run_silclip(std::string("export ") + kLodModel +
                                           " --lod 100,401 --texels 32 --sampler closest -o " + dir + "/l.glb --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const tinygltf::Model m = read_glb(read_bytes(dir + "/l.glb"));
  const tinygltf::Value& x = m.asset.extras;
  ASSERT_TRUE(x.IsObject());
  EXPECT_EQ(x.Get("source").Get<std::string>(), kLodModel);
  EXPECT_EQ(x.Get("texels_per_face").GetNumberAsInt(), 32);
  EXPECT_EQ(x.Get("gutter").GetNumberAsInt(), nlohmann::json::parse(r.out)["gutter"].get<int>());
  EXPECT_EQ(x.Get("sampler").Get<std::string>(), "closest");
  EXPECT_FALSE(x.Get("silclip_version").Get<std::string>().empty());
  const tinygltf::Value& levels = x.Get("levels");
  ASSERT_EQ(levels.ArrayLen(), 2u);
  // 401 asked for: the sequence has only even face counts here, so 400 is built.
  EXPECT_EQ(levels.Get(0).Get("faces_requested").GetNumberAsInt(), 401);
  EXPECT_EQ(levels.Get(0).Get("faces").GetNumberAsInt(), 400);
  EXPECT_EQ(node_faces(m, 0), 400u);
  EXPECT_EQ(levels.Get(1).Get("faces_requested").GetNumberAsInt(), 100);
  EXPECT_EQ(levels.Get(1).Get("faces").GetNumberAsInt(), 100);
  EXPECT_GT(levels.Get(1).Get("deviation").GetNumberAsDouble(), levels.Get(0).Get("deviation").GetNumberAsDouble());
}

TEST(CliExport, BadLodListsAreOneLineErrors) {
  const std::string dir = silclip_test::temp_dir("cli_export_lod_bad");
  const std::string o = " -o " + dir + "/l.glb";
  const std::string torus = torus_obj(silclip_test::temp_dir("cli_export_lod_torus"));
  const std::vector<silclip_test::UsageCase> cases = {
      {"export builtin:sphere --lod 400,200" + o, "not increasing"},
      {"export builtin:sphere --lod 200,200" + o, "repeats"},
      {"export builtin:sphere --lod 200,x" + o, "'x' is not a face count"},
      {"export builtin:sphere --lod 200,,400" + o, "'' is not a face count"},
      {"export builtin:sphere --lod 200,-400" + o, "not a face count"},
      {"export builtin:sphere --lod 200" + o, "at least two"},
      {"export builtin:sphere --lod 2,200" + o, "below 4"},
      {"export builtin:sphere?level=3 --lod 200,2000" + o, "2000 is above the 1280 faces"},
      {"export builtin:sphere?level=3 --lod 2000,3000" + o, "2000 is above the 1280 faces"},
      {"export builtin:sphere --lod 200,99999" + o, "99999 is above the 5120 faces"},
      {"export builtin:sphere --lod 200,5000 --texels 65536" + o, "21056 x 21056 atlas, over the largest side of 16384"},
      {"export builtin:sphere --faces 200 --lod 200,400" + o, "give one"},
      {"export builtin:sphere --faces 200 --lod-nodes" + o, "goes with --lod"},
      {"export builtin:sphere --lod 200,201" + o, "the same"},
      // Below what the hull reaches: a torus's outer sequence stops at 30 faces.
      {"export " + torus + " --lod 4,100" + o, "give a coarsest level of at least 30"},
  };
  silclip_test::expect_one_line_errors(cases);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(CliExport, AFailedWriteLeavesNothingBehind) {
  const std::string dir = silclip_test::temp_dir("cli_export_fail");
  // A folder where the normal map should go: the whole set fails, and none of it is left.
  std::filesystem::create_directory(dir + "/s_normal.png");
  const auto r = silclip_test::run_silclip("export builtin:sphere --faces 100 --texels 32 -o " + dir + "/s.gltf");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s_normal.png"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(file_names(dir), std::vector<std::string>{"s_normal.png"});
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/s_normal.png"));
  // An older export of the same name stays as it was.
  std::filesystem::remove(dir + "/s_normal.png");
  ASSERT_EQ(silclip_test::run_silclip("export builtin:sphere --faces 100 --texels 32 -o " + dir + "/s.gltf").exit_code, 0);
  const std::string before = read_bytes(dir + "/s.gltf");
  std::filesystem::remove(dir + "/s.bin");
  std::filesystem::create_directory(dir + "/s.bin");
  EXPECT_EQ(silclip_test::run_silclip("export builtin:sphere --faces 200 --texels 32 -o " + dir + "/s.gltf").exit_code, 2);
  EXPECT_EQ(read_bytes(dir + "/s.gltf"), before);
  EXPECT_EQ(file_names(dir), (std::vector<std::string>{"s.bin", "s.gltf", "s_normal.png"}));
}

namespace {

// The Khronos glTF validator (npm gltf-validator), as scripts/install-deps.sh installs it:
// SILCLIP_GLTF_VALIDATOR (a node_modules folder, or the package's own), else
// BUILD/gltf-validator/node_modules, else ~/.cache/silclip/gltf-validator/node_modules.
// "" when none is there or node is missing.
std::string gltf_validator_package() {
  namespace fs = std::filesystem;
  if (std::system("node --version >/dev/null 2>&1") != 0) return "";
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("SILCLIP_GLTF_VALIDATOR")) candidates.push_back(env);
  candidates.push_back(fs::path(SILCLIP_TEST_TMP).parent_path().parent_path() / "gltf-validator" / "node_modules");
  const char* cache = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (cache && *cache)
    candidates.push_back(fs::path(cache) / "silclip" / "gltf-validator" / "node_modules");
  else if (home && *home)
    candidates.push_back(fs::path(home) / ".cache" / "silclip" / "gltf-validator" / "node_modules");
  std::error_code ec;
  for (const fs::path& c : candidates) {
    if (fs::exists(c / "gltf-validator" / "package.json", ec)) return (c / "gltf-validator").string();
    if (fs::exists(c / "package.json", ec) && c.filename() == "gltf-validator") return c.string();
  }
  return "";
}


}  // namespace

TEST(GltfValidator, ExportsHaveNoErrorsNorWarnings) {
  const std::string validator = gltf_validator_package();
  if (validator.empty())
    GTEST_SKIP() << "the Khronos glTF validator is not installed (scripts/install-deps.sh, or set SILCLIP_GLTF_VALIDATOR)";
  const std::string dir = silclip_test::temp_dir("gltf_validator");
  const std::vector<std::string> exports = {
      "export builtin:sphere --faces 100 --texels 32 -o " + dir + "/s.glb",
      "export builtin:sphere --faces 100 --texels 32 -o " + dir + "/s.gltf",
      std::string("export ") + kLodModel + " --lod 100,400,1600 --texels 16 -o " + dir + "/l.glb",
      std::string("export ") + kLodModel + " --lod 100,400 --lod-nodes --texels 16 -o " + dir + "/n.gltf",
  };
  for (const std::string& e : exports) {
    const auto r = silclip_test::run_silclip(e);
    ASSERT_EQ(r.exit_code, 0) << e << ": " << r.err;
  }
  // scripts/validate-gltf.js: one JSON line per file; external resources read from its folder.
  const std::string cmd = std::string("node ") + SILCLIP_SCRIPTS_DIR + "/validate-gltf.js " + validator + " " + dir + "/s.glb " + dir + "/s.gltf " + dir +
                          "/l.glb " + dir + "/n.gltf 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  ASSERT_EQ(pclose(p), 0) << out;
  std::size_t files = 0, start = 0;
  while (start < out.size()) {
    const std::size_t end = out.find('\n', start);
    const std::string line = out.substr(start, end == std::string::npos ? std::string::npos : end - start);
    start = end == std::string::npos ? out.size() : end + 1;
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["errors"].get<int>(), 0) << j.dump();
    EXPECT_EQ(j["warnings"].get<int>(), 0) << j.dump();
    ++files;
  }
  EXPECT_EQ(files, 4u) << out;
}
