#pragma once
// A scripted operator: keyframes of tracked-point positions, glove flexion and buttons, played back
// with minimum-jerk interpolation between keyframes (positions) and slerp (orientations). The
// simplest operator model; the seeds' human models build on the same interface.

#include <vector>

#include "devices/operator_device.h"

namespace teletwin {

struct OperatorKeyframe {
  double time_s = 0;
  OperatorFrame frame;  // stamp ignored
};

class ScriptedOperator : public OperatorDevice {
 public:
  // keyframes sorted by strictly increasing time; throws std::invalid_argument otherwise
  explicit ScriptedOperator(std::vector<OperatorKeyframe> keyframes, std::string name = "scripted");
  std::string Name() const override { return name_; }
  DeviceStatus Read(double now_s, OperatorFrame& out) override;
  // keeps the last force fed back (channel `force`, for tests and logs)
  DeviceStatus Feedback(double now_s, const OperatorFeedback& feedback) override {
    const int f = feedback.Find3(kFeedbackForce);
    if (f < 0) return DeviceStatus::kUnsupported;
    last_force_ = feedback.Get3(f);
    return DeviceStatus::kOk;
  }
  const Vec3& LastForce() const { return last_force_; }

 private:
  std::vector<OperatorKeyframe> keys_;
  std::string name_;
  Vec3 last_force_ = Vec3::Zero();
};

// minimum-jerk blend s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 for tau in [0, 1] (Flash & Hogan)
double MinimumJerk(double tau);

}  // namespace teletwin
