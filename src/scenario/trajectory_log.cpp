#include "scenario/trajectory_log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <istream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/bounded_line.h"

namespace teletwin {

TrajectoryRecorder::TrajectoryRecorder(const mjModel* m, double rate_hz, double duration_s)
    : m_(m), stride_(1 + m->nq + m->nu) {
  const double dt = m->opt.timestep;
  const double ticks = std::max(1.0, std::round(1.0 / (rate_hz * dt)));
  period_s_ = ticks * dt;
  const double samples = duration_s / period_s_ + 2;
  if (samples > static_cast<double>(kMaxTrajectoryRows) || samples * static_cast<double>(stride_) > static_cast<double>(kMaxTrajectoryValues))
    throw std::length_error("the trajectory log would hold " + std::to_string(static_cast<long long>(samples)) + " rows of " +
                            std::to_string(stride_) + " numbers, beyond the " + std::to_string(kMaxTrajectoryValues) +
                            " numbers a log may hold; lower log.trajectory_rate_hz or duration_s (docs/RELIABILITY.md)");
  data_.reserve(static_cast<size_t>(samples * static_cast<double>(stride_)));
}

void TrajectoryRecorder::Sample(const mjData* d) {
  data_.push_back(d->time);
  data_.insert(data_.end(), d->qpos, d->qpos + m_->nq);
  data_.insert(data_.end(), d->ctrl, d->ctrl + m_->nu);
}

void TrajectoryRecorder::Start(TickContext& ctx) { SampleNow(ctx.d); }

void TrajectoryRecorder::End(TickContext& ctx) { SampleNow(ctx.d); }

PluginStatus TrajectoryRecorder::AfterStep(TickContext& ctx) {
  SampleNow(ctx.d);
  return PluginStatus::kContinue;
}

void TrajectoryRecorder::SampleNow(const mjData* d) {
  if (!data_.empty() && data_[data_.size() - stride_] == d->time) return;
  Sample(d);
}

void TrajectoryRecorder::ReportMetrics(std::map<std::string, double>& metrics) const {
  metrics["trajectory_log.samples"] = static_cast<double>(Samples());
}

namespace {

// column names of qpos: one per coordinate, joint name with a suffix for multi-coordinate joints
std::vector<std::string> QposColumns(const mjModel* m) {
  std::vector<std::string> cols(m->nq);
  for (int j = 0; j < m->njnt; ++j) {
    const char* nm = mj_id2name(m, mjOBJ_JOINT, j);
    const std::string base = nm ? nm : "joint" + std::to_string(j);
    const int adr = m->jnt_qposadr[j];
    switch (m->jnt_type[j]) {
      case mjJNT_FREE: {
        const char* s[] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
        for (int k = 0; k < 7; ++k) cols[adr + k] = base + "." + s[k];
        break;
      }
      case mjJNT_BALL: {
        const char* s[] = {"qw", "qx", "qy", "qz"};
        for (int k = 0; k < 4; ++k) cols[adr + k] = base + "." + s[k];
        break;
      }
      default: cols[adr] = base;
    }
  }
  return cols;
}

}  // namespace

std::string TrajectoryRecorder::ToCsv(const std::string& model_file, const std::string& scenario) const {
  std::string out;
  out.reserve(data_.size() * 24 + 1024);
  char buf[64];
  out += "# teletwin trajectory v1\n";
  out += "# model: " + model_file + "\n";
  out += "# scenario: " + scenario + "\n";
  std::snprintf(buf, sizeof(buf), "# nq: %d\n# nu: %d\n", m_->nq, m_->nu);
  out += buf;
  std::snprintf(buf, sizeof(buf), "# rate_hz: %.17g\n", EffectiveRateHz());
  out += buf;
  const std::vector<std::string> cols = TrajectoryColumns(m_);
  for (size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + cols[i];
  out += "\n";
  for (size_t i = 0; i < data_.size(); i += stride_) {
    for (size_t k = 0; k < stride_; ++k) {
      std::snprintf(buf, sizeof(buf), k ? ",%.17g" : "%.17g", data_[i + k]);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

std::vector<std::string> TrajectoryColumns(const mjModel* m) {
  std::vector<std::string> cols{"time_s"};
  for (const auto& c : QposColumns(m)) cols.push_back("qpos:" + c);
  for (int a = 0; a < m->nu; ++a) {
    const char* nm = mj_id2name(m, mjOBJ_ACTUATOR, a);
    cols.push_back("ctrl:" + std::string(nm ? nm : "actuator" + std::to_string(a)));
  }
  return cols;
}

void CheckTrajectoryColumns(const TrajectoryLog& log, const mjModel* m, const std::string& path, const std::string& model_file) {
  const std::vector<std::string> want = TrajectoryColumns(m);
  const auto where = path + ":" + std::to_string(log.header_line) + ": ";
  if (log.columns.size() != want.size())
    throw std::runtime_error(where + "the log has " + std::to_string(log.columns.size()) + " columns, model " + model_file +
                             " has " + std::to_string(want.size()) + " (time, nq " + std::to_string(m->nq) + ", nu " +
                             std::to_string(m->nu) + "): it was recorded with another model");
  for (size_t i = 0; i < want.size(); ++i)
    if (log.columns[i] != want[i])
      throw std::runtime_error(where + "column " + std::to_string(i + 1) + " is '" + log.columns[i] + "' but model " + model_file +
                               " has '" + want[i] + "' there: the log was recorded with another model");
}

namespace {

// a whole decimal integer in [0, max]
bool ParseCount(const std::string& s, int max, int& out) {
  long long v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || s.empty() || v < 0 || v > max) return false;
  out = static_cast<int>(v);
  return true;
}

// a finite decimal number, the whole of [b, e)
bool ParseFinite(const char* b, const char* e, double& out) {
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && std::isfinite(out);
}

}  // namespace

TrajectoryLog ReadTrajectoryLog(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw std::runtime_error("trajectory log '" + path + "' is a folder, not a trajectory.csv");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open trajectory log '" + path + "'");
  return ReadTrajectoryLog(in, path);
}

TrajectoryLog ReadTrajectoryLog(std::istream& in, const std::string& path, const TrajectoryReadLimits& limits) {
  TrajectoryLog log;
  std::string line;
  int lineno = 0;
  bool header_seen = false, nq_seen = false, nu_seen = false;
  size_t columns = 0;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(lineno) + ": " + what);
  };
  // each line read up to its limit only (std::getline would hold a line of any length first)
  BoundedLineReader lines(in, limits.line_bytes);
  for (bool too_long = false; lines.Next(line, &too_long);) {
    ++lineno;
    if (too_long) fail("a line of more than " + std::to_string(limits.line_bytes) + " bytes; not a teletwin trajectory log");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (lineno == 1 && line != "# teletwin trajectory v1") fail("not a teletwin trajectory v1 log (the first line must be '# teletwin trajectory v1')");
    if (line[0] == '#') {
      if (header_seen) fail("a comment line after the column header");
      auto value = [&](const char* key) -> std::optional<std::string> {
        const std::string k = std::string("# ") + key + ": ";
        if (line.rfind(k, 0) == 0) return line.substr(k.size());
        return std::nullopt;
      };
      const auto count = [&](const char* key, int& out) {
        if (!ParseCount(*value(key), kMaxTrajectoryColumns, out))
          fail("header '" + std::string(key) + "' needs a whole number in 0.." + std::to_string(kMaxTrajectoryColumns) +
               ", got '" + *value(key) + "'");
      };
      if (auto v = value("model")) log.model_file = *v;
      if (auto v = value("scenario")) log.scenario = *v;
      if (value("nq")) count("nq", log.nq), nq_seen = true;
      if (value("nu")) count("nu", log.nu), nu_seen = true;
      if (auto v = value("rate_hz"))
        if (!ParseFinite(v->data(), v->data() + v->size(), log.rate_hz) || !(log.rate_hz > 0))
          fail("header 'rate_hz' needs a positive number, got '" + *v + "'");
      continue;
    }
    if (!header_seen) {
      if (line.rfind("time_s", 0) != 0) fail("expected the column header starting with time_s");
      if (log.model_file.empty()) fail("the header has no '# model:' line");
      if (!nq_seen || !nu_seen) fail("the header lacks '# nq:' or '# nu:'");
      columns = 1 + static_cast<size_t>(log.nq) + static_cast<size_t>(log.nu);
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) log.columns.push_back(c);
      if (log.columns.size() != columns)
        fail("the column header names " + std::to_string(log.columns.size()) + " columns, but nq " + std::to_string(log.nq) +
             " and nu " + std::to_string(log.nu) + " make " + std::to_string(columns));
      log.header_line = lineno;
      header_seen = true;
      continue;
    }
    if (log.time_s.size() >= limits.rows || (log.time_s.size() + 1) * columns > limits.values)
      fail("more than " + std::to_string(std::min(limits.rows, limits.values / columns)) + " rows; teletwin reads logs of at most " +
           std::to_string(limits.rows) + " rows and " + std::to_string(limits.values) + " numbers (docs/RELIABILITY.md)");
    std::vector<double> row;
    row.reserve(columns);
    const char* p = line.data();
    const char* const end = line.data() + line.size();
    while (true) {
      const char* comma = std::find(p, end, ',');
      double v = 0;
      if (row.size() >= columns) fail("row has more than the " + std::to_string(columns) + " values of the header");
      if (!ParseFinite(p, comma, v))
        fail("column " + std::to_string(row.size() + 1) + " ('" + log.columns[row.size()] + "'): '" + std::string(p, comma) +
             "' is not a finite number");
      row.push_back(v);
      if (comma == end) break;
      p = comma + 1;
    }
    if (row.size() != columns)
      fail("row has " + std::to_string(row.size()) + " values, expected " + std::to_string(columns));
    if (!log.time_s.empty() && !(row[0] > log.time_s.back()))
      fail("time " + std::string(line, 0, line.find(',')) + " s is not after the previous row's " +
           std::to_string(log.time_s.back()) + " s (times must increase)");
    log.time_s.push_back(row[0]);
    log.qpos.emplace_back(row.begin() + 1, row.begin() + 1 + log.nq);
    log.ctrl.emplace_back(row.begin() + 1 + log.nq, row.end());
  }
  if (in.bad()) fail("read error");
  if (!header_seen) fail("no column header");
  if (log.time_s.empty()) fail("the log has no rows");
  return log;
}

}  // namespace teletwin
