// silclip bench: the paper's Tables 1 and 2 and the speed-against-error report, for each MODEL,
// as markdown or one JSON object. Table 2: the anchored-cone forest against brute force over
// random views (silhouette_statistics.h, as `silclip silhouette`). Table 1: per-frame times of drawing
// the original against silhouette clipping, three eyes at 3R. Speed against error: for coarse
// hulls of several sizes, one level of one progressive hull each, the frame time of silhouette
// clipping beside what the coarse hull alone would get wrong (its outline, in pixels per pixel
// of the original's) and what clipping leaves (coverage_error.h), and the hull's volume excess.
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "bake/atlas_layout.h"
#include "bake/bake_maps.h"
#include "bench_scene.h"
#include "cli_args.h"
#include "commands.h"
#include "json_output.h"
#include "gl_context.h"
#include "hull/progressive_hull.h"
#include "core/input_error.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_measures.h"
#include "render/coverage_error.h"
#include "render/gl_program.h"
#include "render/offscreen_target.h"
#include "render/silhouette_clipping.h"
#include "silhouette/adversarial_views.h"
#include "silhouette/forest_builder.h"
#include "silhouette/random_views.h"
#include "silhouette_statistics.h"

namespace silclip {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::vector<std::size_t> parse_levels(const std::string& text) {
  std::vector<std::size_t> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const long long v = std::strtoll(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 4 || v > (1LL << 31))
      throw InputError("--levels expects face counts of at least 4 separated by commas, got '" + text + "'");
    out.push_back(static_cast<std::size_t>(v));
  }
  if (out.empty()) throw InputError("--levels expects face counts separated by commas, got '" + text + "'");
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// `frames` frames of one mode; the median of each time, and the last frame's pixels.
struct Drawn {
  FrameStats median;
  std::vector<std::uint8_t> rgba;
};

Drawn draw(SilhouetteClippingScene& scene, RenderMode mode, const RenderCamera& cam, const OffscreenTarget& target,
           int frames) {
  std::vector<FrameStats> runs;
  runs.reserve(static_cast<std::size_t>(frames));
  bind_offscreen_target(target);
  // One frame first, untimed: the first after a new coarse mesh pays for its upload and, in
  // many drivers, for compiling shaders.
  render_frame(scene, mode, cam);
  glFinish();
  for (int f = 0; f < frames; ++f) {
    runs.push_back(render_frame(scene, mode, cam));
    glFinish();
  }
  Drawn d;
  d.median = median_frame_stats(runs);
  d.rgba = read_rgba(target);
  return d;
}

// What silhouette clipping costs per frame (paper Table 1): extraction + stencil setting
// (contours, fans, the fan pass) + the coarse hull's pass.
double clipping_ms(const FrameStats& s) {
  return s.cpu_extract_ms + s.cpu_contours_ms + s.cpu_fans_ms + s.gpu_stencil_ms + s.gpu_coarse_ms;
}

nlohmann::ordered_json table2(const RawMesh& mesh, std::size_t views, std::uint64_t seed, std::size_t adversarial,
                              SceneForest* keep) {
  nlohmann::ordered_json j;
  const auto t_build = Clock::now();
  SceneForest sf;
  sf.silhouette_mesh = make_silhouette_mesh(mesh);
  const SilhouetteMesh& sm = sf.silhouette_mesh;
  sf.forest = flatten_forest(sm, build_silhouette_forest(sm));
  j["build_s"] = seconds_since(t_build);
  j["nodes"] = sf.forest.nodes;
  j["memory_mb"] = static_cast<double>(sf.forest.bytes()) / (1024.0 * 1024.0);
  BruteForceSilhouette brute(sm);
  std::vector<std::uint64_t> buffer(sm.edge_count() + 1);
  const std::vector<double> eyes = random_view_eyes(sm.centre, sm.radius, views, seed);
  const std::vector<Run> runs = time_views(
      sm, eyes, buffer.data(),
      {[&](const float* e, std::uint64_t* o, ExtractionStats* s) { return extract_silhouette(sf.forest, e, o, s); },
       [&](const float* e, std::uint64_t* o, ExtractionStats* s) { return brute.extract(e, o, s); }});
  put_table2_fields(j, runs[0], runs[1]);
  j["mismatched_views"] = count_mismatches(sm, eyes, sf.forest, brute);
  const std::vector<double> hard = adversarial_view_eyes(sm, sf.forest, adversarial, seed);
  j["adversarial_views"] = hard.size() / 3;
  j["adversarial_mismatched"] = count_mismatches(sm, hard, sf.forest, brute);
  *keep = std::move(sf);
  return j;
}

struct RenderSettings {
  std::size_t faces = 500;
  std::vector<std::size_t> levels;
  int width = 512, height = 512, frames = 10;
};

// Table 1 and the speed-against-error rows of one model (GL context current).
void render_tables(const RawMesh& original, SceneForest forest, const RenderSettings& rs, nlohmann::ordered_json* t1,
                   nlohmann::ordered_json* speed_error) {
  std::vector<std::size_t> sizes;
  for (std::size_t n : rs.levels)
    if (n < original.face_count()) sizes.push_back(n);
  const std::size_t smallest = std::min(rs.faces, sizes.empty() ? rs.faces : sizes.front());
  HullOptions ho;
  ho.target_faces = smallest;
  const auto t_hull = Clock::now();
  ProgressiveHull hull = ProgressiveHull::build(original, ho);
  const double hull_s = seconds_since(t_hull);
  const double original_volume = signed_volume(original);
  const std::vector<RenderCamera> cams = three_fixed_eyes(original, rs.width, rs.height);
  OffscreenTarget target = create_offscreen_target(rs.width, rs.height);
  SilhouetteClippingScene scene;
  bool created = false;
  std::vector<std::vector<std::uint8_t>> original_rgba;
  std::vector<double> original_ms;

  // One level of the hull with its bake in the scene; returns the coarse mesh (kept alive).
  std::unique_ptr<RawMesh> coarse;
  std::unique_ptr<BakeResult> bake;
  double bake_s = 0;
  auto use_level = [&](int level) {
    hull.set_level(level);
    auto next = std::make_unique<RawMesh>(hull.mesh());
    const auto t_bake = Clock::now();
    auto next_bake = std::make_unique<BakeResult>(bake_maps(original, *next, BakeOptions{}));
    bake_s = seconds_since(t_bake);
    if (!created) {
      create_scene(scene, original, std::move(forest), *next, next_bake.get());
      created = true;
    } else {
      set_scene_coarse(scene, *next, next_bake.get());
    }
    coarse = std::move(next);
    bake = std::move(next_bake);
  };

  // A size the hull does not reach (its sequence ends above it) gives its last level: said once.
  auto level_of = [&](std::size_t faces) {
    const int level = hull.level_for_faces(faces, false);
    const std::size_t got = hull.faces_at_level(level);
    if (got != faces)
      std::fprintf(stderr, "silclip bench: the hull's nearest level to %zu faces has %zu\n", faces, got);
    return level;
  };
  use_level(level_of(rs.faces));
  // Table 1: means over the eyes of the medians over the frames.
  double orig = 0, extract = 0, stencil = 0, coarse_ms = 0, hull_test = 0, aa_extra = 0;
  for (const RenderCamera& cam : cams) {
    const Drawn o = draw(scene, RenderMode::Original, cam, target, rs.frames);
    const Drawn c = draw(scene, RenderMode::Clipped, cam, target, rs.frames);
    const Drawn aa = draw(scene, RenderMode::ClippedAA, cam, target, rs.frames);
    original_rgba.push_back(o.rgba);
    original_ms.push_back(o.median.gpu_original_ms);
    orig += o.median.gpu_original_ms;
    extract += c.median.cpu_extract_ms;
    stencil += c.median.cpu_contours_ms + c.median.cpu_fans_ms + c.median.gpu_stencil_ms;
    coarse_ms += c.median.gpu_coarse_ms;
    hull_test += c.median.cpu_hull_test_ms;
    aa_extra += aa.median.gpu_antialias_ms + aa.median.gpu_coarse_ms - c.median.gpu_coarse_ms;
  }
  const double n = static_cast<double>(cams.size());
  const double total = (extract + stencil + coarse_ms) / n;
  nlohmann::ordered_json& j = *t1;
  j["coarse_faces"] = coarse->face_count();
  j["original_gpu_ms"] = orig / n;
  j["extract_cpu_ms"] = extract / n;
  j["stencil_ms"] = stencil / n;
  j["coarse_gpu_ms"] = coarse_ms / n;
  j["total_ms"] = total;
  j["convex_hull_test_cpu_ms"] = hull_test / n;
  j["antialias_extra_ms"] = aa_extra / n;
  j["original_over_total"] = total > 0 ? orig / n / total : 0.0;
  j["hull_s"] = hull_s;
  j["bake_s"] = bake_s;

  // Speed against error, one row per hull size.
  *speed_error = nlohmann::ordered_json::array();
  int last_level = 1 << 30;
  for (std::size_t faces : sizes) {
    const int level = level_of(faces);
    if (level == last_level) continue;  // two sizes on one level: one row
    last_level = level;
    use_level(level);
    double clip_ms = 0, coarse_err = 0, clipped_err = 0, worst_clipped = 0;
    for (std::size_t v = 0; v < cams.size(); ++v) {
      const Drawn plain = draw(scene, RenderMode::Coarse, cams[v], target, 1);
      const Drawn clipped = draw(scene, RenderMode::Clipped, cams[v], target, rs.frames);
      const double len = std::max<double>(1.0, static_cast<double>(silhouette_length_px(original_rgba[v], rs.width, rs.height)));
      const double ce = static_cast<double>(coverage_mismatch_px(original_rgba[v], plain.rgba)) / len;
      const double ke = static_cast<double>(coverage_mismatch_px(original_rgba[v], clipped.rgba)) / len;
      coarse_err += ce, clipped_err += ke, worst_clipped = std::max(worst_clipped, ke);
      clip_ms += clipping_ms(clipped.median);
    }
    nlohmann::ordered_json row;
    row["faces"] = coarse->face_count();
    row["volume_excess"] = original_volume != 0 ? signed_volume(*coarse) / original_volume - 1.0 : 0.0;
    row["coarse_coverage_error"] = coarse_err / n;
    row["clipped_coverage_error"] = clipped_err / n;
    row["clipped_coverage_error_worst"] = worst_clipped;
    row["clipped_ms"] = clip_ms / n;
    row["original_ms"] = std::accumulate(original_ms.begin(), original_ms.end(), 0.0) / n;
    row["bake_s"] = bake_s;
    speed_error->push_back(row);
  }
  const GLenum err = glGetError();
  if (created) destroy_scene(scene);
  destroy_offscreen_target(target);
  if (err != GL_NO_ERROR) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04X", err);
    throw GlError(std::string("rendering failed with GL error ") + buf);
  }
}

std::string name_of(const std::string& source) {
  const std::size_t slash = source.find_last_of('/');
  return slash == std::string::npos ? source : source.substr(slash + 1);
}

void print_tables(const nlohmann::ordered_json& out, bool render) {
  std::printf("Table 2: silhouette extraction (%s views, seed %s; medians)\n\n",
              out["views"].dump().c_str(), out["seed"].dump().c_str());
  std::printf("| model | faces | edges | build_s | nodes | memory_mb | silhouette_edges_avg | tested_edges_avg | "
              "tested / silhouette | tested_nodes_avg | tree µs | brute µs | speedup | mismatched |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n");
  for (const auto& m : out["models"]) {
    const auto& t = m["table2"];
    std::printf("| %s | %zu | %zu | %.2f | %zu | %.1f | %.0f | %.0f | %.2f | %.0f | %.1f | %.1f | %.2f | %zu + %zu of %zu |\n",
                name_of(m["model"].get<std::string>()).c_str(), m["faces"].get<std::size_t>(), m["edges"].get<std::size_t>(),
                t["build_s"].get<double>(), t["nodes"].get<std::size_t>(), t["memory_mb"].get<double>(),
                t["silhouette_edges_avg"].get<double>(), t["tested_edges_avg"].get<double>(),
                t["tested_per_silhouette_edge"].get<double>(), t["tested_nodes_avg"].get<double>(),
                t["tree_ns_per_view"].get<double>() / 1e3, t["brute_ns_per_view"].get<double>() / 1e3,
                t["speedup"].get<double>(), t["mismatched_views"].get<std::size_t>(),
                t["adversarial_mismatched"].get<std::size_t>(), t["adversarial_views"].get<std::size_t>());
  }
  if (!render) return;
  std::printf("\nTable 1: per frame, ms (%s, %sx%s, median of %s frames, mean of 3 eyes at 3R)\n\n",
              out["gl_renderer"].get<std::string>().c_str(), out["width"].dump().c_str(), out["height"].dump().c_str(),
              out["frames"].dump().c_str());
  std::printf("| model | original faces | coarse faces | original (GPU) | extraction (CPU) | stencil setting | "
              "coarse (GPU) | total | convex-hull test | antialiasing extra | original / total |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const auto& m : out["models"]) {
    const auto& t = m["table1"];
    std::printf("| %s | %zu | %zu | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f× |\n",
                name_of(m["model"].get<std::string>()).c_str(), m["faces"].get<std::size_t>(),
                t["coarse_faces"].get<std::size_t>(), t["original_gpu_ms"].get<double>(), t["extract_cpu_ms"].get<double>(),
                t["stencil_ms"].get<double>(), t["coarse_gpu_ms"].get<double>(), t["total_ms"].get<double>(),
                t["convex_hull_test_cpu_ms"].get<double>(), t["antialias_extra_ms"].get<double>(),
                t["original_over_total"].get<double>());
  }
  std::printf("\nSpeed against error: coverage error = pixels whose coverage differs from the original's / the "
              "original's outline in pixels (mean of the 3 eyes)\n\n");
  std::printf("| model | coarse faces | volume excess | coarse alone: coverage error | clipped: coverage error | "
              "clipping ms | original ms |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const auto& m : out["models"])
    for (const auto& r : m["speed_against_error"])
      std::printf("| %s | %zu | %.2f %% | %.3f | %.4f | %.2f | %.2f |\n", name_of(m["model"].get<std::string>()).c_str(),
                  r["faces"].get<std::size_t>(), 100.0 * r["volume_excess"].get<double>(),
                  r["coarse_coverage_error"].get<double>(), r["clipped_coverage_error"].get<double>(),
                  r["clipped_ms"].get<double>(), r["original_ms"].get<double>());
}

}  // namespace

const char* const kBenchHelp =
    "usage: silclip bench [MODEL...] [--views K] [--seed S] [--adversarial A] [--faces N]\n"
    "                     [--levels N1,N2,...] [--size WxH] [--frames F] [--no-render]\n"
    "                     [--close-holes] [--split-vertices] [--json]\n"
    "\n"
    "The paper's tables for each MODEL (default builtin:knot builtin:holes3), as markdown on\n"
    "stdout (or one JSON object with --json; progress on stderr):\n"
    "  Table 2  the anchored-cone forest against brute force over K random views (as silclip\n"
    "           silhouette): tested edges and nodes, times, speed-up, mismatched views (must be 0;\n"
    "           the exit status is 1 otherwise);\n"
    "  Table 1  per frame, drawing the original against silhouette clipping with the N-face outer\n"
    "           hull and its baked normal map, from three eyes at 3 bounding radii;\n"
    "  speed against error  for outer hulls of each --levels size (one progressive hull): the\n"
    "           clipping's time per frame, the coverage error of the coarse hull alone and of\n"
    "           the clipped one (pixels whose coverage differs from the original's, per pixel of\n"
    "           the original's outline), and the hull's volume excess.\n"
    "The rendering tables need a display (xvfb-run -a without one); GPU times are GL_TIME_ELAPSED.\n"
    "\n"
    "  --views K       random views for Table 2 (default 1000); --seed S (default 1)\n"
    "  --adversarial A adversarial views also checked against brute force (default 200)\n"
    "  --faces N       the coarse hull of Table 1 (default 500)\n"
    "  --levels L      hull sizes for speed against error (default 100,200,500,1000,2000; sizes\n"
    "                  not below the model's face count are left out)\n"
    "  --size WxH      image size (default 512x512); --frames F frames per eye, median (default 10)\n"
    "  --no-render     Table 2 alone, no GL\n"
    "  --close-holes   for models with holes (the Stanford bunny), applied to every MODEL\n"
    "\n"
    "       silclip bench --scene [MODEL] [--instances N] [--path dolly|orbit|fly] [--path-frames F]\n"
    "                     [--tau T] [--tau-interior T] [--size WxH] [--height-fraction H]\n"
    "                     [--hull-faces N] [--deviation-tolerance D] [--reps K]\n"
    "                     [--figure OUT.png [--figure-frame K]] [--close-holes] [--json]\n"
    "\n"
    "View-adaptive silhouette clipping over a scene (default MODEL builtin:knot): N translated\n"
    "copies (default 64), instance 0 filling the window (its bounding sphere spans H of the height,\n"
    "default 1) and the others in rows of about sqrt(N) receding to 100 times its distance; a camera\n"
    "path of F frames (default 24): dolly (backing away to 10 times the distance), orbit (a circle\n"
    "about instance 0) or fly (forward through the rows). One outer progressive hull (to N faces,\n"
    "default 300) gives the silhouette ladder (D: its deviation bounds' tolerance, default 0.05);\n"
    "per instance LevelChooser picks the silhouette level (projected deviation <= T px, default\n"
    "0.5) and the hull level (<= the interior tau, default 4). Per frame: the levels used, edges\n"
    "extracted and tested, extraction time (median of K runs, default 5) and frame time, adaptive\n"
    "and at full resolution (the original's silhouette, the same hull), and the coverage error of\n"
    "the adaptive picture against full resolution, each instance drawn alone (its maximum over\n"
    "outlines of 64 px or more; shorter ones apart); sums and ratios over the path. --figure\n"
    "writes frame K (default the middle) as one picture, every instance antialiased far to near,\n"
    "and OUT.labels.txt beside it with each instance's projected centre and levels. Needs a\n"
    "display (xvfb-run -a).\n";

int cmd_bench(const Args& argv) {
  if (std::find(argv.begin(), argv.end(), "--scene") != argv.end()) return bench_scene(argv);
  const auto t0 = Clock::now();
  const CliArgs a = parse_cli_args("bench", argv,
                                   {{"--views", true}, {"--seed", true}, {"--adversarial", true}, {"--faces", true},
                                    {"--levels", true}, {"--size", true}, {"--frames", true}, {"--no-render", false},
                                    {"--close-holes", false}, {"--split-vertices", false}, {"--json", false}});
  const std::vector<std::string> models =
      a.positional.empty() ? std::vector<std::string>{"builtin:knot", "builtin:holes3"} : a.positional;
  const auto views = static_cast<std::size_t>(a.integer("--views", 1000, 1, 100000000));
  const auto seed = static_cast<std::uint64_t>(a.integer("--seed", 1, 0, (1LL << 62)));
  const auto adversarial = static_cast<std::size_t>(a.integer("--adversarial", 200, 0, 100000000));
  const bool render = !a.flag("--no-render");
  RenderSettings rs;
  rs.faces = static_cast<std::size_t>(a.integer("--faces", 500, 4, 1LL << 31));
  rs.levels = parse_levels(a.value("--levels", "100,200,500,1000,2000"));
  rs.frames = static_cast<int>(a.integer("--frames", 10, 1, 1000));
  parse_size_option(a, 16, &rs.width, &rs.height);
  if (!render)
    for (const char* o : {"--faces", "--levels", "--size", "--frames"})
      if (a.has(o)) throw InputError(std::string(o) + " is for the rendering tables, which --no-render leaves out");

  // Every model loaded (and every bad one reported) before any measurement.
  std::vector<LoadedMesh> loaded;
  for (const std::string& m : models) {
    loaded.push_back(load_closed_model(a, m));
    const LoadedMesh& lm = loaded.back();
    if (!render) continue;
    if (rs.faces >= lm.mesh.face_count())
      throw InputError("--faces " + std::to_string(rs.faces) + (a.has("--faces") ? "" : " (the default)") + ": " +
                       lm.report.source + " has only " + std::to_string(lm.mesh.face_count()) +
                       " faces; give a smaller --faces, or --no-render");
    // The atlases' sizes are known now: one too large fails before any measurement.
    std::size_t kept = 0;
    for (std::size_t n : rs.levels)
      if (n < lm.mesh.face_count()) {
        ++kept;
        try {
          build_atlas_layout(n, BakeOptions{}.texels_per_face, BakeOptions{}.gutter);
        } catch (const std::invalid_argument& e) {
          throw InputError("--levels " + std::to_string(n) + ": " + e.what());
        }
      }
    try {
      build_atlas_layout(rs.faces, BakeOptions{}.texels_per_face, BakeOptions{}.gutter);
    } catch (const std::invalid_argument& e) {
      throw InputError("--faces " + std::to_string(rs.faces) + ": " + e.what());
    }
    if (kept < rs.levels.size())
      defer_notice(lm.report.source + " has " + std::to_string(lm.mesh.face_count()) + " faces: " +
                   std::to_string(rs.levels.size() - kept) + " of the --levels sizes are not below that and are left out");
  }
  std::string error;
  std::unique_ptr<GlfwSession> session;
  GLFWwindow* win = nullptr;
  if (render) {
    session = std::make_unique<GlfwSession>();
    win = open_gl_window(64, 64, "silclip bench", false, 0, &error);
    if (!win) throw InputError(error + " (bench --no-render measures Table 2 alone, without a display)");
  }

  nlohmann::ordered_json out;
  out["views"] = views;
  out["seed"] = seed;
  if (render) {
    out["gl_renderer"] = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    out["width"] = rs.width;
    out["height"] = rs.height;
    out["frames"] = rs.frames;
  }
  out["models"] = nlohmann::ordered_json::array();
  for (const LoadedMesh& lm : loaded) {
    print_deferred_notices();
    std::fprintf(stderr, "silclip bench: %s: Table 2 (%zu views)...\n", lm.report.source.c_str(), views);
    nlohmann::ordered_json m;
    m["model"] = lm.report.source;
    m["faces"] = lm.mesh.face_count();
    m["edges"] = 3 * lm.mesh.face_count() / 2;  // closed and manifold (loaded so): two faces an edge
    SceneForest forest;
    m["table2"] = table2(lm.mesh, views, seed, adversarial, &forest);
    if (forest.silhouette_mesh.edge_count() != m["edges"].get<std::size_t>())
      throw std::logic_error("bench: the silhouette mesh's edge count is not 3F/2 on a closed mesh");
    if (render) {
      std::fprintf(stderr, "silclip bench: %s: Table 1 and speed against error...\n", lm.report.source.c_str());
      nlohmann::ordered_json t1, se;
      try {
        render_tables(lm.mesh, std::move(forest), rs, &t1, &se);
      } catch (const GlError& e) {
        throw InputError(e.what());
      }
      m["table1"] = t1;
      m["speed_against_error"] = se;
    }
    out["models"].push_back(m);
  }
  out["time_s"] = seconds_since(t0);
  out["peak_rss_mb"] = peak_rss_mb();
  if (a.flag("--json"))
    print_json(out);
  else
    print_tables(out, render);
  bool exact = true;
  for (const auto& m : out["models"])
    exact &= m["table2"]["mismatched_views"].get<std::size_t>() + m["table2"]["adversarial_mismatched"].get<std::size_t>() == 0;
  return exact ? 0 : 1;
}

}  // namespace silclip
