// Factories for teletwin's built-in plugin types: each reads its own scenario entry strictly
// (unknown keys, wrong types and out-of-range values are errors naming file, line and key) and
// builds the plugin from a plain config struct.

#include "plugins/joint_waypoints.h"
#include "scenario/trial.h"

namespace teletwin {
namespace {

// period of a commander: `period_s` if given, else the scenario's robot cycle
double CommanderPeriod(YamlMap& p, const ScenarioConfig& s) {
  double period = s.robot_cycle_s;
  p.Number("period_s", period, 0, 10);
  return period;
}

std::unique_ptr<Plugin> MakeJointWaypoints(const PluginSpec& spec, TrialContext& ctx) {
  YamlMap p = PluginParams(ctx.scenario, spec);
  std::string ignored;
  p.String("type", ignored);
  p.String("name", ignored);
  JointWaypointsConfig c;
  c.period_s = CommanderPeriod(p, ctx.scenario);
  double tol_deg = RadToDeg(c.tolerance_rad), settle = RadToDeg(c.settle_speed_rad_s);
  p.Number("tolerance_deg", tol_deg, 1e-4, 90);
  p.Number("settle_speed_deg_s", settle, 1e-4, 1000);
  p.Number("dwell_s", c.dwell_s, 0, 3600);
  c.tolerance_rad = DegToRad(tol_deg);
  c.settle_speed_rad_s = DegToRad(settle);
  const RobotInfo& info = ctx.twin.Info();
  const YAML::Node wps = p.Raw("waypoints_deg");
  if (!wps.IsDefined() || !wps.IsSequence() || wps.size() == 0)
    p.Fail("waypoints_deg", "expected a non-empty list of joint vectors in degrees, got '" + NodeText(wps) + "'");
  for (size_t i = 0; i < wps.size(); ++i) {
    // each waypoint is read like a key of its own, so errors name plugins.N.waypoints_deg.I
    YAML::Node holder;
    holder["w"] = wps[i];
    YamlMap one(holder, &ctx.scenario.source, spec.key + ".waypoints_deg." + std::to_string(i));
    std::vector<double> q_deg;
    one.Numbers("w", q_deg, info.joint_names.size(), -3600, 3600);
    VecX q(q_deg.size());
    for (size_t k = 0; k < q_deg.size(); ++k) q[k] = DegToRad(q_deg[k]);
    if (const int j = info.limits.FirstOutOfRange(q); j >= 0)
      throw ConfigError(NodeWhere(wps[i], &ctx.scenario.source, spec.key + ".waypoints_deg") + ": key '" + spec.key +
                        ".waypoints_deg' item " + std::to_string(i) + ": joint " + info.joint_names[j] + " value " +
                        NodeText(wps[i][j]) + " deg is outside the range [" +
                        std::to_string(RadToDeg(info.limits.lower_rad[j])) + ", " +
                        std::to_string(RadToDeg(info.limits.upper_rad[j])) + "] deg");
    c.waypoints_rad.push_back(q);
  }
  p.Finish();
  return std::make_unique<JointWaypoints>(spec.name, std::move(c), &ctx.port);
}

}  // namespace

void RegisterBuiltins(Registry& registry) {
  registry.AddPlugin("joint_waypoints", MakeJointWaypoints);
}

}  // namespace teletwin
