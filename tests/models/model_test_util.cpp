#include "model_test_util.h"

namespace teletwin::test {

std::vector<RobotSpec> AllRobots() {
  return {
      {"rv2a",
       {"J1", "J2", "J3", "J4", "J5", "J6"},
       {-160, -45, 50, -160, -120, -200},
       {160, 135, 170, 160, 120, 200},
       {150, 150, 180, 240, 180, 330},
       {0, 0, 90, 0, 90, 0}},
      {"ur5",
       {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"},
       {-360, -360, -360, -360, -360, -360},
       {360, 360, 360, 360, 360, 360},
       {180, 180, 180, 180, 180, 180},
       {0, -90, 90, -90, -90, 0}},
      {"kr6",
       {"A1", "A2", "A3", "A4", "A5", "A6"},
       {-170, -190, -120, -185, -120, -350},
       {170, 45, 156, 185, 120, 350},
       {360, 300, 360, 381, 388, 615},
       {0, -90, 90, 0, 90, 0}},
  };
}

std::unique_ptr<KinematicChain> ChainFor(const std::string& id) {
  if (id == "rv2a") return std::make_unique<PoeChain>(Rv2aChain());
  if (id == "ur5") return std::make_unique<DhChain>(Ur5Chain());
  if (id == "kr6") return std::make_unique<PoeChain>(Kr6Chain());
  throw std::invalid_argument("no reference chain for robot '" + id + "'");
}

std::string RobotPath(const std::string& id) { return "models/robots/" + id + ".xml"; }

int IdOrThrow(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("model has no object named '" + name + "'");
  return id;
}

std::string CustomText(const mjModel* m, const std::string& name) {
  const int id = IdOrThrow(m, mjOBJ_TEXT, name);
  // text_size counts the terminating zero
  return std::string(m->text_data + m->text_adr[id]);
}

std::vector<double> CustomNumeric(const mjModel* m, const std::string& name) {
  const int id = IdOrThrow(m, mjOBJ_NUMERIC, name);
  const mjtNum* begin = m->numeric_data + m->numeric_adr[id];
  return std::vector<double>(begin, begin + m->numeric_size[id]);
}

Pose SitePoseInBase(const mjModel* m, const mjData* d, const std::string& site) {
  const int b = IdOrThrow(m, mjOBJ_BODY, "base");
  const int s = IdOrThrow(m, mjOBJ_SITE, site);
  Pose X_WorldBase = Pose::Identity(), X_WorldSite = Pose::Identity();
  X_WorldBase.translation() = Eigen::Map<const Vec3>(d->xpos + 3 * b);
  X_WorldBase.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
  X_WorldSite.translation() = Eigen::Map<const Vec3>(d->site_xpos + 3 * s);
  X_WorldSite.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * s);
  return X_WorldBase.inverse() * X_WorldSite;
}

int WarningCount(const mjData* d) {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d->warning[i].number;
  return n;
}

std::vector<int> ArmQposAddresses(const mjModel* m, const RobotSpec& spec) {
  std::vector<int> adr;
  for (const auto& j : spec.joints) adr.push_back(m->jnt_qposadr[IdOrThrow(m, mjOBJ_JOINT, j)]);
  return adr;
}

}  // namespace teletwin::test
