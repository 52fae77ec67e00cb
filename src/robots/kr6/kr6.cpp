#include "robots/kr6/kr6.h"

namespace teletwin {

ArmSpec Kr6Spec() {
  ArmSpec s;
  s.id = "kr6";
  s.maker = "KUKA KR 6 R900 sixx";
  s.joint_names = {"A1", "A2", "A3", "A4", "A5", "A6"};
  // KUKA data sheet, KR 6 R900 sixx: ranges
  s.limits.lower_rad = DegToRadVec({-170, -190, -120, -185, -120, -350});
  s.limits.upper_rad = DegToRadVec({170, 45, 156, 185, 120, 350});
  // KUKA data sheet, KR 6 R900 sixx: speeds
  s.limits.max_speed_rad_s = DegToRadVec({360, 300, 360, 381, 388, 615});
  // ESTIMATE: about 0.2 s to full speed (not published), as kr6.xml's teletwin_max_accel_deg_s2
  s.limits.max_accel_rad_s2 = DegToRadVec({1800, 1500, 1800, 1905, 1940, 3075});
  // KUKA KR C4 RSI: 4 ms interpolation cycle, as config/defaults.yaml robots.kr6.robot_cycle_s
  s.cycle_s = 0.004;
  // docs/MODELS.md: open 0.05 m per finger (100 mm)
  s.gripper_open_m = 0.05;
  // kr6.xml site tcp: between the pad centres, 145 mm out of the flange
  s.tcp_offset_m = 0.145;
  // docs/MODELS.md home: KUKA HOME with A5 = 90 deg, gripper pointing down (the joints' ref)
  s.home_rad = {0.0, DegToRad(-90), DegToRad(90), 0.0, DegToRad(90), 0.0};
  return s;
}

SphericalWristGeometry Kr6Geometry() {
  // docs/MODELS.md KR6 table (mm at all axes zero): A1 -z through the origin, A2 +y through
  // (25, 0, 400), A3 +y through (480, 0, 400), A4/A6 -x along y = 0, z = 435, A5 +y through
  // (900, 0, 435): the wrist centre
  SphericalWristGeometry g;
  g.j1_sign = -1.0;
  g.p_Shoulder_m = Vec3(25, 0, 400) * 1e-3;
  g.p_Elbow_m = Vec3(480, 0, 400) * 1e-3;
  g.p_WristCentre_m = Vec3(900, 0, 435) * 1e-3;
  // P = Ry(-90 deg): z onto -x (A4, A6), y onto +y (A5)
  g.R_BaseWrist = Eigen::AngleAxisd(DegToRad(-90.0), Vec3::UnitY()).toRotationMatrix();
  return g;
}

Arm MakeKr6Arm() {
  ArmSpec spec = Kr6Spec();
  auto kin = std::make_unique<SphericalWristKinematics>(Kr6Geometry(), Kr6Chain(), spec.limits.lower_rad,
                                                        spec.limits.upper_rad);
  return Arm{std::move(spec), std::move(kin)};
}

}  // namespace teletwin
