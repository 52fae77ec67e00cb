#pragma once
// Shared by the benchmarks: a whole trial's wall time beside its simulated time, and per tick
// beside a bare mj_step measured in the same run.

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

#include "scenario/trial.h"

namespace teletwin::bench {

// runs the scenario (with `overrides`, as --set takes them) once per benchmark iteration; counters
// real_time_factor (simulated s per wall s), us_per_tick and, when bare_step_s > 0,
// ratio_to_bare_mj_step (wall s per tick over bare_step_s)
inline void TrialRealTimeFactor(benchmark::State& state, const std::string& scenario, double bare_step_s = 0,
                                const std::vector<std::string>& overrides = {}) {
  double sim = 0, wall = 0, ticks = 0;
  for (auto _ : state) {
    Trial t(LoadScenario(scenario, overrides));
    const auto t0 = std::chrono::steady_clock::now();
    const TrialResult r = t.Run();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sim += r.outcome.time_s;
    ticks += static_cast<double>(r.outcome.ticks);
  }
  state.counters["real_time_factor"] = sim / wall;
  state.counters["us_per_tick"] = 1e6 * wall / ticks;
  if (bare_step_s > 0) state.counters["ratio_to_bare_mj_step"] = (wall / ticks) / bare_step_s;
}

}  // namespace teletwin::bench
