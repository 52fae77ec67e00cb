#pragma once
// The MuJoCo twin of a robot controller (the robot end of driver `twin`): a RobotPort whose
// commands go through the controller's checks (ranges: refuse with an event, never clip) and its
// interpolator (JointMotionLimiter: speed and acceleration limits) before they reach the model's
// position servos, and a Plugin that runs the interpolator every physics tick. JointMove is a
// point-to-point move; JointServo a stream sample (tracked with feed-forward in streaming mode);
// LinearMove is solved by damped least squares onto a joint target (a controller emulation such
// as the UR's movel sits in front of the twin for real line moves); Hold brakes to rest.
// A streaming commander arms a command watchdog: with no command for command_timeout_s the robot
// brakes to a stop and records a safety event.

#include <memory>
#include <optional>

#include "core/joint_motion_limiter.h"
#include "robots/arm.h"
#include "robots/robot_port.h"
#include "twin/plugin.h"
#include "twin/robot_view.h"

namespace teletwin {

struct TwinRobotConfig {
  double command_timeout_s = 0;       // 0: watchdog off; else stop when no command for this long
  double speed_monitor_margin = 1.05; // measured joint speed above margin x limit raises an event
  // streaming interface (like the RV-2A's real-time external control or UR servoj): joint
  // commands are samples of a trajectory arriving every stream_period_s; the interpolator tracks
  // them with velocity feed-forward instead of stopping on each. Off: point-to-point moves.
  bool streaming = false;
  double stream_period_s = 0.008;
  int ik_max_iterations = 200;        // for LinearMove on an arm without closed-form IK (damped least squares)
  double ik_tolerance_m = 1e-5;
};

class TwinRobot : public RobotPort, public Plugin {
 public:
  // borrows m and d; the robot starts at rest at the joint positions in d
  TwinRobot(const mjModel* m, mjData* d, EventLog* events, TwinRobotConfig config = {});

  // RobotPort
  std::string Name() const override { return "robot:" + view_.Info().id; }
  const RobotInfo& Info() const override { return view_.Info(); }
  PortStatus Deactivate(double now_s) override;
  using RobotPort::Read;
  PortStatus Read(double now_s) override;
  const JointState& State() const override { return state_; }
  PortStatus Send(double now_s, const RobotCommand& command) override;

  // Plugin: runs every physics tick
  double PeriodS() const override { return 0; }
  void Start(TickContext& ctx) override;
  PluginStatus Update(TickContext& ctx) override;
  PluginStatus AfterStep(TickContext& ctx) override;

  const RobotView& View() const { return view_; }
  const JointMotionLimiter& Interpolator() const { return limiter_; }
  // largest measured |qd_i| / limit_i seen so far
  double MaxSpeedRatio() const { return max_speed_ratio_; }
  bool Stopped() const { return stopped_; }
  // solves the IK for a flange pose near q_seed: the arm's closed form (robots/<id>) when its
  // robot module has one, the nearest in-range branch; otherwise damped least squares on the
  // model. nullopt when no solution lies in range
  std::optional<VecX> SolveIk(const Pose& X_BaseFlange, const VecX& q_seed);
  // whether SolveIk uses a closed form
  bool HasClosedFormIk() const { return closed_form_ != nullptr; }

 private:
  PortStatus Refuse(double now_s, PortStatus why, const std::string& detail);
  PortStatus SendJointTarget(double now_s, const VecX& q_target_rad, bool stream_sample);
  PortStatus SendLinear(double now_s, const LinearMove& move);
  PortStatus SendGripperTarget(double now_s, double opening_m);
  PortStatus HoldHere(double now_s);
  const mjModel* m_;
  mjData* d_;
  RobotView view_;
  TwinRobotConfig config_;
  JointMotionLimiter limiter_;
  EventLog* events_ = nullptr;
  double last_command_s_ = 0;
  VecX last_target_;         // previous streamed sample (n)
  bool have_last_target_ = false;
  bool armed_ = false;       // watchdog armed by the first command
  bool stopped_ = false;     // safety stop latched
  double max_speed_ratio_ = 0;
  bool speed_event_ = false;
  VecX q_, qd_;              // scratch (n)
  VecX v_ff_;                // scratch: stream feed-forward velocity (n)
  JointState state_;         // the last Read
  std::unique_ptr<mjData, void (*)(mjData*)> ik_data_;  // scratch data for the IK
  const ArmKinematics* closed_form_ = nullptr;           // the robot module's, if any
};

}  // namespace teletwin
