// silclip bake: normal and colour maps of the original over the coarse hull's atlas (paper §4).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bake/atlas_dilation.h"
#include "bake/bake_maps.h"
#include "bake_inputs.h"
#include "cli_args.h"
#include "command_cache.h"
#include "commands.h"
#include "io/cached_preprocessing.h"
#include "json_output.h"
#include "hull/progressive_hull.h"
#include "core/atomic_file.h"
#include "io/image_io.h"
#include "core/input_error.h"
#include "mesh/load_mesh.h"

namespace silclip {

const char* const kBakeHelp =
    "usage: silclip bake MODEL --faces N [--texels T] [--sampler normal|closest] [--texture FILE]\n"
    "                    [--max-distance F] [--gutter N|auto] [--close-holes] [--split-vertices]\n"
    "                    [--no-cache] -o DIR [--json]\n"
    "\n"
    "Bakes the original's look onto its outer progressive hull with N faces (paper section 4):\n"
    "one right-triangle tile per coarse face in one atlas, each texel sampled by shooting along\n"
    "the coarse surface's interpolated normal (or, with --sampler closest, by the closest point,\n"
    "for comparison). Writes DIR/normal.png (object-space normals), DIR/color.png (when the model\n"
    "has vertex colours or a texture), DIR/debug.png (grey inside, blue gutter, red fallback,\n"
    "yellow where neighbouring texels sample far-apart points of the original),\n"
    "DIR/layout.json and DIR/coarse.obj (the hull with the atlas UVs), all together: written to\n"
    "temporary names first, renamed only once every one is written (an older color.png that this\n"
    "bake has no colour map for is removed).\n"
    "\n"
    "  --texels T         texels per face (default 512: tiles with legs of 32 texels)\n"
    "  --gutter N|auto    texels around each tile (default auto: 2 for legs under 64 texels, then\n"
    "                     4, 8, 17, 34, 68 each time the leg doubles, so that mip levels stay exact\n"
    "                     down to tiles of 32 to 64 texels); the texels no tile owns take their\n"
    "                     nearest tile's values\n"
    "  --sampler S        normal (default: shoot along the interpolated normal, the paper's) or\n"
    "                     closest (the closest point of the original, for comparison)\n"
    "  --texture FILE     the original's texture (read from the model when it names one)\n"
    "  --max-distance F   normal shooting's reach, x bounding-box diagonal (default 0.05; not\n"
    "                     with --sampler closest)\n"
    "  --no-cache         build the hull and the bake even when the preprocessing cache has\n"
    "                     them, and store nothing (silclip cache --help)\n"
    "  --json             time_s, rays, rays_per_s, fallback_fraction, discontinuities, width, height,\n"
    "                     gutter, mip_exact_levels, mip_mixed_fraction (per mip level: the share of\n"
    "                     the tiles' area whose bilinear lookup reads another tile), peak_estimate_mb\n";

int cmd_bake(const Args& argv) {
  const CliArgs a = parse_model_args("bake", argv, bake_option_specs({}));
  check_bake_usage(a, "bake");
  if (!a.has("--output")) throw InputError("bake needs -o DIR (the folder for the maps)");
  BakeInputs in;
  parse_bake_options(a, &in);
  namespace fs = std::filesystem;
  if (a.value("--output").empty()) throw InputError("-o needs a folder name");
  const fs::path dir(a.value("--output"));
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  if (fs::exists(parent) && !fs::is_directory(parent))
    throw InputError(parent.string() + " is a file, not a folder: cannot write the maps there");
  if (!fs::is_directory(parent))
    throw InputError(parent.string() + " does not exist: cannot write the maps there");
  if (fs::exists(dir) && !fs::is_directory(dir)) throw InputError(dir.string() + " is a file, not a folder");
  // Refused now, not after the hull and the bake: a folder that takes no new file (a probe file
  // tells what access() cannot tell root: /proc, a read-only file system).
  check_folder_takes_files("-o " + dir.string(), (fs::exists(dir) ? dir : parent).string());
  for (const char* name : {"normal.png", "debug.png", "color.png", "layout.json", "coarse.obj"})
    if (fs::is_directory(dir / name))
      throw InputError((dir / name).string() + " is a folder: the bake cannot write its " + name + " there");
  load_bake_inputs(a, &in);
  const LoadedMesh& lm = in.model;
  const BakeOptions& bo = in.options;
  const std::string& sampler = in.sampler;
  const long long faces = static_cast<long long>(in.faces);
  const auto t_hull = std::chrono::steady_clock::now();
  CommandCache cache(a);
  const RawMesh coarse = cache.outer_hull_mesh(lm.mesh, static_cast<std::size_t>(faces));
  const double hull_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_hull).count();

  bool bake_hit = false;
  const BakeResult r = bake_maps_cached(cache.store(), lm.mesh, coarse, bo, &bake_hit);
  cache.count(bake_hit, "the bake");
  cache.note_hits();
  {
    std::error_code ec;
    if (!fs::exists(dir) && !fs::create_directory(dir, ec) && ec)
      throw InputError("cannot create " + dir.string() + ": " + ec.message());
  }
  const int W = r.layout.width, H = r.layout.height;
  // One set: the maps, the layout and the hull they belong to land together or not at all.
  AtomicFileSet files;
  stage_image_rgba8(files, (dir / "normal.png").string(), W, H, r.normal_map.data());
  stage_image_rgba8(files, (dir / "debug.png").string(), W, H, r.debug_map.data());
  if (!r.color_map.empty())
    stage_image_rgba8(files, (dir / "color.png").string(), W, H, r.color_map.data());
  else
    files.remove_on_commit((dir / "color.png").string());  // an older bake's: not this layout's
  files.stage_text((dir / "layout.json").string(), atlas_layout_json(r.layout));

  {
    // The coarse hull the maps belong to, with the atlas UVs per corner, as OBJ.
    std::string obj = "# silclip bake: the coarse hull of " + lm.report.source + ", uv from layout.json\n";
    char line[160];
    for (std::size_t v = 0; v < coarse.vertex_count(); ++v) {
      std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", coarse.positions[3 * v], coarse.positions[3 * v + 1],
                    coarse.positions[3 * v + 2]);
      obj += line;
    }
    for (std::size_t f = 0; f < coarse.face_count(); ++f)
      for (int c = 0; c < 3; ++c) {
        // OBJ's v grows upwards, the atlas's rows downwards.
        std::snprintf(line, sizeof line, "vt %.9g %.9g\n", r.layout.corners_uv[6 * f + 2 * c],
                      1.0 - r.layout.corners_uv[6 * f + 2 * c + 1]);
        obj += line;
      }
    for (std::size_t f = 0; f < coarse.face_count(); ++f) {
      std::snprintf(line, sizeof line, "f %u/%zu %u/%zu %u/%zu\n", coarse.triangles[3 * f] + 1, 3 * f + 1,
                    coarse.triangles[3 * f + 1] + 1, 3 * f + 2, coarse.triangles[3 * f + 2] + 1, 3 * f + 3);
      obj += line;
    }
    files.stage_text((dir / "coarse.obj").string(), obj);
  }
  files.commit();

  nlohmann::ordered_json j;
  j["model"] = lm.report.source;
  j["faces"] = coarse.face_count();
  j["sampler"] = sampler;
  j["texels_per_face"] = bo.texels_per_face;
  j["width"] = W;
  j["height"] = H;
  j["gutter"] = r.layout.gutter;
  j["mip_exact_levels"] = r.layout.mip_exact_levels;
  if (a.flag("--json")) j["mip_mixed_fraction"] = atlas_mip_safety(r.layout).mixed_fraction;
  j["texels"] = r.texels;
  j["time_s"] = r.time_s;
  j["sample_s"] = r.sample_s;
  j["rays"] = r.rays;
  j["rays_per_s"] = r.sample_s > 0 ? static_cast<double>(r.rays) / r.sample_s : 0.0;
  j["fallback_fraction"] = r.fallback_fraction;
  j["discontinuities"] = r.discontinuities;
  j["color_map"] = !r.color_map.empty();
  j["hull_s"] = hull_s;
  j["output"] = dir.string();
  j["cache"] = cache.state();
  j["peak_rss_mb"] = peak_rss_mb();
  j["peak_estimate_mb"] =
      static_cast<double>(bake_peak_bytes(r.layout, !r.color_map.empty(), lm.mesh.face_count())) / (1024.0 * 1024.0);
  if (a.flag("--json"))
    print_json(j);
  else
    std::printf("baked %s onto its %zu-face hull (%s sampler): %dx%d atlas, %zu texels in %.3f s, %.1f%% fallback, "
                "%zu discontinuities -> %s\n",
                lm.report.source.c_str(), coarse.face_count(), sampler.c_str(), W, H, r.texels, r.time_s,
                100.0 * r.fallback_fraction, r.discontinuities, dir.string().c_str());
  return 0;
}

}  // namespace silclip
