#include "robots/linked_robot_port.h"

namespace teletwin {
namespace {

// messages in flight before a ring grows (a 64-cycle backlog)
constexpr size_t kRingSlots = 64;

int Dof(const RobotPort& port) { return static_cast<int>(port.Info().joint_names.size()); }

// a state with its joint vectors sized, the prototype of the state ring's slots
JointState SizedState(int dof) {
  JointState s;
  s.q_rad = VecX::Zero(dof);
  s.qd_rad = VecX::Zero(dof);
  s.q_target_rad = VecX::Zero(dof);
  return s;
}

}  // namespace

LinkedRobotPort::LinkedRobotPort(RobotPort* robot_end, LinkConfig config, uint64_t seed, double state_period_s,
                                 EventLog* events)
    : inner_(robot_end),
      commands_(config, seed, "link/commands", kRingSlots, RobotCommandSlot(Dof(*robot_end))),
      states_(config, seed, "link/states", kRingSlots, SizedState(Dof(*robot_end))),
      state_period_s_(state_period_s), events_(events), outgoing_(Dof(*robot_end)), delivered_(Dof(*robot_end)),
      sample_(SizedState(Dof(*robot_end))) {}

PortStatus LinkedRobotPort::Activate(double now_s) {
  const PortStatus s = inner_->Activate(now_s);
  if (inner_->Read(now_s) != PortStatus::kFault) latest_ = inner_->State();
  return s;
}

PortStatus LinkedRobotPort::Send(double now_s, const RobotCommand& command) {
  outgoing_ = command;
  commands_.Send(now_s, outgoing_);
  return PortStatus::kOk;
}

PortStatus LinkedRobotPort::Read(double now_s) {
  states_.ReceiveLatest(now_s, latest_);
  return latest_.valid ? PortStatus::kOk : PortStatus::kNoData;
}

PortStatus LinkedRobotPort::Advance(double now_s) {
  // deliver every command that has arrived; the robot end records its own refusals
  while (commands_.Receive(now_s, delivered_)) inner_->Send(now_s, delivered_.Get());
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
