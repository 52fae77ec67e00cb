// An imported arm stands in for a built-in one: models/urdf/ur5.urdf imported into the build tree,
// a copy of the seed 003 task (a) scene including it, and scenarios/vr_pick_place_a.yaml run with
// `scene:` overridden to that copy. The task must succeed as it does with the hand-written UR5.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "import_test_util.h"
#include "scenario/scenario.h"
#include "scenario/trial.h"
#include "twin/robot_view.h"

namespace teletwin::importer::test {
namespace {

// the two models differ by the text rounding of their numbers (~1e-10) and by the arm's capsules,
// which are cylinders and spheres in the URDF and touch nothing in this task; measured, the two
// runs agree to ~1e-10 in every metric. 0.1 s is a few 8 ms control cycles of slack on top.
constexpr double kTaskTimeTol_s = 0.1;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// runs task (a), with the scene overridden when given; maker = the model's teletwin_maker
TrialResult RunTaskA(const std::string& scene, std::string& maker) {
  std::vector<std::string> overrides;
  if (!scene.empty()) overrides.push_back("scene=" + scene);
  Trial trial(LoadScenario("scenarios/vr_pick_place_a.yaml", overrides));
  maker = CustomText(trial.Model(), "teletwin_maker");
  return trial.Run();
}

TEST(StandIn, ImportedUr5DoesSeed003TaskAAsTheHandWrittenOne) {
  const fs::path dir = OutDir("stand_in");
  const ImportResult r = Import(ArmUrdf("ur5"), dir, "ur5");
  EXPECT_EQ(r.gripper_joint, "finger_left");
  EXPECT_EQ(r.gripper_followers, std::vector<std::string>{"finger_right"});
  EXPECT_EQ(r.tcp_link, "tcp");

  // the task scene with its include pointing to the imported robot
  std::string scene = ReadText("models/scenes/ur5_pick_place_a.xml");
  const std::string include = "<include file=\"../robots/ur5.xml\"/>";
  const size_t at = scene.find(include);
  ASSERT_NE(at, std::string::npos) << "the task scene no longer includes ../robots/ur5.xml";
  // MuJoCo 2.2 resolves an include relative to the including file's folder, absolute paths too
  const fs::path scene_path = dir / "scenes" / "ur5_pick_place_a_imported.xml";
  const std::string rel = fs::relative(r.model_path, scene_path.parent_path()).generic_string();
  scene.replace(at, include.size(), "<include file=\"" + rel + "\"/>");
  WriteText(scene_path, scene);

  std::string maker_imported, maker_builtin;
  const TrialResult imported = RunTaskA(scene_path.string(), maker_imported);
  const TrialResult builtin = RunTaskA("", maker_builtin);
  // the trials ran the models they were meant to
  EXPECT_EQ(maker_imported, "imported from ur5.urdf");
  EXPECT_EQ(maker_builtin, "Universal Robots UR5");
  const double t_imported = imported.metrics.at("task.task_time_s");
  const double t_builtin = builtin.metrics.at("task.task_time_s");
  std::printf("seed 003 task (a): task time %.3f s with the imported UR5, %.3f s with the hand-written one\n",
              t_imported, t_builtin);
  RecordProperty("task_time_imported_s", std::to_string(t_imported));
  RecordProperty("task_time_builtin_s", std::to_string(t_builtin));
  EXPECT_TRUE(builtin.success) << builtin.failure;
  EXPECT_TRUE(imported.success) << imported.failure;
  EXPECT_EQ(imported.metrics.at("task.success"), 1.0);
  EXPECT_EQ(imported.metrics.at("robot.safety_stops"), 0.0);
  EXPECT_EQ(imported.metrics.at("robot.commands_refused"), 0.0);
  EXPECT_NEAR(t_imported, t_builtin, kTaskTimeTol_s);
  for (const char* metric : {"task.grasps", "task.final_xy_error_m", "teleop.tracking_rms_m"})
    std::printf("  %s: %.6g imported, %.6g hand-written\n", metric, imported.metrics.at(metric), builtin.metrics.at(metric));
}

}  // namespace
}  // namespace teletwin::importer::test
