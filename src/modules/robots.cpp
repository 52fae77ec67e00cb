// What each robot module (src/robots/<id>/) adds to the registry: its controller emulation at the
// robot end of driver `twin`, and (later) its drivers for the real controller.

#include "robots/ur5/ur_controller.h"
#include "scenario/registry.h"

namespace teletwin {

void RegisterRobotModules(Registry& registry) {
  // UR5: URScript movel/servol at the controller's 8 ms cycle (seed 003)
  registry.AddController(
      "ur5",
      [](RobotPort* twin, const ScenarioConfig& s, EventLog* events) -> std::unique_ptr<ControllerEmulation> {
        UrControllerConfig c;
        c.movel.period_s = s.robot_cycle_s;
        // the tool's angular limits (not in seed 003, chosen: about 1 rad/s and 4 rad/s^2, kept at
        // the 57.3 deg/s and 229.2 deg/s^2 the seed 003 trials have always run with); the line's v
        // and a come with each movel
        c.movel.tool_angular_speed_rad_s = DegToRad(57.3);
        c.movel.tool_angular_accel_rad_s2 = DegToRad(229.2);
        return std::make_unique<UrController>(twin, c, events);
      },
      "robot module ur5 (src/robots/ur5)");
}

}  // namespace teletwin
