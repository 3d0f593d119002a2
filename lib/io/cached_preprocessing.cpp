#include "io/cached_preprocessing.h"

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <xxhash.h>

#include "core/bounded_file.h"
#include "core/input_error.h"
#include "io/cache_formats.h"
#include "mesh/builtin_models.h"
#include "mesh/file_bytes.h"

namespace silclip {

namespace fs = std::filesystem;

namespace {

std::string hash_hex(std::string_view bytes) {
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                static_cast<unsigned long long>(h.low64));
  return buf;
}

void add_texture(CacheKey& k, const TextureImage& t) {
  k.add(std::uint64_t(t.width)).add(std::uint64_t(t.height)).add(std::uint64_t(t.channels));
  k.add(std::string_view(reinterpret_cast<const char*>(t.pixels.data()), t.pixels.size()));
}

void add_forest_options(CacheKey& k, const ForestBuildOptions& o) {
  k.add(o.k_a).add(o.k_e).add(std::uint64_t(o.estimate)).add(std::uint64_t(o.probability));
  k.add(std::uint64_t(o.sample_views)).add(std::uint64_t(o.spatial_chunks));
}

std::string describe(const RawMesh& m) { return std::to_string(m.face_count()) + " faces"; }

// A payload read back that its decoder refuses, or that is not the input's: notice, removed, rebuilt.
template <class T, class Decode, class Fits>
std::optional<T> read_back(PreprocessCache& cache, const CacheKey& key, Decode decode, Fits fits) {
  std::optional<std::string> bytes = cache.get(key);
  if (!bytes) return std::nullopt;
  try {
    T value = decode(*bytes);
    const std::string why = fits(value);
    if (why.empty()) return value;
    cache.reject(key, why);
  } catch (const InputError& e) {
    cache.reject(key, std::string("does not decode (") + e.what() + ")");
  } catch (const std::bad_alloc&) {
    cache.reject(key, "does not decode (out of memory)");
  } catch (const std::length_error&) {
    cache.reject(key, "does not decode (a count too large)");
  }
  return std::nullopt;
}

// --- the files a model names --------------------------------------------------------------

std::string url_decode(const std::string& u) {
  std::string out;
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (u[i] == '%' && i + 2 < u.size() && std::isxdigit(static_cast<unsigned char>(u[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(u[i + 2]))) {
      out += static_cast<char>(std::stoi(u.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += u[i];
    }
  }
  return out;
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void gltf_uris(std::string_view json, const std::string& base, std::vector<std::string>& out) {
  const nlohmann::json doc = nlohmann::json::parse(json.begin(), json.end(), nullptr, false);
  if (!doc.is_object()) return;
  for (const char* list : {"buffers", "images"}) {
    auto it = doc.find(list);
    if (it == doc.end() || !it->is_array()) continue;
    for (const auto& item : *it) {
      if (!item.is_object()) continue;
      auto uri = item.find("uri");
      if (uri == item.end() || !uri->is_string()) continue;
      const std::string u = uri->get<std::string>();
      if (u.rfind("data:", 0) == 0) continue;
      out.push_back((fs::path(base) / url_decode(u)).string());
      out.push_back(url_decode(u));  // the readers also look beside the current folder
    }
  }
}

// Every other file the model's readers may have read: OBJ material libraries, glTF buffers and
// images, the texture file. Recorded with their hashes; a hit needs each unchanged.
std::vector<std::string> named_files(const std::string& model, std::string_view bytes, const RawMesh& loaded) {
  std::vector<std::string> out;
  const std::string base = fs::path(model).parent_path().string();
  const std::string ext = lower_extension(model);
  if (ext == ".obj") {
    LineCursor lines(bytes);
    std::string_view line;
    while (lines.next(line)) {
      TokenCursor t(line);
      std::string_view word;
      if (!t.next(word) || word != "mtllib") continue;
      while (t.next(word)) out.push_back((fs::path(base) / std::string(word)).string());
    }
  } else if (ext == ".gltf") {
    gltf_uris(bytes, base, out);
  } else if (ext == ".glb" && bytes.size() >= 20) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::uint32_t json_len = load_u32(p + 12, false);
    if (json_len <= bytes.size() - 20) gltf_uris(bytes.substr(20, json_len), base, out);
  }
  if (!loaded.texture_path.empty()) out.push_back(loaded.texture_path);
  return out;
}

std::string file_state(const std::string& path) {
  if (!path_exists(path)) return "absent";
  try {
    return hash_hex(read_regular_file(path, FileRole{"file", kMaxBufferFileBytes, true}));
  } catch (const InputError&) {
    return "unreadable";
  }
}

}  // namespace

std::string content_key(const RawMesh& m) {
  CacheKey k("content");
  k.add_doubles(m.positions.data(), m.positions.size());
  k.add_u32s(m.triangles.data(), m.triangles.size());
  k.add_floats(m.colors.data(), m.colors.size());
  k.add_floats(m.corner_texcoords.data(), m.corner_texcoords.size());
  k.add_floats(m.corner_normals.data(), m.corner_normals.size());
  add_texture(k, m.texture);
  return k.hex();
}

LoadedMesh load_mesh_cached(PreprocessCache& cache, const std::string& model, const LoadOptions& options, bool* hit) {
  if (hit) *hit = false;
  if (!cache.enabled()) return load_mesh(model, options);
  std::string bytes;
  const bool builtin = is_builtin_model(model);
  if (!builtin) {
    try {
      bytes = read_file_bytes(model);
    } catch (const InputError&) {
      return load_mesh(model, options);  // says what is wrong with the file, as without the cache
    }
  }
  CacheKey key("mesh");
  key.add(model);
  // A relative path's named files (and the texture path it records) depend on the folder it is read from.
  char cwd[4096];
  key.add(!builtin && fs::path(model).is_relative() && ::getcwd(cwd, sizeof cwd) ? std::string(cwd) : std::string());
  key.add(bytes);
  key.add(std::uint64_t(options.close_holes)).add(std::uint64_t(options.require_closed));
  key.add(std::uint64_t(options.split_vertices)).add(options.weld_epsilon).add(std::uint64_t(options.decode_textures));

  std::optional<std::optional<LoadedMesh>> back = read_back<std::optional<LoadedMesh>>(
      cache, key,
      [](const std::string& s) {
        ByteReader r(s);
        const std::uint64_t n = r.u64("named files");
        if (n > r.rest().size() / 16) ByteReader::fail("named files", "count beyond the entry's end");
        std::vector<std::pair<std::string, std::string>> files;
        for (std::uint64_t i = 0; i < n; ++i) {
          std::string path = r.str("named file");
          files.emplace_back(std::move(path), r.str("named file"));
        }
        // A named file changed since: a miss, rebuilt (its entry replaced by put()).
        for (const auto& [path, state] : files)
          if (file_state(path) != state) return std::optional<LoadedMesh>();
        return std::optional<LoadedMesh>(decode_loaded_mesh(r.rest()));
      },
      [](const std::optional<LoadedMesh>&) { return std::string(); });
  if (back && *back) {
    if (hit) *hit = true;
    return std::move(**back);
  }

  LoadedMesh lm = load_mesh(model, options);
  ByteWriter w;
  const std::vector<std::string> files = builtin ? std::vector<std::string>() : named_files(model, bytes, lm.mesh);
  w.u64(files.size());
  for (const std::string& f : files) {
    w.str(f);
    w.str(file_state(f));
  }
  w.raw(encode_loaded_mesh(lm));
  cache.put(key, w.bytes(), model + ", " + describe(lm.mesh));
  return lm;
}

ProgressiveHull build_hull_cached(PreprocessCache& cache, const RawMesh& original, const HullOptions& options, bool* hit) {
  if (hit) *hit = false;
  if (!cache.enabled()) return ProgressiveHull::build(original, options);
  CacheKey key("hull");
  key.add(std::uint64_t{kHullBuildVersion});
  key.add(content_key(original));
  key.add(std::uint64_t(options.target_faces)).add(std::uint64_t(options.outer)).add(std::uint64_t(options.inner));
  key.add(std::uint64_t(options.check_intersections)).add(std::uint64_t(options.max_valence));
  key.add(options.max_normal_change_deg).add(options.box_edge_lengths);
  std::optional<ProgressiveHull> back = read_back<ProgressiveHull>(
      cache, key, [](const std::string& s) { return decode_progressive_hull(s); },
      [&original](const ProgressiveHull& h) {
        return h.original().positions == original.positions && h.original().triangles == original.triangles
                   ? std::string()
                   : std::string("holds another original (a foreign file)");
      });
  if (back) {
    if (hit) *hit = true;
    if (options.progress) options.progress(1.0);
    return std::move(*back);
  }
  ProgressiveHull hull = ProgressiveHull::build(original, options);
  cache.put(key, encode_progressive_hull(hull),
            std::string(options.outer && options.inner ? "outer and inner hulls"
                        : options.inner                  ? "inner hulls"
                                                         : "outer hulls") +
                " of " + describe(original) + " to " + std::to_string(options.target_faces) + " faces");
  return hull;
}

ForestParts build_forest_cached(PreprocessCache& cache, const RawMesh& original, const ForestBuildOptions& options,
                                bool* hit, unsigned threads) {
  if (hit) *hit = false;
  CacheKey key("forest");
  key.add(std::uint64_t{kForestBuildVersion});
  if (cache.enabled()) {
    key.add(content_key(original));
    add_forest_options(key, options);
    std::optional<ForestParts> back = read_back<ForestParts>(
        cache, key, [](const std::string& s) { return decode_forest_parts(s); },
        [&original](const ForestParts& p) {
          return p.mesh.vertex_count == original.vertex_count() && p.mesh.face_count() == original.face_count()
                     ? std::string()
                     : std::string("is the forest of another mesh (a foreign file)");
        });
    if (back) {
      if (hit) *hit = true;
      if (options.progress) options.progress(1.0);
      return std::move(*back);
    }
  }
  ForestParts p;
  p.mesh = make_silhouette_mesh(original);
  const SilhouetteForest forest = build_silhouette_forest(p.mesh, options, &p.stats);
  p.forest = flatten_forest(p.mesh, forest, threads, options.cancel);
  throw_if_cancelled(options.cancel);
  p.bounds = build_frustum_bounds(p.forest, original, p.mesh.centre, threads, forest.chunk_roots);
  p.chunk_roots = forest.chunk_roots;
  p.mesh.centroids = std::vector<double>();  // build time only: a hit has none either
  if (cache.enabled()) cache.put(key, encode_forest_parts(p), "forest of " + describe(original));
  return p;
}

SilhouetteLadder build_ladder_cached(PreprocessCache& cache, const RawMesh& original, ProgressiveHull& hull,
                                     const SilhouetteLadderOptions& options, bool* hit) {
  if (hit) *hit = false;
  if (!cache.enabled()) {
    SilhouetteLadder ladder = build_silhouette_ladder(original, hull, options);
    for (SilhouetteLevel& l : ladder.levels) l.silhouette_mesh.centroids = std::vector<double>();  // as a hit
    return ladder;
  }
  CacheKey key("ladder");
  key.add(std::uint64_t{kLadderBuildVersion}).add(std::uint64_t{kHullBuildVersion}).add(std::uint64_t{kForestBuildVersion});
  key.add(content_key(original));
  key.add(hull.to_bytes());  // the sequence's own records
  key.add(options.face_ratio).add(std::uint64_t(options.coarsest_faces)).add(options.deviation_tolerance);
  add_forest_options(key, options.forest);
  std::optional<SilhouetteLadder> back = read_back<SilhouetteLadder>(
      cache, key, [](const std::string& s) { return decode_silhouette_ladder(s); },
      [&original](const SilhouetteLadder& l) {
        return !l.levels.empty() && l.levels[0].faces == original.face_count()
                   ? std::string()
                   : std::string("is the ladder of another mesh (a foreign file)");
      });
  if (back) {
    if (hit) *hit = true;
    if (options.progress) options.progress(1.0);
    return std::move(*back);
  }
  SilhouetteLadder ladder = build_silhouette_ladder(original, hull, options);
  for (SilhouetteLevel& l : ladder.levels) l.silhouette_mesh.centroids = std::vector<double>();  // as a hit
  cache.put(key, encode_silhouette_ladder(ladder),
            "silhouette ladder of " + describe(original) + ", " + std::to_string(ladder.levels.size()) + " levels");
  return ladder;
}

BakeResult bake_maps_cached(PreprocessCache& cache, const RawMesh& original, const RawMesh& coarse,
                            const BakeOptions& options, bool* hit) {
  if (hit) *hit = false;
  if (!cache.enabled()) return bake_maps(original, coarse, options);
  CacheKey key("bake");
  key.add(std::uint64_t{kBakeVersion});
  key.add(content_key(original)).add(content_key(coarse));
  key.add(std::uint64_t(options.texels_per_face)).add(std::uint64_t(std::int64_t(options.gutter)));
  key.add(std::uint64_t(options.sampler)).add(options.max_distance);
  key.add(std::uint64_t(options.texture_width)).add(std::uint64_t(options.texture_height));
  if (options.texture)
    key.add(std::string_view(reinterpret_cast<const char*>(options.texture->data()), options.texture->size()));
  else
    key.add(std::string_view());
  std::optional<BakeResult> back = read_back<BakeResult>(
      cache, key, [](const std::string& s) { return decode_bake_result(s); },
      [&coarse](const BakeResult& b) {
        return b.layout.face_count() == coarse.face_count() ? std::string()
                                                           : std::string("is the bake of another hull (a foreign file)");
      });
  if (back) {
    if (hit) *hit = true;
    if (options.progress) options.progress(1.0);
    return std::move(*back);
  }
  BakeResult b = bake_maps(original, coarse, options);
  cache.put(key, encode_bake_result(b),
            "bake of " + describe(coarse) + " at " + std::to_string(options.texels_per_face) + " texels");
  return b;
}

}  // namespace silclip
