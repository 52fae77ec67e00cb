// Each gripper closes on its object (seed 001's 15.7 mm tube for the RV-2A, seed 003's 5 cm cube
// for the UR5, a 7 cm ball for the KR6 of seed 002), holds it against gravity by friction alone,
// and keeps it while the arm moves.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "model_test_util.h"
#include "twin/mujoco_model.h"

namespace teletwin {
namespace {

// "within a few mm of the tcp": the pads are soft (solimp width 1 mm) and the object settles
constexpr double kHoldTolerance_m = 3e-3;
constexpr double kGravity_m_s2 = 9.81;

struct GraspCase {
  std::string robot;
  std::string object_geom;  // the object's <geom> attributes
  double half_width_m;      // object half width across the pads
  double mass_kg;
};

class Gripper : public ::testing::TestWithParam<GraspCase> {};

// the inline scene: the robot file unchanged plus a free object at the home tcp, aligned with it
std::string SceneXml(const GraspCase& c, const Vec3& p, const Quat& q, const std::string& robot_file) {
  std::ostringstream xml;
  xml << "<mujoco><include file=\"" << robot_file << "\"/><worldbody>"
      << "<body name=\"object\" pos=\"" << p.x() << " " << p.y() << " " << p.z() << "\" quat=\""
      << q.w() << " " << q.x() << " " << q.y() << " " << q.z() << "\"><freejoint/>"
      << "<geom name=\"object\" " << c.object_geom << " mass=\"" << c.mass_kg
      << "\" condim=\"4\" friction=\"1 0.02 0.001\"/></body></worldbody></mujoco>";
  return xml.str();
}

TEST_P(Gripper, ClosesHoldsAndCarries) {
  namespace fs = std::filesystem;
  const GraspCase& c = GetParam();
  const std::string robot_path = test::RobotPath(c.robot);

  // the tcp pose at home, from the robot alone
  ModelPtr robot = LoadModel(robot_path);
  DataPtr rd = MakeData(robot.get());
  mj_resetDataKeyframe(robot.get(), rd.get(), test::IdOrThrow(robot.get(), mjOBJ_KEY, "home"));
  mj_kinematics(robot.get(), rd.get());
  const int tcp_r = test::IdOrThrow(robot.get(), mjOBJ_SITE, "tcp");
  const Vec3 p_tcp(Eigen::Map<const Vec3>(rd->site_xpos + 3 * tcp_r));
  const Mat3 R_tcp = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rd->site_xmat + 9 * tcp_r);
  // gravity must pull the object out of the gripper (tool pointing down at home)
  ASSERT_LT(R_tcp.col(2).z(), -0.99);

  // the scene file is written next to the test binary; the include is relative to it
  const fs::path dir = TELETWIN_TEST_BINARY_DIR;
  const std::string include = fs::relative(fs::absolute(robot_path), dir).string();
  ModelPtr m = LoadModelFromString(SceneXml(c, p_tcp, Quat(R_tcp), include), dir.string());
  DataPtr d = MakeData(m.get());
  mj_resetDataKeyframe(m.get(), d.get(), test::IdOrThrow(m.get(), mjOBJ_KEY, "home"));

  const double open = test::CustomNumeric(m.get(), "teletwin_gripper_open_m").at(0);
  const int gripper = test::IdOrThrow(m.get(), mjOBJ_ACTUATOR, "gripper");
  const int fl = m->jnt_qposadr[test::IdOrThrow(m.get(), mjOBJ_JOINT, "finger_left")];
  const int fr = m->jnt_qposadr[test::IdOrThrow(m.get(), mjOBJ_JOINT, "finger_right")];
  const int object = test::IdOrThrow(m.get(), mjOBJ_BODY, "object");
  const int tcp = test::IdOrThrow(m.get(), mjOBJ_SITE, "tcp");
  auto distance = [&] {
    return (Eigen::Map<const Vec3>(d->xpos + 3 * object) - Eigen::Map<const Vec3>(d->site_xpos + 3 * tcp)).norm();
  };

  // start open; a test hand holds the object (cancels its weight) while the fingers close
  d->qpos[fl] = d->qpos[fr] = open;
  d->ctrl[gripper] = 0.0;
  d->xfrc_applied[6 * object + 2] = c.mass_kg * kGravity_m_s2;
  for (int k = 0; k < 500; ++k) mj_step(m.get(), d.get());
  EXPECT_NEAR(d->qpos[fl], c.half_width_m, 1.5e-3) << "fingers stop at the object";
  EXPECT_NEAR(d->qpos[fr], d->qpos[fl], 0.5e-3) << "coupled fingers";

  // let go: friction alone holds it
  d->xfrc_applied[6 * object + 2] = 0.0;
  for (int k = 0; k < 500; ++k) mj_step(m.get(), d.get());
  const double settled = distance();
  EXPECT_LT(settled, kHoldTolerance_m);

  // both pads touch the object
  const int obj_geom = test::IdOrThrow(m.get(), mjOBJ_GEOM, "object");
  bool left = false, right = false;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    const int other = con.geom1 == obj_geom ? con.geom2 : (con.geom2 == obj_geom ? con.geom1 : -1);
    if (other < 0) continue;
    const std::string name = mj_id2name(m.get(), mjOBJ_GEOM, other);
    left |= name == "finger_left_pad";
    right |= name == "finger_right_pad";
  }
  EXPECT_TRUE(left && right);

  // move the arm a little: +10 deg on joint 1, +5 deg on joint 2, smooth over 1 s, then 0.5 s
  const int a1 = 0, a2 = 1;  // the arm actuators come first, in joint order
  const double c1 = d->ctrl[a1], c2 = d->ctrl[a2];
  double worst = 0;
  for (int k = 0; k < 1500; ++k) {
    const double s = std::min(1.0, k / 1000.0);
    const double blend = 0.5 - 0.5 * std::cos(std::numbers::pi * s);
    d->ctrl[a1] = c1 + DegToRad(10.0) * blend;
    d->ctrl[a2] = c2 + DegToRad(5.0) * blend;
    mj_step(m.get(), d.get());
    worst = std::max(worst, distance());
  }
  EXPECT_LT(worst, kHoldTolerance_m);
  EXPECT_EQ(test::WarningCount(d.get()), 0) << LastMujocoWarning();
  RecordProperty("settled_mm", std::to_string(settled * 1e3));
  RecordProperty("worst_mm", std::to_string(worst * 1e3));
}

INSTANTIATE_TEST_SUITE_P(
    Robots, Gripper,
    ::testing::Values(
        // seed 001: tube of 15.7 mm diameter (glass with liquid, ~30 g), axis along the approach
        GraspCase{"rv2a", "type=\"cylinder\" size=\"0.00785 0.035\"", 0.00785, 0.03},
        // seed 003: 5 cm cube (wood, ~100 g)
        GraspCase{"ur5", "type=\"box\" size=\"0.025 0.025 0.025\"", 0.025, 0.1},
        // seed 002: a ball of about 7 cm (~100 g)
        GraspCase{"kr6", "type=\"sphere\" size=\"0.035\"", 0.035, 0.1}),
    [](const auto& info) { return info.param.robot; });

}  // namespace
}  // namespace teletwin
