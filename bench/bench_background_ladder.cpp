// The application's interactive frame while the silhouette ladder is built in the background
// (app/workbench_session.h: a job of its own once the model is ready, its worker at nice 19): the
// viewport's frame — Session::draw in clipped-aa mode, finished with glFinish — with no job
// running, with the session's own ladder job running, and, for comparison, with the same
// build_silhouette_ladder on a thread at the frame's own priority. Software GL under xvfb-run
// here (llvmpipe's threads draw the frame, so the ladder competes with them for the cores).
//
//   xvfb-run -a build/bin/silclip_bench --benchmark_filter=LadderFrame --benchmark_repetitions=7
//       --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
//   (one line)
//
// SILCLIP_BENCH_MODEL picks the model (default builtin:sphere?level=6, 81,920 faces; a mesh file
// must be closed). The session's ladder is cancelled and started again every 2 s of frames
// (outside the timing), so every frame timed has it running from its start, as after ready().
#include <benchmark/benchmark.h>

#include <epoxy/gl.h>  // before GLFW's GL header

#include <GLFW/glfw3.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "gl_context.h"
#include "render/offscreen_target.h"
#include "workbench_session.h"

using namespace silclip;

namespace {

using Clock = std::chrono::steady_clock;

// One window's context, one session built to Ready (its bake cancelled), one target of the
// viewport's size.
struct LadderFixture {
  std::unique_ptr<GlfwSession> glfw;
  GLFWwindow* window = nullptr;
  std::unique_ptr<Session> session;
  OffscreenTarget target;
  RenderCamera camera;
  std::string error;

  LadderFixture() {
    if (!glfwGetCurrentContext()) {
      glfw = std::make_unique<GlfwSession>();
      window = open_gl_window(64, 64, "silclip bench", false, 0, &error);
      if (!window) return;
    }
    SessionOptions o;
    const char* model = std::getenv("SILCLIP_BENCH_MODEL");
    o.model = model && *model ? model : "builtin:sphere?level=6";
    o.close_holes = true;
    o.faces = 500;
    session = std::make_unique<Session>(o);
    session->start();
    while (!session->ready() && session->stage() != Session::Stage::Failed) {
      session->poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (!session->ready()) {
      error = session->status();
      return;
    }
    session->cancel_bake();  // only the ladder competes with the frame here
    while (session->bake_running()) session->poll();
    session->poll();
    target = create_offscreen_target(1000, 640);
    camera = three_fixed_eyes(session->original(), 1000, 640)[0];
  }

  void frame() {
    bind_offscreen_target(target);
    benchmark::DoNotOptimize(session->draw(RenderMode::ClippedAA, camera));
    glFinish();
  }

  // The ladder's job stopped (cancelled; the poll collects it).
  void stop_ladder() {
    session->cancel_ladder();
    while (session->ladder_pending()) {
      session->poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  // Started again from its beginning (turning adaptive on after a cancel builds it again).
  void restart_ladder() {
    stop_ladder();
    session->set_adaptive(false, 0.5);
    session->set_adaptive(true, 0.5);
    session->set_adaptive(false, 0.5);  // the frame drawn stays the original's silhouette
  }
};

LadderFixture& ladder_fixture() {
  static LadderFixture f;
  return f;
}

bool usable(benchmark::State& state, LadderFixture& f) {
  if (f.session && f.session->ready()) return true;
  state.SkipWithError(("no session: " + f.error).c_str());
  return false;
}

void BM_LadderFrame_Idle(benchmark::State& state) {
  LadderFixture& f = ladder_fixture();
  if (!usable(state, f)) return;
  f.stop_ladder();
  for (auto _ : state) f.frame();
}

// The session's own ladder job (nice 19), restarted every 2 s of frames.
void BM_LadderFrame_SessionLadder(benchmark::State& state) {
  LadderFixture& f = ladder_fixture();
  if (!usable(state, f)) return;
  f.restart_ladder();
  auto since = Clock::now();
  std::size_t restarts = 0;
  for (auto _ : state) {
    if (!f.session->ladder_pending() || Clock::now() - since > std::chrono::seconds(2)) {
      state.PauseTiming();
      f.restart_ladder();
      since = Clock::now();
      ++restarts;
      state.ResumeTiming();
    }
    f.frame();
  }
  state.counters["restarts"] = static_cast<double>(restarts);
  f.stop_ladder();
}

// The same ladder build on a plain thread at the frame's priority: what the nice 19 saves.
void BM_LadderFrame_LadderAtNormalPriority(benchmark::State& state) {
  LadderFixture& f = ladder_fixture();
  if (!usable(state, f)) return;
  f.stop_ladder();
  ProgressiveHull hull = f.session->hull();  // a copy: the session's own stays put
  const RawMesh& original = f.session->original();
  const std::size_t coarsest = f.session->coarse().face_count();
  std::atomic<bool> stop{false};
  std::thread builder([&] {
    SilhouetteLadderOptions lo;
    lo.coarsest_faces = coarsest;
    lo.cancel = &stop;
    while (!stop.load()) {
      try {
        benchmark::DoNotOptimize(build_silhouette_ladder(original, hull, lo));
      } catch (const Cancelled&) {
      }
    }
  });
  for (auto _ : state) f.frame();
  stop.store(true);
  builder.join();
}

BENCHMARK(BM_LadderFrame_Idle)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_LadderFrame_SessionLadder)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_LadderFrame_LadderAtNormalPriority)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace
