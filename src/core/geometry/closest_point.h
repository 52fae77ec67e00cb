#pragma once
// Closest points from a point to convex primitives (sphere, capsule, cylinder, box) and to a set
// of them, with signed distance (negative inside). Primitive conventions follow MuJoCo geoms so
// the twin glue copies geom_xpos/geom_xmat/geom_size unchanged: capsule and cylinder axes are the
// local z axis, centred at the frame origin; sizes are radius / half-lengths.

#include <span>

#include "core/types.h"

namespace teletwin {

// shape of a primitive
enum class PrimitiveType { kSphere, kCapsule, kCylinder, kBox };

// one convex primitive of a link's geometry, in the world frame
struct Primitive {
  PrimitiveType type = PrimitiveType::kSphere;
  Pose X_World_Prim = Pose::Identity();  // pose of the primitive frame in world
  // sphere: (radius, -, -); capsule, cylinder: (radius, half-length along z, -);
  // box: half-extents (x, y, z); all in m, > 0
  Vec3 size_m = Vec3(0.05, 0, 0);
  int link = -1;  // index of the link (body) the primitive belongs to, 0 = base
};

// closest surface point of one primitive to a query point
struct SurfacePoint {
  Vec3 p_World_m = Vec3::Zero();       // closest point on the surface, world frame
  Vec3 n_World = Vec3::UnitZ();        // outward unit surface normal at that point, world frame
  double signed_distance_m = 0.0;      // |query - surface point|, negative when inside
};

// closest point over a set of primitives
struct SetClosestPoint {
  SurfacePoint point;     // closest surface point of the winning primitive
  int primitive = -1;     // index into the set, -1 for an empty set
  int link = -1;          // link of the winning primitive, -1 for an empty set
};

// closest surface point of a sphere of radius r centred at the origin to p (primitive frame)
SurfacePoint ClosestPointSphere(const Vec3& p_Prim_m, double radius_m);
// closest surface point of a z-axis capsule (radius r, half-length h of the segment) to p
SurfacePoint ClosestPointCapsule(const Vec3& p_Prim_m, double radius_m, double half_length_m);
// closest surface point of a z-axis cylinder (radius r, half-height h) to p
SurfacePoint ClosestPointCylinder(const Vec3& p_Prim_m, double radius_m, double half_length_m);
// closest surface point of an axis-aligned box of half-extents e centred at the origin to p
SurfacePoint ClosestPointBox(const Vec3& p_Prim_m, const Vec3& half_extents_m);

// closest surface point of a world-placed primitive to p (world frame in and out)
SurfacePoint ClosestPoint(const Primitive& prim, const Vec3& p_World_m);

// closest surface point over a set (smallest signed distance wins; ties go to the lower index)
SetClosestPoint ClosestPoint(std::span<const Primitive> prims, const Vec3& p_World_m);

// true when p (world) lies inside or on the primitive, evaluated from its implicit definition
bool ContainsPoint(const Primitive& prim, const Vec3& p_World_m);

// throws std::invalid_argument naming the primitive index and field when a size is not > 0 or
// the pose's rotation is not orthonormal
void ValidatePrimitives(std::span<const Primitive> prims);

}  // namespace teletwin
