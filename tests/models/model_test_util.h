#pragma once
// Shared helpers of the robot-model tests: the three robots, their reference chains, and reading
// teletwin's metadata and frames out of a compiled MuJoCo model.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/kinematic_chain.h"
#include "core/types.h"

namespace teletwin::test {

// one robot as the tests expect it, with the figures of the task tables (deg, deg/s)
struct RobotSpec {
  std::string id;                      // file models/robots/<id>.xml
  std::vector<std::string> joints;     // arm joint names in order
  std::vector<double> lower_deg;       // joint ranges from the makers' tables
  std::vector<double> upper_deg;
  std::vector<double> max_speed_deg_s;
  std::vector<double> home_deg;        // the home pose this project chose
};

// the three arms with their tables (seed 000 Table 3.4, UR5 and KR 6 R900 sixx data sheets)
std::vector<RobotSpec> AllRobots();

// the reference chain of a robot id ("rv2a", "ur5", "kr6")
std::unique_ptr<KinematicChain> ChainFor(const std::string& id);

// path of the robot file relative to the repository root (the tests' working directory)
std::string RobotPath(const std::string& id);

// id of a named object; throws std::runtime_error naming the object if it is missing
int IdOrThrow(const mjModel* m, mjtObj type, const std::string& name);

// the text of a <custom><text>; throws if missing
std::string CustomText(const mjModel* m, const std::string& name);

// the values of a <custom><numeric>; throws if missing
std::vector<double> CustomNumeric(const mjModel* m, const std::string& name);

// X_BaseSite: pose of a site in the frame of body "base", from d's current kinematics
Pose SitePoseInBase(const mjModel* m, const mjData* d, const std::string& site);

// sum of all MuJoCo warning counters
int WarningCount(const mjData* d);

// qpos addresses of the arm joints, in order
std::vector<int> ArmQposAddresses(const mjModel* m, const RobotSpec& spec);

}  // namespace teletwin::test
