// What each robot module (src/robots/<id>/) adds to the registry: its controller emulation at the
// robot end of driver `twin`, and (later) its drivers for the real controller.

#include "net/packet_log.h"
#include "robots/kr6/kuka_rsi_driver.h"
#include "robots/rv2a/melfa_mxt_driver.h"
#include "robots/ur5/ur_controller.h"
#include "robots/ur5/ur_services.h"
#include "robots/ur5/ur_rtde_driver.h"
#include "scenario/real_robot_end.h"
#include "scenario/registry.h"

namespace teletwin {
namespace {

// --replay-robot: the recording to replay instead of the controller (null when live)
std::shared_ptr<net::PacketLog> ReadReplay(const ScenarioConfig& c) {
  if (c.robot_replay.empty()) return nullptr;
  try {
    return std::make_shared<net::PacketLog>(net::PacketLog::Read(c.robot_replay));
  } catch (const std::runtime_error& e) {
    throw ConfigError(std::string("--replay-robot: ") + e.what());
  }
}

// a real robot always has a link timeout: link.timeout_s, else 0.1 s (docs/UR.md, docs/MELFA_KUKA.md)
double RealLinkTimeoutS(const ScenarioConfig& c) { return c.link.timeout_s > 0 ? c.link.timeout_s : 0.1; }

// the keys every real driver's robot end reads beside the driver's own (docs/UR.md)
struct RealEndKeys {
  // the guard tolerates a contact this deep (a command that presses the fingers a few mm into the
  // table, as seed 003's operator does when grasping, is not refused)
  double guard_penetration_m = 0.005;
  MirrorMode mirror = MirrorMode::kServo;
};
RealEndKeys ReadRealEndKeys(YamlMap& p) {
  RealEndKeys k;
  p.Number("guard_penetration_m", k.guard_penetration_m, 0, 0.1);
  std::string mirror = "servo";
  p.Choice("mirror", mirror, {"servo", "kinematic"});
  k.mirror = mirror == "servo" ? MirrorMode::kServo : MirrorMode::kKinematic;
  return k;
}

// a driver's robot end: the driver behind the guard, the twin as its mirror, its recording as
// robot_packets.log (live) and robot.replay_mismatches (replaying)
std::unique_ptr<RobotEnd> MakeRealEnd(std::unique_ptr<RecordingDriver> driver, std::shared_ptr<net::PacketLog> log,
                                      const RealEndKeys& keys, const RobotDriverContext& ctx) {
  RecordingDriver* raw = driver.get();
  bool replaying = log != nullptr;
  auto files = [raw, replaying]() {
    std::map<std::string, std::string> f;
    if (!replaying) f["robot_packets.log"] = raw->Recording().Serialize();
    return f;
  };
  auto metrics = [raw, replaying, log](std::map<std::string, double>& m) {
    raw->ReportMetrics(m);
    if (replaying) m["robot.replay_mismatches"] = static_cast<double>(raw->ReplayMismatches());
  };
  return std::make_unique<RealRobotEnd>(std::move(driver), ctx.m, ctx.d, &ctx.events, keys.guard_penetration_m,
                                        keys.mirror, files, metrics, replaying);
}

// the keys every driver shares (robot.connect_timeout_s, the guard and the mirror), then the
// driver started behind MakeRealEnd with the scenario's cycle, link timeout and replay; the
// caller has read its own keys from p
template <class Driver, class Config>
std::unique_ptr<RobotEnd> StartRealDriver(YamlMap& p, Config dc, const char* arm, const RobotDriverContext& ctx) {
  p.Number("connect_timeout_s", dc.connect_timeout_s, 0.01, 60);
  RealEndKeys keys = ReadRealEndKeys(p);
  p.Finish();
  dc.cycle_s = ctx.scenario.robot_cycle_s;
  dc.timeout_s = RealLinkTimeoutS(ctx.scenario);
  std::shared_ptr<net::PacketLog> log = ReadReplay(ctx.scenario);
  dc.replay = log.get();
  return MakeRealEnd(std::make_unique<Driver>(ArmById(arm), dc, &ctx.events), log, keys, ctx);
}

std::unique_ptr<RobotEnd> MakeUrRtdeEnd(const RobotDriverContext& ctx) {
  const ScenarioConfig& c = ctx.scenario;
  if (c.robot != "ur5")
    throw ConfigError(c.file + ": robot.driver 'ur_rtde' drives a Universal Robots arm, not '" + c.robot + "'");
  YamlMap p = RobotParams(c);
  ur::UrRtdeDriverConfig dc;
  std::string address = dc.host;
  p.String("address", address);
  try {
    net::Endpoint e = net::ParseEndpoint(address, 30004, "robot.address");
    dc.host = e.host;
    dc.ports["rtde"] = e.port;
  } catch (const std::invalid_argument& e) {
    p.Fail("address", e.what());
  }
  if (std::optional<YamlMap> ports = p.Map("ports")) {
    for (const auto& [name, def] : ur::UrServices()) {
      if (name == "primary" || name == "realtime") continue;
      if (!ports->Has(name)) continue;
      long long port = def;
      ports->Integer(name, port, 1, 65535);
      dc.ports[name] = static_cast<uint16_t>(port);
    }
    ports->Finish();
  }
  p.Number("frequency_hz", dc.frequency_hz, 0, 500);
  p.Bool("gripper", dc.gripper);
  return StartRealDriver<ur::UrRtdeDriver>(p, dc, "ur5", ctx);
}

// robot.address as an endpoint, the key's error naming the file and the value
net::Endpoint AddressKey(YamlMap& p, const std::string& fallback, uint16_t default_port) {
  std::string address = fallback;
  p.String("address", address);
  try {
    return net::ParseEndpoint(address, default_port, "robot.address");
  } catch (const std::invalid_argument& e) {
    p.Fail("address", e.what());
  }
  return {};
}

// MELFA RV-2A in real-time external control (robots/rv2a/melfa_mxt_driver.h)
std::unique_ptr<RobotEnd> MakeMelfaMxtEnd(const RobotDriverContext& ctx) {
  const ScenarioConfig& c = ctx.scenario;
  if (c.robot != "rv2a")
    throw ConfigError(c.file + ": robot.driver 'melfa_mxt' drives a Mitsubishi MELFA arm (rv2a), not '" + c.robot + "'");
  YamlMap p = RobotParams(c);
  mxt::MelfaMxtDriverConfig dc;
  dc.controller = AddressKey(p, "127.0.0.1", mxt::kDefaultPort);
  return StartRealDriver<mxt::MelfaMxtDriver>(p, dc, "rv2a", ctx);
}

// KUKA KR6 through RSI, teletwin as the sensor (robots/kr6/kuka_rsi_driver.h)
std::unique_ptr<RobotEnd> MakeKukaRsiEnd(const RobotDriverContext& ctx) {
  const ScenarioConfig& c = ctx.scenario;
  if (c.robot != "kr6")
    throw ConfigError(c.file + ": robot.driver 'kuka_rsi' drives a KUKA arm through RSI (kr6), not '" + c.robot + "'");
  YamlMap p = RobotParams(c);
  rsi::KukaRsiDriverConfig dc;
  std::string config_file = DataPath("config/rsi_ethernet.xml");
  if (p.Has("rsi_config")) {
    p.String("rsi_config", config_file);
    config_file = UserPath(config_file);
  }
  try {
    dc.rsi = rsi::ReadRsiConfig(config_file);
  } catch (const std::runtime_error& e) {
    p.Fail("rsi_config", e.what());
  }
  // where the controller sends: robot.address, else the configuration's sensor address
  dc.listen = AddressKey(p, dc.rsi.ip_number + ":" + std::to_string(dc.rsi.port), dc.rsi.port);
  return StartRealDriver<rsi::KukaRsiDriver>(p, dc, "kr6", ctx);
}


}  // namespace

void RegisterRobotModules(Registry& registry) {
  // UR5: URScript movel/servol at the controller's 8 ms cycle (seed 003)
  registry.AddController(
      "ur5",
      [](RobotPort* twin, const ScenarioConfig& s, EventLog* events) -> std::unique_ptr<ControllerEmulation> {
        return std::make_unique<UrController>(twin, Ur5ControllerDefaults(s.robot_cycle_s), events);
      },
      "robot module ur5 (src/robots/ur5)");
  // UR5 on a real controller (or `teletwin serve ur5`): RTDE, the secondary interface, the
  // dashboard and the Robotiq URCap socket (robots/ur5/ur_rtde_driver.h)
  registry.AddRobotDriver("ur_rtde", MakeUrRtdeEnd, "robot module ur5 (src/robots/ur5)");
  // RV-2A on a MELFA controller in real-time external control (or `teletwin serve rv2a`)
  registry.AddRobotDriver("melfa_mxt", MakeMelfaMxtEnd, "robot module rv2a (src/robots/rv2a)");
  // KR6 on a KR C4 through RSI, teletwin as the sensor (or `teletwin serve kr6 --rsi-peer`)
  registry.AddRobotDriver("kuka_rsi", MakeKukaRsiEnd, "robot module kr6 (src/robots/kr6)");
}

}  // namespace teletwin
