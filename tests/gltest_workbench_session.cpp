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
#include <functional>
#include <thread>

#include "cli_args.h"
#include "core/input_error.h"
#include "gl_context.h"
#include "mesh/load_mesh.h"

namespace silclip {
// What the executable's main.cpp defines for the commands; the Session's notices are not tested.
void defer_notice(const std::string&) {}
LoadedMesh load_closed_model(const CliArgs&) { throw InputError("not in this test"); }
LoadedMesh load_closed_model(const CliArgs&, const std::string&) { throw InputError("not in this test"); }
}  // namespace silclip

using namespace silclip;

namespace {

using Clock = std::chrono::steady_clock;

// A GL 3.3 core context of this file's own (a hidden window, kept for the program's life), made
// current for one test; the context current before (another GL test's) is current again after.
struct GlContext {
  GLFWwindow* previous = nullptr;
  bool ok = false;
  GlContext() {
    static std::unique_ptr<GlfwSession> session;
    static GLFWwindow* own = nullptr;
    previous = glfwGetCurrentContext();
    if (!own) {
      if (!previous) session = std::make_unique<GlfwSession>();
      std::string error;
      own = open_gl_window(64, 64, "silclip session test", false, 0, &error);
      if (!own) std::fprintf(stderr, "no GL context: %s\n", error.c_str());
    }
    if (own) glfwMakeContextCurrent(own);
    ok = own != nullptr;
  }
  ~GlContext() {
    if (previous) glfwMakeContextCurrent(previous);
  }
};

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
  EXPECT_LT(s.build_fraction(), 0.5) << "the hulls first";
  EXPECT_NE(s.status().find("progressive hulls"), std::string::npos) << s.status();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto t0 = Clock::now();
  s.cancel();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 0.01) << "cancel() does not wait";
  const double took = poll_until(s, [&] { return s.stage() == Session::Stage::Failed; }, 10.0);
  EXPECT_EQ(s.stage(), Session::Stage::Failed);
  EXPECT_EQ(s.status(), "cancelled");
  EXPECT_LT(took, 2.0) << "within a step of the hull builder";
  EXPECT_FALSE(s.any_work_pending());
  s.release_gl();
}

TEST(WorkbenchSession, ReplacingAModelCancelsItsBakeAndNestingCheck) {
  GlContext gl;
  ASSERT_TRUE(gl.ok);
  // 2000 faces at 4096 texels each: an 8-megatexel bake, seconds of work.
  Session s(options_for("builtin:sphere?level=5", 2000, 4096));
  s.start();
  bool saw_forest = false;  // the second phase, half done (seconds here)
  poll_until(s,
             [&] {
               if (s.busy() && s.status().find("forest") != std::string::npos && s.build_fraction() >= 0.5)
                 saw_forest = true;
               return s.ready() || s.stage() == Session::Stage::Failed;
             },
             120.0);
  ASSERT_TRUE(s.ready()) << s.status();
  EXPECT_TRUE(saw_forest);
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
