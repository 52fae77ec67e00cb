#pragma once
// What flows back to the operator end, as one explicit output of the loop: named numbers that
// plugins (FeedbackSource) declare at set-up and publish every robot cycle, delivered by the trial
// to the OperatorDevice (OperatorDevice::Feedback). A haptic device renders the channel `force`
// (N, tracker frame); an operator model perceives the scene from what a display would show it
// (seed 000's virtual robot and hands, seed 003's camera view of the task); a recording writes
// every delivery to feedback.csv. Operator models never read the simulation's state otherwise.
// Channel names are dotted (`tcp_virtual.x`); Declare3 declares the three of a vector.

#include <string>
#include <string_view>
#include <vector>

#include "core/types.h"

namespace teletwin {

class OperatorFeedback {
 public:
  // declares a channel (at set-up); returns its index; throws std::logic_error for a name
  // declared twice
  int Declare(const std::string& name);
  // declares name.x, name.y, name.z; returns the index of name.x
  int Declare3(const std::string& name);
  // index of a channel, -1 when nobody declared it
  int Find(std::string_view name) const;
  // index of name.x of a vector declared with Declare3, -1 when absent
  int Find3(std::string_view name) const;

  void Set(int i, double v) { values_[static_cast<size_t>(i)] = v; }
  void Set3(int i, const Vec3& v) {
    for (int k = 0; k < 3; ++k) Set(i + k, v[k]);
  }
  double Get(int i) const { return values_[static_cast<size_t>(i)]; }
  Vec3 Get3(int i) const { return Vec3(Get(i), Get(i + 1), Get(i + 2)); }

  const std::vector<std::string>& Names() const { return names_; }
  const std::vector<double>& Values() const { return values_; }
  size_t Size() const { return names_.size(); }

  double stamp_s = -1;  // time of the last publication; -1 before the first

 private:
  std::vector<std::string> names_;
  std::vector<double> values_;
};

// a plugin whose state is shown or rendered to the operator
class FeedbackSource {
 public:
  virtual ~FeedbackSource() = default;
  // declares the source's channels (once, before the trial runs)
  virtual void DeclareFeedback(OperatorFeedback& feedback) = 0;
  // writes the current values into the declared channels (every robot cycle)
  virtual void PublishFeedback(double now_s, OperatorFeedback& feedback) const = 0;
};

// the standard channel of haptic devices: the force to render, N, in the tracker frame
inline constexpr const char* kFeedbackForce = "force";

}  // namespace teletwin
