// silclip — the desktop application's model: one loaded mesh and everything the panels show of
// it, built in the background so the window never freezes.
//
// Stages, each on a worker thread: load (and close holes), the progressive hull sequence (inner
// and outer, paper §3), the anchored-cone forest of the original (§5). Then, on the main thread
// with the GL context current, poll() creates the scene. Later work is lazy: the bake of the
// current hull level (§4) runs on a worker when a panel asks for it (request_bake), and moving the
// hull slider (set_level) re-uploads only the coarse mesh.
//
// Threads: the workers touch only their own result until they publish it under the mutex;
// everything else (scene, level, bake in use) is main-thread state.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "bake/bake_maps.h"
#include "io/image_io.h"
#include "hull/nesting_check.h"
#include "hull/progressive_hull.h"
#include "mesh/raw_mesh.h"
#include "render/silhouette_clipping.h"

namespace silclip {

struct SessionOptions {
  std::string model = "builtin:knot";
  bool close_holes = false;
  bool split_vertices = false;    // give each fan at a non-manifold vertex its own copy (cow.obj)
  std::string texture;            // the colour map's image instead of the one the model names
  std::size_t faces = 500;        // the hull level shown first (outer)
  std::size_t coarsest = 200;     // the hull sequences are built down to this many faces
  int bake_texels = 512;          // texels per face of the atlas
  double edge_cost = ForestBuildOptions{}.k_e;  // the forest build's k_e, a node's test costing k_a = 4
};

class Session {
 public:
  enum class Stage { Loading, Hull, Forest, Scene, Ready, Failed };

  // Loads the model (throws InputError: missing file, garbage, an open mesh without
  // close_holes). start() then begins the background stages: call it once nothing else can
  // fail (the window is open).
  explicit Session(SessionOptions options);
  void start();
  // Stops the hull and forest builds within a step (core/cancellation.h): the stage becomes
  // Failed, the status "cancelled". For a session being replaced; a bake or a nesting check
  // already running still ends on its own (seconds).
  void cancel() { cancel_ = true; }
  // Frees the GL objects (context current); the destructor touches no GL.
  void release_gl();
  // True while the worker builds hulls or forest: leaving now means waiting for it.
  bool busy() const { return worker_.joinable() && stage() != Stage::Scene && stage() != Stage::Ready && stage() != Stage::Failed; }
  // busy(), or a bake or a nesting check running: freeing the session now would wait for it.
  bool any_work_pending() const { return busy() || bake_pending() || nesting_pending(); }
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Main thread, once a frame, GL context current: takes finished background work.
  void poll();

  Stage stage() const { return stage_.load(); }
  bool ready() const { return stage() == Stage::Ready; }
  // What is happening ("building the outer hull…") or the error when Failed.
  std::string status() const;
  const SessionOptions& options() const { return options_; }

  // --- after ready() ---
  const RawMesh& original() const { return prep_->original; }
  std::size_t original_faces() const { return original_faces_; }  // known from the constructor on
  ProgressiveHull& hull() { return prep_->hull; }
  const ProgressiveHull& hull() const { return prep_->hull; }
  int level() const { return level_; }
  // Moves the hull to `level` (clamped to the sequence) and re-uploads the coarse mesh; the
  // bake of the old level is dropped.
  void set_level(int level);
  const RawMesh& coarse() const { return coarse_; }
  double original_volume() const { return original_volume_; }
  double coarse_volume() const { return coarse_volume_; }
  SilhouetteClippingScene& scene() { return scene_; }
  const SilhouetteClippingScene& scene() const { return scene_; }

  // The bake of the current level: null until it is done. request_bake starts it (once per
  // level); use_normal_map draws the coarse hull with it once it is there.
  const BakeResult* bake() const { return bake_level_ == level_ && bake_ ? bake_.get() : nullptr; }
  void request_bake();
  bool bake_running() const { return bake_thread_.joinable() && !bake_done_.load(); }
  // Running, or done and not yet taken by poll().
  bool bake_pending() const { return bake_thread_.joinable(); }
  // The current level's bake threw, or would be too large: request_bake does nothing for it.
  bool bake_failed() const { return bake_failed_level_ == level_; }
  // Draw the coarse hull with the bake's normal map once there is one (paper 4).
  bool use_normal_map = true;
  void set_use_normal_map(bool on) {
    use_normal_map = on;
    if (ready()) upload_coarse();
  }

  // The independent nesting check (hull/nesting_check.h) of the current level against the
  // original — outer levels must enclose it, inner levels be enclosed — on a worker thread.
  // null until it is done for the current level.
  void request_nesting_check();
  bool nesting_pending() const { return nesting_thread_.joinable(); }
  const NestingReport* nesting() const { return nesting_level_ == level_ && nesting_ ? nesting_.get() : nullptr; }
  double nesting_s = 0;

  // Seconds each stage took (0 until it ran).
  double load_s = 0, hull_s = 0, forest_s = 0, scene_s = 0, bake_s = 0;
  std::string model_name;  // the model as given

 private:
  struct Prepared {
    RawMesh original;
    ImageRGBA8 texture;  // the model's base-colour texture (bake_inputs.h), maybe empty
    ProgressiveHull hull;
    SceneForest forest;
  };
  void prepare();  // the worker's body
  void upload_coarse();

  SessionOptions options_;
  std::atomic<Stage> stage_{Stage::Loading};
  CancelFlag cancel_{false};
  std::size_t original_faces_ = 0;
  mutable std::mutex mutex_;
  std::string status_;  // under mutex_
  std::thread worker_;
  std::unique_ptr<Prepared> loaded_;  // the constructor's, handed to the worker
  std::unique_ptr<Prepared> prep_;    // written by the worker before stage_ becomes Scene

  bool scene_created_ = false;
  SilhouetteClippingScene scene_;
  int level_ = 0;
  RawMesh coarse_;
  double original_volume_ = 0, coarse_volume_ = 0;

  std::thread bake_thread_;
  std::atomic<bool> bake_done_{false};
  int bake_failed_level_ = 1 << 30;  // a level whose bake threw: not retried
  int bake_level_ = 1 << 30;       // the level the finished (or running) bake is of
  std::unique_ptr<BakeResult> bake_, bake_result_;  // in use; the worker's, taken by poll()

  std::thread nesting_thread_;
  std::atomic<bool> nesting_done_{false};
  int nesting_level_ = 1 << 30;
  std::unique_ptr<NestingReport> nesting_, nesting_result_;  // in use (of nesting_level_); the worker's
  double nesting_result_s_ = 0;                             // the worker's time, taken by poll()
};

}  // namespace silclip
