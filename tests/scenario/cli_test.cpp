// The `teletwin` command line, run as a user runs it.

#include <gtest/gtest.h>

#include "common/test_support.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>

namespace {
namespace fs = std::filesystem;

using Output = teletwin::test::CliOutput;

Output Cli(const std::string& args) {
  return teletwin::test::RunCli(args, "TELETWIN_DATA_DIR=" + std::string(TELETWIN_TEST_DATA_DIR) + "/root");
}

TEST(Cli, Version) {
  const Output o = Cli("--version");
  EXPECT_EQ(o.code, 0);
  EXPECT_EQ(o.text.rfind("teletwin 0.", 0), 0u) << o.text;
}

TEST(Cli, ListShowsRobotsScenesScenarios) {
  const Output o = Cli("list");
  EXPECT_EQ(o.code, 0);
  EXPECT_NE(o.text.find("robots:\n  testarm"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("testarm_scene"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("smoke_testarm"), std::string::npos) << o.text;
}

TEST(Cli, InspectJsonGivesJointsAndFlangePose) {
  // planar arm: link lengths 0.3 and 0.25 m at height 0.1 m; q = (30, 60) deg
  const Output o = Cli("inspect testarm --q 30,60 --json");
  ASSERT_EQ(o.code, 0) << o.text;
  const auto j = nlohmann::json::parse(o.text);
  ASSERT_EQ(j["joints"].size(), 2u);
  EXPECT_EQ(j["joints"][0]["name"], "J1");
  EXPECT_NEAR(j["joints"][1]["range_deg"][1].get<double>(), 120, 1e-9);
  EXPECT_NEAR(j["joints"][0]["max_speed_deg_s"].get<double>(), 90, 1e-9);
  const double c1 = std::cos(M_PI / 6), s1 = std::sin(M_PI / 6), c12 = std::cos(M_PI / 2), s12 = std::sin(M_PI / 2);
  EXPECT_NEAR(j["flange"]["position_m"][0].get<double>(), 0.3 * c1 + 0.25 * c12, 1e-9);
  EXPECT_NEAR(j["flange"]["position_m"][1].get<double>(), 0.3 * s1 + 0.25 * s12, 1e-9);
  EXPECT_NEAR(j["flange"]["position_m"][2].get<double>(), 0.1, 1e-9);
  // rotation row-major, columns = flange axes: x axis of the flange along (cos 90, sin 90, 0)
  EXPECT_NEAR(j["flange"]["rotation"][0][0].get<double>(), c12, 1e-9);
  EXPECT_NEAR(j["flange"]["rotation"][1][0].get<double>(), s12, 1e-9);
  EXPECT_NEAR(j["flange"]["rotation"][2][2].get<double>(), 1, 1e-9);
}

TEST(Cli, InspectBadAnglesIsUsageError) {
  Output o = Cli("inspect testarm --q 30,abc");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.text.find("'abc'"), std::string::npos) << o.text;
  o = Cli("inspect testarm --q 30");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.text.find("2 joints"), std::string::npos) << o.text;
}

TEST(Cli, RunWritesResultAndExitCodeReflectsSuccess) {
  const fs::path out = fs::path(TELETWIN_TEST_BINARY_DIR) / "cli_run";
  fs::remove_all(out);
  Output o = Cli("run scenarios/smoke_testarm.yaml --out " + out.string() + " --seed 5");
  EXPECT_EQ(o.code, 0) << o.text;
  std::ifstream in(out / "result.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["seed"], 5);
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["mujoco_version"], "2.2.2");
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
  // an impossible check fails the run with exit code 1
  o = Cli("run scenarios/smoke_testarm.yaml --out " + out.string() + " --set checks.sim.time_s.max=0.5");
  EXPECT_NE(o.code, 0) << o.text;
}

TEST(Cli, UnknownCommandAndOption) {
  EXPECT_EQ(Cli("fly").code, 2);
  const Output o = Cli("run scenarios/smoke_testarm.yaml --speed 3");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.text.find("unknown option '--speed'"), std::string::npos) << o.text;
}

TEST(Cli, BadScenarioIsClearErrorNotCrash) {
  const fs::path f = fs::path(TELETWIN_TEST_BINARY_DIR) / "cli_bad.yaml";
  std::ofstream(f) << "robot: testarm\nduration_s: [1, 2]\n";
  const Output o = Cli("run " + f.string());
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.text.find("cli_bad.yaml:2: key 'duration_s'"), std::string::npos) << o.text;
}

TEST(Cli, SuiteRunsDefaultScenarios) {
  const fs::path out = fs::path(TELETWIN_TEST_BINARY_DIR) / "cli_suite";
  fs::remove_all(out);
  const Output o = Cli("suite --out " + out.string());
  EXPECT_EQ(o.code, 0) << o.text;
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["scenario"], "smoke_testarm");
  EXPECT_TRUE(fs::exists(out / "smoke_testarm" / "result.json"));
}

}  // namespace
