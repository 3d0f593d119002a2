// The Forest panel's step-through (app/panel_forest.cpp) driven headless, as the workbench calls
// it: ui() once a frame inside a window of a ui::Context, with scripted keys, on a real session of
// the built-in sphere. Its read-out (the "forest trace ..." item it logs for --geometry) must
// stand where the keys put it, stop at both ends, end on the extraction's own totals for the
// viewport's eye, restart when the eye moves, and `until` must stop on the node it names. Run
// by ctest through xvfb-run with the other GL tests (the session's scene needs a GL context).
#include "panel.h"  // epoxy before GLFW

#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include "gl_test_context.h"
#include "silhouette/flat_forest.h"
#include "ui/layout.h"
#include "workbench_session.h"

using namespace silclip;

namespace {

using GlContext = silclip_test::GlTestContext;

struct Readout {
  int step = -1, of = -1;
  std::size_t tested = 0, found = 0;
  int playing = 0, restarted = 0;
};

// The panel in a 600 x 400 window, one frame at a time.
struct Rig {
  ui::Context ctx;
  SharedView view;
  std::unique_ptr<Panel> panel;
  Session& session;
  double dt = 1.0 / 60.0;

  explicit Rig(Session& s) : session(s) {
    for (auto& p : make_panels())
      if (std::string(p->name()) == "Forest") panel = std::move(p);
    ctx.input.display_size = {800.0f, 600.0f};
    ctx.item_log_enabled = true;
    view.viewport_w = 800, view.viewport_h = 600;
  }
  // Frames the camera as the viewport does once the model is ready.
  void frame_camera() {
    const auto& c = session.scene().silhouette_mesh.centre;
    const double r = session.scene().silhouette_mesh.radius;
    const glm::dvec3 centre(c[0], c[1], c[2]);
    view.orbit.yaw = kDefaultYaw, view.orbit.pitch = kDefaultPitch;
    frame_bounds(view.orbit, centre - glm::dvec3(r * 0.62), centre + glm::dvec3(r * 0.62), 800.0 / 600.0);
    view.framed = true;
  }
  Readout frame() {
    ctx.begin_frame();
    ui::begin_window(ctx, "Forest", {0.0f, 0.0f}, {600.0f, 400.0f});
    panel->ui(ctx, session, view);
    ui::end_window(ctx);
    ctx.end_frame();
    panel->render_gl(session, view);
    ctx.input.time += dt;
    Readout r;
    for (const auto& it : ctx.item_log()) {
      if (it.label.rfind("forest trace ", 0) != 0) continue;
      std::istringstream in(it.label);
      std::string w;
      in >> w >> w >> w >> r.step >> w >> r.of >> w >> r.tested >> w >> r.found >> w >> r.playing >> w >> r.restarted;
    }
    return r;
  }
  // Key k pressed for one frame, released the next.
  Readout tap(ui::Key k) {
    ctx.input.set_key(k, true);
    frame();
    ctx.input.set_key(k, false);
    return frame();
  }
  // What the extraction itself reports for the view's eye.
  ExtractionStats library() const {
    const RenderCamera cam = view_camera(view, 800, 600);
    const double e[3] = {cam.eye.x, cam.eye.y, cam.eye.z};
    float local[3];
    eye_to_local(session.scene().silhouette_mesh, e, local);
    std::vector<std::uint64_t> out(session.scene().silhouette_mesh.edge_count() + 1);
    ExtractionStats st;
    extract_silhouette(session.scene().forest, local, out.data(), &st);
    return st;
  }
};

TEST(ForestPanel, StepsThroughTheExtractionsWalkAndStopsAtBothEnds) {
  GlContext gl;
  ASSERT_TRUE(gl.ok);
  SessionOptions so;
  so.model = "builtin:sphere?level=3";
  Session s(so);
  s.start();
  Rig rig(s);
  rig.panel->load_options({{"step", "4"}, {"speed", "200"}});
  // Before the model is ready: it waits, with no step-through.
  EXPECT_EQ(rig.frame().step, -1);
  const auto t0 = std::chrono::steady_clock::now();
  while (!s.ready() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    s.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(s.ready()) << s.status();
  EXPECT_EQ(rig.frame().step, -1) << "the first trace waits for the viewport's eye";
  rig.frame_camera();

  const ExtractionStats lib = rig.library();
  Readout r = rig.frame();
  EXPECT_EQ(r.step, 4) << "the step the options asked for";
  ASSERT_EQ(r.of, static_cast<int>(lib.tested_nodes)) << "the walk's nodes are the extraction's";
  ASSERT_GT(r.of, 6);
  const int unit4 = rig.view.selected_node;
  EXPECT_GE(unit4, 0) << "a step selects its node";
  {  // until=U steps on until node U is visited; a unit the walk does not visit leaves node 0
    Rig other(s);
    other.panel->load_options({{"until", std::to_string(unit4)}});
    other.frame_camera();
    EXPECT_EQ(other.frame().step, 4);
    Rig none(s);
    none.panel->load_options({{"until", "1"}});  // inside the first record: not a node
    none.frame_camera();
    EXPECT_EQ(none.frame().step, 0);
  }

  r = rig.tap(ui::Key::PageDown);
  EXPECT_EQ(r.step, 5);
  for (int i = 0; i < 7; ++i) r = rig.tap(ui::Key::PageUp);
  EXPECT_EQ(r.step, 0) << "back past the start stops there";
  EXPECT_EQ(r.tested, 0u);
  EXPECT_EQ(r.found, 0u);

  // Space plays at 200 steps a second; a second a frame: it reaches the end and stops itself.
  rig.dt = 1.0;
  r = rig.tap(ui::Key::Space);
  for (int i = 0; i < 5 && r.playing; ++i) r = rig.frame();
  EXPECT_EQ(r.playing, 0) << "playing stops at the end";
  EXPECT_EQ(r.step, r.of);
  EXPECT_EQ(r.tested, lib.tested_edges) << "at the end: the extraction's edges tested";
  EXPECT_EQ(r.found, lib.silhouette_edges) << "at the end: the extraction's silhouette edges";
  rig.dt = 1.0 / 60.0;
  r = rig.tap(ui::Key::PageDown);
  EXPECT_EQ(r.step, r.of) << "on past the end stops there";
  r = rig.tap(ui::Key::PageUp);
  EXPECT_EQ(r.step, r.of - 1);
  EXPECT_LE(r.tested, lib.tested_edges);

  // The camera orbits: a new eye, a new walk from node 0.
  rig.view.orbit.yaw += 0.7;
  r = rig.frame();
  EXPECT_EQ(r.step, 0);
  EXPECT_EQ(r.restarted, 1);
  EXPECT_EQ(r.of, static_cast<int>(rig.library().tested_nodes));
  EXPECT_EQ(rig.view.selected_node, -1) << "the old step's node is not the new walk's";
  // Space plays; Space again pauses.
  r = rig.tap(ui::Key::Space);
  EXPECT_EQ(r.playing, 1);
  r = rig.tap(ui::Key::Space);
  EXPECT_EQ(r.playing, 0);
  EXPECT_GT(r.step, 0);
  EXPECT_LE(r.step, r.of);
  rig.panel->release_gl();
  s.release_gl();
}

}  // namespace
