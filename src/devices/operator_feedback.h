#pragma once
// What flows back to the operator end, as one explicit output of the loop: named numbers that
// plugins (FeedbackSource) declare at set-up and publish every robot cycle, delivered by the trial
// to the OperatorDevice (OperatorDevice::Feedback). A haptic device renders the channel `force`
// (N, tracker frame); an operator model perceives the scene from what a display would show it
// (seed 000's virtual robot and hands, seed 003's camera view of the task); a recording writes
// every delivery to feedback.csv. Operator models never read the simulation's state otherwise.
// Channel names are dotted (`tcp_virtual.x`); Declare3 declares the three of a vector.

#include <functional>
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

// A view (a struct of what a display shows) as channels, from one table of its fields: the
// source declares and writes them, the operator end binds and reads them, so both sides use the
// same names and the numbers are copied exactly. A field is 1 number (`name`), 3 (`name.x/y/z`)
// or 9 (`name.00` .. `name.22`, row-major).
template <typename View>
class ViewChannels {
 public:
  struct Field {
    std::string name;
    int size;                                          // 1, 3 or 9
    std::function<void(const View&, double*)> get;     // writes `size` numbers
    std::function<void(View&, const double*)> set;     // reads `size` numbers
  };
  explicit ViewChannels(std::vector<Field> fields) : fields_(std::move(fields)), index_(fields_.size(), -1) {}

  void Declare(OperatorFeedback& fb) {
    for (size_t i = 0; i < fields_.size(); ++i) {
      const Field& f = fields_[i];
      for (int k = 0; k < f.size; ++k) {
        const int j = fb.Declare(ChannelName(f, k));
        if (k == 0) index_[i] = j;
      }
    }
  }
  // false when the feedback does not carry this view (its first field is missing)
  bool Bind(const OperatorFeedback& fb) {
    for (size_t i = 0; i < fields_.size(); ++i) {
      index_[i] = fb.Find(ChannelName(fields_[i], 0));
      if (index_[i] < 0 && i == 0) return false;
    }
    return true;
  }
  void Write(const View& view, OperatorFeedback& fb) const {
    double x[9];
    for (size_t i = 0; i < fields_.size(); ++i) {
      if (index_[i] < 0) continue;
      fields_[i].get(view, x);
      for (int k = 0; k < fields_[i].size; ++k) fb.Set(index_[i] + k, x[k]);
    }
  }
  void Read(const OperatorFeedback& fb, View& view) const {
    double x[9];
    for (size_t i = 0; i < fields_.size(); ++i) {
      if (index_[i] < 0) continue;
      for (int k = 0; k < fields_[i].size; ++k) x[k] = fb.Get(index_[i] + k);
      fields_[i].set(view, x);
    }
  }

  // helpers for the usual field types
  static Field Number(std::string name, double View::*m) {
    return {std::move(name), 1, [m](const View& v, double* x) { x[0] = v.*m; }, [m](View& v, const double* x) { v.*m = x[0]; }};
  }
  static Field Flag(std::string name, bool View::*m) {
    return {std::move(name), 1, [m](const View& v, double* x) { x[0] = v.*m ? 1 : 0; },
            [m](View& v, const double* x) { v.*m = x[0] != 0; }};
  }
  static Field Vector(std::string name, Vec3 View::*m) {
    return {std::move(name), 3, [m](const View& v, double* x) { Eigen::Map<Vec3>{x} = v.*m; },
            [m](View& v, const double* x) { v.*m = Eigen::Map<const Vec3>(x); }};
  }
  // a 3x3 matrix as 9 numbers, row-major (`name.00` .. `name.22`)
  static Field Matrix(std::string name, Mat3 View::*m) {
    using RowMajor = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
    return {std::move(name), 9, [m](const View& v, double* x) { Eigen::Map<RowMajor>{x} = v.*m; },
            [m](View& v, const double* x) { v.*m = Eigen::Map<const RowMajor>(x); }};
  }

 private:
  static std::string ChannelName(const Field& f, int k) {
    if (f.size == 1) return f.name;
    if (f.size == 3) return f.name + "." + "xyz"[k];
    return f.name + "." + std::to_string(k / 3) + std::to_string(k % 3);
  }
  std::vector<Field> fields_;
  std::vector<int> index_;  // first channel of each field, -1 when absent
};

// the standard channel of haptic devices: the force to render, N, in the tracker frame
inline constexpr const char* kFeedbackForce = "force";

}  // namespace teletwin
