// The application's nesting inspector on the sphere, through `silclip view --screenshot` as a
// person meets it: an external hull (--hull), the X-ray (the original's wrong side red through
// the hull), the gap map (the hull in the ramp's colours), the Slice panel (the three section
// curves over the viewport and in its 2D view) and one collapse (its neighbourhoods drawn).
// Pixel counts in regions, not looks. Bad --hull input: exit 2 and one line naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "io/image_io.h"
#include "mesh/builtin_models.h"
#include "test_support.h"
#include "ui/plot.h"

using namespace silclip;

namespace {

// The icosphere of `level` scaled by `s`, as OBJ text; with `dent`, every third vertex at radius
// `dent` instead (a star-shaped, embedded surface).
std::string sphere_obj(int level, double s, double dent = 0) {
  const RawMesh m = make_icosphere(level);
  std::ostringstream o;
  o.precision(17);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const double r = dent > 0 && v % 3 == 0 ? dent : s;
    o << "v " << r * m.positions[3 * v] << " " << r * m.positions[3 * v + 1] << " " << r * m.positions[3 * v + 2] << "\n";
  }
  for (std::size_t f = 0; f < m.face_count(); ++f)
    o << "f " << m.triangles[3 * f] + 1 << " " << m.triangles[3 * f + 1] + 1 << " " << m.triangles[3 * f + 2] + 1 << "\n";
  return o.str();
}

std::size_t count_where(const ImageRGBA8& img, int x0, int y0, int x1, int y1, const std::function<bool(const std::uint8_t*)>& pred) {
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += pred(&img.pixels[4 * (static_cast<std::size_t>(y) * img.width + x)]);
  return n;
}
bool red(const std::uint8_t* p) { return p[0] > 170 && p[1] < 90 && p[2] < 90; }
bool near_colour(const std::uint8_t* p, ui::Color c, int tol) {
  return std::abs(p[0] - static_cast<int>(c & 255u)) + std::abs(p[1] - static_cast<int>((c >> 8) & 255u)) +
             std::abs(p[2] - static_cast<int>((c >> 16) & 255u)) <
         tol;
}

ImageRGBA8 shot(const std::string& dir, const std::string& name, const std::string& args, const char* size = "1000x640") {
  const auto r = silclip_test::run_silclip("view builtin:sphere?level=3 --faces 120 " + args + " --screenshot " + dir + "/" +
                                           name + ".png --size " + size + " --scale 1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_image_rgba8(dir + "/" + name + ".png");
}

// The viewport's picture (left part, below its controls).
constexpr int kVx0 = 40, kVy0 = 130, kVx1 = 580, kVy1 = 400;

}  // namespace

TEST(Inspector, XRayDrawsTheWrongSideRedThroughTheHull) {
  const std::string dir = silclip_test::temp_dir("inspector_xray");
  // The 1280-face sphere 10 % larger with every third vertex pulled in to 0.85: its volume
  // exceeds the sphere's (outer by default) and the sphere comes out through every dent.
  const std::string bad = silclip_test::write_file(dir, "bad.obj", sphere_obj(3, 1.1, 0.85));
  const std::string good = silclip_test::write_file(dir, "good.obj", sphere_obj(1, 1.5));
  const ImageRGBA8 b = shot(dir, "bad", "--hull " + bad + " --set Nesting.view=1");
  const ImageRGBA8 g = shot(dir, "good", "--hull " + good + " --set Nesting.view=1");
  const ImageRGBA8 n = shot(dir, "plain", "--hull " + bad);
  const std::size_t area = static_cast<std::size_t>(kVx1 - kVx0) * (kVy1 - kVy0);
  const std::size_t red_bad = count_where(b, kVx0, kVy0, kVx1, kVy1, red);
  const std::size_t red_good = count_where(g, kVx0, kVy0, kVx1, kVy1, red);
  const std::size_t red_plain = count_where(n, kVx0, kVy0, kVx1, kVy1, red);
  EXPECT_GT(red_bad, area / 50) << "the wrong side, red";
  EXPECT_LT(red_good, area / 1000) << "an enclosing hull: nothing red";
  EXPECT_LT(red_plain, area / 1000) << "no X-ray: no red";
  // The enclosing hull is drawn translucent blue over the grey sphere: bluish pixels.
  const std::size_t blue = count_where(g, kVx0, kVy0, kVx1, kVy1, [](const std::uint8_t* p) { return p[2] > p[0] + 30; });
  EXPECT_GT(blue, area / 20);
}

TEST(Inspector, GapMapColoursTheHullByItsDistance) {
  const std::string dir = silclip_test::temp_dir("inspector_gap");
  const std::string good = silclip_test::write_file(dir, "good.obj", sphere_obj(1, 1.3));
  const ImageRGBA8 g = shot(dir, "gap", "--hull " + good + " --set Nesting.view=2 --panel Nesting");
  // The ramp runs dark blue (tight: the faces' middles, about 0.2 away) to yellow (loose: the
  // corners, 0.3 away): both ends present, no red (nothing on the wrong side).
  const std::size_t area = static_cast<std::size_t>(kVx1 - kVx0) * (kVy1 - kVy0);
  const std::size_t blue = count_where(g, kVx0, kVy0, kVx1, kVy1, [](const std::uint8_t* p) { return p[2] > p[0] + 60; });
  const std::size_t yellow = count_where(g, kVx0, kVy0, kVx1, kVy1, [](const std::uint8_t* p) { return p[0] > p[2] + 60 && p[1] > p[2] + 60; });
  EXPECT_GT(blue, area / 50);
  EXPECT_GT(yellow, area / 500);
  EXPECT_LT(count_where(g, kVx0, kVy0, kVx1, kVy1, red), area / 1000);
  // The colour bar in the Nesting panel (right column): a row with the ramp's blue and yellow.
  const std::size_t bar_blue = count_where(g, 660, 0, g.width, g.height, [](const std::uint8_t* p) { return p[2] > 150 && p[0] < 40; });
  const std::size_t bar_yellow =
      count_where(g, 660, 0, g.width, g.height, [](const std::uint8_t* p) { return p[0] > 180 && p[1] > 180 && p[2] < 120; });
  EXPECT_GT(bar_blue, 50u);
  EXPECT_GT(bar_yellow, 20u);
}

TEST(Inspector, SlicePanelDrawsTheThreeSections) {
  const std::string dir = silclip_test::temp_dir("inspector_slice");
  // The Slice panel shares the Stats leaf, bottom left: 640 x 300 at this size.
  const ImageRGBA8 s = shot(dir, "slice", "--panel Slice --set Slice.axis=2 --set Slice.at=500", "1000x1000");
  const ImageRGBA8 n = shot(dir, "plain", "--panel Stats", "1000x1000");
  // Each curve in its palette colour, over the viewport and in the panel's view; none while the
  // panel is behind another tab.
  for (int i = 0; i < 3; ++i) {
    const ui::Color c = ui::plot_palette_color(i);
    auto is = [c](const std::uint8_t* p) { return near_colour(p, c, 60); };
    EXPECT_GT(count_where(s, kVx0, kVy0, kVx1, 600, is), 30u) << "curve " << i << " over the viewport";
    EXPECT_GT(count_where(s, 0, 760, 640, s.height, is), 30u) << "curve " << i << " in the 2D view";
    EXPECT_LT(count_where(n, kVx0, kVy0, kVx1, 600, is), 30u) << "curve " << i << " hidden";
  }
}

TEST(Inspector, OneCollapseDrawsItsNeighbourhoods) {
  const std::string dir = silclip_test::temp_dir("inspector_collapse");
  const ImageRGBA8 c = shot(dir, "step", "--panel Nesting --set Nesting.collapse=1");
  const ImageRGBA8 n = shot(dir, "plain", "--panel Nesting");
  auto orange = [](const std::uint8_t* p) { return p[0] > 200 && p[1] > 120 && p[1] < 190 && p[2] < 80; };
  auto cyan = [](const std::uint8_t* p) { return p[0] < 130 && p[1] > 200 && p[2] > 220; };
  EXPECT_GT(count_where(c, kVx0, kVy0, kVx1, kVy1, orange), 20u) << "the neighbourhood before";
  EXPECT_GT(count_where(c, kVx0, kVy0, kVx1, kVy1, cyan), 20u) << "the neighbourhood after";
  EXPECT_LT(count_where(n, kVx0, kVy0, kVx1, kVy1, orange), 5u);
}

TEST(Inspector, BadHullFilesAreOneLineErrors) {
  const std::string dir = silclip_test::temp_dir("inspector_bad_hull");
  silclip_test::expect_one_line_error("view builtin:sphere --hull " + dir + "/missing.obj", "missing.obj");
  const std::string open = silclip_test::write_file(dir, "open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  silclip_test::expect_one_line_error("view builtin:sphere --hull " + open, "open.obj");
  const std::string empty = silclip_test::write_file(dir, "empty.obj", "# nothing\n");
  silclip_test::expect_one_line_error("view builtin:sphere --hull " + empty, "empty.obj");
  // Inside out: the sphere's faces reversed.
  std::string text = sphere_obj(1, 1.2), flipped;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line[0] == 'f') {
      int a, b, c;
      std::sscanf(line.c_str(), "f %d %d %d", &a, &b, &c);
      line = "f " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b);
    }
    flipped += line + "\n";
  }
  const std::string inside_out = silclip_test::write_file(dir, "inside_out.obj", flipped);
  silclip_test::expect_one_line_error("view builtin:sphere --hull " + inside_out, "inside out");
  silclip_test::expect_one_line_error("view builtin:sphere --hull", "--hull");
  silclip_test::expect_one_line_error("view builtin:sphere --set Nowhere.x=1 --screenshot " + dir + "/x.png", "Nowhere");
}

TEST(Inspector, AHullOfTenTimesTheFacesIsAcceptedAndSaid) {
  const std::string dir = silclip_test::temp_dir("inspector_fine_hull");
  // The 320-face sphere as the original, a 5120-face sphere 5 % larger as its hull.
  const std::string fine = silclip_test::write_file(dir, "fine.obj", sphere_obj(4, 1.05));
  const auto r = silclip_test::run_silclip("view builtin:sphere?level=2 --hull " + fine + " --screenshot " + dir +
                                           "/fine.png --size 640x400 --scale 1 --frames 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("fine.obj: 5120 faces, outer, 16x the original's faces"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nested"), std::string::npos) << r.out;  // checked as soon as shown
}

TEST(Inspector, SequencePlotShowsBothSequences) {
  const std::string dir = silclip_test::temp_dir("inspector_plot");
  const ImageRGBA8 p = shot(dir, "plot", "--panel Nesting --set Nesting.plot=1 --frames 60", "1000x1000");
  const ImageRGBA8 n = shot(dir, "plain", "--panel Nesting --frames 60", "1000x1000");
  // The Nesting panel (bottom right, its plot below y = 830 here): the outer and inner curves in the plot palette's first two
  // colours, and neither before the plot is asked for.
  for (int i = 0; i < 2; ++i) {
    const ui::Color c = ui::plot_palette_color(i);
    auto is = [c](const std::uint8_t* q) { return near_colour(q, c, 60); };
    EXPECT_GT(count_where(p, 660, 830, p.width, p.height, is), 30u) << "series " << i;
    EXPECT_LT(count_where(n, 660, 830, n.width, n.height, is), 10u) << "series " << i;
  }
}
