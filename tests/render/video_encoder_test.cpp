// H.264/MP4 output checked by reading it back with libavformat: frame count, size, frame rate,
// pixel format, faststart layout, byte-identical re-encoding, atomic write and clear errors.

#include <gtest/gtest.h>

#include <filesystem>

#include "core/random.h"
#include "render/render_error.h"
#include "render/video_encoder.h"
#include "render_test_util.h"

namespace teletwin::render {
namespace {

namespace fs = std::filesystem;

// a moving gradient with seeded noise, so the encoder has real motion and texture to code
std::vector<Image> SyntheticFrames(int n, int w, int h, uint64_t seed) {
  Rng rng(seed, "video_frames");
  std::vector<Image> frames(n);
  for (int k = 0; k < n; ++k) {
    frames[k].Resize(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        uint8_t* p = frames[k].At(x, y);
        p[0] = static_cast<uint8_t>((x + 4 * k) & 255);
        p[1] = static_cast<uint8_t>((y * 2) & 255);
        p[2] = static_cast<uint8_t>(rng.Below(64));
      }
  }
  return frames;
}

void Encode(const VideoEncoderOptions& o, const std::vector<Image>& frames) {
  VideoEncoder enc(o);
  for (const Image& f : frames) enc.Push(f);
  EXPECT_EQ(enc.frames(), static_cast<int64_t>(frames.size()));
  enc.Close();
}

// byte offset of a top-level MP4 box, or npos
size_t TopLevelBox(const std::string& bytes, const char* type) {
  size_t pos = 0;
  while (pos + 8 <= bytes.size()) {
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data() + pos);
    uint64_t size = (uint64_t{b[0]} << 24) | (b[1] << 16) | (b[2] << 8) | b[3];
    if (std::memcmp(b + 4, type, 4) == 0) return pos;
    if (size == 1 && pos + 16 <= bytes.size()) {
      size = 0;
      for (int i = 0; i < 8; ++i) size = (size << 8) | b[8 + i];
    }
    if (size < 8) return std::string::npos;
    pos += size;
  }
  return std::string::npos;
}

TEST(VideoEncoderTest, FileOpensWithRightCountSizeAndRate) {
  const std::string dir = test::TestOutputDir("video_basic");
  VideoEncoderOptions o;
  o.path = dir + "/clip.mp4";
  o.width = 160;
  o.height = 120;
  o.fps = 25;
  const auto frames = SyntheticFrames(37, o.width, o.height, 1);
  Encode(o, frames);
  const auto probe = test::ProbeVideo(o.path);
  ASSERT_TRUE(probe.opened);
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.width, 160);
  EXPECT_EQ(probe.height, 120);
  EXPECT_EQ(probe.fps_num, 25 * probe.fps_den);
  EXPECT_EQ(probe.pix_fmt, "yuv420p");
  EXPECT_EQ(probe.packets, 37);
  EXPECT_EQ(probe.decoded, 37);
  EXPECT_EQ(probe.last_pts, 36);  // exact timestamps: pts = frame index
  // +faststart: the index (moov) comes before the media data (mdat)
  const std::string bytes = test::ReadFileBytes(o.path);
  const size_t moov = TopLevelBox(bytes, "moov"), mdat = TopLevelBox(bytes, "mdat");
  ASSERT_NE(moov, std::string::npos);
  ASSERT_NE(mdat, std::string::npos);
  EXPECT_LT(moov, mdat);
  EXPECT_EQ(test::TemporariesNextTo(o.path), 0);
}

TEST(VideoEncoderTest, SameFramesGiveIdenticalBytes) {
  const std::string dir = test::TestOutputDir("video_determinism");
  VideoEncoderOptions o;
  o.width = 320;
  o.height = 240;
  o.fps = 30;
  const auto frames = SyntheticFrames(45, o.width, o.height, 7);
  o.path = dir + "/a.mp4";
  Encode(o, frames);
  o.path = dir + "/b.mp4";
  Encode(o, frames);
  const std::string a = test::ReadFileBytes(dir + "/a.mp4"), b = test::ReadFileBytes(dir + "/b.mp4");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "sizes " << a.size() << " vs " << b.size();
  // and the pipelined encoder writes the very same bytes
  o.path = dir + "/c.mp4";
  {
    AsyncVideoEncoder enc(o, 2);
    for (const Image& f : frames) enc.Push(f);
    enc.Close();
  }
  EXPECT_TRUE(a == test::ReadFileBytes(o.path));
  // a different frame changes the file (the comparison can fail)
  auto changed = frames;
  changed[10].rgb[0] ^= 0xFF;
  changed[10].rgb[5000] ^= 0xFF;
  o.path = dir + "/d.mp4";
  Encode(o, changed);
  EXPECT_FALSE(a == test::ReadFileBytes(o.path));
}

TEST(VideoEncoderTest, AsyncRepeatsFramesAndCounts) {
  const std::string dir = test::TestOutputDir("video_async");
  VideoEncoderOptions o;
  o.path = dir + "/rep.mp4";
  o.width = 64;
  o.height = 48;
  o.fps = 10;
  const auto frames = SyntheticFrames(5, o.width, o.height, 3);
  AsyncVideoEncoder enc(o, 2);
  for (const Image& f : frames) enc.Push(f, 3);
  EXPECT_EQ(enc.frames(), 15);
  enc.Close();
  const auto probe = test::ProbeVideo(o.path);
  EXPECT_EQ(probe.decoded, 15);
  EXPECT_EQ(probe.last_pts, 14);
}

TEST(VideoEncoderTest, OddSizeIsAnErrorNamingTheFile) {
  VideoEncoderOptions o;
  o.path = test::TestOutputDir("video_odd") + "/odd.mp4";
  o.width = 161;
  o.height = 120;
  try {
    VideoEncoder enc(o);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(o.path), std::string::npos) << msg;
    EXPECT_NE(msg.find("161x120"), std::string::npos) << msg;
    EXPECT_NE(msg.find("even"), std::string::npos) << msg;
  }
}

TEST(VideoEncoderTest, UnwritablePathAndWrongFrameSizeAreClearErrors) {
  VideoEncoderOptions o;
  o.path = "/nonexistent_dir_teletwin/clip.mp4";
  o.width = 64;
  o.height = 48;
  try {
    VideoEncoder enc(o);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_teletwin/clip.mp4"), std::string::npos) << e.what();
  }
  o.path = test::TestOutputDir("video_wrong_size") + "/w.mp4";
  VideoEncoder enc(o);
  Image wrong;
  wrong.Resize(32, 48);
  EXPECT_THROW(enc.Push(wrong), RenderError);
}

TEST(VideoEncoderTest, WrittenAtomically) {
  const std::string dir = test::TestOutputDir("video_atomic");
  VideoEncoderOptions o;
  o.path = dir + "/atomic.mp4";
  o.width = 64;
  o.height = 48;
  const auto frames = SyntheticFrames(3, o.width, o.height, 5);
  {
    VideoEncoder enc(o);
    for (const Image& f : frames) enc.Push(f);
    // before Close only the temporary file exists
    EXPECT_FALSE(fs::exists(o.path));
    EXPECT_EQ(test::TemporariesNextTo(o.path), 1);
  }
  // destroyed without Close: nothing is left behind
  EXPECT_FALSE(fs::exists(o.path));
  EXPECT_EQ(test::TemporariesNextTo(o.path), 0);
}

}  // namespace
}  // namespace teletwin::render
