// The desktop window as a person first meets it (issue 2): `silclip --screenshot` under Xvfb
// draws the shaded knot, framed, on the background. Run by ctest through xvfb-run.
#include <gtest/gtest.h>

#include "io/image_io.h"
#include "test_support.h"

using namespace silclip;

namespace {

// Fraction of pixels in a box that differ clearly from the top-left corner pixel (background).
double foreground_fraction(const ImageRGBA8& img, int x0, int y0, int x1, int y1) {
  const std::uint8_t* bg = img.pixels.data();
  std::size_t fg = 0, n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++n) {
      const std::uint8_t* p = &img.pixels[4 * (static_cast<std::size_t>(y) * img.width + x)];
      fg += std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 30;
    }
  return n ? static_cast<double>(fg) / n : 0;
}

}  // namespace

TEST(Viewer, ScreenshotShowsTheFramedKnot) {
  const std::string dir = silclip_test::temp_dir("viewer_shot");
  const auto r = silclip_test::run_silclip("--screenshot " + dir + "/knot.png --size 640x400");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 img = read_image_rgba8(dir + "/knot.png");
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 400);
  // The model covers a good part of the frame and stays inside it (a margin all round).
  const double all = foreground_fraction(img, 0, 0, 640, 400);
  EXPECT_GT(all, 0.15);
  EXPECT_LT(all, 0.8);
  EXPECT_LT(foreground_fraction(img, 0, 0, 640, 8), 0.01);
  EXPECT_LT(foreground_fraction(img, 0, 392, 640, 400), 0.01);
  // Shaded, not flat: the model's pixels span a range of brightness.
  int lo = 255, hi = 0;
  for (std::size_t i = 0; i < img.pixels.size(); i += 4) {
    const int g = img.pixels[i + 1];
    if (std::abs(g - img.pixels[1]) > 30) lo = std::min(lo, g), hi = std::max(hi, g);
  }
  EXPECT_GT(hi - lo, 60);
}

TEST(Viewer, BadScreenshotPathIsOneLineExitTwo) {
  const auto r = silclip_test::run_silclip("view builtin:sphere --screenshot /nonexistent/dir/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}
