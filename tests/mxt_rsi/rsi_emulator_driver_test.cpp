// The RSI controller emulator and the kuka_rsi driver on loopback in one process: the emulator
// cycles on a thread at 4 ms in front of an ideal robot and sends to the sensor's port; the
// driver, or a raw sensor (or controller) socket behaving badly, runs in the test's thread. The
// sensor listens on a port of the test range (42020-42039): the controller must know it first.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "net/socket.h"
#include "robots/kr6/kuka_rsi_driver.h"
#include "robots/kr6/rsi_emulator.h"
#include "served.h"

namespace teletwin::rsi {
namespace {

using test::CycleThread;
using test::IdealRobot;
constexpr double kCycle = 0.004;
constexpr double kDeg = 180.0 / 3.14159265358979323846;

struct Served {
  IdealRobot robot{"kr6"};
  EventLog events;
  std::unique_ptr<RsiEmulator> emulator;
  std::unique_ptr<CycleThread> thread;
  Served(uint16_t sensor_port, RsiEmulatorConfig c = {}, const VecX* start = nullptr) {
    c.port = 0;
    c.peer = {"127.0.0.1", sensor_port};
    if (start) robot.Send(0, JointServo{*start});
    emulator = std::make_unique<RsiEmulator>(&robot, ArmById("kr6"), c, &events, nullptr);
    emulator->Listen();
    thread = std::make_unique<CycleThread>(kCycle, [this](double t) { emulator->Cycle(t); });
  }
  VecX Q() {
    VecX q;
    thread->With([&] { q = robot.State().q_rad; });
    return q;
  }
  std::string Reason() {
    std::string r;
    thread->With([&] { r = emulator->StopReason(); });
    return r;
  }
  template <class T>
  T Get(T (RsiEmulator::*f)() const) {
    T v{};
    thread->With([&] { v = (emulator.get()->*f)(); });
    return v;
  }
};

// a sensor socket: the next controller message, and answers to it
struct RawSensor {
  net::UdpSocket socket;
  net::Endpoint controller;
  explicit RawSensor(uint16_t port) : socket(*net::UdpSocket::Bind({"127.0.0.1", port}, nullptr)) {}
  // the newest message (older ones waiting are skipped), waiting at most timeout_s for one
  std::optional<RobotFrame> Next(double timeout_s = 0.2) {
    std::string buf;
    std::optional<RobotFrame> newest;
    double until = MonotonicNow() + timeout_s;
    for (int k = 0; k < 100000 && MonotonicNow() < until; ++k) {
      if (socket.RecvFrom(buf, &controller) == net::IoStatus::kOk) {
        newest = DecodeRobot(buf, nullptr);
        continue;
      }
      if (newest) return newest;
      if (!socket.WaitReadable(until - MonotonicNow())) break;
    }
    return newest;
  }
  void Answer(const std::array<double, 6>& ak, uint64_t ipoc) {
    SensorFrame f;
    f.correction_deg = ak;
    f.ipoc = ipoc;
    socket.SendTo(EncodeSensor(DefaultRsiConfig(), f), controller);
  }
  // answers n messages in time with ak; the last message
  std::optional<RobotFrame> AnswerEach(int n, const std::array<double, 6>& ak) {
    std::optional<RobotFrame> f;
    for (int k = 0; k < n; ++k) {
      f = Next();
      if (!f) return f;
      Answer(ak, f->ipoc);
    }
    return f;
  }
};

template <class Pred>
bool WaitFor(Pred p, double timeout_s = 2.0) {
  double until = MonotonicNow() + timeout_s;
  while (!p() && MonotonicNow() < until) SleepUntil(MonotonicNow() + 0.005);
  return p();
}

KukaRsiDriverConfig DriverConfig(uint16_t port) {
  KukaRsiDriverConfig c;
  c.listen = {"127.0.0.1", port};
  c.cycle_s = kCycle;
  c.timeout_s = 0.1;
  c.connect_timeout_s = 2;
  return c;
}

TEST(RsiEmulatorDriver, DriverMovesTheArmThroughAxisCorrections) {
  Served s(42020);
  EventLog events;
  KukaRsiDriver d(ArmById("kr6"), DriverConfig(42020), &events);
  ASSERT_EQ(d.Configure(), PortStatus::kOk) << d.LastError();
  const VecX home = s.Q();
  EXPECT_LT((d.State().q_rad - home).cwiseAbs().maxCoeff(), 1e-5) << "AIPos at RSI start (4 decimals of a degree)";
  double now = 0;
  d.Activate(now);
  VecX target = home;
  target[0] += 0.6;
  target[5] -= 1.0;
  VecX outside = home;
  outside[2] = DegToRad(160);  // A3 -120..156
  PortStatus refused = PortStatus::kOk;
  test::RunDriver(d, kCycle, 1, &now, [&](double t) {
    ASSERT_EQ(d.SendJoint(t, target), PortStatus::kOk);
    refused = d.SendJoint(t, outside);
  });
  EXPECT_EQ(refused, PortStatus::kRefusedRange);
  PortStatus st = test::RunDriver(d, kCycle, 250, &now, [](double) {});
  EXPECT_NE(st, PortStatus::kFault) << d.LastError();
  EXPECT_EQ(s.Get(&RsiEmulator::GetState), RsiEmulator::State::kRunning) << s.Reason();
  EXPECT_LT((s.Q() - target).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((d.State().q_rad - target).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_GT(d.Answers(), 190);
  ASSERT_EQ(d.State().q_target_rad.size(), target.size());
  EXPECT_LT((d.State().q_target_rad - target).cwiseAbs().maxCoeff(), 1e-5) << "ASPos, the setpoint";
  // a loaded CI machine wakes late now and then; a fifth late would be a broken exchange
  EXPECT_LT(s.Get(&RsiEmulator::Late), 50);
  // the end: the correction unchanged, then silence, and RSI stops on the controller
  EXPECT_EQ(d.Deactivate(now), PortStatus::kOk);
  EXPECT_TRUE(WaitFor([&] { return s.Get(&RsiEmulator::Stops) == 1; }));
  EXPECT_LT((s.Q() - target).cwiseAbs().maxCoeff(), 1e-6) << "the arm held where it was";
}

TEST(RsiEmulatorDriver, TooLargeCorrectionsStopRsi) {
  {
    // too fast: 10 degrees in one cycle
    Served s(42021);
    RawSensor sensor(42021);
    ASSERT_TRUE(sensor.AnswerEach(3, {0, 0, 0, 0, 0, 0}));
    ASSERT_TRUE(sensor.AnswerEach(1, {10, 0, 0, 0, 0, 0}));
    EXPECT_TRUE(WaitFor([&] { return s.Get(&RsiEmulator::Stops) == 1; }));
    EXPECT_NE(s.Reason().find("above its limit"), std::string::npos) << s.Reason();
    EXPECT_GT(s.robot.holds, 0);
  }
  {
    // outside a range: A1 starts 0.5 deg below its 170 deg limit
    VecX start = VecX::Map(ArmById("kr6").spec.home_rad.data(), 6);
    start[0] = DegToRad(169.5);
    Served s(42022, {}, &start);
    RawSensor sensor(42022);
    ASSERT_TRUE(sensor.AnswerEach(3, {0, 0, 0, 0, 0, 0}));
    ASSERT_TRUE(sensor.AnswerEach(1, {1, 0, 0, 0, 0, 0}));
    EXPECT_TRUE(WaitFor([&] { return s.Get(&RsiEmulator::Stops) == 1; }));
    EXPECT_NE(s.Reason().find("outside [-170, 170]"), std::string::npos) << s.Reason();
  }
  {
    // above the configured largest correction
    RsiEmulatorConfig c;
    c.max_correction_deg = 1;
    Served s(42023, c);
    RawSensor sensor(42023);
    for (int k = 1; k <= 3; ++k) ASSERT_TRUE(sensor.AnswerEach(1, {0.4 * k, 0, 0, 0, 0, 0}));
    EXPECT_TRUE(WaitFor([&] { return s.Get(&RsiEmulator::Stops) == 1; }));
    EXPECT_NE(s.Reason().find("exceeds the limit 1 deg"), std::string::npos) << s.Reason();
  }
}

TEST(RsiEmulatorDriver, LateWrongAndSilentAnswersAreCountedAndStopRsiAtTheLimit) {
  RsiEmulatorConfig c;
  c.late_limit = 10;
  c.restart_after_s = 0.2;
  c.first_ipoc = 4294967296ull - 12;  // 2^32 is passed within the first few cycles
  Served s(42024, c);
  RawSensor sensor(42024);
  auto f = sensor.AnswerEach(5, {0, 0, 0, 0, 0, 0});
  ASSERT_TRUE(f);
  EXPECT_GT(f->ipoc, 4294967295ull) << "IPOC is a 64-bit number";
  // wrong IPOC echoes: late, and counted as wrong when they arrive within their cycle (on a
  // loaded machine one may come after its cycle: then it is late without an answer), so echo
  // until four wrong ones are counted, at most 8 times (under the late limit of 10; the run of
  // late answers is reset below)
  int echoes = 0;
  for (; echoes < 8 && s.Get(&RsiEmulator::WrongIpoc) < 4; ++echoes) {
    auto g = sensor.Next();
    ASSERT_TRUE(g);
    sensor.Answer({0, 0, 0, 0, 0, 0}, g->ipoc - 4);
    if (echoes >= 3) WaitFor([&] { return s.Get(&RsiEmulator::WrongIpoc) >= 4; }, 0.05);
  }
  EXPECT_TRUE(WaitFor([&] { return s.Get(&RsiEmulator::WrongIpoc) >= 4; }));
  EXPECT_GE(s.Get(&RsiEmulator::Late), 4);
  // back in time resets the run of late answers, then silence stops RSI after 10
  ASSERT_TRUE(sensor.AnswerEach(3, {0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(s.Get(&RsiEmulator::Stops), 0);
  EXPECT_TRUE(WaitFor([&] { return s.Get(&RsiEmulator::Stops) == 1; }));
  EXPECT_NE(s.Reason().find("10 late answers in a row"), std::string::npos) << s.Reason();
  // it stops sending, then starts again and waits for a sensor
  EXPECT_TRUE(WaitFor([&] { return s.Get(&RsiEmulator::GetState) == RsiEmulator::State::kWaiting; }));
  ASSERT_TRUE(sensor.AnswerEach(2, {0, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(WaitFor([&] { return s.Get(&RsiEmulator::Runs) == 2; }));
}

TEST(RsiEmulatorDriver, GarbageAndAFloodToTheControllerAreCountedNeverACrash) {
  Served s(42025);
  RawSensor sensor(42025);
  auto f = sensor.AnswerEach(3, {0, 0, 0, 0, 0, 0});
  ASSERT_TRUE(f);
  std::mt19937 rng(13);
  const std::string good = EncodeSensor(DefaultRsiConfig(), SensorFrame{});
  for (int k = 0; k < 200; ++k) {
    std::string b = k % 2 ? good.substr(0, rng() % good.size()) : std::string(rng() % 2000 + 1, static_cast<char>(rng()));
    if (b.empty()) b = "<";
    sensor.socket.SendTo(b, sensor.controller);
  }
  for (int k = 0; k < 20000; ++k) sensor.socket.SendTo(good, sensor.controller);
  EXPECT_TRUE(WaitFor([&] { return s.Get(&RsiEmulator::Invalid) >= 100; }));
  const VecX before = s.Q();
  EXPECT_TRUE(sensor.AnswerEach(5, {0, 0, 0, 0, 0, 0})) << "still sending after the flood";
  EXPECT_NEAR((s.Q() - before).norm(), 0, 1e-9);
}

TEST(RsiEmulatorDriver, TheDriverDropsRepeatedIpocsAndGarbageAndFaultsOnASilentController) {
  // a raw controller: valid messages, a repeat, an older one, garbage, then silence
  auto controller = net::UdpSocket::Bind({"127.0.0.1", 0}, nullptr);
  ASSERT_TRUE(controller);
  KukaRsiDriverConfig c = DriverConfig(42026);
  EventLog events;
  KukaRsiDriver d(ArmById("kr6"), c, &events);
  RobotFrame f;
  f.aipos_deg = {0, -90, 90, 0, 45, 0};
  f.ipoc = 1000;
  std::thread feeder([&] {
    for (int k = 0; k < 50; ++k) {
      controller->SendTo(EncodeRobot(f), {"127.0.0.1", 42026});
      SleepUntil(MonotonicNow() + 0.01);
    }
  });
  ASSERT_EQ(d.Configure(), PortStatus::kOk) << d.LastError();
  feeder.join();
  double now = 0;
  d.Activate(now);
  RobotFrame g = f;
  g.ipoc = 5000;
  controller->SendTo(EncodeRobot(g), {"127.0.0.1", 42026});
  controller->SendTo(EncodeRobot(g), {"127.0.0.1", 42026});
  g.ipoc = 4996;
  controller->SendTo(EncodeRobot(g), {"127.0.0.1", 42026});
  controller->SendTo("<Rob TYPE=\"KUKA\"><RIst X=\"nan\"", {"127.0.0.1", 42026});
  controller->SendTo(std::string(3000, 'x'), {"127.0.0.1", 42026});
  SleepUntil(MonotonicNow() + 0.02);
  EXPECT_EQ(test::RunDriver(d, kCycle, 1, &now, [](double) {}), PortStatus::kOk);
  std::map<std::string, double> m;
  d.ReportMetrics(m);
  // the set-up copies of IPOC 1000 after the first (those sent before the driver bound are lost),
  // the repeat and the older one
  EXPECT_GE(m["link.repeated_ipoc"], 2 + 40);
  EXPECT_EQ(m["link.invalid"], 2);
  EXPECT_NEAR(d.State().q_rad[4], 45 / kDeg, 1e-9);
  const double silent_from = now;
  EXPECT_EQ(test::RunDriver(d, kCycle, 100, &now, [](double) {}), PortStatus::kFault);
  EXPECT_LE(now - silent_from, 0.1 + 2 * kCycle);
  EXPECT_NE(d.LastError().find("RSI has stopped on the controller"), std::string::npos) << d.LastError();
}

TEST(RsiEmulatorDriver, NoControllerIsAClearErrorWithinTheConnectTimeout) {
  KukaRsiDriverConfig c = DriverConfig(42027);
  c.connect_timeout_s = 0.3;
  EventLog events;
  KukaRsiDriver d(ArmById("kr6"), c, &events);
  const double t0 = MonotonicNow();
  EXPECT_EQ(d.Configure(), PortStatus::kFault);
  EXPECT_LT(MonotonicNow() - t0, 1.0);
  EXPECT_NE(d.LastError().find("no message from the controller on 127.0.0.1:42027"), std::string::npos) << d.LastError();
}

}  // namespace
}  // namespace teletwin::rsi
