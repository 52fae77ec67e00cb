#include "core/joint_motion_limiter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace teletwin {

int JointLimits::FirstOutOfRange(const VecX& q, double tol_rad) const {
  for (int i = 0; i < q.size(); ++i) {
    if (q[i] < lower_rad[i] - tol_rad || q[i] > upper_rad[i] + tol_rad) return i;
  }
  return -1;
}

JointMotionLimiter::JointMotionLimiter(JointLimits limits) : limits_(std::move(limits)) {
  const int n = limits_.Dof();
  if (limits_.upper_rad.size() != n || limits_.max_speed_rad_s.size() != n ||
      limits_.max_accel_rad_s2.size() != n)
    throw std::invalid_argument("JointLimits: vectors of different sizes");
  for (int i = 0; i < n; ++i) {
    if (!(limits_.max_speed_rad_s[i] > 0) || !(limits_.max_accel_rad_s2[i] > 0))
      throw std::invalid_argument("JointLimits: joint " + std::to_string(i + 1) +
                                  " needs positive speed and acceleration limits");
  }
  q_ = VecX::Zero(n);
  v_ = VecX::Zero(n);
  target_ = VecX::Zero(n);
  speed_cap_ = limits_.max_speed_rad_s;
}

void JointMotionLimiter::Reset(const VecX& q_rad) {
  q_ = q_rad;
  v_.setZero();
  target_ = q_rad;
  speed_cap_ = limits_.max_speed_rad_s;
  at_target_ = true;
}

void JointMotionLimiter::SetTarget(const VecX& q_target_rad) {
  target_ = q_target_rad;
  // synchronise: the slowest joint at its speed limit sets the move's duration, the others are
  // capped so they arrive at the same time (accelerations are ignored in this estimate)
  double duration = 0;
  for (int i = 0; i < q_.size(); ++i)
    duration = std::max(duration, std::abs(target_[i] - q_[i]) / limits_.max_speed_rad_s[i]);
  for (int i = 0; i < q_.size(); ++i) {
    const double cap = duration > 0 ? std::abs(target_[i] - q_[i]) / duration : 0.0;
    // never below a small floor, so a joint that starts with velocity can still brake and settle
    speed_cap_[i] = std::clamp(cap, 1e-3 * limits_.max_speed_rad_s[i], limits_.max_speed_rad_s[i]);
  }
  at_target_ = false;
}

bool JointMotionLimiter::Step(double dt_s) {
  if (at_target_) return false;
  bool moving = false;
  for (int i = 0; i < q_.size(); ++i) {
    const double a = limits_.max_accel_rad_s2[i];
    const double e = target_[i] - q_[i];
    // the fastest speed from which braking at a, one tick at a time, still stops at the target
    // (the discrete form of v^2 = 2 a |e|)
    const double v_stop = a * dt_s * (std::sqrt(0.25 + 2.0 * std::abs(e) / (a * dt_s * dt_s)) - 0.5);
    const double v_des = std::copysign(std::min(speed_cap_[i], v_stop), e);
    const double dv = std::clamp(v_des - v_[i], -a * dt_s, a * dt_s);
    v_[i] += dv;
    // the speed limit is a hard bound whatever happened before
    v_[i] = std::clamp(v_[i], -limits_.max_speed_rad_s[i], limits_.max_speed_rad_s[i]);
    // land on the target when this tick would reach it
    if (std::abs(e) <= std::abs(v_[i]) * dt_s + 1e-15 && v_[i] * e >= 0) {
      q_[i] = target_[i];
      v_[i] = 0.0;
      continue;
    }
    q_[i] += v_[i] * dt_s;
    moving = true;
  }
  if (!moving) at_target_ = true;
  return moving;
}

}  // namespace teletwin
