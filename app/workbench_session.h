// silclip — the desktop application's model: one loaded mesh and everything the panels show of
// it, built in the background so the window never freezes.
//
// Stages: load (and close holes) on the calling thread, through the preprocessing cache
// (io/cached_preprocessing.h); then three background jobs (background_job.h), started by the
// constructor and independent given the original, run at once — the outer hull sequence and
// the inner one (paper 3, ProgressiveHull::join makes them one sequence) and the anchored-cone
// forest of the original (5) — each with its own fraction done and its own Cancel, each read
// back from the cache when the model was prepared before. Meanwhile the window opens and
// start() uploads the original's buffers (and its texture), so it is drawn at once (draw(): the
// original whatever the mode, with picture_note() saying what is being built). poll(), on the
// main thread with the GL context current, completes the scene as soon as the outer sequence
// and the forest are there, at the hull level this model was last shown at (a "state" entry of
// the cache, by the original's content) unless faces were asked for: the first clipped frame
// does not wait for the inner sequence, which joins the slider's sequence when it comes (the
// level shown stays where it is). What a job that is cancelled or fails leaves:
//   * the outer sequence: nothing to clip with (the hull drawn must enclose the original), so
//     the other two are cancelled and the stage becomes Failed ("cancelled", or "the outer hull
//     sequence failed: ..."); the original stays drawn;
//   * the inner sequence: the slider covers the outer sequence only, hull_note() says why;
//   * the forest: ready() all the same, has_forest() false: the hull is drawn unclipped (every
//     mode that would extract a silhouette draws the coarse mode), hull_note() says why, and the
//     Forest, Stencil and Contours panels say there is no forest.
// Then the bake of the level shown (4) starts by itself
// in the background, whatever panel shows, and again each time the level shown has stayed put
// for kBakeDebounceS (a dragged slider starts no bake per frame); the hull is drawn with its
// normal and colour maps once it is done. The silhouette ladder (view-adaptive silhouette levels,
// silhouette/silhouette_levels.h) is a job of its own too, started once ready() and the
// Viewport's adaptive option is on; then each draw() takes its silhouette from the level
// LevelChooser picks for the camera. Other work is lazy, each a job of its own: the nesting
// check of the current level (request_nesting_check), the inspection (request_inspection).
// Moving the hull slider (set_level) re-uploads only the coarse mesh and cancels the jobs of the
// level it leaves. jobs() lists what runs, each with its fraction done, for the menu bar.
//
// Every job can be cancelled (cancel_job, cancel_build for the three of the preparation,
// cancel_bake, cancel_nesting_check, cancel for all of them): a build stops within a step of the
// hull or forest builder, the bake and the nesting
// check between chunks of their work (each lib call takes the job's CancelFlag); a result that
// comes anyway is dropped (background_job.h). Nothing here waits for a job: poll() collects the
// ones that have ended.
//
// Threads: a job's worker touches only its inputs (the original, a copy of the coarse level) and
// its result, which poll() takes; everything else (scene, level, bake in use) is main-thread state.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "background_job.h"
#include "workbench_inspect.h"
#include "bake/bake_maps.h"
#include "io/image_io.h"
#include "io/preprocess_cache.h"
#include "hull/nesting_check.h"
#include "hull/progressive_hull.h"
#include "mesh/raw_mesh.h"
#include "render/silhouette_clipping.h"
#include "silhouette/level_choice.h"
#include "silhouette/silhouette_levels.h"

namespace silclip {

// What a frame did with the view-adaptive silhouette levels (paper §8 made concrete by
// silhouette/silhouette_levels.h and level_choice.h): which ladder level gave the silhouette,
// against which hull, and why the original's silhouette was used when adaptive was asked for.
struct AdaptiveFrame {
  bool asked = false;          // adaptive is on
  bool applied = false;        // the silhouette came from the chooser's level (maybe capped)
  std::string reason;          // asked and not applied: why, in one line
  std::size_t level = 0;       // the ladder level drawn as the silhouette mesh (0: the original)
  std::size_t wanted = 0;      // the level the chooser asked for (> level when capped)
  bool capped = false;         // that level is coarser than the hull shown: capped at the hull's
  int hull_level = 0;          // the silhouette level's ProgressiveHull level (0: the original)
  std::size_t faces = 0;       // the silhouette mesh's faces
  std::size_t hull_faces = 0;  // the hull drawn (the level shown, with its bake)
  double error_px = 0;         // the silhouette level's deviation projected in pixels (a bound)
};

// A hull from a file (another simplifier, a cage tool, a hand edit), shown beside the built
// sequence: checked and inspected against the original like a built level.
struct ExternalHull {
  std::string path, name;  // as given; its file name
  RawMesh mesh;
  double volume = 0;
  bool outer = true;  // must enclose the original (else be enclosed by it); default: its volume is the larger
  std::string note;   // said beside it (a hull of 10x the original's faces, say)
};

// Loads and judges a hull file against the original: closed, manifold, consistently oriented,
// outward and not empty, else an InputError naming the file and why. Any thread.
ExternalHull load_external_hull(const std::string& path, std::size_t original_faces, double original_volume);

// A count as the session's messages and the panels write it: 69674 as "69,674".
std::string with_commas(std::size_t n);

struct SessionOptions {
  std::string model = "builtin:knot";
  bool close_holes = false;
  bool split_vertices = false;    // give each fan at a non-manifold vertex its own copy (cow.obj)
  std::string texture;            // the colour map's image instead of the one the model names
  std::size_t faces = 500;        // the hull level shown first (outer)
  std::size_t coarsest = 200;     // the hull sequences are built down to this many faces
  int bake_texels = 512;          // texels per face of the atlas
  double edge_cost = ForestBuildOptions{}.k_e;  // the forest build's k_e, a node's test costing k_a = 4
  bool faces_given = false;       // `faces` was asked for (--faces): it wins over the level remembered
  // The preprocessing cache (io/preprocess_cache.h): the mesh as loaded, both hull sequences, the
  // forest, the bakes and the silhouette levels read back when a model is opened again, and the
  // hull level last shown. false (the default here, so that a Session made by a test or a tool
  // touches no disk; silclip view turns it on, --no-cache leaves it off): nothing is read or
  // written, no level remembered. cache_folder "": default_cache_folder().
  bool cache = false;
  std::string cache_folder;
};

class Session {
 public:
  enum class Stage { Loading, Hull, Forest, Scene, Ready, Failed };

  // Loads the model (throws InputError: missing file, garbage, an open mesh without
  // close_holes) and begins the three jobs of the preparation (no GL: the window may open
  // meanwhile). start() then uploads the original (GL context current): call it once nothing
  // else can fail (the window is open); the scene is completed by the first poll() after both.
  explicit Session(SessionOptions options);
  void start();

  // --- the picture, from start() on ---
  // True once the original is uploaded (start()): draw() makes a picture.
  bool drawable() const { return scene_has_original(scene_); }
  // The viewport's frame: render_frame of the scene once ready(); before, the original alone
  // whatever the mode (FrameStats::original_only). Nothing (empty stats) before start().
  // GL context current, the target bound.
  FrameStats draw(RenderMode mode, const RenderCamera& camera);
  // The bounding sphere of the original (valid once drawable()): what the camera frames.
  const double* view_centre() const { return scene_.silhouette_mesh.centre; }
  double view_radius() const { return scene_.silhouette_mesh.radius; }
  // Said over the picture while it is the original alone: what is being built and how far
  // ("the original as loaded, 69,674 faces; building the progressive hulls: 37 %"); empty once
  // ready().
  std::string picture_note() const;
  // Cancels every job of the session (a model being replaced, the window closing): the build
  // stops within a step and the stage becomes Failed ("cancelled"); a bake or a nesting check
  // stops within a chunk of its work and is dropped. Returns at once.
  void cancel();
  // Frees the GL objects (context current); the destructor touches no GL.
  void release_gl();
  // True while a hull sequence or the forest is being built.
  bool busy() const { return outer_job_.running() || inner_job_.running() || forest_job_.running(); }
  // Any job started and not yet collected by poll().
  bool any_work_pending() const {
    return busy() || bake_pending() || nesting_pending() || inspection_pending() || external_loading() ||
           ladder_pending();
  }
  // Any job's worker still executing: freeing the session now would wait for it (one that has
  // ended is joined at once).
  bool any_work_running() const {
    return (outer_job_.running() && !outer_job_.finished()) || (inner_job_.running() && !inner_job_.finished()) ||
           (forest_job_.running() && !forest_job_.finished()) || (bake_job_.running() && !bake_job_.finished()) ||
           (nesting_job_.running() && !nesting_job_.finished()) ||
           (inspect_job_.running() && !inspect_job_.finished()) ||
           (external_job_.running() && !external_job_.finished()) ||
           (ladder_job_.running() && !ladder_job_.finished());
  }
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Main thread, once a frame, GL context current: takes the jobs that have ended.
  void poll();

  Stage stage() const { return stage_.load(); }
  bool ready() const { return stage() == Stage::Ready; }
  // What is happening ("building the outer hull…") or the error when Failed.
  std::string status() const;
  const SessionOptions& options() const { return options_; }

  // --- the preparation: the outer and inner hull sequences and the forest, at once ---
  // Its fraction done, never going back: the mean of the three jobs' own fractions (the hulls by
  // collapses done over collapses expected, the forest by its builder's, forest_builder.h), a
  // job counting 1 once it has ended; 1 once all three have.
  double build_fraction() const;
  // Each job's fraction (1 once it has ended, however).
  double outer_fraction() const { return outer_job_.running() ? outer_job_.fraction() : 1.0; }
  double inner_fraction() const { return inner_job_.running() ? inner_job_.fraction() : 1.0; }
  double forest_fraction() const { return forest_job_.running() ? forest_job_.fraction() : 1.0; }
  // Cancels the three (as the outer sequence's cancel does).
  void cancel_build() {
    outer_job_.cancel();
    inner_job_.cancel();
    forest_job_.cancel();
  }
  // The forest is in the scene: false before ready(), and after it when the forest job was
  // cancelled or failed (the hull drawn unclipped).
  bool has_forest() const { return ready() && forest_built_; }
  // The inner sequence is in hull(): false while it is built, and when it was cancelled or failed.
  bool has_inner() const { return inner_joined_; }
  // Why the scene lacks the forest or the inner sequence ("the forest was cancelled: the hull is
  // drawn unclipped"), one line each; empty when it lacks neither (or they are still built).
  std::string hull_note() const;

  // --- every job running, for the menu bar: what it does, its fraction done (< 0: not known,
  // the seconds so far say how long), and how to stop it ---
  enum class JobKind { OuterHull, InnerHull, Forest, Bake, NestingCheck, Inspection, ExternalHull, Ladder };
  struct JobInfo {
    JobKind kind;
    std::string what;
    double fraction = -1;
    double elapsed_s = 0;
  };
  std::vector<JobInfo> jobs() const;
  void cancel_job(JobKind kind);

  // --- external hulls (a file each), beside the built sequence ---
  // Adds a hull loaded beforehand (load_external_hull: the command line's, checked before any
  // window) or loads one in the background (File > Open a hull: a file that does not load is
  // said in the Hull panel, external_error()).
  void add_external_hull(ExternalHull hull);
  void open_external_hull(const std::string& path);
  bool external_loading() const { return external_job_.running(); }
  const std::string& external_error() const { return external_error_; }
  const std::vector<ExternalHull>& externals() const { return externals_; }
  // The external hull shown instead of a level (-1: a level of the sequence).
  int external() const { return external_; }
  void select_external(int index);
  // Says whether the external hull shown must enclose the original or be enclosed by it.
  void set_external_outer(bool outer);
  // The hull shown: what the checks and the inspection are of (a level, or an external hull).
  int view_key() const { return external_ >= 0 ? kExternalKey + external_ : level_; }
  bool showing_original() const { return external_ < 0 && level_ == 0; }
  bool current_inner() const { return external_ >= 0 ? !externals_[static_cast<std::size_t>(external_)].outer : level_ < 0; }
  // A level of the sequence as a mesh (the current level stays where it is).
  RawMesh mesh_at_level(int level);

  // --- the inspection of the hull shown (workbench_inspect.h), a job like the check ---
  void request_inspection();
  const HullInspection* inspection() const {
    return inspection_key_ == view_key() && inspection_ ? inspection_.get() : nullptr;
  }
  bool inspection_pending() const { return inspect_job_.running(); }
  double inspection_fraction() const { return inspect_job_.fraction(); }
  std::string inspection_phase() const { return inspect_job_.phase(); }
  void cancel_inspection() { inspect_job_.cancel(); }
  double inspection_s = 0;

  // --- after ready() ---
  const RawMesh& original() const { return prep_->original; }
  std::size_t original_faces() const { return original_faces_; }  // known from the constructor on
  ProgressiveHull& hull() { return prep_->hull; }
  const ProgressiveHull& hull() const { return prep_->hull; }
  int level() const { return level_; }
  // Moves the hull to `level` (clamped to the sequence) and re-uploads the coarse mesh; the
  // bake of the old level is dropped, and its bake or nesting check, if running, cancelled. A
  // level beyond the sequence is said by level_note().
  void set_level(int level);
  // Why the level shown is not the one asked for, when it is not: "--faces 100: the outer
  // sequence ends at 236 faces (level 34,720): the builder found no further collapse that keeps
  // it nested", or a level asked beyond either end of the sequence. Empty otherwise.
  const std::string& level_note() const { return level_note_; }
  const RawMesh& coarse() const { return coarse_; }
  double original_volume() const { return original_volume_; }
  double coarse_volume() const { return coarse_volume_; }
  SilhouetteClippingScene& scene() { return scene_; }
  const SilhouetteClippingScene& scene() const { return scene_; }

  // The bake of the current level: null until it is done. poll() starts it by itself once the
  // hull shown has stayed put for kBakeDebounceS (at once after the build); request_bake starts
  // it now (once per level; `again`: also after a cancelled or failed one); use_normal_map draws
  // the coarse hull with its maps once it is there. The bake's worker runs at a lower priority
  // (nice 19, its loop's threads too): while the window is idle it has the cores, and an
  // interactive frame keeps its time.
  const BakeResult* bake() const { return bake_level_ == view_key() && bake_ ? bake_.get() : nullptr; }
  void request_bake(bool again = false);
  bool bake_running() const { return bake_job_.running() && !bake_job_.finished(); }
  // Running, ended and not yet taken by poll(), or about to start by itself (bake_scheduled).
  bool bake_pending() const { return bake_job_.running() || bake_scheduled(); }
  // poll() will start the current level's bake once the debounce has passed.
  bool bake_scheduled() const;
  static constexpr double kBakeDebounceS = 0.3;
  // The current level's bake threw, was cancelled, or would be too large: request_bake does
  // nothing for it (status() says why).
  bool bake_failed() const { return bake_failed_level_ == view_key(); }
  bool bake_cancelled() const { return bake_failed() && bake_cancelled_; }
  // Stops the running bake: its result is dropped and the level is not baked again until asked.
  void cancel_bake();
  double bake_elapsed_s() const { return bake_job_.elapsed_s(); }
  // Draw the coarse hull with the bake's normal map (and its colour map, when the original has
  // a texture or colours) once there is one (paper 4).
  bool use_normal_map = true;
  void set_use_normal_map(bool on) {
    use_normal_map = on;
    if (ready()) upload_coarse();
  }

  // The independent nesting check (hull/nesting_check.h) of the current level against the
  // original — outer levels must enclose it, inner levels be enclosed — as a job.
  // null until it is done for the current level.
  void request_nesting_check();
  bool nesting_pending() const { return nesting_job_.running(); }
  const NestingReport* nesting() const { return nesting_level_ == view_key() && nesting_ ? nesting_.get() : nullptr; }
  // Stops the running check (its report is dropped; the panel offers it again).
  void cancel_nesting_check() { nesting_job_.cancel(); }
  double nesting_elapsed_s() const { return nesting_job_.elapsed_s(); }
  double nesting_s = 0;

  // --- view-adaptive silhouette levels ---
  // Once ready() and adaptive is asked for (set_adaptive(true, ...), before or after), the
  // ladder (build_silhouette_ladder: the original, then outer levels of the sequence each with
  // at most half the previous one's faces, down to about the hull level shown, each with its
  // deviation bound and forest) is built by a job of its own at nice 19, after the first
  // clipped frame's scene is up: nothing waits for it, and a model never viewed adaptively
  // costs nothing. Cancelled with the model (cancel()) or by its Cancel button;
  // set_adaptive(true, ...) starts it again after a cancel.
  const SilhouetteLadder* ladder() const { return ladder_.get(); }
  bool ladder_pending() const { return ladder_job_.running(); }
  double ladder_fraction() const { return ladder_job_.fraction(); }
  double ladder_s = 0;  // seconds the ladder took (0 until built)
  void cancel_ladder() { ladder_job_.cancel(); }
  // Why there is no ladder once its job has ended without one ("cancelled", "failed: ..."); "".
  const std::string& ladder_error() const { return ladder_error_; }
  // The Viewport panel's options, applied by every draw(): with `on`, the silhouette of the
  // clipped, stencil and contours modes comes from the ladder level LevelChooser picks for the
  // camera at `tau_px` (0.1 to 8; another value is clamped), capped at the hull level shown.
  void set_adaptive(bool on, double tau_px);
  bool adaptive() const { return adaptive_; }
  double tau_px() const { return chooser_.tau_px(); }
  // The levels draw() would use for this camera, advancing the chooser's hysteresis as a drawn
  // frame does (draw() calls it; the GL tests call it alone).
  AdaptiveFrame choose_levels(RenderMode mode, const RenderCamera& camera);
  // What the last draw() did (in a scene, the model's own instance: the one at offset 0).
  const AdaptiveFrame& adaptive_frame() const { return adaptive_frame_; }

  // --- a scene of translated copies (the Viewport's scene option) ---
  // n >= 2: draw() draws n instances of the model in the clipped, clipped-aa, coarse, original
  // and contours modes (stencil mode draws the model alone: one stencil holds one instance's
  // winding numbers), the first where the model is and the others receding behind it
  // (scene_offsets), far to near in painter's order (FrameOptions::clear_colour = false), each
  // with the silhouette level its own LevelChooser picks when adaptive is on (its own
  // hysteresis). The frame's stats are the instances' sums; clipped-aa is composited over the
  // window's background, opaque. 0 (or 1): the model alone. Clamped to kMaxSceneInstances.
  void set_scene_instances(int n);
  int scene_instances() const { return static_cast<int>(scene_offsets_.size()); }
  static constexpr int kMaxSceneInstances = 256;
  // Where instance k is: the model translated by offsets[k] (offsets[0] = 0). Instance k >= 1 at
  // d = 3 R · 100^(k / (n - 1)) from an eye 3 R in front of the model on +Z (the default view's
  // distance), so from 1 to 100 times the model's distance, on a golden-angle spiral about the Z
  // axis seen from 0.34 rad (the nearest) to 0.14 rad (the farthest) off the axis from the front
  // at 9 R (where the Viewport puts the camera when the scene is turned on): off the model's disc
  // there and within a 40 degree view.
  static std::vector<glm::dvec3> scene_offsets(int n, double radius);
  // Per instance, what the last scene draw did (empty when the model was drawn alone).
  const std::vector<AdaptiveFrame>& scene_frames() const { return scene_frames_; }

  // Where the preparation's time went, one line: "load 0.05 s; outer hulls 0.4 s, ...", each
  // part read from the cache saying so ("outer hulls from the cache 0.3 s").
  std::string preparation_summary() const;
  // What came from the cache, one line once the jobs have ended: "the mesh, both hull sequences
  // and the forest from the cache, 0.41 s", "built and stored in the cache for the next open",
  // "the cache is off (--no-cache)"; a notice of the cache's (an entry found corrupt) after it.
  std::string cache_summary() const;
  // Each part came from the cache (false: built, or still being built).
  bool mesh_from_cache = false;
  bool outer_from_cache() const { return outer_hit_.load(); }
  bool inner_from_cache() const { return inner_hit_.load(); }
  bool forest_from_cache() const { return forest_hit_.load(); }
  bool bake_from_cache = false;  // the bake in use
  bool ladder_from_cache = false;
  // The hull level this model was last shown at (by the content of the original: a model opened
  // again from any path), restored at the first clipped frame unless faces were asked for;
  // 0 (the original) is a level too. restored_level(): whether one was.
  bool restored_level() const { return level_restored_; }
  // content_key of the original (io/cached_preprocessing.h).
  const std::string& content() const { return content_key_; }

  // Seconds each stage took (0 until it ran): hull_s the longer of the two sequences (they run at
  // once), culling_s the frustum culling's face hierarchy (inside forest_s), prepare_s from the
  // three jobs' start until the last of them ended (their wall time together).
  double load_s = 0, hull_s = 0, forest_s = 0, scene_s = 0, bake_s = 0;
  double outer_s = 0, inner_s = 0, culling_s = 0, prepare_s = 0;
  // CPU seconds over prepare_s, the whole process's (every thread, the window's drawing too): far
  // below twice prepare_s on two cores, the machine was shared meanwhile. window_s: from the
  // load's end to start() (the window and its GL context), while the jobs already run.
  double prepare_cpu_s = 0, window_s = 0;
  // Seconds from the constructor (the load included) to the first frame draw() made with the
  // original's silhouette clipping the hull; < 0 until one was drawn.
  double first_clipped_s = -1;
  std::string model_name;  // the model as given

 private:
  struct Prepared {
    RawMesh original;
    ImageRGBA8 texture;  // the model's base-colour texture (bake_inputs.h), maybe empty
    ProgressiveHull hull;  // the outer sequence, joined with the inner one once it is there
  };
  // The three jobs' work, each on its own thread, reading only the original.
  ProgressiveHull build_sequence(bool inner, const CancelFlag& cancel, JobProgress& progress);
  SceneForest build_forest(const CancelFlag& cancel, JobProgress& progress);
  void poll_preparation();
  void complete_scene();
  void join_inner();
  void upload_coarse();
  void show_coarse(RawMesh mesh);
  // The note of a hull asked for `faces` faces and shown at the current level.
  void note_level_for_faces(std::size_t faces);  // the hull shown changed: drop what was of the old one
  void set_status(const std::string& s);
  void start_ladder();
  AdaptiveFrame choose_with(LevelChooser& chooser, RenderMode mode, const RenderCamera& camera);
  FrameStats draw_scene(RenderMode mode, const RenderCamera& camera);

  SessionOptions options_;
  std::atomic<Stage> stage_{Stage::Loading};
  std::size_t original_faces_ = 0;
  mutable std::mutex mutex_;
  std::string status_;  // under mutex_
  std::unique_ptr<Prepared> prep_;  // the original from the constructor on; the hull once ready()
  bool started_ = false;
  std::chrono::steady_clock::time_point opened_at_{};
  // The jobs' results, taken by poll() and held until the scene (or the join) takes them.
  std::unique_ptr<ProgressiveHull> outer_, inner_;
  std::unique_ptr<SceneForest> forest_;
  bool outer_ended_ = false, inner_ended_ = false, forest_ended_ = false;
  bool forest_built_ = false, inner_joined_ = false;
  std::atomic<double> culling_worker_s_{0};  // written by the forest's job
  double jobs_started_cpu_s_ = 0;
  CacheOptions cache_options_;  // each job opens its own PreprocessCache with these
  std::string content_key_;
  std::atomic<bool> outer_hit_{false}, inner_hit_{false}, forest_hit_{false}, bake_hit_{false}, ladder_hit_{false};
  mutable std::mutex notice_mutex_;
  std::vector<std::string> cache_notices_;  // under notice_mutex_
  // The hull level remembered per model (a "state" entry of the cache): read in the constructor,
  // restored by complete_scene (an inner level once the inner sequence joins), written once a
  // level has stayed put for kBakeDebounceS.
  bool have_remembered_ = false, level_restored_ = false, restore_inner_pending_ = false;
  int remembered_level_ = 0, stored_level_ = 1 << 30;
  int first_level_ = 0;  // the level the scene started at
  CacheKey level_state_key() const;
  void store_level();
  std::string inner_missing_, forest_missing_;  // why (hull_note)

  bool scene_created_ = false;
  SilhouetteClippingScene scene_;
  int level_ = 0;
  RawMesh coarse_;
  double original_volume_ = 0, coarse_volume_ = 0;

  std::chrono::steady_clock::time_point shown_at_{};  // when the hull shown last changed
  bool cancelled_ = false;           // cancel(): nothing more starts by itself
  std::string level_note_;
  int bake_failed_level_ = 1 << 30;  // a level whose bake threw or was cancelled: not retried
  bool bake_cancelled_ = false;      // ... and it was cancelled (a later visit bakes it again)
  int bake_level_ = 1 << 30;         // the level the finished (or running) bake is of
  std::unique_ptr<BakeResult> bake_;  // in use

  static constexpr int kExternalKey = 1 << 28;  // view_key() of external hull 0
  std::vector<ExternalHull> externals_;
  int external_ = -1;
  std::string external_error_;
  int inspection_key_ = 1 << 30;
  std::unique_ptr<HullInspection> inspection_;

  int nesting_level_ = 1 << 30;
  std::unique_ptr<NestingReport> nesting_;  // in use (of nesting_level_)

  std::shared_ptr<ProgressiveHull> ladder_hull_;  // handed to the ladder job
  std::unique_ptr<SilhouetteLadder> ladder_;
  std::vector<double> ladder_deviations_;
  std::string ladder_error_;
  bool adaptive_ = false;
  LevelChooser chooser_{0.5, 4.0, 0.2};
  AdaptiveFrame adaptive_frame_;
  std::vector<glm::dvec3> scene_offsets_;     // empty: the model alone
  double scene_radius_ = 0;                   // the radius they were laid out for
  std::vector<LevelChooser> scene_choosers_;  // one per instance
  std::vector<AdaptiveFrame> scene_frames_;

  // Last: destroyed (cancelled and joined) before the state their workers read.
  BackgroundJob<ProgressiveHull> outer_job_, inner_job_;
  BackgroundJob<SceneForest> forest_job_;
  BackgroundJob<BakeResult> bake_job_;
  BackgroundJob<NestingReport> nesting_job_;
  BackgroundJob<HullInspection> inspect_job_;
  BackgroundJob<ExternalHull> external_job_;
  BackgroundJob<SilhouetteLadder> ladder_job_;
};

}  // namespace silclip
