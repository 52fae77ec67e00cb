#include "scenario/real_robot_end.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace teletwin {
namespace {

std::string BodyName(const mjModel* m, int b) {
  const char* n = mj_id2name(m, mjOBJ_BODY, b);
  return n ? n : "body " + std::to_string(b);
}
}  // namespace

CollisionGuard::CollisionGuard(RobotPort* inner, const mjModel* m, const mjData* d, const Arm* arm, EventLog* events,
                               double penetration_m)
    : inner_(inner), m_(m), d_(d), arm_(arm), events_(events), view_(m), scratch_(MakeData(m)), penetration_m_(penetration_m) {
  robot_body_.assign(static_cast<size_t>(m->nbody), false);
  fixed_body_.assign(static_cast<size_t>(m->nbody), false);
  for (int b : view_.Bodies())
    if (b != view_.BaseBody()) robot_body_[static_cast<size_t>(b)] = true;
  // fixed: not the arm's, and no joint between it and the world (obstacles, table, walls)
  for (int b = 0; b < m->nbody; ++b) {
    if (view_.OwnsBody(b)) continue;
    bool moves = false;
    for (int a = b; a > 0; a = m->body_parentid[a]) moves = moves || m->body_jntnum[a] > 0;
    fixed_body_[static_cast<size_t>(b)] = !moves;
  }
}

std::string CollisionGuard::ContactAt(const VecX& q) {
  mjData* s = scratch_.get();
  mju_copy(s->qpos, d_->qpos, m_->nq);
  view_.WriteJoints(s, q);
  mj_fwdPosition(m_, s);
  for (int i = 0; i < s->ncon; ++i) {
    const mjContact& c = s->contact[i];
    if (c.dist > -penetration_m_) continue;
    int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
    bool r1 = robot_body_[static_cast<size_t>(b1)], r2 = robot_body_[static_cast<size_t>(b2)];
    bool hit = (r1 && (r2 || fixed_body_[static_cast<size_t>(b2)])) || (r2 && fixed_body_[static_cast<size_t>(b1)]);
    if (hit) return BodyName(m_, b1) + " - " + BodyName(m_, b2);
  }
  return "";
}

PortStatus CollisionGuard::Send(double now_s, const RobotCommand& command) {
  std::optional<VecX> q;
  if (const auto* j = std::get_if<JointMove>(&command)) q = j->q_rad;
  else if (const auto* j = std::get_if<JointServo>(&command)) q = j->q_rad;
  else if (const auto* l = std::get_if<LinearMove>(&command); l && arm_ && arm_->kinematics)
    q = arm_->kinematics->Nearest(FlangeTarget(*l), inner_->State().q_rad);
  if (q && q->size() == view_.Dof() && q->allFinite()) {
    std::string contact = ContactAt(*q);
    if (!contact.empty()) {
      ++refused_;
      if (events_) events_->Add(now_s, "command_refused", "guard", std::string(CommandName(command)) + ": the arm would touch " + contact);
      return PortStatus::kRefusedInvalid;
    }
  }
  PortStatus st = inner_->Send(now_s, command);
  if (const auto* g = std::get_if<GripperMove>(&command); g && st == PortStatus::kOk) gripper_target_ = g->opening_m;
  return st;
}

MirrorProcess::MirrorProcess(const RobotPort* port, const CollisionGuard* guard, const mjModel* m, MirrorMode mode)
    : port_(port), guard_(guard), mode_(mode), view_(m) {}

PluginStatus MirrorProcess::Update(TickContext& ctx) {
  const JointState& s = port_->State();
  if (!s.valid || s.q_rad.size() != view_.Dof()) return PluginStatus::kContinue;
  // the state is sampled once per robot cycle: between samples the arm moves on at the measured
  // speed (as it does), so contacts in the scene see a smooth motion, not a jump every cycle
  const double ahead_s = std::clamp(ctx.time_s - s.stamp_s, 0.0, 0.05);
  q_ = s.q_rad + s.qd_rad * ahead_s;
  if (mode_ == MirrorMode::kKinematic) view_.WriteJoints(ctx.d, q_);
  view_.WriteServoTargets(ctx.d, q_);
  // the fingers follow what the real gripper was told (it closes on an object as the real one
  // does), else its measured opening
  if (view_.HasGripper()) {
    auto target = guard_ ? guard_->GripperTarget() : std::nullopt;
    view_.WriteGripperTarget(ctx.d, target ? *target : s.gripper_m);
  }
  const JointLimits& lim = port_->Info().limits;
  for (int i = 0; i < view_.Dof(); ++i) {
    if (mode_ == MirrorMode::kKinematic) ctx.d->qvel[view_.DofAdr()[static_cast<size_t>(i)]] = s.qd_rad[i];
    max_speed_ratio_ = std::max(max_speed_ratio_, std::abs(s.qd_rad[i]) / lim.max_speed_rad_s[i]);
  }
  return PluginStatus::kContinue;
}

RealRobotEnd::RealRobotEnd(std::unique_ptr<RobotPort> driver, const mjModel* m, mjData* d, EventLog* events,
                           double guard_penetration_m, MirrorMode mirror,
                           std::function<std::map<std::string, std::string>()> files,
                           std::function<void(std::map<std::string, double>&)> metrics, bool replaying)
    : driver_(std::move(driver)), files_(std::move(files)), metrics_(std::move(metrics)), replaying_(replaying) {
  guard_ = std::make_unique<CollisionGuard>(driver_.get(), m, d, FindArm(driver_->Info().id), events, guard_penetration_m);
  mirror_ = std::make_unique<MirrorProcess>(driver_.get(), guard_.get(), m, mirror);
}

void RealRobotEnd::ReportMetrics(std::map<std::string, double>& metrics) const {
  if (metrics_) metrics_(metrics);
  metrics["robot.guard_refused"] = static_cast<double>(guard_->Refused());
  // as driver twin reports it: the measured joint speeds against their limits
  metrics["robot.max_speed_ratio"] = mirror_->MaxSpeedRatio();
}

}  // namespace teletwin
