// `teletwin import`: a URDF and its meshes -> a MuJoCo 2.2 robot model, meshes and scene.

#include <iostream>

#include "args.h"
#include "command.h"
#include "importer/urdf_importer.h"

namespace teletwin::app {
namespace {

int RunImport(const std::vector<std::string>& argv) {
  const Args args(argv, {"--out", "--collision", "--scene", "--gripper", "--tcp"}, {}, {"--package-path"});
  if (args.Positional().size() != 1)
    throw UsageError("expected exactly one URDF file, got " + std::to_string(args.Positional().size()));
  importer::ImportOptions options;
  options.urdf_path = args.Positional()[0];
  const auto out = args.Value("--out");
  if (!out) throw UsageError("--out MODEL.xml is required");
  options.out_path = *out;
  options.package_paths = args.All("--package-path");
  options.scene_path = args.ValueOr("--scene", "");
  options.gripper_joint = args.ValueOr("--gripper", "");
  options.tcp_link = args.ValueOr("--tcp", "");
  const std::string collision = args.ValueOr("--collision", "hull");
  if (collision == "hull") options.collision = importer::CollisionMode::kHull;
  else if (collision == "primitives") options.collision = importer::CollisionMode::kPrimitives;
  else throw UsageError("--collision must be 'hull' or 'primitives', got '" + collision + "'");

  const importer::ImportResult r = importer::ImportUrdf(options);
  for (const auto& w : r.warnings) std::cerr << "teletwin import: warning: " << w << "\n";
  std::cout << "robot  " << r.robot_name << ": " << r.model_path << "\n"
            << "scene  " << r.scene_path << "\n"
            << "meshes " << r.mesh_files.size() << " written\n"
            << "joints";
  for (const auto& j : r.arm_joints) std::cout << " " << j;
  std::cout << "\nflange at link '" << r.tool_link << "'";
  if (!r.tcp_link.empty()) std::cout << ", tcp at link '" << r.tcp_link << "'";
  if (!r.gripper_joint.empty()) {
    std::cout << "\ngripper joint " << r.gripper_joint;
    for (const auto& f : r.gripper_followers) std::cout << " (+ mimic " << f << ")";
    std::cout << ", open " << r.gripper_open_m << " m";
  }
  std::cout << "; both files load in MuJoCo\n";
  return 0;
}

const CommandRegistrar kImport({"import", "convert a URDF and its meshes into a MuJoCo model",
                                "teletwin import ROBOT.urdf --out models/robots/NAME.xml "
                                "[--package-path DIR ...] [--collision hull|primitives] [--scene FILE] "
                                "[--gripper JOINT] [--tcp LINK]",
                                RunImport});

}  // namespace
}  // namespace teletwin::app
