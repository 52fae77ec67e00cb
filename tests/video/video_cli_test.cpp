// Videos of trials through the command line: deterministic, re-renderable frame for frame, with
// the render information in result.json; bad cameras and sizes are clear errors.

#include <gtest/gtest.h>

#include "common/test_support.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>

extern "C" {
#include <libavformat/avformat.h>
}

namespace {
namespace fs = std::filesystem;

using teletwin::test::RunCli;
using Output = teletwin::test::CliOutput;

Output Cli(const std::string& args) { return RunCli(args); }
constexpr auto& ReadBytes = teletwin::test::ReadFile;

// frames, width, height and frame rate of a video, read with libavformat
struct Probe {
  int64_t frames = 0;
  int width = 0, height = 0;
  double fps = 0;
};
Probe ProbeVideo(const std::string& path) {
  Probe p;
  AVFormatContext* ctx = nullptr;
  if (avformat_open_input(&ctx, path.c_str(), nullptr, nullptr) != 0) return p;
  avformat_find_stream_info(ctx, nullptr);
  for (unsigned i = 0; i < ctx->nb_streams; ++i) {
    AVStream* s = ctx->streams[i];
    if (s->codecpar->codec_type != AVMEDIA_TYPE_VIDEO) continue;
    p.width = s->codecpar->width;
    p.height = s->codecpar->height;
    p.fps = av_q2d(s->avg_frame_rate);
    AVPacket* pkt = av_packet_alloc();
    while (av_read_frame(ctx, pkt) == 0) {
      if (pkt->stream_index == static_cast<int>(i)) ++p.frames;
      av_packet_unref(pkt);
    }
    av_packet_free(&pkt);
  }
  avformat_close_input(&ctx);
  return p;
}

class VideoCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(TELETWIN_TEST_BINARY_DIR) / ("video_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(VideoCli, RunVideoReRendersFrameForFrame) {
  // the KR6 smoke trial ends at 3.896 s: frames at k/25 s for k = 0..97, plus none after the end
  const Output run = Cli("run scenarios/smoke_kr6.yaml --out " + dir_.string() + " --video " + (dir_ / "run.mp4").string() +
                         " --size 160x120 --fps 25 --camera default --camera track:link6 --frame 2.0 " + (dir_ / "still.png").string());
  ASSERT_EQ(run.code, 0) << run.text;
  const Probe p = ProbeVideo((dir_ / "run.mp4").string());
  EXPECT_EQ(p.width, 160);
  EXPECT_EQ(p.height, 120);
  EXPECT_NEAR(p.fps, 25.0, 1e-9);
  EXPECT_EQ(p.frames, 98);  // floor(3.896 * 25) + 1
  EXPECT_EQ(ProbeVideo((dir_ / "run_track-link6.mp4").string()).frames, 98);  // the second camera
  EXPECT_TRUE(fs::exists(dir_ / "still.png"));
  EXPECT_TRUE(fs::exists(dir_ / "still_track-link6.png"));
  EXPECT_TRUE(fs::exists(dir_ / "overlays.jsonl"));

  std::ifstream in(dir_ / "result.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("render"));
  EXPECT_NE(j["render"]["gl_renderer"].get<std::string>().find("llvmpipe"), std::string::npos);  // software GL, as chosen
  EXPECT_EQ(j["render"]["videos"][0]["frames"], 98);

  // re-render the log with the settings recorded in result.json: the same bytes
  const Output re = Cli("render " + (dir_ / "trajectory.csv").string() + " --video " + (dir_ / "re.mp4").string());
  ASSERT_EQ(re.code, 0) << re.text;
  EXPECT_TRUE(ReadBytes(dir_ / "run.mp4") == ReadBytes(dir_ / "re.mp4")) << "re-rendered video differs";
  EXPECT_TRUE(ReadBytes(dir_ / "run_track-link6.mp4") == ReadBytes(dir_ / "re_track-link6.mp4"));

  // and the same seed gives the same video again
  const fs::path again = dir_ / "again";
  ASSERT_EQ(Cli("run scenarios/smoke_kr6.yaml --out " + again.string() + " --video " + (again / "run.mp4").string() +
                " --size 160x120 --fps 25 --camera default --camera track:link6").code, 0);
  EXPECT_TRUE(ReadBytes(dir_ / "run.mp4") == ReadBytes(again / "run.mp4"));
}

TEST_F(VideoCli, BadCameraAndSizeAreClearErrors) {
  Output o = Cli("run scenarios/smoke_kr6.yaml --out " + dir_.string() + " --video " + (dir_ / "x.mp4").string() + " --camera roof");
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.text.find("video camera 'roof' is not a camera of the model"), std::string::npos) << o.text;
  o = Cli("run scenarios/smoke_kr6.yaml --out " + dir_.string() + " --video " + (dir_ / "x.mp4").string() + " --size 161x120");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.text.find("--size"), std::string::npos) << o.text;
  o = Cli("run scenarios/smoke_kr6.yaml --out " + dir_.string() + " --video " + (dir_ / "x.mp4").string() + " --camera operator");
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.text.find("'operator' needs a plugin"), std::string::npos) << o.text;
  o = Cli("render " + (dir_ / "missing.csv").string() + " --video " + (dir_ / "x.mp4").string());
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.text.find("missing.csv"), std::string::npos) << o.text;
}

}  // namespace
