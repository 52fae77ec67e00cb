#pragma once
// The command side of a streaming driver (MELFA MXT, KUKA RSI): a real controller's external
// control takes one joint sample per controller cycle and errors out (MELFA) or stops (RSI) on a
// sample outside a range or faster than a joint may move, so the driver turns the typed commands
// into a sample stream that obeys the twin's limits before anything leaves the process:
//  - JointMove: a synchronised trapezoid to the target (JointMotionLimiter) under the speed and
//    acceleration limits;
//  - JointServo: the sample, refused when outside a range or faster than a joint's speed limit,
//    then tracked with feed-forward under the acceleration limits;
//  - Hold: brakes to rest under the acceleration limits.
// Next() advances one controller cycle. Refusals name the joint, the value and the limit.
// Pure code.

#include <string>

#include "core/joint_motion_limiter.h"
#include "core/number_text.h"
#include "robots/arm.h"
#include "robots/robot_info.h"
#include "robots/robot_port.h"

namespace teletwin {

class JointStream {
 public:
  // info: the arm's joints and limits; cycle_s: the controller cycle (one sample each)
  JointStream(const RobotInfo& info, double cycle_s);
  // at rest at q (n)
  void Reset(const VecX& q_rad);
  // checks and stages a joint command or a hold; kOk, or a refusal with *why (nothing changes);
  // kUnsupported for line moves and the gripper
  PortStatus Stage(const RobotCommand& command, std::string* why);
  // the sample of the next cycle (n), within the ranges and limits
  const VecX& Next();
  // the last sample (n)
  const VecX& Last() const { return limiter_.Position(); }
  // whether the stream is at rest on its target
  bool AtRest() const { return limiter_.AtTarget() && limiter_.Velocity().isZero(); }
  double CycleS() const { return cycle_s_; }

 private:
  const RobotInfo& info_;
  double cycle_s_;
  JointMotionLimiter limiter_;
  VecX last_servo_;
  bool have_servo_ = false;
  VecX v_ff_;  // scratch (n)
};

// the port's view of an arm (id, maker, joints, limits, gripper)
RobotInfo RobotInfoOf(const ArmSpec& spec);

}  // namespace teletwin
