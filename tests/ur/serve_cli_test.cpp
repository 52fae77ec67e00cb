// `teletwin serve ur5` from outside, as a user runs it: a served twin on loopback (ports the system
// picks, printed on its "listening" lines), teletwin's own scenarios run against it with
// `robot.driver: ur_rtde`, and the served twin ends where the headless trial ends.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "common/serve_process.h"
#include "common/test_support.h"
#include "core/realtime_pacer.h"

namespace teletwin {
namespace {

namespace fs = std::filesystem;
using test::FinalJoints;
using test::ParseFinal;
using test::ReadFile;
using test::RunCli;

// a tolerance between the served and the headless twin's final joints: the smoke scenario stops
// within 0.5 deg of each waypoint (tolerance_deg), both runs inside it
constexpr double kFinalTolRad = 0.0175;

// `teletwin serve ur5` on ports the system picks
class UrServe : public test::ServeProcess {
 public:
  UrServe() : ServeProcess(Args(), 6) {}
  // the driver's keys for this server; the link timeout is 0.5 s, not the 0.1 s default: ctest
  // runs two suites at once on two cores, and a stall of 0.1 s there is not a silent robot
  std::string DriverSets() const {
    return "--set link.timeout_s=0.5 --set robot.driver=ur_rtde --set robot.address=127.0.0.1:" + Port("rtde") +
           " --set robot.ports.dashboard=" + Port("dashboard") + " --set robot.ports.secondary=" + Port("secondary") +
           " --set robot.ports.gripper=" + Port("gripper");
  }

 private:
  static std::string Args() {
    std::string a = "ur5 --duration-s 120";
    for (const char* s : {"rtde", "primary", "secondary", "realtime", "dashboard", "gripper"})
      a += std::string(" --port=") + s + "=0";
    return a;
  }
};

fs::path Dir(const std::string& name) {
  fs::path d = fs::path(TELETWIN_TEST_BINARY_DIR) / "serve_cli" / name;
  fs::remove_all(d);
  return d;
}

TEST(ServeCli, SmokeScenarioThroughTheServedTwinEndsWhereTheHeadlessTrialEnds) {
  fs::path headless = Dir("headless"), driven = Dir("driven");
  auto h = RunCli("run scenarios/smoke_ur5.yaml --set duration_s=9 --out " + headless.string());
  ASSERT_EQ(h.code, 0) << h.text;
  UrServe serve;
  ASSERT_EQ(serve.Services(), 6u) << serve.Stop();
  auto r = RunCli("run scenarios/smoke_ur5.yaml --set duration_s=9 " + serve.DriverSets() + " --out " + driven.string());
  std::string served = serve.Stop();
  ASSERT_EQ(r.code, 0) << r.text << served;
  EXPECT_NE(r.text.find("realtime: "), std::string::npos) << "a real driver runs paced by the clock";
  auto qh = FinalJoints(headless / "trajectory.csv"), qd = FinalJoints(driven / "trajectory.csv");
  auto qs = ParseFinal(served);
  ASSERT_EQ(qh.size(), 6u);
  ASSERT_EQ(qd.size(), 6u);
  ASSERT_EQ(qs.size(), 6u) << served;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(qd[i], qh[i], kFinalTolRad) << "joint " << i << ": the mirror (the served robot, measured)";
    EXPECT_NEAR(qs[i], qh[i], kFinalTolRad) << "joint " << i << ": the served twin itself";
  }
  EXPECT_EQ(serve.Code(), 0);
  // every packet was recorded, and the recording replays the trial bit for bit
  ASSERT_TRUE(fs::exists(driven / "robot_packets.log"));
  fs::path replay = Dir("replay");
  auto rp = RunCli("run scenarios/smoke_ur5.yaml --set duration_s=9 " + serve.DriverSets() + " --replay-robot " +
                   (driven / "robot_packets.log").string() + " --out " + replay.string());
  ASSERT_EQ(rp.code, 0) << rp.text;
  EXPECT_EQ(ReadFile(replay / "trajectory.csv"), ReadFile(driven / "trajectory.csv"));
  std::string res = ReadFile(replay / "result.json");
  EXPECT_NE(res.find("\"robot.replay_mismatches\": 0"), std::string::npos) << res.substr(0, 2000);
}

// a tolerance between the served twin's final joints and the last ones the driver measured: the
// arm may still settle after the trial ends (the driver then stops it). The headless trial is no
// reference for the joints: the operator model closes its loop through what it sees, so over a
// real-time link (and more so on a loaded machine) it takes another path to the same goal, which
// the task's own check (the cube in the box) judges
constexpr double kTaskATolRad = 0.035;

TEST(ServeCli, SeedThreeTaskAThroughTheServedTwinPlacesTheCube) {
  fs::path driven = Dir("a_driven");
  UrServe serve;
  ASSERT_EQ(serve.Services(), 6u) << serve.Stop();
  // real time: the operator takes longer over the link than headless; 90 s leaves room
  auto r = RunCli("run scenarios/vr_pick_place_a.yaml --set duration_s=90 " + serve.DriverSets() + " --out " +
                  driven.string());
  std::string served = serve.Stop();
  ASSERT_EQ(r.code, 0) << r.text << served;
  std::string res = ReadFile(driven / "result.json");
  EXPECT_NE(res.find("\"task.success\": 1"), std::string::npos) << res.substr(0, 3000);
  auto qd = FinalJoints(driven / "trajectory.csv"), qs = ParseFinal(served);
  ASSERT_EQ(qd.size(), 6u);
  ASSERT_EQ(qs.size(), 6u) << served;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(qs[i], qd[i], kTaskATolRad) << "joint " << i << ": the served twin against the mirror";
}

TEST(ServeCli, PortTakenIsAClearErrorAndAUnknownServiceIsRefused) {
  UrServe first;
  ASSERT_EQ(first.Services(), 6u);
  auto r = RunCli("serve ur5 --duration-s 1 --port rtde=" + first.Port("rtde"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.text.find("rtde: cannot listen on 127.0.0.1:" + first.Port("rtde") + ": Address already in use"),
            std::string::npos)
      << r.text;
  r = RunCli("serve ur5 --port nosuch=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.text.find("no service 'nosuch'"), std::string::npos) << r.text;
  r = RunCli("serve kr7");
  EXPECT_EQ(r.code, 2);
}

TEST(ServeCli, DriverWithoutAControllerIsAClearError) {
  auto r = RunCli("run scenarios/smoke_ur5.yaml --set robot.driver=ur_rtde --set robot.address=127.0.0.1:1 "
                  "--set robot.ports.dashboard=1 --set robot.connect_timeout_s=0.5 --out " + Dir("none").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.text.find("dashboard: cannot connect to 127.0.0.1:1"), std::string::npos) << r.text;
}

}  // namespace
}  // namespace teletwin
