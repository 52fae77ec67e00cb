#include "robots/linked_robot_port.h"

namespace teletwin {

LinkedRobotPort::LinkedRobotPort(RobotPort* inner, LinkConfig config, uint64_t seed, double state_period_s,
                                 EventLog* events)
    : inner_(inner), commands_(config, seed, "link/commands"), states_(config, seed, "link/states"),
      state_period_s_(state_period_s), events_(events) {}

PortStatus LinkedRobotPort::SendJoint(double now_s, const VecX& q_target_rad) {
  // assign into the scratch command's own vector (no allocation for a vector of the same size)
  if (auto* q = std::get_if<VecX>(&command_)) *q = q_target_rad;
  else command_ = q_target_rad;
  commands_.Send(now_s, command_);
  return PortStatus::kOk;
}

PortStatus LinkedRobotPort::SendCartesian(double now_s, const Pose& X_BaseFlange) {
  command_ = X_BaseFlange;
  commands_.Send(now_s, command_);
  return PortStatus::kOk;
}

PortStatus LinkedRobotPort::SendGripper(double now_s, double opening_m) {
  command_ = GripperCommand{opening_m};
  commands_.Send(now_s, command_);
  return PortStatus::kOk;
}

PortStatus LinkedRobotPort::Read(double now_s, JointState& out) {
  states_.ReceiveLatest(now_s, latest_);
  if (!latest_.valid) return PortStatus::kNoData;
  out = latest_;
  return PortStatus::kOk;
}

PluginStatus LinkedRobotPort::Update(TickContext& ctx) {
  // deliver every command that has arrived; the inner port records its own refusals
  while (commands_.Receive(ctx.time_s, delivered_)) {
    if (auto* q = std::get_if<VecX>(&delivered_)) inner_->SendJoint(ctx.time_s, *q);
    else if (auto* X = std::get_if<Pose>(&delivered_)) inner_->SendCartesian(ctx.time_s, *X);
    else inner_->SendGripper(ctx.time_s, std::get<GripperCommand>(delivered_).opening_m);
  }
  if (ctx.time_s + 1e-12 >= next_state_s_) {
    next_state_s_ += state_period_s_;
    if (inner_->Read(ctx.time_s, sample_) != PortStatus::kFault) states_.Send(ctx.time_s, sample_);
  }
  return PluginStatus::kContinue;
}

}  // namespace teletwin
