#include "seeds/seed003/vr_operator_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "devices/scripted_operator.h"

namespace teletwin {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kCubeHalf_m = 0.025;        // the tasks' 5 cm cubes
constexpr double kYawTolerance_rad = DegToRad(3.0);  // the operator's own yaw criterion
constexpr double kButtonHold_s = 0.12;       // a press of the clutch button
constexpr double kTriggerRate_per_s = 8.0;   // trigger travel per second (full pull in 125 ms)
constexpr double kGripClose_s = 0.6;         // the operator waits this long for the fingers to close
constexpr double kGripOpen_s = 0.5;          // ... and to open

// wraps to (-pi/4, pi/4]: the yaw difference to the nearest face of a cube (90 deg symmetric)
double WrapQuarter(double a) {
  const double q = kPi / 2;
  a = std::fmod(a + q / 2, q);
  if (a <= 0) a += q;
  return a - q / 2;
}

double Clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

}  // namespace

const char* ToString(VrTaskPhase p) {
  switch (p) {
    case VrTaskPhase::kStart: return "start";
    case VrTaskPhase::kAboveCube: return "above_cube";
    case VrTaskPhase::kDown: return "down";
    case VrTaskPhase::kGrip: return "grip";
    case VrTaskPhase::kLift: return "lift";
    case VrTaskPhase::kAboveGoal: return "above_goal";
    case VrTaskPhase::kDownGoal: return "down_goal";
    case VrTaskPhase::kRelease: return "release";
    case VrTaskPhase::kRetreat: return "retreat";
    case VrTaskPhase::kFinished: return "finished";
  }
  return "?";
}

VrSubjectParams DrawSubject(uint64_t subject_seed, int subject) {
  // spreads are plausible between-subject variations (not from the seed, which reports none)
  Rng r(subject_seed, "vr_operator.subject" + std::to_string(subject));
  VrSubjectParams p;
  p.fitts_a_s = Clamp(r.Normal(0.25, 0.05), 0.1, 0.5);
  p.fitts_b_s_per_bit = Clamp(r.Normal(0.12, 0.025), 0.05, 0.25);
  p.reaction_s = Clamp(r.Normal(0.25, 0.04), 0.15, 0.4);
  p.grip_delay_s = Clamp(r.Normal(0.2, 0.05), 0.08, 0.4);
  p.tremor_hz = r.Uniform(8.0, 12.0);
  p.tremor_amplitude_m = Clamp(r.Normal(8e-4, 3e-4), 2e-4, 2e-3);
  p.perception_sigma_m = Clamp(r.Normal(1.5e-3, 0.4e-3), 0.5e-3, 3e-3);
  p.perception_yaw_sigma_rad = DegToRad(Clamp(r.Normal(1.0, 0.3), 0.3, 2.0));
  p.reach_radius_m = Clamp(r.Normal(0.28, 0.04), 0.18, 0.4);
  return p;
}

VrOperatorModel::VrOperatorModel(VrOperatorConfig config)
    : config_(config),
      subject_(config.draw_subject ? DrawSubject(config.subject_seed, config.subject) : config.subject_params),
      noise_(config.trial_seed, "vr_operator.noise" + std::to_string(config.subject)),
      p_hand_V_m_(config.p_Vr_hand_start_m) {
  const VrSubjectParams& s = subject_;
  auto positive = [](const char* field, double v) {
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("VrOperatorConfig: ") + field + " = " + std::to_string(v) + " must be positive");
  };
  positive("fitts_b_s_per_bit", s.fitts_b_s_per_bit);
  positive("reach_radius_m", s.reach_radius_m);
  positive("tremor_hz", s.tremor_hz);
  positive("settle_speed_m_s", config_.settle_speed_m_s);
  if (s.fitts_a_s < 0 || s.reaction_s < 0 || s.grip_delay_s < 0 || s.tremor_amplitude_m < 0 || s.perception_sigma_m < 0)
    throw std::invalid_argument("VrOperatorConfig: subject times, amplitudes and sigmas must be >= 0");
  for (double& ph : tremor_phase_) ph = noise_.Uniform(0.0, 2.0 * kPi);
  seg_p0_ = seg_p1_ = p_hand_V_m_;
  wait_until_s_ = config_.start_delay_s;
}

VrTaskChannels MakeVrTaskChannels() {
  using C = VrTaskChannels;
  using V = VrTaskView;
  return VrTaskChannels({C::Vector("task.cube", &V::p_cube_m), C::Number("task.cube_yaw", &V::cube_yaw_rad),
                         C::Vector("task.goal", &V::p_goal_m), C::Number("task.goal_floor_z", &V::goal_floor_z_m),
                         C::Number("task.goal_rim_z", &V::goal_rim_z_m), C::Flag("task.goal_has_yaw", &V::goal_has_yaw),
                         C::Number("task.goal_yaw", &V::goal_yaw_rad), C::Number("task.obstacle_top_z", &V::obstacle_top_z_m),
                         C::Vector("task.tcp", &V::p_tcp_m), C::Number("task.tcp_yaw", &V::tcp_yaw_rad),
                         C::Number("task.gripper_opening", &V::gripper_opening_m)});
}

DeviceStatus VrOperatorModel::Feedback(double, const OperatorFeedback& fb) {
  if (!bound_) {
    if (!channels_.Bind(fb)) return DeviceStatus::kUnsupported;
    bound_ = true;
    fb_alpha_ = fb.Find("mapping.alpha");
    fb_scale_rotation_ = fb.Find("mapping.scale_rotation");
    fb_R_ = fb.Find("mapping.R_hr.00");
    VrMappingKnowledge k;  // identity mapping when the teleoperation shows none
    if (fb_alpha_ >= 0) k.alpha = fb.Get(fb_alpha_);
    if (fb_scale_rotation_ >= 0) k.scale_rotation = fb.Get(fb_scale_rotation_) != 0;
    if (fb_R_ >= 0)
      for (int i = 0; i < 9; ++i) k.R_RobotVr(i / 3, i % 3) = fb.Get(fb_R_ + i);
    Attach(&fed_, k);
  }
  channels_.Read(fb, fed_.view);
  fed_.valid = true;
  return DeviceStatus::kOk;
}

void VrOperatorModel::Attach(VrTaskObserver* observer, const VrMappingKnowledge& mapping) {
  observer_ = observer;
  mapping_ = mapping;
  // the VR axis the operator turns the controller about to turn the gripper about robot z
  u_yaw_V_ = (mapping_.R_RobotVr.transpose() * Vec3::UnitZ()).normalized();
}

bool VrOperatorModel::See(double now_s) {
  // what a person judges from the camera images: every position and yaw with its own error
  VrTaskView v = seen_;
  const double sp = subject_.perception_sigma_m, sy = subject_.perception_yaw_sigma_rad;
  auto jitter = [&](Vec3& p) {
    for (int i = 0; i < 3; ++i) p[i] += noise_.Normal(0.0, sp);
  };
  jitter(v.p_cube_m);
  jitter(v.p_goal_m);
  jitter(v.p_tcp_m);
  v.cube_yaw_rad += noise_.Normal(0.0, sy);
  v.goal_yaw_rad += noise_.Normal(0.0, sy);
  v.tcp_yaw_rad += noise_.Normal(0.0, sy);
  noisy_ = v;
  (void)now_s;
  return seen_valid_;
}

double VrOperatorModel::TransportZ() const {
  if (config_.transport_height_m > 0) return config_.transport_height_m;
  const double top = std::max({noisy_.obstacle_top_z_m, noisy_.goal_rim_z_m, noisy_.goal_floor_z_m});
  return top + config_.clearance_m + kCubeHalf_m;
}

Vec3 VrOperatorModel::PhaseTarget(bool* carry, double* W_m, double* e_yaw_rad) const {
  const VrTaskView& v = noisy_;
  *carry = false;
  *e_yaw_rad = 0;
  const double grip_yaw_err = WrapQuarter(v.cube_yaw_rad - v.tcp_yaw_rad);
  switch (phase_) {
    case VrTaskPhase::kAboveCube:
      *W_m = 0.01;
      *e_yaw_rad = grip_yaw_err;
      return Vec3(v.p_cube_m.x(), v.p_cube_m.y(), v.p_cube_m.z() + config_.approach_height_m);
    case VrTaskPhase::kDown:
      *W_m = 0.004;
      *e_yaw_rad = grip_yaw_err;
      return v.p_cube_m;
    case VrTaskPhase::kLift:
      *carry = true;
      *W_m = 0.015;
      return Vec3(v.p_cube_m.x(), v.p_cube_m.y(), TransportZ());
    case VrTaskPhase::kAboveGoal:
      *carry = true;
      *W_m = v.goal_has_yaw ? 0.004 : 0.01;
      if (v.goal_has_yaw) *e_yaw_rad = WrapQuarter(v.goal_yaw_rad - v.cube_yaw_rad);
      return Vec3(v.p_goal_m.x(), v.p_goal_m.y(), TransportZ());
    case VrTaskPhase::kDownGoal:
      *carry = true;
      *W_m = v.goal_has_yaw ? 0.003 : 0.006;
      if (v.goal_has_yaw) *e_yaw_rad = WrapQuarter(v.goal_yaw_rad - v.cube_yaw_rad);
      return Vec3(v.p_goal_m.x(), v.p_goal_m.y(), v.goal_floor_z_m + kCubeHalf_m + config_.place_gap_m);
    case VrTaskPhase::kRetreat:
      *W_m = 0.02;
      return Vec3(v.p_tcp_m.x(), v.p_tcp_m.y(), TransportZ());
    default:
      *W_m = 0.01;
      return v.p_tcp_m;
  }
}

void VrOperatorModel::StartSegment(double now_s, const Vec3& p_to_V, double yaw_to_rad, double T_s) {
  seg_p0_ = p_hand_V_m_;
  seg_p1_ = p_to_V;
  seg_yaw0_ = yaw_hand_rad_;
  seg_yaw1_ = yaw_to_rad;
  seg_t0_ = now_s;
  seg_T_ = std::max(T_s, 0.05);
}

void VrOperatorModel::PlanMove(double now_s, const Vec3& e_Robot_m, double e_yaw_rad, double W_m) {
  // the hand displacement the learned mapping needs (eq. 7 inverted)
  Vec3 e = e_Robot_m;
  Vec3 dp_V = mapping_.R_RobotVr.transpose() * e / mapping_.alpha;
  const double reach = subject_.reach_radius_m;
  if (dp_V.norm() > 1.5 * reach) {  // too far for one stroke: go part of the way
    dp_V *= 1.5 * reach / dp_V.norm();
    e = mapping_.alpha * mapping_.R_RobotVr * dp_V;
  }
  const Vec3 p1 = p_hand_V_m_ + dp_V;
  if ((p1 - config_.p_Vr_hand_start_m).norm() > reach) {
    // out of the comfortable reach: clutch, bring the hand back so the stroke fits, re-engage
    clutch_return_V_ = config_.p_Vr_hand_start_m - 0.5 * dp_V;
    button_down_ = true;
    button_up_at_s_ = now_s + kButtonHold_s;
    engaged_ = false;
    ++clutches_;
    mode_ = Mode::kClutchOff;
    wait_until_s_ = now_s + kButtonHold_s + 0.05;
    return;
  }
  const double D = std::max(e.norm(), 1e-4);
  double T = subject_.fitts_a_s + subject_.fitts_b_s_per_bit * std::log2(D / W_m + 1.0);  // Fitts (Shannon)
  const double dyaw = e_yaw_rad / (mapping_.scale_rotation ? mapping_.alpha : 1.0);
  T = std::max(T, subject_.fitts_a_s + subject_.fitts_b_s_per_bit * std::log2(std::abs(e_yaw_rad) / kYawTolerance_rad + 1.0));
  StartSegment(now_s, p1, yaw_hand_rad_ + dyaw, T);
  ++submovements_;
  mode_ = Mode::kSegment;
}

void VrOperatorModel::Think(double now_s) {
  // the eyes: the noise-free view, and how fast the gripper moves
  if (observer_->Observe(now_s, seen_)) {
    if (seen_valid_ && now_s > t_last_seen_s_)
      tcp_speed_m_s_ = (seen_.p_tcp_m - p_tcp_last_m_).norm() / (now_s - t_last_seen_s_);
    seen_valid_ = true;
    p_tcp_last_m_ = seen_.p_tcp_m;
    t_last_seen_s_ = now_s;
  }
  if (button_down_ && now_s >= button_up_at_s_) button_down_ = false;

  // the hand's segment
  if (mode_ == Mode::kSegment || mode_ == Mode::kClutchReturn) {
    const double tau = (now_s - seg_t0_) / seg_T_;
    const double s = MinimumJerk(Clamp(tau, 0.0, 1.0));
    p_hand_V_m_ = seg_p0_ + s * (seg_p1_ - seg_p0_);
    yaw_hand_rad_ = seg_yaw0_ + s * (seg_yaw1_ - seg_yaw0_);
    // test hook: let go of the trigger during the transport
    if (phase_ == VrTaskPhase::kAboveGoal && config_.release_at_fraction > 0 && config_.release_at_fraction < 1 &&
        tau >= config_.release_at_fraction && !dropped_) {
      dropped_ = true;
      trigger_goal_ = 0.0;
    }
    if (tau < 1.0) return;
    if (mode_ == Mode::kClutchReturn) {
      // re-engage: the mapping records new start poses
      button_down_ = true;
      button_up_at_s_ = now_s + kButtonHold_s;
      engaged_ = true;
      mode_ = Mode::kIdle;
      wait_until_s_ = now_s + kButtonHold_s + subject_.reaction_s;
      return;
    }
    mode_ = Mode::kSettle;
    settle_start_s_ = now_s;
    wait_until_s_ = now_s + subject_.reaction_s;
  }
  if (now_s < wait_until_s_) return;
  if (mode_ == Mode::kSettle) {
    // watch the gripper come to rest before judging the result
    if (tcp_speed_m_s_ > config_.settle_speed_m_s && now_s - settle_start_s_ < config_.max_wait_s) return;
    mode_ = Mode::kIdle;
  }
  if (mode_ == Mode::kClutchOff) {
    const Vec3 d = clutch_return_V_ - p_hand_V_m_;
    const double T = subject_.fitts_a_s + subject_.fitts_b_s_per_bit * std::log2(d.norm() / 0.05 + 1.0);
    StartSegment(now_s, clutch_return_V_, yaw_hand_rad_, T);
    mode_ = Mode::kClutchReturn;
    return;
  }

  // idle: decide the next action from a fresh look
  if (!seen_valid_) return;
  See(now_s);
  switch (phase_) {
    case VrTaskPhase::kStart:
      button_down_ = true;  // engage teleoperation
      button_up_at_s_ = now_s + kButtonHold_s;
      engaged_ = true;
      phase_ = VrTaskPhase::kAboveCube;
      wait_until_s_ = now_s + kButtonHold_s + subject_.reaction_s;
      return;
    case VrTaskPhase::kGrip:
    case VrTaskPhase::kRelease: {
      const bool grip = phase_ == VrTaskPhase::kGrip;
      if (action_stage_ == 0) {
        action_stage_ = 1;
        wait_until_s_ = now_s + subject_.grip_delay_s;
      } else if (action_stage_ == 1) {
        trigger_goal_ = grip ? 1.0 : 0.0;
        action_stage_ = 2;
        wait_until_s_ = now_s + (grip ? kGripClose_s : kGripOpen_s);
      } else {
        action_stage_ = 0;
        phase_ = grip ? VrTaskPhase::kLift : VrTaskPhase::kRetreat;
      }
      return;
    }
    case VrTaskPhase::kFinished:
      return;
    default:
      break;
  }
  bool carry = false;
  double W = 0.01, e_yaw = 0;
  const Vec3 target = PhaseTarget(&carry, &W, &e_yaw);
  const Vec3 point = carry ? noisy_.p_cube_m : noisy_.p_tcp_m;
  const Vec3 e = target - point;
  if (e.norm() <= W && std::abs(e_yaw) <= kYawTolerance_rad) {
    phase_ = static_cast<VrTaskPhase>(static_cast<int>(phase_) + 1);
    return;
  }
  PlanMove(now_s, e, std::abs(e_yaw) > kYawTolerance_rad ? e_yaw : 0.0, W);
}

DeviceStatus VrOperatorModel::Read(double now_s, OperatorFrame& out) {
  if (observer_) Think(now_s);
  // trigger travel
  const double dt = last_read_s_ < 0 ? 0.0 : std::max(0.0, now_s - last_read_s_);
  last_read_s_ = now_s;
  trigger_ += Clamp(trigger_goal_ - trigger_, -kTriggerRate_per_s * dt, kTriggerRate_per_s * dt);

  // physiological tremor (two close sinusoids per axis: a beating 8-12 Hz tremor) and tracker jitter
  Vec3 tremor;
  const double w = 2.0 * kPi * subject_.tremor_hz;
  for (int i = 0; i < 3; ++i)
    tremor[i] = subject_.tremor_amplitude_m *
                    (0.8 * std::sin(w * now_s + tremor_phase_[i]) + 0.4 * std::sin(1.13 * w * now_s + tremor_phase_[3 + i])) +
                noise_.Normal(0.0, config_.tracker_noise_m);

  out = OperatorFrame{};
  out.stamp_s = now_s;
  Pose& X = out.X_Tracker_point[static_cast<int>(Tracked::kRightHand)];
  X.translation() = p_hand_V_m_ + tremor;
  X.linear() = (Eigen::AngleAxisd(yaw_hand_rad_, u_yaw_V_) * q_hand0_).toRotationMatrix();
  out.valid[static_cast<int>(Tracked::kRightHand)] = true;
  out.valid[static_cast<int>(Tracked::kLeftHand)] = true;
  out.buttons = button_down_ ? kButtonLeftMenu : 0u;
  out.trigger_right = trigger_;
  return DeviceStatus::kOk;
}

}  // namespace teletwin
