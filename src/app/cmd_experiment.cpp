// `teletwin experiment NAME --subjects N --trials M [--throws N] [--seed S] [--out DIR] [--set key=value ...]`

#include <cstdio>
#include <iostream>

#include "args.h"
#include "command.h"
#include "scenario/experiment.h"

namespace teletwin::app {
namespace {

int RunExperiment(const std::vector<std::string>& argv) {
  const Registry& registry = Registry::Instance();
  Args a(argv, {"--subjects", "--trials", "--throws", "--seed", "--out"}, {"--quiet"}, {"--set"});
  if (a.Positional().size() != 1) {
    std::string names;
    for (const auto& n : registry.Experiments()) names += "\n  " + n + ": " + registry.Experiment(n)->summary;
    throw UsageError("expected one experiment NAME; known:" + (names.empty() ? std::string(" none") : names));
  }
  const std::string name = a.Positional()[0];
  const ExperimentInfo* experiment = registry.Experiment(name);
  if (!experiment) throw UsageError("unknown experiment '" + name + "'");
  ExperimentOptions o;
  if (auto v = a.Int("--subjects")) o.subjects = static_cast<int>(*v);
  if (auto v = a.Int("--trials")) o.trials = static_cast<int>(*v);
  if (auto v = a.Int("--throws")) {
    if (*v < 1 || *v > 100000) throw UsageError("--throws must be in 1..100000, got " + std::to_string(*v));
    o.throws = static_cast<int>(*v);
  }
  if (auto v = a.Int("--seed")) {
    if (*v < 0) throw UsageError("--seed must be >= 0");
    o.seed = static_cast<uint64_t>(*v);
  }
  if (o.subjects < 1 || o.subjects > 1000) throw UsageError("--subjects must be in 1..1000, got " + std::to_string(o.subjects));
  if (o.trials < 1 || o.trials > 1000) throw UsageError("--trials must be in 1..1000, got " + std::to_string(o.trials));
  o.out_dir = a.ValueOr("--out", "results/" + name);
  o.overrides = a.All("--set");
  o.quiet = a.Flag("--quiet");
  const auto records = experiment->run(o, registry);
  if (experiment->write_tables) {
    std::cout << experiment->write_tables(o, records);
    return 0;
  }
  const std::string table = WriteExperimentTables(o.out_dir, name, o, records, experiment->paired);
  std::cout << table << "tables in " << o.out_dir << " (trials.csv, summary.csv, summary.json)\n";
  return 0;
}

const CommandRegistrar kExperiment({"experiment", "run a seed experiment over simulated subjects; writes its tables",
                                    "teletwin experiment NAME --subjects N --trials M [--throws N] [--seed S] [--out DIR] [--set key=value ...]",
                                    RunExperiment});

}  // namespace
}  // namespace teletwin::app
