#include "workbench_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <exception>
#include <filesystem>
#include <utility>

#include "bake_inputs.h"
#include "commands.h"
#include "core/input_error.h"
#include "io/cached_preprocessing.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_measures.h"
#include "render/culled_silhouette.h"
#include "silhouette/forest_builder.h"

namespace silclip {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The calling thread, and the threads it starts from now on (they inherit it), at nice 19: work
// the user did not wait for (the automatic bake) yields the cores to the interactive frame and
// llvmpipe's threads. Linux keeps a nice value per thread; elsewhere nothing changes.
void lower_this_threads_priority() {
#ifdef __linux__
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 19);
#endif
}

// CPU seconds of the whole process (every thread) so far.
double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

std::string with_commas(std::size_t n) {
  std::string d = std::to_string(n), out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (i > 0 && (d.size() - i) % 3 == 0) out += ',';
    out += d[i];
  }
  return out;
}

Session::Session(SessionOptions options) : options_(std::move(options)) {
  model_name = options_.model;
  // Loading is quick and its errors are the user's (a missing file, an open mesh): it runs
  // here, so they surface as InputError before any window opens. The rest runs on the worker.
  const auto t0 = opened_at_ = std::chrono::steady_clock::now();
  cache_options_.enabled = options_.cache;
  cache_options_.folder = options_.cache_folder;
  cache_options_.notice = [this](const std::string& line) {
    std::fprintf(stderr, "silclip: note: %s\n", line.c_str());
    std::lock_guard<std::mutex> lock(notice_mutex_);
    if (cache_notices_.size() < 8) cache_notices_.push_back(line);
  };
  PreprocessCache cache(cache_options_);
  auto prep = std::make_unique<Prepared>();
  LoadOptions lo;
  lo.close_holes = options_.close_holes;
  lo.split_vertices = options_.split_vertices;
  lo.require_closed = true;
  prep->original = load_mesh_cached(cache, options_.model, lo, &mesh_from_cache).mesh;
  original_faces_ = prep->original.face_count();
  // The texture given, or the one the model names, for the bake's colour map. A texture given
  // must be readable and have texture coordinates to be read through (InputError, before any
  // window); a model whose own texture is missing is still shown, without the colour map.
  if (!options_.texture.empty()) {
    prep->texture = read_image_rgba8(options_.texture);
    if (!prep->original.has_texcoords())
      throw InputError("--texture: " + options_.model + " has no texture coordinates, so the texture has nowhere to be read from");
  } else {
    try {
      prep->texture = texture_of_model(prep->original);
    } catch (const std::exception& e) {
      defer_notice(std::string("note: ") + e.what() + "; the Atlas has no colour map");
    }
  }
  // The level this model was last shown at (its content's key: any path to the same mesh).
  content_key_ = content_key(prep->original);
  if (std::optional<std::string> v = cache.get(level_state_key())) {
    char* end = nullptr;
    const long level = std::strtol(v->c_str(), &end, 10);
    if (end != v->c_str() && *end == '\0' && level > -static_cast<long>(original_faces_) && level < static_cast<long>(original_faces_)) {
      have_remembered_ = true;
      remembered_level_ = stored_level_ = static_cast<int>(level);
    }
  }
  load_s = seconds_since(t0);
  prep_ = std::move(prep);
  stage_ = Stage::Hull;
  status_ = "building the progressive hulls";
  // The three jobs at once, from now on (they need no GL: the window opens meanwhile, and a
  // cached model is read back while it does). Each reads the original only (prep_ outlives
  // them: the jobs are destroyed first) and returns its own result.
  jobs_started_cpu_s_ = process_cpu_s();
  outer_job_.start([this](const CancelFlag& cancel, JobProgress& progress) { return build_sequence(false, cancel, progress); });
  inner_job_.start([this](const CancelFlag& cancel, JobProgress& progress) { return build_sequence(true, cancel, progress); });
  forest_job_.start([this](const CancelFlag& cancel, JobProgress& progress) { return build_forest(cancel, progress); });
}

void Session::start() {
  if (started_) return;
  started_ = true;
  window_s = seconds_since(opened_at_) - load_s;
  // The original is drawn from now on, before the build's minute on a large model.
  SceneTexture tex;
  if (!prep_->texture.pixels.empty()) tex = {prep_->texture.pixels.data(), prep_->texture.width, prep_->texture.height};
  create_original_scene(scene_, prep_->original, tex);
  scene_created_ = true;
}

void Session::cancel() {
  cancelled_ = true;
  cancel_build();
  bake_job_.cancel();
  nesting_job_.cancel();
  inspect_job_.cancel();
  external_job_.cancel();
  ladder_job_.cancel();
}

void Session::release_gl() {
  if (scene_created_) destroy_scene(scene_);
  scene_created_ = false;
}

Session::~Session() { cancel(); }  // the jobs' destructors join (at once when none runs)

void Session::set_status(const std::string& s) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = s;
}

std::string Session::status() const {
  if (!ready() && stage() != Stage::Failed && busy()) {
    // What the first clipped frame waits for, and how far each part is.
    std::string out = "building";
    char buf[64];
    auto part = [&](const BackgroundJob<ProgressiveHull>* hull_job, const char* what) {
      const bool running = hull_job ? hull_job->running() && !hull_job->finished()
                                    : forest_job_.running() && !forest_job_.finished();
      if (!running) return;
      std::snprintf(buf, sizeof buf, "%s %s %.0f %%", out == "building" ? "" : ",", what,
                    100.0 * (hull_job ? hull_job->fraction() : forest_job_.fraction()));
      out += buf;
    };
    part(&outer_job_, "the outer progressive hulls");
    part(&inner_job_, "the inner hulls");
    part(nullptr, "the forest");
    if (out != "building") return out + " (at once)";
  }
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

double Session::build_fraction() const {
  return (outer_fraction() + inner_fraction() + forest_fraction()) / 3.0;
}

std::string Session::preparation_summary() const {
  char buf[400];
  auto from = [](bool hit) { return hit ? " from the cache" : ""; };
  std::snprintf(buf, sizeof buf, "load%s %.2f s; outer hulls%s %.2f s, inner hulls%s %.2f s, forest%s %.2f s (its culling hierarchy %.2f s)",
                from(mesh_from_cache), load_s, from(outer_from_cache()), outer_s, from(inner_from_cache()), inner_s,
                from(forest_from_cache()), forest_s, culling_s);
  std::string out = buf;
  if (prepare_s > 0) {
    std::snprintf(buf, sizeof buf, ", the three at once %.2f s (the process's CPU meanwhile %.1f s)", prepare_s, prepare_cpu_s);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "; the window %.2f s meanwhile; scene %.2f s", window_s, scene_s);
  return out + buf;
}

CacheKey Session::level_state_key() const {
  CacheKey k("state");
  k.add(content_key_).add(static_cast<std::uint64_t>(options_.coarsest));
  return k;
}

void Session::store_level() {
  stored_level_ = level_;
  PreprocessCache cache(cache_options_);
  cache.put(level_state_key(), std::to_string(level_), model_name);
}

std::string Session::cache_summary() const {
  std::string out;
  if (!options_.cache) {
    out = "the cache is off (--no-cache): nothing read or stored";
  } else if (!busy() && stage() != Stage::Failed) {
    std::vector<std::string> hits, built;
    (mesh_from_cache ? hits : built).push_back("the mesh");
    const bool outer = outer_from_cache(), inner = inner_from_cache();
    if (outer && inner) hits.push_back("both hull sequences");
    else if (!outer && !inner) built.push_back("both hull sequences");
    else (outer ? hits : built).push_back("the outer hulls"), (inner ? hits : built).push_back("the inner hulls");
    if (forest_ended_) (forest_from_cache() ? hits : built).push_back("the forest");
    auto list = [](const std::vector<std::string>& v) {
      std::string l;
      for (std::size_t i = 0; i < v.size(); ++i) l += (i == 0 ? "" : i + 1 == v.size() ? " and " : ", ") + v[i];
      return l;
    };
    char buf[64];
    std::snprintf(buf, sizeof buf, ", %.2f s", load_s + prepare_s);
    if (built.empty()) out = list(hits) + " from the cache" + buf;
    else if (hits.empty()) out = "built, and stored in the cache for the next open";
    else out = list(hits) + " from the cache" + buf + "; " + list(built) + " built and stored";
  }
  std::lock_guard<std::mutex> lock(notice_mutex_);
  for (const std::string& n : cache_notices_) out += (out.empty() ? "" : "; ") + n;
  return out;
}

std::string Session::hull_note() const {
  std::string out;
  if (ready() && !forest_built_) out = forest_missing_;
  if (!inner_missing_.empty()) out += (out.empty() ? "" : "; ") + inner_missing_;
  return out;
}

FrameStats Session::draw(RenderMode mode, const RenderCamera& camera) {
  if (!drawable()) return {};
  // Without the forest nothing can be clipped: the hull is drawn as it is (hull_note says why).
  if (ready() && !forest_built_ && mode != RenderMode::Original) mode = RenderMode::Coarse;
  if (first_clipped_s < 0 && ready() && forest_built_ &&
      (mode == RenderMode::Clipped || mode == RenderMode::ClippedAA))
    first_clipped_s = seconds_since(opened_at_);
  scene_frames_.clear();
  if (ready() && scene_offsets_.size() >= 2 && mode != RenderMode::Stencil) return draw_scene(mode, camera);
  adaptive_frame_ = choose_levels(mode, camera);
  // The original's silhouette is extracted as far as the view shows it (frustum culling, the
  // contours closed off screen): the same picture, a close-up pays for what it shows.
  FrameOptions fo;
  fo.frustum_culling = true;
  if (!adaptive_frame_.applied || adaptive_frame_.level == 0) return render_frame(scene_, mode, camera, fo);
  fo.source = silhouette_source(ladder_->levels[adaptive_frame_.level]);
  const FrameStats st = render_frame(scene_, mode, camera, fo);
  if (st.adaptive_fallback) {
    adaptive_frame_.applied = false;
    char buf[200];
    std::snprintf(buf, sizeof buf, "the eye is inside the convex hull of silhouette level %zu (%s faces): the original's silhouette this frame",
                  adaptive_frame_.level, with_commas(adaptive_frame_.faces).c_str());
    adaptive_frame_.reason = buf;
  }
  return st;
}

void Session::set_adaptive(bool on, double tau_px) {
  if (!std::isfinite(tau_px)) tau_px = 0.5;
  tau_px = std::max(0.1, std::min(8.0, tau_px));
  if (tau_px != chooser_.tau_px()) chooser_ = LevelChooser(tau_px, std::max(4.0, tau_px), 0.2);
  if (on && !adaptive_) {
    chooser_.reset();  // a jump: no previous choice to keep
    for (LevelChooser& c : scene_choosers_) c.reset();
    // Built when first asked for (a model seldom viewed adaptively costs nothing), and again
    // after a cancel.
    if (!ladder_ && !ladder_job_.running() && (ladder_error_.empty() || ladder_error_ == "cancelled") && !cancelled_) {
      ladder_error_.clear();
      adaptive_ = true;
      start_ladder();
    }
  }
  adaptive_ = on;
}

AdaptiveFrame Session::choose_levels(RenderMode mode, const RenderCamera& camera) {
  return choose_with(chooser_, mode, camera);
}

std::vector<glm::dvec3> Session::scene_offsets(int n, double radius) {
  std::vector<glm::dvec3> out;
  if (n < 1) return out;
  out.emplace_back(0.0);
  const double near = 3.0 * radius;  // about the default view's distance
  for (int k = 1; k < n; ++k) {
    const double d = near * std::pow(100.0, static_cast<double>(k) / (n - 1));  // from an eye at `near` in front
    const double around = 2.39996322972865332 * k;  // the golden angle
    // Seen from the front at 9 R (2 near before the eye at `near`): from 0.32 rad off the axis for
    // the nearest to 0.16 for the farthest (so the far ones show inside the near ones' ring),
    // +-0.02, off the model's disc (0.11 rad and the copy's own) and in the 40 degree view (0.36).
    const double t = std::log(d / near) / std::log(100.0);
    const double off = 0.32 - 0.16 * t + 0.04 * (std::fmod(0.6180339887498949 * k, 1.0) - 0.5);
    const double rho = (2.0 * near + d) * std::tan(off);
    out.emplace_back(rho * std::cos(around), rho * std::sin(around), -(d - near));
  }
  return out;
}

void Session::set_scene_instances(int n) {
  n = std::max(0, std::min(kMaxSceneInstances, n));
  if (n < 2) n = 0;
  if (static_cast<std::size_t>(n) == scene_offsets_.size() && (n == 0 || scene_radius_ == view_radius())) return;
  scene_radius_ = view_radius();
  scene_offsets_ = scene_offsets(n, scene_radius_);
  scene_choosers_.assign(scene_offsets_.size(), LevelChooser(chooser_.tau_px(), chooser_.tau_interior_px(), 0.2));
  scene_frames_.clear();
}

// The instances far to near, each a frame composited over the ones before (clear_colour off);
// the stats summed.
FrameStats Session::draw_scene(RenderMode mode, const RenderCamera& camera) {
  const std::size_t n = scene_offsets_.size();
  if (scene_choosers_.size() != n || scene_choosers_.front().tau_px() != chooser_.tau_px())
    scene_choosers_.assign(n, LevelChooser(chooser_.tau_px(), chooser_.tau_interior_px(), 0.2));
  const glm::dvec3 centre(view_centre()[0], view_centre()[1], view_centre()[2]);
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return glm::length(camera.eye - centre - scene_offsets_[a]) > glm::length(camera.eye - centre - scene_offsets_[b]);
  });
  glViewport(0, 0, camera.width, camera.height);
  // Clipped-aa leaves each instance's coverage in alpha: composited over an opaque background
  // (the window's), made opaque again at the end.
  const bool aa = mode == RenderMode::ClippedAA;
  glClearColor(aa ? 30.0f / 255 : 0.0f, aa ? 32.0f / 255 : 0.0f, aa ? 36.0f / 255 : 0.0f, aa ? 1.0f : 0.0f);
  glClearDepth(1.0);
  glClearStencil(0);
  glStencilMask(0xFF);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  scene_frames_.assign(n, AdaptiveFrame{});
  FrameStats sum;
  for (std::size_t i : order) {
    const RenderCamera cam = instance_camera(camera, scene_offsets_[i]);
    AdaptiveFrame f = choose_with(scene_choosers_[i], mode, cam);
    FrameOptions fo;
    fo.clear_colour = false;
    fo.frustum_culling = true;
    if (f.applied && f.level > 0) fo.source = silhouette_source(ladder_->levels[f.level]);
    const FrameStats st = render_frame(scene_, mode, cam, fo);
    if (st.adaptive_fallback) {
      f.applied = false;
      f.reason = "the eye is inside the convex hull of the silhouette level: the original's silhouette this frame";
    }
    scene_frames_[i] = f;
    sum.fallback = sum.fallback || st.fallback;
    sum.adaptive_fallback = sum.adaptive_fallback || st.adaptive_fallback;
    sum.silhouette_edges += st.silhouette_edges;
    sum.contours += st.contours;
    sum.loops += st.loops;
    sum.fan_triangles += st.fan_triangles;
    sum.tested_edges += st.tested_edges;
    sum.tested_nodes += st.tested_nodes;
    sum.silhouette_faces += st.silhouette_faces;
    sum.hull_faces += st.hull_faces;
    for (double FrameStats::*t : {&FrameStats::cpu_extract_ms, &FrameStats::cpu_contours_ms, &FrameStats::cpu_fans_ms,
                                  &FrameStats::cpu_hull_test_ms, &FrameStats::gpu_original_ms, &FrameStats::gpu_stencil_ms,
                                  &FrameStats::gpu_coarse_ms, &FrameStats::gpu_antialias_ms})
      sum.*t += st.*t;
  }
  if (aa) {
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
  adaptive_frame_ = scene_frames_.front();
  return sum;
}

AdaptiveFrame Session::choose_with(LevelChooser& chooser, RenderMode mode, const RenderCamera& camera) {
  AdaptiveFrame f;
  f.asked = adaptive_;
  f.faces = original_faces_;
  f.hull_faces = coarse_.face_count();
  if (!adaptive_) return f;
  if (!ready()) {
    f.reason = "the model's hulls and forest are being built: the original alone meanwhile";
    return f;
  }
  if (mode == RenderMode::Original || mode == RenderMode::Coarse) {
    f.reason = std::string("the ") + render_mode_name(mode) + " mode extracts no silhouette";
    return f;
  }
  char buf[300];
  if (!ladder_) {
    if (ladder_job_.running()) {
      std::snprintf(buf, sizeof buf, "the silhouette levels are being built (%.0f %%): the original's silhouette meanwhile",
                    100.0 * ladder_job_.fraction());
      f.reason = buf;
    } else {
      f.reason = "no silhouette levels (" + (ladder_error_.empty() ? std::string("not built") : ladder_error_) +
                 "): the original's silhouette";
    }
    return f;
  }
  const std::vector<SilhouetteLevel>& levels = ladder_->levels;
  if (levels.size() < 2) {
    f.reason = "the ladder has the original alone" + (ladder_->note.empty() ? std::string() : " (" + ladder_->note + ")");
    return f;
  }
  ViewForLevels view;
  view.eye[0] = camera.eye.x, view.eye[1] = camera.eye.y, view.eye[2] = camera.eye.z;
  view.fov_y_deg = camera.fov_y_deg;
  view.width = camera.width, view.height = camera.height;
  const LevelChoice c = chooser.choose(view, ladder_->centre, ladder_->radius, ladder_deviations_);
  f.wanted = c.silhouette;
  if (c.near) {
    f.reason = "the eye is near the model (within its radius and the levels' deviation): the original's silhouette";
    return f;
  }
  // The hull drawn must enclose the silhouette mesh (paper 8: M^i encloses M^j for i >= j): a
  // level of the outer sequence no coarser than the hull shown.
  std::size_t cap = 0;
  if (external_ < 0 && level_ > 0)
    for (std::size_t k = 0; k < levels.size(); ++k)
      if (levels[k].hull_level <= level_) cap = k;
  if (c.silhouette > 0 && cap == 0 && (external_ >= 0 || level_ <= 0)) {
    f.reason = external_ >= 0 ? "the hull shown is an external hull: no silhouette level is known to lie inside it"
               : level_ < 0  ? "the hull shown is an inner hull: no silhouette level lies inside it"
                             : "the hull shown is the original: no silhouette level lies inside it";
    return f;
  }
  f.applied = true;
  f.level = std::min(c.silhouette, cap);
  f.capped = c.silhouette > cap;
  f.hull_level = levels[f.level].hull_level;
  f.faces = levels[f.level].faces;
  f.error_px = f.level == c.silhouette
                   ? c.silhouette_error_px
                   : projected_length_px(view, ladder_->centre, ladder_->radius + ladder_deviations_[f.level],
                                         ladder_deviations_[f.level]);
  return f;
}

void Session::start_ladder() {
  if (!ready() || cancelled_ || !ladder_hull_ || ladder_ || ladder_job_.running()) return;
  if (!forest_built_) {  // nothing is clipped without the forest: no silhouette levels either
    ladder_error_ = "no forest";
    return;
  }
  std::shared_ptr<ProgressiveHull> hull = ladder_hull_;
  const RawMesh* original = &prep_->original;
  SilhouetteLadderOptions lo;
  lo.face_ratio = 0.5;
  // Down to about the hull level shown: a silhouette level coarser than the hull drawn is never
  // used (the hull must enclose it).
  lo.coarsest_faces = level_ > 0 && external_ < 0 ? coarse_.face_count() : options_.faces;
  lo.forest.k_e = options_.edge_cost;
  lo.deviation_tolerance = 0.05;
  const CacheOptions co = cache_options_;
  std::atomic<bool>* hit = &ladder_hit_;
  ladder_job_.start([hull, original, lo, co, hit](const CancelFlag& cancel, JobProgress& progress) mutable {
    lower_this_threads_priority();  // the interactive frame and the bake keep their time
    progress.set(0.0, "building the silhouette levels for view-adaptive clipping");
    lo.cancel = &cancel;
    lo.progress = [&progress](double f) { progress.set(f); };
    PreprocessCache cache(co);
    bool from_cache = false;
    SilhouetteLadder ladder = build_ladder_cached(cache, *original, *hull, lo, &from_cache);
    *hit = from_cache;
    progress.set(1.0);
    return ladder;
  });
}

std::string Session::picture_note() const {
  if (ready() || !drawable()) return {};
  std::string note = "the original as loaded (" + with_commas(original_faces_) + " faces); ";
  if (stage() == Stage::Failed) return note + "not prepared: " + status();
  if (stage() == Stage::Scene) return note + "uploading the hull and the forest";
  // The three at once, each with its fraction; the clipped hull follows the outer hulls and the
  // forest (the inner hulls join the slider when they come).
  std::string parts;
  char buf[96];
  auto part = [&](bool running, double fraction, const char* what) {
    if (!running) return;
    std::snprintf(buf, sizeof buf, "%s%s %.0f %%", parts.empty() ? "" : ", ", what, 100.0 * fraction);
    parts += buf;
  };
  part(!outer_ended_, outer_fraction(), "the outer progressive hulls (paper 3)");
  part(!inner_ended_, inner_fraction(), "the inner hulls");
  part(!forest_ended_, forest_fraction(), "the anchored-cone forest (paper 5)");
  return note + "building " + parts + "; the hull and its silhouette clipping follow";
}

std::vector<Session::JobInfo> Session::jobs() const {
  std::vector<JobInfo> out;
  char what[160];
  if (outer_job_.running() && !outer_job_.finished()) {
    std::snprintf(what, sizeof what, "building the outer hulls of %s faces down to %zu", with_commas(original_faces_).c_str(),
                  options_.coarsest);
    out.push_back({JobKind::OuterHull, what, outer_job_.fraction(), outer_job_.elapsed_s()});
  }
  if (inner_job_.running() && !inner_job_.finished()) {
    std::snprintf(what, sizeof what, "the inner hulls down to %zu", options_.coarsest);
    out.push_back({JobKind::InnerHull, what, inner_job_.fraction(), inner_job_.elapsed_s()});
  }
  if (forest_job_.running() && !forest_job_.finished())
    out.push_back({JobKind::Forest, forest_job_.phase(), forest_job_.fraction(), forest_job_.elapsed_s()});
  if (bake_running()) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "baking the maps of the hull's %zu faces (paper 4)", coarse_.face_count());
    out.push_back({JobKind::Bake, buf, bake_job_.fraction(), bake_job_.elapsed_s()});
  }
  if (nesting_job_.running() && !nesting_job_.finished())
    out.push_back({JobKind::NestingCheck, nesting_job_.phase(), nesting_job_.fraction(), nesting_job_.elapsed_s()});
  if (inspect_job_.running() && !inspect_job_.finished())
    out.push_back({JobKind::Inspection, inspect_job_.phase(), inspect_job_.fraction(), inspect_job_.elapsed_s()});
  if (external_job_.running() && !external_job_.finished())
    out.push_back({JobKind::ExternalHull, external_job_.phase(), -1.0, external_job_.elapsed_s()});
  if (ladder_job_.running() && !ladder_job_.finished())
    out.push_back({JobKind::Ladder, ladder_job_.phase(), ladder_job_.fraction(), ladder_job_.elapsed_s()});
  return out;
}

void Session::cancel_job(JobKind kind) {
  switch (kind) {
    case JobKind::OuterHull: cancel_build(); break;  // nothing is clipped without it
    case JobKind::InnerHull: inner_job_.cancel(); break;
    case JobKind::Forest: forest_job_.cancel(); break;
    case JobKind::Bake: cancel_bake(); break;
    case JobKind::NestingCheck: cancel_nesting_check(); break;
    case JobKind::Inspection: cancel_inspection(); break;
    case JobKind::ExternalHull: external_job_.cancel(); break;
    case JobKind::Ladder: cancel_ladder(); break;
  }
}

ProgressiveHull Session::build_sequence(bool inner, const CancelFlag& cancel, JobProgress& progress) {
  // The first clipped frame needs the outer sequence and the forest, not the inner one: it takes
  // the cores they leave (nice 19), so they are not slowed by a third job on two cores. On the
  // 1.1M-face bunny, cold, the three at once gave the first clipped frame at 61 s with the two
  // others sharing the cores three ways; reopened, the forest's entry is read while the inner
  // one waits (docs/benchmarks.md, "Opening a model: cold and cached").
  if (inner) lower_this_threads_priority();
  char buf[160];
  std::snprintf(buf, sizeof buf, "building the %s progressive hulls of %zu faces down to %zu (paper 3)",
                inner ? "inner" : "outer", prep_->original.face_count(), options_.coarsest);
  progress.set(0.0, buf);
  HullOptions ho;
  ho.target_faces = options_.coarsest;
  ho.outer = !inner;
  ho.inner = inner;
  ho.cancel = &cancel;
  ho.progress = [&progress](double f) { progress.set(f); };
  PreprocessCache cache(cache_options_);
  bool hit = false;
  ProgressiveHull h = build_hull_cached(cache, prep_->original, ho, &hit);
  (inner ? inner_hit_ : outer_hit_) = hit;
  progress.set(1.0);
  return h;
}

SceneForest Session::build_forest(const CancelFlag& cancel, JobProgress& progress) {
  progress.set(0.0, "building the anchored-cone forest (paper 5)");
  ForestBuildOptions fo;
  fo.k_e = options_.edge_cost;
  fo.cancel = &cancel;
  // The forest's own build to 95 %; flattening it and the culling data the rest.
  fo.progress = [&progress](double f) { progress.set(0.95 * f); };
  PreprocessCache cache(cache_options_);
  bool hit = false;
  ForestParts parts = build_forest_cached(cache, prep_->original, fo, &hit);
  forest_hit_ = hit;
  throw_if_cancelled(&cancel);
  SceneForest f;
  f.silhouette_mesh = std::move(parts.mesh);
  f.forest = std::move(parts.forest);
  // The frustum bounds come with the forest; the original's face hierarchy (the line of sight's
  // crossings, render/culled_silhouette.h) is built again from the original.
  progress.set(0.97, "the frustum culling's face hierarchy");
  const auto t0 = std::chrono::steady_clock::now();
  f.culling.bounds = std::move(parts.bounds);
  FaceBvhOptions bo;
  const RawMesh& o = prep_->original;
  f.culling.faces.build(o.positions.data(), o.triangles.data(), o.face_count(), bo);
  culling_worker_s_ = seconds_since(t0);  // culling_s once poll() has seen the job end
  progress.set(1.0);
  return f;
}

// The three jobs' ends: results held until the scene can be made (the outer sequence and the
// forest, or the forest's end without one) and the inner sequence joined once the scene is up.
void Session::poll_preparation() {
  using HullJob = BackgroundJob<ProgressiveHull>;
  const HullJob::Outcome outer = outer_job_.poll();
  if (outer == HullJob::Outcome::Done) {
    outer_ = outer_job_.take_result();
    outer_s = outer_job_.seconds();
  }
  if (outer != HullJob::Outcome::None) {
    outer_ended_ = true;
    if (!outer_ && stage() != Stage::Failed) {
      // Nothing to clip with: the preparation ends here, the original stays drawn.
      set_status(outer == HullJob::Outcome::Failed ? "the outer hull sequence failed: " + outer_job_.error() : "cancelled");
      stage_ = Stage::Failed;
      inner_job_.cancel();
      forest_job_.cancel();
    } else if (outer_ && stage() == Stage::Hull) {
      stage_ = Stage::Forest;
    }
  }
  const HullJob::Outcome inner = inner_job_.poll();
  if (inner == HullJob::Outcome::Done) {
    inner_ = inner_job_.take_result();
    inner_s = inner_job_.seconds();
  } else if (inner == HullJob::Outcome::Cancelled) {
    inner_missing_ = "the inner hulls were cancelled: the slider covers the outer sequence only";
  } else if (inner == HullJob::Outcome::Failed) {
    inner_missing_ = "the inner hulls failed (" + inner_job_.error() + "): the slider covers the outer sequence only";
  }
  if (inner != HullJob::Outcome::None) inner_ended_ = true;
  if (inner_ended_ && !inner_) restore_inner_pending_ = false;  // no inner level to go to
  using ForestJob = BackgroundJob<SceneForest>;
  const ForestJob::Outcome forest = forest_job_.poll();
  if (forest == ForestJob::Outcome::Done) {
    forest_ = forest_job_.take_result();
    forest_s = forest_job_.seconds();
    culling_s = culling_worker_s_.load();
  } else if (forest == ForestJob::Outcome::Cancelled) {
    forest_missing_ = "the forest was cancelled: the hull is drawn unclipped (open the model again to build it)";
  } else if (forest == ForestJob::Outcome::Failed) {
    forest_missing_ = "the forest failed (" + forest_job_.error() + "): the hull is drawn unclipped";
  }
  if (forest != ForestJob::Outcome::None) forest_ended_ = true;
  hull_s = std::max(outer_s, inner_s);
  if (outer_ended_ && inner_ended_ && forest_ended_ && prepare_s == 0) {
    // The three started together: the last to end, by its own clock (poll() may see the ends
    // later, while the window is still opening).
    prepare_s = std::max({outer_job_.seconds(), inner_job_.seconds(), forest_job_.seconds()});
    prepare_cpu_s = process_cpu_s() - jobs_started_cpu_s_;
  }
  if (stage() == Stage::Failed) return;
  if (cancelled_) {  // the model is being replaced or the window closed: nothing more is made
    if (!ready() && !busy()) {
      set_status("cancelled");
      stage_ = Stage::Failed;
    }
    return;
  }
  if (!ready() && outer_ && forest_ended_ && started_) complete_scene();  // the original uploaded first
  if (ready() && inner_) join_inner();
}

void Session::complete_scene() {
  stage_ = Stage::Scene;
  const auto t0 = std::chrono::steady_clock::now();
  prep_->hull = std::move(*outer_);
  outer_.reset();
  // The ladder walks a copy of the outer sequence (the slider's is walked by set_level); the
  // inner sequence is never part of it.
  ladder_hull_ = std::make_shared<ProgressiveHull>(prep_->hull);
  if (inner_) join_inner();
  original_volume_ = signed_volume(prep_->original);
  // Straight into the level this model was last shown at, unless faces were asked for (an inner
  // level once the inner sequence is there: meanwhile the level for the faces).
  ProgressiveHull& h = prep_->hull;
  int level = h.level_for_faces(options_.faces, false);
  if (have_remembered_ && !options_.faces_given) {
    if (remembered_level_ < 0 && !inner_joined_ && !inner_ended_) {
      restore_inner_pending_ = true;
    } else if (remembered_level_ < 0 && !inner_joined_) {
      // An inner level, and the inner sequence cancelled or failed: the level for the faces.
    } else {
      level = std::max(h.min_level(), std::min(h.max_level(), remembered_level_));
      level_restored_ = true;
    }
  }
  h.set_level(level);
  level_ = h.level();
  coarse_ = h.mesh();
  coarse_volume_ = signed_volume(coarse_);
  if (!level_restored_) note_level_for_faces(options_.faces);
  first_level_ = level_;
  forest_built_ = forest_ != nullptr;
  SceneForest sf;
  if (forest_) {
    sf = std::move(*forest_);
    forest_.reset();
  } else {
    // No forest: the face planes alone (the bounding sphere, the edges' buffer); nothing extracts.
    sf.silhouette_mesh = make_silhouette_mesh(prep_->original);
  }
  create_scene(scene_, prep_->original, std::move(sf), coarse_);
  scene_created_ = true;
  scene_s = seconds_since(t0);
  for (ExternalHull& e : externals_) e.outer = e.volume >= original_volume_;
  set_status("ready");
  stage_ = Stage::Ready;
  shown_at_ = std::chrono::steady_clock::time_point{};  // the first level's bake starts at once
  if (!externals_.empty()) select_external(0);  // the command line's first hull, shown first
  if (adaptive_) start_ladder();  // the scene is up: the first clipped frame does not wait for it
}

// The inner sequence joins the slider's: the outer levels are unchanged, so the level shown
// (and its mesh, bake and checks) stays as it is.
void Session::join_inner() {
  ProgressiveHull& h = prep_->hull;
  const int level = h.level();
  h = ProgressiveHull::join(std::move(h), std::move(*inner_));
  inner_.reset();
  h.set_level(level);
  inner_joined_ = true;
  // The remembered inner level, unless the user has moved the slider since the scene came.
  if (restore_inner_pending_ && ready()) {
    restore_inner_pending_ = false;
    if (level_ == first_level_ && external_ < 0) {
      set_level(remembered_level_);
      level_restored_ = true;
    }
  }
}

void Session::poll() {
  poll_preparation();
  switch (nesting_job_.poll()) {
    case BackgroundJob<NestingReport>::Outcome::Done:
      if (nesting_level_ == view_key()) {
        nesting_ = nesting_job_.take_result();
        nesting_s = nesting_job_.seconds();
      } else {
        nesting_.reset();
      }
      break;
    case BackgroundJob<NestingReport>::Outcome::Failed:
      set_status("nesting check failed: " + nesting_job_.error());
      break;
    case BackgroundJob<NestingReport>::Outcome::Cancelled:  // the Hull panel offers it again
    case BackgroundJob<NestingReport>::Outcome::None:
      break;
  }
  switch (inspect_job_.poll()) {
    case BackgroundJob<HullInspection>::Outcome::Done:
      if (inspection_key_ == view_key()) {
        inspection_ = inspect_job_.take_result();
        inspection_s = inspect_job_.seconds();
      }
      break;
    case BackgroundJob<HullInspection>::Outcome::Failed:
      set_status("inspection failed: " + inspect_job_.error());
      inspection_key_ = 1 << 30;
      break;
    case BackgroundJob<HullInspection>::Outcome::Cancelled:
      inspection_key_ = 1 << 30;
      break;
    case BackgroundJob<HullInspection>::Outcome::None:
      break;
  }
  switch (external_job_.poll()) {
    case BackgroundJob<ExternalHull>::Outcome::Done: {
      std::unique_ptr<ExternalHull> e = external_job_.take_result();
      if (ready()) e->outer = e->volume >= original_volume_;
      add_external_hull(std::move(*e));
      break;
    }
    case BackgroundJob<ExternalHull>::Outcome::Failed:
      external_error_ = "not opened: " + external_job_.error();
      break;
    case BackgroundJob<ExternalHull>::Outcome::Cancelled:
    case BackgroundJob<ExternalHull>::Outcome::None:
      break;
  }
  switch (ladder_job_.poll()) {
    case BackgroundJob<SilhouetteLadder>::Outcome::Done:
      ladder_ = ladder_job_.take_result();
      ladder_deviations_ = ladder_->deviations();
      ladder_s = ladder_job_.seconds();
      ladder_from_cache = ladder_hit_.load();
      ladder_hull_.reset();  // its copy of the sequence is no longer needed
      chooser_.reset();
      break;
    case BackgroundJob<SilhouetteLadder>::Outcome::Failed:
      ladder_error_ = "failed: " + ladder_job_.error();
      break;
    case BackgroundJob<SilhouetteLadder>::Outcome::Cancelled:
      ladder_error_ = "cancelled";
      break;
    case BackgroundJob<SilhouetteLadder>::Outcome::None:
      break;
  }
  switch (bake_job_.poll()) {
    case BackgroundJob<BakeResult>::Outcome::Done:
      if (bake_level_ == view_key()) {
        bake_ = bake_job_.take_result();
        bake_s = bake_job_.seconds();
        bake_from_cache = bake_hit_.load();
        upload_coarse();
      }
      break;
    case BackgroundJob<BakeResult>::Outcome::Failed:
      set_status("bake failed: " + bake_job_.error());
      bake_failed_level_ = bake_level_;
      bake_cancelled_ = false;
      break;
    case BackgroundJob<BakeResult>::Outcome::Cancelled:
      // Cancelled by the user: not baked again until asked. Cancelled because the slider left
      // its level: nothing to remember.
      if (bake_level_ == view_key()) {
        set_status("bake cancelled");
        bake_failed_level_ = bake_level_;
        bake_cancelled_ = true;
      }
      break;
    case BackgroundJob<BakeResult>::Outcome::None:
      break;
  }
  // The level shown is remembered for this model once it has stayed put (not while the
  // remembered inner level waits for its sequence).
  if (ready() && !cancelled_ && external_ < 0 && level_ != stored_level_ && !restore_inner_pending_ &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - shown_at_).count() >= kBakeDebounceS)
    store_level();
  // The hull shown has its bake started by itself once it has stayed put for the debounce.
  if (bake_scheduled() &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - shown_at_).count() >= kBakeDebounceS)
    request_bake();
}

bool Session::bake_scheduled() const {
  return ready() && !cancelled_ && bake() == nullptr && !bake_job_.running() && bake_failed_level_ != view_key();
}

void Session::note_level_for_faces(std::size_t faces) {
  level_note_.clear();
  const ProgressiveHull& h = prep_->hull;
  if (coarse_.face_count() <= faces || level_ != h.max_level()) return;
  char buf[300];
  const std::string why = h.why_stopped(false, options_.coarsest);
  std::snprintf(buf, sizeof buf, "%zu faces asked: the outer sequence ends at %zu faces (level %d), ", faces,
                coarse_.face_count(), level_);
  level_note_ = buf + (why.empty() ? "the sequences are built down to " + std::to_string(options_.coarsest) + " faces" : why);
}

void Session::request_nesting_check() {
  if (!ready() || nesting() != nullptr || nesting_job_.running()) return;
  nesting_.reset();  // another level's report must never pass for this one's
  nesting_level_ = view_key();
  auto coarse = std::make_shared<RawMesh>(coarse_);
  const RawMesh* original = &prep_->original;
  const bool inner = current_inner();
  nesting_job_.start([coarse, original, inner](const CancelFlag& cancel, JobProgress& progress) {
    progress.set(0.0, inner ? "checking that the original encloses the hull" : "checking that the hull encloses the original");
    NestingOptions no;
    no.cancel = &cancel;  // every stage stops between chunks of its work
    no.progress = [&progress](double f) { progress.set(f); };
    NestingReport r = inner ? check_enclosure(*original, *coarse, no) : check_enclosure(*coarse, *original, no);
    progress.set(1.0);
    return r;
  });
}

void Session::set_level(int level) {
  if (!ready()) return;
  ProgressiveHull& h = prep_->hull;
  const int asked = level;
  level = std::max(h.min_level(), std::min(h.max_level(), level));
  level_note_.clear();
  if (asked != level) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "level %d is beyond the sequence: it goes from %d (the coarsest inner hull, %zu faces) to %d (the coarsest outer hull, %zu faces)",
                  asked, h.min_level(), h.faces_at_level(h.min_level()), h.max_level(), h.faces_at_level(h.max_level()));
    level_note_ = buf;
  }
  if (level == level_ && external_ < 0) return;
  external_ = -1;
  if (level != h.level()) h.set_level(level);
  level_ = h.level();
  show_coarse(h.mesh());
}

void Session::show_coarse(RawMesh mesh) {
  shown_at_ = std::chrono::steady_clock::now();  // its bake waits until it stays put
  coarse_ = std::move(mesh);
  coarse_volume_ = signed_volume(coarse_);
  bake_.reset();
  nesting_.reset();
  inspection_.reset();
  // The jobs of the hull left behind would only make what nobody shows.
  if (bake_job_.running() && bake_level_ != view_key()) bake_job_.cancel();
  if (nesting_job_.running() && nesting_level_ != view_key()) nesting_job_.cancel();
  if (inspect_job_.running() && inspection_key_ != view_key()) inspect_job_.cancel();
  if (bake_cancelled_) bake_failed_level_ = 1 << 30, bake_cancelled_ = false;
  upload_coarse();
}

RawMesh Session::mesh_at_level(int level) {
  ProgressiveHull& h = prep_->hull;
  level = std::max(h.min_level(), std::min(h.max_level(), level));
  if (level == h.level()) return h.mesh();
  const int back = h.level();
  h.set_level(level);
  RawMesh m = h.mesh();
  h.set_level(back);
  return m;
}

ExternalHull load_external_hull(const std::string& path, std::size_t original_faces, double original_volume) {
  ExternalHull e;
  e.path = path;
  e.name = std::filesystem::path(path).filename().string();
  LoadOptions lo;
  lo.require_closed = true;  // open, non-manifold, inconsistently oriented: an InputError
  lo.decode_textures = false;
  LoadedMesh m;
  try {
    m = load_mesh(path, lo);
  } catch (const std::exception& ex) {
    throw InputError(path + ": " + ex.what());
  }
  if (m.mesh.face_count() == 0) throw InputError(path + ": no faces");
  if (m.report.flipped)
    throw InputError(path + ": inside out (its faces turn clockwise seen from outside: its volume is negative)");
  e.mesh = std::move(m.mesh);
  e.volume = signed_volume(e.mesh);
  e.outer = e.volume >= original_volume;
  if (original_faces > 0 && e.mesh.face_count() >= 10 * original_faces) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "%.0fx the original's faces", static_cast<double>(e.mesh.face_count()) / original_faces);
    e.note = buf;
  }
  return e;
}

void Session::add_external_hull(ExternalHull hull) {
  externals_.push_back(std::move(hull));
  external_error_.clear();
  if (ready()) select_external(static_cast<int>(externals_.size()) - 1);
}

void Session::open_external_hull(const std::string& path) {
  if (external_job_.running()) {
    external_error_ = "a hull is still loading; open " + path + " once it is there";
    return;
  }
  external_error_.clear();
  const std::size_t faces = original_faces_;
  const double volume = ready() ? original_volume_ : 0.0;
  external_job_.start([path, faces, volume](const CancelFlag& cancel, JobProgress& progress) {
    progress.set(0.0, "loading " + path);
    ExternalHull e = load_external_hull(path, faces, volume);
    throw_if_cancelled(&cancel);
    return e;
  });
}

void Session::select_external(int index) {
  if (!ready() || index < 0 || index >= static_cast<int>(externals_.size())) return;
  if (index == external_) return;
  external_ = index;
  show_coarse(externals_[static_cast<std::size_t>(index)].mesh);
  request_nesting_check();  // an external hull is checked as soon as it is shown
}

void Session::set_external_outer(bool outer) {
  if (external_ < 0) return;
  ExternalHull& e = externals_[static_cast<std::size_t>(external_)];
  if (e.outer == outer) return;
  e.outer = outer;
  nesting_.reset();
  inspection_.reset();
  nesting_level_ = inspection_key_ = 1 << 30;
  nesting_job_.cancel();
  inspect_job_.cancel();
}

void Session::request_inspection() {
  if (!ready() || showing_original() || inspection() != nullptr || inspect_job_.running()) return;
  inspection_.reset();
  inspection_key_ = view_key();
  auto coarse = std::make_shared<RawMesh>(coarse_);
  const RawMesh* original = &prep_->original;
  const bool outer = !current_inner();
  inspect_job_.start([coarse, original, outer](const CancelFlag& cancel, JobProgress& progress) {
    progress.set(0.0, "inspecting the nesting");
    return inspect_hull(*original, *coarse, outer, &cancel, &progress);
  });
}

void Session::upload_coarse() {
  const BakeResult* b = use_normal_map ? bake() : nullptr;
  set_scene_coarse(scene_, coarse_, b);
}

void Session::cancel_bake() {
  if (bake_job_.running()) bake_job_.cancel();
}

void Session::request_bake(bool again) {
  if (again && bake_failed_level_ == view_key()) bake_failed_level_ = 1 << 30, bake_cancelled_ = false;
  // A finished bake not yet collected by poll() still owns the job: wait for poll().
  if (!ready() || bake() != nullptr || bake_job_.running() || bake_failed_level_ == view_key()) return;
  // The atlas grows with the faces (512 texels each by default): the original's or a fine
  // level's would take gigabytes. Such levels are not baked: the one limit the commands apply.
  const RawMesh& orig = prep_->original;
  const bool color = orig.has_colors() || (orig.has_texcoords() && !prep_->texture.pixels.empty());
  const std::string refusal =
      bake_size_refusal(coarse_.face_count(), options_.bake_texels, kAutoGutter, color, orig.face_count());
  if (!refusal.empty()) {
    bake_failed_level_ = view_key();
    bake_cancelled_ = false;
    set_status("not baked: " + refusal + "; bake a coarser level");
    return;
  }
  bake_level_ = view_key();
  // The worker bakes a copy of the coarse mesh: the slider may move meanwhile (the bake is then
  // cancelled and its result dropped by poll()).
  auto coarse = std::make_shared<RawMesh>(coarse_);
  const RawMesh* original = &prep_->original;
  const ImageRGBA8* texture = &prep_->texture;
  const int texels = options_.bake_texels;
  const CacheOptions co = cache_options_;
  std::atomic<bool>* hit = &bake_hit_;
  bake_job_.start([coarse, original, texture, texels, co, hit](const CancelFlag& cancel, JobProgress& progress) {
    lower_this_threads_priority();
    progress.set(0.0, "baking the maps (paper 4)");
    BakeOptions bo;
    bo.texels_per_face = texels;
    use_texture(*texture, &bo);
    bo.cancel = &cancel;  // stops between its stages and chunks of the sampling
    bo.progress = [&progress](double f) { progress.set(f); };
    PreprocessCache cache(co);
    bool from_cache = false;
    BakeResult r = bake_maps_cached(cache, *original, *coarse, bo, &from_cache);
    *hit = from_cache;
    progress.set(1.0);
    return r;
  });
}

}  // namespace silclip
