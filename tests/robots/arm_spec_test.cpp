// Each arm's ArmSpec (robots/<id>/<id>.cpp, the one source of its numbers) against what the MJCF
// file of the same arm says, read through RobotView, and against config/defaults.yaml's cycle.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "robots/arm.h"
#include "scenario/scenario.h"
#include "twin/mujoco_model.h"
#include "twin/robot_view.h"

namespace teletwin {
namespace {

// the MJCF compiler turns degrees into radians with its own rounding: a few ulp apart
constexpr double kSpecTol = 1e-9;

class ArmSpecTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ArmSpecTest, EqualsMjcf) {
  const Arm& arm = ArmById(GetParam());
  const ArmSpec& spec = arm.spec;
  ModelPtr m = LoadModel("models/robots/" + GetParam() + ".xml");
  RobotView view(m.get());
  const RobotInfo& info = view.Info();

  EXPECT_EQ(spec.id, info.id);
  EXPECT_EQ(spec.maker, info.maker);
  ASSERT_EQ(spec.joint_names, info.joint_names);
  ASSERT_EQ(spec.limits.Dof(), 6);
  ASSERT_EQ(info.limits.Dof(), 6);
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(spec.joint_names[i]);
    EXPECT_NEAR(spec.limits.lower_rad[i], info.limits.lower_rad[i], kSpecTol);
    EXPECT_NEAR(spec.limits.upper_rad[i], info.limits.upper_rad[i], kSpecTol);
    EXPECT_NEAR(spec.limits.max_speed_rad_s[i], info.limits.max_speed_rad_s[i], kSpecTol);
    EXPECT_NEAR(spec.limits.max_accel_rad_s2[i], info.limits.max_accel_rad_s2[i], kSpecTol);
    // the home pose is the joints' ref, i.e. qpos0
    EXPECT_NEAR(spec.home_rad[i], m->qpos0[view.QposAdr()[i]], kSpecTol);
  }
  EXPECT_NEAR(spec.gripper_open_m, info.gripper_open_m, kSpecTol);
  // the tcp site sits on the flange z axis at tcp_offset_m
  DataPtr d = MakeData(m.get());
  mj_kinematics(m.get(), d.get());
  const Pose X_FlangeTcp = view.FlangeInBase(d.get()).inverse() * view.TcpInBase(d.get());
  EXPECT_LT((X_FlangeTcp.translation() - Vec3(0, 0, spec.tcp_offset_m)).norm(), kSpecTol);
  EXPECT_LT((X_FlangeTcp.linear() - Mat3::Identity()).norm(), kSpecTol);
  // Fk agrees with the kinematics' own dimension
  EXPECT_EQ(arm.kinematics->Dof(), 6);
}

TEST_P(ArmSpecTest, ScenarioRobotCycleIsTheArmsOwn) {
  // the robot module is the one source of the cycle: config/defaults.yaml does not repeat it, and
  // a scenario that names no robot_cycle_s runs at the arm's
  const YAML::Node defaults = YAML::LoadFile("config/defaults.yaml");
  EXPECT_FALSE(defaults["robots"][GetParam()]["robot_cycle_s"].IsDefined());
  const ScenarioConfig s = LoadScenario("scenarios/smoke_" + std::string(GetParam()) + ".yaml");
  EXPECT_EQ(s.robot_cycle_s, ArmById(GetParam()).spec.cycle_s);
}

INSTANTIATE_TEST_SUITE_P(Arms, ArmSpecTest, ::testing::Values("rv2a", "ur5", "kr6"),
                         [](const auto& info) { return info.param; });

TEST(ArmRegistry, IdsAndCycles) {
  EXPECT_EQ(ArmIds(), (std::vector<std::string>{"rv2a", "ur5", "kr6"}));
  // the task's cycles: CR1 7.1 ms, UR CB 8 ms, KR C4 RSI 4 ms
  EXPECT_EQ(ArmById("rv2a").spec.cycle_s, 0.0071);
  EXPECT_EQ(ArmById("ur5").spec.cycle_s, 0.008);
  EXPECT_EQ(ArmById("kr6").spec.cycle_s, 0.004);
}

TEST(ArmRegistry, UnknownIdNamesItAndTheKnownOnes) {
  try {
    ArmById("kr16");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'kr16'"), std::string::npos) << what;
    EXPECT_NE(what.find("rv2a, ur5, kr6"), std::string::npos) << what;
  }
}

TEST(EquivalentInRange, PicksTheNearestInsideOrNone) {
  constexpr double kPi = std::numbers::pi;
  // J3 of the RV-2A: 50..170 deg; -270 deg is 90 deg
  EXPECT_NEAR(*EquivalentInRange(DegToRad(-270), 0.0, DegToRad(50), DegToRad(170)), DegToRad(90), 1e-12);
  // no equivalent of 10 deg inside 50..170 deg
  EXPECT_FALSE(EquivalentInRange(DegToRad(10), 0.0, DegToRad(50), DegToRad(170)).has_value());
  // +-360 deg: the one nearest the target
  EXPECT_NEAR(*EquivalentInRange(-0.5, 2 * kPi, -2 * kPi, 2 * kPi), -0.5 + 2 * kPi, 1e-12);
  EXPECT_NEAR(*EquivalentInRange(0.5, -5.0, -2 * kPi, 2 * kPi), 0.5 - 2 * kPi, 1e-12);
  EXPECT_NEAR(*EquivalentInRange(0.5, 0.0, -2 * kPi, 2 * kPi), 0.5, 1e-12);
  // 0.5 + 2 pi is outside +-2 pi: the target 2 pi gets 0.5
  EXPECT_NEAR(*EquivalentInRange(0.5, 2 * kPi, -2 * kPi, 2 * kPi), 0.5, 1e-12);
  // a target far outside still gives an angle inside the range
  EXPECT_NEAR(*EquivalentInRange(-0.5, 100.0, -2 * kPi, 2 * kPi), -0.5 + 2 * kPi, 1e-12);
}

}  // namespace
}  // namespace teletwin
