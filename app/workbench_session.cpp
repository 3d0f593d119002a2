#include "workbench_session.h"

#include <chrono>
#include <cstdio>
#include <exception>

#include "bake_inputs.h"
#include "commands.h"
#include "core/input_error.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_measures.h"

namespace silclip {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Session::Session(SessionOptions options) : options_(std::move(options)) {
  model_name = options_.model;
  // Loading is quick and its errors are the user's (a missing file, an open mesh): it runs
  // here, so they surface as InputError before any window opens. The rest runs on the worker.
  const auto t0 = std::chrono::steady_clock::now();
  auto prep = std::make_unique<Prepared>();
  LoadOptions lo;
  lo.close_holes = options_.close_holes;
  lo.split_vertices = options_.split_vertices;
  lo.require_closed = true;
  prep->original = load_mesh(options_.model, lo).mesh;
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
  load_s = seconds_since(t0);
  loaded_ = std::move(prep);
  stage_ = Stage::Hull;
  status_ = "building the progressive hulls";
}

void Session::start() {
  if (!worker_.joinable() && loaded_) worker_ = std::thread([this] { prepare(); });
}

void Session::release_gl() {
  if (bake_thread_.joinable()) bake_thread_.join();
  if (nesting_thread_.joinable()) nesting_thread_.join();
  if (scene_created_) destroy_scene(scene_);
  scene_created_ = false;
}

Session::~Session() {
  if (worker_.joinable()) worker_.join();
  if (bake_thread_.joinable()) bake_thread_.join();
  if (nesting_thread_.joinable()) nesting_thread_.join();
}

std::string Session::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

void Session::prepare() {
  auto set_status = [&](const std::string& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    status_ = s;
  };
  try {
    std::unique_ptr<Prepared> prep = std::move(loaded_);
    auto t0 = std::chrono::steady_clock::now();
    char buf[160];
    std::snprintf(buf, sizeof buf, "building the progressive hulls of %zu faces down to %zu (paper 3)",
                  prep->original.face_count(), options_.coarsest);
    set_status(buf);
    t0 = std::chrono::steady_clock::now();
    HullOptions ho;
    ho.target_faces = options_.coarsest;
    ho.outer = ho.inner = true;
    ho.cancel = &cancel_;
    prep->hull = ProgressiveHull::build(prep->original, ho);
    hull_s = seconds_since(t0);

    stage_ = Stage::Forest;
    set_status("building the anchored-cone forest (paper 5)");
    t0 = std::chrono::steady_clock::now();
    ForestBuildOptions fo;
    fo.k_e = options_.edge_cost;
    fo.cancel = &cancel_;
    prep->forest = build_scene_forest(prep->original, fo);
    forest_s = seconds_since(t0);

    prep_ = std::move(prep);
    set_status("uploading");
    stage_ = Stage::Scene;  // poll() takes it from here
  } catch (const Cancelled&) {
    set_status("cancelled");
    stage_ = Stage::Failed;
  } catch (const std::exception& e) {
    set_status(e.what());
    stage_ = Stage::Failed;
  }
}

void Session::poll() {
  if (stage() == Stage::Scene && !scene_created_) {
    if (worker_.joinable()) worker_.join();
    const auto t0 = std::chrono::steady_clock::now();
    original_volume_ = signed_volume(prep_->original);
    prep_->hull.set_level(prep_->hull.level_for_faces(options_.faces, false));
    level_ = prep_->hull.level();
    coarse_ = prep_->hull.mesh();
    coarse_volume_ = signed_volume(coarse_);
    create_scene(scene_, prep_->original, std::move(prep_->forest), coarse_);
    scene_created_ = true;
    scene_s = seconds_since(t0);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      status_ = "ready";
    }
    stage_ = Stage::Ready;
  }
  if (nesting_thread_.joinable() && nesting_done_.load()) {
    nesting_thread_.join();
    if (nesting_result_ && nesting_level_ == level_) {
      nesting_ = std::move(nesting_result_);
      nesting_s = nesting_result_s_;
    } else {
      nesting_.reset();
    }
    nesting_result_.reset();
  }
  if (bake_thread_.joinable() && bake_done_.load()) {
    bake_thread_.join();
    if (bake_result_ && bake_level_ == level_) {
      bake_ = std::move(bake_result_);
      upload_coarse();
    } else if (!bake_result_) {
      bake_failed_level_ = bake_level_;
    }
    bake_result_.reset();
  }
}

void Session::request_nesting_check() {
  if (!ready() || nesting() != nullptr || nesting_thread_.joinable()) return;
  nesting_.reset();  // another level's report must never pass for this one's
  nesting_done_ = false;
  nesting_level_ = level_;
  auto coarse = std::make_shared<RawMesh>(coarse_);
  const RawMesh* original = &prep_->original;
  const bool inner = level_ < 0;
  nesting_thread_ = std::thread([this, coarse, original, inner] {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      nesting_result_ = std::make_unique<NestingReport>(inner ? check_enclosure(*original, *coarse)
                                                              : check_enclosure(*coarse, *original));
      nesting_result_s_ = seconds_since(t0);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      status_ = std::string("nesting check failed: ") + e.what();
    }
    nesting_done_ = true;
  });
}

void Session::set_level(int level) {
  if (!ready()) return;
  ProgressiveHull& h = prep_->hull;
  level = std::max(h.min_level(), std::min(h.max_level(), level));
  if (level == level_) return;
  h.set_level(level);
  level_ = h.level();
  coarse_ = h.mesh();
  coarse_volume_ = signed_volume(coarse_);
  bake_.reset();
  nesting_.reset();
  upload_coarse();
}

void Session::upload_coarse() {
  const BakeResult* b = use_normal_map ? bake() : nullptr;
  set_scene_coarse(scene_, coarse_, b);
}

void Session::request_bake() {
  // A finished bake not yet collected by poll() still owns the thread: wait for poll().
  if (!ready() || bake() != nullptr || bake_thread_.joinable() || bake_failed_level_ == level_) return;
  // The atlas grows with the faces (512 texels each by default): the original's or a fine
  // level's would take gigabytes. Such levels are not baked.
  const double atlas_texels = static_cast<double>(coarse_.face_count()) * options_.bake_texels;
  if (atlas_texels > 32.0 * 1024 * 1024) {
    bake_failed_level_ = level_;
    std::lock_guard<std::mutex> lock(mutex_);
    status_ = "not baked: " + std::to_string(coarse_.face_count()) + " faces would make a " +
              std::to_string(static_cast<long long>(atlas_texels / 1e6)) + "-megatexel atlas; bake a coarser level";
    return;
  }
  bake_done_ = false;
  bake_level_ = level_;
  // The worker bakes a copy of the coarse mesh: the slider may move meanwhile (its result is
  // then dropped by poll()).
  auto coarse = std::make_shared<RawMesh>(coarse_);
  const RawMesh* original = &prep_->original;
  const ImageRGBA8* texture = &prep_->texture;
  const int texels = options_.bake_texels;
  bake_thread_ = std::thread([this, coarse, original, texture, texels] {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      BakeOptions bo;
      bo.texels_per_face = texels;
      use_texture(*texture, &bo);
      bake_result_ = std::make_unique<BakeResult>(bake_maps(*original, *coarse, bo));
      bake_s = seconds_since(t0);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      status_ = std::string("bake failed: ") + e.what();
    }
    bake_done_ = true;  // poll() joins, and marks the level failed when there is no result
  });
}

}  // namespace silclip
