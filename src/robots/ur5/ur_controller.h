#pragma once
// Emulation of the UR controller's motion commands at the robot end, behind the link (seed 003
// sends every target "with movel command by URScript"): a RobotPort in front of the twin that
// takes LinearMove commands, runs vr::Movel every control cycle (UR CB: 8 ms) under the tool speed
// v and acceleration a the command carries, on a line of the TCP the command carries (its
// X_FlangeTcp, as set_tcp sets a UR's active TCP; the flange when identity), solves each sample's
// flange pose X_BaseTcp X_FlangeTcp^-1 with the closed-form UR5 IK
// (nearest solution; joint speed limits kept by shortening the step) and sends the joint setpoint
// to the port behind it (the twin, whose Send enforces ranges and speed limits again) as a joint
// stream sample. Joint and gripper commands pass through unchanged; Hold stops the move.
//
//   LinearMove{stream = false}  one movel of the TCP from the current setpoint to X, ends at rest
//                               on X;
//   LinearMove{stream = true}   a stream, one target per cycle (the seed's teleoperation): each
//                               replaces the running move by a new TCP line from the current
//                               setpoint to X, carrying the current TCP speed (a new URScript movel
//                               interrupting the previous one).
// The last move's TCP stays the active one (Tcp()): Hold brakes it there.
// The same emulation is what a UR controller emulator would expose on real sockets. Every call
// returns a status and never throws. Pure code (no MuJoCo).

#include <map>
#include <string>

#include "core/event_log.h"
#include "robots/ur5/movel.h"
#include "robots/ur5/ur5_ik.h"
#include "robots/robot_port.h"

namespace teletwin {

// parameters of the UR controller emulation
struct UrControllerConfig {
  vr::MovelConfig movel{};  // period, tool limits; joint speed limits are taken from the port
  vr::UrDh dh{};            // kinematics of the arm (UR5 defaults)
};

// the UR5 controller emulation's parameters at a controller cycle: the tool's angular limits (not
// in seed 003, chosen: about 1 rad/s and 4 rad/s^2, kept at the 57.3 deg/s and 229.2 deg/s^2 the
// seed 003 trials have always run with); the line's v and a come with each movel
UrControllerConfig Ur5ControllerDefaults(double cycle_s);

class UrController : public ControllerEmulation {
 public:
  // borrows the inner port (and the event log, may be null); throws std::invalid_argument when
  // the inner arm is not a 6-joint arm or the movel config is bad
  UrController(RobotPort* inner, UrControllerConfig config, EventLog* events,
               std::string name = "ur_controller");

  // RobotPort: a LinearMove is a MoveL or ServoL; a joint command cancels any movel and passes
  // through; the state is the controller's own (the twin behind it)
  std::string Name() const override { return name_; }
  const RobotInfo& Info() const override { return inner_->Info(); }
  PortStatus Activate(double now_s) override { return inner_->Activate(now_s); }
  PortStatus Deactivate(double now_s) override;
  using RobotPort::Read;
  PortStatus Read(double now_s) override { return inner_->Read(now_s); }
  const JointState& State() const override { return inner_->State(); }
  PortStatus Send(double now_s, const RobotCommand& command) override;

  // starts a movel of the TCP X_Flange_tcp (flange frame; identity: the flange) from the current
  // setpoint to its target (base frame); kRefusedInvalid (with an event) when the target is not
  // reachable, kNoData before the first robot state
  PortStatus MoveL(double now_s, const Pose& X_Base_tcp_target, const Pose& X_Flange_tcp = Pose::Identity());
  // streaming target (one per cycle): replaces the running move, carrying the TCP speed
  PortStatus ServoL(double now_s, const Pose& X_Base_tcp_target, const Pose& X_Flange_tcp = Pose::Identity());
  // holds: the current setpoint becomes the target (decelerating a running move to rest)
  PortStatus Hold(double now_s);
  // one control cycle: advances the move and sends the joint setpoint to the inner port
  PortStatus Cycle(double now_s);

  // RobotProcess: Cycle every movel period, after the link has delivered
  double PeriodS() const override { return config_.movel.period_s; }
  PortStatus Advance(double now_s) override { return Cycle(now_s); }
  void ReportMetrics(std::map<std::string, double>& metrics) const override;

  // the last movel sample (joint setpoint, commanded flange and TCP poses, status)
  const vr::MovelSample& Last() const { return movel_.Last(); }
  // the active TCP: the last move's (flange frame; identity before the first)
  const Pose& Tcp() const { return movel_.Tcp(); }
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
  PortStatus PassJoint(double now_s, const RobotCommand& command, const VecX& q_target_rad);
  PortStatus Start(double now_s, const Pose& X_target, double initial_speed_m_s, const Pose& X_Flange_tcp);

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
};

}  // namespace teletwin
