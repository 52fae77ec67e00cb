#include "importer/mesh_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/atomic_file.h"

namespace teletwin::importer {
namespace {

// MuJoCo 2.2 refuses STL files with more faces than this (user_mesh.cc)
constexpr size_t kMaxStlFaces = 200000;
// the largest mesh file LoadMeshFile reads (checked before assimp allocates for it)
constexpr uintmax_t kMaxMeshFileBytes = 64u << 20;

// reads the COLLADA <up_axis> from the file text; assimp 5.2 does not report it in the metadata
std::string ColladaUpAxis(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(65536, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  std::smatch m;
  if (std::regex_search(head, m, std::regex(R"(<up_axis>\s*([XYZ])_UP\s*</up_axis>)"))) return m[1].str();
  return "Y";  // the COLLADA 1.4 default
}

// appends the triangles of node and its children, with the accumulated node transform
void Collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& X_parent, TriMesh& out) {
  const aiMatrix4x4 X = X_parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    const uint32_t base = static_cast<uint32_t>(out.vertices_m.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = X * mesh->mVertices[v];
      out.vertices_m.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.faces.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) Collect(scene, node->mChildren[c], X, out);
}

// the folder is created; the file is written atomically (core/atomic_file.h)
void AtomicWrite(const std::string& path, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  WriteFileAtomically(path, bytes);
}

}  // namespace

TriMesh LoadMeshFile(const std::string& path, const Vec3& scale, MeshFileInfo* info) {
  // refused before assimp allocates for it (a 125 MB mesh took 5 GB and 100 s)
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw std::runtime_error("mesh '" + path + "' is not a regular file");
    const auto bytes = fs::file_size(path, ec);
    if (!ec && bytes > kMaxMeshFileBytes)
      throw std::runtime_error("mesh '" + path + "' has " + std::to_string(bytes) + " bytes; teletwin imports meshes of at most " +
                               std::to_string(kMaxMeshFileBytes) + " bytes (MuJoCo takes at most " + std::to_string(kMaxStlFaces) +
                               " faces per mesh: decimate it first)");
  }
  Assimp::Importer importer;
  // the up axis is applied below as a rotation to z-up; assimp would rotate to its own y-up
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // drop points and lines so that only triangles remain
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw std::runtime_error("cannot read mesh '" + path + "': " + importer.GetErrorString());

  MeshFileInfo file_info;
  aiString format;
  if (scene->mMetaData && scene->mMetaData->Get("SourceAsset_Format", format))
    file_info.format = format.C_Str();
  const bool collada = file_info.format.find("Collada") != std::string::npos;

  // unit: assimp 5.2's COLLADA reader multiplies the root node by <unit meter> itself (checked:
  // the root transform of a centimetre file is diag(0.01)); other formats report their unit
  // through the "UnitScaleFactor" metadata (FBX: file units per centimetre) and are scaled here
  double extra_scale = 1.0;
  if (collada) {
    file_info.unit_to_m = scene->mRootNode->mTransformation.a1 != 0.0f
                              ? std::hypot(scene->mRootNode->mTransformation.a1,
                                           scene->mRootNode->mTransformation.b1,
                                           scene->mRootNode->mTransformation.c1)
                              : 1.0;
  } else if (scene->mMetaData) {
    double unit_cm = 0.0;
    float unit_cm_f = 0.0f;
    if (scene->mMetaData->Get("UnitScaleFactor", unit_cm)) {
      extra_scale = unit_cm * 0.01;
    } else if (scene->mMetaData->Get("UnitScaleFactor", unit_cm_f)) {
      extra_scale = unit_cm_f * 0.01;
    }
    if (!(extra_scale > 0.0) || !std::isfinite(extra_scale)) extra_scale = 1.0;
    file_info.unit_to_m = extra_scale;
  }

  TriMesh mesh;
  Collect(scene, scene->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.faces.empty()) throw std::runtime_error("mesh '" + path + "' holds no triangles");

  // up axis: rotate the file's up axis onto +z (Y_UP: +90 deg about x; X_UP: -90 deg about y)
  Mat3 R_ZupFile = Mat3::Identity();
  if (collada) {
    file_info.up_axis = ColladaUpAxis(path);
    if (file_info.up_axis == "Y") R_ZupFile << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    if (file_info.up_axis == "X") R_ZupFile = Mat3(Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitY()));
  }
  for (Vec3& v : mesh.vertices_m) v = (R_ZupFile * v * extra_scale).cwiseProduct(scale);
  for (size_t i = 0; i < mesh.vertices_m.size(); ++i)
    if (!mesh.vertices_m[i].allFinite())
      throw std::runtime_error("mesh '" + path + "': vertex " + std::to_string(i) + " is not finite (NaN or infinity)");
  // a mirroring scale flips the winding; restore outward normals
  if (scale.x() * scale.y() * scale.z() < 0.0)
    for (auto& f : mesh.faces) std::swap(f[1], f[2]);
  if (info) *info = file_info;
  return mesh;
}

void WriteBinaryStl(const TriMesh& mesh, const std::string& path) {
  if (mesh.faces.size() > kMaxStlFaces)
    throw std::runtime_error("mesh for '" + path + "' has " + std::to_string(mesh.faces.size()) +
                             " faces, more than MuJoCo's STL limit " + std::to_string(kMaxStlFaces));
  std::string bytes(80, '\0');
  const std::string header = "teletwin import: binary STL, metres";
  std::memcpy(bytes.data(), header.data(), header.size());
  const uint32_t n = static_cast<uint32_t>(mesh.faces.size());
  bytes.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : mesh.faces) {
    const Vec3& a = mesh.vertices_m[f[0]];
    const Vec3& b = mesh.vertices_m[f[1]];
    const Vec3& c = mesh.vertices_m[f[2]];
    Vec3 normal = (b - a).cross(c - a);
    if (normal.norm() > 0.0) normal.normalize();
    float rec[12];
    for (int k = 0; k < 3; ++k) {
      rec[k] = static_cast<float>(normal[k]);
      rec[3 + k] = static_cast<float>(a[k]);
      rec[6 + k] = static_cast<float>(b[k]);
      rec[9 + k] = static_cast<float>(c[k]);
    }
    bytes.append(reinterpret_cast<const char*>(rec), sizeof(rec));
    bytes.append(2, '\0');
  }
  AtomicWrite(path, bytes);
}

void WriteObj(const TriMesh& mesh, const std::string& path) {
  std::string text = "# teletwin import: metres\n";
  char line[128];
  for (const Vec3& v : mesh.vertices_m) {
    std::snprintf(line, sizeof(line), "v %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
    text += line;
  }
  for (const auto& f : mesh.faces) {
    std::snprintf(line, sizeof(line), "f %u %u %u\n", f[0] + 1, f[1] + 1, f[2] + 1);
    text += line;
  }
  AtomicWrite(path, text);
}

std::array<Vec3, 2> Bounds(const TriMesh& mesh) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const Vec3& v : mesh.vertices_m) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

FittedPrimitive FitPrimitive(const TriMesh& mesh) {
  const size_t n = mesh.vertices_m.size();
  // principal axes of the vertex cloud
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& v : mesh.vertices_m) centroid += v;
  centroid /= static_cast<double>(n);
  Mat3 cov = Mat3::Zero();
  for (const Vec3& v : mesh.vertices_m) cov += (v - centroid) * (v - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
  Mat3 axes = eig.eigenvectors();  // columns ascending by variance; the last is the long axis
  axes.col(0) = axes.col(1).cross(axes.col(2));  // right-handed

  // oriented bounding box in the PCA frame
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const Vec3& v : mesh.vertices_m) {
    const Vec3 p = axes.transpose() * (v - centroid);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  FittedPrimitive box;
  box.kind = FittedPrimitive::Kind::kBox;
  box.half_extents_m = (0.5 * (hi - lo)).cwiseMax(1e-6);
  box.X_MeshPrim.linear() = axes;
  box.X_MeshPrim.translation() = centroid + axes * (0.5 * (hi + lo));
  box.volume_m3 = 8.0 * box.half_extents_m.prod();

  // capsule along the long axis through the box centre: radius covers every vertex radially,
  // the segment ends are the tightest that keep every vertex inside a cap
  const Vec3 c = box.X_MeshPrim.translation();
  const Vec3 e = axes.col(2);
  double r = 0.0;
  for (const Vec3& v : mesh.vertices_m) {
    const Vec3 d = v - c;
    r = std::max(r, (d - d.dot(e) * e).norm());
  }
  r = std::max(r, 1e-6);
  double t_hi = -std::numeric_limits<double>::infinity();
  double t_lo = std::numeric_limits<double>::infinity();
  for (const Vec3& v : mesh.vertices_m) {
    const Vec3 d = v - c;
    const double t = d.dot(e);
    const double rho = (d - t * e).norm();
    const double cap = std::sqrt(std::max(0.0, r * r - rho * rho));
    t_hi = std::max(t_hi, t - cap);
    t_lo = std::min(t_lo, t + cap);
  }
  FittedPrimitive capsule;
  const double half_len = std::max(0.0, 0.5 * (t_hi - t_lo));
  const double t_mid = 0.5 * (t_hi + t_lo);
  capsule.X_MeshPrim.linear() = axes;  // local z = long axis
  capsule.X_MeshPrim.translation() = c + t_mid * e;
  if (half_len < 1e-9) {
    // every vertex fits in one sphere of radius r around the centre (t_hi <= t_lo)
    capsule.kind = FittedPrimitive::Kind::kSphere;
    capsule.half_extents_m = Vec3(r, 0, 0);
    capsule.volume_m3 = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  } else {
    capsule.kind = FittedPrimitive::Kind::kCapsule;
    capsule.half_extents_m = Vec3(r, half_len, 0);
    capsule.volume_m3 = std::numbers::pi * r * r * 2.0 * half_len + 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  return capsule.volume_m3 < box.volume_m3 ? capsule : box;
}

}  // namespace teletwin::importer
