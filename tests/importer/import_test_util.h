#pragma once
// Shared helpers of the importer tests: a fresh output folder per test, importing, and reading
// poses and mesh bounds back from the model MuJoCo loaded.

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/types.h"
#include "importer/urdf_importer.h"
#include "twin/mujoco_model.h"

namespace teletwin::importer::test {

namespace fs = std::filesystem;

// the tolerances for an imported arm: flange position 0.1 mm, flange axes 0.01 deg, at
// 200 seeded configurations
constexpr double kFlangePosTol_m = 1e-4;
constexpr double kFlangeAxisTol_deg = 0.01;
constexpr int kConfigurations = 200;
// numbers pass through "%.12g" (URDF) and "%.10g" (MJCF) text: agreement to ~1e-9 relative
constexpr double kTextTol = 1e-8;

// a fresh, empty folder under the build tree for one test's outputs; the running test's own name
// is part of the path, so tests that ctest runs in parallel processes never share a folder
inline fs::path OutDir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "no_test";
  for (char& c : test)
    if (c == '/') c = '_';
  const fs::path dir = fs::path(TELETWIN_TEST_BINARY_DIR) / "importer_out" / test / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// the source-tree path of a file under models/urdf or tests/data
inline std::string ArmUrdf(const std::string& robot) {
  return (fs::path(TELETWIN_TEST_DATA_DIR).parent_path().parent_path() / "models" / "urdf" / (robot + ".urdf")).string();
}
inline std::string DataFile(const std::string& rel) { return (fs::path(TELETWIN_TEST_DATA_DIR) / rel).string(); }

inline void WriteText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// imports a URDF into dir/robots/NAME.xml
inline ImportResult Import(const std::string& urdf, const fs::path& dir, const std::string& name,
                           CollisionMode collision = CollisionMode::kHull) {
  ImportOptions options;
  options.urdf_path = urdf;
  options.out_path = (dir / "robots" / (name + ".xml")).string();
  options.collision = collision;
  return ImportUrdf(options);
}

// pose of a named site after mj_kinematics
inline Pose SitePose(const mjModel* m, const mjData* d, const std::string& site) {
  const int id = mj_name2id(m, mjOBJ_SITE, site.c_str());
  EXPECT_GE(id, 0) << "no site " << site;
  Pose X = Pose::Identity();
  if (id < 0) return X;
  X.translation() = Vec3(d->site_xpos[3 * id], d->site_xpos[3 * id + 1], d->site_xpos[3 * id + 2]);
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * id);
  return X;
}

// world-frame bounds {min, max} of the mesh of a mesh geom, from MuJoCo's own vertex array
// (MuJoCo 2.2 re-centres meshes on their inertial frame and moves the geom frame to match)
inline std::array<Vec3, 2> GeomMeshWorldBounds(const mjModel* m, const mjData* d, int geom) {
  const int mesh = m->geom_dataid[geom];
  const Vec3 p(d->geom_xpos[3 * geom], d->geom_xpos[3 * geom + 1], d->geom_xpos[3 * geom + 2]);
  const Mat3 R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * geom);
  Vec3 lo = Vec3::Constant(1e30), hi = Vec3::Constant(-1e30);
  for (int v = m->mesh_vertadr[mesh]; v < m->mesh_vertadr[mesh] + m->mesh_vertnum[mesh]; ++v) {
    const Vec3 w = p + R * Vec3(m->mesh_vert[3 * v], m->mesh_vert[3 * v + 1], m->mesh_vert[3 * v + 2]);
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  return {lo, hi};
}

}  // namespace teletwin::importer::test
