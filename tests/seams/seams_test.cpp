// The two seams and the registry after the restructuring: robot.driver chooses the robot end,
// the loop schedules the port's Read and Write around the commanders, a fault ends the trial,
// registering a name twice names both registrants, and what flows back to the operator is one
// recorded channel that a replay checks.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>

#include "common/test_support.h"
#include "devices/operator_recording.h"
#include "scenario/trial.h"
#include "scenario/twin_driver.h"
#include "twin/multi_rate_loop.h"

namespace teletwin {
namespace {
namespace fs = std::filesystem;

std::string Rows(const std::string& csv) {
  std::string out, line;
  std::istringstream in(csv);
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') out += line + "\n";
  return out;
}

TEST(Registry, ANameRegisteredTwiceNamesBothRegistrants) {
  Registry r;
  RegisterFramework(r);
  try {
    r.AddPlugin("joint_waypoints", [](const PluginSpec&, TrialContext&) { return std::unique_ptr<Plugin>(); },
                "my_seed (src/seeds/my_seed)");
    FAIL() << "no error";
  } catch (const std::logic_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("joint_waypoints"), std::string::npos) << what;
    EXPECT_NE(what.find("framework"), std::string::npos) << what;
    EXPECT_NE(what.find("my_seed"), std::string::npos) << what;
  }
  EXPECT_THROW(r.AddOperator("none", [](const OperatorContext&) { return std::unique_ptr<OperatorDevice>(); }, "x"),
               std::logic_error);
  EXPECT_THROW(r.AddRobotDriver("twin", [](const RobotDriverContext&) { return std::unique_ptr<RobotEnd>(); }, "x"),
               std::logic_error);
  // every module is in the default registry
  const Registry& all = Registry::Instance();
  for (const char* p : {"joint_waypoints", "vms", "vms_jog", "vms_task_monitor", "vr_teleop", "pick_place_monitor"})
    EXPECT_NE(all.Plugin(p), nullptr) << p;
  EXPECT_NE(all.RobotDriver("twin"), nullptr);
  EXPECT_NE(all.Controller("ur5"), nullptr);
  EXPECT_NE(all.Experiment("vms-positioning"), nullptr);
  EXPECT_NE(all.Experiment("vr-pick-place"), nullptr);
  // commands are the executable's (src/app); tests/scenario/cli_test.cpp runs them
}

TEST(RobotDriver, TheMapFormAndTheStringFormRunTheSameTrial) {
  unsetenv("TELETWIN_DATA_DIR");
  const std::string file = DataPath("scenarios/smoke_ur5.yaml");
  Trial a(LoadScenario(file, {"duration_s=2", "expect_termination=any"}));
  // --set on the string form turns `robot: ur5` into {id: ur5, driver: twin}
  Trial b(LoadScenario(file, {"duration_s=2", "expect_termination=any", "robot.driver=twin", "robot.controller=auto"}));
  a.Run();
  b.Run();
  EXPECT_EQ(b.Config().robot, "ur5");
  EXPECT_EQ(b.Config().robot_driver, "twin");
  EXPECT_EQ(Rows(a.Recorder().ToCsv("", "")), Rows(b.Recorder().ToCsv("", "")));
}

TEST(RobotDriver, UnknownDriverAndUnknownRobotKeysAreErrorsNamingThem) {
  unsetenv("TELETWIN_DATA_DIR");
  const std::string file = DataPath("scenarios/smoke_ur5.yaml");
  try {
    Trial t(LoadScenario(file, {"robot.driver=ur_nonexistent"}));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("robot.driver"), std::string::npos) << what;
    EXPECT_NE(what.find("ur_nonexistent"), std::string::npos) << what;
    EXPECT_NE(what.find("twin"), std::string::npos) << what;  // the known drivers
  }
  try {
    Trial t(LoadScenario(file, {"robot.address=10.0.0.2"}));  // the twin driver takes no address
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.address"), std::string::npos) << e.what();
  }
  try {
    Trial t(LoadScenario(file, {"robot.controller=fast"}));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("fast"), std::string::npos) << e.what();
  }
}

TEST(RobotDriver, TheUrEmulationSitsBehindTheLinkAndCanBeLeftOut) {
  unsetenv("TELETWIN_DATA_DIR");
  const std::string file = DataPath("scenarios/vr_pick_place_a.yaml");
  Trial with(LoadScenario(file, {"link.delay_s=0.05"}));
  const TrialResult rw = with.Run();
  ASSERT_TRUE(rw.success) << rw.failure;
  // the link carried the teleoperation's movel targets (one per engaged cycle, plus gripper and
  // holds), not the emulation's joint setpoints
  EXPECT_GT(rw.metrics.at("ur_controller.max_commanded_speed_ratio"), 0.05);
  auto& end = dynamic_cast<TwinRobotEnd&>(with.Robot());
  ASSERT_NE(end.Controller(), nullptr);
  EXPECT_EQ(&end.Port(), &end.Link());
  Trial without(LoadScenario(file, {"robot.controller=none", "duration_s=3", "expect_termination=any"}));
  without.Run();
  EXPECT_EQ(dynamic_cast<TwinRobotEnd&>(without.Robot()).Controller(), nullptr);
}

// a robot end whose controller stops answering after 0.5 s
class FailingEnd : public RobotEnd, public RobotPort {
 public:
  explicit FailingEnd(const RobotDriverContext& ctx) : twin_(ctx.m, ctx.d, &ctx.events) {}
  RobotPort& Port() override { return *this; }
  std::vector<Plugin*> Processes() override { return {&twin_}; }
  std::string Name() const override { return "flaky"; }
  const RobotInfo& Info() const override { return twin_.Info(); }
  using RobotPort::Read;
  PortStatus Read(double now_s) override {
    ++reads;
    if (now_s > 0.5) return PortStatus::kFault;
    return twin_.Read(now_s);
  }
  PortStatus Write(double now_s) override {
    ++writes;
    return PortStatus::kOk;
  }
  const JointState& State() const override { return twin_.State(); }
  PortStatus Send(double now_s, const RobotCommand& c) override { return twin_.Send(now_s, c); }
  int reads = 0, writes = 0;

 private:
  TwinRobot twin_;
};

TEST(RobotDriver, AFaultFromTheRobotEndEndsTheTrial) {
  unsetenv("TELETWIN_DATA_DIR");
  Registry r;
  RegisterFramework(r);
  FailingEnd* end = nullptr;
  r.AddRobotDriver(
      "flaky",
      [&end](const RobotDriverContext& ctx) -> std::unique_ptr<RobotEnd> {
        auto e = std::make_unique<FailingEnd>(ctx);
        end = e.get();
        return e;
      },
      "tests/seams");
  Trial t(LoadScenario(DataPath("scenarios/smoke_ur5.yaml"), {"robot.driver=flaky"}), r);
  const TrialResult res = t.Run();
  EXPECT_EQ(res.outcome.reason, "fault:flaky");
  EXPECT_FALSE(res.success);
  EXPECT_NEAR(res.outcome.time_s, 0.504, 1e-9);  // the first robot cycle (8 ms) after 0.5 s
  ASSERT_NE(end, nullptr);
  // one Read per robot cycle up to the fault, one Write per cycle before it
  EXPECT_EQ(end->reads, 64);
  EXPECT_EQ(end->writes, 63);
  bool fault_event = false;
  for (const Event& e : res.events) fault_event = fault_event || e.kind == "robot_fault";
  EXPECT_TRUE(fault_event);
}

// the order of one tick: operator stage, port Read, commanders, port Write, robot end, observers
struct Order {
  std::vector<std::string> calls;
};
class Logged : public Plugin {
 public:
  Logged(std::string name, Order* o) : name_(std::move(name)), o_(o) {}
  std::string Name() const override { return name_; }
  double PeriodS() const override { return 0; }
  PluginStatus Update(TickContext&) override {
    o_->calls.push_back(name_);
    return PluginStatus::kContinue;
  }

 private:
  std::string name_;
  Order* o_;
};
class LoggedPort : public RobotPort {
 public:
  explicit LoggedPort(Order* o) : o_(o) {}
  std::string Name() const override { return "port"; }
  const RobotInfo& Info() const override { return info_; }
  using RobotPort::Read;
  PortStatus Read(double) override {
    o_->calls.push_back("read");
    return PortStatus::kOk;
  }
  PortStatus Write(double) override {
    o_->calls.push_back("write");
    return PortStatus::kOk;
  }
  const JointState& State() const override { return state_; }
  PortStatus Send(double, const RobotCommand&) override { return PortStatus::kOk; }

 private:
  Order* o_;
  RobotInfo info_;
  JointState state_;
};

TEST(Loop, ReadBeforeTheCommandersWriteAfterThemThenTheRobotEnd) {
  ModelPtr m = LoadModel(DataPath("models/scenes/ur5_scene.xml"));
  DataPtr d = MakeData(m.get());
  Order o;
  Logged feedback("feedback", &o), c1("commander1", &o), c2("commander2", &o), end("robot_end", &o), obs("observer", &o);
  LoggedPort port(&o);
  MultiRateLoop loop(m.get(), d.get(), nullptr);
  // added out of order on purpose: the stage decides
  loop.Add(&obs, Stage::kObservers);
  loop.Add(&end, Stage::kRobotEnd);
  loop.Add(&c1);
  loop.Add(&feedback, Stage::kOperator);
  loop.Add(&c2);
  loop.SetRobotPort(&port, 2 * m->opt.timestep);
  loop.Step();
  loop.Step();
  const std::vector<std::string> cycle_tick = {"feedback", "read", "commander1", "commander2", "write", "robot_end", "observer"};
  const std::vector<std::string> other_tick = {"feedback", "commander1", "commander2", "robot_end", "observer"};
  std::vector<std::string> expected = cycle_tick;
  expected.insert(expected.end(), other_tick.begin(), other_tick.end());
  EXPECT_EQ(o.calls, expected);
  EXPECT_THROW(loop.SetRobotPort(&port, 0.001), std::logic_error);  // after the start
}

TEST(Feedback, TheOperatorsFeedbackIsRecordedAndAReplayComparesIt) {
  unsetenv("TELETWIN_DATA_DIR");
  const fs::path dir = fs::path(TELETWIN_TEST_BINARY_DIR) / "seams_feedback";
  fs::remove_all(dir);
  const std::string file = DataPath("scenarios/vms_1-1.yaml");
  Trial live(LoadScenario(file, {"duration_s=4", "expect_termination=any"}));
  const TrialResult r = live.Run();
  WriteOutputs(live, r, (dir / "live").string());
  // the VMS shows its virtual scene to the operator: channels declared and recorded every cycle
  EXPECT_GE(live.Feedback().Find3("vms.tcp_virtual"), 0);
  EXPECT_GE(live.Feedback().Find("vms.action_right"), 0);
  const FeedbackRecord rec = ReadFeedbackCsv((dir / "live" / "feedback.csv").string());
  EXPECT_EQ(rec.names, live.Feedback().Names());
  EXPECT_NEAR(static_cast<double>(rec.Rows()), 4.0 / 0.0071, 2.0);  // one row per robot cycle
  // replaying the recorded session feeds back the same numbers, bit for bit
  const std::vector<std::string> replay = {"duration_s=4", "expect_termination=any", "operator.model=replay",
                                           "operator.file=" + (dir / "live" / "operator.csv").string(),
                                           "operator.feedback_file=" + (dir / "live" / "feedback.csv").string()};
  // the replay's operator map holds only the replay's keys
  YAML::Node y = YAML::LoadFile(file);
  y["operator"] = YAML::Node(YAML::NodeType::Map);
  y["operator"]["model"] = "replay";
  std::ofstream(dir / "replay.yaml") << y;
  Trial again(LoadScenario((dir / "replay.yaml").string(), replay));
  const TrialResult ra = again.Run();
  EXPECT_EQ(ra.metrics.at("operator.feedback_rows_compared"), static_cast<double>(rec.Rows()));
  EXPECT_EQ(ra.metrics.at("operator.feedback_rows_unmatched"), 0);
  EXPECT_EQ(ra.metrics.at("operator.feedback_max_abs_diff"), 0.0);
  // a replay into a different virtual robot sees a different scene
  std::vector<std::string> other = replay;
  other.push_back("plugins.0.hand_scale=1.5");
  Trial changed(LoadScenario((dir / "replay.yaml").string(), other));
  const TrialResult rc = changed.Run();
  EXPECT_GT(rc.metrics.at("operator.feedback_max_abs_diff"), 1e-3);
}

// the recordings' readers: garbage, truncation and an empty file are errors naming file:line
void ExpectReadError(const std::function<void(const std::string&)>& read, const fs::path& file, const std::string& text,
                     const std::string& expected) {
  std::ofstream(file) << text;
  try {
    read(file.string());
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find(expected), std::string::npos) << what;
  }
}

TEST(Recordings, BadFeedbackAndOperatorFilesAreErrorsNamingTheLine) {
  const fs::path dir = fs::path(TELETWIN_TEST_BINARY_DIR) / "seams_bad_recordings";
  fs::create_directories(dir);
  const auto feedback = [](const std::string& p) { ReadFeedbackCsv(p); };
  const fs::path f = dir / "feedback.csv";
  ExpectReadError(feedback, f, "", "no time_s header");
  ExpectReadError(feedback, f, "stamp,a\n0,1\n", ":1: expected the time_s header");
  ExpectReadError(feedback, f, "time_s,a,b\n0,1,2\n0.1,1\n", ":3: 2 columns, expected 3");   // truncated row
  ExpectReadError(feedback, f, "time_s,a\n0,1\n0.1,x\n", ":3: column 2 is not a number");  // garbage
  ExpectReadError(feedback, f, "time_s,a\n0.1,1\n0.1,2\n", ":3: time_s does not increase");
  EXPECT_THROW(ReadFeedbackCsv((dir / "missing.csv").string()), std::runtime_error);
  // a good one reads back exactly
  std::ofstream(f) << "# teletwin feedback v1\ntime_s,a,b\n0,1.5,-2\n0.0071,0.25,3\n";
  const FeedbackRecord r = ReadFeedbackCsv(f.string());
  EXPECT_EQ(r.names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(r.stamps_s, (std::vector<double>{0, 0.0071}));
  EXPECT_EQ(r.values, (std::vector<double>{1.5, -2, 0.25, 3}));

  const auto op = [](const std::string& p) { ReadOperatorCsv(p); };
  const fs::path o = dir / "operator.csv";
  ExpectReadError(op, o, "", "no operator frames");
  ExpectReadError(op, o, "time,x\n", ":1: expected the read_s,stamp_s");
  ExpectReadError(op, o, "read_s,stamp_s,x\n0,0,1\n", ":2: 3 columns, expected");   // truncated frame
  ExpectReadError(op, o, "read_s,stamp_s,x\n0,abc\n", ":2: column 2 is not a number");
}

TEST(ListCommand, JsonHasEveryKindAndUnknownOptionsAreRefused) {
  const test::CliOutput out = test::RunCli("list --json");
  ASSERT_EQ(out.code, 0) << out.text;
  const nlohmann::json j = nlohmann::json::parse(out.text);
  for (const char* k : {"robots", "scenes", "scenarios", "plugins", "operators", "robot_drivers", "experiments"}) {
    ASSERT_TRUE(j.contains(k)) << k;
    EXPECT_TRUE(j[k].is_array()) << k;
  }
  EXPECT_NE(std::find(j["robot_drivers"].begin(), j["robot_drivers"].end(), "twin"), j["robot_drivers"].end());
  EXPECT_NE(std::find(j["robots"].begin(), j["robots"].end(), "rv2a"), j["robots"].end());
  EXPECT_NE(std::find(j["experiments"].begin(), j["experiments"].end(), "vr-pick-place"), j["experiments"].end());
  EXPECT_EQ(test::RunCli("list --jsn").code, 2);
  EXPECT_EQ(test::RunCli("list robots").code, 2);
}

}  // namespace
}  // namespace teletwin
