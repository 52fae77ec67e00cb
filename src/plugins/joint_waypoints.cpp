#include "plugins/joint_waypoints.h"

#include <cstdio>

namespace teletwin {

JointWaypoints::JointWaypoints(std::string name, JointWaypointsConfig config, RobotPort* port)
    : name_(std::move(name)), config_(std::move(config)), port_(port) {
  reach_times_s_.reserve(config_.waypoints_rad.size());  // no allocation while running
}

PluginStatus JointWaypoints::Update(TickContext& ctx) {
  if (index_ >= config_.waypoints_rad.size()) return PluginStatus::kDone;
  const VecX& target = config_.waypoints_rad[index_];
  if (!sent_) {
    const PortStatus st = port_->SendJoint(ctx.time_s, target);
    if (st != PortStatus::kOk) {
      reason_ = "waypoint " + std::to_string(index_) + " refused: " + ToString(st);
      return PluginStatus::kFailed;
    }
    sent_ = true;
    return PluginStatus::kContinue;
  }
  state_ = port_->State();  // taken in by the loop this cycle
  if (!state_.valid) return PluginStatus::kContinue;
  const double err = (state_.q_rad - target).cwiseAbs().maxCoeff();
  const double speed = state_.qd_rad.cwiseAbs().maxCoeff();
  if (reached_at_s_ < 0) {
    if (err < config_.tolerance_rad && speed < config_.settle_speed_rad_s) {
      reached_at_s_ = ctx.time_s;
      reach_times_s_.push_back(ctx.time_s);
    }
    return PluginStatus::kContinue;
  }
  if (ctx.time_s - reached_at_s_ < config_.dwell_s) return PluginStatus::kContinue;
  // dwell over: record the error at the end of the hold and go on
  max_final_error_rad_ = std::max(max_final_error_rad_, err);
  ++reached_;
  ++index_;
  sent_ = false;
  reached_at_s_ = -1;
  if (index_ >= config_.waypoints_rad.size()) {
    reason_ = "all " + std::to_string(reached_) + " waypoints reached";
    return PluginStatus::kDone;
  }
  return PluginStatus::kContinue;
}

void JointWaypoints::ReportMetrics(std::map<std::string, double>& metrics) const {
  metrics[name_ + ".waypoints_reached"] = static_cast<double>(reached_);
  metrics[name_ + ".waypoints_total"] = static_cast<double>(config_.waypoints_rad.size());
  metrics[name_ + ".max_final_error_deg"] = RadToDeg(max_final_error_rad_);
  if (!reach_times_s_.empty()) metrics[name_ + ".last_reach_time_s"] = reach_times_s_.back();
}

}  // namespace teletwin
