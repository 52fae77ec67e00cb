#include "robots/linked_robot_port.h"

namespace teletwin {

LinkedRobotPort::LinkedRobotPort(RobotPort* robot_end, LinkConfig config, uint64_t seed, double state_period_s,
                                 EventLog* events)
    : inner_(robot_end), commands_(config, seed, "link/commands"), states_(config, seed, "link/states"),
      state_period_s_(state_period_s), events_(events) {}

PortStatus LinkedRobotPort::Activate(double now_s) {
  const PortStatus s = inner_->Activate(now_s);
  if (inner_->Read(now_s) != PortStatus::kFault) latest_ = inner_->State();
  return s;
}

PortStatus LinkedRobotPort::Send(double now_s, const RobotCommand& command) {
  commands_.Send(now_s, command);
  return PortStatus::kOk;
}

PortStatus LinkedRobotPort::Read(double now_s) {
  states_.ReceiveLatest(now_s, latest_);
  return latest_.valid ? PortStatus::kOk : PortStatus::kNoData;
}

PortStatus LinkedRobotPort::Advance(double now_s) {
  // deliver every command that has arrived; the robot end records its own refusals
  while (commands_.Receive(now_s, delivered_)) inner_->Send(now_s, delivered_);
  if (now_s + 1e-12 >= next_state_s_) {
    next_state_s_ += state_period_s_;
    if (inner_->Read(now_s) != PortStatus::kFault) {
      sample_ = inner_->State();
      states_.Send(now_s, sample_);
    }
  }
  return PortStatus::kOk;
}

}  // namespace teletwin
