// The desktop application's model (app/workbench_session.h) and its background jobs, driven as
// the workbench drives them: poll() once a frame on the thread with the GL context. A model
// replaced (Session::cancel, what File > Open and the window's close do) has every job
// cancelled — the build, a bake, a nesting check — and none of them keeps it waiting; a job
// cancelled on its own (the panels' Cancel buttons) is dropped and offered again. Run by ctest
// through xvfb-run with the other GL tests.
#include "workbench_session.h"

#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <set>
#include <thread>

#include "cli_args.h"
#include "core/input_error.h"
#include "gl_test_context.h"
#include "mesh/load_mesh.h"
#include "render/offscreen_target.h"
#include "test_support.h"

namespace silclip {
// What the executable's main.cpp defines for the commands; the Session's notices are not tested.
void defer_notice(const std::string&) {}
LoadedMesh load_closed_model(const CliArgs&) { throw InputError("not in this test"); }
LoadedMesh load_closed_model(const CliArgs&, const std::string&) { throw InputError("not in this test"); }
}  // namespace silclip

using namespace silclip;

namespace {

using Clock = std::chrono::steady_clock;

using GlContext = silclip_test::GlTestContext;

// Polls `s` as the window does (every 5 ms) until `done` or `limit_s`; the seconds it took.
double poll_until(Session& s, const std::function<bool()>& done, double limit_s) {
  const auto t0 = Clock::now();
  for (;;) {
    s.poll();
    const double t = std::chrono::duration<double>(Clock::now() - t0).count();
    if (done() || t > limit_s) return t;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

SessionOptions options_for(const std::string& model, std::size_t faces, int texels) {
  SessionOptions o;
  o.model = model;
  o.faces = faces;
  o.bake_texels = texels;
  return o;
}

}  // namespace

TEST(WorkbenchSession, TheBuildReportsItsPhasesAndIsCancelledWithinAStep) {
  GlContext gl;
  ASSERT_TRUE(gl.ok);
  Session s(options_for("builtin:sphere?level=6", 500, 512));  // 81920 faces: seconds of hulls
  s.start();
  EXPECT_TRUE(s.busy());
  EXPECT_LT(s.build_fraction(), 0.5) << "just started";
  EXPECT_NE(s.status().find("progressive hulls"), std::string::npos) << s.status();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto t0 = Clock::now();
  s.cancel();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 0.01) << "cancel() does not wait";
  const double took = poll_until(s, [&] { return s.stage() == Session::Stage::Failed && !s.any_work_pending(); }, 10.0);
  EXPECT_EQ(s.stage(), Session::Stage::Failed);
  EXPECT_EQ(s.status(), "cancelled");
  EXPECT_LT(took, 2.0) << "the three within a step of their builders";
  EXPECT_FALSE(s.any_work_pending());
  s.release_gl();
}

TEST(WorkbenchSession, ReplacingAModelCancelsItsBakeAndNestingCheck) {
  GlContext gl;
  ASSERT_TRUE(gl.ok);
  // 2000 faces at 4096 texels each: an 8-megatexel bake, seconds of work.
  Session s(options_for("builtin:sphere?level=5", 2000, 4096));
  s.start();
  bool saw_forest = false;  // the forest's job, half done (seconds here)
  poll_until(s,
             [&] {
               if (s.busy() && s.status().find("forest") != std::string::npos && s.forest_fraction() >= 0.5)
                 saw_forest = true;
               return s.ready() || s.stage() == Session::Stage::Failed;
             },
             120.0);
  ASSERT_TRUE(s.ready()) << s.status();
  EXPECT_TRUE(saw_forest);
  poll_until(s, [&] { return !s.busy(); }, 60.0);  // the inner sequence may come after the scene
  EXPECT_DOUBLE_EQ(s.build_fraction(), 1.0);
  s.request_bake();
  s.request_nesting_check();
  EXPECT_TRUE(s.bake_pending());
  EXPECT_TRUE(s.nesting_pending());
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  s.cancel();  // what File > Open does to the model it replaces
  double bake_took = -1, check_took = -1;
  const auto t0 = Clock::now();
  const double took = poll_until(s,
                                 [&] {
                                   const double t = std::chrono::duration<double>(Clock::now() - t0).count();
                                   if (bake_took < 0 && !s.bake_pending()) bake_took = t;
                                   if (check_took < 0 && !s.nesting_pending()) check_took = t;
                                   return !s.any_work_pending();
                                 },
                                 60.0);
  std::printf("cancelled: the bake ended after %.3f s, the nesting check after %.3f s\n", bake_took, check_took);
  EXPECT_FALSE(s.any_work_pending());
  EXPECT_EQ(s.bake(), nullptr) << "the cancelled bake's maps are dropped";
  EXPECT_EQ(s.nesting(), nullptr) << "and the cancelled check's report";
  // Here the check stops within milliseconds and the bake after its first stage (the texels'
  // points on the hull, about 1.3 s of the 9.5 s it takes to finish on an idle machine).
  EXPECT_LT(check_took, 1.0) << "the check stops between chunks of its work";
  EXPECT_LT(took, 5.0) << "the bake stops between its stages and chunks of its sampling";
  s.release_gl();
}

TEST(WorkbenchSession, ACancelledBakeIsDroppedAndBakedAgainOnlyWhenAsked) {
  GlContext gl;
  ASSERT_TRUE(gl.ok);
  Session s(options_for("builtin:sphere?level=4", 2000, 1024));
  s.start();
  poll_until(s, [&] { return s.ready() || s.stage() == Session::Stage::Failed; }, 120.0);
  ASSERT_TRUE(s.ready()) << s.status();
  s.request_bake();
  ASSERT_TRUE(s.bake_running());
  s.cancel_bake();
  poll_until(s, [&] { return !s.bake_pending(); }, 60.0);
  EXPECT_EQ(s.bake(), nullptr);
  EXPECT_TRUE(s.bake_cancelled());
  EXPECT_EQ(s.status(), "bake cancelled");
  s.request_bake();  // what the Atlas panel does every frame: no new bake by itself
  EXPECT_FALSE(s.bake_pending());
  s.request_bake(true);  // its "Bake this level"
  EXPECT_TRUE(s.bake_pending());
  poll_until(s, [&] { return !s.bake_pending(); }, 120.0);
  ASSERT_NE(s.bake(), nullptr) << s.status();
  EXPECT_FALSE(s.bake_cancelled());

  // A nesting check cancelled by its button: dropped, and the panel offers it again.
  s.request_nesting_check();
  ASSERT_TRUE(s.nesting_pending());
  s.cancel_nesting_check();
  poll_until(s, [&] { return !s.nesting_pending(); }, 60.0);
  EXPECT_EQ(s.nesting(), nullptr);
  s.request_nesting_check();
  EXPECT_TRUE(s.nesting_pending());
  poll_until(s, [&] { return !s.nesting_pending(); }, 60.0);
  ASSERT_NE(s.nesting(), nullptr);
  EXPECT_TRUE(s.nesting()->nested()) << s.nesting()->message();
  s.release_gl();
}

// The original is drawn from start() on, before the hulls and the forest exist: the viewport's
// picture (Session::draw, whatever the mode) covers the model while stage() is not Ready, and
// the note over it says what is being built.
TEST(WorkbenchSession, TheOriginalIsDrawnBeforeTheSceneIsReady) {
  GlContext gl;
  ASSERT_TRUE(gl.ok);
  Session s(options_for("builtin:sphere?level=6", 500, 512));  // 81920 faces: seconds of hulls
  EXPECT_FALSE(s.drawable()) << "nothing is uploaded before start()";
  s.start();
  ASSERT_TRUE(s.drawable());
  ASSERT_NE(s.stage(), Session::Stage::Ready);
  const std::string note = s.picture_note();
  EXPECT_NE(note.find("the original as loaded (81,920 faces)"), std::string::npos) << note;
  EXPECT_NE(note.find("progressive hulls"), std::string::npos) << note;
  OffscreenTarget t = create_offscreen_target(160, 120);
  RenderCamera cam;
  cam.eye = glm::dvec3(0.0, 0.0, 3.5 * s.view_radius());
  cam.target = glm::dvec3(s.view_centre()[0], s.view_centre()[1], s.view_centre()[2]);
  cam.eye += cam.target;
  cam.width = 160, cam.height = 120;
  for (RenderMode mode : {RenderMode::Original, RenderMode::ClippedAA, RenderMode::Stencil}) {
    bind_offscreen_target(t);
    const FrameStats st = s.draw(mode, cam);
    EXPECT_TRUE(st.original_only) << render_mode_name(mode);
    const std::vector<std::uint8_t> px = read_rgba(t);
    std::size_t covered = 0;
    for (std::size_t i = 0; i < px.size() / 4; ++i) covered += px[4 * i + 3] > 0;
    const double f = static_cast<double>(covered) / (160.0 * 120.0);
    EXPECT_GT(f, 0.1) << render_mode_name(mode) << ": the sphere covers part of the picture";
    EXPECT_LT(f, 0.9) << render_mode_name(mode);
  }
  EXPECT_NE(s.stage(), Session::Stage::Ready) << "drawn while the build still runs";
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  destroy_offscreen_target(t);
  s.cancel();
  poll_until(s, [&] { return !s.any_work_pending(); }, 10.0);
  s.release_gl();
}

// The preparation's three jobs — the outer hulls, the inner hulls, the forest — are started at
// once, each with its own fraction rising in many small steps (the hulls by collapses done, the forest by
// its builder's stages and joins); the mean, as the picture's note and the menu bar show it,
// never goes back.
TEST(WorkbenchSession, TheThreeJobsRunAtOnceEachWithItsOwnRisingFraction) {
  GlContext gl;
  ASSERT_TRUE(gl.ok);
  Session s(options_for("builtin:sphere?level=5", 500, 512));  // 20480 faces
  s.start();
  const std::vector<Session::JobInfo> jobs = s.jobs();
  ASSERT_EQ(jobs.size(), 3u);
  EXPECT_EQ(jobs[0].kind, Session::JobKind::OuterHull);
  EXPECT_EQ(jobs[1].kind, Session::JobKind::InnerHull);
  EXPECT_EQ(jobs[2].kind, Session::JobKind::Forest);
  std::set<double> outer_values, inner_values, forest_values;
  double last = 0.0;
  // The inner sequence yields the cores to the two the first clipped frame needs (nice 19), so it
  // may move only once they are done: the outer hulls and the forest are what run side by side.
  bool went_back = false, outer_and_forest_inside = false;
  poll_until(s,
             [&] {
               const double f = s.build_fraction(), fo = s.outer_fraction(), fi = s.inner_fraction(),
                            ff = s.forest_fraction();
               if (s.busy()) {
                 went_back = went_back || f < last;
                 last = f;
                 outer_values.insert(fo), inner_values.insert(fi), forest_values.insert(ff);
                 outer_and_forest_inside = outer_and_forest_inside || (fo > 0 && fo < 1 && ff > 0 && ff < 1);
               }
               return (s.ready() && !s.busy()) || s.stage() == Session::Stage::Failed;
             },
             120.0);
  ASSERT_TRUE(s.ready()) << s.status();
  EXPECT_FALSE(went_back);
  EXPECT_TRUE(outer_and_forest_inside) << "the outer hulls and the forest were under way together";
  auto inside = [](const std::set<double>& v) {
    std::size_t n = 0;
    for (double f : v) n += f > 0.0 && f < 1.0;
    return n;
  };
  EXPECT_GE(inside(outer_values), 5u) << "the outer hulls' fraction moves between its ends";
  EXPECT_GE(inside(inner_values), 5u) << "and the inner hulls'";
  EXPECT_GE(inside(forest_values), 2u) << "and the forest's";
  EXPECT_DOUBLE_EQ(s.build_fraction(), 1.0);
  EXPECT_TRUE(s.has_forest());
  EXPECT_TRUE(s.has_inner());
  EXPECT_LT(s.hull().min_level(), 0) << "the inner sequence joined the slider's";
  EXPECT_EQ(s.hull_note(), "");
  EXPECT_GT(s.prepare_s, 0.0);
  EXPECT_LE(s.prepare_s, s.outer_s + s.inner_s + s.forest_s + 1.0);
  s.cancel();
  poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
  s.release_gl();
}

namespace {

// The frame a session draws in `mode` from the front, at 160x120: its stats and the pixels covered.
FrameStats draw_front(Session& s, RenderMode mode, std::size_t* covered) {
  OffscreenTarget t = create_offscreen_target(160, 120);
  RenderCamera cam;
  cam.target = glm::dvec3(s.view_centre()[0], s.view_centre()[1], s.view_centre()[2]);
  cam.eye = cam.target + glm::dvec3(0.0, 0.0, 3.5 * s.view_radius());
  cam.width = 160, cam.height = 120;
  bind_offscreen_target(t);
  const FrameStats st = s.draw(mode, cam);
  const std::vector<std::uint8_t> px = read_rgba(t);
  *covered = 0;
  for (std::size_t i = 0; i < px.size() / 4; ++i) *covered += px[4 * i + 3] > 0;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  destroy_offscreen_target(t);
  return st;
}

}  // namespace

// Each of the three is cancelled alone from the menu bar, with its own outcome: the inner hulls
// cancelled leave the slider the outer sequence (the scene clipped as ever); the forest cancelled
// leaves the hull drawn unclipped, said in hull_note(); the outer hulls cancelled end the
// preparation (nothing encloses the original to clip), the original still drawn.
TEST(WorkbenchSession, EachOfTheThreeJobsIsCancelledAloneWithItsOwnOutcome) {
  GlContext gl;
  ASSERT_TRUE(gl.ok);
  {
    Session s(options_for("builtin:sphere?level=6", 500, 512));  // 81920 faces: seconds of each
    s.start();
    s.cancel_job(Session::JobKind::InnerHull);
    poll_until(s, [&] { return (s.ready() && !s.busy()) || s.stage() == Session::Stage::Failed; }, 120.0);
    ASSERT_TRUE(s.ready()) << s.status();
    EXPECT_FALSE(s.has_inner());
    EXPECT_TRUE(s.has_forest());
    EXPECT_EQ(s.hull().min_level(), 0) << "the outer sequence alone";
    EXPECT_GT(s.hull().max_level(), 0);
    EXPECT_NE(s.hull_note().find("inner hulls were cancelled"), std::string::npos) << s.hull_note();
    std::size_t covered = 0;
    const FrameStats st = draw_front(s, RenderMode::Clipped, &covered);
    EXPECT_GT(st.silhouette_edges, 0u) << "clipped as ever";
    EXPECT_GT(covered, 1000u);
    s.set_level(-5);
    EXPECT_EQ(s.level(), 0) << "no inner level to go to";
    s.cancel();
    poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
    s.release_gl();
  }
  {
    Session s(options_for("builtin:sphere?level=6", 500, 512));
    s.start();
    s.cancel_job(Session::JobKind::Forest);
    poll_until(s, [&] { return (s.ready() && !s.busy()) || s.stage() == Session::Stage::Failed; }, 120.0);
    ASSERT_TRUE(s.ready()) << s.status();
    EXPECT_FALSE(s.has_forest());
    EXPECT_TRUE(s.has_inner());
    EXPECT_NE(s.hull_note().find("forest was cancelled: the hull is drawn unclipped"), std::string::npos)
        << s.hull_note();
    for (RenderMode mode : {RenderMode::ClippedAA, RenderMode::Stencil, RenderMode::Contours}) {
      std::size_t covered = 0;
      const FrameStats st = draw_front(s, mode, &covered);
      EXPECT_EQ(st.silhouette_edges, 0u) << render_mode_name(mode) << ": nothing extracted";
      EXPECT_EQ(st.hull_faces, s.coarse().face_count()) << render_mode_name(mode) << ": the hull drawn";
      EXPECT_GT(covered, 1000u) << render_mode_name(mode);
    }
    EXPECT_LT(s.first_clipped_s, 0.0) << "no clipped frame was drawn";
    s.set_adaptive(true, 1.0);
    EXPECT_FALSE(s.ladder_pending()) << "no silhouette levels without the forest";
    s.cancel();
    poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
    s.release_gl();
  }
  Session s(options_for("builtin:sphere?level=6", 500, 512));
  s.start();
  s.cancel_job(Session::JobKind::OuterHull);
  poll_until(s, [&] { return s.stage() == Session::Stage::Failed && !s.busy(); }, 20.0);
  EXPECT_EQ(s.stage(), Session::Stage::Failed);
  EXPECT_EQ(s.status(), "cancelled");
  EXPECT_TRUE(s.jobs().empty()) << "the inner hulls and the forest stopped with it";
  EXPECT_NE(s.picture_note().find("not prepared: cancelled"), std::string::npos) << s.picture_note();
  std::size_t covered = 0;
  EXPECT_TRUE(draw_front(s, RenderMode::ClippedAA, &covered).original_only);
  EXPECT_GT(covered, 1000u) << "the original still drawn";
  s.release_gl();
}

// The level shown is baked by itself — no panel asks — once the build is done, and again after
// the level changes, but only once it has stayed put for the debounce: steps of the slider one
// after the other start no bake each.
TEST(WorkbenchSession, TheLevelShownIsBakedByItselfOnceItStaysPut) {
  GlContext gl;
  ASSERT_TRUE(gl.ok);
  Session s(options_for("builtin:sphere?level=3", 120, 256));
  s.start();
  poll_until(s, [&] { return s.ready() || s.stage() == Session::Stage::Failed; }, 120.0);
  ASSERT_TRUE(s.ready()) << s.status();
  EXPECT_TRUE(s.bake_pending()) << "the first level's bake is under way, no panel asked";
  poll_until(s, [&] { return s.bake() != nullptr || !s.bake_pending(); }, 60.0);
  ASSERT_NE(s.bake(), nullptr) << s.status();
  const int first = s.level();
  // Five steps of the slider, one a frame: the bake waits for the level to stay put.
  bool started_while_moving = false;
  for (int i = 1; i <= 5; ++i) {
    s.set_level(first - i);
    s.poll();
    started_while_moving = started_while_moving || s.bake_running();
    EXPECT_TRUE(s.bake_scheduled());
    EXPECT_EQ(s.bake(), nullptr) << "the old level's maps are not this one's";
  }
  EXPECT_FALSE(started_while_moving);
  std::this_thread::sleep_for(std::chrono::duration<double>(Session::kBakeDebounceS));
  s.poll();
  EXPECT_TRUE(s.bake_running() || s.bake() != nullptr) << "started once the level stayed put";
  poll_until(s, [&] { return s.bake() != nullptr || !s.bake_pending(); }, 60.0);
  ASSERT_NE(s.bake(), nullptr) << s.status();
  EXPECT_EQ(s.bake()->layout.face_count(), s.coarse().face_count());
  // Cancelled by the user (the menu bar's button): not baked again by itself.
  s.set_level(first);
  std::this_thread::sleep_for(std::chrono::duration<double>(Session::kBakeDebounceS));
  s.poll();
  ASSERT_TRUE(s.bake_running());
  s.cancel_job(Session::JobKind::Bake);
  poll_until(s, [&] { return !s.bake_pending(); }, 30.0);
  EXPECT_TRUE(s.bake_cancelled());
  EXPECT_FALSE(s.bake_scheduled());
  s.release_gl();
}

// Every job running is listed for the menu bar with its fraction (the build's, rising) and can
// be cancelled from there; a level the sequence cannot reach is said.
TEST(WorkbenchSession, JobsAreListedWithTheirFractionAndUnreachableLevelsAreSaid) {
  GlContext gl;
  ASSERT_TRUE(gl.ok);
  {
    Session s(options_for("builtin:sphere?level=3", 50, 256));  // built down to 200 faces only
    s.start();
    const std::vector<Session::JobInfo> jobs = s.jobs();
    ASSERT_EQ(jobs.size(), 3u);
    for (const Session::JobInfo& j : jobs) EXPECT_GE(j.fraction, 0.0);
    poll_until(s, [&] { return s.ready() || s.stage() == Session::Stage::Failed; }, 120.0);
    ASSERT_TRUE(s.ready()) << s.status();
    EXPECT_NE(s.level_note().find("50 faces asked"), std::string::npos) << s.level_note();
    EXPECT_NE(s.level_note().find("down to 200 faces"), std::string::npos) << s.level_note();
    s.set_level(s.hull().max_level() + 10);
    EXPECT_NE(s.level_note().find("beyond the sequence"), std::string::npos) << s.level_note();
    s.set_level(s.hull().max_level() - 10);
    EXPECT_EQ(s.level_note(), "");
    s.cancel();
    poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
    s.release_gl();
  }
  Session s(options_for("builtin:sphere?level=6", 500, 512));
  s.start();
  s.cancel_build();
  poll_until(s, [&] { return s.stage() == Session::Stage::Failed && !s.busy(); }, 10.0);
  EXPECT_EQ(s.status(), "cancelled");
  EXPECT_TRUE(s.jobs().empty());
  s.release_gl();
}

namespace {

SessionOptions cached_options(const std::string& model, std::size_t faces) {
  SessionOptions o = options_for(model, faces, 256);
  o.cache = true;  // in default_cache_folder(): under XDG_CACHE_HOME, set by the test
  return o;
}

void wait_prepared(Session& s) {
  poll_until(s, [&] { return (s.ready() && !s.busy()) || s.stage() == Session::Stage::Failed; }, 120.0);
}

}  // namespace

// A model opened twice with the preprocessing cache under XDG_CACHE_HOME: the second open reads
// the mesh, both hull sequences and the forest back — the same levels, meshes and forest as the
// build — says so, and opens at the level the first was left at (an explicit faces count wins;
// an inner level too; --no-cache neither reads nor remembers).
TEST(WorkbenchSession, AModelOpenedAgainComesFromTheCacheAtItsLastLevel) {
  GlContext gl;
  ASSERT_TRUE(gl.ok);
  const std::string xdg = silclip_test::temp_dir("session_cache_xdg");
  const char* old = std::getenv("XDG_CACHE_HOME");
  const std::string saved = old ? old : "";
  setenv("XDG_CACHE_HOME", xdg.c_str(), 1);
  const std::string model = "builtin:sphere?level=4";  // 5120 faces
  std::vector<std::size_t> faces_built;
  std::vector<RawMesh> meshes_built;
  FlatForest forest_built;
  int left_at = 0;
  {
    Session s(cached_options(model, 500));
    s.start();
    wait_prepared(s);
    ASSERT_TRUE(s.ready()) << s.status();
    EXPECT_FALSE(s.mesh_from_cache || s.outer_from_cache() || s.inner_from_cache() || s.forest_from_cache());
    EXPECT_FALSE(s.restored_level());
    EXPECT_NE(s.cache_summary().find("built, and stored in the cache"), std::string::npos) << s.cache_summary();
    for (int level = s.hull().min_level(); level <= s.hull().max_level(); level += 97) {
      faces_built.push_back(s.hull().faces_at_level(level));
      meshes_built.push_back(s.mesh_at_level(level));
    }
    forest_built = s.scene().forest;
    left_at = s.hull().level_for_faces(1000, false);
    ASSERT_NE(left_at, s.level());
    s.set_level(left_at);
    poll_until(s, [&] { return false; }, 2 * Session::kBakeDebounceS);  // stays put: remembered
    s.cancel();
    poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
    s.release_gl();
  }
  EXPECT_FALSE(std::filesystem::is_empty(xdg + "/silclip/preprocess")) << "stored under XDG_CACHE_HOME";
  {
    Session s(cached_options(model, 500));
    s.start();
    wait_prepared(s);
    ASSERT_TRUE(s.ready()) << s.status();
    EXPECT_TRUE(s.mesh_from_cache);
    EXPECT_TRUE(s.outer_from_cache());
    EXPECT_TRUE(s.inner_from_cache());
    EXPECT_TRUE(s.forest_from_cache());
    EXPECT_NE(s.cache_summary().find("the mesh, both hull sequences and the forest from the cache"), std::string::npos)
        << s.cache_summary();
    EXPECT_NE(s.preparation_summary().find("outer hulls from the cache"), std::string::npos) << s.preparation_summary();
    std::size_t k = 0;
    for (int level = s.hull().min_level(); level <= s.hull().max_level(); level += 97, ++k) {
      ASSERT_LT(k, faces_built.size());
      EXPECT_EQ(s.hull().faces_at_level(level), faces_built[k]) << level;
      const RawMesh m = s.mesh_at_level(level);
      EXPECT_EQ(m.positions, meshes_built[k].positions) << level;
      EXPECT_EQ(m.triangles, meshes_built[k].triangles) << level;
    }
    EXPECT_EQ(k, faces_built.size());
    const FlatForest& f = s.scene().forest;
    EXPECT_EQ(f.nodes, forest_built.nodes);
    EXPECT_EQ(f.edges, forest_built.edges);
    ASSERT_EQ(f.stream.size(), forest_built.stream.size());
    EXPECT_EQ(std::memcmp(f.stream.data(), forest_built.stream.data(), f.stream.size() * sizeof(StreamUnit)), 0);
    EXPECT_EQ(f.edge_vertices, forest_built.edge_vertices);
    EXPECT_FALSE(s.scene().culling.empty()) << "the frustum culling's data is there";
    EXPECT_TRUE(s.restored_level());
    EXPECT_EQ(s.level(), left_at) << "straight into the level it was left at";
    std::size_t covered = 0;
    EXPECT_GT(draw_front(s, RenderMode::ClippedAA, &covered).silhouette_edges, 0u);
    EXPECT_GE(s.first_clipped_s, 0.0);
    s.set_level(-10);  // an inner level, remembered too
    poll_until(s, [&] { return false; }, 2 * Session::kBakeDebounceS);
    s.cancel();
    poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
    s.release_gl();
  }
  {
    Session s(cached_options(model, 500));
    s.start();
    wait_prepared(s);
    ASSERT_TRUE(s.ready()) << s.status();
    EXPECT_EQ(s.level(), -10) << "the inner level remembered";
    s.cancel();
    poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
    s.release_gl();
  }
  {
    SessionOptions o = cached_options(model, 500);
    o.faces_given = true;  // --faces 500 wins over the level remembered
    Session s(o);
    s.start();
    wait_prepared(s);
    ASSERT_TRUE(s.ready()) << s.status();
    EXPECT_FALSE(s.restored_level());
    EXPECT_EQ(s.level(), s.hull().level_for_faces(500, false));
    EXPECT_TRUE(s.outer_from_cache());
    s.cancel();
    poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
    s.release_gl();
  }
  {
    SessionOptions o = cached_options(model, 500);
    o.cache = false;  // --no-cache
    Session s(o);
    s.start();
    wait_prepared(s);
    ASSERT_TRUE(s.ready()) << s.status();
    EXPECT_FALSE(s.mesh_from_cache || s.outer_from_cache() || s.inner_from_cache() || s.forest_from_cache());
    EXPECT_FALSE(s.restored_level());
    EXPECT_EQ(s.level(), s.hull().level_for_faces(500, false));
    EXPECT_NE(s.cache_summary().find("--no-cache"), std::string::npos) << s.cache_summary();
    s.cancel();
    poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
    s.release_gl();
  }
  if (old) setenv("XDG_CACHE_HOME", saved.c_str(), 1);
  else unsetenv("XDG_CACHE_HOME");
}
