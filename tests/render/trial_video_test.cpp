// TrialVideo end to end: a simulated trial rendered to MP4, read back with libavformat, and the
// same trial recorded twice gives the same bytes.

#include <gtest/gtest.h>

#include <filesystem>

#include "render/render_error.h"
#include "render/trial_video.h"
#include "render_test_util.h"
#include "twin/mujoco_model.h"

namespace teletwin::render {
namespace {

// one simulated second of the test scene with the slider driven sinusoidally
RenderInfo RecordTrial(const std::string& path, bool pipelined) {
  auto model = LoadModelFromString(test::kSceneXml);
  auto data = MakeData(model.get());
  VideoOptions o;
  o.path = path;
  o.width = 160;
  o.height = 120;
  o.fps = 30;
  o.camera = CameraSpec::Fixed("front");
  o.pipelined = pipelined;
  TrialVideo video(model.get(), o);
  OverlayList overlays;
  mj_forward(model.get(), data.get());
  video.MaybeCapture(*data, data->time, overlays);
  while (data->time < 1.0 - 0.5 * model->opt.timestep) {
    data->qvel[0] = 0.5 * std::cos(2 * M_PI * data->time);
    mj_step(model.get(), data.get());
    overlays.Clear();
    overlays.spheres.push_back({{0, 0, 0.5 + 0.2 * data->time}, 0.03, {0, 1, 0, 1}});
    video.MaybeCapture(*data, data->time, overlays);
  }
  video.Close();
  return video.Info();
}

TEST(TrialVideoTest, OneSimulatedSecondAtThirtyFps) {
  const std::string dir = test::TestOutputDir("trial");
  const RenderInfo info = RecordTrial(dir + "/trial.mp4", true);
  EXPECT_EQ(info.frames, 31);  // t = 0, 1/30, ..., 1 s
  EXPECT_EQ(info.renders, 31);
  EXPECT_EQ(info.overlay_geoms_dropped, 0);
  EXPECT_FALSE(info.gl.renderer.empty());
  EXPECT_TRUE(info.closed);
  const auto probe = test::ProbeVideo(dir + "/trial.mp4");
  ASSERT_TRUE(probe.opened);
  EXPECT_EQ(probe.decoded, 31);
  EXPECT_EQ(probe.width, 160);
  EXPECT_EQ(probe.height, 120);
  EXPECT_EQ(probe.fps_num, 30 * probe.fps_den);
}

TEST(TrialVideoTest, SameTrialGivesIdenticalBytesWithOrWithoutPipeline) {
  const std::string dir = test::TestOutputDir("trial_determinism");
  RecordTrial(dir + "/a.mp4", true);
  RecordTrial(dir + "/b.mp4", false);
  const std::string a = test::ReadFileBytes(dir + "/a.mp4");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == test::ReadFileBytes(dir + "/b.mp4"));
}

TEST(TrialVideoTest, BadOptionsAreClearErrors) {
  auto model = LoadModelFromString(test::kSceneXml);
  VideoOptions o;
  o.path = test::TestOutputDir("trial_errors") + "/bad.mp4";
  o.width = 160;
  o.height = 120;
  o.camera = CameraSpec::Fixed("nope");
  try {
    TrialVideo v(model.get(), o);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(o.path), std::string::npos) << e.what();
  }
  o.camera = CameraSpec::ModelDefault();
  o.width = 161;
  EXPECT_THROW(TrialVideo(model.get(), o), RenderError);
  EXPECT_FALSE(std::filesystem::exists(o.path));
}

}  // namespace
}  // namespace teletwin::render
