#include "core/kinematic_chain.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace teletwin {
namespace {

constexpr double kUnitAxisTolerance = 1e-9;

// the rigid motion of a rotation by angle about the line through p with unit direction w
Pose ScrewRotation(const Vec3& w, const Vec3& p, double angle_rad) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(angle_rad, w).toRotationMatrix();
  X.translation() = p - X.linear() * p;
  return X;
}

RevoluteAxis Axis(const Vec3& w, const Vec3& p_mm) { return {w, p_mm * 1e-3}; }

}  // namespace

Jacobian6X KinematicChain::Jacobian(const VecX& q_rad) const {
  Jacobian6X J(6, Dof());
  JacobianInto(q_rad, J);
  return J;
}

void KinematicChain::CheckSize(const VecX& q_rad) const {
  if (q_rad.size() != Dof()) {
    throw std::invalid_argument("kinematic chain: expected " + std::to_string(Dof()) +
                                " joint angles, got " + std::to_string(q_rad.size()));
  }
}

PoeChain::PoeChain(std::vector<RevoluteAxis> axes, const Pose& X_BaseFlange_zero)
    : axes_(std::move(axes)), X_BaseFlange_zero_(X_BaseFlange_zero) {
  for (size_t i = 0; i < axes_.size(); ++i) {
    const double norm = axes_[i].w_Base.norm();
    if (std::abs(norm - 1.0) > kUnitAxisTolerance) {
      throw std::invalid_argument("PoeChain: axis of joint " + std::to_string(i + 1) +
                                  " has length " + std::to_string(norm) + ", expected 1");
    }
  }
}

Pose PoeChain::Fk(const VecX& q_rad) const {
  CheckSize(q_rad);
  Pose X = Pose::Identity();
  for (int i = 0; i < Dof(); ++i) X = X * ScrewRotation(axes_[i].w_Base, axes_[i].p_Base_m, q_rad[i]);
  return X * X_BaseFlange_zero_;
}

void PoeChain::JacobianInto(const VecX& q_rad, Jacobian6X& J) const {
  CheckSize(q_rad);
  J.resize(6, Dof());
  // the flange origin, then each axis moved by the joints before it
  const Vec3 p_flange = Fk(q_rad).translation();
  Pose X = Pose::Identity();
  for (int i = 0; i < Dof(); ++i) {
    const Vec3 w = X.linear() * axes_[i].w_Base;
    const Vec3 p = X * axes_[i].p_Base_m;
    J.col(i).head<3>() = w.cross(p_flange - p);
    J.col(i).tail<3>() = w;
    X = X * ScrewRotation(axes_[i].w_Base, axes_[i].p_Base_m, q_rad[i]);
  }
}

DhChain::DhChain(std::vector<DhParameters> rows, const Pose& X_Base0, const Pose& X_nFlange)
    : rows_(std::move(rows)), X_Base0_(X_Base0), X_nFlange_(X_nFlange) {}

Pose DhChain::LinkTransform(const DhParameters& row, double theta_rad) {
  const double th = theta_rad + row.theta_offset_rad;
  const double ct = std::cos(th), st = std::sin(th);
  const double ca = std::cos(row.alpha_rad), sa = std::sin(row.alpha_rad);
  Pose A = Pose::Identity();
  A.linear() << ct, -st * ca, st * sa,
                st, ct * ca, -ct * sa,
                0.0, sa, ca;
  A.translation() << row.a_m * ct, row.a_m * st, row.d_m;
  return A;
}

Pose DhChain::Fk(const VecX& q_rad) const {
  CheckSize(q_rad);
  Pose X = X_Base0_;
  for (int i = 0; i < Dof(); ++i) X = X * LinkTransform(rows_[i], q_rad[i]);
  return X * X_nFlange_;
}

void DhChain::JacobianInto(const VecX& q_rad, Jacobian6X& J) const {
  CheckSize(q_rad);
  J.resize(6, Dof());
  // joint i turns about z of DH frame i-1 through that frame's origin
  const Vec3 p_flange = Fk(q_rad).translation();
  Pose X = X_Base0_;
  for (int i = 0; i < Dof(); ++i) {
    const Vec3 z = X.linear().col(2);
    J.col(i).head<3>() = z.cross(p_flange - X.translation());
    J.col(i).tail<3>() = z;
    X = X * LinkTransform(rows_[i], q_rad[i]);
  }
}

PoeChain Rv2aChain() {
  // docs/MODELS.md: axes and points at all joints zero (mm); seed 000 Table 3.4 sign convention
  const Vec3 y = Vec3::UnitY(), z = Vec3::UnitZ();
  std::vector<RevoluteAxis> axes = {
      Axis(z, {0, 0, 0}),      Axis(y, {100, 0, 350}), Axis(y, {100, 0, 600}),
      Axis(z, {-30, 0, 850}),  Axis(y, {-30, 0, 850}), Axis(z, {-30, 0, 850})};
  Pose M = Pose::Identity();
  M.translation() = Vec3(-30, 0, 922) * 1e-3;  // 72 mm wrist-to-flange: the RV-2AJ's, an estimate
  return PoeChain(std::move(axes), M);
}

DhChain Ur5Chain() {
  // UR's published standard DH for the UR5 (CB series), theta offsets zero
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha_deg[6] = {90, 0, 0, 90, -90, 0};
  std::vector<DhParameters> rows;
  for (int i = 0; i < 6; ++i) rows.push_back({d[i], a[i], DegToRad(alpha_deg[i]), 0.0});
  return DhChain(std::move(rows));
}

PoeChain Kr6Chain() {
  // KUKA's base frame, A1 and the roll axes A4, A6 turn the negative way about z and x
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  std::vector<RevoluteAxis> axes = {
      Axis(-z, {0, 0, 0}),    Axis(y, {25, 0, 400}), Axis(y, {480, 0, 400}),
      Axis(-x, {0, 0, 435}),  Axis(y, {900, 0, 435}), Axis(-x, {0, 0, 435})};
  Pose M = Pose::Identity();
  M.linear() = Eigen::AngleAxisd(DegToRad(90.0), y).toRotationMatrix();
  M.translation() = Vec3(980, 0, 435) * 1e-3;
  return PoeChain(std::move(axes), M);
}

}  // namespace teletwin
