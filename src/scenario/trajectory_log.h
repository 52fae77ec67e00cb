#pragma once
// The trajectory log of a trial (docs/FORMATS.md): CSV with a commented header, one row per
// sample: time, every qpos of the model, every ctrl. Numbers are printed with 17 significant
// digits, so a log replays (and re-renders) the trial exactly. Samples are kept in a buffer
// reserved at start, written atomically at the end.

#include <string>
#include <vector>

#include "twin/plugin.h"

namespace teletwin {

class TrajectoryRecorder : public Plugin {
 public:
  // rate_hz is rounded to a whole number of ticks; expected_samples sizes the buffer
  TrajectoryRecorder(const mjModel* m, double rate_hz, double duration_s);
  std::string Name() const override { return "trajectory_log"; }
  double PeriodS() const override { return period_s_; }
  PluginStatus Update(TickContext& ctx) override { return PluginStatus::kContinue; }
  PluginStatus AfterStep(TickContext& ctx) override;
  void Start(TickContext& ctx) override;
  // the final state is always the last row
  void End(TickContext& ctx) override;
  void ReportMetrics(std::map<std::string, double>& metrics) const override;

  // samples d now unless the last sample has its time (a video frame's state must be logged)
  void SampleNow(const mjData* d);
  // the CSV text, header included; model_file and scenario name go into the header
  std::string ToCsv(const std::string& model_file, const std::string& scenario) const;
  size_t Samples() const { return data_.size() / stride_; }
  double EffectiveRateHz() const { return 1.0 / period_s_; }

 private:
  void Sample(const mjData* d);
  const mjModel* m_;
  double period_s_;
  size_t stride_;
  std::vector<double> data_;  // samples x stride: time, qpos (nq), ctrl (nu)
};

// one parsed trajectory log
struct TrajectoryLog {
  std::string model_file;
  std::string scenario;
  int nq = 0, nu = 0;
  double rate_hz = 0;
  std::vector<double> time_s;             // samples
  std::vector<std::vector<double>> qpos;  // samples x nq
  std::vector<std::vector<double>> ctrl;  // samples x nu
};

// reads a log written by TrajectoryRecorder; throws std::runtime_error naming file and line
TrajectoryLog ReadTrajectoryLog(const std::string& path);

}  // namespace teletwin
