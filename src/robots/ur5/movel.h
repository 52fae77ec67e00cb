#pragma once
// The UR controller's movel as pure code (seed 003 sends every target "with movel command by
// URScript"): a straight line of the active TCP (set_tcp: a pose in the flange frame; identity,
// the default, is the flange itself) in Cartesian space from the current pose to the target,
// position along the line and orientation slerped on the same normalised path parameter
// s in [0, 1], as a UR controller interpolates its TCP, with a trapezoidal profile of s that keeps
//   tool speed <= v,  tool acceleration <= a,  angular speed <= w,  angular acceleration <= dw,
// sampled every control period (UR CB: 8 ms, 125 Hz). Each sample's flange pose
// X_Base_tcp(s) X_Flange_tcp^-1 is solved by the analytic IK nearest to the previous joint solution. Where a joint would exceed its speed limit (UR:
// 180 deg/s) the step of s is shortened until it does not, which slows the tool down; the sample
// reports it. No look-ahead: the slow-down happens within the cycle that would violate the limit,
// so during it the tool deceleration may exceed a (flagged as joint_speed_limited).

#include "core/types.h"
#include "robots/ur5/ur5_ik.h"

namespace teletwin::vr {

// parameters of one movel
struct MovelConfig {
  double period_s = 0.008;                 // control period (UR CB3: 8 ms) [s]
  double tool_speed_m_s = 0.25;            // v of movel (URScript default) [m/s]
  double tool_accel_m_s2 = 1.2;            // a of movel (URScript default) [m/s^2]
  double tool_angular_speed_rad_s = 1.0;   // limit of the tool's angular speed [rad/s]
  double tool_angular_accel_rad_s2 = 4.0;  // limit of the tool's angular acceleration [rad/s^2]
  double blend_radius_m = 0.0;             // r of movel: remaining path below it = blend zone [m]
  Joint6 joint_speed_limit_rad_s = Joint6::Constant(std::numbers::pi);  // 180 deg/s per joint
  UrJointRange range{};                    // joint ranges (+-360 deg)
  double stall_fraction = 1e-6;  // below this fraction of the nominal speed the move is stalled
};

// state of the move after a cycle
enum class MovelStatus {
  kIdle,                // no move started
  kMoving,              // on the line
  kBlending,            // on the line, within blend_radius_m of the end
  kArrived,             // at the target, at rest
  kStoppedUnreachable,  // the line leaves the workspace: held at the last reachable sample
  kStoppedStalled,      // no step keeps the joint speeds (a singularity or branch change): held
};

// one control cycle of the move
struct MovelSample {
  Joint6 q_rad = Joint6::Zero();              // joint command [rad]
  Joint6 qd_rad_s = Joint6::Zero();           // joint speed over the last period [rad/s]
  Pose X_Base_flange = Pose::Identity();      // commanded flange pose (FK of q) in the base frame
  Pose X_Base_tcp = Pose::Identity();         // commanded TCP pose (on the line) in the base frame
  double s = 0.0;                             // path parameter in [0, 1]
  double tool_speed_m_s = 0.0;                // |dp/dt| of the TCP over the last period [m/s]
  double time_s = 0.0;                        // time since Start() [s]
  MovelStatus status = MovelStatus::kIdle;
  bool joint_speed_limited = false;           // the step was shortened for a joint speed limit
};

// A linear move of the UR's TCP, one Step() per control period.
class Movel {
 public:
  // throws std::invalid_argument naming the field and value for a non-positive limit or period
  explicit Movel(const MovelConfig& config = {}, const UrDh& dh = {});

  // starts a move from joint configuration q_start to the TCP target X_Base_target (the pose of
  // the TCP X_Flange_tcp in the base frame; with the identity TCP, the flange); an initial path
  // speed (m/s along the new line, e.g. when blending) may be carried over; returns kMoving,
  // kArrived (already there) or kStoppedUnreachable (target not reachable from the start branch)
  MovelStatus Start(const Joint6& q_start_rad, const Pose& X_Base_target,
                    double initial_speed_m_s = 0.0, const Pose& X_Flange_tcp = Pose::Identity());

  // the tool speed v and acceleration a of the next Start (URScript movel(pose, a, v)); false
  // (limits unchanged) for a non-positive or non-finite value
  bool SetToolLimits(double speed_m_s, double accel_m_s2);

  // advances one period and returns the sample; after a stop or arrival it repeats the hold
  const MovelSample& Step();

  const MovelSample& Last() const { return sample_; }
  double PathLength_m() const { return length_m_; }
  double PathAngle_rad() const { return angle_rad_; }
  // the TCP of the running move (flange frame)
  const Pose& Tcp() const { return X_Flange_tcp_; }
  // the TCP pose of joint configuration q with this move's TCP
  Pose TcpPose(const Joint6& q_rad) const;
  const MovelConfig& Config() const { return config_; }

 private:
  Pose PoseAt(double s) const;    // the TCP on the line at s
  Pose FlangeOf(const Pose& X_Base_tcp) const;  // the flange pose putting the TCP there

  MovelConfig config_;
  UrDh dh_;
  Pose X_start_ = Pose::Identity();  // the TCP at the start
  Pose X_Flange_tcp_ = Pose::Identity(), X_Tcp_flange_ = Pose::Identity();
  bool tcp_is_flange_ = true;  // identity TCP: no products formed (bit-identical flange lines)
  Vec3 p_start_m_ = Vec3::Zero(), p_goal_m_ = Vec3::Zero();
  Quat q_start_ = Quat::Identity(), q_goal_ = Quat::Identity();
  double length_m_ = 0.0, angle_rad_ = 0.0;
  double sd_max_ = 0.0, sdd_max_ = 0.0;  // limits of ds/dt [1/s] and d2s/dt2 [1/s^2]
  double sd_ = 0.0;                      // current ds/dt [1/s]
  MovelSample sample_;
};

}  // namespace teletwin::vr
