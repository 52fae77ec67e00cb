// `teletwin run SCENARIO [--out DIR] [--seed N] [--set key=value ...]` and `teletwin suite`.

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "args.h"
#include "video_args.h"
#include "command.h"
#include "core/atomic_file.h"
#include "scenario/trial.h"

namespace teletwin::app {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> Overrides(const Args& a) {
  std::vector<std::string> sets = a.All("--set");
  if (auto seed = a.Int("--seed")) {
    if (*seed < 0) throw UsageError("--seed needs a non-negative integer, got " + std::to_string(*seed));
    sets.push_back("seed=" + std::to_string(*seed));
  }
  return sets;
}

void PrintSummary(const TrialResult& r, const std::string& path) {
  std::printf("%-28s %-7s %-28s t=%.3f s  -> %s\n", r.scenario.c_str(), r.success ? "ok" : "FAILED",
              r.outcome.reason.c_str(), r.outcome.time_s, path.c_str());
  if (!r.success) std::printf("    %s\n", r.failure.c_str());
}

std::set<std::string> Union(std::set<std::string> a, const std::set<std::string>& b) {
  a.insert(b.begin(), b.end());
  return a;
}

int RunRun(const std::vector<std::string>& args) {
  std::vector<std::string> argv = args;
  const std::vector<StillRequest> stills = TakeFrames(argv);
  Args a(argv, Union({"--out", "--seed"}, VideoValueOptions()), {}, {"--set", "--camera"});
  if (a.Positional().size() != 1) throw UsageError("expected one SCENARIO file");
  const std::string file = a.Positional()[0];
  ScenarioConfig config = LoadScenario(UserPath(file), Overrides(a));
  ApplyVideoArgs(a, config.video);
  const std::string out = a.ValueOr("--out", "results/" + config.name);
  Trial trial(config);
  const std::string video = a.ValueOr("--video", "");
  if (!video.empty() || !stills.empty()) trial.EnableVideo(video, stills);
  TrialResult r = trial.Run();
  const std::string path = WriteOutputs(trial, r, out);
  PrintSummary(r, path);
  return r.success ? 0 : 1;
}

int RunSuite(const std::vector<std::string>& argv) {
  Args a(argv, {"--out", "--seed"}, {}, {"--set"});
  if (!a.Positional().empty()) throw UsageError("suite takes no positional arguments");
  const std::string out = a.ValueOr("--out", "results/suite");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(DataPath("scenarios")))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  nlohmann::json summary = nlohmann::json::array();
  int failed = 0, ran = 0;
  for (const auto& f : files) {
    ScenarioConfig config = LoadScenario(f, Overrides(a));
    if (!config.suite_default) continue;
    ++ran;
    Trial trial(config);
    // one trial per seed system comes with a video (`video: {in_suite: true}`)
    if (config.video.in_suite) trial.EnableVideo((fs::path(out) / config.name / "video.mp4").string());
    TrialResult r = trial.Run();
    const std::string path = WriteOutputs(trial, r, (fs::path(out) / config.name).string());
    PrintSummary(r, path);
    failed += !r.success;
    summary.push_back({{"scenario", r.scenario}, {"success", r.success}, {"termination", r.outcome.reason},
                       {"result", fs::relative(path, out).string()}});
  }
  fs::create_directories(out);  // (no trial may have run)
  WriteFileAtomically((fs::path(out) / "summary.json").string(), summary.dump(2) + "\n");
  std::printf("suite: %d scenarios, %d failed; results in %s\n", ran, failed, out.c_str());
  return failed ? 1 : 0;
}

const CommandRegistrar kRun({"run", "run one scenario headless; writes DIR/result.json and DIR/trajectory.csv",
                             "teletwin run SCENARIO [--out DIR] [--seed N] [--set key=value ...] [--video FILE.mp4] [--camera NAME ...]\n"
                             "             [--size WxH] [--fps N] [--quality fast|full] [--frame T FILE.png ...]",
                             RunRun});
const CommandRegistrar kSuite({"suite", "run every scenario marked `default: true`; results in DIR (results/suite)",
                               "teletwin suite [--out DIR] [--seed N] [--set key=value ...]", RunSuite});

}  // namespace
}  // namespace teletwin::app
