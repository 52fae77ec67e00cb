#pragma once
// A recording Machine for the URScript interpreter tests: the register file, the commands the
// program sent, and motions that take a set number of cycles (Tick() once per Step).

#include <string>
#include <vector>

#include "robots/ur5/urscript/interpreter.h"

namespace teletwin::urscript {

struct MotionCall {
  std::string kind;     // movej, movel, servoj, speedj, speedl, stopj, stopl
  Vec6 target{};
  bool target_is_pose = false;
  double a = 0, v = 0, t = 0, r = 0, lookahead = 0, gain = 0;
  int64_t tick = 0;     // Tick() count when it was sent
};

class FakeMachine : public Machine {
 public:
  std::string MoveJ(const Vec6& q, bool is_pose, double a, double v, double t, double r) override {
    return Motion({"movej", q, is_pose, a, v, t, r, 0, 0, ticks});
  }
  std::string MoveL(const Vec6& p, bool is_pose, double a, double v, double t, double r) override {
    return Motion({"movel", p, is_pose, a, v, t, r, 0, 0, ticks});
  }
  std::string ServoJ(const Vec6& q, double a, double v, double t, double lookahead, double gain) override {
    calls.push_back({"servoj", q, false, a, v, t, 0, lookahead, gain, ticks});
    actual_q = q;
    return fault;
  }
  std::string SpeedJ(const Vec6& qd, double a, double t) override { return Motion({"speedj", qd, false, a, 0, t, 0, 0, 0, ticks}); }
  std::string SpeedL(const Vec6& xd, double a, double t) override { return Motion({"speedl", xd, false, a, 0, t, 0, 0, 0, ticks}); }
  std::string Stop(bool linear, double a) override { return Motion({linear ? "stopl" : "stopj", {}, false, a, 0, 0, 0, 0, 0, ticks}); }
  bool MotionDone() const override { return motion_left == 0; }
  Vec6 ActualQ() const override { return actual_q; }
  Vec6 ActualTcpPose() const override { return actual_pose; }
  Vec6 ActualQd() const override { return actual_qd; }
  Vec6 TargetQ() const override { return target_q; }
  Vec6 TargetQd() const override { return target_qd; }
  Vec6 TargetTcpPose() const override { return target_pose; }
  // a "kinematics" easy to check: the pose is q shifted by the TCP's x; IK inverts it, and
  // refuses poses with x[0] > 10
  Vec6 ForwardKin(const Vec6& q, const Vec6* tcp) const override {
    Vec6 x = q;
    x[0] += tcp ? (*tcp)[0] : active_tcp_x;
    return x;
  }
  std::string InverseKin(const Vec6& x, const Vec6& qnear, const Vec6* tcp, Vec6* q) const override {
    if (x[0] > 10) return "no inverse kinematics solution for the pose";
    *q = x;
    (*q)[0] -= tcp ? (*tcp)[0] : active_tcp_x;
    last_qnear = qnear;
    return "";
  }
  int32_t ReadInputInt(int n) const override { return in_int[n]; }
  double ReadInputDouble(int n) const override { return in_double[n]; }
  bool ReadInputBool(int n) const override { return in_bool[n]; }
  int32_t ReadOutputInt(int n) const override { return out_int[n]; }
  double ReadOutputDouble(int n) const override { return out_double[n]; }
  bool ReadOutputBool(int n) const override { return out_bool[n]; }
  void WriteOutputInt(int n, int32_t v) override { out_int[n] = v; }
  void WriteOutputDouble(int n, double v) override { out_double[n] = v; }
  void WriteOutputBool(int n, bool v) override { out_bool[n] = v; }
  void TextMessage(const std::string& text) override { messages.push_back(text); }
  // set_tcp: recorded as a call at this tick (kind "set_tcp"); the fake kinematics uses its x
  std::string SetTcp(const Vec6& tcp) override {
    calls.push_back({"set_tcp", tcp, true, 0, 0, 0, 0, 0, 0, ticks});
    active_tcp = tcp;
    active_tcp_x = tcp[0];
    return "";
  }
  Vec6 TcpOffset() const override { return active_tcp; }

  // one controller cycle of the fake robot: a running motion gets one cycle closer to done
  void Tick() {
    ++ticks;
    if (motion_left > 0) --motion_left;
  }

  std::vector<MotionCall> calls;
  std::vector<std::string> messages;
  int motion_cycles = 3;  // cycles a movej/movel/stop/speed-without-t takes
  int motion_left = 0;
  int64_t ticks = 0;
  std::string fault;      // returned by every motion command when not empty
  Vec6 actual_q{};
  Vec6 actual_pose{};
  Vec6 actual_qd{};
  Vec6 target_q{};
  Vec6 target_qd{};
  Vec6 target_pose{};
  double active_tcp_x = 0.1;
  Vec6 active_tcp{0.1, 0, 0, 0, 0, 0};
  mutable Vec6 last_qnear{};
  int32_t in_int[48] = {};
  double in_double[48] = {};
  bool in_bool[128] = {};
  int32_t out_int[48] = {};
  double out_double[48] = {};
  bool out_bool[128] = {};

 private:
  std::string Motion(MotionCall c) {
    calls.push_back(c);
    motion_left = motion_cycles;
    return fault;
  }
};

// steps the interpreter (and the fake robot) until it leaves kRunning or max_cycles pass; the
// cycles stepped
inline int RunCycles(Interpreter& in, FakeMachine& m, int max_cycles, double* now_s) {
  int n = 0;
  while (n < max_cycles && in.Running()) {
    *now_s += in.period_s();
    m.Tick();
    in.Step(*now_s);
    ++n;
  }
  return n;
}

}  // namespace teletwin::urscript
