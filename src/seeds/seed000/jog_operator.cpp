#include "seeds/seed000/jog_operator.h"

#include <algorithm>
#include <cmath>

namespace teletwin::vms {

JogOperator::JogOperator(JogDevice device, JogTask task, HumanParams params, uint64_t seed)
    : device_(device), task_(std::move(task)), p_(params), rng_(seed, "jog_human") {}

void JogOperator::Plan(const Vec3& from) {
  Vec3 p = from;
  for (size_t i = 0; i < task_.targets_m.size(); ++i) {
    const std::vector<Vec3> leg =
        JogPath(p, task_.targets_m[i], task_.obstacles, task_.clearance_m, device_ == JogDevice::kTeachBox);
    for (size_t k = 0; k < leg.size(); ++k) {
      path_.push_back(leg[k]);
      path_target_.push_back(k + 1 == leg.size() ? static_cast<int>(i) : -1);
    }
    p = task_.targets_m[i];
  }
  planned_ = true;
}

void JogOperator::Update(double t, const Vec3& tcp_true) {
  if (!planned_) {
    Plan(tcp_true);
    next_s_ = t + p_.reaction_time_s;
  }
  if (done_) return;
  const double seen_speed = last_seen_s_ >= 0 && t > last_seen_s_ ? (tcp_true - last_seen_).norm() / (t - last_seen_s_) : 0.0;
  last_seen_ = tcp_true;
  last_seen_s_ = t;
  const double s = p_.perception_noise_m;
  const Vec3 tcp = tcp_true + Vec3(rng_.Normal(0, s), rng_.Normal(0, s), rng_.Normal(0, s));
  const Vec3 w = path_[path_i_];
  const bool is_target = path_target_[path_i_] >= 0;
  const double tol = is_target ? task_.target_tolerance_m : task_.via_tolerance_m;
  const Vec3 e = w - tcp;

  // keys held: decide releases (anticipating the reaction lag), then let planned releases happen
  if (step_ == Step::kHolding) {
    for (int a = 0; a < 3; ++a) {
      if (keys_[a] == 0) continue;
      const double remaining = keys_[a] * e[a];  // distance still to go along the held direction
      const double anticipate = speed_ * p_.key_release_lag_s * p_.release_anticipation;
      if (release_at_[a] < 0 && remaining < std::max(anticipate, 0.0)) release_at_[a] = t + p_.key_release_lag_s;
      if (release_at_[a] >= 0 && t >= release_at_[a]) keys_[a] = 0, release_at_[a] = -1;
    }
    if (keys_.isZero()) {
      step_ = Step::kLook;
      speed_ = 0;
      next_s_ = t + p_.reaction_time_s;  // watch the robot come to rest and judge
    }
    return;
  }
  if (t < next_s_) return;
  if (step_ == Step::kPressing) {
    keys_ = pending_keys_;
    speed_ = pending_speed_;
    release_at_ = Vec3::Constant(-1);
    step_ = Step::kHolding;
    return;
  }
  // look: judge only a robot that has come to rest (it still coasts, or the link delays it)
  if (seen_speed > task_.still_speed_m_s) {
    next_s_ = t + 0.1;
    return;
  }
  // which axes still need jogging
  Vec3 want = Vec3::Zero();
  for (int a = 0; a < 3; ++a)
    if (std::abs(e[a]) > tol) want[a] = e[a] > 0 ? 1 : -1;
  if (want.isZero()) {
    if (is_target) targets_done_ = path_target_[path_i_] + 1;
    last_dir_.setZero();
    slow_ = 1.0;
    if (++path_i_ >= path_.size()) {
      done_ = true;
      return;
    }
    next_s_ = t + (is_target ? p_.reaction_time_s : 0.0);
    return;
  }
  // axis order: up first, down last, horizontal in between (never drag the tip low across)
  Vec3 keys = Vec3::Zero();
  if (want.z() > 0) keys.z() = want.z();
  else if (want.x() != 0 || want.y() != 0) {
    if (device_ == JogDevice::kKeyboard) keys.x() = want.x(), keys.y() = want.y();  // two keys together
    else if (std::abs(e.x()) >= std::abs(e.y()) && want.x() != 0) keys.x() = want.x();
    else keys.y() = want.y();
  } else keys.z() = want.z();
  // speed: fine when the largest remaining distance on the chosen axes is short
  double far = 0;
  for (int a = 0; a < 3; ++a)
    if (keys[a] != 0) far = std::max(far, std::abs(e[a]));
  // an overshoot (a key opposite to the last one on an axis) makes the operator slow down
  for (int a = 0; a < 3; ++a) {
    if (keys[a] != 0 && last_dir_[a] != 0 && keys[a] != last_dir_[a]) slow_ = std::max(0.1, 0.5 * slow_);
    if (keys[a] != 0) last_dir_[a] = keys[a];
  }
  pending_speed_ = slow_ * (far > task_.fine_distance_m ? task_.jog_speed_m_s : task_.fine_speed_m_s);
  pending_keys_ = keys;
  presses_ += static_cast<int>(keys.cwiseAbs().sum());
  step_ = Step::kPressing;
  next_s_ = t + p_.key_press_s + (device_ == JogDevice::kTeachBox ? p_.teach_box_overhead_s : 0.0);
}

}  // namespace teletwin::vms
