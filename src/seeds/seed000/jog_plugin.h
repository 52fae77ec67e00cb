#pragma once
// Keyboard and teach-box jogging of the twin (seed 000 section 4.2, cases 1-5, 1-6, 2-3): a
// JogOperator (the human) looks at the robot as it comes back over the link and holds XYZ jog
// keys; every robot cycle the plugin turns the held keys into a Cartesian jog increment of the
// tcp (tool orientation kept), maps it to joints by damped least squares on a kinematic copy
// (what the controller's jog mode does), scales it under the joint speed limits, stops a jog that
// would leave a joint range (event `jog_range_stop`) and sends the joint target to the port.

#include <memory>

#include "seeds/seed000/jog_operator.h"
#include "robots/robot_port.h"
#include "twin/plugin.h"
#include "seeds/seed000/virtual_robot_kinematics.h"

namespace teletwin::vms {

struct JogPluginConfig {
  double period_s = 0.0071;      // the robot cycle
  double damping = 0.01;         // DLS damping lambda (m, rad)
  double speed_margin = 0.95;    // joint increments stay below this fraction of the speed limits
};

class JogPlugin : public Plugin {
 public:
  // borrows m and the port; the operator is owned
  JogPlugin(std::string name, JogPluginConfig config, const mjModel* m, RobotPort* port,
            std::unique_ptr<JogOperator> op);

  std::string Name() const override { return name_; }
  double PeriodS() const override { return config_.period_s; }
  PluginStatus Update(TickContext& ctx) override;
  void ReportMetrics(std::map<std::string, double>& metrics) const override;
  const JogOperator& Operator() const { return *op_; }

 private:
  std::string name_;
  JogPluginConfig config_;
  RobotPort* port_;
  std::unique_ptr<JogOperator> op_;
  VirtualRobotKinematics seen_;  // the robot as the operator sees it (fed-back theta)
  VirtualRobotKinematics cmd_;   // the controller's jog reference
  JointState state_;
  VecX q_cmd_, dq_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_;
  Mat3 R_hold_ = Mat3::Identity();  // tool orientation kept during jogs
  bool started_ = false;
  int64_t range_stops_ = 0;
  double jog_time_s_ = 0;
};

}  // namespace teletwin::vms
