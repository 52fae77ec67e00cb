// Meshes in several formats and units: generated files with known geometry (ASCII STL in mm,
// COLLADA in cm with Z_UP and Y_UP) and real files from assimp-testmodels, checked through the
// vertices MuJoCo itself loaded; and collision primitives fitted by PCA.

#include <gtest/gtest.h>

#include <cstring>
#include <numbers>
#include <sstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "import_test_util.h"
#include "importer/mesh_io.h"

namespace teletwin::importer::test {
namespace {

// MuJoCo keeps mesh vertices as float32: ~1e-7 relative at 1 m
constexpr double kFloatTol_m = 2e-6;
const fs::path kAssimpModels = "/usr/share/assimp/models";

// the 8 corners and 12 outward triangles of the box [0, size]
struct Box {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> f;
};
Box MakeBox(const Vec3& size) {
  Box b;
  for (int i = 0; i < 8; ++i) b.v.emplace_back(i & 1 ? size.x() : 0, i & 2 ? size.y() : 0, i & 4 ? size.z() : 0);
  b.f = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
         {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return b;
}

std::string AsciiStl(const Box& b) {
  std::ostringstream s;
  s << "solid cube\n";
  for (const auto& f : b.f) {
    const Vec3 n = (b.v[f[1]] - b.v[f[0]]).cross(b.v[f[2]] - b.v[f[0]]).normalized();
    s << " facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n  outer loop\n";
    for (int k : f) s << "   vertex " << b.v[k].x() << " " << b.v[k].y() << " " << b.v[k].z() << "\n";
    s << "  endloop\n endfacet\n";
  }
  s << "endsolid cube\n";
  return s.str();
}

std::string Collada(const Box& b, double unit_m, const std::string& up) {
  std::ostringstream pos, idx;
  for (const auto& v : b.v) pos << v.x() << " " << v.y() << " " << v.z() << " ";
  for (const auto& f : b.f) idx << f[0] << " " << f[1] << " " << f[2] << " ";
  std::ostringstream s;
  s << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="u" meter=")" << unit_m << R"("/><up_axis>)" << up << R"(_UP</up_axis></asset>
  <library_geometries><geometry id="box" name="box"><mesh>
    <source id="box-pos"><float_array id="box-pos-array" count="24">)" << pos.str() << R"(</float_array>
      <technique_common><accessor source="#box-pos-array" count="8" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="box-vtx"><input semantic="POSITION" source="#box-pos"/></vertices>
    <triangles count="12"><input semantic="VERTEX" source="#box-vtx" offset="0"/><p>)" << idx.str() << R"(</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="n" name="n">
    <instance_geometry url="#box"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  return s.str();
}

// a fixed-base URDF whose root link holds one visual mesh per entry
struct MeshRef {
  std::string file;
  std::string scale = "1 1 1";
  std::string xyz = "0 0 0";
  std::string rpy = "0 0 0";
};
std::string MeshUrdf(const std::vector<MeshRef>& meshes, bool as_collision = false) {
  std::ostringstream s;
  s << "<robot name=\"meshes\">\n  <link name=\"base_link\">\n";
  for (const auto& r : meshes) {
    const char* tag = as_collision ? "collision" : "visual";
    s << "    <" << tag << "><origin xyz=\"" << r.xyz << "\" rpy=\"" << r.rpy << "\"/><geometry><mesh filename=\""
      << r.file << "\" scale=\"" << r.scale << "\"/></geometry></" << tag << ">\n";
  }
  s << "  </link>\n</robot>\n";
  return s.str();
}

// imports the URDF and returns the world bounds of each mesh geom of body `base`, in order
std::vector<std::array<Vec3, 2>> ImportedBounds(const fs::path& dir, const std::string& urdf_text) {
  WriteText(dir / "in.urdf", urdf_text);
  const ImportResult r = Import((dir / "in.urdf").string(), dir, "meshes");
  ModelPtr m = LoadModel(r.model_path);
  DataPtr d = MakeData(m.get());
  mj_kinematics(m.get(), d.get());
  std::vector<std::array<Vec3, 2>> out;
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_type[g] == mjGEOM_MESH) out.push_back(GeomMeshWorldBounds(m.get(), d.get(), g));
  return out;
}

void ExpectBounds(const std::array<Vec3, 2>& got, const Vec3& lo, const Vec3& hi, double tol,
                  const std::string& what) {
  EXPECT_LT((got[0] - lo).cwiseAbs().maxCoeff(), tol) << what << " min " << got[0].transpose() << " expected " << lo.transpose();
  EXPECT_LT((got[1] - hi).cwiseAbs().maxCoeff(), tol) << what << " max " << got[1].transpose() << " expected " << hi.transpose();
}

TEST(MeshImport, AsciiStlInMillimetresWithUrdfScale) {
  const fs::path dir = OutDir("mesh_ascii_stl");
  WriteText(dir / "cube_mm.stl", AsciiStl(MakeBox(Vec3(10, 10, 10))));
  const auto b = ImportedBounds(dir, MeshUrdf({{(dir / "cube_mm.stl").string(), "0.001 0.001 0.001", "0.1 0.2 0.3"}}));
  ASSERT_EQ(b.size(), 1u);
  ExpectBounds(b[0], Vec3(0.1, 0.2, 0.3), Vec3(0.11, 0.21, 0.31), kFloatTol_m, "10 mm cube");
  // the written file is binary STL (MuJoCo refuses ASCII): 80 + 4 + 50 bytes per face
  EXPECT_EQ(fs::file_size(dir / "robots/meshes/meshes/meshes_mesh0_cube_mm.stl"), 84u + 12u * 50u);
}

TEST(MeshImport, ColladaUnitAndUpAxis) {
  const fs::path dir = OutDir("mesh_collada");
  const Box box = MakeBox(Vec3(10, 20, 30));  // file units
  WriteText(dir / "cm_zup.dae", Collada(box, 0.01, "Z"));
  WriteText(dir / "cm_yup.dae", Collada(box, 0.01, "Y"));
  WriteText(dir / "mm_zup.dae", Collada(box, 0.001, "Z"));
  WriteText(dir / "m_xup.dae", Collada(box, 1.0, "X"));
  const auto b = ImportedBounds(dir, MeshUrdf({{(dir / "cm_zup.dae").string()},
                                               {(dir / "cm_yup.dae").string()},
                                               {(dir / "mm_zup.dae").string(), "2 2 2"},
                                               {(dir / "m_xup.dae").string()}}));
  ASSERT_EQ(b.size(), 4u);
  // Z_UP in cm: the file's axes are the robot's, times 0.01
  ExpectBounds(b[0], Vec3(0, 0, 0), Vec3(0.1, 0.2, 0.3), kFloatTol_m, "cm Z_UP");
  // Y_UP: file +y is up -> robot +z, file +z -> robot -y (a +90 deg turn about x)
  ExpectBounds(b[1], Vec3(0, -0.3, 0), Vec3(0.1, 0, 0.2), kFloatTol_m, "cm Y_UP");
  // unit and URDF scale compose
  ExpectBounds(b[2], Vec3(0, 0, 0), Vec3(0.02, 0.04, 0.06), kFloatTol_m, "mm Z_UP scale 2");
  // X_UP: file +x is up -> robot +z, file +z -> robot -x (-90 deg about y)
  ExpectBounds(b[3], Vec3(-30, 0, 0), Vec3(0, 20, 10), 1e-5, "m X_UP");
}

// bounds of a file as assimp reads it by default (unit applied, converted to assimp's y-up)
std::array<Vec3, 2> AssimpDefaultBounds(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  EXPECT_TRUE(scene) << importer.GetErrorString();
  Vec3 lo = Vec3::Constant(1e30), hi = Vec3::Constant(-1e30);
  std::function<void(const aiNode*, aiMatrix4x4)> walk = [&](const aiNode* n, aiMatrix4x4 X) {
    X = X * n->mTransformation;
    for (unsigned i = 0; i < n->mNumMeshes; ++i) {
      const aiMesh* mesh = scene->mMeshes[n->mMeshes[i]];
      for (unsigned f = 0; f < mesh->mNumFaces; ++f)
        for (unsigned k = 0; k < mesh->mFaces[f].mNumIndices; ++k) {
          if (mesh->mFaces[f].mNumIndices != 3) continue;
          const aiVector3D p = X * mesh->mVertices[mesh->mFaces[f].mIndices[k]];
          lo = lo.cwiseMin(Vec3(p.x, p.y, p.z));
          hi = hi.cwiseMax(Vec3(p.x, p.y, p.z));
        }
    }
    for (unsigned c = 0; c < n->mNumChildren; ++c) walk(n->mChildren[c], X);
  };
  if (scene) walk(scene->mRootNode, aiMatrix4x4());
  return {lo, hi};
}

// bounds of a binary STL read byte by byte (independent of assimp)
std::array<Vec3, 2> RawBinaryStlBounds(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  Vec3 lo = Vec3::Constant(1e30), hi = Vec3::Constant(-1e30);
  for (uint32_t f = 0; f < n; ++f)
    for (int k = 0; k < 3; ++k) {
      float p[3];
      std::memcpy(p, bytes.data() + 84 + 50 * f + 12 + 12 * k, 12);
      lo = lo.cwiseMin(Vec3(p[0], p[1], p[2]));
      hi = hi.cwiseMax(Vec3(p[0], p[1], p[2]));
    }
  return {lo, hi};
}

TEST(MeshImport, RealFilesFromAssimpTestModels) {
  const fs::path dir = OutDir("mesh_real");
  const std::string duck = (kAssimpModels / "Collada/duck.dae").string();      // cm, Y_UP
  const std::string regr = (kAssimpModels / "Collada/regr01.dae").string();    // cm, Z_UP
  const std::string max_stl = (kAssimpModels / "STL/3DSMaxExport.STL").string();  // binary
  const std::string spider_ascii = (kAssimpModels / "STL/Spider_ascii.stl").string();
  const std::string spider_bin = (kAssimpModels / "STL/Spider_binary.stl").string();
  const std::string box_obj = (kAssimpModels / "OBJ/box.obj").string();
  for (const auto& f : {duck, regr, max_stl, spider_ascii, spider_bin, box_obj})
    ASSERT_TRUE(fs::exists(f)) << f << " (package assimp-testmodels)";
  const auto b = ImportedBounds(dir, MeshUrdf({{duck},
                                               {regr},
                                               {max_stl, "0.001 0.001 0.001"},
                                               {spider_ascii, "0.01 0.01 0.01"},
                                               {box_obj, "0.1 0.2 0.3"},
                                               {box_obj, "0.1 0.2 0.3", "0 0 1", "0 0 1.5707963267948966"}}));
  ASSERT_EQ(b.size(), 6u);
  // COLLADA: assimp's default import applies <unit> and turns the file into y-up; our z-up
  // result is that turned by +90 deg about x: (x, y, z)_yup -> (x, -z, y)
  for (int i = 0; i < 2; ++i) {
    const auto a = AssimpDefaultBounds(i == 0 ? duck : regr);
    const Vec3 lo(a[0].x(), -a[1].z(), a[0].y()), hi(a[1].x(), -a[0].z(), a[1].y());
    const double tol = 1e-6 * std::max(1.0, (hi - lo).norm());
    ExpectBounds(b[i], lo, hi, tol, i == 0 ? "duck.dae (cm, Y_UP)" : "regr01.dae (cm, Z_UP)");
  }
  // the duck is 0.01 m per file unit: about 1.6 m long in the file's ~160 units
  EXPECT_GT((b[0][1] - b[0][0]).maxCoeff(), 1.0);
  EXPECT_LT((b[0][1] - b[0][0]).maxCoeff(), 3.0);
  // the duck stands up: its height (file y) becomes z
  const auto duck_default = AssimpDefaultBounds(duck);
  EXPECT_NEAR(b[0][1].z() - b[0][0].z(), duck_default[1].y() - duck_default[0].y(), 1e-5);
  // binary STL: the raw coordinates times the URDF scale
  const auto raw = RawBinaryStlBounds(max_stl);
  ExpectBounds(b[2], 0.001 * raw[0], 0.001 * raw[1], kFloatTol_m, "3DSMaxExport.STL");
  // ASCII STL: the same spider as the binary file, parsed here without assimp
  const auto spider = RawBinaryStlBounds(spider_bin);
  ExpectBounds(b[3], 0.01 * spider[0], 0.01 * spider[1], 1e-5, "Spider_ascii.stl");
  // OBJ unit cube centred at 0, scaled per axis, then turned 90 deg about z and lifted 1 m
  ExpectBounds(b[4], Vec3(-0.05, -0.1, -0.15), Vec3(0.05, 0.1, 0.15), kFloatTol_m, "box.obj");
  ExpectBounds(b[5], Vec3(-0.1, -0.05, 0.85), Vec3(0.1, 0.05, 1.15), kFloatTol_m, "box.obj turned");
}

// true when the world point p lies inside collision geom g (with a small tolerance)
bool InsideGeom(const mjModel* m, const mjData* d, int g, const Vec3& p_World, double tol) {
  const Vec3 c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
  const Mat3 R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * g);
  const Vec3 p = R.transpose() * (p_World - c);
  const double* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX: return (p.cwiseAbs() - Vec3(s[0], s[1], s[2])).maxCoeff() < tol;
    case mjGEOM_SPHERE: return p.norm() < s[0] + tol;
    case mjGEOM_CAPSULE: {
      const Vec3 q(0, 0, std::clamp(p.z(), -s[1], s[1]));
      return (p - q).norm() < s[0] + tol;
    }
    default: return false;
  }
}

TEST(MeshImport, CollisionPrimitivesContainTheMeshAndFitAnalyticShapes) {
  const fs::path dir = OutDir("mesh_primitives");
  // analytic shapes: a 10x20x30 mm box and a cylinder r = 20 mm, length 200 mm along x
  WriteText(dir / "box.stl", AsciiStl(MakeBox(Vec3(10, 20, 30))));
  {
    std::ostringstream s;
    s << "solid cyl\n";
    constexpr int kSides = 64;
    auto ring = [](int i, double x) {
      const double a = 2 * std::numbers::pi * i / kSides;
      return Vec3(x, 0.02 * std::cos(a), 0.02 * std::sin(a));
    };
    auto tri = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
      s << " facet normal 0 0 0\n  outer loop\n";
      for (const Vec3& v : {a, b, c}) s << "   vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
      s << "  endloop\n endfacet\n";
    };
    for (int i = 0; i < kSides; ++i) {
      const Vec3 a0 = ring(i, -0.1), a1 = ring(i + 1, -0.1), b0 = ring(i, 0.1), b1 = ring(i + 1, 0.1);
      tri(a0, b0, a1);
      tri(a1, b0, b1);
      tri(Vec3(-0.1, 0, 0), a0, a1);
      tri(Vec3(0.1, 0, 0), b1, b0);
    }
    s << "endsolid cyl\n";
    WriteText(dir / "cyl.stl", s.str());
  }
  const std::string duck = (kAssimpModels / "Collada/duck.dae").string();
  const std::vector<MeshRef> refs = {{(dir / "box.stl").string(), "0.001 0.001 0.001", "0.5 0 0"},
                                     {(dir / "cyl.stl").string(), "1 1 1", "0 0.5 0", "0.3 0.2 0.1"},
                                     {duck, "0.2 0.2 0.2", "0 0 0.5", "0 0 0.7"}};
  // reference: the same meshes imported as meshes (their vertices as MuJoCo holds them)
  WriteText(dir / "hull.urdf", MeshUrdf(refs, true));
  const ImportResult hull = Import((dir / "hull.urdf").string(), dir / "hull", "hull");
  WriteText(dir / "prim.urdf", MeshUrdf(refs, true));
  const ImportResult prim = Import((dir / "prim.urdf").string(), dir / "prim", "prim", CollisionMode::kPrimitives);
  ModelPtr mh = LoadModel(hull.model_path), mp = LoadModel(prim.model_path);
  DataPtr dh = MakeData(mh.get()), dp = MakeData(mp.get());
  mj_kinematics(mh.get(), dh.get());
  mj_kinematics(mp.get(), dp.get());
  ASSERT_EQ(mh->ngeom, 3);
  ASSERT_EQ(mp->ngeom, 3);
  EXPECT_EQ(mp->nmesh, 0);  // nothing left as a mesh
  for (int g = 0; g < 3; ++g) {
    ASSERT_EQ(mh->geom_type[g], mjGEOM_MESH);
    const int mesh = mh->geom_dataid[g];
    const Vec3 c(dh->geom_xpos[3 * g], dh->geom_xpos[3 * g + 1], dh->geom_xpos[3 * g + 2]);
    const Mat3 R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(dh->geom_xmat + 9 * g);
    int outside = 0;
    for (int v = mh->mesh_vertadr[mesh]; v < mh->mesh_vertadr[mesh] + mh->mesh_vertnum[mesh]; ++v) {
      const Vec3 w = c + R * Vec3(mh->mesh_vert[3 * v], mh->mesh_vert[3 * v + 1], mh->mesh_vert[3 * v + 2]);
      if (!InsideGeom(mp.get(), dp.get(), g, w, kFloatTol_m)) ++outside;
    }
    EXPECT_EQ(outside, 0) << "geom " << g << " leaves vertices outside";
  }
  // the box mesh gives exactly its box, the cylinder a capsule of its radius and length
  EXPECT_EQ(mp->geom_type[0], mjGEOM_BOX);
  std::array<double, 3> half = {mp->geom_size[0], mp->geom_size[1], mp->geom_size[2]};
  std::sort(half.begin(), half.end());
  EXPECT_NEAR(half[0], 0.005, kFloatTol_m);
  EXPECT_NEAR(half[1], 0.010, kFloatTol_m);
  EXPECT_NEAR(half[2], 0.015, kFloatTol_m);
  EXPECT_NEAR((Vec3(dp->geom_xpos[0], dp->geom_xpos[1], dp->geom_xpos[2]) - Vec3(0.505, 0.01, 0.015)).norm(), 0, kFloatTol_m);
  EXPECT_EQ(mp->geom_type[1], mjGEOM_CAPSULE);
  EXPECT_NEAR(mp->geom_size[3], 0.02, 1e-6);
  EXPECT_NEAR(mp->geom_size[4], 0.1, 1e-6);
  // the capsule axis is the cylinder's axis (x of the turned visual frame)
  const Mat3 R_vis = (Eigen::AngleAxisd(0.1, Vec3::UnitZ()) * Eigen::AngleAxisd(0.2, Vec3::UnitY()) *
                      Eigen::AngleAxisd(0.3, Vec3::UnitX())).toRotationMatrix();
  const Vec3 z_capsule(dp->geom_xmat[9 + 2], dp->geom_xmat[9 + 5], dp->geom_xmat[9 + 8]);
  EXPECT_NEAR(std::abs(z_capsule.dot(R_vis.col(0))), 1.0, 1e-9);
}

}  // namespace
}  // namespace teletwin::importer::test
