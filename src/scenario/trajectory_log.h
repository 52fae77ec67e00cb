#pragma once
// The trajectory log of a trial (docs/FORMATS.md): CSV with a commented header, one row per
// sample: time, every qpos of the model, every ctrl. Numbers are printed with 17 significant
// digits, so a log replays (and re-renders) the trial exactly. Samples are kept in a buffer
// reserved at start, written atomically at the end.

#include <iosfwd>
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

// limits of a trajectory log (docs/RELIABILITY.md): the recorder refuses a trial that would
// exceed them, the reader stops at them before allocating more
inline constexpr int kMaxTrajectoryColumns = 100000;            // nq and nu each
inline constexpr size_t kMaxTrajectoryRows = 20'000'000;
inline constexpr size_t kMaxTrajectoryValues = 200'000'000;     // rows x columns (1.6 GB of doubles)
inline constexpr size_t kMaxTrajectoryLineBytes = 64u << 20;
// the reader's limits (the constants above unless a test lowers them)
struct TrajectoryReadLimits {
  size_t rows = kMaxTrajectoryRows;
  size_t values = kMaxTrajectoryValues;
  size_t line_bytes = kMaxTrajectoryLineBytes;  // a longer line is refused before more of it is read
};

// one parsed trajectory log
struct TrajectoryLog {
  std::string model_file;
  std::string scenario;
  std::vector<std::string> columns;  // the column header: time_s, qpos:..., ctrl:...
  int header_line = 0;               // its line in the file
  int nq = 0, nu = 0;
  double rate_hz = 0;
  std::vector<double> time_s;             // samples
  std::vector<std::vector<double>> qpos;  // samples x nq
  std::vector<std::vector<double>> ctrl;  // samples x nu
};

// reads a log written by TrajectoryRecorder; throws std::runtime_error naming file, line and
// column for a missing or malformed header, a number that is not finite decimal, a row of the
// wrong length, a time that does not increase, no rows, or a size beyond the limits above
TrajectoryLog ReadTrajectoryLog(const std::string& path);
// the same from a stream; `path` names it in messages
TrajectoryLog ReadTrajectoryLog(std::istream& in, const std::string& path, const TrajectoryReadLimits& limits = {});

// the column header of a model's log: time_s, qpos:<joint>[.<coordinate>]..., ctrl:<actuator>...
std::vector<std::string> TrajectoryColumns(const mjModel* m);
// throws std::runtime_error naming path and the first column where log and model differ
void CheckTrajectoryColumns(const TrajectoryLog& log, const mjModel* m, const std::string& path, const std::string& model_file);

}  // namespace teletwin
