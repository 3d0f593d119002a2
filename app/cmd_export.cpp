// silclip export: the coarse hull with its baked maps as binary glTF 2.0 (.glb).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bake/bake_maps.h"
#include "bake_inputs.h"
#include "cli_args.h"
#include "commands.h"
#include "json_output.h"
#include "hull/progressive_hull.h"
#include "core/atomic_file.h"
#include "io/baked_hull_gltf.h"
#include "core/input_error.h"

namespace silclip {

const char* const kExportHelp =
    "usage: silclip export MODEL --faces N [--texels T] [--sampler normal|closest] [--texture FILE]\n"
    "                      [--max-distance F] [--close-holes] [--split-vertices] -o OUT.glb [--json]\n"
    "\n"
    "The outer progressive hull with N faces and the maps baked from the original (as silclip\n"
    "bake makes them) in one binary glTF 2.0 file, for any glTF viewer or engine: the normal map\n"
    "in tangent space (each face has its own corners, NORMAL and TANGENT, so the conversion from\n"
    "the bake's object space is exact) as the material's normalTexture, the colour map (when the\n"
    "model has vertex colours or a texture) as its baseColorTexture, both PNG inside the file.\n"
    "The silhouette is not clipped: that needs the original at draw time (silclip render).\n"
    "Written atomically.\n"
    "\n"
    "  --texels T         texels per face (default 512)\n"
    "  --sampler S        normal (default, the paper's) or closest, as silclip bake\n"
    "  --texture FILE     the original's texture (read from the model when it names one)\n"
    "  --max-distance F   normal shooting's reach, x bounding-box diagonal (default 0.05; not\n"
    "                     with --sampler closest)\n"
    "  --json             faces, width, height, bytes, color_map, hull_s, bake_s, time_s\n";

int cmd_export(const Args& argv) {
  const auto t0 = std::chrono::steady_clock::now();
  const CliArgs a = parse_model_args("export", argv, bake_option_specs({}));
  check_bake_usage(a, "export");
  if (!a.has("--output")) throw InputError("export needs -o OUT.glb (the binary glTF to write)");
  BakeInputs in;
  parse_bake_options(a, &in);
  const std::string out = output_file_option(a, "--output", {".glb"}, "export writes .glb");
  load_bake_inputs(a, &in);
  const LoadedMesh& lm = in.model;

  const auto t_hull = std::chrono::steady_clock::now();
  const RawMesh coarse = outer_hull_mesh(lm.mesh, in.faces);
  const double hull_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_hull).count();
  const BakeResult r = bake_maps(lm.mesh, coarse, in.options);
  const auto t_write = std::chrono::steady_clock::now();
  const std::string name = std::filesystem::path(lm.report.source).stem().string();
  const std::string glb = baked_hull_glb(coarse, r, name);
  write_text_atomically(out, glb);
  const double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_write).count();

  nlohmann::ordered_json j;
  j["model"] = lm.report.source;
  j["faces"] = coarse.face_count();
  j["vertices"] = 3 * coarse.face_count();
  j["sampler"] = in.sampler;
  j["texels_per_face"] = in.options.texels_per_face;
  j["width"] = r.layout.width;
  j["height"] = r.layout.height;
  j["color_map"] = !r.color_map.empty();
  j["fallback_fraction"] = r.fallback_fraction;
  j["bytes"] = glb.size();
  j["hull_s"] = hull_s;
  j["bake_s"] = r.time_s;
  j["write_s"] = write_s;
  j["time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  j["output"] = out;
  j["peak_rss_mb"] = peak_rss_mb();
  if (a.flag("--json"))
    print_json(j);
  else
    std::printf("exported %s's %zu-face hull with its %dx%d %s -> %s (%zu bytes)\n", lm.report.source.c_str(),
                coarse.face_count(), r.layout.width, r.layout.height,
                r.color_map.empty() ? "normal map" : "normal and colour maps", out.c_str(), glb.size());
  return 0;
}

}  // namespace silclip
