// glTF 2.0 (.gltf and .glb) through tinygltf. Every triangle primitive (triangles, strips,
// fans) of every mesh node of the default scene is read with its node transform applied;
// accessors are bounds-checked against their buffers here, because a malformed accessor
// would otherwise be read past the end of its buffer.
//
// A hostile file is bounded before tinygltf sees it and while it works:
// - the document's nesting depth is checked on the raw bytes (kMaxJsonNesting), because the
//   JSON parser recurses once per level and 20,000 nested arrays overflow the stack;
// - every file the document names (buffers, images) is read through core/bounded_file.h by
//   tinygltf's file-system callbacks: regular files only, a buffer file no longer than its
//   declared byteLength is read, an image file within kMaxImageFileBytes;
// - images are not decoded by tinygltf: the loader hook keeps their encoded bytes and reads
//   only their header, and the base-colour image is decoded here, when the caller wants it
//   (ReadOptions::decode_textures) and its pixel count is within kMaxImagePixels;
// - accessor bounds are checked without overflow (counts against (length - offset) / stride);
// - the node walk has a visit budget (kMaxGltfNodeVisits) and the instanced vertices and
//   indices a budget tied to the buffers' size, since a node may list a child many times;
// - exceptions from tinygltf or the standard library become InputError.
#include <stb_image.h>
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include <map>

#include "core/bounded_file.h"
#include "core/input_error.h"
#include "mesh/file_bytes.h"
#include "mesh/read_mesh.h"

namespace silclip {

namespace {

using Mat4 = std::array<double, 16>;  // column-major, as glTF stores it

Mat4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
      r[c * 4 + row] = s;
    }
  return r;
}

Mat4 node_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    Mat4 m;
    std::copy(n.matrix.begin(), n.matrix.end(), m.begin());
    return m;
  }
  Mat4 t = identity(), r = identity(), s = identity();
  if (n.translation.size() == 3) { t[12] = n.translation[0]; t[13] = n.translation[1]; t[14] = n.translation[2]; }
  if (n.scale.size() == 3) { s[0] = n.scale[0]; s[5] = n.scale[1]; s[10] = n.scale[2]; }
  if (n.rotation.size() == 4) {
    const double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
    r = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0,
         2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0,
         2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0,
         0, 0, 0, 1};
  }
  return multiply(t, multiply(r, s));
}

double det3(const Mat4& m) {
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
         m[8] * (m[1] * m[6] - m[5] * m[2]);
}

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// A checked view of one accessor: element i, component k, as double (normalised integers map to
// [0,1] or [-1,1] as the specification says).
struct AccessorView {
  const unsigned char* data = nullptr;
  std::size_t count = 0, stride = 0;
  int components = 0, type = 0;
  bool normalized = false;

  double get(std::size_t i, int k) const {
    const unsigned char* p = data + i * stride + static_cast<std::size_t>(k) * component_size(type);
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); return f; }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
      case TINYGLTF_COMPONENT_TYPE_BYTE: { auto v = static_cast<signed char>(*p); return normalized ? std::max(v / 127.0, -1.0) : v; }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0 : v; }
      case TINYGLTF_COMPONENT_TYPE_SHORT: { std::int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0, -1.0) : v; }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
      case TINYGLTF_COMPONENT_TYPE_INT: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    }
    return 0;
  }
};

AccessorView view_accessor(const std::string& path, const tinygltf::Model& model, int index,
                           const char* what) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    throw InputError(path + ": " + what + " accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& acc = model.accessors[index];
  AccessorView v;
  v.type = acc.componentType;
  v.count = acc.count;
  v.normalized = acc.normalized;
  v.components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type));
  const int csize = component_size(acc.componentType);
  if (csize == 0 || v.components <= 0)
    throw InputError(path + ": " + what + " accessor " + std::to_string(index) + " has an unsupported type");
  if (acc.sparse.isSparse)
    throw InputError(path + ": " + what + " accessor " + std::to_string(index) + " is sparse (not supported)");
  if (acc.bufferView < 0 || acc.bufferView >= static_cast<int>(model.bufferViews.size()))
    throw InputError(path + ": " + what + " accessor " + std::to_string(index) + " has no buffer view");
  const tinygltf::BufferView& bv = model.bufferViews[acc.bufferView];
  if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model.buffers.size()))
    throw InputError(path + ": buffer view " + std::to_string(acc.bufferView) + " has no buffer");
  const auto& buf = model.buffers[bv.buffer].data;
  const std::size_t elem = static_cast<std::size_t>(csize) * v.components;
  v.stride = bv.byteStride ? bv.byteStride : elem;
  // The last byte read must lie inside both the buffer view and the buffer. Every quantity may
  // come from the file as anything up to 2^64 - 1, so nothing is added or multiplied before it
  // is known not to wrap: offsets against lengths first, then the count against what is left
  // divided by the stride.
  const auto past_end = [&] {
    throw InputError(path + ": " + what + " accessor " + std::to_string(index) +
                     " reads past the end of its buffer (truncated or corrupt file)");
  };
  if (bv.byteOffset > buf.size() || bv.byteLength > buf.size() - bv.byteOffset) past_end();
  if (acc.byteOffset > bv.byteLength) past_end();
  const std::size_t avail = bv.byteLength - acc.byteOffset;
  if (v.count > 0 && (avail < elem || (v.count - 1) > (avail - elem) / v.stride)) past_end();
  v.data = buf.data() + bv.byteOffset + acc.byteOffset;
  return v;
}

// What the file-system callbacks and the image hook share with the reader.
struct LoadContext {
  std::string path;  // the glTF file, for messages
  // Declared byteLength of every external buffer, by the paths tinygltf asks for it under.
  std::map<std::string, std::uint64_t> buffer_lengths;
  std::string refusal;  // the first file refused by a callback, as an InputError message
  struct EncodedImage {
    std::vector<unsigned char> bytes;
    int width = 0, height = 0, channels = 0;  // from the header; 0 when stb cannot read it
  };
  std::map<int, EncodedImage> images;
  // The model being loaded: its buffers and buffer views are parsed before its images, so the
  // image callback can check the span tinygltf hands it (tinygltf 2.7 does not).
  const tinygltf::Model* model = nullptr;
};

bool file_exists_cb(const std::string& abs_filename, void*) { return path_exists(abs_filename); }

std::string expand_file_path_cb(const std::string& filepath, void*) { return filepath; }

bool read_whole_file_cb(std::vector<unsigned char>* out, std::string* err, const std::string& filepath,
                        void* user) {
  auto* ctx = static_cast<LoadContext*>(user);
  try {
    auto it = ctx->buffer_lengths.find(filepath);
    std::string bytes;
    if (it != ctx->buffer_lengths.end()) {
      // tinygltf wants exactly byteLength bytes, so that is the cap: a longer file (a sparse
      // 3 GB one behind 72 declared bytes) is refused by its size, before any byte is read.
      bytes = read_regular_file(filepath, FileRole{"glTF buffer file", std::min(it->second, kMaxBufferFileBytes)});
    } else {
      bytes = read_regular_file(filepath, FileRole{"glTF image file", kMaxImageFileBytes});
    }
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const std::exception& e) {  // InputError, or bad_alloc for a file this machine cannot hold
    if (ctx->refusal.empty()) ctx->refusal = e.what();
    if (err) *err = e.what();
    return false;
  }
}

bool write_whole_file_cb(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "writing is not supported here";
  return false;
}

// Keeps the encoded bytes and reads only the header: an image is decoded when it is used.
bool load_image_cb(tinygltf::Image* image, const int image_idx, std::string*, std::string*, int, int,
                   const unsigned char* bytes, int size, void* user) {
  auto* ctx = static_cast<LoadContext*>(user);
  if (image->bufferView >= 0 && ctx->model) {
    // An embedded image: tinygltf passes &buffer[byteOffset] and byteLength unchecked, so a view
    // past its buffer's end would be read out of bounds here.
    const auto& views = ctx->model->bufferViews;
    const auto v = static_cast<std::size_t>(image->bufferView);
    const tinygltf::BufferView* view = v < views.size() ? &views[v] : nullptr;
    const auto b = view ? static_cast<std::size_t>(view->buffer) : 0;
    const std::size_t have = view && b < ctx->model->buffers.size() ? ctx->model->buffers[b].data.size() : 0;
    if (!view || view->byteOffset > have || view->byteLength > have - view->byteOffset ||
        view->byteLength > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      if (ctx->refusal.empty())
        ctx->refusal = ctx->path + ": image " + std::to_string(image_idx) + "'s buffer view " +
                       std::to_string(image->bufferView) + " reaches past the end of its buffer (" +
                       std::to_string(have) + " bytes)";
      return false;
    }
  }
  if (!bytes || size <= 0) return true;
  LoadContext::EncodedImage& e = ctx->images[image_idx];
  e.bytes.assign(bytes, bytes + size);
  int w = 0, h = 0, c = 0;
  if (stbi_info_from_memory(bytes, size, &w, &h, &c) && w > 0 && h > 0 && c > 0) {
    e.width = w;
    e.height = h;
    e.channels = c;
    image->width = w;
    image->height = h;
    image->component = c;
    image->bits = 8;
  }
  return true;
}

struct Reader {
  std::string path;
  const tinygltf::Model& model;
  LoadContext& ctx;
  ReadOptions options;
  RawMesh mesh;
  bool want_uv = false, want_color = false, want_normal = false;
  std::size_t triangle_primitives = 0;
  std::uint64_t visits = 0;
  std::uint64_t elements = 0, element_budget = 0;  // instanced vertices + indices

  void charge(std::uint64_t n) {
    elements += n;
    if (elements > element_budget)
      throw InputError(path + ": the scene instances more than " + std::to_string(element_budget) +
                       " vertices and indices (a node hierarchy that lists the same child many times?)");
  }

  void primitive(const tinygltf::Primitive& prim, const Mat4& m) {
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
      return;  // points and lines carry no surface
    auto pos_it = prim.attributes.find("POSITION");
    if (pos_it == prim.attributes.end()) throw InputError(path + ": a triangle primitive has no POSITION");
    AccessorView pos = view_accessor(path, model, pos_it->second, "POSITION");
    if (pos.components != 3) throw InputError(path + ": POSITION is not a 3-vector");
    ++triangle_primitives;
    charge(pos.count);
    const std::size_t base = mesh.vertex_count();
    for (std::size_t i = 0; i < pos.count; ++i) {
      const double x = pos.get(i, 0), y = pos.get(i, 1), z = pos.get(i, 2);
      for (int r = 0; r < 3; ++r) mesh.positions.push_back(m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r]);
    }
    auto optional = [&](const char* name, int comps_min) -> AccessorView {
      auto it = prim.attributes.find(name);
      if (it == prim.attributes.end()) return {};
      AccessorView a = view_accessor(path, model, it->second, name);
      if (a.count != pos.count || a.components < comps_min)
        throw InputError(path + ": " + name + " does not match POSITION in count or size");
      return a;
    };
    AccessorView col = optional("COLOR_0", 3), uv = optional("TEXCOORD_0", 2), nrm = optional("NORMAL", 3);
    if (col.data) {
      mesh.colors.resize(base * 4, 1.0f);  // earlier primitives without colour: white
      for (std::size_t i = 0; i < col.count; ++i)
        for (int k = 0; k < 4; ++k)
          mesh.colors.push_back(k < col.components ? static_cast<float>(col.get(i, k)) : 1.0f);
      want_color = true;
    } else if (want_color) {
      mesh.colors.resize(mesh.vertex_count() * 4, 1.0f);
    }

    // Corner list of this primitive, as triangles.
    std::vector<std::uint32_t> idx;
    if (prim.indices >= 0) {
      AccessorView ia = view_accessor(path, model, prim.indices, "index");
      if (ia.components != 1 || ia.type == TINYGLTF_COMPONENT_TYPE_FLOAT)
        throw InputError(path + ": indices are not scalar integers");
      charge(ia.count);
      idx.resize(ia.count);
      for (std::size_t i = 0; i < ia.count; ++i) {
        const double v = ia.get(i, 0);
        if (v < 0 || v >= static_cast<double>(pos.count))
          throw InputError(path + ": index " + std::to_string(static_cast<long long>(v)) +
                           " is out of range (the primitive has " + std::to_string(pos.count) + " vertices)");
        idx[i] = static_cast<std::uint32_t>(v);
      }
    } else {
      idx.resize(pos.count);
      for (std::size_t i = 0; i < pos.count; ++i) idx[i] = static_cast<std::uint32_t>(i);
    }
    std::vector<std::uint32_t> tri;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (idx.size() % 3) throw InputError(path + ": a triangle list's index count is not a multiple of 3");
      tri = std::move(idx);
    } else {
      for (std::size_t i = 2; i < idx.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN) tri.insert(tri.end(), {idx[0], idx[i - 1], idx[i]});
        else if (i % 2 == 0) tri.insert(tri.end(), {idx[i - 2], idx[i - 1], idx[i]});
        else tri.insert(tri.end(), {idx[i - 1], idx[i - 2], idx[i]});
      }
    }
    const bool mirrored = det3(m) < 0;  // a mirroring transform turns the winding over
    // Normals transform by the inverse transpose; for the direction only, the cofactor matrix.
    const double c[9] = {m[5] * m[10] - m[6] * m[9], m[6] * m[8] - m[4] * m[10], m[4] * m[9] - m[5] * m[8],
                         m[2] * m[9] - m[1] * m[10], m[0] * m[10] - m[2] * m[8], m[1] * m[8] - m[0] * m[9],
                         m[1] * m[6] - m[2] * m[5], m[2] * m[4] - m[0] * m[6], m[0] * m[5] - m[1] * m[4]};
    if (uv.data && !want_uv) { mesh.corner_texcoords.assign(mesh.triangles.size() * 2, 0.f); want_uv = true; }
    if (nrm.data && !want_normal) { mesh.corner_normals.assign(mesh.triangles.size() * 3, 0.f); want_normal = true; }
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
      const std::uint32_t corners[3] = {tri[t], mirrored ? tri[t + 2] : tri[t + 1], mirrored ? tri[t + 1] : tri[t + 2]};
      for (std::uint32_t v : corners) {
        mesh.triangles.push_back(static_cast<std::uint32_t>(base + v));
        if (want_uv) {
          mesh.corner_texcoords.push_back(uv.data ? static_cast<float>(uv.get(v, 0)) : 0.f);
          mesh.corner_texcoords.push_back(uv.data ? static_cast<float>(uv.get(v, 1)) : 0.f);
        }
        if (want_normal) {
          double n[3] = {0, 0, 0};
          if (nrm.data) {
            const double a = nrm.get(v, 0), b = nrm.get(v, 1), d = nrm.get(v, 2);
            for (int r = 0; r < 3; ++r) n[r] = c[r * 3 + 0] * a + c[r * 3 + 1] * b + c[r * 3 + 2] * d;
            const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (len > 0) for (double& x : n) x /= len;
          }
          for (double x : n) mesh.corner_normals.push_back(static_cast<float>(x));
        }
      }
    }
    if (uv.data && mesh.texture.empty() && mesh.texture_path.empty()) take_base_colour(prim.material);
  }

  void take_base_colour(int material) {
    if (material < 0 || material >= static_cast<int>(model.materials.size())) return;
    const int tex = model.materials[material].pbrMetallicRoughness.baseColorTexture.index;
    if (tex < 0 || tex >= static_cast<int>(model.textures.size())) return;
    const int src = model.textures[tex].source;
    if (src < 0 || src >= static_cast<int>(model.images.size())) return;
    const tinygltf::Image& img = model.images[src];
    auto enc = ctx.images.find(src);
    if (enc != ctx.images.end() && enc->second.width > 0) {
      const LoadContext::EncodedImage& e = enc->second;
      const int channels = std::min(std::max(e.channels, 1), 4);
      mesh.texture.width = e.width;
      mesh.texture.height = e.height;
      mesh.texture.channels = channels;
      if (!options.decode_textures) return;  // the size is known, the pixels are not needed
      const std::uint64_t pixels = std::uint64_t(e.width) * std::uint64_t(e.height);
      if (pixels > kMaxImagePixels)
        throw InputError(path + ": image " + std::to_string(src) + " is " + std::to_string(e.width) + "x" +
                         std::to_string(e.height) + " pixels, more than the " + std::to_string(kMaxImagePixels) +
                         " a texture may have; scale it down");
      int w = 0, h = 0, c = 0;
      stbi_uc* px = stbi_load_from_memory(e.bytes.data(), static_cast<int>(e.bytes.size()), &w, &h, &c, channels);
      if (!px || w != e.width || h != e.height) {
        if (px) stbi_image_free(px);
        const char* why = stbi_failure_reason();
        throw InputError(path + ": image " + std::to_string(src) + " cannot be decoded (" +
                         (why ? why : "corrupt data") + ")");
      }
      mesh.texture.pixels.assign(px, px + std::size_t(w) * std::size_t(h) * std::size_t(channels));
      stbi_image_free(px);
    } else if (!img.uri.empty() && img.uri.rfind("data:", 0) != 0) {
      mesh.texture_path = (std::filesystem::path(path).parent_path() / img.uri).string();
    }
  }

  void node(int index, const Mat4& parent, int depth) {
    if (index < 0 || index >= static_cast<int>(model.nodes.size()))
      throw InputError(path + ": node " + std::to_string(index) + " does not exist");
    if (depth > kMaxGltfNodeDepth) throw InputError(path + ": the node hierarchy is cyclic or too deep");
    // The depth limit does not bound the walk: 40 nodes that each list the next one twice make
    // 2^40 visits. The budget does.
    if (++visits > kMaxGltfNodeVisits)
      throw InputError(path + ": the node hierarchy makes more than " + std::to_string(kMaxGltfNodeVisits) +
                       " node visits (a node listed as a child many times?)");
    const tinygltf::Node& n = model.nodes[index];
    const Mat4 m = multiply(parent, node_matrix(n));
    if (n.mesh >= 0) {
      if (n.mesh >= static_cast<int>(model.meshes.size()))
        throw InputError(path + ": node " + std::to_string(index) + " refers to a missing mesh");
      for (const auto& prim : model.meshes[n.mesh].primitives) primitive(prim, m);
    }
    for (int child : n.children) node(child, m, depth + 1);
  }
};


// The deepest nesting of arrays and objects in the JSON text, strings skipped; stops counting at
// limit + 1.
std::size_t json_nesting(const char* p, std::size_t n, std::size_t limit) {
  std::size_t depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < n; ++i) {
    const char c = p[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest && (deepest = depth) > limit) return deepest;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

// tinygltf's urldecode: '+' is a space, %XY a byte.
std::string url_decode(const std::string& s) {
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return 0;
  };
  std::string r;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') r += ' ';
    else if (s[i] == '%' && s.size() > i + 2) r += static_cast<char>(hex(s[i + 1]) << 4 | hex(s[i + 2])), i += 2;
    else r += s[i];
  }
  return r;
}

std::string join_path(const std::string& a, const std::string& b) {
  if (a.empty()) return b;
  return a.back() == '/' ? a + b : a + "/" + b;
}

// The declared byteLength of each external buffer, under both paths tinygltf looks for it at.
void collect_buffer_lengths(const char* json, std::size_t n, const std::string& base_dir, LoadContext& ctx) {
  const nlohmann::json doc = nlohmann::json::parse(json, json + n, nullptr, /*allow_exceptions=*/false);
  if (!doc.is_object()) return;
  auto it = doc.find("buffers");
  if (it == doc.end() || !it->is_array()) return;
  for (const auto& b : *it) {
    if (!b.is_object()) continue;
    auto uri = b.find("uri"), len = b.find("byteLength");
    if (uri == b.end() || !uri->is_string() || len == b.end() || !len->is_number_unsigned()) continue;
    const std::string u = uri->get<std::string>();
    if (u.rfind("data:", 0) == 0) continue;
    const std::uint64_t bytes = len->get<std::uint64_t>();
    for (const std::string& dir : {base_dir, std::string(".")}) {
      auto [slot, fresh] = ctx.buffer_lengths.emplace(join_path(dir, url_decode(u)), bytes);
      if (!fresh && slot->second != bytes)
        throw InputError(ctx.path + ": buffer file " + quoted_token(u) + " is declared with two lengths");
    }
  }
}

// The first line of a tinygltf message, cut to a length fit for one line of stderr.
std::string first_line_of(const std::string& err) {
  std::string first = err.substr(0, err.find('\n'));
  if (first.size() > 160) first = first.substr(0, 157) + "...";
  return first;
}

RawMesh read_gltf_bytes(const std::string& path, const std::string& bytes, bool binary, const ReadOptions& options) {
  if (bytes.size() > 0xffffffffu)
    throw InputError(path + ": a glTF file may have at most 4 GiB - 1 bytes");
  LoadContext ctx;
  ctx.path = path;
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  // The JSON text: the whole .gltf, or a GLB's first chunk.
  const char* json = bytes.data();
  std::size_t json_size = bytes.size();
  if (binary) {
    json_size = 0;
    if (bytes.size() >= 20) {
      const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
      const std::uint32_t chunk = load_u32(u + 12, false), type = load_u32(u + 16, false);
      if (type == 0x4E4F534Au && chunk <= bytes.size() - 20) {
        json = bytes.data() + 20;
        json_size = chunk;
      }
      // tinygltf 2.7 checks the BIN chunk's payload against the GLB's length without the
      // chunk's own 8-byte header, so a payload that runs up to 8 bytes past the end is read
      // out of bounds. The whole chunk must lie inside both the declared length and the file.
      const std::uint64_t length = std::min<std::uint64_t>(load_u32(u + 8, false), bytes.size());
      const std::uint64_t bin_at = 20 + std::uint64_t(chunk);
      if (bin_at < length) {
        if (length - bin_at < 8)
          throw InputError(path + ": the GLB's second chunk header runs past the end of the file");
        const std::uint64_t payload = load_u32(u + bin_at, false);
        if (payload > length - bin_at - 8)
          throw InputError(path + ": the GLB's binary chunk declares " + std::to_string(payload) +
                           " bytes but " + std::to_string(length - bin_at - 8) + " follow it");
      }
    }
  }
  if (json_nesting(json, json_size, kMaxJsonNesting) > kMaxJsonNesting)
    throw InputError(path + ": the JSON nests arrays and objects more than " + std::to_string(kMaxJsonNesting) +
                     " deep; not a glTF document");
  collect_buffer_lengths(json, json_size, base_dir, ctx);

  tinygltf::TinyGLTF loader;
  tinygltf::FsCallbacks fs{};
  fs.FileExists = file_exists_cb;
  fs.ExpandFilePath = expand_file_path_cb;
  fs.ReadWholeFile = read_whole_file_cb;
  fs.WriteWholeFile = write_whole_file_cb;
  fs.user_data = &ctx;
  loader.SetFsCallbacks(fs);
  loader.SetImageLoader(load_image_cb, &ctx);
  tinygltf::Model model;
  ctx.model = &model;
  std::string err, warn;
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned>(bytes.size()), base_dir)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()),
                                          base_dir);
  if (!ctx.refusal.empty()) throw InputError(ctx.refusal);
  if (!ok) {
    const std::string first = first_line_of(err);
    throw InputError(path + ": not a readable glTF file" + (first.empty() ? "" : " (" + first + ")"));
  }
  std::uint64_t buffer_bytes = 0;
  for (const auto& b : model.buffers) buffer_bytes += b.data.size();
  Reader r{path, model, ctx, options, {}};
  r.element_budget = kMinGltfElementBudget + buffer_bytes;
  if (!model.scenes.empty()) {
    const int s = model.defaultScene >= 0 && model.defaultScene < static_cast<int>(model.scenes.size())
                      ? model.defaultScene : 0;
    for (int n : model.scenes[s].nodes) r.node(n, identity(), 0);
  } else {
    // No scene: every node that is nobody's child is a root.
    std::vector<bool> is_child(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && c < static_cast<int>(is_child.size())) is_child[c] = true;
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
      if (!is_child[i]) r.node(static_cast<int>(i), identity(), 0);
  }
  if (r.triangle_primitives == 0 || r.mesh.triangles.empty())
    throw InputError(path + ": the glTF has no triangles (only points or lines, or no mesh nodes)");
  return std::move(r.mesh);
}

}  // namespace

RawMesh read_gltf(const std::string& path, const ReadOptions& options) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::string bytes = read_file_bytes(path);
  try {
    return read_gltf_bytes(path, bytes, ext == ".glb", options);
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::length_error&) {
    throw InputError(path + ": a count in the glTF is too large to hold");
  } catch (const std::exception& e) {
    // tinygltf throws for some malformed files (a GLB buffer of byteLength 0: std::out_of_range).
    throw InputError(path + ": not a readable glTF file (" + first_line_of(e.what()) + ")");
  }
}

}  // namespace silclip
