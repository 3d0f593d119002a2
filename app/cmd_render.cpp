// silclip render: one headless image of a mode of silhouette clipping (paper §5 to §7).
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_args.h"
#include "command_cache.h"
#include "commands.h"
#include "io/cached_preprocessing.h"
#include "json_output.h"
#include "gl_context.h"
#include "hull/progressive_hull.h"
#include "bake/bake_maps.h"
#include "io/image_io.h"
#include "core/input_error.h"
#include "mesh/load_mesh.h"
#include "render/gl_program.h"
#include "render/offscreen_target.h"
#include "render/silhouette_clipping.h"
#include "render/stencil_steps.h"
#include "stencil/winding_raster.h"

namespace silclip {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

glm::dvec3 parse_vec3(const std::string& option, const std::string& text) {
  double p[3];
  parse_xyz(option, text, p);
  return {p[0], p[1], p[2]};
}

// 3x5 pixel digits and the minus sign, for the stencil view's legend (no font needed there).
const char* kGlyphs[11] = {"111101101101111", "010110010010111", "111001111100111", "111001111001111",
                           "101101111001001", "111100111001111", "111100111101111", "111001001001001",
                           "111101111101111", "111101111001111", "000000111000000"};

void put_text(std::vector<std::uint8_t>& img, int w, int h, int x, int y, const std::string& s, int scale) {
  for (char ch : s) {
    const int g = ch == '-' ? 10 : (ch >= '0' && ch <= '9' ? ch - '0' : -1);
    if (g >= 0)
      for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 3; ++c)
          if (kGlyphs[g][r * 3 + c] == '1')
            for (int dy = 0; dy < scale; ++dy)
              for (int dx = 0; dx < scale; ++dx) {
                const int px = x + c * scale + dx, py = y + r * scale + dy;
                if (px < 0 || py < 0 || px >= w || py >= h) continue;
                std::uint8_t* p = &img[4 * (static_cast<std::size_t>(py) * w + px)];
                p[0] = p[1] = p[2] = 255;
                p[3] = 255;
              }
    x += 4 * scale;
  }
}

}  // namespace

const char* const kRenderHelp =
    "usage: silclip render MODEL --mode M --eye x,y,z [--faces N] [--target x,y,z] [--fov DEG]\n"
    "                      [--up x,y,z] [--size WxH] [--max-loop L] [--frames K] [--vertex-normals]\n"
    "                      [--texels T] [--close-holes] [--split-vertices] [--fans K]\n"
    "                      [--background transparent|dark|white] [--cull] [--no-cache] -o OUT.png\n"
    "                      [--json]\n"
    "\n"
    "Renders one headless image (paper sections 5 and 6) with a transparent background (alpha =\n"
    "coverage). M is one of\n"
    "  original     the dense mesh, Phong-shaded\n"
    "  coarse       the outer progressive hull with N faces, with its normal map, unclipped\n"
    "  clipped      the hull drawn where the stencil winding number of the original's\n"
    "               silhouette is non-zero\n"
    "  clipped-aa   the same, antialiased through the alpha buffer\n"
    "  stencil      the winding numbers, false-coloured, with a legend\n"
    "  contours     each contour loop of the silhouette in its own colour\n"
    "  lines        the antialiased silhouette lines alone: their alpha ramp (the coverage\n"
    "               across the outline), white on transparent; no hull (--faces not needed)\n"
    "When the eye is inside the convex hull of the original the technique does not hold: the\n"
    "original is drawn and the JSON says fallback. An option the mode does not use (--faces with\n"
    "original, --max-loop with original and coarse, --texels with a mode that does not shade the\n"
    "hull) is still checked, then has no effect, so one command line serves every mode.\n"
    "\n"
    "  --faces N      the coarse hull's face count (needed by every mode but original and lines)\n"
    "  --eye x,y,z    the eye point; --target x,y,z where it looks (default the box centre)\n"
    "  --fov DEG      vertical field of view (default 40); --size WxH (default 1024x1024)\n"
    "  --up x,y,z     the picture's up (default +Y; the viewer's Copy gives it in free orbit)\n"
    "  --max-loop L   split contour loops longer than L edges (default 64; 0: never)\n"
    "  --frames K     draw the frame K times and report the median times (default 1)\n"
    "  --fans K       stencil: only the first K fans (one per loop, in drawing order) into the\n"
    "                 winding buffer, the K-th outlined in white; K beyond the view's count is\n"
    "                 clamped (said on stderr); the JSON's stencil_step_ms is the median time of\n"
    "                 drawing them and reading the buffer back\n"
    "  --background B lines: transparent (default; alpha = the ramp), dark or white (opaque,\n"
    "                 the ramp from the background to white or black)\n"
    "  --cull         extract only the silhouette edges the view can show (frustum culling), close\n"
    "                 the contours off screen and restore the winding: the same picture; the\n"
    "                 JSON adds frustum_culled, open_ends, winding_offset (and cull_note when\n"
    "                 the whole silhouette had to be extracted: a vertex before the near plane)\n"
    "  --vertex-normals  shade the coarse hull by its vertex normals, not the normal map\n"
    "                 baked from the original (silclip bake); --texels T for that map (512)\n"
    "  -o OUT.png     written atomically\n"
    "  --no-cache     build the hull, bake and forest even when the preprocessing cache has\n"
    "                 them, and store nothing (silclip cache --help)\n"
    "  --json         times per stage (cpu_ms, gpu_ms from GL_TIME_ELAPSED), silhouette_edges,\n"
    "                 contours, loops, fans (one per loop), fan_triangles, fallback\n";

int cmd_render(const Args& argv) {
  const CliArgs a = parse_model_args("render", argv,
                                     {{"--mode", true}, {"--faces", true}, {"--eye", true}, {"--target", true},
                                      {"--fov", true}, {"--up", true}, {"--size", true}, {"--output", true}, {"--json", false},
                                      {"--close-holes", false}, {"--split-vertices", false}, {"--max-loop", true},
                                      {"--frames", true}, {"--vertex-normals", false}, {"--texels", true},
                                      {"--fans", true}, {"--background", true}, {"--cull", false},
                                      {"--no-cache", false}});
  RenderMode mode = RenderMode::Stencil;
  if (!a.has("--mode"))
    throw InputError("render needs --mode original|coarse|clipped|clipped-aa|stencil|contours|lines");
  // lines: the antialiasing's alpha alone (render/stencil_steps.h), not a mode of render_frame.
  const bool lines = a.value("--mode") == "lines";
  if (!lines && !parse_render_mode(a.value("--mode"), &mode))
    throw InputError("--mode is one of original, coarse, clipped, clipped-aa, stencil, contours, lines; got '" +
                     a.value("--mode") + "'");
  const char* mode_name = lines ? "lines" : render_mode_name(mode);
  // --fans K: the first K fans of the stencil pass (checked with every mode, used by stencil).
  long long fans_wanted = -1;
  if (a.has("--fans")) {
    const std::string& t = a.value("--fans");
    char* end = nullptr;
    errno = 0;
    const long long k = std::strtoll(t.c_str(), &end, 10);
    if (t.empty() || *end != '\0' || errno != 0 || k < 0)
      throw InputError("--fans K is the number of fans to draw, 0 or more; got '" + t + "'");
    fans_wanted = k;
  }
  const std::string background = a.value("--background", "transparent");
  if (background != "transparent" && background != "dark" && background != "white")
    throw InputError("--background is transparent, dark or white; got '" + background + "'");
  if (!a.has("--eye")) throw InputError("render needs --eye x,y,z (the eye point, model coordinates)");
  if (!a.has("--output")) throw InputError("render needs -o OUT.png");
  const std::string out = output_file_option(a, "--output", {".png"}, "render writes .png");
  RenderCamera cam;
  cam.eye = parse_vec3("--eye", a.value("--eye"));
  cam.fov_y_deg = a.number("--fov", 40.0, 1.0, 170.0);
  if (a.has("--up")) cam.up = parse_vec3("--up", a.value("--up"));
  if (a.has("--size")) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(a.value("--size").c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
        w < 16 || h < 16 || w > 16384 || h > 16384)
      throw InputError("--size expects WxH between 16x16 and 16384x16384, got '" + a.value("--size") + "'");
    cam.width = w;
    cam.height = h;
  }
  const long long max_loop = a.integer("--max-loop", 64, 0, 1 << 30);
  const long long frames = a.integer("--frames", 1, 1, 10000);
  if (max_loop > 0 && max_loop < 3) throw InputError("--max-loop is 0 (no decomposition) or at least 3");

  const auto t_load = Clock::now();
  CommandCache cache(a);
  const LoadedMesh lm = cache.load_closed_model(a);
  const double load_s = seconds_since(t_load);
  const glm::dvec3 centre(lm.report.bbox.centre()[0], lm.report.bbox.centre()[1], lm.report.bbox.centre()[2]);
  cam.target = a.has("--target") ? parse_vec3("--target", a.value("--target")) : centre;
  if (a.has("--up") && !(glm::length(glm::cross(cam.target - cam.eye, cam.up)) >
                          1e-6 * glm::length(cam.target - cam.eye) * glm::length(cam.up)))
    throw InputError("--up must not be zero or along the view direction (--target minus --eye)");
  if (glm::length(cam.target - cam.eye) <= 0)
    throw InputError(a.has("--target") ? std::string("--eye and --target must differ")
                                       : "--eye is the model's centre, where the camera looks (give another --eye, or a --target)");

  const bool needs_hull = mode != RenderMode::Original && !lines;
  const long long faces = a.integer("--faces", 500, 4, static_cast<long long>(lm.mesh.face_count()));
  if (needs_hull && !a.has("--faces")) throw InputError("render --mode " + a.value("--mode") + " needs --faces N (the coarse hull)");
  const auto t_hull = Clock::now();
  RawMesh coarse = lm.mesh;
  if (needs_hull) coarse = cache.outer_hull_mesh(lm.mesh, static_cast<std::size_t>(faces));
  const double hull_s = seconds_since(t_hull);
  // The coarse hull's normal map (paper §4), unless plain vertex normals are asked for.
  const bool draws_coarse = !lines && (mode == RenderMode::Coarse || mode == RenderMode::Clipped || mode == RenderMode::ClippedAA);
  const bool normal_mapped = draws_coarse && !a.flag("--vertex-normals");
  BakeResult bake;
  double bake_s = 0;
  if (normal_mapped) {
    BakeOptions bo;
    bo.texels_per_face = static_cast<int>(a.integer("--texels", 512, 8, 1 << 20));
    const auto t_bake = Clock::now();
    bool bake_hit = false;
    bake = bake_maps_cached(cache.store(), lm.mesh, coarse, bo, &bake_hit);
    cache.count(bake_hit, "the bake");
    bake_s = seconds_since(t_bake);
  }

  std::string error;
  GlfwSession session;
  GLFWwindow* win = open_gl_window(64, 64, "silclip render", false, 0, &error);
  if (!win) throw InputError(error);
  nlohmann::ordered_json j;
  const bool stencil_view = mode == RenderMode::Stencil && !lines;
  std::size_t fan_count = 0, fans_drawn = 0;
  std::vector<std::uint8_t> image;
  FrameStats fs;
  double scene_s = 0;
  try {
    OffscreenTarget target = create_offscreen_target(cam.width, cam.height);
    SilhouetteClippingScene scene;
    const auto t_scene = Clock::now();
    // The original's forest and frustum bounds through the cache; the face hierarchy is built.
    bool forest_hit = false;
    ForestParts parts = build_forest_cached(cache.store(), lm.mesh, ForestBuildOptions{}, &forest_hit);
    cache.count(forest_hit, "the forest");
    cache.note_hits();
    SceneForest sf{std::move(parts.mesh), std::move(parts.forest), CullingData{std::move(parts.bounds), FaceBvh()}};
    sf.culling.faces.build(lm.mesh.positions.data(), lm.mesh.triangles.data(), lm.mesh.face_count(), FaceBvhOptions());
    create_scene(scene, lm.mesh, std::move(sf), coarse, normal_mapped ? &bake : nullptr);
    scene_s = seconds_since(t_scene);
    scene.max_loop_length = static_cast<std::size_t>(max_loop);
    bind_offscreen_target(target);
    // With --frames K the same frame is drawn K times and every time is the median (the first
    // frame pays for lazy uploads and shader compilation in many drivers).
    std::vector<FrameStats> runs;
    // The step views (--fans, lines) draw the pieces of one frame (render/stencil_steps.h).
    const bool stepped = lines || (stencil_view && fans_wanted >= 0);
    StencilSteps steps;
    if (stepped) {
      steps = compute_stencil_steps(scene, cam);
      fan_count = steps.fan_count();
      fans_drawn = static_cast<std::size_t>(std::min<long long>(std::max(fans_wanted, 0LL), static_cast<long long>(fan_count)));
      if (stencil_view && fans_wanted > static_cast<long long>(fan_count) && !steps.fallback)
        std::fprintf(stderr, "--fans %lld: this view has %zu fans; all %zu are drawn\n", fans_wanted, fan_count, fan_count);
    }
    std::vector<double> step_ms;
    for (long long f = 0; f < frames; ++f) {
      if (stepped && !steps.fallback) {
        const auto t = Clock::now();
        FrameStats st;
        if (lines) {
          if (!draw_antialiasing_alpha(scene, steps)) throw GlError("the offscreen target's stencil cannot be shared");
          glFinish();
        } else {
          draw_first_fans(scene, steps, fans_drawn);
          // What a step of the Stencil panel does: draw, read the winding numbers back, colour.
          const std::vector<std::uint8_t> st_buf = read_stencil(target);
          std::vector<std::uint8_t> colour(4 * st_buf.size());
          for (std::size_t i = 0; i < st_buf.size(); ++i) winding_number_colour(static_cast<std::int8_t>(st_buf[i]), &colour[4 * i]);
        }
        step_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t).count());
        st.silhouette_edges = steps.silhouette_edges;
        st.contours = steps.contours.loops();
        st.loops = steps.loops.loops();
        st.fan_triangles = steps.fans.loop_first_triangle[lines ? fan_count : fans_drawn];
        st.cpu_extract_ms = steps.cpu_extract_ms;  // made once, before the runs
        st.cpu_contours_ms = steps.cpu_contours_ms;
        st.cpu_fans_ms = steps.cpu_fans_ms;
        runs.push_back(st);
      } else if (lines) {  // eye inside the convex hull: no silhouette, nothing drawn
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        FrameStats st;
        st.fallback = true;
        runs.push_back(st);
      } else {
        FrameOptions fo;
        fo.frustum_culling = a.flag("--cull");
        runs.push_back(render_frame(scene, mode, cam, fo));
      }
      glFinish();
    }
    fs = median_frame_stats(runs);
    if (!stepped) fan_count = fs.loops;
    if (!step_ms.empty()) {
      std::nth_element(step_ms.begin(), step_ms.begin() + step_ms.size() / 2, step_ms.end());
      j[lines ? "lines_step_ms" : "stencil_step_ms"] = step_ms[step_ms.size() / 2];
    }
    std::vector<std::uint8_t> rgba = read_rgba(target);
    if (lines) {
      // The ramp alone: the fractional alpha of the antialiasing pass (the interior's 1 left out).
      const std::vector<std::uint8_t> ramp = ramp_alone(rgba);
      for (std::size_t i = 0; i < ramp.size(); ++i) {
        std::uint8_t* p = &rgba[4 * i];
        const int a = ramp[i];
        if (background == "transparent") {
          p[0] = p[1] = p[2] = 255, p[3] = static_cast<std::uint8_t>(a);
        } else {
          const int from = background == "dark" ? 28 : 255, to = background == "dark" ? 255 : 0;
          p[0] = p[1] = p[2] = static_cast<std::uint8_t>((from * (255 - a) + to * a + 127) / 255);
          p[3] = 255;
        }
      }
    } else if (stencil_view && !fs.fallback) {
      const std::vector<std::uint8_t> stencil = read_stencil(target);
      int lo_w = 0, hi_w = 0;
      for (std::size_t i = 0; i < stencil.size(); ++i) {
        const int wnum = static_cast<std::int8_t>(stencil[i]);
        lo_w = std::min(lo_w, wnum), hi_w = std::max(hi_w, wnum);
        winding_number_colour(wnum, &rgba[4 * i]);
      }
      j["winding_min"] = lo_w;
      j["winding_max"] = hi_w;
    } else if (mode == RenderMode::ClippedAA) {
      // Premultiplied (the blend by destination alpha) to straight alpha for the PNG.
      for (std::size_t i = 0; i < rgba.size(); i += 4)
        if (rgba[i + 3] > 0 && rgba[i + 3] < 255)
          for (int k = 0; k < 3; ++k)
            rgba[i + k] = static_cast<std::uint8_t>(std::min(255, (rgba[i + k] * 255 + rgba[i + 3] / 2) / rgba[i + 3]));
    }
    image = flip_rows(rgba, cam.width, cam.height, 4);
    if (stepped && !lines && !steps.fallback && fans_drawn > 0) {
      const std::uint8_t white[4] = {255, 255, 255, 255};
      draw_window_segments(image, cam.width, cam.height, fan_outline(steps, fans_drawn - 1), white);
    }
    if (stencil_view && !fs.fallback) {
      // Legend, top left: a swatch and its winding number for -2 .. 2.
      const int scale = std::max(2, cam.height / 160);
      // On a dark opaque box: the labels are white, and the background is transparent.
      const std::uint8_t box[4] = {30, 30, 34, 255};
      for (int y = 2 * scale; y < 44 * scale && y < cam.height; ++y)
        for (int x = 2 * scale; x < 24 * scale && x < cam.width; ++x)
          std::copy_n(box, 4, &image[4 * (static_cast<std::size_t>(y) * cam.width + x)]);
      for (int wnum = -2; wnum <= 2; ++wnum) {
        const int y0 = 4 * scale + (wnum + 2) * 8 * scale;
        std::uint8_t c[4];
        winding_number_colour(wnum, c);
        if (wnum == 0) c[0] = c[1] = c[2] = 40, c[3] = 255;
        for (int y = y0; y < y0 + 6 * scale && y < cam.height; ++y)
          for (int x = 4 * scale; x < 10 * scale && x < cam.width; ++x) std::copy_n(c, 4, &image[4 * (static_cast<std::size_t>(y) * cam.width + x)]);
        put_text(image, cam.width, cam.height, 12 * scale, y0, std::to_string(wnum), scale);
      }
    }
    const GLenum err = glGetError();
    destroy_scene(scene);
    destroy_offscreen_target(target);
    if (err != GL_NO_ERROR) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "0x%04X", err);
      throw GlError(std::string("rendering failed with GL error ") + buf);
    }
  } catch (const GlError& e) {
    throw InputError(e.what());
  }
  write_image_rgba8(out, cam.width, cam.height, image.data());

  j["model"] = lm.report.source;
  j["mode"] = mode_name;
  j["faces"] = lm.mesh.face_count();
  j["coarse_faces"] = needs_hull ? coarse.face_count() : 0;
  j["width"] = cam.width;
  j["height"] = cam.height;
  j["eye"] = {cam.eye.x, cam.eye.y, cam.eye.z};
  j["frames"] = frames;
  j["fallback"] = fs.fallback;
  j["silhouette_edges"] = fs.silhouette_edges;
  if (a.flag("--cull")) {
    j["frustum_culled"] = fs.frustum_culled;
    j["open_ends"] = fs.open_ends;
    j["winding_offset"] = fs.winding_offset;
    if (!fs.cull_note.empty()) j["cull_note"] = fs.cull_note;
  }
  j["contours"] = fs.contours;
  j["loops"] = fs.loops;
  j["fans"] = fan_count;
  if (stencil_view && fans_wanted >= 0) j["fans_drawn"] = fans_drawn;
  j["fan_triangles"] = fs.fan_triangles;
  j["cpu_ms"] = {{"extract", fs.cpu_extract_ms},
                 {"contours", fs.cpu_contours_ms},
                 {"fans", fs.cpu_fans_ms},
                 {"convex_hull_test", fs.cpu_hull_test_ms}};
  j["gpu_ms"] = {{"original", fs.gpu_original_ms},
                 {"stencil", fs.gpu_stencil_ms},
                 {"coarse", fs.gpu_coarse_ms},
                 {"antialias", fs.gpu_antialias_ms}};
  j["gl_renderer"] = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  j["load_s"] = load_s;
  j["hull_s"] = hull_s;
  j["normal_map"] = normal_mapped;
  j["bake_s"] = bake_s;
  j["scene_s"] = scene_s;
  j["output"] = out;
  j["cache"] = cache.state();
  j["peak_rss_mb"] = peak_rss_mb();
  if (a.flag("--json")) {
    print_json(j);
    return 0;
  }
  // Original and coarse draw a mesh and extract no silhouette: no counts to give.
  {
    char counts[160] = "";
    if (lines || (mode != RenderMode::Original && mode != RenderMode::Coarse))
      std::snprintf(counts, sizeof counts, ": %zu silhouette edges, %zu contours, %zu loops, %zu fans, %zu fan triangles",
                    fs.silhouette_edges, fs.contours, fs.loops, fan_count, fs.fan_triangles);
    std::printf("%s of %s (%s)%s%s -> %s\n", mode_name, lm.report.source.c_str(),
                needs_hull ? (std::to_string(coarse.face_count()) + "-face hull").c_str() : "original", counts,
                !fs.fallback ? ""
                : lines ? " (eye inside the convex hull: no silhouette, nothing drawn)"
                        : " (eye inside the convex hull: the original is drawn)", out.c_str());
  }
  return 0;
}

}  // namespace silclip
