#pragma once
// Mesh files in, MuJoCo 2.2 mesh files out. Reading goes through assimp (COLLADA, STL binary and
// ASCII, OBJ, PLY, FBX, ... anything assimp reads); the file's own unit and up axis are applied so
// that the returned vertices are in metres in a z-up frame, as URDF expects. Writing produces
// binary STL (MuJoCo 2.2 refuses ASCII STL and COLLADA), or OBJ above STL's face limit.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"

namespace teletwin::importer {

// A triangle mesh: vertices in metres in the frame of the URDF <visual>/<collision> origin.
struct TriMesh {
  std::vector<Vec3> vertices_m;                  // positions (nvert x 3), m
  std::vector<std::array<uint32_t, 3>> faces;    // vertex indices (nface x 3), counter-clockwise
};

// How a mesh file was interpreted, for the import report.
struct MeshFileInfo {
  std::string format;          // assimp's importer name, e.g. "Collada Importer"
  double unit_to_m = 1.0;      // the file's unit in metres (COLLADA <unit meter>, FBX UnitScaleFactor)
  std::string up_axis = "Z";   // the file's up axis ("X", "Y" or "Z"; non-COLLADA files count as Z)
};

// Reads every triangle of a mesh file, node transforms baked in, converted to metres and z-up,
// then multiplied per axis by scale (the URDF <mesh scale>). Throws std::runtime_error naming the
// file when assimp cannot read it or it holds no triangles.
TriMesh LoadMeshFile(const std::string& path, const Vec3& scale, MeshFileInfo* info = nullptr);

// Writes a binary STL (float32 coordinates, facet normals from the winding), atomically.
void WriteBinaryStl(const TriMesh& mesh, const std::string& path);

// Writes a Wavefront OBJ (v/f records only), atomically.
void WriteObj(const TriMesh& mesh, const std::string& path);

// Axis-aligned bounds of the vertices: {min, max}, m.
std::array<Vec3, 2> Bounds(const TriMesh& mesh);

// A primitive fitted to mesh vertices by principal component analysis.
struct FittedPrimitive {
  enum class Kind { kBox, kCapsule, kSphere } kind = Kind::kBox;
  Pose X_MeshPrim = Pose::Identity();  // pose of the primitive in the mesh frame (capsule along z)
  Vec3 half_extents_m = Vec3::Zero();  // box: half sizes; capsule: (radius, half length, 0); sphere: (radius, 0, 0)
  double volume_m3 = 0.0;              // volume of the primitive
};

// Fits both an oriented bounding box (PCA axes) and a bounding capsule along the principal axis
// and returns the one with the smaller volume; every vertex lies inside the result.
FittedPrimitive FitPrimitive(const TriMesh& mesh);

}  // namespace teletwin::importer
