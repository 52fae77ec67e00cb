#include "robots/arm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "robots/kr6/kr6.h"
#include "robots/rv2a/rv2a.h"
#include "robots/ur5/ur5.h"

namespace teletwin {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// an angle this close outside a range still counts as inside: the tolerance of
// JointLimits::FirstOutOfRange, which TwinRobot applies to commands [rad]
constexpr double kRangeTol_rad = 1e-9;

// wraps to (-pi, pi]
double Wrap(double q_rad) {
  double w = std::remainder(q_rad, kTwoPi);
  if (w <= -std::numbers::pi) w += kTwoPi;
  return w;
}

// the registry: an explicit list, built once
const std::vector<Arm>& Arms() {
  static const std::vector<Arm> arms = [] {
    std::vector<Arm> list;
    list.push_back(MakeRv2aArm());
    list.push_back(MakeUr5Arm());
    list.push_back(MakeKr6Arm());
    return list;
  }();
  return arms;
}

}  // namespace

std::string BranchLabel(int branch) {
  std::string label = "S+E+W+";
  if (branch & 4) label[1] = '-';
  if (branch & 2) label[3] = '-';
  if (branch & 1) label[5] = '-';
  return label;
}

std::optional<double> EquivalentInRange(double q_rad, double target_rad, double lower_rad, double upper_rad) {
  // q + 2 pi k inside [lower, upper] for k in [k_min, k_max]; the one nearest the target is the
  // rounded k clamped to that interval (distance to the target is convex in k)
  const double k_min = std::ceil((lower_rad - kRangeTol_rad - q_rad) / kTwoPi);
  const double k_max = std::floor((upper_rad + kRangeTol_rad - q_rad) / kTwoPi);
  if (k_min > k_max) return std::nullopt;
  const double k = std::clamp(std::round((target_rad - q_rad) / kTwoPi), k_min, k_max);
  return q_rad + kTwoPi * k;
}

VecX DegToRadVec(const std::vector<double>& deg) {
  VecX rad(static_cast<int>(deg.size()));
  for (int i = 0; i < rad.size(); ++i) rad[i] = DegToRad(deg[i]);
  return rad;
}

ArmKinematics::ArmKinematics(VecX lower_rad, VecX upper_rad)
    : lower_rad_(std::move(lower_rad)), upper_rad_(std::move(upper_rad)) {
  if (lower_rad_.size() != upper_rad_.size())
    throw std::invalid_argument("ArmKinematics: " + std::to_string(lower_rad_.size()) + " lower bounds but " +
                                std::to_string(upper_rad_.size()) + " upper bounds");
}

std::vector<IkSolution> ArmKinematics::Solve(const Pose& X_BaseFlange) const {
  std::vector<IkSolution> out = Branches(X_BaseFlange, VecX::Zero(Dof()));
  for (IkSolution& s : out) {
    s.within_limits = true;
    for (int i = 0; i < Dof(); ++i) {
      if (auto q = EquivalentInRange(s.q_rad[i], 0.0, lower_rad_[i], upper_rad_[i])) {
        s.q_rad[i] = *q;
      } else {
        s.q_rad[i] = Wrap(s.q_rad[i]);
        s.within_limits = false;
      }
    }
  }
  return out;
}

std::optional<VecX> ArmKinematics::Nearest(const Pose& X_BaseFlange, const VecX& q_seed_rad) const {
  if (q_seed_rad.size() != Dof())
    throw std::invalid_argument("ArmKinematics::Nearest: seed has " + std::to_string(q_seed_rad.size()) +
                                " angles, the arm has " + std::to_string(Dof()) + " joints");
  std::optional<VecX> best;
  double best_dist2 = std::numeric_limits<double>::infinity();
  for (const IkSolution& s : Branches(X_BaseFlange, q_seed_rad)) {
    VecX q(Dof());
    bool inside = true;
    for (int i = 0; i < Dof() && inside; ++i) {
      const auto qi = EquivalentInRange(s.q_rad[i], q_seed_rad[i], lower_rad_[i], upper_rad_[i]);
      inside = qi.has_value();
      if (inside) q[i] = *qi;
    }
    if (!inside) continue;
    const double dist2 = (q - q_seed_rad).squaredNorm();
    if (dist2 < best_dist2) {
      best_dist2 = dist2;
      best = q;
    }
  }
  return best;
}

const Arm* FindArm(const std::string& id) {
  for (const Arm& arm : Arms())
    if (arm.spec.id == id) return &arm;
  return nullptr;
}

const Arm& ArmById(const std::string& id) {
  if (const Arm* arm = FindArm(id)) return *arm;
  std::string known;
  for (const std::string& k : ArmIds()) {
    if (!known.empty()) known += ", ";
    known += k;
  }
  throw std::invalid_argument("unknown robot '" + id + "' (known robots: " + known + ")");
}

std::vector<std::string> ArmIds() {
  std::vector<std::string> ids;
  for (const Arm& arm : Arms()) ids.push_back(arm.spec.id);
  return ids;
}

}  // namespace teletwin
