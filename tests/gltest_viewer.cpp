// The desktop application as a person first meets it: `silclip view MODEL --screenshot` under
// Xvfb waits for the hulls and the forest, then draws the docked panels — the model through
// silhouette clipping in the viewport, the hull slider, the stencil's winding numbers, the
// forest — and saves the window. Run by ctest through xvfb-run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/image_io.h"
#include "mesh/builtin_models.h"
#include "render/silhouette_clipping.h"
#include "test_support.h"

using namespace silclip;

namespace {

// The fraction of a box's pixels (RGBA8) for which `pred` holds.
template <typename Pred>
double fraction_where(const ImageRGBA8& img, int x0, int y0, int x1, int y1, Pred pred) {
  std::size_t hit = 0, n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++n) hit += pred(&img.pixels[4 * (static_cast<std::size_t>(y) * img.width + x)]);
  return n ? static_cast<double>(hit) / n : 0;
}

// Pixels of a box that differ clearly from `bg`.
double fraction_unlike(const ImageRGBA8& img, const std::uint8_t* bg, int x0, int y0, int x1, int y1) {
  return fraction_where(img, x0, y0, x1, y1, [bg](const std::uint8_t* p) {
    return std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 30;
  });
}

}  // namespace

TEST(Workbench, ScreenshotShowsTheModelInTheViewportAndThePanels) {
  const std::string dir = silclip_test::temp_dir("workbench_shot");
  const auto r = silclip_test::run_silclip("view builtin:sphere?level=3 --faces 120 --screenshot " + dir +
                                           "/shot.png --size 1000x640 --scale 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 img = read_image_rgba8(dir + "/shot.png");
  ASSERT_EQ(img.width, 1000);
  ASSERT_EQ(img.height, 640);
  // The viewport (left part, below the tab bar and its controls) shows the shaded sphere on the
  // panel background: a good part of it covered, and shaded, not flat.
  const std::uint8_t* panel_bg = &img.pixels[4 * (static_cast<std::size_t>(300) * img.width + 20)];
  const double covered = fraction_unlike(img, panel_bg, 40, 160, 580, 400);
  EXPECT_GT(covered, 0.2);
  EXPECT_LT(covered, 0.9);
  int lo = 255, hi = 0;
  for (int y = 110; y < 400; ++y)
    for (int x = 40; x < 580; ++x) {
      const std::uint8_t* p = &img.pixels[4 * (static_cast<std::size_t>(y) * img.width + x)];
      if (std::abs(p[1] - panel_bg[1]) > 40) lo = std::min<int>(lo, p[1]), hi = std::max<int>(hi, p[1]);
    }
  EXPECT_GT(hi - lo, 40) << "shaded";
  // The right column (Hull, Stencil, Forest) has text: bright pixels.
  std::size_t bright = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 660; x < img.width; ++x) {
      const std::uint8_t* p = &img.pixels[4 * (static_cast<std::size_t>(y) * img.width + x)];
      bright += p[0] > 200 && p[1] > 200 && p[2] > 200;
    }
  EXPECT_GT(bright, 400u);
}

// Stencil mode in the viewport: render_frame colours nothing in that mode, so the viewport
// shows the winding numbers in false colour (inside the sphere 1: blue), as the Stencil panel.
TEST(Workbench, ViewportInStencilModeShowsTheWindingNumbers) {
  const std::string dir = silclip_test::temp_dir("workbench_stencil");
  const auto r = silclip_test::run_silclip("view builtin:sphere?level=3 --faces 120 --mode stencil --screenshot " + dir +
                                           "/shot.png --size 1000x640 --scale 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 img = read_image_rgba8(dir + "/shot.png");
  const double one = fraction_where(img, 40, 160, 580, 400, [](const std::uint8_t* p) {
    return p[2] > 180 && p[0] < 80 && p[1] < 130;  // winding number 1's blue
  });
  EXPECT_GT(one, 0.2) << "the viewport shows winding number 1 over the sphere";
  EXPECT_LT(one, 0.9);
}

TEST(Workbench, AtlasPanelShowsTheBakeOnceItIsDone) {
  const std::string dir = silclip_test::temp_dir("workbench_atlas");
  const auto r = silclip_test::run_silclip("view builtin:sphere?level=3 --faces 120 --panel Atlas --screenshot " + dir +
                                           "/atlas.png --size 1000x640 --scale 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 img = read_image_rgba8(dir + "/atlas.png");
  // The normal map's colours (n * 0.5 + 0.5: bluish-purple tiles) appear in the right column.
  std::size_t normal_like = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 660; x < img.width; ++x) {
      const std::uint8_t* p = &img.pixels[4 * (static_cast<std::size_t>(y) * img.width + x)];
      normal_like += p[2] > 150 && p[0] > 60 && p[1] > 60 && std::abs(p[0] - p[2]) > 30;
    }
  EXPECT_GT(normal_like, 2000u);
}

// A model whose material names a texture: the application's bake has the colour map too (as
// `silclip bake` and `export` have), so its Atlas and File > Export carry the model's colours.
TEST(Workbench, ATexturedModelIsBakedWithItsColourMap) {
  const std::string dir = silclip_test::temp_dir("workbench_texture");
  const auto hull = silclip_test::run_silclip("hull builtin:sphere --faces 300 -o " + dir + "/s.obj");
  ASSERT_EQ(hull.exit_code, 0) << hull.err;
  // The same mesh with one texture coordinate on every corner and a material naming a red image.
  std::ifstream in(dir + "/s.obj");
  std::string line, obj = "mtllib s.mtl\nvt 0.5 0.5\nusemtl red\n";
  while (std::getline(in, line)) {
    if (line.rfind("f ", 0) == 0) {
      std::istringstream f(line.substr(2));
      std::string a, b, c;
      f >> a >> b >> c;
      obj += "f " + a + "/1 " + b + "/1 " + c + "/1\n";
    } else if (line.rfind("v ", 0) == 0) {
      obj += line + "\n";
    }
  }
  silclip_test::write_file(dir, "t.obj", obj);
  silclip_test::write_file(dir, "s.mtl", "newmtl red\nmap_Kd red.png\n");
  const std::vector<std::uint8_t> red = {230, 20, 20, 255, 230, 20, 20, 255, 230, 20, 20, 255, 230, 20, 20, 255};
  write_image_rgba8(dir + "/red.png", 2, 2, red.data());
  const auto r = silclip_test::run_silclip("view " + dir + "/t.obj --faces 100 --panel Atlas --screenshot " + dir +
                                           "/atlas.png --size 800x600 --scale 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("normal and colour map"), std::string::npos) << r.out;
}

// A forest node selected: its anchored cones over the viewport, front green and back red; a
// unit that is not a node (inside a record) shows nothing and is harmless.
TEST(Workbench, SelectedForestNodeDrawsItsConesOverTheViewport) {
  const std::string dir = silclip_test::temp_dir("workbench_node");
  auto count = [](const ImageRGBA8& img, bool green) {
    std::size_t n = 0;
    for (int y = 60; y < 400; ++y)
      for (int x = 0; x < 600; ++x) {
        const std::uint8_t* p = &img.pixels[4 * (static_cast<std::size_t>(y) * img.width + x)];
        n += green ? (p[1] > 170 && p[0] < 140 && p[2] < 150) : (p[0] > 190 && p[1] < 130 && p[2] < 120);
      }
    return n;
  };
  const auto r = silclip_test::run_silclip("view builtin:sphere?level=3 --faces 120 --node 0 --screenshot " + dir +
                                           "/n0.png --size 1000x640 --scale 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 img = read_image_rgba8(dir + "/n0.png");
  EXPECT_GT(count(img, true), 150u) << "front cone";
  EXPECT_GT(count(img, false), 150u) << "back cone";
  // A unit inside a record, or past the stream, is no node: said once the forest is known,
  // with the nearest nodes, exit 2 and no image (not a picture that silently shows nothing).
  for (const char* node : {"1", "99999999"}) {
    silclip_test::expect_one_line_error(std::string("view builtin:sphere?level=3 --faces 120 --node ") + node +
                                            " --screenshot " + dir + "/n" + node + ".png --size 1000x640 --scale 1",
                                        "is not a node of this forest");
    EXPECT_FALSE(std::filesystem::exists(dir + "/n" + node + ".png"));
  }
  // The nearest: node 0 and the record after it (units 1 and on belong to node 0's record).
  const silclip::SceneForest f = silclip::build_scene_forest(silclip::make_builtin_model("builtin:sphere?level=3"));
  const std::string nearest = "the nearest are 0 and " + std::to_string(f.forest.next_record(0));
  const std::string said =
      silclip_test::run_silclip("view builtin:sphere?level=3 --faces 120 --node 1 --screenshot " + dir + "/n.png").err;
  EXPECT_NE(said.find(nearest), std::string::npos) << said;
  // --edge-cost reaches the application's forest: at the paper's ratio node 0 is a small leaf,
  // so the record after it is another unit.
  silclip::ForestBuildOptions paper;
  paper.k_e = 3.0;
  const silclip::SceneForest g = silclip::build_scene_forest(silclip::make_builtin_model("builtin:sphere?level=3"), paper);
  ASSERT_NE(g.forest.next_record(0), f.forest.next_record(0));
  const std::string said_paper = silclip_test::run_silclip("view builtin:sphere?level=3 --faces 120 --edge-cost 3 --node 1 "
                                                           "--screenshot " + dir + "/n.png").err;
  EXPECT_NE(said_paper.find("the nearest are 0 and " + std::to_string(g.forest.next_record(0))), std::string::npos)
      << said_paper;
}

// --faces beyond the model is refused, as by hull, bake, render and export.
TEST(Workbench, FacesBeyondTheModelIsRefused) {
  const std::string dir = silclip_test::temp_dir("workbench_faces");
  silclip_test::expect_one_line_error("view builtin:sphere --faces 99999 --screenshot " + dir + "/x.png", "between 4 and 5120");
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
}

// A model with a non-manifold vertex opens with --split-vertices, the repair the refusal names
// (view did not take the option, so cow.obj could not be opened at all).
TEST(Workbench, SplitVerticesOpensAModelWithANonManifoldVertex) {
  const std::string dir = silclip_test::temp_dir("workbench_split");
  // Two closed tetrahedra that share vertex 1 only.
  const std::string two = silclip_test::write_file(
      dir, "two.obj",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv -1 0 0\nv 0 -1 0\nv 0 0 -1\n"
      "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 1 5 6\nf 1 6 7\nf 1 7 5\nf 5 7 6\n");
  silclip_test::expect_one_line_error("view " + two + " --faces 4 --screenshot " + dir + "/r.png", "--split-vertices");
  const auto opened = silclip_test::run_silclip("view " + two + " --split-vertices --faces 8 --screenshot " + dir +
                                                "/s.png --size 640x400");
  EXPECT_EQ(opened.exit_code, 0) << opened.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/s.png"));
}

// --texture is checked before any window: a missing image, or a model with no texture
// coordinates to read it through, is one line and exit 2.
TEST(Workbench, TextureIsCheckedBeforeAnyWindow) {
  const std::string dir = silclip_test::temp_dir("workbench_texture");
  const std::vector<std::uint8_t> grey(16, 128);
  silclip::write_image_rgba8(dir + "/grey.png", 2, 2, grey.data());
  const std::string shot = " --screenshot " + dir + "/x.png";
  silclip_test::expect_one_line_error("view builtin:sphere --texture " + dir + "/none.png" + shot, "none.png");
  silclip_test::expect_one_line_error("view builtin:sphere --texture " + dir + "/grey.png" + shot, "no texture coordinates");
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
}

// A note about the model (its texture is missing) waits for the checks: a bad --faces is still
// the one line on stderr.
TEST(Workbench, AModelNoteDoesNotPrecedeTheErrorLine) {
  const std::string dir = silclip_test::temp_dir("workbench_note");
  silclip_test::write_file(dir, "t.mtl", "newmtl m\nmap_Kd missing.png\n");
  const std::string obj = silclip_test::write_file(
      dir, "t.obj",
      "mtllib t.mtl\nusemtl m\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\n"
      "f 1/1 3/3 2/2\nf 1/1 2/2 4/3\nf 1/1 4/3 3/3\nf 2/2 3/3 4/1\n");
  silclip_test::expect_one_line_error("view " + obj + " --faces 99 --screenshot " + dir + "/x.png", "--faces");
  const auto ok = silclip_test::run_silclip("view " + obj + " --screenshot " + dir + "/y.png --size 640x400");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.err.find("no colour map"), std::string::npos) << ok.err;
}

TEST(Workbench, VerifyRunsTheNestingCheckOfTheFirstLevel) {
  const std::string dir = silclip_test::temp_dir("workbench_verify");
  const auto r = silclip_test::run_silclip("view builtin:sphere?level=3 --faces 120 --verify --screenshot " + dir +
                                           "/v.png --size 800x500");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("faces): nested"), std::string::npos) << r.out;
}

TEST(Workbench, BadScreenshotPathIsOneLineExitTwo) {
  const auto r = silclip_test::run_silclip("view builtin:sphere --screenshot /nonexistent/dir/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

TEST(Workbench, MissingOrOpenModelIsOneLineExitTwoBeforeAnyWindow) {
  const std::string dir = silclip_test::temp_dir("workbench_bad");
  auto r = silclip_test::run_silclip("view " + dir + "/no-such-model.obj --screenshot " + dir + "/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  {
    std::ofstream f(dir + "/open.obj");
    f << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n";  // a tetrahedron missing a face
  }
  r = silclip_test::run_silclip("view " + dir + "/open.obj --screenshot " + dir + "/y.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("close-holes"), std::string::npos) << r.err;
  std::ifstream written(dir + "/y.png");
  EXPECT_FALSE(written.good()) << "nothing written";
}

TEST(Workbench, UnknownPanelOrModeIsOneLineExitTwo) {
  auto r = silclip_test::run_silclip("view builtin:sphere --panel Nope --screenshot /tmp/silclip-never.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("Nope"), std::string::npos) << r.err;
  r = silclip_test::run_silclip("view builtin:sphere --mode shiny --screenshot /tmp/silclip-never.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shiny"), std::string::npos) << r.err;
}

// A panel's options are kept in the layout file (option <panel> <key> <value>, written by the
// application once the user changes one): read back at start, the Hull panel's "hull edges over
// the viewport" draws the coarse hull's edges (cyan) over the model; a bad option record makes
// the file refused like any other layout error (a note, the default layout, no option applied).
TEST(Workbench, PanelOptionsAreReadFromTheLayoutFile) {
  const std::string dir = silclip_test::temp_dir("workbench_options");
  // Only the viewport, filling the window; the other panels closed.
  std::string layout = "silclip-ui-layout\t1\nnode\t0\t-1\tleaf\t0\ntab\t0\tViewport\n";
  for (const char* p : {"Hull", "Stencil", "Atlas", "Forest", "Contours", "Stats"})
    layout += std::string("panel\t0\t0\t0\t0\t0\t0\t") + p + "\t\n";
  auto cyan = [](const ImageRGBA8& img) {
    return fraction_where(img, 0, 60, img.width, img.height, [](const std::uint8_t* p) {
      return p[2] > 200 && p[1] > 170 && p[0] < 140;  // the hull edges' (0.3, 0.85, 0.95)
    });
  };
  auto shoot = [&](const std::string& name, const std::string& options, silclip_test::RunResult* run) {
    silclip_test::write_file(dir, name + ".txt", layout + options);
    *run = silclip_test::run_silclip("view builtin:sphere?level=3 --faces 120 --layout " + dir + "/" + name +
                                     ".txt --screenshot " + dir + "/" + name + ".png --size 800x500 --scale 1");
    EXPECT_EQ(run->exit_code, 0) << run->err;
    return read_image_rgba8(dir + "/" + name + ".png");
  };
  silclip_test::RunResult off_run, on_run, bad_run;
  const ImageRGBA8 off = shoot("off", "option\tHull\thull_edges\t0\n", &off_run);
  const ImageRGBA8 on = shoot("on", "option\tHull\thull_edges\t1\noption\tHull\toffender\t1\n", &on_run);
  EXPECT_EQ(on_run.err, "") << "a good file: no note";
  EXPECT_LT(cyan(off), 0.0005);
  EXPECT_GT(cyan(on), 0.003) << "the hull's edges over the sphere";
  // The same option, one field short: the whole file is refused, with its line.
  const ImageRGBA8 bad = shoot("bad", "option\tHull\thull_edges\n", &bad_run);
  EXPECT_NE(bad_run.err.find("line 10: bad option record"), std::string::npos) << bad_run.err;
  EXPECT_NE(bad_run.err.find("using the default layout"), std::string::npos) << bad_run.err;
  EXPECT_LT(cyan(bad), 0.0005) << "no option applied from a refused file";
}

namespace {

// Mean over a box's pixels that differ from the panel background `bg` in either image of the
// two images' absolute RGB difference, in 0-255 levels: how much a change of shading moved the
// model's pixels (the background, alike in both, left out).
double mean_difference(const ImageRGBA8& a, const ImageRGBA8& b, const std::uint8_t* bg, int x0, int y0, int x1, int y1) {
  auto unlike_bg = [bg](const std::uint8_t* p) {
    return std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 30;
  };
  double sum = 0;
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::size_t i = 4 * (static_cast<std::size_t>(y) * a.width + x);
      if (!unlike_bg(&a.pixels[i]) && !unlike_bg(&b.pixels[i])) continue;
      for (int k = 0; k < 3; ++k) sum += std::abs(a.pixels[i + k] - b.pixels[i + k]);
      ++n;
    }
  return n ? sum / (3.0 * static_cast<double>(n)) : 0;
}

// The spread of the colours' chroma (max - min of RGB) over a box's pixels that differ from the
// panel background `bg`: near 0 for a grey surface, large for a textured one.
double chroma_spread(const ImageRGBA8& img, const std::uint8_t* bg, int x0, int y0, int x1, int y1) {
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = &img.pixels[4 * (static_cast<std::size_t>(y) * img.width + x)];
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) <= 30) continue;
      const double c = std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]});
      sum += c, sum2 += c * c, ++n;
    }
  if (n < 100) return 0;
  const double mean = sum / static_cast<double>(n);
  return std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - mean * mean)) + mean;
}

// `silclip view ARGS --screenshot` at 1000x640 (the default layout: no panel but the defaults
// showing); its stdout and image.
struct Shot {
  silclip_test::RunResult run;
  ImageRGBA8 image;
};
Shot screenshot(const std::string& dir, const std::string& name, const std::string& args) {
  Shot s;
  s.run = silclip_test::run_silclip("view " + args + " --screenshot " + dir + "/" + name + " --size 1000x640 --scale 1");
  if (s.run.exit_code == 0) s.image = read_image_rgba8(dir + "/" + name);
  return s;
}

// The viewport's default picture is the hull with the normal map baked from the original — no
// panel opened (the Atlas tab is behind Stencil in the default layout): the screenshot reports
// the bake done, and differs from the hull drawn without its maps (--set Atlas.shade=0).
void expect_normal_mapped_by_default(const std::string& model_args, double min_difference) {
  const std::string dir = silclip_test::temp_dir("workbench_mapped");
  const Shot mapped = screenshot(dir, "mapped.png", model_args);
  ASSERT_EQ(mapped.run.exit_code, 0) << mapped.run.err;
  EXPECT_NE(mapped.run.out.find(" baked: "), std::string::npos) << "the bake is done: " << mapped.run.out;
  const Shot plain = screenshot(dir, "plain.png", model_args + " --set Atlas.shade=0");
  ASSERT_EQ(plain.run.exit_code, 0) << plain.run.err;
  const std::uint8_t* bg = &plain.image.pixels[4 * (static_cast<std::size_t>(300) * plain.image.width + 20)];
  const double d = mean_difference(mapped.image, plain.image, bg, 40, 160, 580, 400);
  std::printf("%s: mean difference with and without the normal map %.2f levels\n", model_args.c_str(), d);
  EXPECT_GT(d, min_difference) << "the normal map changes the viewport's picture";
}

}  // namespace

TEST(Workbench, TheDefaultViewportIsNormalMappedOnABuiltIn) {
  expect_normal_mapped_by_default("builtin:sphere?level=4 --faces 200", 0.6);
}

TEST(Workbench, TheDefaultViewportOfTheBunnyIsNormalMapped) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  expect_normal_mapped_by_default(bunny + " --close-holes", 3.0);
}

// Spot with its texture: the original drawn with it (Original mode) and the hull with the
// colour map baked from it (the default mode): the viewport's colours spread far more than the
// hull drawn without its maps.
TEST(Workbench, SpotsViewportShowsItsTexture) {
  SILCLIP_REQUIRE_SHARED(spot, "spot/spot_triangulated.obj");
  SILCLIP_REQUIRE_SHARED(texture, "spot/spot_texture.png");
  const std::string dir = silclip_test::temp_dir("workbench_spot");
  const std::string args = spot + " --texture " + texture + " --faces 1000";
  const Shot hull = screenshot(dir, "hull.png", args);
  ASSERT_EQ(hull.run.exit_code, 0) << hull.run.err;
  EXPECT_NE(hull.run.out.find("normal and colour map"), std::string::npos) << hull.run.out;
  const Shot plain = screenshot(dir, "plain.png", args + " --set Atlas.shade=0");
  ASSERT_EQ(plain.run.exit_code, 0) << plain.run.err;
  const Shot original = screenshot(dir, "original.png", args + " --mode original");
  ASSERT_EQ(original.run.exit_code, 0) << original.run.err;
  // The picture's part of the 1000x640 window: below the Viewport panel's rows of controls
  // (mode, buttons, adaptive, counts, the view field), above its read-outs.
  const std::uint8_t* bg = &plain.image.pixels[4 * (static_cast<std::size_t>(300) * plain.image.width + 20)];
  const double c_plain = chroma_spread(plain.image, bg, 40, 180, 580, 400);
  const double c_hull = chroma_spread(hull.image, bg, 40, 180, 580, 400);
  const double c_original = chroma_spread(original.image, bg, 40, 180, 580, 400);
  std::printf("chroma spread: plain hull %.1f, hull with its colour map %.1f, original with its texture %.1f\n", c_plain,
              c_hull, c_original);
  EXPECT_GT(c_hull, c_plain + 15.0) << "the hull carries spot's colours";
  EXPECT_GT(c_original, c_plain + 15.0) << "the original carries its texture";
}
