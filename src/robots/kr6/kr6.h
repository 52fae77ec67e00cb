#pragma once
// KUKA KR 6 R900 sixx (KR AGILUS, seed 002): its numbers and kinematics, the one source of both
// (models/robots/kr6.xml holds the same values for MuJoCo; tests/robots checks they agree).
// KUKA's signs: A1 turns about -z, A4 and A6 about -x of the base at zero (-z of the flange for
// A6); A2 = -90 deg raises the arm vertical.
//
// Inverse kinematics: spherical wrist (A4 -x and A6 -x along y = 0, z = 435 mm, A5 +y through
// (900, 0, 435) mm at zero), robots/spherical_wrist_arm.h with P = Ry(-90 deg) (z onto -x).
// Shoulder offset a1 = 25 mm (A2 at x = 25 mm) and elbow offset 35 mm (A4 35 mm above A3).
// Branches: S+ wrist centre in front of A1 / S- reaching back over it; E+ / E- the sign of
// delta = A3 - 4.76 deg (the stretched arm has A3 = atan(35/420)); W+ A5 > 0 / W- A5 < 0.

#include "robots/arm.h"
#include "robots/spherical_wrist_arm.h"

namespace teletwin {

// the KR 6 R900 sixx's numbers (sources in kr6.cpp)
ArmSpec Kr6Spec();

// the zero-configuration geometry the closed-form IK needs (docs/MODELS.md, KR6 table)
SphericalWristGeometry Kr6Geometry();

// spec + kinematics (forward from core's Kr6Chain)
Arm MakeKr6Arm();

}  // namespace teletwin
