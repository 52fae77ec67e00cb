#pragma once
// shared helpers of the twin and scenario tests

#include <string>

#include "twin/mujoco_model.h"

namespace teletwin::test {

// the small data root of the tests (a two-joint test arm, its scene, defaults, scenarios)
inline std::string TestRoot() { return std::string(TELETWIN_TEST_DATA_DIR) + "/root"; }
inline std::string TestArmScene() { return TestRoot() + "/models/scenes/testarm_scene.xml"; }

}  // namespace teletwin::test
