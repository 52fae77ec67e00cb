#pragma once
// The one simulation loop: the physics step is the base tick; each plugin runs on its own period,
// a whole number of ticks (checked when the plugin is added). Per tick:
//   mj_step1 -> due plugins' Update (write ctrl / applied forces) -> mj_step2 -> due AfterStep.
// MuJoCo 2.2 resets itself on numerical trouble instead of failing; the loop watches the warning
// counters and ends the trial with reason "unstable" when one rises.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "twin/plugin.h"

namespace teletwin {

// how a loop run ended
struct LoopOutcome {
  std::string reason;  // "duration", "done:<plugin>", "failed:<plugin>", "safety_stop:<plugin>", "unstable"
  std::string detail;  // the plugin's StatusReason or MuJoCo's warning
  double time_s = 0;
  int64_t ticks = 0;
};

class MultiRateLoop {
 public:
  // the loop borrows m and d; both outlive it
  MultiRateLoop(const mjModel* m, mjData* d, EventLog* events);

  // adds a plugin (borrowed); throws std::invalid_argument if its period is not a whole number of
  // ticks, naming the plugin, the period, the tick and the ratio
  void Add(Plugin* plugin);
  // ticks per period of a plugin
  static int64_t TicksPerPeriod(double period_s, double timestep_s, const std::string& who);

  // runs until duration_s of simulated time or a plugin ends the trial
  LoopOutcome Run(double duration_s);
  // one tick; returns false when the trial ended (outcome in Outcome())
  bool Step();
  const LoopOutcome& Outcome() const { return outcome_; }
  int64_t Tick() const { return tick_; }

 private:
  struct Entry {
    Plugin* plugin;
    int64_t every;  // ticks per period
  };
  bool Finish(PluginStatus status, Plugin* p);
  bool CheckWarnings();
  void EndAll();

  const mjModel* m_;
  mjData* d_;
  EventLog* events_;
  std::vector<Entry> entries_;
  int64_t tick_ = 0;
  bool started_ = false;
  bool ended_ = false;
  LoopOutcome outcome_;
  int warning_counts_[mjNWARNING] = {};
};

}  // namespace teletwin
