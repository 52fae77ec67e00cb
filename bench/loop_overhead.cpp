// Loop overhead: bare mj_step on each robot scene next to the same scene stepped through
// teletwin's MultiRateLoop with the smoke scenario's plugins (twin robot controller, link,
// waypoint commander, trajectory log). Prints the per-step ratio (goal: within 5% of bare
// mj_step) and the headless real-time factor.
//
//   build/bench/bench_loop_overhead [--benchmark_min_time=2]

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "scenario/trial.h"

namespace {
namespace fs = std::filesystem;
using namespace teletwin;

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

// long trials, so the commander keeps the arm moving between waypoints without ending
ScenarioConfig BenchConfig(const std::string& file) {
  return LoadScenario(file, {"duration_s=3600", "log.trajectory_rate_hz=100"});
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
    std::printf("\nloop overhead (teletwin loop time / bare mj_step time, same scene, same run):\n");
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
  }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  benchmark::Shutdown();
  return 0;
}
