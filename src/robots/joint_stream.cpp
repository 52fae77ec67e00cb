#include "robots/joint_stream.h"

#include <cmath>
#include <cstdio>

namespace teletwin {

RobotInfo RobotInfoOf(const ArmSpec& spec) {
  RobotInfo info;
  info.id = spec.id;
  info.maker = spec.maker;
  info.joint_names = spec.joint_names;
  info.limits = spec.limits;
  info.gripper_open_m = spec.gripper_open_m;
  return info;
}

JointStream::JointStream(const RobotInfo& info, double cycle_s)
    : info_(info), cycle_s_(cycle_s), limiter_(info.limits), v_ff_(VecX::Zero(info.limits.Dof())) {
  Reset(VecX::Zero(info.limits.Dof()));
}

void JointStream::Reset(const VecX& q_rad) {
  limiter_.Reset(q_rad);
  have_servo_ = false;
}

PortStatus JointStream::Stage(const RobotCommand& command, std::string* why) {
  const JointLimits& lim = info_.limits;
  const int n = lim.Dof();
  auto name = [&](int j) { return info_.joint_names[static_cast<size_t>(j)]; };
  auto check = [&](const VecX& q, const char* what) -> PortStatus {
    if (q.size() != n) {
      *why = std::string(what) + ": " + std::to_string(q.size()) + " joints for " + std::to_string(n);
      return PortStatus::kRefusedInvalid;
    }
    if (!q.allFinite()) {
      *why = std::string(what) + ": a target is not a finite number";
      return PortStatus::kRefusedInvalid;
    }
    if (int j = lim.FirstOutOfRange(q); j >= 0) {
      *why = std::string(what) + ": joint " + name(j) + " target " + FormatNumber(q[j]) + " rad outside [" +
             FormatNumber(lim.lower_rad[j]) + ", " + FormatNumber(lim.upper_rad[j]) + "]";
      return PortStatus::kRefusedRange;
    }
    return PortStatus::kOk;
  };
  if (const auto* j = std::get_if<JointMove>(&command)) {
    if (PortStatus st = check(j->q_rad, "joint_move"); st != PortStatus::kOk) return st;
    limiter_.SetTarget(j->q_rad);
    have_servo_ = false;
    return PortStatus::kOk;
  }
  if (const auto* j = std::get_if<JointServo>(&command)) {
    if (PortStatus st = check(j->q_rad, "joint_servo"); st != PortStatus::kOk) return st;
    const VecX& from = have_servo_ ? last_servo_ : limiter_.Position();
    for (int k = 0; k < n; ++k) {
      double speed = std::abs(j->q_rad[k] - from[k]) / cycle_s_;
      if (speed > lim.max_speed_rad_s[k] * (1 + 1e-6)) {
        *why = "joint_servo: joint " + name(k) + " would move at " + FormatNumber(speed) + " rad/s, above its limit " +
               FormatNumber(lim.max_speed_rad_s[k]);
        return PortStatus::kRefusedInvalid;
      }
    }
    if (have_servo_)
      v_ff_ = (j->q_rad - last_servo_) / cycle_s_;
    else
      v_ff_.setZero();
    limiter_.SetStreamTarget(j->q_rad, v_ff_, cycle_s_);
    last_servo_ = j->q_rad;
    have_servo_ = true;
    return PortStatus::kOk;
  }
  if (std::holds_alternative<Hold>(command)) {
    limiter_.SetTarget(limiter_.Position());
    have_servo_ = false;
    return PortStatus::kOk;
  }
  *why = std::string(CommandName(command)) + ": not available on this controller's joint interface";
  return PortStatus::kUnsupported;
}

const VecX& JointStream::Next() {
  limiter_.Step(cycle_s_);
  return limiter_.Position();
}

}  // namespace teletwin
