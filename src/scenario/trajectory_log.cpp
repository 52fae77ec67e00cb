#include "scenario/trajectory_log.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace teletwin {

TrajectoryRecorder::TrajectoryRecorder(const mjModel* m, double rate_hz, double duration_s)
    : m_(m), stride_(1 + m->nq + m->nu) {
  const double dt = m->opt.timestep;
  const double ticks = std::max(1.0, std::round(1.0 / (rate_hz * dt)));
  period_s_ = ticks * dt;
  data_.reserve(static_cast<size_t>((duration_s / period_s_ + 2) * stride_));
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
  out += "time_s";
  for (const auto& c : QposColumns(m_)) out += ",qpos:" + c;
  for (int a = 0; a < m_->nu; ++a) {
    const char* nm = mj_id2name(m_, mjOBJ_ACTUATOR, a);
    out += ",ctrl:" + std::string(nm ? nm : "actuator" + std::to_string(a));
  }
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

TrajectoryLog ReadTrajectoryLog(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open trajectory log '" + path + "'");
  TrajectoryLog log;
  std::string line;
  int lineno = 0;
  bool header_seen = false;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(lineno) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (lineno == 1 && line != "# teletwin trajectory v1") fail("not a teletwin trajectory v1 log");
      auto value = [&](const char* key) -> std::optional<std::string> {
        const std::string k = std::string("# ") + key + ": ";
        if (line.rfind(k, 0) == 0) return line.substr(k.size());
        return std::nullopt;
      };
      if (auto v = value("model")) log.model_file = *v;
      if (auto v = value("scenario")) log.scenario = *v;
      if (auto v = value("nq")) log.nq = std::stoi(*v);
      if (auto v = value("nu")) log.nu = std::stoi(*v);
      if (auto v = value("rate_hz")) log.rate_hz = std::stod(*v);
      continue;
    }
    if (!header_seen) {
      if (line.rfind("time_s", 0) != 0) fail("expected the column header starting with time_s");
      header_seen = true;
      continue;
    }
    std::vector<double> row;
    row.reserve(1 + log.nq + log.nu);
    const char* p = line.c_str();
    while (*p) {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end == p) fail("bad number in column " + std::to_string(row.size() + 1));
      row.push_back(v);
      p = end;
      if (*p == ',') ++p;
      else if (*p) fail("bad separator in column " + std::to_string(row.size()));
    }
    if (row.size() != static_cast<size_t>(1 + log.nq + log.nu))
      fail("row has " + std::to_string(row.size()) + " values, expected " + std::to_string(1 + log.nq + log.nu));
    log.time_s.push_back(row[0]);
    log.qpos.emplace_back(row.begin() + 1, row.begin() + 1 + log.nq);
    log.ctrl.emplace_back(row.begin() + 1 + log.nq, row.end());
  }
  if (!header_seen) fail("no column header");
  return log;
}

}  // namespace teletwin
