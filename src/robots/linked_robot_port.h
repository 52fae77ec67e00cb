#pragma once
// A RobotPort seen across a network link: the commander's typed commands travel to the robot
// end's port through one LinkChannel (what a real network carries: URScript, an MXT packet),
// joint states come back through another, sampled every robot cycle. Near site is a link with no
// delay; remote site adds delay, jitter and loss (seed 000 section 4.2).

#include "core/event_log.h"
#include "core/link_channel.h"
#include "robots/robot_port.h"

namespace teletwin {

class LinkedRobotPort : public RobotPort, public RobotProcess {
 public:
  // borrows the robot end's port; state is sampled from it every state_period_s
  LinkedRobotPort(RobotPort* robot_end, LinkConfig config, uint64_t seed, double state_period_s, EventLog* events);

  std::string Name() const override { return "link"; }
  const RobotInfo& Info() const override { return inner_->Info(); }
  // the robot end's state at activation is known before the trial starts (a connection's
  // handshake), so State() is valid from the first cycle
  PortStatus Activate(double now_s) override;
  using RobotPort::Read;
  // takes in the latest state that has come back over the link (kNoData before the first)
  PortStatus Read(double now_s) override;
  const JointState& State() const override { return latest_; }
  // the command goes onto the wire at once (stamped now_s)
  PortStatus Send(double now_s, const RobotCommand& command) override;

  // RobotProcess: every tick, delivers the commands that have arrived and samples the state
  // every state period
  double PeriodS() const override { return 0; }
  PortStatus Advance(double now_s) override;

  size_t CommandsLost() const { return commands_.Lost(); }
  // the last command put onto the link (Hold before the first)
  const RobotCommand& LastSent() const { return outgoing_.Get(); }
  size_t CommandsSent() const { return commands_.Sent(); }

 private:
  RobotPort* inner_;
  LinkChannel<RobotCommandSlot> commands_;  // slots keep every command kind's storage
  LinkChannel<JointState> states_;
  double state_period_s_;
  double next_state_s_ = 0;
  EventLog* events_;
  JointState latest_;
  // scratch, reused every cycle so the link allocates nothing in steady state
  RobotCommandSlot outgoing_, delivered_;
  JointState sample_;
};

}  // namespace teletwin
