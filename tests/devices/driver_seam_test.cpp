// `operator.driver` in a scenario: the keys are read strictly by the driver's factory, exactly one
// of operator.model and operator.driver, an unknown driver names the known ones; a trial driven
// by a FASTRAK records its samples in operator.csv (which replays), and a device that falls
// silent stops the trial safely (safety_stop:operator_watchdog, the robot held).

#include <gtest/gtest.h>

#include <array>
#include <fstream>

#include "devices/operator_recording.h"
#include "scenario/scenario.h"
#include "scenario/trial.h"
#include "tests/devices/device_test_support.h"
#include "tests/devices/fastrak_emulator.h"

namespace teletwin {
namespace {

namespace fs = std::filesystem;
using test::FastrakEmulator;
using test::Pty;
using test::TempDir;

class DriverSeam : public ::testing::Test {
 protected:
  void SetUp() override { setenv("TELETWIN_DATA_DIR", (std::string(TELETWIN_TEST_DATA_DIR) + "/root").c_str(), 1); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  // the ConfigError message of building a trial from `text`
  std::string Error(const std::string& text) {
    try {
      Trial t(LoadScenario(Write("s.yaml", text)));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  TempDir dir_;
};

TEST_F(DriverSeam, KeysAreStrictAndNamed) {
  const std::string head = "robot: testarm\nduration_s: 1\n";
  std::string e = Error(head + "operator: {model: scripted, driver: fastrak}\n");
  EXPECT_NE(e.find("not both"), std::string::npos) << e;
  e = Error(head + "operator: {driver: tracker9000}\n");
  EXPECT_NE(e.find("'tracker9000' is not one of: "), std::string::npos) << e;
  EXPECT_NE(e.find("fastrak"), std::string::npos) << e;
  e = Error(head + "operator: {driver: fastrak, stations: {1: right_hand}}\n");
  EXPECT_NE(e.find("operator.device"), std::string::npos) << e;
  e = Error(head + "operator: {driver: fastrak, device: /dev/null, baud: 12345, stations: {1: right_hand}}\n");
  EXPECT_NE(e.find("operator.baud"), std::string::npos) << e;
  EXPECT_NE(e.find("12345"), std::string::npos) << e;
  e = Error(head + "operator: {driver: fastrak, device: /dev/null, stations: {1: elbow}}\n");
  EXPECT_NE(e.find("'elbow' is not a tracked point"), std::string::npos) << e;
  e = Error(head + "operator: {driver: fastrak, device: /dev/null, stations: {1: head}, colour: red}\n");
  EXPECT_NE(e.find("colour"), std::string::npos) << e;
  e = Error(head + "operator: {driver: fastrak, device: /nonexistent/tty, stations: {1: head}}\n");
  EXPECT_NE(e.find("operator.device"), std::string::npos) << e;
  EXPECT_NE(e.find("/nonexistent/tty"), std::string::npos) << e;
}

TEST_F(DriverSeam, SilentDeviceStopsTheTrialSafelyAndTheSessionReplays) {
  Pty pty;
  FastrakEmulator emu(pty.Master(), 0x1);
  emu.SetPose(1, Vec3(10, 0, 0), Vec3::Zero());
  // long enough in simulated time that only the device's silence can end it
  const std::string yaml = "robot: testarm\nduration_s: 200\nexpect_termination: any\n"
                           "operator: {driver: fastrak, device: " + pty.SlavePath() +
                           ", stations: {1: right_hand}, timeout_s: 0.1}\n";
  Trial trial(LoadScenario(Write("live.yaml", yaml)));
  // the device falls silent once the trial has seen samples
  std::thread mute([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    emu.Mute(true);
  });
  const TrialResult r = trial.Run();
  mute.join();
  EXPECT_EQ(r.outcome.reason, "safety_stop:operator_watchdog");
  EXPECT_LT(r.outcome.time_s, 200);
  EXPECT_FALSE(r.success);
  bool fault_event = false, timeout_event = false;
  for (const Event& ev : r.events) {
    fault_event |= ev.kind == "operator_fault";
    timeout_event |= ev.kind == "device_timeout";
  }
  EXPECT_TRUE(fault_event);
  EXPECT_TRUE(timeout_event);
  EXPECT_GT(r.metrics.at("operator.samples"), 0);
  EXPECT_EQ(r.metrics.at("operator.timeouts"), 1);
  // what the device gave is in operator.csv, and replays
  WriteOutputs(trial, r, dir_ / "out");
  const OperatorRecording rec = ReadOperatorCsv(dir_ / "out/operator.csv");
  ASSERT_GT(rec.size(), 0u);
  EXPECT_NEAR(rec.frames.back().Point(Tracked::kRightHand).translation().x(), 0.254, 1e-6);
  const std::string replay = "robot: testarm\nduration_s: 1\nexpect_termination: duration\noperator: {model: replay, file: " +
                             (dir_ / "out/operator.csv") + "}\n";
  Trial again(LoadScenario(Write("replay.yaml", replay)));
  const TrialResult r2 = again.Run();
  EXPECT_EQ(r2.outcome.reason, "duration");
}

}  // namespace
}  // namespace teletwin

namespace teletwin {
namespace {

// seed 000's keyboard baseline with a person at a real keyboard: the scenario vms_1-5 (1 s) with
// operator.driver keyboard on a pty, in toggle mode (one press holds a key)
struct Vms15AtAKeyboard {
  test::Pty pty;
  Trial trial;
  Vms15AtAKeyboard()
      : trial((unsetenv("TELETWIN_DATA_DIR"),
               LoadScenario(DataPath("scenarios/vms_1-5.yaml"),
                            {"duration_s=1.0", "operator.driver=keyboard", "operator.device=" + pty.SlavePath(),
                             "operator.keys=toggle", "expect_termination=any"}))) {}
  // the keys typed before the trial runs
  void Type(const std::string& keys) {
    test::WriteAll(pty.Master(), keys.data(), keys.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
};

// held keys jog the robot's tcp exactly as the model's keys would
TEST(KeyboardBaseline, RealKeysJogTheRobotInVms15) {
  Vms15AtAKeyboard k;
  k.Type("r");  // Z+ held from the start
  const TrialResult r = k.trial.Run();
  EXPECT_EQ(r.outcome.reason, "duration") << r.outcome.detail;
  EXPECT_EQ(r.metrics.at("jog.key_presses"), 1);
  EXPECT_GT(r.metrics.at("jog.jog_time_s"), 0.9);
  EXPECT_EQ(r.metrics.at("operator.key_presses"), 1);
}

// JOINT mode from a real keyboard: `2` then `r` (toggle: held) jogs J3 alone at the joint jog speed
TEST(KeyboardBaseline, JointModeKeysJogOneJointInVms15) {
  Vms15AtAKeyboard k;
  k.Type("2r");
  Trial& trial = k.trial;
  const mjModel* m = trial.Model();
  const char* names[6] = {"J1", "J2", "J3", "J4", "J5", "J6"};
  std::array<double, 6> q0{};
  for (int k = 0; k < 6; ++k) q0[k] = trial.Data()->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, names[k])]];
  const TrialResult r = trial.Run();
  EXPECT_EQ(r.outcome.reason, "duration") << r.outcome.detail;
  const double jog_s = r.metrics.at("jog.jog_time_s");
  EXPECT_GT(jog_s, 0.9);
  for (int k = 0; k < 6; ++k) {
    const double dq = trial.Data()->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, names[k])]] - q0[k];
    // J3 at the scenario's 0.2094 rad/s (12 deg/s) less the servo's few cycles of lag; the others held
    if (k == 2) EXPECT_NEAR(dq, 0.2094 * jog_s, 0.2094 * 0.1) << names[k];
    else EXPECT_NEAR(dq, 0.0, 2e-3) << names[k];
  }
}

}  // namespace
}  // namespace teletwin
