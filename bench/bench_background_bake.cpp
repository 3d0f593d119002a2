// The application's interactive frame while the level shown is baked in the background
// (app/workbench_session.h): the viewport's frame — render_frame in clipped-aa mode, finished
// with glFinish — with no job running, with the session's own bake running (its worker at nice
// 10), and, for comparison, with the same bake at the frame's own priority. Software GL under
// xvfb-run here (llvmpipe's threads draw the frame, so a bake competes with them for the cores).
//
//   xvfb-run -a build/bin/silclip_bench --benchmark_filter=InteractiveFrame --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// SILCLIP_BENCH_MODEL picks the model (default builtin:sphere?level=6, 81,920 faces; a mesh file
// must be closed). The bakes are large on purpose (4096 texels a face): one lasts seconds, so
// nearly every frame timed has one running.
#include <benchmark/benchmark.h>

#include <epoxy/gl.h>  // before GLFW's GL header

#include <GLFW/glfw3.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "bake_inputs.h"
#include "cli_args.h"
#include "core/input_error.h"
#include "gl_context.h"
#include "mesh/load_mesh.h"
#include "render/offscreen_target.h"
#include "workbench_session.h"

namespace silclip {
// What the executable's main.cpp defines for the commands; not used by the session here.
void defer_notice(const std::string&) {}
LoadedMesh load_closed_model(const CliArgs&) { throw InputError("not in this benchmark"); }
LoadedMesh load_closed_model(const CliArgs&, const std::string&) { throw InputError("not in this benchmark"); }
}  // namespace silclip

using namespace silclip;

namespace {

// One window's context, one session built to Ready, one target of the viewport's size.
struct Fixture {
  std::unique_ptr<GlfwSession> glfw;
  GLFWwindow* window = nullptr;
  std::unique_ptr<Session> session;
  OffscreenTarget target;
  RenderCamera camera;
  std::string error;

  Fixture() {
    glfw = std::make_unique<GlfwSession>();
    window = open_gl_window(64, 64, "silclip bench", false, 0, &error);
    if (!window) return;
    SessionOptions o;
    const char* model = std::getenv("SILCLIP_BENCH_MODEL");
    o.model = model && *model ? model : "builtin:sphere?level=6";
    o.close_holes = true;
    o.faces = 500;
    o.bake_texels = 4096;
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
    session->cancel_bake();  // the automatic one: each benchmark starts its own
    while (session->bake_pending() && session->bake_running()) session->poll();
    session->poll();
    target = create_offscreen_target(1000, 640);
    camera = three_fixed_eyes(session->original(), 1000, 640)[0];
  }

  void frame() {
    bind_offscreen_target(target);
    benchmark::DoNotOptimize(render_frame(session->scene(), RenderMode::ClippedAA, camera));
    glFinish();
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_InteractiveFrame_Idle(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.session || !f.session->ready()) {
    state.SkipWithError(("no session: " + f.error).c_str());
    return;
  }
  for (auto _ : state) f.frame();
}

// The session's own background bake, restarted on the other level whenever one ends (outside
// the timing), so every frame timed has a bake running at nice 19.
void BM_InteractiveFrame_SessionBake(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.session || !f.session->ready()) {
    state.SkipWithError(("no session: " + f.error).c_str());
    return;
  }
  Session& s = *f.session;
  const int a = s.level(), b = a - 1;
  std::size_t restarts = 0;
  for (auto _ : state) {
    if (!s.bake_running()) {
      state.PauseTiming();
      s.poll();
      s.set_level(s.level() == a ? b : a);
      s.request_bake(true);  // now, instead of after the debounce
      ++restarts;
      state.ResumeTiming();
    }
    f.frame();
  }
  state.counters["bakes"] = static_cast<double>(restarts);
  s.cancel_bake();
  while (s.bake_running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  s.poll();
}

// The same bake on a plain thread at the frame's priority: what the nice 19 saves.
void BM_InteractiveFrame_BakeAtNormalPriority(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.session || !f.session->ready()) {
    state.SkipWithError(("no session: " + f.error).c_str());
    return;
  }
  const RawMesh coarse = f.session->coarse();
  const RawMesh& original = f.session->original();
  std::atomic<bool> stop{false};
  std::thread baker([&] {
    BakeOptions bo;
    bo.texels_per_face = 4096;
    bo.cancel = &stop;
    while (!stop.load()) {
      try {
        benchmark::DoNotOptimize(bake_maps(original, coarse, bo));
      } catch (const Cancelled&) {
      }
    }
  });
  for (auto _ : state) f.frame();
  stop.store(true);
  baker.join();
}

BENCHMARK(BM_InteractiveFrame_Idle)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_InteractiveFrame_SessionBake)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_InteractiveFrame_BakeAtNormalPriority)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace
