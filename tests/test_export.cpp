// Tests of the glTF export: bake/tangent_space_map (the frames, and the baked normals recovered
// by glTF's own reconstruction rule), io/baked_hull_gltf (the GLB read back by tinygltf: its
// accessors, material, images, and positions kept exact far from the origin), and
// `silclip export` as a user meets it.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "bake/bake_maps.h"
#include "bake/tangent_space_map.h"
#include "hull/progressive_hull.h"
#include "io/baked_hull_gltf.h"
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
  const std::vector<std::uint8_t> expect_normal = tangent_space_normal_map(r.layout, r.normals, fr);
  const auto check_image = [&](int texture, const std::vector<std::uint8_t>& expect) {
    const tinygltf::Image& img = m.images.at(m.textures.at(texture).source);
    EXPECT_EQ(img.mimeType, "image/png");
    EXPECT_GE(img.bufferView, 0);
    ASSERT_EQ(img.width, r.layout.width);
    ASSERT_EQ(img.height, r.layout.height);
    ASSERT_EQ(img.component, 4);
    EXPECT_TRUE(img.image == expect) << "the PNG is not the map, byte for byte";
  };
  check_image(mat.normalTexture.index, expect_normal);
  check_image(mat.pbrMetallicRoughness.baseColorTexture.index, r.color_map);
  const tinygltf::Sampler& s = m.samplers.at(m.textures.at(mat.normalTexture.index).sampler);
  EXPECT_EQ(s.minFilter, TINYGLTF_TEXTURE_FILTER_LINEAR);  // no mipmaps: the gutters are for one level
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
      {"export builtin:sphere --faces 100", "-o OUT.glb"},
      {"export builtin:sphere --faces 100 -o " + dir + "/s.gltf", "writes .glb"},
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
