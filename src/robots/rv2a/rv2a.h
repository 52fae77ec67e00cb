#pragma once
// Mitsubishi RV-2A (seeds 000 and 001): its numbers and kinematics, the one source of both
// (models/robots/rv2a.xml holds the same values for MuJoCo; tests/robots checks they agree).
// Joint signs of seed 000 Table 3.4 (J2 -45..+135 deg, positive J2 tilts the upper arm forward;
// seed 001 Table 1's J2 is -J2 here).
//
// Inverse kinematics: spherical wrist (J4 +z, J5 +y, J6 +z meet at (-30, 0, 850) mm at zero),
// robots/spherical_wrist_arm.h. Branches: S+ wrist centre in front of J1 / S- reaching back;
// E+ / E- the sign of delta = J3 - 27.47 deg (the stretched arm has J3 = atan(130/250)); J3's
// range 50..170 deg admits only E+ (E- solutions are listed with within_limits false);
// W+ J5 > 0 / W- J5 < 0.

#include "robots/arm.h"
#include "robots/spherical_wrist_arm.h"

namespace teletwin {

// the RV-2A's numbers (sources in rv2a.cpp)
ArmSpec Rv2aSpec();

// the zero-configuration geometry the closed-form IK needs (docs/MODELS.md, RV-2A table)
SphericalWristGeometry Rv2aGeometry();

// spec + kinematics (forward from core's Rv2aChain)
Arm MakeRv2aArm();

}  // namespace teletwin
