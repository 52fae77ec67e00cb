// PNG stills: exact round trip through libpng, the file header and size, atomic write, errors.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/random.h"
#include "render/png_writer.h"
#include "render/render_error.h"
#include "render_test_util.h"

namespace teletwin::render {
namespace {

TEST(PngWriterTest, RandomImagesRoundTripExactly) {
  const std::string dir = test::TestOutputDir("png");
  Rng rng(42, "png_round_trip");
  for (int trial = 0; trial < 5; ++trial) {
    Image im;
    im.Resize(1 + static_cast<int>(rng.Below(300)), 1 + static_cast<int>(rng.Below(200)));
    for (auto& b : im.rgb) b = static_cast<uint8_t>(rng.Below(256));
    const std::string path = dir + "/img" + std::to_string(trial) + ".png";
    WritePng(path, im);
    EXPECT_EQ(test::TemporariesNextTo(path), 0);
    const Image back = ReadPng(path);
    ASSERT_EQ(back.width, im.width);
    ASSERT_EQ(back.height, im.height);
    EXPECT_TRUE(back.rgb == im.rgb) << "trial " << trial;
  }
}

TEST(PngWriterTest, HeaderAndSizeSeenByFfprobe) {
  const std::string path = test::TestOutputDir("png_probe") + "/probe.png";
  Image im;
  im.Resize(123, 45);
  WritePng(path, im);
  const std::string bytes = test::ReadFileBytes(path);
  ASSERT_GE(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR width and height, big endian, at bytes 16..23
  auto be32 = [&](size_t at) {
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data() + at);
    return (b[0] << 24) | (b[1] << 16) | (b[2] << 8) | b[3];
  };
  EXPECT_EQ(be32(16), 123);
  EXPECT_EQ(be32(20), 45);
  // an independent decoder agrees
  const std::string out = path + ".ffprobe.txt";
  const std::string cmd = "ffprobe -v error -show_entries stream=width,height,pix_fmt -of csv=p=0 '" + path +
                          "' > '" + out + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(test::ReadFileBytes(out), "123,45,rgb24\n");
}

TEST(PngWriterTest, ErrorsNameTheFile) {
  Image im;
  im.Resize(4, 4);
  try {
    WritePng("/nonexistent_dir_teletwin/x.png", im);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_teletwin/x.png"), std::string::npos) << e.what();
  }
  Image empty;
  EXPECT_THROW(WritePng(test::TestOutputDir("png_err") + "/e.png", empty), RenderError);
  EXPECT_THROW(ReadPng("/nonexistent_dir_teletwin/x.png"), RenderError);
}

}  // namespace
}  // namespace teletwin::render
