#include "twin/multi_rate_loop.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace teletwin {
namespace {

// counts its calls and records the ticks it ran on
class CountingPlugin : public Plugin {
 public:
  CountingPlugin(std::string name, double period) : name_(std::move(name)), period_(period) {}
  std::string Name() const override { return name_; }
  double PeriodS() const override { return period_; }
  PluginStatus Update(TickContext& ctx) override {
    ++updates;
    last_tick = ctx.tick;
    // the seam: applied forces written here act in this very step
    ctx.d->qfrc_applied[0] = force;
    return stop_at >= 0 && ctx.tick >= stop_at ? stop_with : PluginStatus::kContinue;
  }
  void End(TickContext&) override { ++ends; }
  PluginStatus AfterStep(TickContext&) override {
    ++after;
    return PluginStatus::kContinue;
  }
  int updates = 0, after = 0, ends = 0;
  PluginStatus stop_with = PluginStatus::kDone;
  int64_t last_tick = -1;
  int64_t stop_at = -1;
  double force = 0;

 private:
  std::string name_;
  double period_;
};

class LoopTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_ = LoadModel(test::TestArmScene());
    d_ = MakeData(m_.get());
  }
  ModelPtr m_;
  DataPtr d_;
  EventLog events_;
};

TEST_F(LoopTest, PluginsRunAtTheirPeriods) {
  m_->opt.timestep = 0.0001;  // 0.1 ms tick: 1 kHz, 7.1 ms and 60 Hz-ish periods
  MultiRateLoop loop(m_.get(), d_.get(), &events_);
  CountingPlugin every("every", 0), haptic("haptic", 0.001), robot("robot", 0.0071);
  loop.Add(&every);
  loop.Add(&haptic);
  loop.Add(&robot);
  const LoopOutcome out = loop.Run(0.71);  // 7100 ticks
  EXPECT_EQ(out.reason, "duration");
  EXPECT_EQ(out.ticks, 7100);
  EXPECT_EQ(every.updates, 7100);
  EXPECT_EQ(every.after, 7100);
  EXPECT_EQ(haptic.updates, 710);
  EXPECT_EQ(robot.updates, 100);
  EXPECT_EQ(robot.last_tick, 7029);
}

TEST_F(LoopTest, PeriodNotWholeTicksIsALoadError) {
  m_->opt.timestep = 0.001;
  MultiRateLoop loop(m_.get(), d_.get(), &events_);
  CountingPlugin robot("robot_cycle", 0.0071);
  try {
    loop.Add(&robot);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("robot_cycle"), std::string::npos) << msg;
    EXPECT_NE(msg.find("7.1 ms"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not a whole number"), std::string::npos) << msg;
    EXPECT_NE(msg.find("7.1 ticks"), std::string::npos) << msg;
  }
}

TEST_F(LoopTest, DoneEndsTheTrial) {
  MultiRateLoop loop(m_.get(), d_.get(), &events_);
  CountingPlugin p("stopper", 0.002);
  p.stop_at = 100;
  loop.Add(&p);
  const LoopOutcome out = loop.Run(10);
  EXPECT_EQ(out.reason, "done:stopper");
  EXPECT_EQ(out.ticks, 100);
}

// a person ending the trial early (Esc in the live view): its own reason, every End still runs
TEST_F(LoopTest, StoppedEndsTheTrialWithItsOwnReason) {
  m_->opt.timestep = 0.002;
  MultiRateLoop loop(m_.get(), d_.get(), &events_);
  CountingPlugin view("view", 0.004), other("other", 0.002);
  view.stop_at = 51;
  view.stop_with = PluginStatus::kStopped;
  loop.Add(&other);
  loop.Add(&view, Stage::kObservers);
  const LoopOutcome out = loop.Run(10);
  EXPECT_EQ(out.reason, "stopped:view");
  EXPECT_EQ(out.ticks, 52);  // the first tick at or after 51 on the view's 2-tick period
  EXPECT_EQ(view.ends, 1);
  EXPECT_EQ(other.ends, 1);
}

TEST_F(LoopTest, AppliedForceWrittenBetweenStep1AndStep2ActsThisStep) {
  // a constant torque on joint 1 from rest: cross-check against MuJoCo stepped by hand with the
  // same qfrc_applied set before mj_step
  m_->opt.timestep = 0.001;
  DataPtr ref = MakeData(m_.get());
  mj_resetData(m_.get(), d_.get());
  mj_resetData(m_.get(), ref.get());
  for (int i = 0; i < m_->nu; ++i) d_->ctrl[i] = ref->ctrl[i] = 0;
  MultiRateLoop loop(m_.get(), d_.get(), &events_);
  CountingPlugin p("push", 0);
  p.force = 3.0;
  loop.Add(&p);
  for (int k = 0; k < 50; ++k) {
    loop.Step();
    ref->qfrc_applied[0] = 3.0;
    mj_step(m_.get(), ref.get());
  }
  for (int i = 0; i < m_->nq; ++i) EXPECT_DOUBLE_EQ(d_->qpos[i], ref->qpos[i]);
  EXPECT_GT(d_->qpos[0], 1e-4);
}

TEST_F(LoopTest, InstabilityEndsTheTrialWithReason) {
  MultiRateLoop loop(m_.get(), d_.get(), &events_);
  CountingPlugin p("blowup", 0);
  p.force = 1e300;  // MuJoCo resets itself on bad qacc; the loop notices
  loop.Add(&p);
  const LoopOutcome out = loop.Run(1);
  EXPECT_EQ(out.reason, "unstable");
  EXPECT_LT(out.ticks, 10);
  EXPECT_EQ(events_.Count("mujoco_warning"), 1u);
}

TEST_F(LoopTest, DuplicateNamesRefused) {
  MultiRateLoop loop(m_.get(), d_.get(), &events_);
  CountingPlugin a("same", 0), b("same", 0);
  loop.Add(&a);
  EXPECT_THROW(loop.Add(&b), std::invalid_argument);
}

}  // namespace
}  // namespace teletwin
