#include "core/geometry/closest_point.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace teletwin {

namespace {

// below this a direction is undefined and a fixed one is chosen (query on a centre, axis, or
// exactly at a point where every direction is equally close)
constexpr double kDegenerate_m = 1e-12;

double SignOrPlus(double x) { return x < 0 ? -1.0 : 1.0; }

}  // namespace

SurfacePoint ClosestPointSphere(const Vec3& p, double r) {
  SurfacePoint out;
  const double d = p.norm();
  const Vec3 dir = d > kDegenerate_m ? Vec3(p / d) : Vec3::UnitZ();
  out.p_World_m = r * dir;
  out.n_World = dir;
  out.signed_distance_m = d - r;
  return out;
}

SurfacePoint ClosestPointCapsule(const Vec3& p, double r, double h) {
  // closest point of the axis segment, then the sphere of radius r around it
  const Vec3 s(0, 0, std::clamp(p.z(), -h, h));
  const Vec3 v = p - s;
  const double d = v.norm();
  Vec3 dir;
  if (d > kDegenerate_m) {
    dir = v / d;
  } else {
    dir = Vec3::UnitX();  // on the axis: any radial direction is closest
  }
  SurfacePoint out;
  out.p_World_m = s + r * dir;
  out.n_World = dir;
  out.signed_distance_m = d - r;
  return out;
}

SurfacePoint ClosestPointCylinder(const Vec3& p, double r, double h) {
  const double rho = std::hypot(p.x(), p.y());
  const Vec3 u = rho > kDegenerate_m ? Vec3(p.x() / rho, p.y() / rho, 0) : Vec3::UnitX();
  const double az = std::abs(p.z());
  SurfacePoint out;
  if (rho > r || az > h) {
    // outside: the solid is a disk times an interval, so project each factor separately
    const Vec3 q = std::min(rho, r) * u + Vec3(0, 0, std::clamp(p.z(), -h, h));
    const Vec3 v = p - q;
    out.p_World_m = q;
    out.signed_distance_m = v.norm();
    out.n_World = v / out.signed_distance_m;
    return out;
  }
  // inside: the nearer of the side wall and the cap
  const double d_side = r - rho;
  const double d_cap = h - az;
  if (d_side <= d_cap) {
    out.p_World_m = r * u + Vec3(0, 0, p.z());
    out.n_World = u;
    out.signed_distance_m = -d_side;
  } else {
    const double sz = SignOrPlus(p.z());
    out.p_World_m = Vec3(p.x(), p.y(), sz * h);
    out.n_World = Vec3(0, 0, sz);
    out.signed_distance_m = -d_cap;
  }
  return out;
}

SurfacePoint ClosestPointBox(const Vec3& p, const Vec3& e) {
  SurfacePoint out;
  const bool outside = (p.array().abs() > e.array()).any();
  if (outside) {
    const Vec3 q = p.cwiseMax(-e).cwiseMin(e);
    const Vec3 v = p - q;
    out.p_World_m = q;
    out.signed_distance_m = v.norm();
    out.n_World = v / out.signed_distance_m;
    return out;
  }
  // inside: push out through the nearest face
  int axis = 0;
  double depth = e[0] - std::abs(p[0]);
  for (int i = 1; i < 3; ++i) {
    const double di = e[i] - std::abs(p[i]);
    if (di < depth) {
      depth = di;
      axis = i;
    }
  }
  const double s = SignOrPlus(p[axis]);
  out.p_World_m = p;
  out.p_World_m[axis] = s * e[axis];
  out.n_World = Vec3::Zero();
  out.n_World[axis] = s;
  out.signed_distance_m = -depth;
  return out;
}

SurfacePoint ClosestPoint(const Primitive& prim, const Vec3& p_World_m) {
  const Vec3 p = prim.X_World_Prim.inverse(Eigen::Isometry) * p_World_m;
  SurfacePoint local;
  switch (prim.type) {
    case PrimitiveType::kSphere:
      local = ClosestPointSphere(p, prim.size_m[0]);
      break;
    case PrimitiveType::kCapsule:
      local = ClosestPointCapsule(p, prim.size_m[0], prim.size_m[1]);
      break;
    case PrimitiveType::kCylinder:
      local = ClosestPointCylinder(p, prim.size_m[0], prim.size_m[1]);
      break;
    case PrimitiveType::kBox:
      local = ClosestPointBox(p, prim.size_m);
      break;
  }
  SurfacePoint out;
  out.p_World_m = prim.X_World_Prim * local.p_World_m;
  out.n_World = prim.X_World_Prim.linear() * local.n_World;
  out.signed_distance_m = local.signed_distance_m;
  return out;
}

SetClosestPoint ClosestPoint(std::span<const Primitive> prims, const Vec3& p_World_m) {
  SetClosestPoint best;
  for (size_t i = 0; i < prims.size(); ++i) {
    const SurfacePoint sp = ClosestPoint(prims[i], p_World_m);
    if (best.primitive < 0 || sp.signed_distance_m < best.point.signed_distance_m) {
      best.point = sp;
      best.primitive = static_cast<int>(i);
      best.link = prims[i].link;
    }
  }
  return best;
}

bool ContainsPoint(const Primitive& prim, const Vec3& p_World_m) {
  const Vec3 p = prim.X_World_Prim.inverse(Eigen::Isometry) * p_World_m;
  const double r = prim.size_m[0];
  const double h = prim.size_m[1];
  switch (prim.type) {
    case PrimitiveType::kSphere:
      return p.norm() <= r;
    case PrimitiveType::kCapsule:
      return (p - Vec3(0, 0, std::clamp(p.z(), -h, h))).norm() <= r;
    case PrimitiveType::kCylinder:
      return std::hypot(p.x(), p.y()) <= r && std::abs(p.z()) <= h;
    case PrimitiveType::kBox:
      return (p.array().abs() <= prim.size_m.array()).all();
  }
  return false;
}

void ValidatePrimitives(std::span<const Primitive> prims) {
  // rotation must be orthonormal to this tolerance (MuJoCo's xmat is orthonormal to ~1e-12)
  constexpr double kOrthonormalTol = 1e-6;
  for (size_t i = 0; i < prims.size(); ++i) {
    const Primitive& g = prims[i];
    const std::string where = "primitive " + std::to_string(i) + " (link " +
                              std::to_string(g.link) + ")";
    const int needed = g.type == PrimitiveType::kSphere ? 1 : g.type == PrimitiveType::kBox ? 3 : 2;
    for (int k = 0; k < needed; ++k) {
      if (!(g.size_m[k] > 0) || !std::isfinite(g.size_m[k]))
        throw std::invalid_argument(where + ": size_m[" + std::to_string(k) + "] = " +
                                    std::to_string(g.size_m[k]) + " must be finite and > 0");
    }
    const Mat3 R = g.X_World_Prim.linear();
    if ((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff() > kOrthonormalTol)
      throw std::invalid_argument(where + ": rotation of X_World_Prim is not orthonormal");
    if (g.link < 0)
      throw std::invalid_argument(where + ": link index " + std::to_string(g.link) +
                                  " must be >= 0");
  }
}

}  // namespace teletwin
