#include "scenario/scenario.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/test_support.h"
#include "scenario/trial.h"

namespace teletwin {
namespace {
namespace fs = std::filesystem;

std::string Root() { return std::string(TELETWIN_TEST_DATA_DIR) + "/root"; }

class ScenarioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("TELETWIN_DATA_DIR", Root().c_str(), 1);
    dir_ = fs::path(TELETWIN_TEST_BINARY_DIR) / ("scenario_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  // the message of the ConfigError a load throws (fails the test if none)
  std::string ErrorOf(const std::string& path, std::vector<std::string> sets = {}) {
    try {
      ScenarioConfig c = LoadScenario(path, sets);
      Trial t(c);
    } catch (const ConfigError& e) {
      return e.what();
    } catch (const MujocoError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for " << path;
    return "";
  }
  fs::path dir_;
};

constexpr const char* kGood = R"(robot: testarm
seed: 3
duration_s: 6
plugins:
  - type: joint_waypoints
    waypoints_deg:
      - [30, 20]
      - [-40, -60]
)";

TEST_F(ScenarioTest, LoadsWithDefaultsLayered) {
  const ScenarioConfig c = LoadScenario(Write("good.yaml", kGood));
  EXPECT_EQ(c.name, "good");
  EXPECT_EQ(c.seed, 3u);
  EXPECT_DOUBLE_EQ(c.duration_s, 6);           // from the file
  EXPECT_DOUBLE_EQ(c.robot_cycle_s, 0.004);    // from defaults.yaml's robots.testarm
  EXPECT_DOUBLE_EQ(c.trajectory_rate_hz, 50);  // from defaults.yaml
  ASSERT_EQ(c.plugins.size(), 1u);
  EXPECT_EQ(c.plugins[0].type, "joint_waypoints");
}

TEST_F(ScenarioTest, UnknownKeyNamesFileLineAndKey) {
  const std::string p = Write("unknown.yaml", std::string(kGood) + "physics:\n  timestep_s: 0.001\n  substeps: 4\n");
  const std::string msg = ErrorOf(p);
  EXPECT_NE(msg.find("unknown.yaml:11"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'physics.substeps'"), std::string::npos) << msg;
}

TEST_F(ScenarioTest, WrongTypeNamesValue) {
  const std::string p = Write("type.yaml", "robot: testarm\nduration_s: ten\n");
  const std::string msg = ErrorOf(p);
  EXPECT_NE(msg.find("type.yaml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("duration_s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'ten'"), std::string::npos) << msg;
}

TEST_F(ScenarioTest, OutOfRangeNamesValueAndBounds) {
  const std::string p = Write("range.yaml", "robot: testarm\nlink:\n  loss: 1.5\n");
  const std::string msg = ErrorOf(p);
  EXPECT_NE(msg.find("range.yaml:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("link.loss"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("outside [0, 0.99]"), std::string::npos) << msg;
}

TEST_F(ScenarioTest, WaypointOutOfJointRangeNamesJoint) {
  const std::string p = Write("wp.yaml", "robot: testarm\nplugins:\n  - type: joint_waypoints\n    waypoints_deg: [[0, 0], [10, 150]]\n");
  const std::string msg = ErrorOf(p);
  EXPECT_NE(msg.find("wp.yaml:4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("joint J2 value 150"), std::string::npos) << msg;
}

TEST_F(ScenarioTest, PluginUnknownParameterAndType) {
  std::string msg = ErrorOf(Write("pp.yaml", "robot: testarm\nplugins:\n  - type: joint_waypoints\n    waypoints_deg: [[0, 0]]\n    speed: 3\n"));
  EXPECT_NE(msg.find("pp.yaml:5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("plugins.0.speed"), std::string::npos) << msg;
  msg = ErrorOf(Write("pt.yaml", "robot: testarm\nplugins:\n  - type: teleport\n"));
  EXPECT_NE(msg.find("pt.yaml:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'teleport' is not one of"), std::string::npos) << msg;
}

TEST_F(ScenarioTest, MalformedYamlNamesLineAndColumn) {
  const std::string msg = ErrorOf(Write("bad.yaml", "robot: testarm\nplugins: [\n  - type: x\n"));
  EXPECT_NE(msg.find("bad.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
}

TEST_F(ScenarioTest, MissingModelAndBrokenScene) {
  std::string msg = ErrorOf(Write("nomodel.yaml", "robot: hal9000\n"));
  EXPECT_NE(msg.find("nomodel.yaml:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("models/robots/hal9000.xml"), std::string::npos) << msg;
  msg = ErrorOf(Write("noscene.yaml", "robot: testarm\nscene: models/scenes/gone.xml\n"));
  EXPECT_NE(msg.find("noscene.yaml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("gone.xml"), std::string::npos) << msg;
  msg = ErrorOf(Write("broken.yaml", "robot: testarm\nscene: models/scenes/broken_scene.xml\n"));
  EXPECT_NE(msg.find("broken_scene.xml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no_such_joint"), std::string::npos) << msg;
}

TEST_F(ScenarioTest, PeriodNotWholeTicksNamesPlugin) {
  const std::string msg = ErrorOf(Write("period.yaml", std::string(kGood) + "robot_cycle_s: 0.0071\n"));
  EXPECT_NE(msg.find("plugins.0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a whole number of physics ticks"), std::string::npos) << msg;
}

TEST_F(ScenarioTest, SetOverridesAndNamesItsSource) {
  const std::string p = Write("set.yaml", kGood);
  ScenarioConfig c = LoadScenario(p, {"duration_s=2.5", "plugins.0.dwell_s=0.3", "link.delay_s=0.02"});
  EXPECT_DOUBLE_EQ(c.duration_s, 2.5);
  EXPECT_DOUBLE_EQ(c.link.delay_s, 0.02);
  const std::string msg = ErrorOf(p, {"physics.timestep_s=-1"});
  EXPECT_NE(msg.find("--set physics.timestep_s"), std::string::npos) << msg;
  EXPECT_THROW(LoadScenario(p, {"novalue"}), ConfigError);
}

TEST_F(ScenarioTest, SameSeedGivesByteIdenticalResults) {
  // a lossy, jittery link makes the run depend on the seed
  const std::string p = Write("det.yaml", std::string(kGood) + "link: {delay_s: 0.01, jitter_s: 0.01, loss: 0.2}\nexpect_termination: any\n");
  std::string out[3];
  for (int k = 0; k < 3; ++k) {
    ScenarioConfig c = LoadScenario(p, {k == 2 ? "seed=4" : "seed=3"});
    Trial t(c);
    const TrialResult r = t.Run();
    WriteOutputs(t, r, (dir_ / ("run" + std::to_string(k))).string());
    out[k] = test::ReadFile((dir_ / ("run" + std::to_string(k)) / "result.json").string()) +
             test::ReadFile((dir_ / ("run" + std::to_string(k)) / "trajectory.csv").string());
  }
  EXPECT_EQ(out[0], out[1]);
  EXPECT_NE(out[0], out[2]);
}

TEST_F(ScenarioTest, SmokeFinishesAndLogReadsBack) {
  ScenarioConfig c = LoadScenario(Root() + "/scenarios/smoke_testarm.yaml");
  Trial t(c);
  const TrialResult r = t.Run();
  EXPECT_TRUE(r.success) << r.failure;
  EXPECT_EQ(r.metrics.at("joint_waypoints.waypoints_reached"), 3);
  EXPECT_LT(r.metrics.at("joint_waypoints.max_final_error_deg"), 0.5);
  WriteOutputs(t, r, (dir_ / "smoke").string());
  const TrajectoryLog log = ReadTrajectoryLog((dir_ / "smoke" / "trajectory.csv").string());
  EXPECT_EQ(log.nq, t.Model()->nq);
  EXPECT_EQ(log.time_s.size(), static_cast<size_t>(r.metrics.at("trajectory_log.samples")));
  // the last logged qpos is the final state, exactly (17 significant digits)
  for (int i = 0; i < t.Model()->nq; ++i) EXPECT_EQ(log.qpos.back()[i], t.Data()->qpos[i]);
}

}  // namespace
}  // namespace teletwin
