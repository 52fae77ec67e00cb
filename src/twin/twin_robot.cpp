#include "twin/twin_robot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace teletwin {
namespace {

std::string Deg(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f deg", RadToDeg(rad));
  return buf;
}

}  // namespace

TwinRobot::TwinRobot(const mjModel* m, mjData* d, EventLog* events, TwinRobotConfig config)
    : m_(m), d_(d), view_(m), config_(config), limiter_(view_.Info().limits), events_(events),
      ik_data_(mj_makeData(m), mj_deleteData) {
  view_.ReadJoints(d_, q_, qd_);
  limiter_.Reset(q_);
  v_ff_ = VecX::Zero(view_.Dof());
  // a known arm's closed-form IK (the MJCF is held to the robot module by tests/robots)
  if (const Arm* arm = FindArm(view_.Info().id); arm && arm->kinematics->Dof() == view_.Dof())
    closed_form_ = arm->kinematics.get();
}

PortStatus TwinRobot::Send(double now_s, const RobotCommand& command) {
  if (const auto* j = std::get_if<JointMove>(&command)) return SendJointTarget(now_s, j->q_rad, false);
  if (const auto* j = std::get_if<JointServo>(&command)) return SendJointTarget(now_s, j->q_rad, true);
  if (const auto* l = std::get_if<LinearMove>(&command)) return SendLinear(now_s, *l);
  if (const auto* g = std::get_if<GripperMove>(&command)) return SendGripperTarget(now_s, g->opening_m);
  return HoldHere(now_s);
}

PortStatus TwinRobot::HoldHere(double now_s) {
  if (stopped_) return PortStatus::kSafetyStop;
  // brake: the setpoint decelerates to rest under the acceleration limits
  limiter_.SetTarget(limiter_.Position());
  last_command_s_ = now_s;
  return PortStatus::kOk;
}

PortStatus TwinRobot::Deactivate(double now_s) { return HoldHere(now_s); }

PortStatus TwinRobot::Refuse(double now_s, PortStatus why, const std::string& detail) {
  if (events_) events_->Add(now_s, "command_refused", Name(), detail);
  return why;
}

PortStatus TwinRobot::SendJointTarget(double now_s, const VecX& q_target_rad, bool stream_sample) {
  const RobotInfo& info = view_.Info();
  if (stopped_) return PortStatus::kSafetyStop;
  if (q_target_rad.size() != view_.Dof())
    return Refuse(now_s, PortStatus::kRefusedInvalid,
                  "joint command has " + std::to_string(q_target_rad.size()) + " values for " +
                      std::to_string(view_.Dof()) + " joints");
  for (int i = 0; i < view_.Dof(); ++i) {
    if (!std::isfinite(q_target_rad[i]))
      return Refuse(now_s, PortStatus::kRefusedInvalid, "joint " + info.joint_names[i] + " target is not finite");
  }
  if (const int i = info.limits.FirstOutOfRange(q_target_rad); i >= 0)
    return Refuse(now_s, PortStatus::kRefusedRange,
                  "joint " + info.joint_names[i] + " target " + Deg(q_target_rad[i]) + " outside [" +
                      Deg(info.limits.lower_rad[i]) + ", " + Deg(info.limits.upper_rad[i]) + "]");
  if (stream_sample && config_.streaming) {
    // feed-forward from the last two samples, if the previous one came within a few periods
    const double gap = now_s - last_command_s_;
    if (have_last_target_ && gap > 0 && gap < 3 * config_.stream_period_s) v_ff_ = (q_target_rad - last_target_) / gap;
    else v_ff_.setZero();
    limiter_.SetStreamTarget(q_target_rad, v_ff_, config_.stream_period_s);
    last_target_ = q_target_rad;
    have_last_target_ = true;
  } else {
    limiter_.SetTarget(q_target_rad);
  }
  last_command_s_ = now_s;
  armed_ = config_.command_timeout_s > 0;
  return PortStatus::kOk;
}

std::optional<VecX> TwinRobot::SolveIk(const Pose& X_BaseFlange, const VecX& q_seed) {
  if (closed_form_) return closed_form_->Nearest(X_BaseFlange, q_seed);
  // damped least squares on a scratch copy of the state; the base pose is taken from d_
  mjData* s = ik_data_.get();
  mj_copyData(s, m_, d_);
  const Pose X_WorldBase = view_.BaseInWorld(d_);
  const Pose X_WorldTarget = X_WorldBase * X_BaseFlange;
  const JointLimits& lim = view_.Info().limits;
  VecX q = q_seed;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;
  const double lambda2 = 1e-4;  // damping near singularities (rad^2 / m^2 scale)
  for (int it = 0; it < config_.ik_max_iterations; ++it) {
    view_.WriteJoints(s, q);
    mj_kinematics(m_, s);
    mj_comPos(m_, s);
    const Pose X = X_WorldBase * view_.FlangeInBase(s);
    Vec6 err;
    err.head<3>() = X_WorldTarget.translation() - X.translation();
    const Eigen::AngleAxisd aa(X_WorldTarget.linear() * X.linear().transpose());
    err.tail<3>() = aa.axis() * aa.angle();
    if (err.head<3>().norm() < config_.ik_tolerance_m && err.tail<3>().norm() < 1e-4) {
      if (lim.FirstOutOfRange(q) >= 0) return std::nullopt;
      return q;
    }
    view_.SiteJacobian(s, view_.FlangeSite(), J);
    const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
    VecX dq = J.transpose() * JJt.ldlt().solve(err);
    q += dq;
    for (int i = 0; i < q.size(); ++i) q[i] = std::clamp(q[i], lim.lower_rad[i], lim.upper_rad[i]);
  }
  return std::nullopt;
}

PortStatus TwinRobot::SendLinear(double now_s, const LinearMove& move) {
  // the flange that puts the move's TCP on its target (a point-to-point move: no line here)
  const Pose X_BaseFlange = FlangeTarget(move);
  if (stopped_) return PortStatus::kSafetyStop;
  if (!X_BaseFlange.matrix().allFinite())
    return Refuse(now_s, PortStatus::kRefusedInvalid, "Cartesian target is not finite");
  auto q = SolveIk(X_BaseFlange, limiter_.Target());
  if (!q) {
    const Vec3 p = X_BaseFlange.translation();
    char buf[128];
    std::snprintf(buf, sizeof(buf), "no joint solution in range for flange at (%.4f, %.4f, %.4f) m", p.x(), p.y(), p.z());
    return Refuse(now_s, PortStatus::kRefusedInvalid, buf);
  }
  return SendJointTarget(now_s, *q, move.stream);
}

PortStatus TwinRobot::SendGripperTarget(double now_s, double opening_m) {
  if (!view_.HasGripper()) return PortStatus::kUnsupported;
  if (!std::isfinite(opening_m) || opening_m < 0 || opening_m > view_.Info().gripper_open_m + 1e-12) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), "gripper target %.4f m outside [0, %.4f] m", opening_m, view_.Info().gripper_open_m);
    return Refuse(now_s, PortStatus::kRefusedRange, buf);
  }
  view_.WriteGripperTarget(d_, opening_m);
  return PortStatus::kOk;
}

PortStatus TwinRobot::Read(double now_s) {
  view_.ReadJoints(d_, state_.q_rad, state_.qd_rad);
  state_.q_target_rad = limiter_.Position();  // what the servos are told (MXT JOINT, UR target_q)
  state_.gripper_m = view_.GripperPosition(d_);
  state_.stamp_s = d_->time;
  state_.valid = true;
  state_.safety_stop = stopped_;
  return stopped_ ? PortStatus::kSafetyStop : PortStatus::kOk;
}

void TwinRobot::Start(TickContext& ctx) {
  // the interpolator was reset to the state at construction; commands may already be queued
  view_.WriteServoTargets(ctx.d, limiter_.Position());
}

PluginStatus TwinRobot::Update(TickContext& ctx) {
  // the command watchdog: a streaming commander that falls silent stops the robot
  if (armed_ && !stopped_ && ctx.time_s - last_command_s_ > config_.command_timeout_s) {
    stopped_ = true;
    // brake: the new target is where the setpoint can stop, i.e. hold the current setpoint
    limiter_.SetTarget(limiter_.Position());
    if (events_) {
      char buf[128];
      std::snprintf(buf, sizeof(buf), "no command for %.1f ms (timeout %.1f ms): robot stopped",
                    (ctx.time_s - last_command_s_) * 1e3, config_.command_timeout_s * 1e3);
      events_->Add(ctx.time_s, "safety_stop", Name(), buf);
    }
  }
  limiter_.Step(ctx.period_s);
  view_.WriteServoTargets(ctx.d, limiter_.Position());
  return PluginStatus::kContinue;
}

PluginStatus TwinRobot::AfterStep(TickContext& ctx) {
  // the model-side speed monitor: what the servos actually did
  view_.ReadJoints(ctx.d, q_, qd_);
  const JointLimits& lim = view_.Info().limits;
  for (int i = 0; i < qd_.size(); ++i) {
    const double ratio = std::abs(qd_[i]) / lim.max_speed_rad_s[i];
    max_speed_ratio_ = std::max(max_speed_ratio_, ratio);
    if (ratio > config_.speed_monitor_margin && !speed_event_) {
      speed_event_ = true;  // once per trial; the metric keeps the maximum
      if (events_) {
        char buf[160];
        std::snprintf(buf, sizeof(buf), "joint %s speed %.1f deg/s above limit %.1f deg/s",
                      view_.Info().joint_names[i].c_str(), RadToDeg(std::abs(qd_[i])), RadToDeg(lim.max_speed_rad_s[i]));
        events_->Add(ctx.time_s, "speed_limit_exceeded", Name(), buf);
      }
    }
  }
  return PluginStatus::kContinue;
}

}  // namespace teletwin
