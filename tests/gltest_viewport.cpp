// The Viewport panel's copied view reproduces its picture: the panel renders the sphere under a
// camera (turntable, and free orbit rolled over the pole), viewport_render_command gives the
// `silclip render` command line its Copy button puts on the clipboard, and that command's PNG
// matches the panel's picture pixel for pixel but for rasterisation noise. Run by ctest through
// xvfb-run with the other GL tests.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "gl_test_context.h"
#include "io/image_io.h"
#include "panel.h"
#include "render/view_flags.h"
#include "test_support.h"
#include "workbench_session.h"

using namespace silclip;

namespace {

using ViewportGl = silclip_test::GlTestContext;

// The picture the Viewport panel published (rows bottom first) as RGBA rows top first.
std::vector<std::uint8_t> read_picture(const SharedView::Picture& pic) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(pic.width) * pic.height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, pic.fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, pic.width, pic.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  std::vector<std::uint8_t> top(rgba.size());
  const std::size_t row = static_cast<std::size_t>(pic.width) * 4;
  for (int y = 0; y < pic.height; ++y)
    std::copy_n(&rgba[row * (pic.height - 1 - y)], row, &top[row * y]);
  return top;
}

}  // namespace

TEST(ViewportPanel, TheCopiedViewReproducesThePictureWithRender) {
  ViewportGl gl;
  ASSERT_TRUE(gl.ok);
  SessionOptions so;
  so.model = "builtin:sphere?level=3";
  so.faces = 120;
  Session s(so);
  s.start();
  const auto t0 = std::chrono::steady_clock::now();
  while (!s.ready() && s.stage() != Session::Stage::Failed &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    s.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(s.ready()) << s.status();
  std::vector<std::unique_ptr<Panel>> panels = make_panels();
  ASSERT_STREQ(panels[0]->name(), "Viewport");
  const std::string dir = silclip_test::temp_dir("viewport_copy");
  struct Case {
    RenderMode mode;
    bool free;
    const char* name;
  };
  for (const Case& c : {Case{RenderMode::Original, false, "original"}, Case{RenderMode::Coarse, true, "coarse"}}) {
    SharedView v;
    v.panels = &panels;
    v.mode = c.mode;
    v.viewport_w = 320, v.viewport_h = 240;
    const auto& mc = s.scene().silhouette_mesh.centre;
    const glm::dvec3 centre(mc[0], mc[1], mc[2]);
    const double rad = s.scene().silhouette_mesh.radius;
    reset_camera(v.orbit, centre - glm::dvec3(0.62 * rad), centre + glm::dvec3(0.62 * rad), 320.0 / 240.0);
    v.framed = true;
    set_free_orbit(v.orbit, c.free);
    orbit(v.orbit, 0.37, c.free ? 1.9 : 0.25);  // free: over the pole, rolled
    pan(v.orbit, 17, -9, 240);
    zoom(v.orbit, 1.5);
    panels[0]->render_gl(s, v);
    ASSERT_NE(v.viewport_picture.fbo, 0u);
    ASSERT_EQ(v.viewport_picture.width, 320);
    const std::vector<std::uint8_t> mine = read_picture(v.viewport_picture);

    const std::string cmd = viewport_render_command(s, v);
    ASSERT_EQ(cmd.rfind("silclip render 'builtin:sphere?level=3' ", 0), 0u) << cmd;
    EXPECT_NE(cmd.find("--size 320x240"), std::string::npos) << cmd;
    EXPECT_EQ(cmd.find("--up") != std::string::npos, c.free) << cmd;
    EXPECT_EQ(cmd.find("--faces " + std::to_string(s.coarse().face_count())) != std::string::npos,
              c.mode != RenderMode::Original)
        << cmd;
    // The same view string pasted back parses to the same camera.
    ViewFlags f;
    std::string why;
    ASSERT_TRUE(parse_view_flags(cmd, &f, &why)) << why;
    EXPECT_EQ(f.eye, camera_eye(v.orbit));
    // Run it, writing where the test says.
    const std::string out = dir + "/" + c.name + ".png";
    std::string args = cmd.substr(std::string("silclip ").size());
    args.replace(args.find("-o view.png"), 11, "-o " + out);
    const auto r = silclip_test::run_silclip(args);
    ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    const ImageRGBA8 img = read_image_rgba8(out);
    ASSERT_EQ(img.width, 320);
    ASSERT_EQ(img.height, 240);
    std::size_t differ = 0, covered = 0;
    for (std::size_t i = 0; i < mine.size(); i += 4) {
      int d = 0;
      for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(mine[i + k] - img.pixels[i + k]));
      differ += d > 8;
      covered += mine[i + 3] > 0;
    }
    const std::size_t n = mine.size() / 4;
    EXPECT_GT(covered, n / 10) << c.name << ": the sphere is in the picture";
    // Threshold: 0.5% of the pixels (rasterisation of a different near/far pair only).
    EXPECT_LT(differ, n / 200) << c.name << ": " << differ << " of " << n << " pixels differ; " << cmd;
  }
  for (auto& p : panels) p->release_gl();
  s.release_gl();
}

// render's --up (what Copy gives in free orbit) is checked like every other option.
TEST(ViewportPanel, RenderRefusesAnUpAlongTheViewOrMalformed) {
  const std::string dir = silclip_test::temp_dir("viewport_up");
  silclip_test::expect_one_line_error("render builtin:sphere --mode original --eye 0,0,3 --up 0,0,1 -o " + dir + "/a.png",
                                      "--up must not be zero or along the view direction");
  silclip_test::expect_one_line_error("render builtin:sphere --mode original --eye 0,0,3 --up 0,0,0 -o " + dir + "/a.png",
                                      "--up must not be zero");
  silclip_test::expect_one_line_error("render builtin:sphere --mode original --eye 0,0,3 --up 1,2 -o " + dir + "/a.png",
                                      "--up");
}
