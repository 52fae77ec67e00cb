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

// the feedback an operator end received, one row per delivery (docs/FORMATS.md, "feedback.csv")
struct FeedbackRecord {
  std::vector<std::string> names;            // channels (columns after time_s)
  std::vector<double> stamps_s;              // one per delivery
  std::vector<double> values;                // stamps_s.size() x names.size(), row-major
  size_t Rows() const { return stamps_s.size(); }
};
std::string FeedbackToCsv(const FeedbackRecord& record);
// throws std::runtime_error naming the file, the line and the column
FeedbackRecord ReadFeedbackCsv(const std::string& path);

// Replays recorded frames: Read(t) gives the last frame stamped at or before t (sample and hold,
// as a real device delivers its latest sample); before the first frame it reports kNoData.
class ReplayOperator : public OperatorDevice {
 public:
  explicit ReplayOperator(std::vector<OperatorFrame> frames, std::string name = "replay");
  std::string Name() const override { return name_; }
  DeviceStatus Read(double now_s, OperatorFrame& out) override;
  // with the session's recorded feedback: each delivery is compared with the recorded one at the
  // same time (metric operator.feedback_max_abs_diff, operator.feedback_rows_compared), so a
  // replay shows whether the trial fed back what the session saw
  void ExpectFeedback(FeedbackRecord recorded) { expected_ = std::move(recorded); }
  DeviceStatus Feedback(double now_s, const OperatorFeedback& feedback) override;
  void ReportMetrics(std::map<std::string, double>& metrics) const override;

 private:
  std::vector<OperatorFrame> frames_;
  std::string name_;
  size_t cursor_ = 0;
  FeedbackRecord expected_;
  std::vector<int> column_of_;  // expected column of each delivered channel (-1: not recorded)
  size_t expected_cursor_ = 0, compared_ = 0, unmatched_ = 0;
  double max_diff_ = 0;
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
  // records the delivery (one row per distinct stamp), then passes it on
  DeviceStatus Feedback(double now_s, const OperatorFeedback& feedback) override {
    if (feedback.Size() > 0 && (feedback_.stamps_s.empty() || feedback.stamp_s > feedback_.stamps_s.back())) {
      if (feedback_.names.empty()) feedback_.names = feedback.Names();
      if (feedback_.names.size() == feedback.Size()) {
        feedback_.stamps_s.push_back(feedback.stamp_s);
        feedback_.values.insert(feedback_.values.end(), feedback.Values().begin(), feedback.Values().end());
      }
    }
    return inner_->Feedback(now_s, feedback);
  }
  void ReportMetrics(std::map<std::string, double>& metrics) const override { inner_->ReportMetrics(metrics); }
  const std::vector<OperatorFrame>& Frames() const { return frames_; }
  const FeedbackRecord& FeedbackRecorded() const { return feedback_; }
  // sizes the recording for n frames and n deliveries of `channels` numbers up front, so
  // recording allocates nothing while running
  void Reserve(size_t n, size_t channels = 0) {
    frames_.reserve(n);
    feedback_.stamps_s.reserve(n);
    feedback_.values.reserve(n * channels);
  }

 private:
  std::unique_ptr<OperatorDevice> inner_;
  std::vector<OperatorFrame> frames_;
  FeedbackRecord feedback_;
};

}  // namespace teletwin
