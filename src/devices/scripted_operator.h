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
  // the last force written (for tests and logs)
  DeviceStatus WriteForce(double now_s, const Vec3& f_Tracker_N) override {
    last_force_ = f_Tracker_N;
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
