// The application's view-adaptive silhouette levels (app/workbench_session.h): once the model is
// ready the session builds the silhouette ladder in a job of its own, which the first clipped
// frame does not wait for; with adaptive on, the level a frame's silhouette comes from grows
// coarser as the eye moves away and finer as it comes back, never coarser than the hull shown
// (the hull must enclose the silhouette mesh), the original near the model; the frame drawn from
// a coarse level extracts fewer edges; the ladder's job is listed, cancelled with the model and
// by its own Cancel, and built again when adaptive is turned on after that; a ladder of the
// original alone is said; the scene's copies recede in view, each with its own level; the
// Viewport's options round trip. Run by ctest through xvfb-run with the other GL tests.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include "gl_test_context.h"
#include "panel.h"
#include "render/offscreen_target.h"
#include "workbench_session.h"

using namespace silclip;

namespace {

using Clock = std::chrono::steady_clock;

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

SessionOptions sphere(int subdivisions, std::size_t faces) {
  SessionOptions o;
  o.model = "builtin:sphere?level=" + std::to_string(subdivisions);
  o.faces = faces;
  o.coarsest = std::min<std::size_t>(200, faces);
  o.bake_texels = 64;
  return o;
}

// The camera at `distance` bounding radii from the model's centre, looking at it.
RenderCamera camera_at(const Session& s, double distance, int size = 400) {
  RenderCamera c;
  const glm::dvec3 centre(s.view_centre()[0], s.view_centre()[1], s.view_centre()[2]);
  c.target = centre;
  c.eye = centre + distance * s.view_radius() * glm::normalize(glm::dvec3(0.3, 0.5, 1.0));
  c.width = c.height = size;
  return c;
}

// A session of the sphere made ready, with its ladder built (asked for by turning adaptive on,
// then off again: the ladder stays).
void ready_with_ladder(Session& s) {
  const bool was = s.adaptive();
  s.set_adaptive(true, s.tau_px());
  s.start();
  poll_until(s, [&] { return s.ready() || s.stage() == Session::Stage::Failed; }, 120.0);
  ASSERT_TRUE(s.ready()) << s.status();
  poll_until(s, [&] { return s.ladder() != nullptr || !s.ladder_pending(); }, 120.0);
  ASSERT_NE(s.ladder(), nullptr) << s.ladder_error();
  s.set_adaptive(was, s.tau_px());
}

}  // namespace

// The Viewport's adaptive options as the layout file keeps them (Viewport.adaptive, .tau): a
// value set comes back from save_options, one the panel cannot use keeps the default.
TEST(AdaptiveApp, TheViewportsAdaptiveOptionsRoundTripAndBadValuesKeepTheDefault) {
  auto viewport = [] {
    std::vector<std::unique_ptr<Panel>> panels = make_panels();
    EXPECT_STREQ(panels[0]->name(), "Viewport");
    return std::move(panels[0]);
  };
  auto value = [](const Panel& p, const std::string& key) {
    PanelOptions o;
    p.save_options(o);
    const std::string* v = find_option(o, key);
    return v ? *v : std::string("(none)");
  };
  std::unique_ptr<Panel> p = viewport();
  EXPECT_EQ(value(*p, "adaptive"), "0") << "off by default";
  EXPECT_EQ(value(*p, "tau"), "0.5");
  p->load_options({{"adaptive", "1"}, {"tau", "2"}});
  EXPECT_EQ(value(*p, "adaptive"), "1");
  EXPECT_EQ(value(*p, "tau"), "2");
  p->load_options({{"tau", "0.1"}});
  EXPECT_EQ(value(*p, "tau"), "0.1") << "the slider's left end";
  p->load_options({{"tau", "8"}});
  EXPECT_EQ(value(*p, "tau"), "8") << "and its right end";
  for (const char* bad : {"0", "-1", "0.05", "9", "1e9", "nan", "inf", "abc", "2px", ""}) {
    std::unique_ptr<Panel> q = viewport();
    q->load_options({{"adaptive", "yes"}, {"tau", bad}});
    EXPECT_EQ(value(*q, "tau"), "0.5") << "tau=" << bad;
    EXPECT_EQ(value(*q, "adaptive"), "0");
  }
}

// The ladder is built after ready(), in the background, and a clipped frame drawn meanwhile uses
// the original's silhouette and says why; once built, the level grows coarser with the distance
// (dolly out), finer again on the way back, and the original near the model.
TEST(AdaptiveApp, TheChosenLevelFollowsTheDistance) {
  silclip_test::GlTestContext gl;
  ASSERT_TRUE(gl.ok);
  Session s(sphere(5, 200));  // 20,480 faces, its hull shown at 200
  s.set_adaptive(true, 0.5);
  s.start();
  poll_until(s, [&] { return s.ready() || s.stage() == Session::Stage::Failed; }, 120.0);
  ASSERT_TRUE(s.ready()) << s.status();
  ASSERT_TRUE(s.ladder_pending()) << "the ladder is its own job, started once the model is ready";
  bool listed = false;
  for (const Session::JobInfo& j : s.jobs()) listed = listed || j.kind == Session::JobKind::Ladder;
  EXPECT_TRUE(listed) << "the ladder's job is in jobs(), for the menu bar";
  {
    const AdaptiveFrame f = s.choose_levels(RenderMode::ClippedAA, camera_at(s, 50.0));
    EXPECT_FALSE(f.applied);
    EXPECT_NE(f.reason.find("being built"), std::string::npos) << f.reason;
  }
  poll_until(s, [&] { return s.ladder() != nullptr || !s.ladder_pending(); }, 120.0);
  ASSERT_NE(s.ladder(), nullptr) << s.ladder_error();
  const SilhouetteLadder& ladder = *s.ladder();
  ASSERT_GE(ladder.levels.size(), 4u) << "the sphere's outer sequence goes to 200 faces";
  EXPECT_LE(ladder.levels.back().faces, 2 * s.coarse().face_count()) << "down to about the hull level shown";
  s.set_adaptive(false, 0.5);
  s.set_adaptive(true, 0.5);  // turned on again: the chooser starts afresh

  // Dolly out from 1.5 R to 1000 R, then back: the level never goes finer on the way out, never
  // coarser on the way back, and ends where it started.
  std::vector<double> distances;
  for (double d = 1.5; d <= 1000.0; d *= 1.15) distances.push_back(d);
  std::size_t last = 0, coarsest = 0, switches = 0;
  for (double d : distances) {
    const AdaptiveFrame f = s.choose_levels(RenderMode::ClippedAA, camera_at(s, d));
    if (f.applied) {
      EXPECT_GE(f.level, last) << "at " << d << " R";
      EXPECT_LE(f.error_px, s.tau_px() + 1e-9) << "the level's deviation projects within tau";
      EXPECT_EQ(f.faces, ladder.levels[f.level].faces);
      switches += f.level != last;
      last = f.level;
      coarsest = std::max(coarsest, f.level);
    }
  }
  EXPECT_GE(coarsest, 2u) << "far away a coarse level is used";
  EXPECT_LE(switches, ladder.levels.size()) << "no flicker while the eye moves one way";
  for (auto it = distances.rbegin(); it != distances.rend(); ++it) {
    const AdaptiveFrame f = s.choose_levels(RenderMode::ClippedAA, camera_at(s, *it));
    if (f.applied) {
      EXPECT_LE(f.level, last) << "at " << *it << " R";
      EXPECT_LE(f.error_px, s.tau_px() + 1e-9);
      last = f.level;
    }
  }
  // The eye within the model's radius: the original, and the line says why.
  const AdaptiveFrame near = s.choose_levels(RenderMode::ClippedAA, camera_at(s, 0.5));
  EXPECT_FALSE(near.applied);
  EXPECT_EQ(near.level, 0u);
  EXPECT_NE(near.reason.find("near"), std::string::npos) << near.reason;
  // Modes that extract no silhouette say so; adaptive off asks nothing.
  EXPECT_NE(s.choose_levels(RenderMode::Original, camera_at(s, 50.0)).reason.find("no silhouette"), std::string::npos);
  s.set_adaptive(false, 0.5);
  const AdaptiveFrame off = s.choose_levels(RenderMode::ClippedAA, camera_at(s, 500.0));
  EXPECT_FALSE(off.asked);
  EXPECT_FALSE(off.applied);
  s.cancel();
  poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
  s.release_gl();
}

// A hull level finer than the level the view allows caps the silhouette at the hull's (its
// ladder level is the finest that the hull encloses), and says so; an inner hull takes none.
TEST(AdaptiveApp, TheSilhouetteLevelIsCappedAtTheHullShown) {
  silclip_test::GlTestContext gl;
  ASSERT_TRUE(gl.ok);
  Session s(sphere(5, 200));
  s.set_adaptive(true, 2.0);
  ready_with_ladder(s);
  const SilhouetteLadder& ladder = *s.ladder();
  ASSERT_GE(ladder.levels.size(), 4u);
  const RenderCamera far = camera_at(s, 800.0);
  const AdaptiveFrame free = s.choose_levels(RenderMode::ClippedAA, far);
  ASSERT_TRUE(free.applied) << free.reason;
  EXPECT_FALSE(free.capped) << "the hull shown (200 faces) is the ladder's coarsest end";
  ASSERT_GE(free.level, 2u) << "800 R away a coarse level suffices";
  // The hull at ladder level 1's hull level: every coarser silhouette level would poke out of it.
  const int finer_hull = ladder.levels[1].hull_level;
  s.set_level(finer_hull);
  ASSERT_EQ(s.level(), finer_hull);
  const AdaptiveFrame capped = s.choose_levels(RenderMode::ClippedAA, far);
  ASSERT_TRUE(capped.applied) << capped.reason;
  EXPECT_TRUE(capped.capped);
  EXPECT_EQ(capped.level, 1u);
  EXPECT_GT(capped.wanted, capped.level);
  EXPECT_LE(ladder.levels[capped.level].hull_level, s.level()) << "the hull encloses the silhouette mesh";
  EXPECT_EQ(capped.hull_faces, s.coarse().face_count()) << "the hull drawn stays the level shown";
  EXPECT_LE(capped.error_px, free.error_px) << "a finer level errs less";
  // A level between two ladder levels: the finer of the two.
  s.set_level(ladder.levels[2].hull_level - 1);
  const AdaptiveFrame between = s.choose_levels(RenderMode::ClippedAA, far);
  EXPECT_EQ(between.level, 1u);
  // An inner hull encloses no silhouette level.
  s.set_level(-5);
  const AdaptiveFrame inner = s.choose_levels(RenderMode::ClippedAA, far);
  EXPECT_FALSE(inner.applied);
  EXPECT_NE(inner.reason.find("inner hull"), std::string::npos) << inner.reason;
  s.cancel();
  poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
  s.release_gl();
}

// A frame drawn far away from the level chosen extracts fewer silhouette edges than the
// original's, and covers the same pixels within the outline's tau (the picture is the same
// within a pixel or so); the frame says which level it used.
TEST(AdaptiveApp, AFarFrameIsDrawnFromTheCoarseLevel) {
  silclip_test::GlTestContext gl;
  ASSERT_TRUE(gl.ok);
  Session s(sphere(5, 200));
  ready_with_ladder(s);
  const int size = 400;
  OffscreenTarget t = create_offscreen_target(size, size);
  const RenderCamera cam = camera_at(s, 20.0, size);
  auto covered = [&](const std::vector<std::uint8_t>& px) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < px.size() / 4; ++i) n += px[4 * i + 3] > 127;
    return n;
  };
  s.set_adaptive(false, 0.5);
  bind_offscreen_target(t);
  const FrameStats full = s.draw(RenderMode::Clipped, cam);
  const std::size_t full_px = covered(read_rgba(t));
  s.set_adaptive(true, 0.5);
  bind_offscreen_target(t);
  const FrameStats adaptive = s.draw(RenderMode::Clipped, cam);
  const std::size_t adaptive_px = covered(read_rgba(t));
  const AdaptiveFrame& f = s.adaptive_frame();
  ASSERT_TRUE(f.applied) << f.reason;
  ASSERT_GE(f.level, 1u) << "20 R away on 400 px, a coarser level is within 0.5 px";
  EXPECT_FALSE(full.fallback);
  EXPECT_FALSE(adaptive.fallback);
  EXPECT_LT(adaptive.silhouette_edges, full.silhouette_edges) << "fewer edges from the coarse level";
  ASSERT_GT(full_px, 1000u);
  // The outline moves by at most tau: the covered area changes by at most about its perimeter
  // times tau (the disc's perimeter 2 sqrt(pi A)), with a pixel of rasterisation either way.
  const double perimeter = 2.0 * std::sqrt(3.14159265358979 * static_cast<double>(full_px));
  EXPECT_LE(std::fabs(static_cast<double>(adaptive_px) - static_cast<double>(full_px)), perimeter * (0.5 + 1.0));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  destroy_offscreen_target(t);
  s.cancel();
  poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
  s.release_gl();
}

// The ladder's job is cancelled with the model (what File > Open does) within a moment, and by
// its own Cancel; turning adaptive on again builds it again. Never asked for, it is never built.
TEST(AdaptiveApp, TheLadderJobIsCancelledAndBuiltAgainWhenAsked) {
  silclip_test::GlTestContext gl;
  ASSERT_TRUE(gl.ok);
  {
    Session s(sphere(6, 200));  // 81,920 faces: seconds of levels
    s.set_adaptive(true, 0.5);
    s.start();
    poll_until(s, [&] { return s.ready() || s.stage() == Session::Stage::Failed; }, 180.0);
    ASSERT_TRUE(s.ready()) << s.status();
    ASSERT_TRUE(s.ladder_pending());
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    s.cancel();
    const double took = poll_until(s, [&] { return !s.ladder_pending(); }, 30.0);
    EXPECT_LT(took, 3.0) << "the ladder stops within a step of its work";
    EXPECT_EQ(s.ladder(), nullptr);
    EXPECT_EQ(s.ladder_error(), "cancelled");
    s.set_adaptive(true, 0.5);
    EXPECT_FALSE(s.ladder_pending()) << "a replaced model builds nothing more";
    poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
    s.release_gl();
  }
  Session s(sphere(5, 200));
  s.set_adaptive(true, 0.5);
  s.start();
  poll_until(s, [&] { return s.ready() || s.stage() == Session::Stage::Failed; }, 120.0);
  ASSERT_TRUE(s.ready()) << s.status();
  ASSERT_TRUE(s.ladder_pending());
  s.cancel_job(Session::JobKind::Ladder);  // the menu bar's Cancel
  poll_until(s, [&] { return !s.ladder_pending(); }, 30.0);
  EXPECT_EQ(s.ladder(), nullptr);
  EXPECT_EQ(s.ladder_error(), "cancelled");
  s.set_adaptive(false, 0.5);
  s.set_adaptive(true, 0.5);  // turned off and on: built again
  EXPECT_TRUE(s.ladder_pending());
  poll_until(s, [&] { return s.ladder() != nullptr || !s.ladder_pending(); }, 120.0);
  EXPECT_NE(s.ladder(), nullptr) << s.ladder_error();
  s.cancel();
  poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
  s.release_gl();
  // A model never viewed adaptively builds no ladder; turning adaptive on builds it.
  Session never(sphere(4, 200));
  never.start();
  poll_until(never, [&] { return never.ready() || never.stage() == Session::Stage::Failed; }, 120.0);
  ASSERT_TRUE(never.ready()) << never.status();
  poll_until(never, [&] { return !never.any_work_pending(); }, 60.0);
  EXPECT_FALSE(never.ladder_pending());
  EXPECT_EQ(never.ladder(), nullptr);
  never.set_adaptive(true, 0.5);
  EXPECT_TRUE(never.ladder_pending());
  poll_until(never, [&] { return never.ladder() != nullptr || !never.ladder_pending(); }, 120.0);
  EXPECT_NE(never.ladder(), nullptr) << never.ladder_error();
  never.release_gl();
}

// The scene's instances: the model first, the others receding from 1 to 100 times its distance,
// each within the view from the front at 9 R and off the model's disc there.
TEST(AdaptiveApp, TheSceneRecedesFromTheModelToAHundredTimesItsDistance) {
  const double r = 0.7;
  for (int n : {2, 16, 64, 256}) {
    const std::vector<glm::dvec3> o = Session::scene_offsets(n, r);
    ASSERT_EQ(o.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(o[0], glm::dvec3(0.0));
    for (int k = 1; k < n; ++k) {
      EXPECT_LT(o[k].z, o[k - 1].z) << "instance " << k << " behind the one before";
      const glm::dvec3 eye(0.0, 0.0, 9.0 * r);
      const glm::dvec3 to = o[k] - eye;
      const double off_axis = std::hypot(to.x, to.y) / -to.z;
      EXPECT_LT(off_axis, std::tan(20.0 * 3.14159265358979 / 180.0)) << "instance " << k << " of " << n << " in view";
      // Off the model's disc seen from there (the model's angular radius about r / 9 r).
      EXPECT_GT(std::atan(off_axis), std::asin(1.0 / 9.0) + std::asin(r / glm::length(to))) << "instance " << k;
    }
    EXPECT_NEAR(-o[n - 1].z, 3.0 * r * 99.0, 1e-9) << "the last at 100 times the model's distance";
  }
}

// A scene draws every instance far to near, each with the level its own distance allows: the far
// ones coarser than the model, more pixels covered and more edges than the model alone.
TEST(AdaptiveApp, ASceneDrawsEveryInstanceWithItsOwnLevel) {
  silclip_test::GlTestContext gl;
  ASSERT_TRUE(gl.ok);
  Session s(sphere(5, 200));
  ready_with_ladder(s);
  s.set_adaptive(true, 0.5);
  const int w = 480, h = 300;
  OffscreenTarget t = create_offscreen_target(w, h);
  RenderCamera cam;
  cam.target = glm::dvec3(s.view_centre()[0], s.view_centre()[1], s.view_centre()[2]);
  cam.eye = cam.target + glm::dvec3(0.0, 0.0, 9.0 * s.view_radius());
  cam.width = w, cam.height = h;
  auto covered = [&] {
    const std::vector<std::uint8_t> px = read_rgba(t);
    std::size_t n = 0;
    for (std::size_t i = 0; i < px.size() / 4; ++i) n += px[4 * i + 3] > 127;
    return n;
  };
  bind_offscreen_target(t);
  const FrameStats alone = s.draw(RenderMode::Clipped, cam);
  const std::size_t alone_px = covered();
  EXPECT_TRUE(s.scene_frames().empty());
  s.set_scene_instances(16);
  ASSERT_EQ(s.scene_instances(), 16);
  bind_offscreen_target(t);
  const FrameStats scene = s.draw(RenderMode::Clipped, cam);
  const std::size_t scene_px = covered();
  ASSERT_EQ(s.scene_frames().size(), 16u);
  EXPECT_GT(scene.silhouette_edges, alone.silhouette_edges);
  EXPECT_GT(scene_px, alone_px + alone_px / 5) << "the copies show beside the model";
  const AdaptiveFrame& model = s.scene_frames().front();
  const AdaptiveFrame& farthest = s.scene_frames().back();
  ASSERT_TRUE(farthest.applied) << farthest.reason;
  EXPECT_GT(farthest.level, model.level) << "the farthest copy takes a coarser level";
  for (const AdaptiveFrame& f : s.scene_frames())
    if (f.applied) {
      EXPECT_LE(f.error_px, s.tau_px() + 1e-9);
    }
  // Stencil mode draws the model alone; 0 instances, the model alone again.
  bind_offscreen_target(t);
  s.draw(RenderMode::Stencil, cam);
  EXPECT_TRUE(s.scene_frames().empty());
  s.set_scene_instances(0);
  bind_offscreen_target(t);
  const FrameStats again = s.draw(RenderMode::Clipped, cam);
  EXPECT_EQ(again.silhouette_edges, alone.silhouette_edges);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  destroy_offscreen_target(t);
  s.cancel();
  poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
  s.release_gl();
}

// A ladder with the original alone (no outer level between the hull shown and half the
// original's faces) is said, and adaptive then uses the original's silhouette with that reason.
TEST(AdaptiveApp, ALadderOfTheOriginalAloneIsSaid) {
  silclip_test::GlTestContext gl;
  ASSERT_TRUE(gl.ok);
  Session s(sphere(2, 200));  // 320 faces, its hull shown at 200: nothing at or below 160 faces
  s.set_adaptive(true, 0.5);
  ready_with_ladder(s);
  ASSERT_EQ(s.ladder()->levels.size(), 1u);
  EXPECT_NE(s.ladder()->note.find("the original alone"), std::string::npos) << s.ladder()->note;
  const AdaptiveFrame f = s.choose_levels(RenderMode::ClippedAA, camera_at(s, 500.0));
  EXPECT_FALSE(f.applied);
  EXPECT_NE(f.reason.find("the original alone"), std::string::npos) << f.reason;
  EXPECT_NE(f.reason.find(s.ladder()->note), std::string::npos) << "the ladder's note, said with it";
  s.cancel();
  poll_until(s, [&] { return !s.any_work_pending(); }, 30.0);
  s.release_gl();
}
