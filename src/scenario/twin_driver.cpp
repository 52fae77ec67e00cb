#include "scenario/twin_driver.h"

namespace teletwin {

TwinRobotEnd::TwinRobotEnd(const RobotDriverContext& ctx, const Registry& registry) : events_(&ctx.events) {
  const ScenarioConfig& c = ctx.scenario;
  YamlMap p = RobotParams(c);
  std::string controller = "auto";
  p.Choice("controller", controller, {"auto", "none"});
  p.Finish();

  TwinRobotConfig tc;
  tc.command_timeout_s = c.link.timeout_s;
  tc.streaming = c.controller_mode == "stream";
  tc.stream_period_s = c.robot_cycle_s;
  twin_ = std::make_unique<TwinRobot>(ctx.m, ctx.d, &ctx.events, tc);
  RobotPort* behind_link = twin_.get();
  if (controller == "auto") {
    if (const ControllerFactory* f = registry.Controller(twin_->Info().id)) {
      try {
        controller_ = (*f)(twin_.get(), c, &ctx.events);
      } catch (const std::invalid_argument& e) {
        throw ConfigError(c.file + ": robot '" + c.robot + "': controller emulation: " + e.what());
      }
      behind_link = controller_.get();
    }
  }
  link_ = std::make_unique<LinkedRobotPort>(behind_link, c.link, c.seed, c.robot_cycle_s, &ctx.events);
  link_process_ = std::make_unique<ProcessPlugin>(link_.get());
  if (controller_) controller_process_ = std::make_unique<ProcessPlugin>(controller_.get());
}

std::vector<Plugin*> TwinRobotEnd::Processes() {
  // order within a tick: the link delivers, the controller emulation cycles, the twin interpolates
  std::vector<Plugin*> out{link_process_.get()};
  if (controller_process_) out.push_back(controller_process_.get());
  out.push_back(twin_.get());
  return out;
}

void TwinRobotEnd::ReportMetrics(std::map<std::string, double>& metrics) const {
  metrics["robot.max_speed_ratio"] = twin_->MaxSpeedRatio();
  metrics["robot.commands_refused"] = static_cast<double>(events_->Count("command_refused"));
  metrics["robot.safety_stops"] = static_cast<double>(events_->Count("safety_stop"));
  metrics["link.commands_sent"] = static_cast<double>(link_->CommandsSent());
  metrics["link.commands_lost"] = static_cast<double>(link_->CommandsLost());
  if (controller_) controller_->ReportMetrics(metrics);
}

void RegisterTwinDriver(Registry& registry) {
  registry.AddRobotDriver(
      "twin",
      [&registry](const RobotDriverContext& ctx) -> std::unique_ptr<RobotEnd> {
        return std::make_unique<TwinRobotEnd>(ctx, registry);
      },
      "framework (scenario/twin_driver.cpp)");
}

}  // namespace teletwin
