#pragma once
// Emulation of the UR controller's movel (seed 003 sends every target "with movel command by
// URScript"): a RobotPort decorator that accepts Cartesian flange targets, runs vr::Movel every
// control cycle (UR CB: 8 ms) under the tool speed/acceleration limits, solves each sample with
// the closed-form UR5 IK (nearest solution; joint speed limits kept by shortening the step) and
// sends the joint setpoint to the port behind it (the link or the twin, whose SendJoint enforces
// ranges and speed limits again). Joint and gripper commands pass through unchanged.
//
// Two ways to command it:
//   MoveL(X)   one movel from the current setpoint to X, ends at rest on X;
//   ServoL(X)  a stream, one target per cycle (the seed's teleoperation): each call replaces the
//              running move by a new line from the current setpoint to X, carrying the current
//              tool speed (a new URScript movel interrupting the previous one).
// Every call returns a status and never throws.

#include <string>

#include "core/event_log.h"
#include "core/vr/movel.h"
#include "core/vr/ur5_ik.h"
#include "robots/robot_port.h"
#include "twin/plugin.h"

namespace teletwin {

// parameters of the UR controller emulation
struct UrControllerConfig {
  vr::MovelConfig movel{};  // period, tool limits; joint speed limits are taken from the port
  vr::UrDh dh{};            // kinematics of the arm (UR5 defaults)
};

class UrController : public RobotPort, public Plugin {
 public:
  // borrows the inner port (and the event log, may be null); throws std::invalid_argument when
  // the inner arm is not a 6-joint arm or the movel config is bad
  UrController(RobotPort* inner, UrControllerConfig config, EventLog* events,
               std::string name = "ur_controller");

  // RobotPort: SendCartesian is a MoveL; SendJoint cancels any movel and passes through
  std::string Name() const override { return name_; }
  const RobotInfo& Info() const override { return inner_->Info(); }
  PortStatus SendJoint(double now_s, const VecX& q_target_rad) override;
  PortStatus SendCartesian(double now_s, const Pose& X_BaseFlange) override { return MoveL(now_s, X_BaseFlange); }
  PortStatus SendGripper(double now_s, double opening_m) override { return inner_->SendGripper(now_s, opening_m); }
  PortStatus Read(double now_s, JointState& out) override { return inner_->Read(now_s, out); }

  // starts a movel from the current setpoint to the flange target (base frame); kRefusedInvalid
  // (with an event) when the target is not reachable, kNoData before the first robot state
  PortStatus MoveL(double now_s, const Pose& X_Base_flange_target);
  // streaming target (one per cycle): replaces the running move, carrying the tool speed
  PortStatus ServoL(double now_s, const Pose& X_Base_flange_target);
  // holds: the current setpoint becomes the target (decelerating a running move to rest)
  PortStatus Hold(double now_s);
  // one control cycle: advances the move and sends the joint setpoint to the inner port
  PortStatus Cycle(double now_s);

  // Plugin (when it runs on the loop by itself): Cycle every movel period
  double PeriodS() const override { return config_.movel.period_s; }
  PluginStatus Update(TickContext& ctx) override;
  void ReportMetrics(std::map<std::string, double>& metrics) const override;

  // the last movel sample (joint setpoint, commanded flange pose, status)
  const vr::MovelSample& Last() const { return movel_.Last(); }
  // commanded joint setpoint (6) [rad]; valid once HasSetpoint()
  const vr::Joint6& Setpoint() const { return q_cmd_; }
  bool HasSetpoint() const { return have_q_; }
  // largest commanded |qd_i| / limit_i seen so far
  double MaxCommandedSpeedRatio() const { return max_cmd_speed_ratio_; }
  // cycles whose step was shortened for a joint speed limit
  long JointLimitedCycles() const { return joint_limited_cycles_; }
  long UnreachableTargets() const { return unreachable_; }
  const UrControllerConfig& Config() const { return config_; }

 private:
  bool EnsureSetpoint(double now_s);
  PortStatus Start(double now_s, const Pose& X_target, double initial_speed_m_s);

  RobotPort* inner_;
  UrControllerConfig config_;
  EventLog* events_;
  std::string name_;
  vr::Movel movel_;
  vr::Joint6 q_cmd_ = vr::Joint6::Zero();
  bool have_q_ = false;
  bool active_ = false;            // a movel is running or holding
  bool unreachable_event_ = false;  // one event per run of unreachable targets
  double max_cmd_speed_ratio_ = 0;
  long joint_limited_cycles_ = 0;
  long unreachable_ = 0;
  VecX q_send_;  // (6) the last setpoint sent
  bool sent_once_ = false;
  JointState state_;
};

}  // namespace teletwin
