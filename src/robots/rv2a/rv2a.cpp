#include "robots/rv2a/rv2a.h"

namespace teletwin {

ArmSpec Rv2aSpec() {
  ArmSpec s;
  s.id = "rv2a";
  s.maker = "Mitsubishi RV-2A";
  s.joint_names = {"J1", "J2", "J3", "J4", "J5", "J6"};
  // seed 000 Table 3.4 working area (J2 convention of seed 000: -45..+135 deg)
  s.limits.lower_rad = DegToRadVec({-160, -45, 50, -160, -120, -200});
  s.limits.upper_rad = DegToRadVec({160, 135, 170, 160, 120, 200});
  // seed 000 Table 3.4 maximum speed
  s.limits.max_speed_rad_s = DegToRadVec({150, 150, 180, 240, 180, 330});
  // ESTIMATE: about 0.2 s to full speed (not published), as rv2a.xml's teletwin_max_accel_deg_s2
  s.limits.max_accel_rad_s2 = DegToRadVec({750, 750, 900, 1200, 900, 1650});
  // Mitsubishi CR1 controller: external control packets every ~7.1 ms (seed 000 section 3.4,
  // seed 001: ~141 Hz), as config/defaults.yaml robots.rv2a.robot_cycle_s
  s.cycle_s = 0.0071;
  // docs/MODELS.md: open 0.02 m per finger (40 mm gap)
  s.gripper_open_m = 0.02;
  // rv2a.xml site tcp: between the pad centres, 88 mm out of the flange
  s.tcp_offset_m = 0.088;
  // docs/MODELS.md home: gripper pointing down (the joints' ref in rv2a.xml)
  s.home_rad = {0.0, 0.0, DegToRad(90), 0.0, DegToRad(90), 0.0};
  return s;
}

SphericalWristGeometry Rv2aGeometry() {
  // docs/MODELS.md RV-2A table (mm at all joints zero): J2 through (100, 0, 350), J3 through
  // (100, 0, 600), J4/J5/J6 meet at (-30, 0, 850); J1 +z; roll axes J4, J6 +z, bend J5 +y
  SphericalWristGeometry g;
  g.j1_sign = 1.0;
  g.p_Shoulder_m = Vec3(100, 0, 350) * 1e-3;
  g.p_Elbow_m = Vec3(100, 0, 600) * 1e-3;
  g.p_WristCentre_m = Vec3(-30, 0, 850) * 1e-3;
  g.R_BaseWrist = Mat3::Identity();
  return g;
}

Arm MakeRv2aArm() {
  ArmSpec spec = Rv2aSpec();
  auto kin = std::make_unique<SphericalWristKinematics>(Rv2aGeometry(), Rv2aChain(), spec.limits.lower_rad,
                                                        spec.limits.upper_rad);
  return Arm{std::move(spec), std::move(kin)};
}

}  // namespace teletwin
