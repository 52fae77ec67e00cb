// `teletwin inspect ROBOT [--q DEG,DEG,...] [--json]`: joints, ranges, speed limits and the
// flange pose in the robot's base frame for the given angles.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "args.h"
#include "command.h"
#include "scenario/scenario.h"
#include "twin/mujoco_model.h"
#include "twin/robot_view.h"

namespace teletwin::app {
namespace {

int RunInspect(const std::vector<std::string>& argv) {
  Args a(argv, {"--q"}, {"--json"});
  if (a.Positional().size() != 1) throw UsageError("expected one ROBOT id (see `teletwin list`) or model file");
  const std::string robot = a.Positional()[0];
  std::string file = robot;
  file = file.find(".xml") == std::string::npos ? DataPath("models/robots/" + robot + ".xml") : UserPath(file);
  ModelPtr m = LoadModel(file);
  DataPtr d = MakeData(m.get());
  RobotView view(m.get());
  const RobotInfo& info = view.Info();
  const int n = view.Dof();

  // joint angles: --q, else the home keyframe, else zeros
  VecX q = VecX::Zero(n);
  if (const int home = mj_name2id(m.get(), mjOBJ_KEY, "home"); home >= 0) {
    mj_resetDataKeyframe(m.get(), d.get(), home);
    VecX qd;
    view.ReadJoints(d.get(), q, qd);
  }
  if (auto text = a.Value("--q")) {
    // decimal numbers separated by commas: an empty item (a trailing comma), hex, inf and nan are errors
    std::vector<double> vals;
    size_t begin = 0;
    while (true) {
      const size_t comma = text->find(',', begin);
      const std::string item = text->substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
      double v = 0;
      const auto [p, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
      if (item.empty() || ec != std::errc() || p != item.data() + item.size() || !std::isfinite(v))
        throw UsageError("--q item " + std::to_string(vals.size() + 1) + " is not a decimal number of degrees: '" + item + "'");
      vals.push_back(v);
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
    if (static_cast<int>(vals.size()) != n)
      throw UsageError("--q has " + std::to_string(vals.size()) + " angles, " + info.id + " has " + std::to_string(n) + " joints");
    for (int i = 0; i < n; ++i) q[i] = DegToRad(vals[i]);
    if (const int i = info.limits.FirstOutOfRange(q); i >= 0)
      std::cerr << "teletwin inspect: warning: joint " << info.joint_names[i] << " at " << vals[i]
                << " deg is outside its range [" << RadToDeg(info.limits.lower_rad[i]) << ", "
                << RadToDeg(info.limits.upper_rad[i]) << "] deg\n";
  }
  view.WriteJoints(d.get(), q);
  mj_kinematics(m.get(), d.get());
  const Pose X = view.FlangeInBase(d.get());

  if (a.Flag("--json")) {
    nlohmann::json j;
    j["robot"] = info.id;
    j["maker"] = info.maker;
    j["joints"] = nlohmann::json::array();
    for (int i = 0; i < n; ++i)
      j["joints"].push_back({{"name", info.joint_names[i]},
                             {"range_deg", {RadToDeg(info.limits.lower_rad[i]), RadToDeg(info.limits.upper_rad[i])}},
                             {"max_speed_deg_s", RadToDeg(info.limits.max_speed_rad_s[i])}});
    std::vector<double> qdeg(n);
    for (int i = 0; i < n; ++i) qdeg[i] = RadToDeg(q[i]);
    j["q_deg"] = qdeg;
    const Vec3 p = X.translation();
    j["flange"]["position_m"] = {p.x(), p.y(), p.z()};
    nlohmann::json R = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) R.push_back({X.linear()(r, 0), X.linear()(r, 1), X.linear()(r, 2)});
    j["flange"]["rotation"] = R;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s (%s): %d joints\n", info.id.c_str(), info.maker.c_str(), n);
  std::printf("  %-14s %22s %16s %12s\n", "joint", "range [deg]", "speed [deg/s]", "q [deg]");
  for (int i = 0; i < n; ++i)
    std::printf("  %-14s %10.2f .. %8.2f %16.1f %12.3f\n", info.joint_names[i].c_str(), RadToDeg(info.limits.lower_rad[i]),
                RadToDeg(info.limits.upper_rad[i]), RadToDeg(info.limits.max_speed_rad_s[i]), RadToDeg(q[i]));
  const Vec3 p = X.translation() * 1e3;
  std::printf("flange in base frame: position [mm] (%.3f, %.3f, %.3f)\n", p.x(), p.y(), p.z());
  std::printf("  rotation (columns = flange x, y, z axes in base):\n");
  for (int r = 0; r < 3; ++r)
    std::printf("    [% .6f % .6f % .6f]\n", X.linear()(r, 0), X.linear()(r, 1), X.linear()(r, 2));
  return 0;
}

const CommandRegistrar kInspect({"inspect", "joints, limits and flange pose of a robot model",
                                 "teletwin inspect ROBOT [--q DEG,DEG,...] [--json]", RunInspect});

}  // namespace
}  // namespace teletwin::app
