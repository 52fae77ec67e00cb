#include "seeds/seed000/jog_plugin.h"

#include "devices/drivers/keyboard.h"

#include <cmath>

namespace teletwin::vms {

JogPlugin::JogPlugin(std::string name, JogPluginConfig config, const mjModel* m, RobotPort* port,
                     std::unique_ptr<JogOperator> op)
    : name_(std::move(name)), config_(config), port_(port), op_(std::move(op)), seen_(m), cmd_(m) {
  const int n = seen_.View().Dof();
  q_cmd_ = VecX::Zero(n);
  dq_ = VecX::Zero(n);
  J_.resize(6, n);
}

PluginStatus JogPlugin::Update(TickContext& ctx) {
  const double now = ctx.time_s;
  state_ = port_->State();  // taken in by the loop this cycle
  if (!state_.valid) return PluginStatus::kContinue;
  const RobotView& view = cmd_.View();
  const int tcp = view.TcpSite() >= 0 ? view.TcpSite() : view.FlangeSite();
  if (!started_) {
    // the jog reference starts where the robot is
    q_cmd_ = state_.q_rad;
    cmd_.SetJoints(q_cmd_);
    const mjtNum* xm = cmd_.Data()->site_xmat + 9 * tcp;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_hold_(r, c) = xm[3 * r + c];
    started_ = true;
  }
  // the operator looks at the robot (fed back over the link) and holds keys
  seen_.SetJoints(state_.q_rad);
  Vec3 keys = Vec3::Zero();
  double speed = 0;
  int joint_key = 0;
  if (device_) {
    // a person at the keyboard: the held keys as the device reports them (none while it is silent
    // or at fault)
    if (device_->Read(now, frame_) == DeviceStatus::kOk) {
      const std::array<int, 3> d = JogDirections(frame_.buttons);
      keys = Vec3(d[0], d[1], d[2]);
      speed = (frame_.buttons & kButtonJogFine) ? device_fine_speed_m_s_ : device_jog_speed_m_s_;
      device_presses_ += __builtin_popcount(frame_.buttons & ~device_buttons_ & 0x3F000000u);
      device_buttons_ = frame_.buttons;
    }
  } else {
    op_->Update(now, seen_.TcpWorld());
    keys = op_->Keys();
    speed = op_->Speed();
    joint_key = op_->JointKey();
  }
  if (joint_key != 0) {
    // joint jog of J1 (section 4.2: "each joint at a time") under its speed limit and range; the
    // XYZ jog then keeps the orientation the swing left
    jog_time_s_ += config_.period_s;
    const JointLimits& lim = view.Info().limits;
    const double dq = joint_key * std::min(op_->JointSpeed(), config_.speed_margin * lim.max_speed_rad_s[0]) * config_.period_s;
    if (q_cmd_[0] + dq >= lim.lower_rad[0] && q_cmd_[0] + dq <= lim.upper_rad[0]) {
      q_cmd_[0] += dq;
      cmd_.SetJoints(q_cmd_);
      const mjtNum* xm = cmd_.Data()->site_xmat + 9 * tcp;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R_hold_(r, c) = xm[3 * r + c];
    } else {
      ++range_stops_;
      if (ctx.events) ctx.events->Add(now, "jog_range_stop", name_, "J1 would leave its range");
    }
  }
  if (!keys.isZero()) {
    jog_time_s_ += config_.period_s;
    cmd_.SetJoints(q_cmd_);
    // task-space increment: the held axes at the jog speed, orientation error back to R_hold
    Vec6 dx;
    dx.head<3>() = keys * speed * config_.period_s;
    const mjtNum* xm = cmd_.Data()->site_xmat + 9 * tcp;
    Mat3 R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = xm[3 * r + c];
    const Eigen::AngleAxisd err(R_hold_ * R.transpose());
    dx.tail<3>() = 0.5 * err.angle() * err.axis();
    view.SiteJacobian(cmd_.Data(), tcp, J_);
    // damped least squares: dq = J^T (J J^T + lambda^2 I)^-1 dx
    Eigen::Matrix<double, 6, 6> A = J_ * J_.transpose();
    A.diagonal().array() += config_.damping * config_.damping;
    const Vec6 y = A.ldlt().solve(dx);
    dq_.noalias() = J_.transpose() * y;
    // joint speed limits
    double scale = 1.0;
    const JointLimits& lim = view.Info().limits;
    for (int i = 0; i < dq_.size(); ++i) {
      const double cap = config_.speed_margin * lim.max_speed_rad_s[i] * config_.period_s;
      if (std::abs(dq_[i]) > cap) scale = std::min(scale, cap / std::abs(dq_[i]));
    }
    dq_ *= scale;
    bool inside = true;
    for (int i = 0; i < dq_.size(); ++i) {
      const double q = q_cmd_[i] + dq_[i];
      inside = inside && q >= lim.lower_rad[i] && q <= lim.upper_rad[i];
    }
    if (inside) q_cmd_ += dq_;
    else {
      ++range_stops_;
      if (ctx.events) ctx.events->Add(now, "jog_range_stop", name_, "a joint would leave its range");
    }
  }
  port_->SendServo(now, q_cmd_);  // a jog streams a setpoint every cycle
  return PluginStatus::kContinue;
}

void JogPlugin::ReportMetrics(std::map<std::string, double>& metrics) const {
  metrics[name_ + ".key_presses"] = device_ ? static_cast<double>(device_presses_) : op_->KeyPresses();
  metrics[name_ + ".jog_time_s"] = jog_time_s_;
  metrics[name_ + ".joint_presses"] = device_ ? 0.0 : op_->JointPresses();
  metrics[name_ + ".range_stops"] = static_cast<double>(range_stops_);
  metrics[name_ + ".targets_done"] = op_->TargetsDone();
}

}  // namespace teletwin::vms
