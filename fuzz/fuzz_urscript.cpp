// libFuzzer: a URScript program as the emulated controller receives it on its primary,
// secondary or real-time interface: compiled, and when it compiles run for a bounded number of
// cycles against a host that accepts every command (robots/ur5/urscript).

#include <cstdint>
#include <string>
#include <string_view>

#include "robots/ur5/urscript/interpreter.h"

namespace {

using teletwin::urscript::Vec6;

// accepts everything; motions end one cycle after they start; registers read back what was
// written to the output side and a fixed pattern on the input side
class AcceptingMachine : public teletwin::urscript::Machine {
 public:
  std::string MoveJ(const Vec6&, bool, double, double, double, double) override { return Motion(); }
  std::string MoveL(const Vec6&, bool, double, double, double, double) override { return Motion(); }
  std::string ServoJ(const Vec6&, double, double, double, double, double) override { return ""; }
  std::string SpeedJ(const Vec6&, double, double) override { return Motion(); }
  std::string SpeedL(const Vec6&, double, double) override { return Motion(); }
  std::string Stop(bool, double) override { return Motion(); }
  bool MotionDone() const override { return busy_ == 0; }
  Vec6 ActualQ() const override { return {0.1, -1.2, 1.3, -1.7, -1.57, 0.0}; }
  Vec6 ActualTcpPose() const override { return {0.4, 0.1, 0.3, 0.0, 3.14, 0.0}; }
  Vec6 ActualQd() const override { return {}; }
  Vec6 TargetQ() const override { return ActualQ(); }
  Vec6 TargetQd() const override { return {}; }
  Vec6 TargetTcpPose() const override { return ActualTcpPose(); }
  Vec6 ForwardKin(const Vec6& q, const Vec6*) const override { return q; }
  std::string InverseKin(const Vec6& x, const Vec6&, const Vec6*, Vec6* q) const override {
    if (x[0] > 1.0) return "no solution";
    *q = x;
    return "";
  }
  std::string SetTcp(const Vec6& tcp) override {
    tcp_ = tcp;
    return "";
  }
  Vec6 TcpOffset() const override { return tcp_; }
  int32_t ReadInputInt(int n) const override { return n % 3; }
  double ReadInputDouble(int n) const override { return 0.01 * n; }
  bool ReadInputBool(int n) const override { return n % 2 == 0; }
  int32_t ReadOutputInt(int n) const override { return out_int_[n]; }
  double ReadOutputDouble(int n) const override { return out_double_[n]; }
  bool ReadOutputBool(int n) const override { return out_bool_[n]; }
  void WriteOutputInt(int n, int32_t v) override { out_int_[n] = v; }
  void WriteOutputDouble(int n, double v) override { out_double_[n] = v; }
  void WriteOutputBool(int n, bool v) override { out_bool_[n] = v; }
  void TextMessage(const std::string& text) override { text_bytes_ += text.size(); }
  void Tick() {
    if (busy_ > 0) --busy_;
  }

 private:
  std::string Motion() {
    busy_ = 2;
    return "";
  }
  int busy_ = 0;
  int32_t out_int_[48] = {};
  double out_double_[48] = {};
  bool out_bool_[128] = {};
  size_t text_bytes_ = 0;
  Vec6 tcp_{};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  constexpr int kCycles = 40;
  teletwin::urscript::Limits limits;
  limits.slice_instructions = 20000;  // keeps one input under a few ms
  AcceptingMachine machine;
  teletwin::urscript::Interpreter interpreter(machine, 0.008);
  const std::string_view source(reinterpret_cast<const char*>(data), size);
  double now_s = 0.0;
  if (!interpreter.Start(source, now_s, limits)) return 0;
  for (int k = 0; k < kCycles && interpreter.Running(); ++k) {
    now_s += 0.008;
    machine.Tick();
    interpreter.Step(now_s);
  }
  return 0;
}
