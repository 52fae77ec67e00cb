#pragma once
// Robot driver `twin` (the default `robot.driver`): the robot end is the MuJoCo twin. The
// commanders talk to a LinkedRobotPort (the simulated network: `link.*`); behind it sits the
// robot's controller emulation when its robot module registers one (the UR5's movel/servol;
// `robot.controller: none` leaves it out) and the TwinRobot (ranges refused, speed and
// acceleration limits, watchdog `link.timeout_s`, `controller.mode`).
//
//   commanders -> LinkedRobotPort ==link==> [controller emulation] -> TwinRobot -> servos

#include <memory>

#include "scenario/registry.h"
#include "robots/linked_robot_port.h"
#include "twin/twin_robot.h"

namespace teletwin {

class TwinRobotEnd : public RobotEnd {
 public:
  // throws ConfigError for a bad `robot.` key
  TwinRobotEnd(const RobotDriverContext& ctx, const Registry& registry);
  RobotPort& Port() override { return *link_; }
  std::vector<Plugin*> Processes() override;
  void ReportMetrics(std::map<std::string, double>& metrics) const override;

  TwinRobot& Twin() { return *twin_; }
  LinkedRobotPort& Link() { return *link_; }
  ControllerEmulation* Controller() { return controller_.get(); }

 private:
  std::unique_ptr<TwinRobot> twin_;
  std::unique_ptr<ControllerEmulation> controller_;
  std::unique_ptr<LinkedRobotPort> link_;
  std::unique_ptr<ProcessPlugin> link_process_, controller_process_;
  EventLog* events_;
};

// registers robot driver `twin`
void RegisterTwinDriver(Registry& registry);

}  // namespace teletwin
