#include "plugins/cartesian_velocity.h"

#include <cmath>

namespace teletwin {

CartesianVelocity::CartesianVelocity(std::string name, CartesianVelocityConfig config, const mjModel* m, RobotPort* port,
                                     OperatorDevice* device)
    : name_(std::move(name)), config_(config), port_(port), device_(device), view_(m), scratch_(MakeData(m)) {}

void CartesianVelocity::Velocity(const std::array<double, 6>& axes, const CartesianVelocityConfig& c, Vec3& v, Vec3& w) {
  const auto dead = [&](double a) { return std::abs(a) < c.deadband ? 0.0 : a; };
  for (int k = 0; k < 3; ++k) {
    v[k] = dead(axes[k]) * c.max_linear_m_s;
    w[k] = dead(axes[3 + k]) * c.max_angular_rad_s;
  }
}

PluginStatus CartesianVelocity::Update(TickContext& ctx) {
  const double now = ctx.time_s;
  const JointState& state = port_->State();
  Vec3 v = Vec3::Zero(), w = Vec3::Zero();
  if (device_ && device_->Read(now, frame_) == DeviceStatus::kOk) Velocity(frame_.axes, config_, v, w);
  if (!state.valid || (v.isZero() && w.isZero())) {
    if (!holding_) {
      port_->Send(now, Hold{});
      ++holds_;
      holding_ = true;
    }
    return PluginStatus::kContinue;
  }
  // where the flange is now (measured joints), then where that velocity takes it in lookahead_s
  view_.WriteJoints(scratch_.get(), state.q_rad);
  mj_kinematics(view_.Model(), scratch_.get());
  const Pose X_BaseFlange = view_.FlangeInBase(scratch_.get());
  LinearMove move;
  move.X_BaseTcp = X_BaseFlange;  // the flange is the TCP (X_FlangeTcp identity)
  move.X_BaseTcp.translation() += v * config_.lookahead_s;
  const double angle = w.norm() * config_.lookahead_s;
  if (angle > 0) move.X_BaseTcp.linear() = Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix() * X_BaseFlange.linear();
  move.speed_m_s = std::max(v.norm(), 1e-3);  // a pure rotation still needs a line speed
  move.accel_m_s2 = config_.accel_m_s2;
  move.stream = true;
  port_->Send(now, move);
  holding_ = false;
  ++moving_cycles_;
  return PluginStatus::kContinue;
}

void CartesianVelocity::ReportMetrics(std::map<std::string, double>& m) const {
  m[name_ + ".moving_s"] = static_cast<double>(moving_cycles_) * config_.period_s;
  m[name_ + ".holds"] = static_cast<double>(holds_);
}

}  // namespace teletwin
