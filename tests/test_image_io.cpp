// Images through the OpenImageIO plugin: a PNG round trip, alpha kept, clean errors.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/image_io.h"
#include "mesh/input_error.h"
#include "test_support.h"

using namespace silclip;

TEST(ImageIo, PngRoundTripKeepsEveryChannel) {
  const std::string dir = silclip_test::temp_dir("image_png");
  const int w = 7, h = 5;
  std::vector<std::uint8_t> px(w * h * 4);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<std::uint8_t>(i * 37 + 11);
  write_image_rgba8(dir + "/a.png", w, h, px.data());
  const ImageRGBA8 back = read_image_rgba8(dir + "/a.png");
  EXPECT_EQ(back.width, w);
  EXPECT_EQ(back.height, h);
  EXPECT_EQ(back.file_channels, 4);
  EXPECT_EQ(back.pixels, px);
}

TEST(ImageIo, ErrorsAreInputErrorsAndLeaveNoFile) {
  const std::string dir = silclip_test::temp_dir("image_bad");
  std::vector<std::uint8_t> px(16, 255);
  EXPECT_THROW(write_image_rgba8(dir + "/a.nosuchformat", 2, 2, px.data()), InputError);
  EXPECT_THROW(write_image_rgba8(dir + "/missing/a.png", 2, 2, px.data()), InputError);
  EXPECT_THROW(write_image_rgba8(dir + "/a.png", 0, 2, px.data()), InputError);
  EXPECT_THROW(read_image_rgba8(dir + "/none.png"), InputError);
  EXPECT_THROW(read_image_rgba8(silclip_test::write_file(dir, "junk.png", "not a png")), InputError);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path().filename() != "junk.png";
  EXPECT_EQ(files, 0u);
}
