#include "robots/ur5/ur_controller.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace teletwin {
namespace {

// the movel config with the arm's own joint speed limits and ranges
UrControllerConfig WithArmLimits(UrControllerConfig c, const RobotInfo& info) {
  if (info.joint_names.size() != 6)
    throw std::invalid_argument("UrController: arm '" + info.id + "' has " + std::to_string(info.joint_names.size()) +
                                " joints, a UR arm has 6");
  for (int i = 0; i < 6; ++i) {
    c.movel.joint_speed_limit_rad_s[i] = info.limits.max_speed_rad_s[i];
    c.movel.range.lower_rad[i] = info.limits.lower_rad[i];
    c.movel.range.upper_rad[i] = info.limits.upper_rad[i];
  }
  return c;
}

}  // namespace

UrController::UrController(RobotPort* inner, UrControllerConfig config, EventLog* events, std::string name)
    : inner_(inner), config_(WithArmLimits(config, inner->Info())), events_(events), name_(std::move(name)),
      movel_(config_.movel, config_.dh), q_send_(6) {}

bool UrController::EnsureSetpoint(double now_s) {
  if (have_q_) return true;
  if (inner_->Read(now_s) != PortStatus::kOk) return false;
  const JointState& state = inner_->State();
  if (!state.valid || state.q_rad.size() != 6) return false;
  q_cmd_ = state.q_rad;
  have_q_ = true;
  return true;
}

PortStatus UrController::Send(double now_s, const RobotCommand& command) {
  if (const auto* l = std::get_if<LinearMove>(&command)) {
    if (!movel_.SetToolLimits(l->speed_m_s, l->accel_m_s2)) {
      char buf[128];
      std::snprintf(buf, sizeof(buf), "movel v %.4g m/s, a %.4g m/s^2: both must be positive", l->speed_m_s, l->accel_m_s2);
      if (events_) events_->Add(now_s, "command_refused", name_, buf);
      return PortStatus::kRefusedInvalid;
    }
    return l->stream ? ServoL(now_s, l->X_BaseTcp, l->X_FlangeTcp) : MoveL(now_s, l->X_BaseTcp, l->X_FlangeTcp);
  }
  if (const auto* j = std::get_if<JointMove>(&command)) return PassJoint(now_s, command, j->q_rad);
  if (const auto* j = std::get_if<JointServo>(&command)) return PassJoint(now_s, command, j->q_rad);
  if (std::holds_alternative<teletwin::Hold>(command)) return Hold(now_s);
  return inner_->Send(now_s, command);
}

PortStatus UrController::Deactivate(double now_s) {
  Hold(now_s);
  return inner_->Deactivate(now_s);
}

PortStatus UrController::PassJoint(double now_s, const RobotCommand& command, const VecX& q_target_rad) {
  active_ = false;
  const PortStatus st = inner_->Send(now_s, command);
  if (st == PortStatus::kOk && q_target_rad.size() == 6) {
    // the next movel starts where this joint move ends
    q_cmd_ = q_target_rad;
    have_q_ = true;
  }
  return st;
}

PortStatus UrController::Start(double now_s, const Pose& X_target, double initial_speed_m_s, const Pose& X_Flange_tcp) {
  if (!X_target.matrix().allFinite() || !X_Flange_tcp.matrix().allFinite()) {
    if (events_) events_->Add(now_s, "command_refused", name_, "movel target is not finite");
    return PortStatus::kRefusedInvalid;
  }
  if (!EnsureSetpoint(now_s)) return PortStatus::kNoData;
  const vr::MovelStatus st = movel_.Start(q_cmd_, X_target, initial_speed_m_s, X_Flange_tcp);
  if (st == vr::MovelStatus::kStoppedUnreachable) {
    ++unreachable_;
    if (!unreachable_event_ && events_) {
      const Vec3 p = X_target.translation();
      char buf[160];
      std::snprintf(buf, sizeof(buf), "movel target (%.4f, %.4f, %.4f) m of the TCP is not reachable: holding", p.x(), p.y(), p.z());
      events_->Add(now_s, "command_refused", name_, buf);
    }
    unreachable_event_ = true;
    // hold where we are: a zero-length move to the current setpoint
    movel_.Start(q_cmd_, movel_.TcpPose(q_cmd_), 0.0, X_Flange_tcp);
    active_ = true;
    return PortStatus::kRefusedInvalid;
  }
  unreachable_event_ = false;
  active_ = true;
  return PortStatus::kOk;
}

PortStatus UrController::MoveL(double now_s, const Pose& X_Base_tcp_target, const Pose& X_Flange_tcp) {
  return Start(now_s, X_Base_tcp_target, 0.0, X_Flange_tcp);
}

PortStatus UrController::ServoL(double now_s, const Pose& X_Base_tcp_target, const Pose& X_Flange_tcp) {
  // the new line starts with the speed the TCP has now
  const bool moving = active_ && (movel_.Last().status == vr::MovelStatus::kMoving ||
                                  movel_.Last().status == vr::MovelStatus::kBlending);
  return Start(now_s, X_Base_tcp_target, moving ? movel_.Last().tool_speed_m_s : 0.0, X_Flange_tcp);
}

PortStatus UrController::Hold(double now_s) {
  if (!EnsureSetpoint(now_s)) return PortStatus::kNoData;
  // braking along the current line would need the remaining profile; a stream target at the
  // setpoint stops within one cycle's worth of speed, which the twin's limiter smooths
  const Pose tcp = movel_.Tcp();  // a copy: Start replaces the move's
  return Start(now_s, movel_.TcpPose(q_cmd_), 0.0, tcp);
}

PortStatus UrController::Cycle(double now_s) {
  if (!active_) return PortStatus::kOk;
  const vr::MovelSample& s = movel_.Step();
  if (s.joint_speed_limited) ++joint_limited_cycles_;
  for (int i = 0; i < 6; ++i)
    max_cmd_speed_ratio_ = std::max(max_cmd_speed_ratio_, std::abs(s.qd_rad_s[i]) / config_.movel.joint_speed_limit_rad_s[i]);
  q_cmd_ = s.q_rad;
  // an unchanged setpoint is not sent again: the twin's JointMotionLimiter::SetTarget computes
  // 0 * inf = NaN for a target equal to its resting setpoint on every joint (reported upstream)
  bool same = sent_once_;
  for (int i = 0; i < 6; ++i) {
    same = same && q_send_[i] == q_cmd_[i];
    q_send_[i] = q_cmd_[i];
  }
  if (same) return PortStatus::kOk;
  sent_once_ = true;
  return inner_->SendServo(now_s, q_send_);
}

void UrController::ReportMetrics(std::map<std::string, double>& metrics) const {
  metrics[name_ + ".max_commanded_speed_ratio"] = max_cmd_speed_ratio_;
  metrics[name_ + ".joint_limited_cycles"] = static_cast<double>(joint_limited_cycles_);
  metrics[name_ + ".unreachable_targets"] = static_cast<double>(unreachable_);
}

UrControllerConfig Ur5ControllerDefaults(double cycle_s) {
  UrControllerConfig c;
  c.movel.period_s = cycle_s;
  c.movel.tool_angular_speed_rad_s = DegToRad(57.3);
  c.movel.tool_angular_accel_rad_s2 = DegToRad(229.2);
  return c;
}

}  // namespace teletwin
