// `teletwin import` end to end: the built CLI on a URDF, its exit code, output and files.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <sys/wait.h>

#include "import_test_util.h"

namespace teletwin::importer::test {
namespace {

struct RunResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

RunResult RunCli(const std::string& args) {
  const std::string cmd = std::string(TELETWIN_CLI) + " import " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  std::string out;
  std::array<char, 4096> buf;
  while (pipe && fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(ImportCli, ImportsAnArmWithPackagePathAndPrimitives) {
  const fs::path dir = OutDir("cli");
  // a package layout: PKG/my_arm/urdf/arm.urdf refers to package://my_arm/meshes/link.stl
  const fs::path pkg = dir / "pkg" / "my_arm";
  fs::create_directories(pkg / "meshes");
  fs::copy_file("/usr/share/assimp/models/STL/3DSMaxExport.STL", pkg / "meshes" / "link.stl");
  WriteText(pkg / "urdf" / "arm.urdf", R"(<robot name="arm">
  <link name="base_link"/>
  <link name="link1">
    <inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://my_arm/meshes/link.stl" scale="0.001 0.001 0.001"/></geometry></visual>
    <collision><geometry><mesh filename="package://my_arm/meshes/link.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
  <link name="tool0"/>
  <joint name="shoulder" type="revolute"><parent link="base_link"/><child link="link1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/></joint>
  <joint name="tool" type="fixed"><parent link="link1"/><child link="tool0"/><origin xyz="0 0 0.1"/></joint>
</robot>
)");
  const fs::path out = dir / "models" / "robots" / "my_arm.xml";
  const RunResult r = RunCli((pkg / "urdf" / "arm.urdf").string() + " --out " + out.string() +
                             " --package-path " + (dir / "pkg").string() + " --collision primitives");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("joints shoulder"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("flange at link 'tool0'"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(out));
  const fs::path scene = dir / "models" / "scenes" / "my_arm_scene.xml";
  ASSERT_TRUE(fs::exists(scene));
  ModelPtr m = LoadModel(scene.string());  // the scene finds the robot and its meshes
  EXPECT_EQ(m->nu, 1);
  EXPECT_EQ(m->nmesh, 1);  // the visual mesh; the collision one became a primitive
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "scene_floor"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, "flange"), 0);
  EXPECT_TRUE(fs::exists(out.parent_path() / "meshes" / "my_arm"));
  // no temporary files left behind (writes are atomic renames)
  for (const auto& e : fs::recursive_directory_iterator(dir / "models"))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

TEST(ImportCli, ErrorsAndUsage) {
  const fs::path dir = OutDir("cli_errors");
  RunResult r = RunCli(DataFile("urdf/no_parent.urdf") + " --out " + (dir / "x.xml").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no_parent.urdf:4"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x.xml"));
  r = RunCli(DataFile("urdf/unsupported.urdf") + " --out " + (dir / "u.xml").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: not carried over"), std::string::npos) << r.output;
  r = RunCli(DataFile("urdf/unsupported.urdf"));
  EXPECT_EQ(r.exit_code, 2);  // no --out
  r = RunCli(DataFile("urdf/unsupported.urdf") + " --out " + (dir / "v.xml").string() + " --collision cones");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("'cones'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace teletwin::importer::test
