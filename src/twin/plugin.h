#pragma once
// teletwin's own plugin interface (MuJoCo 2.2 has no engine plugins). A plugin declares a period,
// which must be a whole number of physics ticks, and is called on its ticks between mj_step1 and
// mj_step2, where it may write ctrl, qfrc_applied and xfrc_applied. No global mjcb_ callbacks.

#include <cstdint>
#include <map>
#include <string>

#include <mujoco/mujoco.h>

#include "core/event_log.h"

namespace teletwin {

// what the loop hands a plugin on each of its ticks
struct TickContext {
  const mjModel* m = nullptr;
  mjData* d = nullptr;
  int64_t tick = 0;      // physics tick index (0 at start)
  double time_s = 0;     // simulation time at this tick (d->time before the step)
  double period_s = 0;   // the plugin's own period
  EventLog* events = nullptr;
};

// result of a plugin update; anything but kContinue ends the trial with that reason. kStopped: a
// person ended the trial before its end (Esc in the live view), reason "stopped:<plugin>"
enum class PluginStatus { kContinue, kDone, kFailed, kSafetyStop, kStopped };

class Plugin {
 public:
  virtual ~Plugin() = default;
  // unique name, used in events and errors
  virtual std::string Name() const = 0;
  // update period in seconds; 0 means every physics tick
  virtual double PeriodS() const = 0;
  // called once before the first tick, after all plugins are added
  virtual void Start(TickContext& ctx) {}
  // called on the plugin's ticks between mj_step1 and mj_step2
  virtual PluginStatus Update(TickContext& ctx) = 0;
  // called on the plugin's ticks after mj_step2 (state after the step), for observers
  virtual PluginStatus AfterStep(TickContext& ctx) { return PluginStatus::kContinue; }
  // called once when the trial ends, whatever ended it, with the final state
  virtual void End(TickContext& ctx) {}
  // adds the plugin's metrics at the end of a trial (names unique per trial, SI units in the name)
  virtual void ReportMetrics(std::map<std::string, double>& metrics) const {}
  // a short reason when Update or AfterStep returned something other than kContinue
  virtual std::string StatusReason() const { return ""; }
};

}  // namespace teletwin
