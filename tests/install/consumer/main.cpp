// Loads an installed robot model through the installed library and prints its joint count.
#include <cstdio>

#include "scenario/registry.h"
#include "teletwin_version.h"
#include "twin/mujoco_model.h"
#include "twin/robot_view.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  teletwin::ModelPtr m = teletwin::LoadModel(argv[1]);
  teletwin::RobotView view(m.get());
  std::printf("teletwin %s: %s has %d joints\n", TELETWIN_VERSION, view.Info().id.c_str(), view.Dof());
  // the installed registry holds every module (robot driver `twin`, the seeds' plugin types)
  const teletwin::Registry& r = teletwin::Registry::Instance();
  if (!r.RobotDriver("twin") || !r.Plugin("vms") || !r.Plugin("vr_teleop")) return 3;
  std::printf("registry: %zu plugin types, %zu robot drivers\n", r.PluginTypes().size(), r.RobotDrivers().size());
  return 0;
}
