#include "robots/ur5/movel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "robots/robot_port.h"

namespace teletwin::vr {
namespace {

// a path shorter than this (and turning less than kTinyAngle_rad) is already at the target
constexpr double kTinyLength_m = 1e-12;
constexpr double kTinyAngle_rad = 1e-12;
// each shortened step is this much below the estimate ratio, as joint motion is not linear in s
constexpr double kShrinkMargin = 0.98;
constexpr int kMaxShrinkIterations = 40;

}  // namespace

Movel::Movel(const MovelConfig& config, const UrDh& dh) : config_(config), dh_(dh) {
  auto positive = [](const std::string& field, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      std::ostringstream msg;
      msg << "MovelConfig." << field << " = " << value << ": must be positive and finite";
      throw std::invalid_argument(msg.str());
    }
  };
  positive("period_s", config_.period_s);
  positive("tool_speed_m_s", config_.tool_speed_m_s);
  positive("tool_accel_m_s2", config_.tool_accel_m_s2);
  positive("tool_angular_speed_rad_s", config_.tool_angular_speed_rad_s);
  positive("tool_angular_accel_rad_s2", config_.tool_angular_accel_rad_s2);
  positive("stall_fraction", config_.stall_fraction);
  for (int i = 0; i < 6; ++i)
    positive("joint_speed_limit_rad_s[" + std::to_string(i) + "]",
             config_.joint_speed_limit_rad_s[i]);
  if (config_.blend_radius_m < 0.0) {
    std::ostringstream msg;
    msg << "MovelConfig.blend_radius_m = " << config_.blend_radius_m << ": must be >= 0";
    throw std::invalid_argument(msg.str());
  }
}

Pose Movel::FlangeOf(const Pose& X_Base_tcp) const {
  return tcp_is_flange_ ? X_Base_tcp : X_Base_tcp * X_Tcp_flange_;
}

Pose Movel::TcpPose(const Joint6& q_rad) const {
  return teletwin::TcpPose(UrForwardKinematics(q_rad, dh_), X_Flange_tcp_);
}

Pose Movel::PoseAt(double s) const {
  Pose X = Pose::Identity();
  X.translation() = p_start_m_ + s * (p_goal_m_ - p_start_m_);
  X.linear() = q_start_.slerp(s, q_goal_).toRotationMatrix();
  return X;
}

bool Movel::SetToolLimits(double speed_m_s, double accel_m_s2) {
  if (!(speed_m_s > 0) || !(accel_m_s2 > 0) || !std::isfinite(speed_m_s) || !std::isfinite(accel_m_s2)) return false;
  config_.tool_speed_m_s = speed_m_s;
  config_.tool_accel_m_s2 = accel_m_s2;
  return true;
}

MovelStatus Movel::Start(const Joint6& q_start_rad, const Pose& X_Base_target,
                         double initial_speed_m_s, const Pose& X_Flange_tcp) {
  sample_ = MovelSample{};
  sample_.q_rad = q_start_rad;
  X_Flange_tcp_ = X_Flange_tcp;
  tcp_is_flange_ = IsExactIdentity(X_Flange_tcp);
  X_Tcp_flange_ = tcp_is_flange_ ? Pose::Identity() : X_Flange_tcp.inverse();
  sample_.X_Base_flange = UrForwardKinematics(q_start_rad, dh_);
  X_start_ = teletwin::TcpPose(sample_.X_Base_flange, X_Flange_tcp_);
  sample_.X_Base_tcp = X_start_;
  p_start_m_ = X_start_.translation();
  p_goal_m_ = X_Base_target.translation();
  q_start_ = Quat(X_start_.linear()).normalized();
  q_goal_ = Quat(X_Base_target.linear()).normalized();
  if (q_start_.dot(q_goal_) < 0) q_goal_.coeffs() = -q_goal_.coeffs();  // shorter arc
  length_m_ = (p_goal_m_ - p_start_m_).norm();
  angle_rad_ = q_start_.angularDistance(q_goal_);

  // the target must be reachable from here (the line itself is checked sample by sample)
  const IkResult goal = UrInverseKinematicsNearest(FlangeOf(X_Base_target), q_start_rad, dh_, config_.range);
  if (goal.status != IkStatus::kOk) {
    sample_.status = MovelStatus::kStoppedUnreachable;
    return sample_.status;
  }
  if (length_m_ < kTinyLength_m && angle_rad_ < kTinyAngle_rad) {
    sample_.status = MovelStatus::kArrived;
    return sample_.status;
  }
  // limits of the normalised parameter: the tighter of the linear and the angular bound
  const double inf = std::numeric_limits<double>::infinity();
  sd_max_ = std::min(length_m_ > 0 ? config_.tool_speed_m_s / length_m_ : inf,
                     angle_rad_ > 0 ? config_.tool_angular_speed_rad_s / angle_rad_ : inf);
  sdd_max_ = std::min(length_m_ > 0 ? config_.tool_accel_m_s2 / length_m_ : inf,
                      angle_rad_ > 0 ? config_.tool_angular_accel_rad_s2 / angle_rad_ : inf);
  sd_ = length_m_ > 0 ? std::clamp(initial_speed_m_s / length_m_, 0.0, sd_max_) : 0.0;
  sample_.status = MovelStatus::kMoving;
  return sample_.status;
}

const MovelSample& Movel::Step() {
  const MovelStatus st = sample_.status;
  if (st != MovelStatus::kMoving && st != MovelStatus::kBlending) {
    sample_.qd_rad_s.setZero();
    sample_.tool_speed_m_s = 0.0;
    sample_.joint_speed_limited = false;
    return sample_;
  }
  const double dt = config_.period_s;
  const double A = sdd_max_;
  const double s = sample_.s;
  const double remaining = 1.0 - s;

  // trapezoid in s: the fastest speed u from which braking by exactly A dt per period lands on
  // s = 1 with a last step of at most A dt (the discrete form of sd^2 = 2 A (1 - s)): with
  // T(m) = m (m + 1) / 2 and eps = remaining / (A dt^2) in (T(m), T(m + 1)], the speeds
  // u, u - A dt, ..., u - m A dt cover the remaining path, u = (remaining / dt + A dt T(m)) / (m + 1)
  const double eps = remaining / (A * dt * dt);
  const double m = std::max(0.0, std::ceil(std::sqrt(0.25 + 2.0 * eps) - 0.5) - 1.0);
  const double sd_stop = (remaining / dt + A * dt * 0.5 * m * (m + 1.0)) / (m + 1.0);
  const double sd_des = std::min(sd_max_, sd_stop);
  double sd_new = std::clamp(sd_des, sd_ - A * dt, sd_ + A * dt);
  sd_new = std::max(sd_new, 0.0);
  double step = sd_new * dt;
  bool land = remaining <= step * (1.0 + 1e-12) + 1e-15;
  if (land) step = remaining;

  // solve the sample; shorten the step while a joint would exceed its speed limit
  const Joint6 q_prev = sample_.q_rad;
  bool limited = false;
  for (int iter = 0;; ++iter) {
    const double s_new = land ? 1.0 : s + step;
    const Pose X = PoseAt(s_new);  // the TCP on the line
    const Pose X_flange = FlangeOf(X);
    const IkResult ik = UrInverseKinematicsNearest(X_flange, q_prev, dh_, config_.range);
    if (ik.status != IkStatus::kOk) {
      sample_.status = MovelStatus::kStoppedUnreachable;
      sample_.qd_rad_s.setZero();
      sample_.tool_speed_m_s = 0.0;
      sd_ = 0.0;
      return sample_;
    }
    double ratio = 0.0;
    for (int i = 0; i < 6; ++i)
      ratio = std::max(ratio, std::abs(ik.q_rad[i] - q_prev[i]) /
                                  (config_.joint_speed_limit_rad_s[i] * dt));
    if (ratio <= 1.0) {
      sample_.qd_rad_s = (ik.q_rad - q_prev) / dt;
      sample_.tool_speed_m_s = (X.translation() - sample_.X_Base_tcp.translation()).norm() / dt;
      sample_.q_rad = ik.q_rad;
      sample_.X_Base_flange = X_flange;
      sample_.X_Base_tcp = X;
      sample_.s = s_new;
      break;
    }
    limited = true;
    land = false;
    step *= kShrinkMargin / ratio;
    if (step < config_.stall_fraction * sd_max_ * dt || iter >= kMaxShrinkIterations) {
      // no usable step: a branch change or an exact singularity on the line
      sample_.status = MovelStatus::kStoppedStalled;
      sample_.qd_rad_s.setZero();
      sample_.tool_speed_m_s = 0.0;
      sample_.joint_speed_limited = true;
      sd_ = 0.0;
      return sample_;
    }
  }
  sd_ = land ? 0.0 : step / dt;
  sample_.time_s += dt;
  sample_.joint_speed_limited = limited;
  const double remaining_m = (1.0 - sample_.s) * length_m_;
  if (land)
    sample_.status = MovelStatus::kArrived;
  else if (config_.blend_radius_m > 0.0 && remaining_m <= config_.blend_radius_m)
    sample_.status = MovelStatus::kBlending;
  else
    sample_.status = MovelStatus::kMoving;
  return sample_;
}

}  // namespace teletwin::vr
