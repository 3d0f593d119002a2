// glTF 2.0 (.gltf and .glb) through tinygltf. Every triangle primitive (triangles, strips,
// fans) of every mesh node of the default scene is read with its node transform applied;
// accessors are bounds-checked against their buffers here, because a malformed accessor
// would otherwise be read past the end of its buffer.
#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/input_error.h"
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
  // The last byte read must lie inside both the buffer view and the buffer.
  const std::size_t need = v.count == 0 ? 0 : acc.byteOffset + (v.count - 1) * v.stride + elem;
  if (bv.byteOffset > buf.size() || bv.byteLength > buf.size() - bv.byteOffset || need > bv.byteLength)
    throw InputError(path + ": " + what + " accessor " + std::to_string(index) +
                     " reads past the end of its buffer (truncated or corrupt file)");
  v.data = buf.data() + bv.byteOffset + acc.byteOffset;
  return v;
}

struct Reader {
  std::string path;
  const tinygltf::Model& model;
  RawMesh mesh;
  bool want_uv = false, want_color = false, want_normal = false;
  std::size_t triangle_primitives = 0;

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
    if (!img.image.empty() && img.bits == 8 && img.component >= 1 && img.component <= 4) {
      mesh.texture.width = img.width;
      mesh.texture.height = img.height;
      mesh.texture.channels = img.component;
      mesh.texture.pixels = img.image;
    } else if (!img.uri.empty() && img.uri.rfind("data:", 0) != 0) {
      mesh.texture_path = (std::filesystem::path(path).parent_path() / img.uri).string();
    }
  }

  void node(int index, const Mat4& parent, int depth) {
    if (index < 0 || index >= static_cast<int>(model.nodes.size()))
      throw InputError(path + ": node " + std::to_string(index) + " does not exist");
    if (depth > 256) throw InputError(path + ": the node hierarchy is cyclic or too deep");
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

}  // namespace

RawMesh read_gltf(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot read (" + ec.message() + ")");
  if (size == 0) throw InputError(path + ": empty file");
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) {
    std::string first = err.substr(0, err.find('\n'));
    throw InputError(path + ": not a readable glTF file" + (first.empty() ? "" : " (" + first + ")"));
  }
  Reader r{path, model, {}};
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

}  // namespace silclip
