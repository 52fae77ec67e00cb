#pragma once
// The smoke-test commander: sends joint waypoints to a RobotPort one after the other, each when
// the previous one is reached (measured joints within a tolerance, at rest) and held for a dwell
// time. Ends the trial (kDone) after the last one. Reports reach times and final errors.

#include <vector>

#include "robots/robot_port.h"
#include "twin/plugin.h"

namespace teletwin {

struct JointWaypointsConfig {
  std::vector<VecX> waypoints_rad;  // each n values
  double tolerance_rad = 0.5 * kDegToRad;  // reached when every |q - target| is below
  double settle_speed_rad_s = 2 * kDegToRad;  // ... and every |qd| below this
  double dwell_s = 0.2;             // hold each waypoint this long before the next
  double period_s = 0.008;          // command period (the robot cycle)
};

class JointWaypoints : public Plugin {
 public:
  JointWaypoints(std::string name, JointWaypointsConfig config, RobotPort* port);
  std::string Name() const override { return name_; }
  double PeriodS() const override { return config_.period_s; }
  PluginStatus Update(TickContext& ctx) override;
  void ReportMetrics(std::map<std::string, double>& metrics) const override;
  std::string StatusReason() const override { return reason_; }
  size_t Reached() const { return reached_; }

 private:
  std::string name_;
  JointWaypointsConfig config_;
  RobotPort* port_;
  size_t index_ = 0;
  size_t reached_ = 0;
  bool sent_ = false;
  double reached_at_s_ = -1;
  double max_final_error_rad_ = 0;
  std::vector<double> reach_times_s_;
  std::string reason_;
  JointState state_;
};

}  // namespace teletwin
