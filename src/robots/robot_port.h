#pragma once
// The robot seam: everything that commands a robot talks to a RobotPort, whether the robot is the
// MuJoCo twin, a twin behind a simulated network link, or a real controller driver. Like a
// ros2_control hardware component, every call returns a status and never throws in the loop.

#include <string>

#include "core/types.h"
#include "twin/robot_view.h"

namespace teletwin {

enum class PortStatus {
  kOk,               // accepted / read
  kRefusedRange,     // a joint target outside its range: refused, never clipped
  kRefusedInvalid,   // wrong size, NaN or inf, unreachable pose
  kUnsupported,      // the port cannot do this kind of command
  kNoData,           // nothing new to read (e.g. a link that lost the packet)
  kFault,            // device or driver fault
  kSafetyStop,       // the robot is stopped by a safety function
};

const char* ToString(PortStatus s);

// robot state as the port last saw it
struct JointState {
  double stamp_s = 0;   // simulation (or controller) time the state was sampled at
  VecX q_rad;           // joint positions (n)
  VecX qd_rad;          // joint velocities (n)
  double gripper_m = 0; // finger position (m)
  bool valid = false;
};

class RobotPort {
 public:
  virtual ~RobotPort() = default;
  virtual std::string Name() const = 0;
  // the arm's joints and limits
  virtual const RobotInfo& Info() const = 0;
  // joint position target (n, rad); the controller moves there under its speed limits
  virtual PortStatus SendJoint(double now_s, const VecX& q_target_rad) = 0;
  // flange pose target in the robot base frame; the controller solves the IK
  virtual PortStatus SendCartesian(double now_s, const Pose& X_BaseFlange) = 0;
  // gripper finger target (m, 0 = closed)
  virtual PortStatus SendGripper(double now_s, double opening_m) = 0;
  // latest joint state
  virtual PortStatus Read(double now_s, JointState& out) = 0;
};

}  // namespace teletwin
