#include "robots/robot_port.h"

namespace teletwin {

const char* ToString(PortStatus s) {
  switch (s) {
    case PortStatus::kOk: return "ok";
    case PortStatus::kRefusedRange: return "refused_range";
    case PortStatus::kRefusedInvalid: return "refused_invalid";
    case PortStatus::kUnsupported: return "unsupported";
    case PortStatus::kNoData: return "no_data";
    case PortStatus::kFault: return "fault";
    case PortStatus::kSafetyStop: return "safety_stop";
    case PortStatus::kInactive: return "inactive";
  }
  return "unknown";
}

const char* CommandName(const RobotCommand& c) {
  struct Name {
    const char* operator()(const JointMove&) const { return "joint_move"; }
    const char* operator()(const JointServo&) const { return "joint_servo"; }
    const char* operator()(const LinearMove&) const { return "linear_move"; }
    const char* operator()(const GripperMove&) const { return "gripper"; }
    const char* operator()(const Hold&) const { return "hold"; }
  };
  return std::visit(Name{}, c);
}

}  // namespace teletwin

namespace teletwin {

bool IsExactIdentity(const Pose& X) { return X.matrix() == Pose::Identity().matrix(); }

Pose FlangeTarget(const LinearMove& move) {
  if (IsExactIdentity(move.X_FlangeTcp)) return move.X_BaseTcp;
  return move.X_BaseTcp * move.X_FlangeTcp.inverse();
}

}  // namespace teletwin
