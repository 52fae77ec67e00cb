#pragma once
// A RobotPort seen across a network link: commands travel to the inner port through one
// LinkChannel, joint states come back through another, sampled every robot cycle. Near site is a
// link with no delay; remote site adds delay, jitter and loss (seed 000 section 4.2).

#include <variant>

#include "core/link_channel.h"
#include "robots/robot_port.h"
#include "twin/plugin.h"

namespace teletwin {

class LinkedRobotPort : public RobotPort, public Plugin {
 public:
  // borrows the inner port; state is sampled from it every state_period_s
  LinkedRobotPort(RobotPort* inner, LinkConfig config, uint64_t seed, double state_period_s, EventLog* events);

  std::string Name() const override { return "link"; }
  const RobotInfo& Info() const override { return inner_->Info(); }
  PortStatus SendJoint(double now_s, const VecX& q_target_rad) override;
  PortStatus SendCartesian(double now_s, const Pose& X_BaseFlange) override;
  PortStatus SendGripper(double now_s, double opening_m) override;
  // the latest state that has come back over the link (kNoData before the first)
  PortStatus Read(double now_s, JointState& out) override;

  // Plugin: delivers arrived commands every tick, samples state every state period
  double PeriodS() const override { return 0; }
  PluginStatus Update(TickContext& ctx) override;

  size_t CommandsLost() const { return commands_.Lost(); }
  size_t CommandsSent() const { return commands_.Sent(); }

 private:
  struct GripperCommand {
    double opening_m;
  };
  using Command = std::variant<VecX, Pose, GripperCommand>;
  RobotPort* inner_;
  LinkChannel<Command> commands_;
  LinkChannel<JointState> states_;
  double state_period_s_;
  double next_state_s_ = 0;
  EventLog* events_;
  JointState latest_;
  // scratch, reused every cycle so the link allocates nothing in steady state
  Command command_, delivered_;
  JointState sample_;
};

}  // namespace teletwin
