#include "twin/mujoco_model.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace teletwin {
namespace {

TEST(LoadModel, MissingFileNamesIt) {
  try {
    LoadModel("models/robots/no_such_robot.xml");
    FAIL();
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_robot.xml"), std::string::npos) << e.what();
  }
}

TEST(LoadModel, BrokenMjcfNamesFileLineAndMujocoMessage) {
  const std::string file = test::TestRoot() + "/models/scenes/broken_scene.xml";
  try {
    LoadModel(file);
    FAIL();
  } catch (const MujocoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("broken_scene.xml:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("no_such_joint"), std::string::npos) << msg;  // MuJoCo's own words
  }
}

TEST(LoadModel, MalformedXmlNamesLine) {
  try {
    LoadModelFromString("<mujoco>\n<worldbody>\n<body>\n</worldbody>\n</mujoco>\n");
    FAIL();
  } catch (const MujocoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(".xml:"), std::string::npos) << msg;
  }
}

TEST(MujocoHandlers, EngineErrorBecomesExceptionNotExit) {
  InstallMujocoHandlers();
  EXPECT_THROW(mju_error("deliberate test error"), MujocoError);
}

TEST(MujocoVersion, Is22) { EXPECT_EQ(MujocoVersion().rfind("2.2", 0), 0u) << MujocoVersion(); }

}  // namespace
}  // namespace teletwin
