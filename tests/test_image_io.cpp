// Images through the OpenImageIO plugin: a PNG round trip, alpha kept, clean errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/atomic_file.h"
#include "io/image_io.h"
#include "core/input_error.h"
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

TEST(ImageIo, AnOpaquePngIsWrittenAsRgb) {
  // Alpha 255 everywhere: three channels in the file (any case of the extension), the same
  // pixels read back.
  const std::string dir = silclip_test::temp_dir("image_png_rgb");
  const int w = 9, h = 4;
  std::vector<std::uint8_t> px(w * h * 4);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(i * 53 + 7);
  for (const char* name : {"/o.png", "/o.PNG"}) {
    write_image_rgba8(dir + name, w, h, px.data());
    const ImageRGBA8 back = read_image_rgba8(dir + name);
    EXPECT_EQ(back.file_channels, 3) << name;
    EXPECT_EQ(back.pixels, px) << name;
  }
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

// A set of files (a bake's) lands together or not at all: a failure while staging one leaves
// none of the new files, the old ones untouched and no temporary file behind.
TEST(AtomicFileSet, AllOrNothing) {
  namespace fs = std::filesystem;
  const std::string dir = silclip_test::temp_dir("atomic_set");
  auto read = [](const std::string& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  };
  auto entries = [&] {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
    return n;
  };
  write_text_atomically(dir + "/a.txt", "old a");
  const std::vector<std::uint8_t> px(4 * 4 * 4, 200);
  {
    AtomicFileSet set;
    set.stage_text(dir + "/a.txt", "new a");
    stage_image_rgba8(set, dir + "/b.png", 4, 4, px.data());
    EXPECT_THROW(set.stage(dir + "/c.txt", [](const std::string&) { return false; }), InputError);
    EXPECT_THROW(set.stage(dir + "/c.txt",
                           [](const std::string& tmp) {
                             std::ofstream(tmp) << "half";
                             return false;
                           }),
                 InputError);
    EXPECT_EQ(read(dir + "/a.txt"), "old a") << "nothing renamed before commit";
    EXPECT_EQ(entries(), 1u) << "the staged temporaries are gone";
  }
  {
    AtomicFileSet set;
    set.stage_text(dir + "/a.txt", "new a");
    stage_image_rgba8(set, dir + "/b.png", 4, 4, px.data());
    EXPECT_EQ(read(dir + "/a.txt"), "old a");
    set.commit();
  }
  EXPECT_EQ(read(dir + "/a.txt"), "new a");
  EXPECT_EQ(read_image_rgba8(dir + "/b.png").width, 4);
  EXPECT_EQ(entries(), 2u);
  {
    AtomicFileSet set;  // destroyed without commit: its staged file goes with it
    set.stage_text(dir + "/c.txt", "c");
    EXPECT_EQ(entries(), 3u);
  }
  EXPECT_EQ(entries(), 2u);
  // A folder where one destination should be fails the whole set, whether it is there when the
  // file is staged or appears before the commit.
  fs::create_directory(dir + "/d.txt");
  AtomicFileSet set;
  set.stage_text(dir + "/a.txt", "newer a");
  EXPECT_THROW(set.stage_text(dir + "/d.txt", "d"), InputError);
  set.commit();
  EXPECT_EQ(read(dir + "/a.txt"), "new a");
  set.stage_text(dir + "/a.txt", "newer a");
  set.stage_text(dir + "/e.txt", "e");
  fs::create_directory(dir + "/e.txt");
  EXPECT_THROW(set.commit(), InputError);
  EXPECT_EQ(read(dir + "/a.txt"), "new a");
  EXPECT_EQ(entries(), 2u);
}
