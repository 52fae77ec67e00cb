// The UR controller emulation moves its active TCP on the movel's line (robots/ur5/ur_controller.h,
// robots/ur5/movel.h): a LinearMove carries the TCP (X_FlangeTcp, what set_tcp sets on a UR), the
// controller interpolates the TCP pose and solves the flange X_BaseTcp X_FlangeTcp^-1 each cycle.
// "Flange interpolation" below is what the emulation did before the TCP existed: the same target
// sent as the flange pose X_BaseTcp X_FlangeTcp^-1 with the identity TCP.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <numbers>
#include <vector>

#include "common/ideal_robot.h"
#include "core/random.h"
#include "robots/ur5/ur_controller.h"

namespace teletwin {
namespace {

constexpr double kGripperPoint_m = 0.122;  // seed 003's p_g along flange z (config/seed003.yaml)
// the closed-form IK round trip is ~1e-14 m (docs/SEED003.md, "UR5 IK branches"); a TCP that is
// "on the line" is within this of it, far below any deviation the flange line produces
constexpr double kOnLine_m = 1e-9;
constexpr double kOnSlerp_rad = 1e-9;
constexpr int kMaxCycles = 5000;  // 40 s of 8 ms cycles: every move here ends far sooner
constexpr double kCycle_s = 0.008;

using test::IdealRobot;

double DistanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double L2 = ab.squaredNorm();
  if (L2 == 0) return (p - a).norm();
  const double s = std::clamp((p - a).dot(ab) / L2, 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

// a figure for the test's XML report (gtest --gtest_output=xml), 3 significant digits
std::string Figure(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

// the angle of a rotation matrix [rad]
double RotationAngleOf(const Mat3& R) { return Eigen::AngleAxisd(R).angle(); }

Pose GripperTcp() {
  Pose X = Pose::Identity();
  X.translation() = Vec3(0, 0, kGripperPoint_m);
  return X;
}

Pose TcpAt(const VecX& q, const Pose& X_FlangeTcp) { return vr::UrForwardKinematics(q) * X_FlangeTcp; }

// the controller emulation in front of an ideal robot (it is where its last setpoint says) at q0
struct ControllerOnIdealRobot {
  IdealRobot robot{"ur5"};
  UrController c;
  ControllerOnIdealRobot(const VecX& q0, EventLog* events) : c(&robot, Ur5ControllerDefaults(kCycle_s), events) {
    robot.Send(0, JointServo{q0});
    c.Activate(0);
  }
  Pose Tcp(const Pose& X_FlangeTcp) const { return TcpAt(robot.State().q_rad, X_FlangeTcp); }
};

// one movel to rest through the controller in front of an ideal robot; the TCP X_FlangeTcp's
// path (FK of every joint setpoint times the TCP) and the flange path
struct MoveRun {
  std::vector<Pose> tcp, flange;
  std::vector<double> speed_m_s;  // the controller's TCP speed per cycle
  vr::MovelStatus status = vr::MovelStatus::kIdle;
  PortStatus sent = PortStatus::kOk;
};

MoveRun RunMoveL(const VecX& q0, const LinearMove& move, const Pose& X_FlangeTcp_measured) {
  ControllerOnIdealRobot arm(q0, nullptr);
  const IdealRobot& robot = arm.robot;
  UrController& c = arm.c;
  MoveRun run;
  double t = 0;
  run.sent = c.Send(t, move);
  run.tcp.push_back(TcpAt(robot.State().q_rad, X_FlangeTcp_measured));
  run.flange.push_back(vr::UrForwardKinematics(robot.State().q_rad));
  if (run.sent != PortStatus::kOk) return run;
  for (int k = 0; k < kMaxCycles; ++k) {
    t += kCycle_s;
    c.Cycle(t);
    run.tcp.push_back(TcpAt(robot.State().q_rad, X_FlangeTcp_measured));
    run.flange.push_back(vr::UrForwardKinematics(robot.State().q_rad));
    run.speed_m_s.push_back(c.Last().tool_speed_m_s);
    run.status = c.Last().status;
    if (run.status != vr::MovelStatus::kMoving && run.status != vr::MovelStatus::kBlending) break;
  }
  return run;
}

// the largest distance of the TCP path from the straight segment between its ends' targets
double LineDeviation(const MoveRun& run, const Vec3& a, const Vec3& b) {
  double worst = 0;
  for (const Pose& X : run.tcp) worst = std::max(worst, DistanceToSegment(X.translation(), a, b));
  return worst;
}

VecX StartJoints() {
  VecX q(6);
  q << 0.2, -1.6, 1.7, -1.7, -1.57, 0.3;  // tool pointing down, away from the singularities
  return q;
}

TEST(UrControllerTcp, PureRotationAboutTheTcpKeepsItStillWhileTheFlangeSweepsItsArc) {
  // analytic case: the target is the TCP's own position turned 40 deg about the flange's x axis
  // (perpendicular to the TCP offset, so the whole 0.122 m is the radius).
  // Interpolating the TCP keeps it where it is and swings the flange on the sphere of radius
  // 0.122 m about it (chord 2 r sin(20 deg) = 83.4 mm); interpolating the flange on its chord puts
  // the TCP r (1 - cos(20 deg)) = 7.36 mm off its point half way
  const VecX q0 = StartJoints();
  const Pose tool = GripperTcp();
  const Pose X0 = TcpAt(q0, tool);
  const double theta = 40.0 * std::numbers::pi / 180.0;
  LinearMove move;
  move.X_BaseTcp = X0;
  const Vec3 axis = X0.linear().col(0);
  move.X_BaseTcp.linear() = Eigen::AngleAxisd(theta, axis).toRotationMatrix() * X0.linear();
  move.X_FlangeTcp = tool;

  const MoveRun tcp_run = RunMoveL(q0, move, tool);
  ASSERT_EQ(tcp_run.status, vr::MovelStatus::kArrived);
  ASSERT_GT(tcp_run.tcp.size(), 20u);
  double tcp_drift = 0, radius_error = 0;
  for (size_t k = 0; k < tcp_run.tcp.size(); ++k) {
    tcp_drift = std::max(tcp_drift, (tcp_run.tcp[k].translation() - X0.translation()).norm());
    radius_error = std::max(radius_error, std::abs((tcp_run.flange[k].translation() - X0.translation()).norm() - kGripperPoint_m));
  }
  EXPECT_LT(tcp_drift, kOnLine_m);
  EXPECT_LT(radius_error, kOnLine_m) << "the flange stays on the sphere about the TCP";
  const double chord = (tcp_run.flange.back().translation() - tcp_run.flange.front().translation()).norm();
  EXPECT_NEAR(chord, 2 * kGripperPoint_m * std::sin(theta / 2), kOnLine_m);
  EXPECT_LT(RotationAngleOf(tcp_run.tcp.back().linear() * move.X_BaseTcp.linear().transpose()), kOnSlerp_rad);

  // the same target as a flange line (before the TCP): the TCP bulges by r (1 - cos(theta / 2))
  LinearMove flange_move;
  flange_move.X_BaseTcp = move.X_BaseTcp * tool.inverse();
  const MoveRun flange_run = RunMoveL(q0, flange_move, tool);
  ASSERT_EQ(flange_run.status, vr::MovelStatus::kArrived);
  double bulge = 0;
  for (const Pose& X : flange_run.tcp) bulge = std::max(bulge, (X.translation() - X0.translation()).norm());
  const double analytic = kGripperPoint_m * (1 - std::cos(theta / 2));
  // sampled every 8 ms near a flat maximum: within 1 % below the continuous peak
  EXPECT_LE(bulge, analytic * (1 + 1e-9));
  EXPECT_GE(bulge, analytic * 0.99);
}

TEST(UrControllerTcp, SeededRandomMovesKeepTheTcpOnItsLine) {
  // 200 moves from random configurations with a random TCP (up to 0.2 m out, turned up to
  // 0.5 rad) to random targets (up to 0.15 m per axis, turned up to 1 rad), v 0.25 m/s:
  // the TCP stays on the segment and on the slerp, keeps v, and lands on the target
  Rng rng(16003, "ur_tcp_random_moves");
  int arrived = 0, tried = 0;
  double worst_line = 0, worst_slerp = 0, worst_land = 0, worst_speed_ratio = 0, worst_flange_line = 0;
  for (int n = 0; n < 200; ++n) {
    VecX q0 = StartJoints();
    for (int i = 0; i < 6; ++i) q0[i] += rng.Uniform(-0.4, 0.4);
    Pose tool = Pose::Identity();
    tool.translation() = Vec3(rng.Uniform(-0.05, 0.05), rng.Uniform(-0.05, 0.05), rng.Uniform(0.05, 0.2));
    const Vec3 tool_axis = Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized();
    tool.linear() = Eigen::AngleAxisd(rng.Uniform(0, 0.5), tool_axis).toRotationMatrix();
    const Pose X0 = TcpAt(q0, tool);
    LinearMove move;
    move.X_FlangeTcp = tool;
    move.X_BaseTcp = X0;
    move.X_BaseTcp.translation() += Vec3(rng.Uniform(-0.15, 0.15), rng.Uniform(-0.15, 0.15), rng.Uniform(-0.15, 0.15));
    const Vec3 axis = Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized();
    move.X_BaseTcp.linear() = Eigen::AngleAxisd(rng.Uniform(0, 1.0), axis).toRotationMatrix() * X0.linear();
    ++tried;
    const MoveRun run = RunMoveL(q0, move, tool);
    if (run.status != vr::MovelStatus::kArrived) continue;  // a singularity or range on the way
    ++arrived;
    const Vec3 a = X0.translation(), b = move.X_BaseTcp.translation();
    worst_line = std::max(worst_line, LineDeviation(run, a, b));
    // the orientation follows the slerp on the same path parameter as the position
    const Quat qa(X0.linear()), qb(move.X_BaseTcp.linear());
    const double L = (b - a).norm();
    for (const Pose& X : run.tcp) {
      const double s = std::clamp((X.translation() - a).dot(b - a) / (L * L), 0.0, 1.0);
      worst_slerp = std::max(worst_slerp, RotationAngleOf(X.linear() * qa.slerp(s, qb).toRotationMatrix().transpose()));
    }
    worst_land = std::max(worst_land, (run.tcp.back().translation() - b).norm());
    for (double v : run.speed_m_s) worst_speed_ratio = std::max(worst_speed_ratio, v / move.speed_m_s);
    // the same target as a flange line
    LinearMove flange_move;
    flange_move.X_BaseTcp = move.X_BaseTcp * tool.inverse();
    const MoveRun flange_run = RunMoveL(q0, flange_move, tool);
    if (flange_run.status == vr::MovelStatus::kArrived)
      worst_flange_line = std::max(worst_flange_line, LineDeviation(flange_run, a, b));
  }
  EXPECT_GE(arrived, tried * 8 / 10) << "most random moves are reachable";
  EXPECT_LT(worst_line, kOnLine_m);
  EXPECT_LT(worst_slerp, 1e-7);  // the slerp parameter is recovered from the position: ~1e-8 rad
  EXPECT_LT(worst_land, kOnLine_m);
  EXPECT_LE(worst_speed_ratio, 1 + 1e-9) << "the TCP keeps the movel's v";
  // flange interpolation of the same moves puts the TCP centimetres off its line
  EXPECT_GT(worst_flange_line, 0.01);
  RecordProperty("tcp_line_deviation_m", Figure(worst_line));
  RecordProperty("flange_line_tcp_deviation_m", Figure(worst_flange_line));
}

TEST(UrControllerTcp, StreamedTargetsMoveTheTcpOnTheirLine) {
  // seed 003's path: one streamed movel per cycle (stream = true), targets walking along a line
  // at 0.2 m/s while the gripper turns 45 deg about a horizontal axis; each new line runs from
  // the current TCP to a target on the same line, so the TCP never leaves it. As flange lines the
  // TCP leaves it by millimetres.
  const VecX q0 = StartJoints();
  const Pose tool = GripperTcp();
  const Pose X0 = TcpAt(q0, tool);
  const Vec3 dir = Vec3(0.6, -0.3, 0.2).normalized();
  const double travel_m = 0.2, turn_rad = std::numbers::pi / 4;
  const int steps = 125;  // 1 s of 8 ms cycles
  auto target_at = [&](int k) {
    const double f = std::min(1.0, static_cast<double>(k) / steps);
    Pose X = X0;
    X.translation() += f * travel_m * dir;
    X.linear() = Eigen::AngleAxisd(f * turn_rad, Vec3::UnitY()).toRotationMatrix() * X0.linear();
    return X;
  };
  auto run_stream = [&](bool with_tcp) {
    ControllerOnIdealRobot arm(q0, nullptr);
    UrController& c = arm.c;
    LinearMove m;
    m.stream = true;
    m.speed_m_s = 0.25;
    m.X_FlangeTcp = with_tcp ? tool : Pose::Identity();
    double t = 0, worst = 0;
    const Vec3 a = X0.translation(), b = target_at(steps).translation();
    for (int k = 1; k <= steps + 100; ++k, t += kCycle_s) {
      const Pose X = target_at(k);
      m.X_BaseTcp = with_tcp ? X : X * tool.inverse();
      EXPECT_EQ(c.Send(t, m), PortStatus::kOk);
      c.Cycle(t);
      worst = std::max(worst, DistanceToSegment(arm.Tcp(tool).translation(), a, b));
    }
    const Pose end = arm.Tcp(tool);
    EXPECT_LT((end.translation() - b).norm(), 1e-6) << "the stream ends on its last target";
    EXPECT_LT(c.MaxCommandedSpeedRatio(), 1.0);
    return worst;
  };
  const double tcp_dev = run_stream(true), flange_dev = run_stream(false);
  EXPECT_LT(tcp_dev, kOnLine_m);
  // short lines (one per cycle, each turning a few degrees): the bulge is smaller than a single
  // movel's, 0.78 mm here
  EXPECT_GT(flange_dev, 0.5e-3);
  RecordProperty("tcp_stream_deviation_m", Figure(tcp_dev));
  RecordProperty("flange_stream_tcp_deviation_m", Figure(flange_dev));
}

TEST(UrControllerTcp, HoldStopsTheTcpAndAnUnreachableTargetIsRefused) {
  const VecX q0 = StartJoints();
  const Pose tool = GripperTcp();
  const Pose X0 = TcpAt(q0, tool);
  EventLog events;
  ControllerOnIdealRobot arm(q0, &events);
  UrController& c = arm.c;
  LinearMove move;
  move.X_FlangeTcp = tool;
  move.X_BaseTcp = X0;
  move.X_BaseTcp.translation() += Vec3(0.1, 0, 0);
  move.X_BaseTcp.linear() = Eigen::AngleAxisd(0.6, Vec3::UnitX()).toRotationMatrix() * X0.linear();
  ASSERT_EQ(c.Send(0, move), PortStatus::kOk);
  double t = 0;
  for (int k = 0; k < 40; ++k) c.Cycle(t += kCycle_s);
  EXPECT_TRUE(c.Tcp().isApprox(tool, 0)) << "the move's TCP is the active one";
  // a hold brakes the TCP where it is: within one cycle's travel at v, still on the line
  const Pose at_hold = arm.Tcp(tool);
  ASSERT_EQ(c.Send(t, Hold{}), PortStatus::kOk);
  for (int k = 0; k < 20; ++k) c.Cycle(t += kCycle_s);
  const Pose held = arm.Tcp(tool);
  EXPECT_LT((held.translation() - at_hold.translation()).norm(), 1e-12);
  EXPECT_LT(DistanceToSegment(held.translation(), X0.translation(), move.X_BaseTcp.translation()), kOnLine_m);
  EXPECT_EQ(c.Last().status, vr::MovelStatus::kArrived);
  // a TCP target 3 m away: refused with an event naming the TCP, and the robot holds
  LinearMove far = move;
  far.X_BaseTcp.translation() = Vec3(3, 0, 0.3);
  EXPECT_EQ(c.Send(t, far), PortStatus::kRefusedInvalid);
  ASSERT_EQ(events.Count("command_refused"), 1u);
  for (int k = 0; k < 10; ++k) c.Cycle(t += kCycle_s);
  EXPECT_LT((arm.Tcp(tool).translation() - held.translation()).norm(), 1e-12);
  // a TCP that is not finite is refused
  LinearMove bad = move;
  bad.X_FlangeTcp.translation().x() = std::nan("");
  EXPECT_EQ(c.Send(t, bad), PortStatus::kRefusedInvalid);
}

// --- the identity TCP is computed exactly as the flange line was before the TCP existed ---

class TraceInner final : public RobotPort {
 public:
  TraceInner() {
    info_.id = "ur5";
    info_.joint_names = {"a", "b", "c", "d", "e", "f"};
    info_.limits.lower_rad = VecX::Constant(6, -2 * std::numbers::pi);
    info_.limits.upper_rad = VecX::Constant(6, 2 * std::numbers::pi);
    info_.limits.max_speed_rad_s = VecX::Constant(6, std::numbers::pi);
    info_.limits.max_accel_rad_s2 = VecX::Constant(6, 15.7);
    s_.q_rad = StartJoints();
    s_.qd_rad = VecX::Zero(6);
    s_.valid = true;
  }
  std::string Name() const override { return "inner"; }
  const RobotInfo& Info() const override { return info_; }
  using RobotPort::Read;
  PortStatus Read(double) override { return PortStatus::kOk; }
  const JointState& State() const override { return s_; }
  PortStatus Send(double, const RobotCommand& c) override {
    if (auto* j = std::get_if<JointServo>(&c)) s_.q_rad = j->q_rad;
    return PortStatus::kOk;
  }

 private:
  RobotInfo info_;
  JointState s_;
};

// FNV-1a over the bytes of every cycle's joint setpoint, commanded flange pose and tool speed
struct TraceHash {
  uint64_t h = 1469598103934665603ull;
  long n = 0;
  void Add(double x) {
    unsigned char b[8];
    std::memcpy(b, &x, 8);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
    ++n;
  }
};

// a rotating movel to rest, 200 streamed targets on a curve, a hold
TraceHash DefaultTcpTrace(bool explicit_identity) {
  TraceInner inner;
  UrController c(&inner, Ur5ControllerDefaults(kCycle_s), nullptr);
  TraceHash h;
  c.Activate(0);
  auto record = [&] {
    const vr::MovelSample& s = c.Last();
    for (int i = 0; i < 6; ++i) h.Add(s.q_rad[i]);
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 4; ++k) h.Add(s.X_Base_flange.matrix()(r, k));
    h.Add(s.tool_speed_m_s);
  };
  double t = 0;
  const Pose X0 = vr::UrForwardKinematics(inner.State().q_rad);
  LinearMove m;
  if (explicit_identity) m.X_FlangeTcp = Pose::Identity();
  Pose target = X0;
  target.translation() += Vec3(0.12, -0.08, 0.1);
  target.linear() = Eigen::AngleAxisd(0.5, Vec3(0.3, 1, 0.2).normalized()).toRotationMatrix() * X0.linear();
  m.X_BaseTcp = target;
  c.Send(t, m);
  for (int k = 0; k < 400; ++k, t += kCycle_s) {
    c.Cycle(t);
    record();
  }
  m.stream = true;
  m.speed_m_s = 0.2;
  m.accel_m_s2 = 1.0;
  for (int k = 0; k < 200; ++k, t += kCycle_s) {
    Pose X = target;
    const double a = 0.02 * k;
    X.translation() += Vec3(0.1 * std::sin(a), 0.08 * (1 - std::cos(a)), -0.03 * a);
    X.linear() = Eigen::AngleAxisd(0.3 * std::sin(a), Vec3(1, 0, 0)).toRotationMatrix() * target.linear();
    m.X_BaseTcp = X;
    c.Send(t, m);
    c.Cycle(t);
    record();
  }
  c.Send(t, Hold{});
  for (int k = 0; k < 50; ++k, t += kCycle_s) {
    c.Cycle(t);
    record();
  }
  return h;
}

TEST(UrControllerTcp, TheDefaultTcpIsBitIdenticalToTheFlangeLineOfBefore) {
  // the hash of this trace computed by the emulation before LinearMove carried a TCP (commit
  // 81e288c, the same code with X_BaseFlange in place of X_BaseTcp; g++ -O0/-O1/-O3 and clang++
  // -O3 agree): every setpoint, flange pose and speed of 650 cycles, bit for bit
  constexpr uint64_t kBeforeTcpHash = 0x9a9d6a6e270c604dull;
  constexpr long kBeforeTcpValues = 12350;
  for (bool explicit_identity : {false, true}) {
    const TraceHash h = DefaultTcpTrace(explicit_identity);
    EXPECT_EQ(h.n, kBeforeTcpValues);
    EXPECT_EQ(h.h, kBeforeTcpHash) << "explicit identity TCP: " << explicit_identity;
  }
}

}  // namespace
}  // namespace teletwin
