#pragma once
// What every robot end tells its commanders about the arm: joint names, ranges, speed and
// acceleration limits, gripper travel. The twin reads it from the model (twin/robot_view.h), a
// real driver from its robot module (robots/<id>/); both give the same numbers for one arm.

#include <string>
#include <vector>

#include "core/joint_motion_limiter.h"

namespace teletwin {

// the arm as its robot end describes it, in SI units
struct RobotInfo {
  std::string id;                        // e.g. "rv2a"
  std::string maker;                     // e.g. "Mitsubishi RV-2A"
  std::vector<std::string> joint_names;  // arm joints in order (n)
  JointLimits limits;                    // ranges, speed and acceleration limits (n)
  double gripper_open_m = 0;             // finger travel, 0 if the arm has no gripper
};

}  // namespace teletwin
