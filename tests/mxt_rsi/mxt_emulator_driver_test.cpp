// The MXT controller emulator and the melfa_mxt driver on loopback in one process: the emulator
// cycles on a thread at 7.1 ms in front of an ideal robot; the driver, or a raw UDP client that
// sends what a faulty client would, runs in the test's thread. Ports are the system's (port 0).

#include <gtest/gtest.h>

#include <cmath>
#include <atomic>
#include <random>
#include <thread>

#include "net/socket.h"
#include "robots/rv2a/melfa_mxt_driver.h"
#include "robots/rv2a/mxt_emulator.h"
#include "served.h"

namespace teletwin::mxt {
namespace {

using test::CycleThread;
using test::IdealRobot;
using test::kBoundS;
constexpr double kCycle = 0.0071;

struct Served {
  IdealRobot robot{"rv2a"};
  EventLog events;
  std::unique_ptr<MxtEmulator> emulator;
  std::unique_ptr<CycleThread> thread;
  explicit Served(MxtEmulatorConfig c = {}) {
    c.port = 0;
    emulator = std::make_unique<MxtEmulator>(&robot, ArmById("rv2a"), c, &events, nullptr);
    emulator->Listen();
    thread = std::make_unique<CycleThread>(kCycle, [this](double t) { emulator->Cycle(t); });
  }
  net::Endpoint Address() const { return emulator->Address(); }
  // a reading of the emulator between its cycles (it runs on the thread)
  template <class T>
  T Get(T (MxtEmulator::*f)() const) {
    T v{};
    thread->With([&] { v = (emulator.get()->*f)(); });
    return v;
  }
  std::string Error() {
    std::string e;
    thread->With([&] { e = emulator->ErrorText(); });
    return e;
  }
  VecX Q() {
    VecX q;
    thread->With([&] { q = robot.State().q_rad; });
    return q;
  }
};

// a client that sends raw packets and waits for answers
struct RawClient {
  net::UdpSocket socket;
  net::Endpoint to;
  explicit RawClient(net::Endpoint e) : socket(*net::UdpSocket::Bind({"127.0.0.1", 0}, nullptr)), to(std::move(e)) {}
  void Send(const std::string& bytes) { socket.SendTo(bytes, to); }
  // the next answer within timeout_s
  std::optional<MxtPacket> Answer(double timeout_s = 0.2) {
    std::string buf;
    double until = MonotonicNow() + timeout_s;
    while (MonotonicNow() < until) {
      if (!socket.WaitReadable(until - MonotonicNow())) break;
      if (socket.RecvFrom(buf, nullptr) == net::IoStatus::kOk) return Decode(buf, Direction::kAnswer, nullptr);
    }
    return std::nullopt;
  }
  std::optional<MxtPacket> Exchange(uint16_t command, uint32_t ccount, const VecX* q = nullptr, uint16_t type = kJoint) {
    MxtPacket p;
    p.command = command;
    p.send_type = type;
    p.recv_type = kJoint;
    p.extended = true;
    p.monitor[0].type = kFbJoint;
    p.ccount = ccount;
    if (q)
      for (int k = 0; k < q->size(); ++k) p.dat.value[static_cast<size_t>(k)] = (*q)[k];
    Send(Encode(p, Direction::kCommand));
    return Answer();
  }
};

MelfaMxtDriverConfig DriverConfig(const net::Endpoint& at) {
  MelfaMxtDriverConfig c;
  c.controller = at;
  c.cycle_s = kCycle;
  c.timeout_s = 0.1;
  c.connect_timeout_s = 2;
  return c;
}

TEST(MxtEmulatorDriver, DriverMovesTheArmWithinItsLimitsAndRefusalsNeverLeave) {
  Served s;
  EventLog events;
  MelfaMxtDriver d(ArmById("rv2a"), DriverConfig(s.Address()), &events);
  ASSERT_EQ(d.Configure(), PortStatus::kOk) << d.LastError();
  const VecX home = s.Q();
  EXPECT_NEAR((d.State().q_rad - home).norm(), 0, 1e-6) << "the first answer carries the arm's joints";
  double now = 0;
  d.Activate(now);
  VecX target = home;
  target[0] += 0.5;
  target[2] -= 0.3;
  VecX outside = home;
  outside[1] = DegToRad(150);  // J2 -45..135
  PortStatus refused = PortStatus::kOk;
  test::RunDriver(d, kCycle, 1, &now, [&](double t) {
    ASSERT_EQ(d.SendJoint(t, target), PortStatus::kOk);
    refused = d.SendJoint(t, outside);
  });
  EXPECT_EQ(refused, PortStatus::kRefusedRange);
  // 0.5 rad at 150 deg/s under 750 deg/s^2: about 0.4 s
  PortStatus st = test::RunDriver(d, kCycle, 140, &now, [](double) {});
  EXPECT_NE(st, PortStatus::kFault) << d.LastError();
  EXPECT_LT((s.Q() - target).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((d.State().q_rad - target).cwiseAbs().maxCoeff(), 1e-5) << "the measured joints came back";
  ASSERT_EQ(d.State().q_target_rad.size(), target.size());
  EXPECT_LT((d.State().q_target_rad - target).cwiseAbs().maxCoeff(), 1e-5) << "the answer's JOINT data: the command value";
  EXPECT_EQ(s.Get(&MxtEmulator::Errors), 0) << s.Error();
  EXPECT_GT(d.Answers(), 110);
  // a loaded CI machine wakes late now and then; a fifth lost would be a broken exchange
  EXPECT_LT(d.Lost(), 28);
  EXPECT_FALSE(d.RoundTripsS().empty());
  EXPECT_EQ(d.Deactivate(now), PortStatus::kOk);
}

TEST(MxtEmulatorDriver, TheHandFollowsItsOutputSignals) {
  Served s;
  EventLog events;
  MelfaMxtDriver d(ArmById("rv2a"), DriverConfig(s.Address()), &events);
  ASSERT_EQ(d.Configure(), PortStatus::kOk) << d.LastError();
  const double open_m = ArmById("rv2a").spec.gripper_open_m;
  EXPECT_EQ(d.State().gripper_m, open_m) << "signal 900 on: open";
  double now = 0;
  d.Activate(now);
  auto gripper = [&] {
    double g = -1;
    s.thread->With([&] { g = s.robot.State().gripper_m; });
    return g;
  };
  test::RunDriver(d, kCycle, 1, &now, [&](double t) { EXPECT_EQ(d.SendGripper(t, 0.0), PortStatus::kOk); });
  test::RunDriver(d, kCycle, 10, &now, [](double) {});
  EXPECT_EQ(gripper(), 0.0) << "HCLOSE: 901 on, 900 off";
  EXPECT_EQ(d.State().gripper_m, 0.0);
  test::RunDriver(d, kCycle, 1, &now, [&](double t) { EXPECT_EQ(d.SendGripper(t, 0.015), PortStatus::kOk); });
  test::RunDriver(d, kCycle, 10, &now, [](double) {});
  EXPECT_EQ(gripper(), open_m) << "a pneumatic hand is open or closed";
  EXPECT_EQ(d.State().gripper_m, open_m);
  EXPECT_EQ(events.Count("gripper_binary"), 1u);
  EXPECT_EQ(d.SendGripper(now, 0.05), PortStatus::kRefusedRange);
}

TEST(MxtEmulatorDriver, BadMovesAreTheControllersErrorAndTheArmHolds) {
  Served s;
  RawClient c(s.Address());
  auto a = c.Exchange(kCmdNull, 1);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->reserve, kErrNone);
  EXPECT_EQ(a->monitor[0].type, kFbJoint) << "the monitor slot is echoed";
  VecX home(6);
  for (int k = 0; k < 6; ++k) home[k] = a->monitor[0].dat.value[static_cast<size_t>(k)];
  EXPECT_NEAR((home - s.Q()).norm(), 0, 1e-6) << "with its data filled";
  const long holds = s.robot.holds;
  // out of range: error 1, the arm holds, and later MOVEs are ignored
  VecX q = home;
  q[1] = DegToRad(140);
  a = c.Exchange(kCmdMove, 2, &q);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->reserve, kErrRange);
  EXPECT_GT(s.robot.holds, holds);
  VecX small = home;
  small[0] += 0.001;
  a = c.Exchange(kCmdMove, 3, &small);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->reserve, kErrRange);
  EXPECT_NEAR((s.Q() - home).norm(), 0, 1e-6) << "in error, MOVE is ignored (home came as float32)";
  // END then NULL resets
  c.Exchange(kCmdEnd, 4);
  a = c.Exchange(kCmdNull, 1);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->reserve, kErrNone);
  // too fast: 0.5 rad in one cycle (70 rad/s)
  q = home;
  q[0] += 0.5;
  a = c.Exchange(kCmdMove, 2, &q);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->reserve, kErrSpeed);
  c.Exchange(kCmdEnd, 3);
  c.Exchange(kCmdNull, 1);
  // not a number
  q = home;
  q[3] = std::nan("");
  a = c.Exchange(kCmdMove, 2, &q);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->reserve, kErrNotFinite);
  c.Exchange(kCmdEnd, 3);
  c.Exchange(kCmdNull, 1);
  // a type it cannot execute
  a = c.Exchange(kCmdMove, 2, &home, kFbJoint);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->reserve, kErrType);
  c.Exchange(kCmdEnd, 3);
  c.Exchange(kCmdNull, 1);
  // a valid step, then the same counter again: the repeat is ignored (no answer, no motion)
  a = c.Exchange(kCmdMove, 2, &small);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->reserve, kErrNone);
  EXPECT_EQ(a->ccount, 2u);
  VecX other = small;
  other[0] += 0.001;
  const long repeated = s.Get(&MxtEmulator::Repeated);
  EXPECT_FALSE(c.Exchange(kCmdMove, 2, &other, kJoint));
  EXPECT_EQ(s.Get(&MxtEmulator::Repeated), repeated + 1);
  EXPECT_NEAR((s.Q() - small).norm(), 0, 1e-6);
  EXPECT_EQ(s.Get(&MxtEmulator::Errors), 4);
}

TEST(MxtEmulatorDriver, PoseAnswersAreTheForwardKinematicsAndAPoseMoveWithTheirFlagsGoesThere) {
  Served s;
  RawClient c(s.Address());
  const Arm& arm = ArmById("rv2a");
  // ask for FB_POSE in the first monitor slot
  MxtPacket p;
  p.command = kCmdNull;
  p.recv_type = kPose;
  p.extended = true;
  p.monitor[0].type = kFbPose;
  p.monitor[1].type = kFbJoint;
  p.monitor[2].type = kPulse;
  p.ccount = 1;
  c.Send(Encode(p, Direction::kCommand));
  auto a = c.Answer();
  ASSERT_TRUE(a);
  const VecX q = s.Q();
  const auto v = MelfaPose(arm.kinematics->Fk(q));
  for (size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(a->monitor[0].dat.value[k], v[k], k < 3 ? 1e-3 : 1e-6) << k << ": FB_POSE (mm, rad; float32)";
    EXPECT_NEAR(a->dat.value[k], v[k], k < 3 ? 1e-3 : 1e-6) << k << ": POSE";
  }
  for (int k = 0; k < 6; ++k) EXPECT_EQ(a->monitor[2].dat.value[static_cast<size_t>(k)], std::round(q[k] * 1e5)) << "PULSE";
  const uint32_t flags = a->monitor[0].dat.sflg1;
  EXPECT_LE(flags, 7u);
  // the pose 2 mm further along x, with the flags it reported: the arm goes to that pose
  Pose X = FromMelfaPose(v);
  X.translation().x() += 0.002;
  const auto w = MelfaPose(X);
  MxtPacket m;
  m.command = kCmdMove;
  m.send_type = kPose;
  m.recv_type = kFbPose;
  m.ccount = 2;
  for (size_t k = 0; k < 6; ++k) m.dat.value[k] = w[k];
  m.dat.sflg1 = flags;
  c.Send(Encode(m, Direction::kCommand));
  a = c.Answer();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->reserve, kErrNone) << s.Error();
  const Pose reached = arm.kinematics->Fk(s.Q());
  EXPECT_NEAR((reached.translation() - X.translation()).norm(), 0, 1e-4);
  // the other shoulder's flags have no in-range solution near here: error 4
  m.ccount = 3;
  m.dat.sflg1 = flags ^ 4u;
  c.Send(Encode(m, Direction::kCommand));
  a = c.Answer();
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->reserve == kErrPose || a->reserve == kErrSpeed) << a->reserve << " " << s.Error();
}

TEST(MxtEmulatorDriver, GarbageTruncatedPacketsAndAFloodAreCountedNeverACrash) {
  Served s;
  RawClient c(s.Address());
  std::mt19937 rng(13);
  MxtPacket p;
  p.command = kCmdNull;
  p.extended = true;
  const std::string good = Encode(p, Direction::kCommand);
  long sent_bad = 0;
  for (int k = 0; k < 300; ++k) {
    std::string b;
    if (k % 2 == 0) {
      b.resize(rng() % 300 + 1);
      for (char& ch : b) ch = static_cast<char>(rng());
      if (b.size() == kBasicSize || b.size() == kExtendedSize) b.push_back('x');
    } else {
      b = good.substr(0, static_cast<size_t>(k) % good.size());
      if (b.empty()) b = "z";
    }
    c.Send(b);
    ++sent_bad;
    // in batches the socket's buffer holds (the flood below is the case where it does not)
    if (k % 40 == 39) SleepUntil(MonotonicNow() + 0.03);
  }
  // every bad packet is read and counted
  double until = MonotonicNow() + 1.0;
  while (s.Get(&MxtEmulator::Invalid) < sent_bad && MonotonicNow() < until) SleepUntil(MonotonicNow() + 0.01);
  EXPECT_EQ(s.Get(&MxtEmulator::Invalid), sent_bad);
  auto a = c.Exchange(kCmdNull, 1);
  ASSERT_TRUE(a) << "a valid packet after garbage is answered";
  // a flood of 20000 packets: answered at most once per cycle, the arm does not move
  const VecX before = s.Q();
  const long answers = s.Get(&MxtEmulator::Answers);
  const double t0 = MonotonicNow();
  for (uint32_t k = 0; k < 20000; ++k) {
    p.ccount = 100 + k;
    c.Send(Encode(p, Direction::kCommand));
  }
  const double flood_s = MonotonicNow() - t0;
  SleepUntil(MonotonicNow() + 0.1);
  std::string buf;
  for (int k = 0; k < 30000 && c.socket.RecvFrom(buf, nullptr) == net::IoStatus::kOk; ++k) {
  }
  EXPECT_LE(s.Get(&MxtEmulator::Answers) - answers, static_cast<long>((flood_s + 0.1) / kCycle) + 3);
  EXPECT_NEAR((s.Q() - before).norm(), 0, 1e-12);
  a = c.Exchange(kCmdNull, 30000);
  ASSERT_TRUE(a) << "still answering after the flood";
}

TEST(MxtEmulatorDriver, ASilentControllerFaultsTheDriverWithinTheTimeout) {
  Served s;
  EventLog events;
  MelfaMxtDriver d(ArmById("rv2a"), DriverConfig(s.Address()), &events);
  ASSERT_EQ(d.Configure(), PortStatus::kOk) << d.LastError();
  double now = 0;
  d.Activate(now);
  ASSERT_NE(test::RunDriver(d, kCycle, 20, &now, [](double) {}), PortStatus::kFault);
  s.thread->Pause(true);
  const double silent_from = now;
  PortStatus st = test::RunDriver(d, kCycle, 100, &now, [](double) {});
  EXPECT_EQ(st, PortStatus::kFault);
  EXPECT_LE(now - silent_from, 0.1 + 3 * kCycle) << "within link.timeout_s";
  EXPECT_NE(d.LastError().find("no answer from the controller"), std::string::npos) << d.LastError();
  std::map<std::string, double> m;
  d.ReportMetrics(m);
  EXPECT_GE(m["link.lost"], 0.1 / kCycle - 2);
}

TEST(MxtEmulatorDriver, ASilentClientMakesTheArmHold) {
  MxtEmulatorConfig ec;
  ec.silent_hold_s = 0.1;
  Served s(ec);
  EventLog events;
  MelfaMxtDriver d(ArmById("rv2a"), DriverConfig(s.Address()), &events);
  ASSERT_EQ(d.Configure(), PortStatus::kOk) << d.LastError();
  double now = 0;
  d.Activate(now);
  VecX target = d.State().q_rad;
  target[0] += 1.0;
  test::RunDriver(d, kCycle, 20, &now, [&](double t) { d.SendJoint(t, target); });
  const long holds = s.robot.holds;
  // the client stops sending mid-move
  double until = MonotonicNow() + 1.0;
  while (s.Get(&MxtEmulator::SilentHolds) == 0 && MonotonicNow() < until) SleepUntil(MonotonicNow() + 0.01);
  EXPECT_EQ(s.Get(&MxtEmulator::SilentHolds), 1);
  EXPECT_GT(s.robot.holds, holds);
}

TEST(MxtEmulatorDriver, NoControllerIsAClearErrorWithinTheConnectTimeout) {
  auto probe = net::UdpSocket::Bind({"127.0.0.1", 0}, nullptr);
  ASSERT_TRUE(probe);
  MelfaMxtDriverConfig c = DriverConfig(probe->Local());  // nobody answers there
  c.connect_timeout_s = 0.3;
  EventLog events;
  MelfaMxtDriver d(ArmById("rv2a"), c, &events);
  const double t0 = MonotonicNow();
  EXPECT_EQ(d.Configure(), PortStatus::kFault);
  EXPECT_LT(MonotonicNow() - t0, 1.0);
  EXPECT_NE(d.LastError().find("no answer from the controller at " + probe->Local().ToString()), std::string::npos)
      << d.LastError();
}

}  // namespace
}  // namespace teletwin::mxt

namespace teletwin::mxt {
namespace {

TEST(MxtEmulatorDriver, TheDriverCountsLateWrongNanAndGarbageAnswersAndKeepsItsState) {
  // a raw controller answering every packet in one of five bad or good ways
  auto controller = net::UdpSocket::Bind({"127.0.0.1", 0}, nullptr);
  ASSERT_TRUE(controller);
  std::atomic<bool> stop{false};
  std::thread t([&] {
    std::string buf;
    net::Endpoint from;
    std::vector<std::pair<double, std::string>> later;
    const double end = MonotonicNow() + test::kBoundS;
    while (!stop && MonotonicNow() < end) {
      for (auto it = later.begin(); it != later.end();) {
        if (MonotonicNow() >= it->first) {
          controller->SendTo(it->second, from);
          it = later.erase(it);
        } else {
          ++it;
        }
      }
      if (!controller->WaitReadable(0.001) || controller->RecvFrom(buf, &from) != net::IoStatus::kOk) continue;
      auto p = Decode(buf, Direction::kCommand, nullptr);
      if (!p) continue;
      MxtPacket a = *p;
      for (size_t k = 0; k < 6; ++k) a.monitor[0].dat.value[k] = 0.1 * static_cast<double>(k);
      const uint32_t kind = p->command == kCmdNull ? 4 : p->ccount % 5;
      if (kind == 0) a.monitor[0].dat.value[2] = std::nan("");
      if (kind == 2) a.ccount += 1000;
      std::string bytes = Encode(a, Direction::kAnswer);
      if (kind == 3) bytes = bytes.substr(0, 13);
      if (kind == 1)
        later.emplace_back(MonotonicNow() + 3 * kCycle, bytes);
      else
        controller->SendTo(bytes, from);
    }
  });
  EventLog events;
  MelfaMxtDriver d(ArmById("rv2a"), DriverConfig(controller->Local()), &events);
  ASSERT_EQ(d.Configure(), PortStatus::kOk) << d.LastError();
  double now = 0;
  d.Activate(now);
  PortStatus st = test::RunDriver(d, kCycle, 100, &now, [](double) {});
  stop = true;
  t.join();
  EXPECT_NE(st, PortStatus::kFault) << "one good answer in five keeps the link alive: " << d.LastError();
  std::map<std::string, double> m;
  d.ReportMetrics(m);
  EXPECT_GE(m["link.invalid"], 40) << "NaN, never-sent counters and truncated answers";
  EXPECT_GE(m["link.late_answers"], 10) << "answers after their 2-cycle window";
  EXPECT_GE(m["link.lost"], 50) << "late, never-sent and truncated: 3 in 5 (a NaN answer came, it was invalid)";
  EXPECT_TRUE(d.State().q_rad.allFinite());
  EXPECT_NEAR(d.State().q_rad[2], 0.2, 1e-6);
}

}  // namespace
}  // namespace teletwin::mxt
