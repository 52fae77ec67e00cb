// `teletwin ik ROBOT --position-m X,Y,Z --rotation R11,...,R33 [--json]`: every closed-form
// inverse kinematics solution of a flange pose in the robot's base frame (the pose as
// `teletwin inspect --json` prints it), from robots/arm.h.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "args.h"
#include "command.h"
#include "robots/arm.h"

namespace teletwin::app {
namespace {

// a pose typed by a user is a rotation when R^T R = I and det R = +1 to this accuracy (the
// 6+ significant digits a person copies; inspect --json prints full precision)
constexpr double kRotationTol = 1e-6;

// exactly `count` comma-separated finite numbers, else a UsageError naming the option and value
std::vector<double> ParseList(const std::string& option, const std::string& text, int count) {
  std::vector<double> vals;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
      throw UsageError(option + " item " + std::to_string(vals.size() + 1) + " is not a number: '" + item +
                       "' (in '" + text + "')");
    vals.push_back(v);
  }
  // getline drops a trailing empty item: "1,2," must not pass as two numbers
  if (!text.empty() && text.back() == ',')
    throw UsageError(option + " ends with a comma: '" + text + "'");
  if (static_cast<int>(vals.size()) != count)
    throw UsageError(option + " needs " + std::to_string(count) + " numbers, got " + std::to_string(vals.size()) +
                     ": '" + text + "'");
  return vals;
}

std::string SingularText(const IkSingularity& s) {
  std::string t;
  if (s.shoulder) t += "shoulder ";
  if (s.elbow) t += "elbow ";
  if (s.wrist) t += "wrist ";
  if (!t.empty()) t.pop_back();
  return t;
}

int RunIk(const std::vector<std::string>& argv) {
  Args a(argv, {"--position-m", "--rotation"}, {"--json"});
  if (a.Positional().size() != 1) throw UsageError("expected one ROBOT id");
  const Arm* arm = nullptr;
  try {
    arm = &ArmById(a.Positional()[0]);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const auto position_text = a.Value("--position-m");
  const auto rotation_text = a.Value("--rotation");
  if (!position_text) throw UsageError("option --position-m is required");
  if (!rotation_text) throw UsageError("option --rotation is required");
  const std::vector<double> p = ParseList("--position-m", *position_text, 3);
  const std::vector<double> r = ParseList("--rotation", *rotation_text, 9);

  Pose X_BaseFlange = Pose::Identity();
  X_BaseFlange.translation() << p[0], p[1], p[2];
  Mat3 R;
  R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];  // row-major, as inspect prints it
  const double orthonormal_error = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (orthonormal_error > kRotationTol)
    throw UsageError("--rotation is not orthonormal (max |R^T R - I| = " + std::to_string(orthonormal_error) +
                     " > 1e-6): '" + *rotation_text + "'");
  if (std::abs(R.determinant() - 1.0) > kRotationTol)
    throw UsageError("--rotation has determinant " + std::to_string(R.determinant()) +
                     ", a rotation has +1: '" + *rotation_text + "'");
  X_BaseFlange.linear() = R;

  const ArmSpec& spec = arm->spec;
  const std::vector<IkSolution> solutions = arm->kinematics->Solve(X_BaseFlange);
  int within = 0;
  for (const IkSolution& s : solutions) within += s.within_limits;
  const bool reachable = within > 0;

  if (a.Flag("--json")) {
    nlohmann::json j;
    j["reachable"] = reachable;
    j["solutions"] = nlohmann::json::array();
    for (const IkSolution& s : solutions) {
      std::vector<double> q_deg(s.q_rad.size());
      for (int i = 0; i < s.q_rad.size(); ++i) q_deg[i] = RadToDeg(s.q_rad[i]);
      nlohmann::json singular = nlohmann::json::array();
      if (s.singular.shoulder) singular.push_back("shoulder");
      if (s.singular.elbow) singular.push_back("elbow");
      if (s.singular.wrist) singular.push_back("wrist");
      j["solutions"].push_back(
          {{"q_deg", q_deg}, {"within_limits", s.within_limits}, {"branch", BranchLabel(s.branch)}, {"singular", singular}});
    }
    std::cout << j.dump(2) << "\n";
    return reachable ? 0 : 1;
  }

  std::printf("%s (%s): %zu solution%s, %d within the joint limits: %s\n", spec.id.c_str(), spec.maker.c_str(),
              solutions.size(), solutions.size() == 1 ? "" : "s", within, reachable ? "reachable" : "NOT reachable");
  if (solutions.empty()) return 1;
  std::printf("  %-7s", "branch");
  for (const std::string& name : spec.joint_names) std::printf(" %13s", (name + " [deg]").c_str());
  std::printf("  %-7s %s\n", "limits", "singular");
  for (const IkSolution& s : solutions) {
    std::printf("  %-7s", BranchLabel(s.branch).c_str());
    for (int i = 0; i < s.q_rad.size(); ++i) std::printf(" %13.4f", RadToDeg(s.q_rad[i]));
    std::printf("  %-7s %s\n", s.within_limits ? "in" : "OUT", SingularText(s.singular).c_str());
  }
  return reachable ? 0 : 1;
}

const CommandRegistrar kIk(
    {"ik", "every inverse kinematics solution of a flange pose",
     "teletwin ik ROBOT --position-m X,Y,Z --rotation R11,R12,R13,R21,R22,R23,R31,R32,R33 [--json]\n"
     "  the flange pose in the robot's base frame as `teletwin inspect ROBOT --json` prints it (metres;\n"
     "  rotation row-major, columns = flange axes, orthonormal within 1e-6 with det +1).\n"
     "  Lists every closed-form branch (S/E/W = shoulder/elbow/wrist signs, see docs/ROBOTS.md), each angle\n"
     "  at its equivalent inside the joint range nearest 0; solutions outside the joint limits are listed\n"
     "  with within_limits false and do not count as reachable. Exit 0 if at least one solution is within\n"
     "  the limits, 1 if none is (reachable: false), 2 on a command-line error.\n"
     "  --json  prints {\"reachable\": bool, \"solutions\": [{\"q_deg\": [...], \"within_limits\": bool,\n"
     "          \"branch\": \"S+E+W+\", \"singular\": [...]}, ...]}",
     RunIk});

}  // namespace
}  // namespace teletwin::app
