// silclip — binary glTF of the baked coarse hull, through tinygltf (see baked_hull_gltf.h).
#include "io/baked_hull_gltf.h"

#include <stb_image_write.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <sstream>

#include "bake/tangent_space_map.h"
#include "core/atomic_file.h"
#include "core/input_error.h"

namespace silclip {

namespace {

// PNG in memory: stb_image_write (libstb-dev) already serves the UI's font; OpenImageIO, which
// writes the project's image files, only writes to files.
std::string encode_png(int w, int h, const std::vector<std::uint8_t>& rgba) {
  std::string png;
  auto sink = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(sink, &png, w, h, 4, rgba.data(), 4 * w) || png.empty())
    throw InputError("export: could not encode a " + std::to_string(w) + "x" + std::to_string(h) + " PNG");
  return png;
}

struct BinaryChunk {
  tinygltf::Model& model;
  std::vector<unsigned char> bytes;

  // A buffer view of `data` (4-byte aligned, as float accessors need); returns its index.
  int view(const void* data, std::size_t size, int target) {
    while (bytes.size() % 4) bytes.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bytes.size();
    v.byteLength = size;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), p, p + size);
    model.bufferViews.push_back(v);
    return static_cast<int>(model.bufferViews.size() - 1);
  }

  int float_accessor(const std::vector<float>& data, int components, int type) {
    tinygltf::Accessor a;
    a.bufferView = view(data.data(), data.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = data.size() / static_cast<std::size_t>(components);
    a.type = type;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
  }

  int png_texture(const std::string& png, const std::string& name, int sampler) {
    tinygltf::Image img;
    img.name = name;
    img.mimeType = "image/png";
    img.bufferView = view(png.data(), png.size(), 0);
    model.images.push_back(img);
    tinygltf::Texture t;
    t.source = static_cast<int>(model.images.size() - 1);
    t.sampler = sampler;
    model.textures.push_back(t);
    return static_cast<int>(model.textures.size() - 1);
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

}  // namespace

std::string baked_hull_glb(const RawMesh& coarse, const BakeResult& bake, const std::string& given_name) {
  const std::string name = ascii_name(given_name);
  const AtlasLayout& L = bake.layout;
  const std::size_t nf = coarse.face_count();
  if (L.face_count() != nf || nf == 0)
    throw InputError("export: the bake is for " + std::to_string(L.face_count()) + " faces, the hull has " +
                     std::to_string(nf));
  const std::size_t texels = static_cast<std::size_t>(L.width) * static_cast<std::size_t>(L.height);
  if (bake.normals.size() != 3 * texels || (!bake.color_map.empty() && bake.color_map.size() != 4 * texels))
    throw InputError("export: the bake's maps are not the size of its atlas");
  const FaceTangentFrames frames = face_tangent_frames(coarse, L);
  const std::vector<std::uint8_t> normal_map = tangent_space_normal_map(L, bake.normals, frames);

  double lo[3], hi[3], centre[3];
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = coarse.positions[k];
  for (std::size_t v = 0; v < coarse.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k)
      lo[k] = std::min(lo[k], coarse.positions[3 * v + k]), hi[k] = std::max(hi[k], coarse.positions[3 * v + k]);
  for (int k = 0; k < 3; ++k) centre[k] = 0.5 * (lo[k] + hi[k]);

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

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "silclip (silhouette clipping, Sander et al. 2000): coarse hull with baked maps";
  BinaryChunk bin{model, {}};
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = bin.float_accessor(pos, 3, TINYGLTF_TYPE_VEC3);
  model.accessors[prim.attributes["POSITION"]].minValues = pmin;
  model.accessors[prim.attributes["POSITION"]].maxValues = pmax;
  prim.attributes["NORMAL"] = bin.float_accessor(nrm, 3, TINYGLTF_TYPE_VEC3);
  prim.attributes["TANGENT"] = bin.float_accessor(tan, 4, TINYGLTF_TYPE_VEC4);
  prim.attributes["TEXCOORD_0"] = bin.float_accessor(uv, 2, TINYGLTF_TYPE_VEC2);

  tinygltf::Sampler sampler;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  model.samplers.push_back(sampler);

  tinygltf::Material mat;
  mat.name = name + " (baked)";
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.7;
  mat.normalTexture.index = bin.png_texture(encode_png(L.width, L.height, normal_map), "normal (tangent space)", 0);
  if (!bake.color_map.empty())
    mat.pbrMetallicRoughness.baseColorTexture.index = bin.png_texture(encode_png(L.width, L.height, bake.color_map), "color", 0);
  model.materials.push_back(mat);
  prim.material = 0;

  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(prim);
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.name = name;
  node.mesh = 0;
  node.translation = {centre[0], centre[1], centre[2]};
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  tinygltf::Buffer buffer;
  buffer.data = std::move(bin.bytes);
  model.buffers.push_back(std::move(buffer));

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true)) throw InputError("export: tinygltf could not write the GLB");
  return out.str();
}

void write_baked_hull_glb(const std::string& path, const RawMesh& coarse, const BakeResult& bake, const std::string& name) {
  write_text_atomically(path, baked_hull_glb(coarse, bake, name));
}

}  // namespace silclip
