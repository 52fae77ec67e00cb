// Seed 003 on the twin: the pick and place tasks, their failure rules, movel through the twin,
// eq. 7 with alpha 1, and the experiment's determinism.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "robots/ur5/ur5_ik.h"
#include "robots/ur5/ur_controller.h"
#include "scenario/trial.h"
#include "scenario/twin_driver.h"

namespace teletwin {
namespace {
namespace fs = std::filesystem;

// straightness of the measured flange path: servo lag and the twin's joint interpolation
// between 8 ms setpoints bend the line by well under this
constexpr double kLineTolerance_m = 2e-3;
// joint speed: the twin's speed monitor margin (5 %) over the 180 deg/s limit
constexpr double kSpeedMargin = 1.05;
// alpha 1: after the robot has settled, the flange displacement equals R_hr times the
// controller displacement within the filter's residual and the servo error
constexpr double kFollowTolerance_m = 2e-3;

TrialResult RunScenario(const std::string& file, std::vector<std::string> sets = {}) {
  Trial t(LoadScenario(file, sets));
  return t.Run();
}

std::string Why(const TrialResult& r) { return r.outcome.reason + " " + r.outcome.detail; }

TEST(VrPickPlace, TaskASucceeds) {
  const TrialResult r = RunScenario("scenarios/vr_pick_place_a.yaml");
  EXPECT_TRUE(r.success) << Why(r);
  EXPECT_EQ(r.metrics.at("task.success"), 1);
  EXPECT_GE(r.metrics.at("task.grasps"), 1);
  EXPECT_GT(r.metrics.at("teleop.tracking_rms_m"), 0);
  EXPECT_LT(r.metrics.at("robot.max_speed_ratio"), kSpeedMargin);
}

TEST(VrPickPlace, TaskBSucceeds) {
  const TrialResult r = RunScenario("scenarios/vr_pick_place_b.yaml");
  EXPECT_TRUE(r.success) << Why(r);
  EXPECT_EQ(r.metrics.at("task.obstacle_contacts"), 0);
}

TEST(VrPickPlace, TaskCSucceedsWithinTolerance) {
  const TrialResult r = RunScenario("scenarios/vr_pick_place_c.yaml");
  EXPECT_TRUE(r.success) << Why(r);
  EXPECT_LE(r.metrics.at("task.final_xy_error_m"), 0.01);
  EXPECT_LE(r.metrics.at("task.final_yaw_error_deg"), 10.0);
}

TEST(VrPickPlace, SeveralSeededSubjectsSucceedOnTaskA) {
  for (int s = 1; s <= 3; ++s) {
    const TrialResult r = RunScenario("scenarios/vr_pick_place_a.yaml",
                                      {"seed=" + std::to_string(100 + s), "operator.subject=" + std::to_string(s)});
    EXPECT_TRUE(r.success) << "subject " << s << ": " << Why(r);
  }
}

TEST(VrPickPlace, DroppedCubeFails) {
  const TrialResult r = RunScenario("scenarios/vr_pick_place_a.yaml", {"operator.release_at_fraction=0.5"});
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome.reason, "failed:task");
  EXPECT_NE(r.outcome.detail.find("dropped"), std::string::npos) << r.outcome.detail;
}

TEST(VrPickPlace, ObstacleHitFails) {
  const TrialResult r = RunScenario("scenarios/vr_pick_place_b.yaml", {"operator.transport_height_m=0.07"});
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.outcome.detail.find("obstacle"), std::string::npos) << r.outcome.detail;
}

TEST(VrPickPlace, BadKeysAreNamed) {
  try {
    RunScenario("scenarios/vr_pick_place_a.yaml", {"plugins.0.mapping.alpha=-1"});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos) << e.what();
  }
}

// movel through the MuJoCo twin: straight flange line, joint speeds under the limit
TEST(UrController, MovelOnTheTwinIsStraightAndWithinSpeedLimits) {
  Trial t(LoadScenario("scenarios/vr_pick_place_a.yaml", {"plugins=[]", "operator.model=none"}));
  // the robot end's own UR controller emulation (behind the link, in front of the twin)
  auto* ur_ptr = dynamic_cast<UrController*>(dynamic_cast<TwinRobotEnd&>(t.Robot()).Controller());
  ASSERT_NE(ur_ptr, nullptr);
  UrController& ur = *ur_ptr;
  JointState s;
  ASSERT_EQ(t.Twin().Read(0, s), PortStatus::kOk);
  const Pose X0 = vr::UrForwardKinematics(s.q_rad);
  Pose X1 = X0;
  X1.translation() += Vec3(-0.05, 0.3, -0.2);
  ASSERT_EQ(ur.MoveL(0, X1), PortStatus::kOk);
  const Vec3 a = X0.translation(), u = (X1.translation() - a).normalized();
  double worst = 0;
  const RobotView& view = t.Twin().View();
  for (int k = 0; k < 3000; ++k) {
    ASSERT_TRUE(t.Loop().Step());
    const Vec3 p = view.FlangeInBase(t.Data()).translation();
    const Vec3 off = (p - a) - (p - a).dot(u) * u;
    worst = std::max(worst, off.norm());
  }
  EXPECT_LT(worst, kLineTolerance_m);
  EXPECT_LT((view.FlangeInBase(t.Data()).translation() - X1.translation()).norm(), 1e-3);
  EXPECT_LT(t.Twin().MaxSpeedRatio(), kSpeedMargin);
  EXPECT_LE(ur.MaxCommandedSpeedRatio(), 1.0 + 1e-9);
}

// eq. 7 with alpha 1 on the twin: a scripted controller moves 10 cm; the gripper moves R_hr * 10 cm
TEST(VrTeleop, AlphaOneGripperFollowsControllerDisplacement) {
  const std::string yaml = R"(robot: ur5
scene: models/scenes/ur5_pick_place_a.yaml
duration_s: 5
expect_termination: duration
operator:
  model: scripted
  keyframes:
    - {t: 0, right_hand: [0, 1.1, 0.3]}
    - {t: 0.3, right_hand: [0, 1.1, 0.3], buttons: [left_menu]}
    - {t: 0.5, right_hand: [0, 1.1, 0.3]}
    - {t: 2.0, right_hand: [0.1, 1.05, 0.25]}
    - {t: 5.0, right_hand: [0.1, 1.05, 0.25]}
plugins:
  - type: vr_teleop
    name: teleop
    mapping: {alpha: 1}
)";
  const fs::path dir = fs::path(TELETWIN_TEST_BINARY_DIR) / "vr_alpha1";
  fs::create_directories(dir);
  std::string text = yaml;
  text.replace(text.find("ur5_pick_place_a.yaml"), 21, "ur5_pick_place_a.xml");
  std::ofstream(dir / "alpha1.yaml") << text;
  Trial t(LoadScenario((dir / "alpha1.yaml").string()));
  JointState s;
  t.Twin().Read(0, s);
  const Vec3 p0 = vr::UrForwardKinematics(s.q_rad).translation();
  const TrialResult r = t.Run();
  ASSERT_EQ(r.outcome.reason, "duration");
  t.Twin().Read(0, s);
  const Vec3 p1 = vr::UrForwardKinematics(s.q_rad).translation();
  Mat3 R;
  R << 0, 0, -1, -1, 0, 0, 0, 1, 0;  // config/seed003.yaml R_hr
  const Vec3 expected = R * Vec3(0.1, -0.05, -0.05);
  EXPECT_LT(((p1 - p0) - expected).norm(), kFollowTolerance_m) << (p1 - p0).transpose() << " vs " << expected.transpose();
}

TEST(VrPickPlaceExperiment, WritesTablesDeterministically) {
  const fs::path dir = fs::path(TELETWIN_TEST_BINARY_DIR) / "vr_experiment";
  auto run = [&](const std::string& sub) {
    const std::string cmd = std::string(TELETWIN_CLI) + " experiment vr-pick-place --subjects 1 --trials 1 --seed 7 --quiet --out " +
                            (dir / sub).string() + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream f(dir / sub / "trials.csv");
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  fs::remove_all(dir);
  const std::string a = run("1"), b = run("2");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("\na,1,"), std::string::npos) << a;
  EXPECT_TRUE(fs::exists(dir / "1" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "1" / "summary.csv"));
}

}  // namespace
}  // namespace teletwin
