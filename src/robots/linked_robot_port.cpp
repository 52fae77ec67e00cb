#include "robots/linked_robot_port.h"

namespace teletwin {

LinkedRobotPort::LinkedRobotPort(RobotPort* inner, LinkConfig config, uint64_t seed, double state_period_s,
                                 EventLog* events)
    : inner_(inner), commands_(config, seed, "link/commands"), states_(config, seed, "link/states"),
      state_period_s_(state_period_s), events_(events) {}

PortStatus LinkedRobotPort::SendJoint(double now_s, const VecX& q_target_rad) {
  commands_.Send(now_s, Command{q_target_rad});
  return PortStatus::kOk;
}

PortStatus LinkedRobotPort::SendCartesian(double now_s, const Pose& X_BaseFlange) {
  commands_.Send(now_s, Command{X_BaseFlange});
  return PortStatus::kOk;
}

PortStatus LinkedRobotPort::SendGripper(double now_s, double opening_m) {
  commands_.Send(now_s, Command{GripperCommand{opening_m}});
  return PortStatus::kOk;
}

PortStatus LinkedRobotPort::Read(double now_s, JointState& out) {
  if (auto s = states_.ReceiveLatest(now_s)) latest_ = std::move(*s);
  if (!latest_.valid) return PortStatus::kNoData;
  out = latest_;
  return PortStatus::kOk;
}

PluginStatus LinkedRobotPort::Update(TickContext& ctx) {
  // deliver every command that has arrived; the inner port records its own refusals
  while (auto c = commands_.Receive(ctx.time_s)) {
    if (auto* q = std::get_if<VecX>(&*c)) inner_->SendJoint(ctx.time_s, *q);
    else if (auto* X = std::get_if<Pose>(&*c)) inner_->SendCartesian(ctx.time_s, *X);
    else inner_->SendGripper(ctx.time_s, std::get<GripperCommand>(*c).opening_m);
  }
  if (ctx.time_s + 1e-12 >= next_state_s_) {
    next_state_s_ += state_period_s_;
    JointState s;
    if (inner_->Read(ctx.time_s, s) != PortStatus::kFault) states_.Send(ctx.time_s, std::move(s));
  }
  return PluginStatus::kContinue;
}

}  // namespace teletwin
