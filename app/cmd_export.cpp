// silclip export: the coarse hull with its baked maps as glTF 2.0 (.glb, or .gltf with its
// files), at one face count or at several as levels of detail.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bake/bake_maps.h"
#include "bake_inputs.h"
#include "cli_args.h"
#include "command_cache.h"
#include "commands.h"
#include "io/cached_preprocessing.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "hull/one_sided_distance.h"
#include "hull/progressive_hull.h"
#include "io/baked_hull_gltf.h"
#include "mesh/mesh_measures.h"
#include "json_output.h"

namespace silclip {

const char* const kExportHelp =
    "usage: silclip export MODEL (--faces N | --lod N1,N2,... [--lod-nodes]) [--texels T]\n"
    "                      [--sampler normal|closest] [--texture FILE] [--max-distance F]\n"
    "                      [--gutter G|auto] [--mipmaps] [--png-level L] [--close-holes]\n"
    "                      [--split-vertices] [--no-cache]"
    " -o OUT.glb|OUT.gltf [--json]\n"
    "\n"
    "The outer progressive hull with N faces and the maps baked from the original (as silclip\n"
    "bake makes them) as glTF 2.0, for any glTF viewer or engine: the normal map in tangent space\n"
    "(each face has its own corners, NORMAL and TANGENT, so the conversion from the bake's object\n"
    "space is exact) as the material's normalTexture, the colour map (when the model has vertex\n"
    "colours or a texture) as its baseColorTexture; both PNG at zlib's best compression, RGB when\n"
    "opaque, sampled linearly. OUT.glb is one binary file; OUT.gltf\n"
    "writes OUT.gltf, OUT.bin, OUT_normal.png (and OUT_color.png) with relative URIs. The\n"
    "silhouette is not clipped: that needs the original at draw time (silclip render). All files\n"
    "are written as one set: all of them or, on failure, none.\n"
    "\n"
    "  --faces N          the hull's face count\n"
    "  --lod N1,N2,...    levels of detail in one file: the hull at each face count (increasing,\n"
    "                     from one hull sequence), each with its own bake, as MSFT_lod\n"
    "                     alternatives of the finest level's node, with MSFT_screencoverage hints:\n"
    "                     c = R / (d x 1080), the fraction of a 1080-px-high screen the bounding\n"
    "                     sphere (radius R) covers when the level's deviation d from the original\n"
    "                     is 0.5 px; as .gltf, each level's maps are OUT_<faces>_normal.png ...\n"
    "  --lod-nodes        with --lod: one node per level, each in its own scene, instead of MSFT_lod\n"
    "  --texels T         texels per face (default 512)\n"
    "  --gutter G         texels around each tile (default auto: grows with the tile so that the\n"
    "                     first mip levels stay exact; larger costs texels, mixes less)\n"
    "  --mipmaps          the sampler asks for mipmaps (LINEAR_MIPMAP_LINEAR). The maps are\n"
    "                     dilated and ordered for mipmaps either way, for engines that build them\n"
    "                     anyway; coarse levels still mix tiles (see docs/benchmarks.md)\n"
    "  --png-level L      zlib's level for the maps, 0 to 9 (default 9: the smallest files; 6\n"
    "                     writes them 6-8 % larger in about a tenth of the time)\n"
    "  --sampler S        normal (default, the paper's) or closest, as silclip bake\n"
    "  --texture FILE     the original's texture (read from the model when it names one)\n"
    "  --max-distance F   normal shooting's reach, x bounding-box diagonal (default 0.05; not\n"
    "                     with --sampler closest)\n"
    "  --no-cache         build the hulls and bakes even when the preprocessing cache has\n"
    "                     them, and store nothing (silclip cache --help)\n"
    "  --json             faces, width, height, levels (faces requested and built, deviation,\n"
    "                     screen coverage), files (path, bytes), bytes, hull_s, bake_s, time_s\n"
    "\n"
    "asset.extras in the file: the source model's file name, the faces asked for and built per\n"
    "level, texels per face, gutter, sampler and silclip's version.\n";

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// --lod's list: positive integers, strictly increasing. Throws InputError (one line).
std::vector<std::size_t> parse_lod_list(const std::string& text) {
  std::vector<std::size_t> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const bool digits = !item.empty() && item.size() <= 10 &&
                        std::all_of(item.begin(), item.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    if (!digits)
      throw InputError("--lod " + text + ": '" + item + "' is not a face count; give increasing counts such as 500,2000,8000");
    const std::size_t n = std::stoull(item);
    if (n < 4) throw InputError("--lod " + text + ": " + item + " faces is below 4, the least a closed hull has");
    if (!out.empty() && n == out.back())
      throw InputError("--lod " + text + ": " + item + " repeats; give each face count once");
    if (!out.empty() && n < out.back())
      throw InputError("--lod " + text + ": " + item + " after " + std::to_string(out.back()) +
                       " is not increasing; give the counts from coarse to fine");
    out.push_back(n);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() < 2) throw InputError("--lod " + text + ": give at least two face counts (one is --faces N)");
  return out;
}

}  // namespace

int cmd_export(const Args& argv) {
  const auto t0 = std::chrono::steady_clock::now();
  CliArgs a = parse_model_args("export", argv, bake_option_specs({{"--lod", true}, {"--lod-nodes", false}, {"--mipmaps", false}, {"--png-level", true}}));
  std::vector<std::size_t> lod;  // coarse to fine, as given
  if (a.has("--lod")) {
    if (a.has("--faces")) throw InputError("--faces and --lod: give one (--lod N1,N2,... holds every face count)");
    lod = parse_lod_list(a.value("--lod"));
    // The shared checks and the model's bound apply to the coarsest level; the finest is
    // checked against the model below.
    a.values["--faces"] = std::to_string(lod.front());
  } else if (a.flag("--lod-nodes")) {
    throw InputError("--lod-nodes goes with --lod N1,N2,... (one node per level)");
  }
  check_bake_usage(a, "export");
  if (!a.has("--output")) throw InputError("export needs -o OUT.glb or OUT.gltf (the glTF file to write)");
  BakeInputs in;
  parse_bake_options(a, &in);
  const int png_level = static_cast<int>(a.integer("--png-level", 9, 0, 9));
  const std::string out = output_file_option(a, "--output", {".glb", ".gltf"}, "export writes .glb or .gltf");
  try {
    load_bake_inputs(a, &in);
  } catch (const InputError& e) {
    // --faces stands for the coarsest level here: name the option the user gave.
    const std::string what = e.what(), faces = "--faces must be between 4 and ";
    if (lod.empty() || what.rfind(faces, 0) != 0) throw;
    throw InputError("--lod " + a.value("--lod") + ": " + std::to_string(lod.front()) + " is above the " +
                     what.substr(faces.size(), what.find(',') - faces.size()) + " faces of " + a.positional.at(0));
  }
  const LoadedMesh& lm = in.model;
  if (!lod.empty() && lod.back() > lm.mesh.face_count())
    throw InputError("--lod " + a.value("--lod") + ": " + std::to_string(lod.back()) + " is above the " +
                     std::to_string(lm.mesh.face_count()) + " faces of " + lm.report.source);
  if (!lod.empty()) {
    // The finest level's atlas, against the one limit, as load_bake_inputs checked the coarsest.
    const bool color = lm.mesh.has_colors() || (in.options.texture && lm.mesh.has_texcoords());
    const std::string refusal =
        bake_size_refusal(lod.back(), in.options.texels_per_face, in.options.gutter, color, lm.mesh.face_count());
    if (!refusal.empty())
      throw InputError("--lod " + std::to_string(lod.back()) + ": the atlas: " + refusal + ": use fewer --texels or faces");
  }

  // The hulls, finest first: one sequence gives every level.
  CommandCache cache(a);
  const auto t_hull = std::chrono::steady_clock::now();
  std::vector<std::size_t> requested;
  std::vector<RawMesh> hulls;
  if (lod.empty()) {
    requested.push_back(in.faces);
    hulls.push_back(cache.outer_hull_mesh(lm.mesh, in.faces));
  } else {
    HullOptions o;
    o.target_faces = lod.front();
    o.outer = true;
    o.inner = false;
    bool hull_hit = false;
    ProgressiveHull h = build_hull_cached(cache.store(), lm.mesh, o, &hull_hit);
    cache.count(hull_hit, "the hull sequence");
    const std::string why = h.why_stopped(false, lod.front());
    if (!why.empty())
      throw InputError("--lod " + a.value("--lod") + ": " + why + "; give a coarsest level of at least " +
                       std::to_string(h.faces_at_level(h.max_level())));
    for (auto it = lod.rbegin(); it != lod.rend(); ++it) {
      h.set_level(h.level_for_faces(*it, false));
      hulls.push_back(h.mesh());
      requested.push_back(*it);
      if (hulls.size() > 1 && hulls.back().face_count() == hulls[hulls.size() - 2].face_count())
        throw InputError("--lod " + a.value("--lod") + ": " + std::to_string(*it) + " and " +
                         std::to_string(requested[requested.size() - 2]) + " give the same " +
                         std::to_string(hulls.back().face_count()) + "-face hull; give counts further apart");
    }
  }
  const double hull_s = seconds_since(t_hull);

  // Each level's own bake, and its one-sided deviation from the original (the coverage hint).
  std::vector<BakeResult> bakes;
  double bake_s = 0;
  for (const RawMesh& hull : hulls) {
    bool bake_hit = false;
    bakes.push_back(bake_maps_cached(cache.store(), lm.mesh, hull, in.options, &bake_hit));
    cache.count(bake_hit, "the bake of " + std::to_string(hull.face_count()) + " faces");
    bake_s += bakes.back().time_s;
  }
  cache.note_hits();
  const auto t_dev = std::chrono::steady_clock::now();
  const SurfaceDistance to_original(lm.mesh, 0, nullptr);
  std::vector<double> deviation;
  for (const RawMesh& hull : hulls) deviation.push_back(one_sided_distance(hull, to_original, 4, 1, 0, nullptr).max);
  const double deviation_s = seconds_since(t_dev);

  const auto t_write = std::chrono::steady_clock::now();
  BakedHullExport e;
  e.name = std::filesystem::path(lm.report.source).stem().string();
  e.source = std::filesystem::path(lm.report.source).filename().string();
  e.texels_per_face = in.options.texels_per_face;
  e.gutter = bakes.front().layout.gutter;
  e.sampler = in.sampler;
  e.lod = a.flag("--lod-nodes") ? GltfLodLayout::Nodes : GltfLodLayout::MsftLod;
  e.mipmaps = a.flag("--mipmaps");
  e.png_level = png_level;
  for (std::size_t i = 0; i < hulls.size(); ++i) e.levels.push_back({&hulls[i], &bakes[i], requested[i], deviation[i]});
  const std::vector<GltfFile> files = write_baked_hull_gltf(e, out);
  const double write_s = seconds_since(t_write);

  const double radius = 0.5 * bounding_box(hulls.front()).diagonal();  // as the file's coverage hints
  std::size_t total_bytes = 0;
  nlohmann::ordered_json jfiles = nlohmann::ordered_json::array();
  for (const GltfFile& f : files) {
    total_bytes += f.bytes.size();
    jfiles.push_back({{"path", f.path}, {"bytes", f.bytes.size()}});
  }
  nlohmann::ordered_json jlevels = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < hulls.size(); ++i)
    jlevels.push_back({{"faces_requested", requested[i]},
                       {"faces", hulls[i].face_count()},
                       {"width", bakes[i].layout.width},
                       {"height", bakes[i].layout.height},
                       {"deviation", deviation[i]},
                       {"screen_coverage", lod_screen_coverage(radius, deviation[i])},
                       {"bake_s", bakes[i].time_s}});

  nlohmann::ordered_json j;
  j["model"] = lm.report.source;
  j["faces_requested"] = requested.front();
  j["faces"] = hulls.front().face_count();
  j["vertices"] = 3 * hulls.front().face_count();
  j["sampler"] = in.sampler;
  j["texels_per_face"] = in.options.texels_per_face;
  j["gutter"] = e.gutter;
  j["width"] = bakes.front().layout.width;
  j["height"] = bakes.front().layout.height;
  j["color_map"] = !bakes.front().color_map.empty();
  j["fallback_fraction"] = bakes.front().fallback_fraction;
  j["levels"] = jlevels;
  if (hulls.size() > 1) j["lod"] = e.lod == GltfLodLayout::Nodes ? "nodes" : "MSFT_lod";
  j["files"] = jfiles;
  j["bytes"] = total_bytes;
  j["hull_s"] = hull_s;
  j["bake_s"] = bake_s;
  j["deviation_s"] = deviation_s;
  j["write_s"] = write_s;
  j["time_s"] = seconds_since(t0);
  j["output"] = out;
  j["cache"] = cache.state();
  j["peak_rss_mb"] = peak_rss_mb();
  if (a.flag("--json")) {
    print_json(j);
  } else {
    std::string faces;
    for (const RawMesh& h : hulls) faces += (faces.empty() ? "" : ", ") + std::to_string(h.face_count());
    std::printf("exported %s's %s-face hull%s with %s -> %s (%zu files, %zu bytes)\n", lm.report.source.c_str(),
                faces.c_str(), hulls.size() > 1 ? "s" : "",
                bakes.front().color_map.empty() ? "its normal map" : "its normal and colour maps", out.c_str(),
                files.size(), total_bytes);
  }
  return 0;
}

}  // namespace silclip
