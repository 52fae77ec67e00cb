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

bool IsExactIdentity(const Pose& X) { return X.matrix() == Pose::Identity().matrix(); }

Pose FlangeTarget(const Pose& X_BaseTcp, const Pose& X_FlangeTcp) {
  if (IsExactIdentity(X_FlangeTcp)) return X_BaseTcp;
  return X_BaseTcp * X_FlangeTcp.inverse();
}

Pose FlangeTarget(const LinearMove& move) { return FlangeTarget(move.X_BaseTcp, move.X_FlangeTcp); }

Pose TcpPose(const Pose& X_BaseFlange, const Pose& X_FlangeTcp) {
  return IsExactIdentity(X_FlangeTcp) ? X_BaseFlange : X_BaseFlange * X_FlangeTcp;
}

}  // namespace teletwin
