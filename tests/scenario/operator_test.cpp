// The operator seam: scripted keyframes, recording what the plugins saw, and replaying it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "devices/operator_recording.h"
#include "devices/scripted_operator.h"
#include "scenario/trial.h"

namespace teletwin {
namespace {
namespace fs = std::filesystem;

TEST(ScriptedOperator, MinimumJerkBetweenKeyframes) {
  OperatorKeyframe a, b;
  a.time_s = 1.0;
  b.time_s = 3.0;
  a.frame.X_Tracker_point[static_cast<int>(Tracked::kRightHand)].translation() = Vec3(0, 0, 0);
  b.frame.X_Tracker_point[static_cast<int>(Tracked::kRightHand)].translation() = Vec3(0.4, 0, 0);
  b.frame.glove_right = {1, 1, 1, 1, 1};
  ScriptedOperator op({a, b});
  OperatorFrame f;
  // tau = 0.5: s = 0.5 exactly; tau = 0.25: s = 10/64 - 15/256 + 6/1024 = 0.103515625
  op.Read(2.0, f);
  EXPECT_NEAR(f.Point(Tracked::kRightHand).translation().x(), 0.2, 1e-15);
  op.Read(1.5, f);
  EXPECT_NEAR(f.Point(Tracked::kRightHand).translation().x(), 0.4 * 0.103515625, 1e-15);
  EXPECT_NEAR(f.glove_right[2], 0.103515625, 1e-15);
  op.Read(0.0, f);  // before the first key: hold it
  EXPECT_EQ(f.Point(Tracked::kRightHand).translation().x(), 0.0);
  op.Read(9.0, f);
  EXPECT_EQ(f.Point(Tracked::kRightHand).translation().x(), 0.4);
  EXPECT_THROW(ScriptedOperator({b, a}), std::invalid_argument);
}

// a test-only plugin: joint J1 follows the right hand's x coordinate (1 m -> 1 rad)
class FollowHand : public Plugin {
 public:
  FollowHand(OperatorDevice* op, RobotPort* port) : op_(op), port_(port) {}
  std::string Name() const override { return "follow_hand"; }
  double PeriodS() const override { return 0.004; }
  PluginStatus Update(TickContext& ctx) override {
    OperatorFrame f;
    if (op_->Read(ctx.time_s, f) != DeviceStatus::kOk) return PluginStatus::kContinue;
    port_->SendJoint(ctx.time_s, Eigen::Vector2d(f.Point(Tracked::kRightHand).translation().x(), 0.2));
    return PluginStatus::kContinue;
  }

 private:
  OperatorDevice* op_;
  RobotPort* port_;
};

// the data rows of a trajectory log (the header names the scenario, which differs)
std::string Rows(const fs::path& p) {
  std::ifstream in(p);
  std::string out, line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') out += line + "\n";
  return out;
}

TEST(OperatorSeam, RecordedSessionReplaysToTheSameTrajectory) {
  setenv("TELETWIN_DATA_DIR", (std::string(TELETWIN_TEST_DATA_DIR) + "/root").c_str(), 1);
  Registry::Instance().AddPlugin("test_follow_hand", [](const PluginSpec&, TrialContext& ctx) {
    return std::make_unique<FollowHand>(ctx.operator_device, &ctx.port);
  }, "tests/scenario/operator_test.cpp");
  const fs::path dir = fs::path(TELETWIN_TEST_BINARY_DIR) / "operator_seam";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scripted.yaml") << R"(robot: testarm
duration_s: 3
expect_termination: duration
operator:
  model: scripted
  keyframes:
    - {t: 0.0, right_hand: [0.0, 0, 0]}
    - {t: 1.0, right_hand: [0.8, 0, 0], buttons: [left_menu]}
    - {t: 2.0, right_hand: [-0.5, 0.1, 0], glove_right: [1, 1, 1, 1, 1]}
plugins:
  - type: test_follow_hand
)";
  Trial scripted(LoadScenario((dir / "scripted.yaml").string()));
  const TrialResult r1 = scripted.Run();
  ASSERT_TRUE(r1.success) << r1.failure;
  WriteOutputs(scripted, r1, (dir / "run1").string());
  ASSERT_TRUE(fs::exists(dir / "run1" / "operator.csv"));
  // the robot followed the hand: J1 ends near -0.5 rad
  EXPECT_NEAR(scripted.Data()->qpos[0], -0.5, 0.01);

  // the recording reads back as the frames the plugin saw
  const auto frames = ReadOperatorCsv((dir / "run1" / "operator.csv").string());
  ASSERT_EQ(frames.size(), scripted.Operator()->Frames().size());
  EXPECT_EQ(frames.frames[300].Point(Tracked::kRightHand).translation().x(),
            scripted.Operator()->Frames().frames[300].Point(Tracked::kRightHand).translation().x());

  std::ofstream(dir / "replay.yaml") << "robot: testarm\nduration_s: 3\nexpect_termination: duration\n"
                                        "operator: {model: replay, file: " << (dir / "run1" / "operator.csv").string()
                                     << "}\nplugins:\n  - type: test_follow_hand\n";
  Trial replay(LoadScenario((dir / "replay.yaml").string()));
  const TrialResult r2 = replay.Run();
  WriteOutputs(replay, r2, (dir / "run2").string());
  // frame for frame: the robot's trajectory is the same
  const std::string rows1 = Rows(dir / "run1" / "trajectory.csv"), rows2 = Rows(dir / "run2" / "trajectory.csv");
  EXPECT_GT(rows1.size(), 1000u);
  EXPECT_EQ(rows1.find("nan"), std::string::npos);
  EXPECT_TRUE(rows1 == rows2) << "replayed trajectory differs";
}

TEST(OperatorSeam, BadKeyframesAreClearErrors) {
  setenv("TELETWIN_DATA_DIR", (std::string(TELETWIN_TEST_DATA_DIR) + "/root").c_str(), 1);
  const fs::path f = fs::path(TELETWIN_TEST_BINARY_DIR) / "op_bad.yaml";
  std::ofstream(f) << "robot: testarm\noperator:\n  model: scripted\n  keyframes:\n    - {t: 0, right_hand: [0, 0]}\n";
  try {
    Trial t(LoadScenario(f.string()));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("op_bad.yaml:5: key 'operator.keyframes.0.right_hand': expected 3 numbers"),
              std::string::npos) << e.what();
  }
  std::ofstream(f) << "robot: testarm\noperator: {model: telepathy}\n";
  try {
    Trial t(LoadScenario(f.string()));
    FAIL();
  } catch (const ConfigError& e) {
    // the list names every registered model (the seed modules add theirs)
    const std::string what = e.what();
    EXPECT_NE(what.find("'telepathy' is not one of: none, "), std::string::npos) << what;
    for (const char* m : {"replay", "scripted"}) EXPECT_NE(what.find(m), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace teletwin
