#pragma once
// Joint-space setpoint generator that enforces per-joint speed and acceleration limits.
// The twin's robot controller runs every command through it before a servo sees it, the way a
// real controller's interpolator does: a step of the target becomes a trapezoidal-velocity move,
// joints synchronised so they arrive together (a straight line in joint space).

#include "core/types.h"

namespace teletwin {

// limits of an n-joint arm, SI units
struct JointLimits {
  VecX lower_rad;          // lower joint bound (n)
  VecX upper_rad;          // upper joint bound (n)
  VecX max_speed_rad_s;    // speed limit (n), > 0
  VecX max_accel_rad_s2;   // acceleration limit (n), > 0

  int Dof() const { return static_cast<int>(lower_rad.size()); }
  // index of the first joint of q outside [lower, upper] by more than tol, or -1
  int FirstOutOfRange(const VecX& q, double tol_rad = 1e-9) const;
};

// Follows a joint target under JointLimits; one Step() per control tick.
class JointMotionLimiter {
 public:
  explicit JointMotionLimiter(JointLimits limits);

  // resets the setpoint to q (n) at rest
  void Reset(const VecX& q_rad);
  // sets a new point-to-point target (n): a synchronised trapezoid that stops on it; the caller
  // has checked it lies inside the joint ranges
  void SetTarget(const VecX& q_target_rad);
  // sets the next sample of a streamed trajectory (n), expected every period_s, with its
  // velocity v_ff (n, e.g. the difference of the last two samples over the period): the setpoint
  // tracks the stream with feed-forward instead of stopping on every sample, still within the
  // speed and acceleration limits, and brakes to stop on the last sample once the stream holds
  void SetStreamTarget(const VecX& q_target_rad, const VecX& v_ff_rad_s, double period_s);
  // advances the setpoint by dt_s; returns true while moving
  bool Step(double dt_s);

  const VecX& Position() const { return q_; }  // setpoint position (n)
  const VecX& Velocity() const { return v_; }  // setpoint velocity (n)
  const VecX& Target() const { return target_; }
  bool AtTarget() const { return at_target_; }
  const JointLimits& Limits() const { return limits_; }

 private:
  JointLimits limits_;
  VecX q_, v_, target_;
  VecX speed_cap_;  // per-joint speed cap for the current move (synchronised), <= max speed
  VecX accel_cap_;  // per-joint acceleration cap for the current move (synchronised)
  VecX v_ff_;       // streamed sample's velocity (n)
  double stream_period_s_ = 0;  // > 0 while following a stream
  double since_sample_s_ = 0;   // time since the last streamed sample
  bool at_target_ = true;
};

}  // namespace teletwin
