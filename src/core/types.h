#pragma once
// Common value types of teletwin's pure layer. SI units inside (m, rad, s, N); degrees only at the
// user-facing edges, converted with the helpers below.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace teletwin {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Pose = Eigen::Isometry3d;  // X_AB: pose of frame B in frame A
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Vec6 = Eigen::Matrix<double, 6, 1>;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

constexpr double DegToRad(double deg) { return deg * kDegToRad; }
constexpr double RadToDeg(double rad) { return rad * kRadToDeg; }

// wraps an angle to (-pi, pi] [rad]
inline double WrapAngle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * std::numbers::pi);  // in [-pi, pi]
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

}  // namespace teletwin
