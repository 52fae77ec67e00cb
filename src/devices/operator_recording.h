#pragma once
// Recorded operator input: a CSV of OperatorFrames (docs/FORMATS.md, "operator.csv") written by
// a trial and replayed by ReplayOperator, so a session recorded from a real operator (or from a
// scripted model) can drive the twin again, frame for frame.

#include <memory>
#include <string>
#include <vector>

#include "devices/operator_device.h"

namespace teletwin {

// the CSV text of frames (header included)
std::string OperatorFramesToCsv(const std::vector<OperatorFrame>& frames);
// reads frames back; throws std::runtime_error naming the file, the line and the column
std::vector<OperatorFrame> ReadOperatorCsv(const std::string& path);

// Replays recorded frames: Read(t) gives the last frame stamped at or before t (sample and hold,
// as a real device delivers its latest sample); before the first frame it reports kNoData.
class ReplayOperator : public OperatorDevice {
 public:
  explicit ReplayOperator(std::vector<OperatorFrame> frames, std::string name = "replay");
  std::string Name() const override { return name_; }
  DeviceStatus Read(double now_s, OperatorFrame& out) override;

 private:
  std::vector<OperatorFrame> frames_;
  std::string name_;
  size_t cursor_ = 0;
};

}  // namespace teletwin

namespace teletwin {

// Wraps an operator device and records every frame it hands out (one per distinct stamp), so a
// trial's operator input can be written to operator.csv and replayed later.
class RecordingOperator : public OperatorDevice {
 public:
  explicit RecordingOperator(std::unique_ptr<OperatorDevice> inner) : inner_(std::move(inner)) {}
  std::string Name() const override { return inner_->Name(); }
  DeviceStatus Read(double now_s, OperatorFrame& out) override {
    const DeviceStatus s = inner_->Read(now_s, out);
    if (s == DeviceStatus::kOk && (frames_.empty() || out.stamp_s > frames_.back().stamp_s)) frames_.push_back(out);
    return s;
  }
  DeviceStatus WriteForce(double now_s, const Vec3& f) override { return inner_->WriteForce(now_s, f); }
  const std::vector<OperatorFrame>& Frames() const { return frames_; }
  OperatorDevice* Inner() { return inner_.get(); }
  // sizes the recording for n frames up front, so recording allocates nothing while running
  void Reserve(size_t n) { frames_.reserve(n); }

 private:
  std::unique_ptr<OperatorDevice> inner_;
  std::vector<OperatorFrame> frames_;
};

}  // namespace teletwin
