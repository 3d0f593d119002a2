// silclip — glTF 2.0 of the baked coarse hull, written directly as JSON (nlohmann) and, for
// .glb, its binary container (see baked_hull_gltf.h).
#include "io/baked_hull_gltf.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bake/atlas_dilation.h"
#include "bake/tangent_space_map.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "geom/parallel_for.h"
#include "io/png_encode.h"
#include "mesh/mesh_measures.h"

#ifndef SILCLIP_VERSION
#define SILCLIP_VERSION "unknown"
#endif

namespace silclip {

namespace {

using Json = nlohmann::ordered_json;

constexpr int kArrayBuffer = 34962;
constexpr int kFloat = 5126;
constexpr int kLinear = 9729, kLinearMipmapLinear = 9987, kClampToEdge = 33071;
constexpr double kReferenceScreenHeightPx = 1080;

// The binary buffer: every view 4-byte aligned, as float accessors need.
struct Buffer {
  std::string bytes;
  Json views = Json::array();

  int view(const void* data, std::size_t size, bool vertex_data) {
    while (bytes.size() % 4) bytes.push_back('\0');
    Json v = {{"buffer", 0}, {"byteOffset", bytes.size()}, {"byteLength", size}};
    if (vertex_data) v["target"] = kArrayBuffer;
    bytes.append(static_cast<const char*>(data), size);
    views.push_back(v);
    return static_cast<int>(views.size() - 1);
  }
};

// glTF's JSON is UTF-8 and a file name (where names come from) need not be: printable ASCII
// only, the rest '_'.
std::string ascii_name(const std::string& name) {
  std::string out = name.empty() ? "silclip" : name;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '_';
  return out;
}

// A relative URI for a file name: RFC 3986's unreserved characters as they are, every other
// byte percent-encoded (tinygltf and the validator decode it).
std::string uri_of_file_name(const std::string& file) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : file) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~')
      out.push_back(static_cast<char>(c));
    else
      out += std::string("%") + hex[c >> 4] + hex[c & 15];
  }
  return out;
}

void check_level(const BakedHullLevel& level) {
  if (!level.hull || !level.bake) throw InputError("export: a level without its hull or bake");
  const AtlasLayout& L = level.bake->layout;
  const std::size_t nf = level.hull->face_count();
  if (L.face_count() != nf || nf == 0)
    throw InputError("export: the bake is for " + std::to_string(L.face_count()) + " faces, the hull has " +
                     std::to_string(nf));
  const std::size_t texels = static_cast<std::size_t>(L.width) * static_cast<std::size_t>(L.height);
  if (level.bake->normals.size() != 3 * texels ||
      (!level.bake->color_map.empty() && level.bake->color_map.size() != 4 * texels))
    throw InputError("export: the bake's maps are not the size of its atlas");
}

// The colour map with alpha 255 on every texel when every texel the bake wrote (a non-zero
// normal) is opaque: the texels its rays missed keep the bake's initial alpha 0, and so do the
// texels dilation filled from them (bake/atlas_dilation.h), so the PNG can be RGB
// (io/png_encode.h). Empty when a written texel is translucent.
std::vector<std::uint8_t> opaque_color_map(const BakeResult& bake) {
  const std::size_t n = bake.color_map.size() / 4;
  for (std::size_t i = 0; i < n; ++i) {
    const bool written = bake.normals[3 * i] != 0 || bake.normals[3 * i + 1] != 0 || bake.normals[3 * i + 2] != 0;
    if (written && bake.color_map[4 * i + 3] != 255) return {};
  }
  std::vector<std::uint8_t> out = bake.color_map;
  for (std::size_t i = 0; i < n; ++i) out[4 * i + 3] = 255;
  return out;
}

struct Writer {
  Json gltf;
  Buffer bin;
  bool binary = true;
  int png_level = 9;              // zlib's level for the maps
  std::string stem;               // the .gltf's file stem, for the image files' names
  std::string folder;             // where they go
  std::vector<GltfFile> images;   // the image files of a .gltf

  // A map waiting to be encoded: all of them are encoded at once, in parallel (encoding at
  // zlib's level 9 costs more than the rest of the file).
  struct PendingPng {
    int width = 0, height = 0;
    std::vector<std::uint8_t> own;        // the tangent-space normal map (made here)
    const std::uint8_t* rgba = nullptr;   // own.data() or the bake's colour map
    std::string file_suffix;
    std::size_t image = 0;                // its index in "images"
    std::string png;
  };
  std::vector<PendingPng> pending;

  int accessor(const std::vector<float>& data, int components, const char* type) {
    Json a = {{"bufferView", bin.view(data.data(), data.size() * sizeof(float), true)},
              {"componentType", kFloat},
              {"count", data.size() / static_cast<std::size_t>(components)},
              {"type", type}};
    gltf["accessors"].push_back(a);
    return static_cast<int>(gltf["accessors"].size() - 1);
  }

  // The image (encoded later: encode_images) and its texture; returns the texture's index.
  int png_texture(PendingPng p, const std::string& name) {
    gltf["images"].push_back({{"name", name}});
    p.image = gltf["images"].size() - 1;
    if (!p.own.empty()) p.rgba = p.own.data();
    pending.push_back(std::move(p));
    gltf["textures"].push_back({{"sampler", 0}, {"source", gltf["images"].size() - 1}});
    return static_cast<int>(gltf["textures"].size() - 1);
  }

  // Every pending map as PNG, one map per worker; then into the buffer (.glb) or a file beside
  // the .gltf, in the order the maps were made.
  void encode_images() {
    ParallelOptions po;
    po.chunk = 1;
    parallel_for(pending.size(), po, [&](std::size_t i) {
      PendingPng& p = pending[i];
      p.png = encode_png_rgba8(p.width, p.height, p.rgba, png_level);
    });
    for (PendingPng& p : pending) {
      Json& img = gltf["images"][p.image];
      if (binary) {
        img["mimeType"] = "image/png";
        img["bufferView"] = bin.view(p.png.data(), p.png.size(), false);
      } else {
        const std::string file = stem + p.file_suffix + ".png";
        img["uri"] = uri_of_file_name(file);
        images.push_back({(std::filesystem::path(folder) / file).string(), std::move(p.png)});
      }
    }
    pending.clear();
  }

  // Mesh, material, maps and node of one level; returns the node's index.
  int level(const BakedHullLevel& level, const std::string& name, const std::string& file_suffix) {
    const RawMesh& coarse = *level.hull;
    const BakeResult& bake = *level.bake;
    const AtlasLayout& L = bake.layout;
    const std::size_t nf = coarse.face_count();
    const FaceTangentFrames frames = face_tangent_frames(coarse, L);
    std::vector<std::uint8_t> normal_map = tangent_space_normal_map(L, bake.normals, frames);
    // Mip- and MSAA-safe: every texel no tile owns takes its nearest tile's value (the bake
    // already dilated the colour map).
    dilate_atlas(L, normal_map.data());

    const std::array<double, 3> centre = bounding_box(coarse).centre();
    std::vector<float> pos(9 * nf), nrm(9 * nf), tan(12 * nf), uv(6 * nf);
    std::vector<double> pmin(3, 1e300), pmax(3, -1e300);
    for (std::size_t f = 0; f < nf; ++f)
      for (int c = 0; c < 3; ++c) {
        const std::size_t corner = 3 * f + c, v = coarse.triangles[corner];
        for (int k = 0; k < 3; ++k) {
          const float p = static_cast<float>(coarse.positions[3 * v + k] - centre[k]);
          pos[3 * corner + k] = p;
          pmin[k] = std::min<double>(pmin[k], p), pmax[k] = std::max<double>(pmax[k], p);
          nrm[3 * corner + k] = frames.normal[3 * f + k];
        }
        for (int k = 0; k < 4; ++k) tan[4 * corner + k] = frames.tangent[4 * f + k];
        for (int k = 0; k < 2; ++k) uv[2 * corner + k] = L.corners_uv[6 * f + 2 * c + k];
      }
    Json attributes;
    attributes["POSITION"] = accessor(pos, 3, "VEC3");
    gltf["accessors"].back()["min"] = pmin;
    gltf["accessors"].back()["max"] = pmax;
    attributes["NORMAL"] = accessor(nrm, 3, "VEC3");
    attributes["TANGENT"] = accessor(tan, 4, "VEC4");
    attributes["TEXCOORD_0"] = accessor(uv, 2, "VEC2");

    Json pbr = {{"metallicFactor", 0.0}, {"roughnessFactor", 0.7}};
    Json mat = {{"name", name + " (baked)"}};
    PendingPng normal;
    normal.width = L.width, normal.height = L.height, normal.own = std::move(normal_map);
    normal.file_suffix = file_suffix + "_normal";
    const int normal_tex = png_texture(std::move(normal), name + " normal (tangent space)");
    if (!bake.color_map.empty()) {
      PendingPng color;
      color.width = L.width, color.height = L.height, color.rgba = bake.color_map.data();
      color.own = opaque_color_map(bake);
      color.file_suffix = file_suffix + "_color";
      pbr["baseColorTexture"] = {{"index", png_texture(std::move(color), name + " color")}};
    }
    mat["pbrMetallicRoughness"] = pbr;
    mat["normalTexture"] = {{"index", normal_tex}};
    gltf["materials"].push_back(mat);

    Json prim = {{"attributes", attributes}, {"material", gltf["materials"].size() - 1}, {"mode", 4}};
    gltf["meshes"].push_back({{"name", name}, {"primitives", Json::array({prim})}});
    Json node = {{"name", name},
                 {"mesh", gltf["meshes"].size() - 1},
                 {"translation", {centre[0], centre[1], centre[2]}}};
    gltf["nodes"].push_back(node);
    return static_cast<int>(gltf["nodes"].size() - 1);
  }
};

std::string padded(std::string s, char pad) {
  while (s.size() % 4) s.push_back(pad);
  return s;
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

// GLB: the 12-byte header, the JSON chunk (padded with spaces), the BIN chunk (with zeros).
std::string glb_container(const std::string& json, const std::string& bin) {
  const std::string j = padded(json, ' '), b = padded(bin, '\0');
  std::string out;
  out.reserve(12 + 8 + j.size() + 8 + b.size());
  out += "glTF";
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size())));
  put_u32(out, static_cast<std::uint32_t>(j.size()));
  put_u32(out, 0x4E4F534A);  // "JSON"
  out += j;
  if (!b.empty()) {
    put_u32(out, static_cast<std::uint32_t>(b.size()));
    put_u32(out, 0x004E4942);  // "BIN\0"
    out += b;
  }
  return out;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

double lod_screen_coverage(double bounding_radius, double deviation) {
  if (!(deviation > 0)) return 1.0;
  return std::min(1.0, bounding_radius / (deviation * kReferenceScreenHeightPx));
}

std::vector<GltfFile> baked_hull_gltf_files(const BakedHullExport& e, const std::string& path) {
  if (e.levels.empty()) throw InputError("export: no level to write");
  for (const BakedHullLevel& l : e.levels) check_level(l);
  const std::string ext = lower_extension(path);
  if (ext != ".glb" && ext != ".gltf") throw InputError("export writes .glb or .gltf, not " + path);
  const std::string name = ascii_name(e.name);
  const bool several = e.levels.size() > 1;

  Writer w;
  w.binary = ext == ".glb";
  w.png_level = e.png_level;
  w.stem = std::filesystem::path(path).stem().string();
  w.folder = std::filesystem::path(path).parent_path().string();
  Json& g = w.gltf;
  g["asset"] = {{"version", "2.0"},
                {"generator", "silclip " SILCLIP_VERSION
                              " (silhouette clipping, Sander et al. 2000): coarse hull with baked maps"}};
  Json extras;
  if (!e.source.empty()) extras["source"] = ascii_name(e.source);
  Json levels = Json::array();
  const double radius = 0.5 * bounding_box(*e.levels.front().hull).diagonal();
  Json coverage = Json::array();
  for (const BakedHullLevel& l : e.levels) {
    Json lj = {{"faces_requested", l.faces_requested ? l.faces_requested : l.hull->face_count()},
               {"faces", l.hull->face_count()}};
    if (l.deviation >= 0) lj["deviation"] = l.deviation;
    levels.push_back(lj);
    coverage.push_back(lod_screen_coverage(radius, l.deviation));
  }
  extras["levels"] = levels;
  if (e.texels_per_face > 0) extras["texels_per_face"] = e.texels_per_face;
  if (e.gutter >= 0) extras["gutter"] = e.gutter;
  if (!e.sampler.empty()) extras["sampler"] = e.sampler;
  extras["silclip_version"] = SILCLIP_VERSION;
  g["asset"]["extras"] = extras;
  if (several && e.lod == GltfLodLayout::MsftLod) g["extensionsUsed"] = {"MSFT_lod"};
  g["scene"] = 0;
  g["scenes"] = Json::array();
  g["nodes"] = Json::array();
  g["meshes"] = Json::array();
  g["materials"] = Json::array();
  g["textures"] = Json::array();
  g["images"] = Json::array();
  Json sampler = {{"magFilter", kLinear}, {"minFilter", e.mipmaps ? kLinearMipmapLinear : kLinear},
                  {"wrapS", kClampToEdge}, {"wrapT", kClampToEdge}};
  g["samplers"] = Json::array({sampler});
  g["accessors"] = Json::array();

  std::vector<int> nodes;
  for (const BakedHullLevel& l : e.levels) {
    const std::size_t nf = l.hull->face_count();
    const std::string level_name = several ? name + " " + std::to_string(nf) + " faces" : name;
    nodes.push_back(w.level(l, level_name, several ? "_" + std::to_string(nf) : ""));
  }
  if (!several) {
    g["scenes"].push_back({{"nodes", {nodes[0]}}});
  } else if (e.lod == GltfLodLayout::MsftLod) {
    Json& finest = g["nodes"][nodes[0]];
    finest["extensions"] = {{"MSFT_lod", {{"ids", std::vector<int>(nodes.begin() + 1, nodes.end())}}}};
    finest["extras"] = {{"MSFT_screencoverage", coverage}};
    g["scenes"].push_back({{"name", name}, {"nodes", {nodes[0]}}});
  } else {
    for (std::size_t i = 0; i < nodes.size(); ++i)
      g["scenes"].push_back({{"name", g["nodes"][nodes[i]]["name"]}, {"nodes", {nodes[i]}}});
  }

  w.encode_images();
  g["bufferViews"] = w.bin.views;
  Json buffer = {{"byteLength", w.bin.bytes.size()}};
  std::vector<GltfFile> files;
  if (w.binary) {
    g["buffers"] = Json::array({buffer});  // not {buffer}: clang reads that as a copy of the object
    files.push_back({path, glb_container(g.dump(), w.bin.bytes)});
  } else {
    const std::string bin_file = w.stem + ".bin";
    buffer["uri"] = uri_of_file_name(bin_file);
    g["buffers"] = Json::array({buffer});  // not {buffer}: clang reads that as a copy of the object
    files.push_back({path, g.dump(1) + "\n"});
    files.push_back({(std::filesystem::path(w.folder) / bin_file).string(), std::move(w.bin.bytes)});
    for (GltfFile& f : w.images) files.push_back(std::move(f));
  }
  return files;
}

std::vector<GltfFile> write_baked_hull_gltf(const BakedHullExport& e, const std::string& path) {
  std::vector<GltfFile> files = baked_hull_gltf_files(e, path);
  AtomicFileSet set;
  for (const GltfFile& f : files) set.stage_text(f.path, f.bytes);
  set.commit();
  return files;
}

std::string baked_hull_glb(const RawMesh& coarse, const BakeResult& bake, const std::string& name) {
  BakedHullExport e;
  e.name = name;
  e.levels.push_back({&coarse, &bake, coarse.face_count(), -1});
  e.texels_per_face = -1;
  e.gutter = bake.layout.gutter;
  return baked_hull_gltf_files(e, "model.glb").front().bytes;
}

}  // namespace silclip
