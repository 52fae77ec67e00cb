// Loop overhead: bare mj_step on each robot scene next to the same scene stepped through
// teletwin's MultiRateLoop with the smoke scenario's plugins (twin robot controller, link,
// waypoint commander, trajectory log). Prints the per-step ratio (goal: within 5% of bare
// mj_step) and the headless real-time factor.
//
//   build/bench/bench_loop_overhead [--benchmark_min_time=2]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>

#include "scenario/trial.h"

namespace {
namespace fs = std::filesystem;
using namespace teletwin;

struct PairedResult {
  double ratio_median, ratio_total, bare_us, loop_us, loop_rtf, bare_rtf;
};
std::map<std::string, PairedResult> paired_results;

constexpr int kStepsPerIteration = 1000;

std::vector<std::string> SmokeScenarios() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(DataPath("scenarios"))) {
    const std::string stem = e.path().stem().string();
    if (stem.rfind("smoke_", 0) == 0 && e.path().extension() == ".yaml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// long trials: the commander moves through its waypoints, then holds the last one
ScenarioConfig BenchConfig(const std::string& file) {
  return LoadScenario(file, {"duration_s=3600", "log.trajectory_rate_hz=100", "plugins.0.dwell_s=3000"});
}

void BareStep(benchmark::State& state, std::string file) {
  const ScenarioConfig c = BenchConfig(file);
  ModelPtr m = LoadModel(DataPath(c.scene));
  m->opt.timestep = c.timestep_s;
  DataPtr d = MakeData(m.get());
  const int home = mj_name2id(m.get(), mjOBJ_KEY, "home");
  if (home >= 0) mj_resetDataKeyframe(m.get(), d.get(), home);
  for (auto _ : state) {
    for (int i = 0; i < kStepsPerIteration; ++i) mj_step(m.get(), d.get());
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kStepsPerIteration,
                                                     benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kStepsPerIteration * c.timestep_s, benchmark::Counter::kIsRate);
}

void TeletwinLoop(benchmark::State& state, std::string file) {
  const ScenarioConfig c = BenchConfig(file);
  auto trial = std::make_unique<Trial>(c);
  for (auto _ : state) {
    for (int i = 0; i < kStepsPerIteration; ++i) {
      if (!trial->Loop().Step()) {
        // the waypoints are done: start the trial again (not timed)
        state.PauseTiming();
        trial = std::make_unique<Trial>(c);
        state.ResumeTiming();
      }
    }
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kStepsPerIteration,
                                                     benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kStepsPerIteration * c.timestep_s, benchmark::Counter::kIsRate);
}

// thread CPU time in seconds (other processes on a shared machine do not count)
double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// the paired measurement: alternate chunks of teletwin's loop and of bare mj_step on the same
// scene doing the same motion (the bare chunk replays the controls the loop chunk produced, from
// the same state), so both see the same physics and the same machine state; the ratio is the
// median of the chunk ratios
void Paired(benchmark::State& state, std::string file) {
  const ScenarioConfig c = BenchConfig(file);
  auto trial = std::make_unique<Trial>(c);
  const mjModel* m = trial->Model();
  DataPtr d = MakeData(m);
  mj_copyData(d.get(), m, trial->Data());
  std::vector<double> ctrl(static_cast<size_t>(kStepsPerIteration) * m->nu);
  std::vector<double> ratios;
  double bare_total = 0, loop_total = 0;
  for (auto _ : state) {
    // the bare run starts each chunk where the loop's chunk started
    mj_copyData(d.get(), m, trial->Data());
    const double t0 = ThreadCpuSeconds();
    for (int i = 0; i < kStepsPerIteration; ++i) {
      trial->Loop().Step();
      std::copy(trial->Data()->ctrl, trial->Data()->ctrl + m->nu, ctrl.begin() + static_cast<long>(i) * m->nu);
    }
    const double t1 = ThreadCpuSeconds();
    for (int i = 0; i < kStepsPerIteration; ++i) {
      std::copy(ctrl.begin() + static_cast<long>(i) * m->nu, ctrl.begin() + static_cast<long>(i + 1) * m->nu, d->ctrl);
      mj_step(m, d.get());
    }
    const double t2 = ThreadCpuSeconds();
    loop_total += t1 - t0;
    bare_total += t2 - t1;
    ratios.push_back((t1 - t0) / (t2 - t1));
  }
  std::sort(ratios.begin(), ratios.end());
  const double steps = static_cast<double>(state.iterations()) * kStepsPerIteration;
  state.counters["ratio_median"] = ratios[ratios.size() / 2];
  state.counters["ratio_total"] = loop_total / bare_total;
  state.counters["bare_us_step"] = 1e6 * bare_total / steps;
  state.counters["loop_us_step"] = 1e6 * loop_total / steps;
  state.counters["loop_rtf"] = steps * c.timestep_s / loop_total;
  paired_results[fs::path(file).stem().string()] = {ratios[ratios.size() / 2], loop_total / bare_total,
                                                     1e6 * bare_total / steps, 1e6 * loop_total / steps,
                                                     steps * c.timestep_s / loop_total, steps * c.timestep_s / bare_total};
}

// collects each run's time per iteration to print the ratios at the end
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      times_[r.benchmark_name()] = r.GetAdjustedRealTime();
      if (auto it = r.counters.find("realtime_factor"); it != r.counters.end()) rtf_[r.benchmark_name()] = it->second;
    }
  }
  void PrintRatios() const {
    std::printf("\nloop overhead, paired (alternating chunks of %d steps, thread CPU time):\n", kStepsPerIteration);
    for (const auto& [scene, p] : paired_results)
      std::printf("  %-22s ratio %.4f median, %.4f total (goal <= 1.05); mj_step %.2f us, loop %.2f us per step; "
                  "real-time factor %.1f (bare %.1f)\n",
                  scene.c_str(), p.ratio_median, p.ratio_total, p.bare_us, p.loop_us, p.loop_rtf, p.bare_rtf);
    std::printf("\nloop overhead, separate runs (wall time; noisy on a shared machine):\n");
    for (const auto& [name, t] : times_) {
      if (name.rfind("teletwin/", 0) != 0) continue;
      const std::string scene = name.substr(std::string("teletwin/").size());
      auto bare = times_.find("bare_mj_step/" + scene);
      if (bare == times_.end()) continue;
      const double ratio = t / bare->second;
      std::printf("  %-22s ratio %.4f (overhead %+.2f%%, goal <= +5%%)  real-time factor %.1f (bare %.1f)\n",
                  scene.c_str(), ratio, (ratio - 1) * 100, rtf_.at(name), rtf_.at(bare->first));
    }
  }

 private:
  std::map<std::string, double> times_, rtf_;
};

}  // namespace

int main(int argc, char** argv) {
  for (const auto& f : SmokeScenarios()) {
    const std::string name = fs::path(f).stem().string();
    benchmark::RegisterBenchmark(("bare_mj_step/" + name).c_str(), BareStep, f)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("teletwin/" + name).c_str(), TeletwinLoop, f)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("paired/" + name).c_str(), Paired, f)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
  }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  benchmark::Shutdown();
  return 0;
}
