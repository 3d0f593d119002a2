// silclip bench --scene (see bench_scene.h): N translated copies of one model on a grid that
// recedes from the window-filling distance to 100 times it, a camera path of F frames, and per
// frame and instance the levels LevelChooser picks from the silhouette ladder, the edges tested
// and extracted, the extraction's time — adaptive and at full resolution, both in the same run —
// and the coverage error of the adaptive clipped picture against full-resolution clipping.
//
// The scene. R the model's bounding radius, t = tan(fov_y / 2), d = R / (h t) the start
// distance (h = --height-fraction: the bounding sphere spans about h of the window's height;
// 1 fills it). Instance 0 sits at the model's own place; the eye starts at distance d in front
// of it (+z), looking along −z. The other N − 1 instances fill rows r = 1 … rows of `columns`
// (columns = ⌈√(N − 1)⌉), row r at depth z_r = d · 100^(r / rows) from the start eye, so the
// last row is 100 times as far as instance 0. Seen from halfway along the dolly (the eye √10 d
// from instance 0), the rows climb from 0.6 t below the centre (the nearest) to 0.6 t above it
// (the farthest), and each row spans 0.8 of the window's width, its instances at least 2.5 R
// apart (the near rows reach beyond the window).
// Paths: dolly — the eye backs away along +z until instance 0 is 10 times as far (geometric
// steps); orbit — a full circle about instance 0 at distance d, 10° above it; fly — from the
// start eye forward through the rows to 90 % of the last row's depth (a lone
// instance: to half the start distance).
//
// Full resolution means the original's silhouette with the same coarse hull, so the two
// pictures differ only by the silhouette level; each instance is drawn alone (the camera moved
// by −offset) into the window-sized target, and its pixels are compared inside its projected
// bounding box: mismatching pixels / the full-resolution outline's length (coverage_error.h);
// the maximum over outlines of 64 pixels or more, the shorter ones' maximum apart. Frame time:
// each instance's frame on the wall clock to completion, summed over the instances.
#include "bench_scene.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>

#include "cli_args.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "gl_context.h"
#include "hull/progressive_hull.h"
#include "io/image_io.h"
#include "json_output.h"
#include "mesh/load_mesh.h"
#include "render/coverage_error.h"
#include "render/gl_program.h"
#include "render/mesh_buffers.h"
#include "render/offscreen_target.h"
#include "render/silhouette_clipping.h"
#include "silhouette/level_choice.h"
#include "silhouette/silhouette_levels.h"

namespace silclip {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

enum class ScenePath { Dolly, Orbit, Fly };

ScenePath parse_path(const std::string& s) {
  if (s == "dolly") return ScenePath::Dolly;
  if (s == "orbit") return ScenePath::Orbit;
  if (s == "fly") return ScenePath::Fly;
  throw InputError("--path expects dolly, orbit or fly, got '" + s + "'");
}

struct SceneLayout {
  std::vector<glm::dvec3> offsets;  // per instance; offsets[0] = 0
  glm::dvec3 centre{0.0};           // instance 0's centre (the model's bounding-sphere centre)
  double radius = 0, start_distance = 0, far_depth = 0;
  std::size_t rows = 0, columns = 0;
};

SceneLayout make_layout(std::size_t instances, const double centre[3], double radius, double fov_y_deg, double aspect,
                        double height_fraction) {
  SceneLayout L;
  L.centre = glm::dvec3(centre[0], centre[1], centre[2]);
  L.radius = radius;
  const double t = std::tan(0.5 * fov_y_deg * 3.14159265358979323846 / 180.0);
  L.start_distance = radius / (height_fraction * t);
  L.far_depth = L.start_distance;
  L.offsets.push_back(glm::dvec3(0.0));
  const std::size_t others = instances - 1;
  if (others == 0) return L;
  L.columns = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(others))));
  L.rows = (others + L.columns - 1) / L.columns;
  const double d = L.start_distance;
  const double half_columns = std::max(1.0, 0.5 * static_cast<double>(L.columns - 1));
  for (std::size_t k = 0; k < others; ++k) {
    const std::size_t r = 1 + k / L.columns, c = k % L.columns;
    const double z = d * std::pow(100.0, static_cast<double>(r) / static_cast<double>(L.rows));
    const double v = L.rows > 1 ? -0.6 * t + 1.2 * t * static_cast<double>(r - 1) / static_cast<double>(L.rows - 1) : 0.0;
    // Spread for the eye halfway along the dolly (√10 d from instance 0, so z + (√10 − 1) d from the row).
    const double seen = z + (std::sqrt(10.0) - 1.0) * d;
    const double spacing = std::max(2.5 * radius, 0.8 * t * aspect * seen / half_columns);
    const double x = (static_cast<double>(c) - 0.5 * static_cast<double>(L.columns - 1)) * spacing;
    L.offsets.push_back(glm::dvec3(x, v * seen, d - z));
    L.far_depth = std::max(L.far_depth, z);
  }
  return L;
}

RenderCamera path_camera(ScenePath path, std::size_t frame, std::size_t frames, const SceneLayout& L,
                         const RenderCamera& base) {
  RenderCamera cam = base;
  const double s = frames > 1 ? static_cast<double>(frame) / static_cast<double>(frames - 1) : 0.0;
  const double d = L.start_distance;
  const glm::dvec3 start = L.centre + glm::dvec3(0, 0, d);
  cam.up = glm::dvec3(0, 1, 0);
  switch (path) {
    case ScenePath::Dolly:
      cam.eye = start + glm::dvec3(0, 0, d * (std::pow(10.0, s) - 1.0));
      cam.target = cam.eye - glm::dvec3(0, 0, d);
      break;
    case ScenePath::Orbit: {
      const double phi = 2.0 * 3.14159265358979323846 * static_cast<double>(frame) / static_cast<double>(frames);
      const double e = 10.0 * 3.14159265358979323846 / 180.0;
      cam.eye = L.centre + d * glm::dvec3(std::sin(phi) * std::cos(e), std::sin(e), std::cos(phi) * std::cos(e));
      cam.target = L.centre;
      break;
    }
    case ScenePath::Fly: {
      // Between two columns when a column runs down the middle.
      const double x = (L.columns % 2 == 1) ? 1.25 * L.radius : 0.0;
      // Alone, the eye comes to half the start distance.
      cam.eye = start + glm::dvec3(x, 0, -s * (L.rows ? 0.9 * L.far_depth : 0.5 * d));
      cam.target = cam.eye - glm::dvec3(0, 0, d);
      break;
    }
  }
  return cam;
}

// The pixel rectangle (x, y from the bottom, w, h) holding the projection of the ball of
// `reach` about `c`, 2 pixels wider each side, clipped to the window; the whole window when the
// ball reaches behind the eye; w = 0 when it is off screen.
struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;
};

PixelRect projected_rect(const RenderCamera& cam, const glm::dvec3& c, double reach) {
  const glm::dmat4 mvp = glm::dmat4(camera_projection(cam, c, reach)) * glm::dmat4(camera_model_view(cam, glm::dvec3(0.0)));
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 p = c + reach * glm::dvec3((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
    const glm::dvec4 q = mvp * glm::dvec4(p, 1.0);
    if (!(q.w > 1e-9 * reach)) return {0, 0, cam.width, cam.height};
    const double sx = (q.x / q.w * 0.5 + 0.5) * cam.width, sy = (q.y / q.w * 0.5 + 0.5) * cam.height;
    x0 = std::min(x0, sx), x1 = std::max(x1, sx), y0 = std::min(y0, sy), y1 = std::max(y1, sy);
  }
  PixelRect r;
  const double lx = std::max(0.0, std::floor(x0) - 2), ly = std::max(0.0, std::floor(y0) - 2);
  const double hx = std::min(static_cast<double>(cam.width), std::ceil(x1) + 2),
               hy = std::min(static_cast<double>(cam.height), std::ceil(y1) + 2);
  if (hx <= lx || hy <= ly) return r;
  r.x = static_cast<int>(lx), r.y = static_cast<int>(ly), r.w = static_cast<int>(hx - lx), r.h = static_cast<int>(hy - ly);
  return r;
}

std::vector<std::uint8_t> read_rect(const PixelRect& r) {
  std::vector<std::uint8_t> px(4 * static_cast<std::size_t>(r.w) * static_cast<std::size_t>(r.h));
  if (px.empty()) return px;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(r.x, r.y, r.w, r.h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  return px;
}

// The median of `reps` timed extractions, in µs; the counts of the last in *stats.
double time_extraction(const SilhouetteMesh& mesh, const FlatForest& forest, const glm::dvec3& eye, int reps,
                       std::uint64_t* buffer, ExtractionStats* stats) {
  const double e[3] = {eye.x, eye.y, eye.z};
  float local[3];
  eye_to_local(mesh, e, local);
  std::vector<double> us(static_cast<std::size_t>(reps));
  for (int i = 0; i < reps; ++i) {
    const auto t = Clock::now();
    extract_silhouette(forest, local, buffer, stats);
    us[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::micro>(Clock::now() - t).count();
  }
  std::nth_element(us.begin(), us.begin() + reps / 2, us.end());
  return us[static_cast<std::size_t>(reps / 2)];
}

// What silhouette clipping costs per frame (as bench's Table 1): extraction + stencil setting
// (contours, fans, the fan pass) + the coarse hull's pass.
double clipping_ms(const FrameStats& s) {
  return s.cpu_extract_ms + s.cpu_contours_ms + s.cpu_fans_ms + s.gpu_stencil_ms + s.gpu_coarse_ms;
}

// Outlines shorter than this (instances a few pixels across) have their coverage error
// reported apart: there a handful of pixel centres decide the ratio, and counting outline
// pixels shortens a slanted outline by up to √2.
constexpr std::size_t kShortOutline = 64;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

std::string level_histogram(const std::vector<std::size_t>& counts) {
  std::string s;
  for (std::size_t k = 0; k < counts.size(); ++k)
    if (counts[k]) s += (s.empty() ? "" : " ") + std::string("L") + std::to_string(k) + "×" + std::to_string(counts[k]);
  return s;
}

struct GlObjects {
  SilhouetteClippingScene scene;
  std::vector<MeshBuffers> hulls;  // per ladder level ≥ 1 (index 0 unused: the original's buffers)
  OffscreenTarget target;
  bool created = false;
  ~GlObjects() {
    for (MeshBuffers& b : hulls) destroy_mesh(b);
    if (created) destroy_scene(scene);
    if (target.fbo) destroy_offscreen_target(target);
  }
};

}  // namespace

int bench_scene(const Args& argv) {
  const auto t0 = Clock::now();
  const CliArgs a = parse_cli_args(
      "bench", argv,
      {{"--scene", false}, {"--instances", true}, {"--path", true}, {"--path-frames", true}, {"--tau", true},
       {"--tau-interior", true}, {"--size", true}, {"--height-fraction", true}, {"--hull-faces", true},
       {"--reps", true}, {"--deviation-tolerance", true}, {"--figure", true}, {"--figure-frame", true}, {"--close-holes", false},
       {"--split-vertices", false}, {"--json", false}});
  if (a.positional.size() > 1)
    throw InputError("bench --scene takes one MODEL, got " + std::to_string(a.positional.size()) +
                     "; see silclip bench --help");
  const std::string model = a.positional.empty() ? "builtin:knot" : a.positional[0];
  const auto instances = static_cast<std::size_t>(a.integer("--instances", 64, 1, 1024));
  const ScenePath path = parse_path(a.value("--path", "dolly"));
  const auto frames = static_cast<std::size_t>(a.integer("--path-frames", 24, 1, 10000));
  const double tau = a.number("--tau", 0.5, -1e300, 1e300);
  const double tau_interior = a.number("--tau-interior", std::max(4.0, tau), -1e300, 1e300);
  const LevelChooser prototype(tau, tau_interior);  // refuses a bad τ with one line
  const double height_fraction = a.number("--height-fraction", 1.0, 1e-3, 4.0);
  const auto hull_faces = static_cast<std::size_t>(a.integer("--hull-faces", 300, 4, 1LL << 31));
  const int reps = static_cast<int>(a.integer("--reps", 5, 1, 1000));
  SilhouetteLadderOptions ladder_options;
  ladder_options.deviation_tolerance =
      a.number("--deviation-tolerance", ladder_options.deviation_tolerance, 0.0, 100.0);
  int width = 800, height = 600;
  parse_size_option(a, 16, &width, &height);
  std::string figure;
  if (a.has("--figure")) figure = png_output_option(a, "--figure", "bench --scene --figure");
  const auto figure_frame =
      static_cast<std::size_t>(a.integer("--figure-frame", static_cast<long long>(frames / 2), 0,
                                         static_cast<long long>(frames) - 1));
  if (a.has("--figure-frame") && figure.empty()) throw InputError("--figure-frame needs --figure PATH.png");

  const LoadedMesh lm = load_closed_model(a, model);
  const RawMesh& original = lm.mesh;

  GlfwSession session;
  std::string error;
  GLFWwindow* win = open_gl_window(64, 64, "silclip bench", false, 0, &error);
  if (!win) throw InputError(error + " (bench --scene draws: run it under xvfb-run -a without a display)");
  print_deferred_notices();

  // The ladder: one outer progressive hull, its levels each with its forest.
  std::fprintf(stderr, "silclip bench: %s: outer hull to %zu faces...\n", lm.report.source.c_str(), hull_faces);
  auto t = Clock::now();
  HullOptions ho;
  ho.target_faces = hull_faces;
  ProgressiveHull hull = ProgressiveHull::build(original, ho);
  const double hull_s = seconds_since(t);
  std::fprintf(stderr, "silclip bench: the original's forest and the silhouette ladder (each level's deviation bound: "
                       "minutes for 200,000 faces)...\n");
  t = Clock::now();
  SceneForest forest = build_scene_forest(original);
  const double forest_s = seconds_since(t);
  t = Clock::now();
  const SilhouetteLadder ladder = build_silhouette_ladder(original, hull, ladder_options);
  const double ladder_s = seconds_since(t);
  if (!ladder.note.empty()) std::fprintf(stderr, "silclip bench: %s: %s\n", lm.report.source.c_str(), ladder.note.c_str());
  const std::vector<double> deviations = ladder.deviations();
  const std::size_t coarsest = ladder.levels.size() - 1;
  double max_deviation = 0;
  for (double v : deviations) max_deviation = std::max(max_deviation, v);

  GlObjects gl;
  const RawMesh& coarse_mesh = coarsest > 0 ? ladder.levels[coarsest].mesh : original;
  create_scene(gl.scene, original, std::move(forest), coarse_mesh);
  gl.created = true;
  gl.hulls.resize(ladder.levels.size());
  for (std::size_t k = 1; k < ladder.levels.size(); ++k) {
    const RawMesh& m = ladder.levels[k].mesh;
    gl.hulls[k] = upload_mesh(m.positions.data(), m.vertex_count(), m.triangles.data(), m.face_count());
  }
  auto hull_buffers = [&](std::size_t k) -> const MeshBuffers* { return k == 0 ? &gl.scene.original_buffers : &gl.hulls[k]; };
  gl.target = create_offscreen_target(width, height);
  std::vector<std::uint64_t> buffer(gl.scene.silhouette_mesh.edge_count() + 1);

  RenderCamera base;
  base.width = width, base.height = height;
  const SceneLayout layout = make_layout(instances, ladder.centre, ladder.radius, base.fov_y_deg,
                                         static_cast<double>(width) / height, height_fraction);
  std::vector<LevelChooser> choosers(instances, prototype);
  const double reach = ladder.radius + max_deviation;

  nlohmann::ordered_json out;
  out["model"] = lm.report.source;
  out["faces"] = original.face_count();
  out["instances"] = instances;
  out["frames"] = frames;
  out["path"] = a.value("--path", "dolly");
  out["tau_px"] = tau;
  out["tau_interior_px"] = tau_interior;
  out["width"] = width;
  out["height"] = height;
  out["height_fraction"] = height_fraction;
  out["gl_renderer"] = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  nlohmann::ordered_json lj;
  lj["hull_faces_asked"] = hull_faces;
  lj["deviation_tolerance"] = ladder_options.deviation_tolerance;
  lj["hull_s"] = hull_s;
  lj["forest_s"] = forest_s;
  lj["ladder_s"] = ladder_s;
  lj["note"] = ladder.note;
  lj["forest_bytes"] = ladder.forest_bytes();
  lj["original_forest_bytes"] = gl.scene.forest.bytes();
  lj["levels"] = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < ladder.levels.size(); ++k) {
    const SilhouetteLevel& lv = ladder.levels[k];
    lj["levels"].push_back({{"level", k},
                            {"faces", k == 0 ? original.face_count() : lv.faces},
                            {"deviation", lv.deviation},
                            {"deviation_over_radius", ladder.radius > 0 ? lv.deviation / ladder.radius : 0.0}});
  }
  out["ladder"] = lj;
  nlohmann::ordered_json lay;
  lay["start_distance_over_radius"] = layout.start_distance / ladder.radius;
  lay["far_depth_over_start"] = layout.far_depth / layout.start_distance;
  lay["rows"] = layout.rows;
  lay["columns"] = layout.columns;
  out["layout"] = lay;

  std::fprintf(stderr, "silclip bench: %zu instances, %zu frames (%s path), tau %g px...\n", instances, frames,
               out["path"].get<std::string>().c_str(), tau);
  // Sums over the path.
  double sum_edges_a = 0, sum_edges_f = 0, sum_tested_a = 0, sum_tested_f = 0, sum_us_a = 0, sum_us_f = 0;
  double sum_ms_a = 0, sum_ms_f = 0, max_err = 0, sum_err = 0, max_err_short = 0;
  std::size_t err_count = 0, fallbacks = 0, adaptive_fallbacks = 0;
  std::vector<double> frame_ms_a, frame_ms_f;
  nlohmann::ordered_json per_frame = nlohmann::ordered_json::array();
  struct Label {
    double x, y;
    std::size_t silhouette, hull;
  };
  std::vector<Label> labels;
  for (std::size_t f = 0; f < frames; ++f) {
    const RenderCamera cam = path_camera(path, f, frames, layout, base);
    ViewForLevels view;
    view.eye[0] = cam.eye.x, view.eye[1] = cam.eye.y, view.eye[2] = cam.eye.z;
    view.fov_y_deg = cam.fov_y_deg;
    view.width = width, view.height = height;
    std::vector<std::size_t> sil_hist(ladder.levels.size(), 0), hull_hist(ladder.levels.size(), 0);
    double edges_a = 0, edges_f = 0, tested_a = 0, tested_f = 0, us_a = 0, us_f = 0, ms_a = 0, ms_f = 0;
    double frame_max_err = 0, frame_sum_err = 0, wall_a = 0, wall_f = 0;
    std::size_t frame_err_count = 0, on_screen = 0;
    std::vector<LevelChoice> choices(instances);
    for (std::size_t i = 0; i < instances; ++i) {
      const glm::dvec3 c = layout.centre + layout.offsets[i];
      const double ci[3] = {c.x, c.y, c.z};
      const LevelChoice choice = choosers[i].choose(view, ci, ladder.radius, deviations, coarsest);
      choices[i] = choice;
      ++sil_hist[choice.silhouette];
      ++hull_hist[choice.hull];
      const RenderCamera icam = instance_camera(cam, layout.offsets[i]);
      FrameOptions adaptive, full;
      adaptive.source = silhouette_source(ladder.levels[choice.silhouette]);
      adaptive.coarse_override = full.coarse_override = hull_buffers(choice.hull);
      bind_offscreen_target(gl.target);
      const PixelRect rect = projected_rect(icam, layout.centre, reach);
      // Each frame timed on the wall clock to completion (its passes end in glFinish).
      auto tf = Clock::now();
      const FrameStats sa = render_frame(gl.scene, RenderMode::Clipped, icam, adaptive);
      glFinish();
      wall_a += std::chrono::duration<double, std::milli>(Clock::now() - tf).count();
      const std::vector<std::uint8_t> pa = read_rect(rect);
      tf = Clock::now();
      const FrameStats sf = render_frame(gl.scene, RenderMode::Clipped, icam, full);
      glFinish();
      wall_f += std::chrono::duration<double, std::milli>(Clock::now() - tf).count();
      const std::vector<std::uint8_t> pf = read_rect(rect);
      fallbacks += sf.fallback;
      adaptive_fallbacks += sa.adaptive_fallback;
      ms_a += clipping_ms(sa), ms_f += clipping_ms(sf);
      // The extraction timed alone, on the forest each frame used (none when the original was drawn).
      if (!sf.fallback) {
        ExtractionStats ea, ef;
        const bool own = !adaptive.source.empty() && !sa.adaptive_fallback;
        us_f += time_extraction(gl.scene.silhouette_mesh, gl.scene.forest, icam.eye, reps, buffer.data(), &ef);
        us_a += own ? time_extraction(*adaptive.source.mesh, *adaptive.source.forest, icam.eye, reps, buffer.data(), &ea)
                    : time_extraction(gl.scene.silhouette_mesh, gl.scene.forest, icam.eye, reps, buffer.data(), &ea);
        edges_a += static_cast<double>(ea.silhouette_edges), edges_f += static_cast<double>(ef.silhouette_edges);
        tested_a += static_cast<double>(ea.tested_edges), tested_f += static_cast<double>(ef.tested_edges);
      }
      if (rect.w > 0) {
        const std::size_t len = silhouette_length_px(pf, rect.w, rect.h);
        if (len > 0) {
          ++on_screen;
          const double err = static_cast<double>(coverage_mismatch_px(pa, pf)) / static_cast<double>(len);
          if (len >= kShortOutline)
            frame_max_err = std::max(frame_max_err, err);
          else
            max_err_short = std::max(max_err_short, err);
          frame_sum_err += err;
          ++frame_err_count;
        }
      }
    }
    if (!figure.empty() && f == figure_frame) {
      // The frame as one picture: every instance antialiased, far to near, over an opaque
      // background, with each instance's projected centre and levels for the labels.
      std::vector<std::size_t> order(instances);
      std::iota(order.begin(), order.end(), std::size_t{0});
      auto dist = [&](std::size_t i) { return glm::length(layout.centre + layout.offsets[i] - cam.eye); };
      std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return dist(p) > dist(q); });
      bind_offscreen_target(gl.target);
      glClearColor(0.93f, 0.94f, 0.96f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      for (std::size_t i : order) {
        FrameOptions o;
        o.clear_colour = false;
        o.source = silhouette_source(ladder.levels[choices[i].silhouette]);
        o.coarse_override = hull_buffers(choices[i].hull);
        render_frame(gl.scene, RenderMode::ClippedAA, instance_camera(cam, layout.offsets[i]), o);
      }
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glFinish();
      const std::vector<std::uint8_t> rgba = read_rgba(gl.target);
      write_image_rgba8(figure, width, height, flip_rows(rgba, width, height, 4).data());
      const glm::dmat4 mvp = glm::dmat4(camera_projection(cam, layout.centre, ladder.radius)) *
                             glm::dmat4(camera_model_view(cam, glm::dvec3(0.0)));
      for (std::size_t i : order) {
        const glm::dvec4 q = mvp * glm::dvec4(layout.centre + layout.offsets[i], 1.0);
        if (!(q.w > 0)) continue;
        const double x = (q.x / q.w * 0.5 + 0.5) * width, y = (0.5 - q.y / q.w * 0.5) * height;
        if (x < 0 || y < 0 || x >= width || y >= height) continue;
        labels.push_back({x, y, choices[i].silhouette, choices[i].hull});
      }
    }
    sum_edges_a += edges_a, sum_edges_f += edges_f, sum_tested_a += tested_a, sum_tested_f += tested_f;
    sum_us_a += us_a, sum_us_f += us_f, sum_ms_a += ms_a, sum_ms_f += ms_f;
    frame_ms_a.push_back(wall_a), frame_ms_f.push_back(wall_f);
    max_err = std::max(max_err, frame_max_err);
    sum_err += frame_sum_err, err_count += frame_err_count;
    nlohmann::ordered_json fj;
    fj["frame"] = f;
    fj["eye"] = {cam.eye.x, cam.eye.y, cam.eye.z};
    fj["distance_over_radius"] = glm::length(cam.eye - layout.centre) / ladder.radius;
    fj["silhouette_levels"] = nlohmann::ordered_json::array();
    fj["hull_levels"] = nlohmann::ordered_json::array();
    for (const LevelChoice& ch : choices) fj["silhouette_levels"].push_back(ch.silhouette), fj["hull_levels"].push_back(ch.hull);
    fj["silhouette_level_histogram"] = level_histogram(sil_hist);
    fj["hull_level_histogram"] = level_histogram(hull_hist);
    fj["extracted_edges"] = {{"adaptive", edges_a}, {"full", edges_f}};
    fj["tested_edges"] = {{"adaptive", tested_a}, {"full", tested_f}};
    fj["extraction_us"] = {{"adaptive", us_a}, {"full", us_f}};
    fj["clipping_ms"] = {{"adaptive", ms_a}, {"full", ms_f}};
    fj["frame_ms"] = {{"adaptive", wall_a}, {"full", wall_f}};
    fj["instances_on_screen"] = on_screen;
    fj["max_coverage_error"] = frame_max_err;
    fj["mean_coverage_error"] = frame_err_count ? frame_sum_err / static_cast<double>(frame_err_count) : 0.0;
    per_frame.push_back(fj);
  }
  const GLenum gl_error = glGetError();
  if (gl_error != GL_NO_ERROR) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04X", gl_error);
    throw InputError(std::string("bench --scene: rendering failed with GL error ") + buf);
  }
  auto ratio = [](double x, double y) { return y > 0 ? x / y : 0.0; };
  out["extracted_edges_ratio"] = ratio(sum_edges_a, sum_edges_f);
  out["tested_edges_ratio"] = ratio(sum_tested_a, sum_tested_f);
  out["extraction_time_ratio"] = ratio(sum_us_a, sum_us_f);
  out["clipping_time_ratio"] = ratio(sum_ms_a, sum_ms_f);
  out["max_coverage_error"] = max_err;
  out["mean_coverage_error"] = err_count ? sum_err / static_cast<double>(err_count) : 0.0;
  out["short_outline_px"] = kShortOutline;
  out["max_coverage_error_short_outlines"] = max_err_short;
  out["extraction_us_per_frame"] = {{"adaptive", sum_us_a / static_cast<double>(frames)},
                                    {"full", sum_us_f / static_cast<double>(frames)}};
  out["frame_ms_median"] = {{"adaptive", median(frame_ms_a)}, {"full", median(frame_ms_f)}};
  out["fallback_frames"] = fallbacks;
  out["adaptive_fallback_frames"] = adaptive_fallbacks;
  if (!figure.empty()) {
    // The labels beside the picture: x y (pixels from the top left) silhouette-faces hull-faces.
    const std::string label_path = figure.substr(0, figure.size() - 4) + ".labels.txt";
    std::string text = "# x y silhouette_level hull_level silhouette_faces hull_faces (frame " +
                       std::to_string(figure_frame) + ")\n";
    for (const Label& l : labels) {
      char line[160];
      std::snprintf(line, sizeof line, "%.1f %.1f %zu %zu %zu %zu\n", l.x, l.y, l.silhouette, l.hull,
                    lj["levels"][l.silhouette]["faces"].get<std::size_t>(), lj["levels"][l.hull]["faces"].get<std::size_t>());
      text += line;
    }
    write_text_atomically(label_path, text);
    out["figure"] = figure;
    out["figure_labels"] = label_path;
  }
  out["per_frame"] = per_frame;
  out["time_s"] = seconds_since(t0);
  out["peak_rss_mb"] = peak_rss_mb();

  if (a.flag("--json")) {
    print_json(out);
    return 0;
  }
  std::printf("Scene: %zu instances of %s (%zu faces), %s path of %zu frames, %dx%d, tau %g px (interior %g px), %s\n\n",
              instances, lm.report.source.c_str(), original.face_count(), out["path"].get<std::string>().c_str(), frames,
              width, height, tau, tau_interior, out["gl_renderer"].get<std::string>().c_str());
  std::printf("Ladder (%s):", ladder.note.empty() ? "levels" : ladder.note.c_str());
  for (const auto& l : lj["levels"])
    std::printf(" L%zu %zu faces δ %.4f R;", l["level"].get<std::size_t>(), l["faces"].get<std::size_t>(),
                l["deviation_over_radius"].get<double>());
  std::printf("\n\n| frame | eye distance / R | silhouette levels | hull levels | edges extracted (adaptive / full) | "
              "edges tested (adaptive / full) | extraction µs (adaptive / full) | frame ms (adaptive / full) | "
              "coverage error max | mean |\n");
  std::printf("| ---: | ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const auto& fj : per_frame)
    std::printf("| %zu | %.1f | %s | %s | %.0f / %.0f | %.0f / %.0f | %.0f / %.0f | %.1f / %.1f | %.3f | %.3f |\n",
                fj["frame"].get<std::size_t>(), fj["distance_over_radius"].get<double>(),
                fj["silhouette_level_histogram"].get<std::string>().c_str(),
                fj["hull_level_histogram"].get<std::string>().c_str(), fj["extracted_edges"]["adaptive"].get<double>(),
                fj["extracted_edges"]["full"].get<double>(), fj["tested_edges"]["adaptive"].get<double>(),
                fj["tested_edges"]["full"].get<double>(), fj["extraction_us"]["adaptive"].get<double>(),
                fj["extraction_us"]["full"].get<double>(), fj["frame_ms"]["adaptive"].get<double>(),
                fj["frame_ms"]["full"].get<double>(), fj["max_coverage_error"].get<double>(),
                fj["mean_coverage_error"].get<double>());
  std::printf("\nOver the path: edges extracted %.3f of full resolution's, edges tested %.3f, extraction time %.3f, "
              "clipping time %.3f; frame ms (median) %.1f against %.1f; coverage error max %.3f (outlines of 64 px or "
              "more; shorter: %.3f), mean %.3f px per outline pixel\n",
              out["extracted_edges_ratio"].get<double>(), out["tested_edges_ratio"].get<double>(),
              out["extraction_time_ratio"].get<double>(), out["clipping_time_ratio"].get<double>(),
              out["frame_ms_median"]["adaptive"].get<double>(), out["frame_ms_median"]["full"].get<double>(), max_err,
              max_err_short, out["mean_coverage_error"].get<double>());
  return 0;
}

}  // namespace silclip
