// Mesh references: package:// through ROS_PACKAGE_PATH after the explicit package paths,
// relative paths from the URDF's folder, and a bit-identical result for the same input.

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "import_test_util.h"

namespace teletwin::importer::test {
namespace {

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// restores ROS_PACKAGE_PATH when the test ends
struct ScopedEnv {
  explicit ScopedEnv(const std::string& value) {
    if (const char* old = std::getenv("ROS_PACKAGE_PATH")) old_ = old;
    setenv("ROS_PACKAGE_PATH", value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) setenv("ROS_PACKAGE_PATH", old_->c_str(), 1);
    else unsetenv("ROS_PACKAGE_PATH");
  }
  std::optional<std::string> old_;
};

const char* kUrdf = R"(<robot name="r">
  <link name="base_link">
    <visual><geometry><mesh filename="package://pkg_a/box.obj" scale="0.1 0.1 0.1"/></geometry></visual>
    <visual><geometry><mesh filename="meshes/box.obj" scale="0.2 0.2 0.2"/></geometry></visual>
  </link>
</robot>
)";

TEST(MeshResolve, RosPackagePathAndRelativePaths) {
  const fs::path dir = OutDir("resolve");
  // ROS_PACKAGE_PATH lists two workspaces; pkg_a lives in the second
  fs::create_directories(dir / "ws1");
  fs::create_directories(dir / "ws2" / "pkg_a");
  fs::copy_file("/usr/share/assimp/models/OBJ/box.obj", dir / "ws2" / "pkg_a" / "box.obj");
  fs::create_directories(dir / "robot" / "meshes");
  fs::copy_file("/usr/share/assimp/models/OBJ/box.obj", dir / "robot" / "meshes" / "box.obj");
  WriteText(dir / "robot" / "r.urdf", kUrdf);

  {
    // without a way to find pkg_a the import fails and says where it looked
    ScopedEnv env((dir / "ws1").string());
    try {
      Import((dir / "robot" / "r.urdf").string(), dir / "out0", "r");
      ADD_FAILURE() << "resolved a package that is nowhere";
    } catch (const ImportError& e) {
      EXPECT_NE(std::string(e.what()).find((dir / "ws1" / "pkg_a" / "box.obj").string()), std::string::npos) << e.what();
    }
  }
  ScopedEnv env((dir / "ws1").string() + ":" + (dir / "ws2").string());
  const ImportResult r = Import((dir / "robot" / "r.urdf").string(), dir / "out1", "r");
  ModelPtr m = LoadModel(r.model_path);
  DataPtr d = MakeData(m.get());
  mj_kinematics(m.get(), d.get());
  ASSERT_EQ(m->nmesh, 2);
  // unit cube scaled 0.1 (package) and 0.2 (relative)
  const auto a = GeomMeshWorldBounds(m.get(), d.get(), 0);
  const auto b = GeomMeshWorldBounds(m.get(), d.get(), 1);
  EXPECT_NEAR((a[1] - a[0]).maxCoeff(), 0.1, 1e-6);
  EXPECT_NEAR((b[1] - b[0]).maxCoeff(), 0.2, 1e-6);

  // same input, same output, byte for byte
  const ImportResult again = Import((dir / "robot" / "r.urdf").string(), dir / "out2", "r");
  EXPECT_EQ(ReadAll(r.model_path), ReadAll(again.model_path));
  for (size_t i = 0; i < r.mesh_files.size(); ++i)
    EXPECT_EQ(ReadAll(r.mesh_files[i]), ReadAll(again.mesh_files[i])) << r.mesh_files[i];
}

}  // namespace
}  // namespace teletwin::importer::test
