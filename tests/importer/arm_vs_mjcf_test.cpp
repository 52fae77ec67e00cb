// The project's URDF of each arm (models/urdf/<id>.urdf), imported, against the hand-written MJCF
// twin models/robots/<id>.xml (the reference, docs/MODELS.md): flange pose relative to body `base`
// at 200 seeded random configurations, masses per body and in total, centres of mass and inertia
// tensors, joint ranges, speed and acceleration limits, home, servos and the gripper.
//
// Joint angles: MuJoCo turns a hinge by qpos - qpos0 from the body's frame as written, and `ref`
// sets qpos0. The hand-written models and the importer both write each body rotated by its home
// angle and set ref = home, so the body frame at qpos = q is the maker's frame turned by q in
// both: the same qpos is the same joint angle. The test checks this premise too (the zero
// configuration, and qpos0 = the home of docs/MODELS.md, in both models).

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/random.h"
#include "import_test_util.h"
#include "twin/robot_view.h"

namespace teletwin::importer::test {
namespace {

// the MJCF rounds the inertia of link6 + gripper body to 2-3 digits; the URDF copies those digits
constexpr double kInertiaTol = 1e-8;

struct ArmCase {
  std::string id;
  std::vector<double> home_deg;  // docs/MODELS.md, "Home pose and ref"
};

std::vector<ArmCase> Cases() {
  return {{"rv2a", {0, 0, 90, 0, 90, 0}}, {"ur5", {0, -90, 90, -90, -90, 0}}, {"kr6", {0, -90, 90, 0, 90, 0}}};
}

std::string SourceFile(const std::string& rel) {
  return (fs::path(TELETWIN_TEST_DATA_DIR).parent_path().parent_path() / rel).string();
}

// pose of the flange site relative to body `base`
Pose FlangeInBase(const mjModel* m, const mjData* d) {
  const int base = mj_name2id(m, mjOBJ_BODY, "base");
  Pose X_WB = Pose::Identity();
  X_WB.translation() = Eigen::Map<const Vec3>(d->xpos + 3 * base);
  X_WB.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * base);
  return X_WB.inverse() * SitePose(m, d, "flange");
}

// mass of a body and all its descendants
double SubtreeMass(const mjModel* m, int root) {
  double mass = 0;
  for (int b = 0; b < m->nbody; ++b)
    for (int p = b; p > 0; p = m->body_parentid[p])
      if (p == root) {
        mass += m->body_mass[b];
        break;
      }
  return mass;
}

Mat3 BodyInertia(const mjModel* m, int b) {
  const double* q = m->body_iquat + 4 * b;
  const Mat3 R = Quat(q[0], q[1], q[2], q[3]).toRotationMatrix();
  return R * Vec3(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]).asDiagonal() *
         R.transpose();
}

class ArmVsMjcf : public ::testing::TestWithParam<ArmCase> {
 protected:
  void SetUp() override {
    const ArmCase& arm = GetParam();
    result_ = Import(ArmUrdf(arm.id), OutDir("vs_mjcf_" + arm.id), arm.id);
    imported_ = LoadModel(result_.model_path);
    reference_ = LoadModel(SourceFile("models/robots/" + arm.id + ".xml"));
  }
  ImportResult result_;
  ModelPtr imported_, reference_;
};

TEST_P(ArmVsMjcf, FlangeMatchesTheHandWrittenModelAtRandomConfigurations) {
  const ArmCase& arm = GetParam();
  const mjModel* mi = imported_.get();
  const mjModel* mr = reference_.get();
  const RobotView vi(mi), vr(mr);
  ASSERT_EQ(vi.Info().joint_names, vr.Info().joint_names);
  ASSERT_EQ(mi->nq, mr->nq);
  DataPtr di = MakeData(mi), dr = MakeData(mr);

  // the premise: qpos0 is the documented home in both, and qpos = 0 is the maker's zero in both
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(mr->qpos0[vr.QposAdr()[i]], DegToRad(arm.home_deg[i]), 1e-7) << vr.Info().joint_names[i];
    EXPECT_NEAR(mi->qpos0[vi.QposAdr()[i]], DegToRad(arm.home_deg[i]), 1e-7) << vi.Info().joint_names[i];
  }

  Rng rng(20261214, "importer_vs_mjcf_" + arm.id);
  double worst_pos = 0, worst_ang = 0;
  for (int n = -2; n < kConfigurations; ++n) {
    // n = -2: all zero (the maker's zero), n = -1: home (qpos0), then random inside the ranges
    VecX q(6);
    for (int i = 0; i < 6; ++i) {
      const double lo = vr.Info().limits.lower_rad[i], hi = vr.Info().limits.upper_rad[i];
      q[i] = n == -2 ? std::clamp(0.0, lo, hi) : n == -1 ? mr->qpos0[vr.QposAdr()[i]] : rng.Uniform(lo, hi);
    }
    mj_resetData(mi, di.get());
    mj_resetData(mr, dr.get());
    vi.WriteJoints(di.get(), q);
    vr.WriteJoints(dr.get(), q);
    mj_kinematics(mi, di.get());
    mj_kinematics(mr, dr.get());
    const Pose Xi = FlangeInBase(mi, di.get()), Xr = FlangeInBase(mr, dr.get());
    const double pos_err = (Xi.translation() - Xr.translation()).norm();
    double ang_err = 0;  // per flange axis
    for (int k = 0; k < 3; ++k)
      ang_err = std::max(ang_err, RadToDeg(std::acos(std::clamp(Xi.linear().col(k).dot(Xr.linear().col(k)), -1.0, 1.0))));
    worst_pos = std::max(worst_pos, pos_err);
    worst_ang = std::max(worst_ang, ang_err);
    ASSERT_LT(pos_err, kFlangePosTol_m) << arm.id << " configuration " << n << " q=" << q.transpose();
    ASSERT_LT(ang_err, kFlangeAxisTol_deg) << arm.id << " configuration " << n << " q=" << q.transpose();
    // the tcp too (it carries the gripper's pose in the tasks)
    const Pose Ti = vi.TcpInBase(di.get()), Tr = vr.TcpInBase(dr.get());
    ASSERT_LT((Ti.translation() - Tr.translation()).norm(), kFlangePosTol_m) << arm.id << " tcp, configuration " << n;
  }
  RecordProperty("worst_flange_pos_err_m", std::to_string(worst_pos));
  RecordProperty("worst_flange_axis_err_deg", std::to_string(worst_ang));
  std::printf("%s vs hand-written MJCF: worst flange error over %d configurations: %.3g m, %.3g deg\n",
              arm.id.c_str(), kConfigurations, worst_pos, worst_ang);
}

TEST_P(ArmVsMjcf, MassesInertiaLimitsServosAndGripperMatchTheHandWrittenModel) {
  const mjModel* mi = imported_.get();
  const mjModel* mr = reference_.get();
  const RobotView vi(mi), vr(mr);
  // per body: every body of the hand-written arm exists in the import with the same inertial
  ASSERT_EQ(mi->nbody, mr->nbody);
  for (int br = 1; br < mr->nbody; ++br) {
    const char* name = mj_id2name(mr, mjOBJ_BODY, br);
    const int bi = mj_name2id(mi, mjOBJ_BODY, name);
    ASSERT_GE(bi, 0) << "body " << name;
    EXPECT_NEAR(mi->body_mass[bi], mr->body_mass[br], kTextTol) << name;
    EXPECT_LT((Eigen::Map<const Vec3>(mi->body_ipos + 3 * bi) - Eigen::Map<const Vec3>(mr->body_ipos + 3 * br)).norm(), kTextTol)
        << name;
    EXPECT_LT((BodyInertia(mi, bi) - BodyInertia(mr, br)).norm(), kInertiaTol) << name;
  }
  const int base_i = mj_name2id(mi, mjOBJ_BODY, "base"), base_r = mj_name2id(mr, mjOBJ_BODY, "base");
  const double total_i = SubtreeMass(mi, base_i);
  const double total_r = SubtreeMass(mr, base_r);
  EXPECT_NEAR(total_i, total_r, kTextTol);
  std::printf("%s: total mass %.4f kg imported, %.4f kg hand-written\n", GetParam().id.c_str(), total_i, total_r);

  // limits: ranges, speed and acceleration limits (the metadata the twin enforces)
  const auto& li = vi.Info().limits;
  const auto& lr = vr.Info().limits;
  for (int i = 0; i < 6; ++i) {
    const std::string& jn = vr.Info().joint_names[i];
    EXPECT_NEAR(li.lower_rad[i], lr.lower_rad[i], 1e-9) << jn;
    EXPECT_NEAR(li.upper_rad[i], lr.upper_rad[i], 1e-9) << jn;
    EXPECT_NEAR(li.max_speed_rad_s[i], lr.max_speed_rad_s[i], 1e-9) << jn;
    EXPECT_NEAR(li.max_accel_rad_s2[i], lr.max_accel_rad_s2[i], 1e-9) << jn;
    const int ji = vi.JointIds()[i], jr = vr.JointIds()[i];
    EXPECT_NEAR(mi->dof_damping[mi->jnt_dofadr[ji]], mr->dof_damping[mr->jnt_dofadr[jr]], kTextTol) << jn;
    EXPECT_NEAR(mi->dof_armature[mi->jnt_dofadr[ji]], mr->dof_armature[mr->jnt_dofadr[jr]], kTextTol) << jn;
    EXPECT_NEAR(mi->dof_frictionloss[mi->jnt_dofadr[ji]], mr->dof_frictionloss[mr->jnt_dofadr[jr]], kTextTol) << jn;
    const int ai = mj_name2id(mi, mjOBJ_ACTUATOR, jn.c_str()), ar = mj_name2id(mr, mjOBJ_ACTUATOR, jn.c_str());
    EXPECT_NEAR(mi->actuator_gainprm[mjNGAIN * ai], mr->actuator_gainprm[mjNGAIN * ar], 1e-6) << jn;
    EXPECT_NEAR(mi->actuator_forcerange[2 * ai + 1], mr->actuator_forcerange[2 * ar + 1], kTextTol) << jn;
    EXPECT_NEAR(mi->actuator_ctrlrange[2 * ai], mr->actuator_ctrlrange[2 * ar], 1e-6) << jn;
  }
  // the gripper: actuator `gripper` on the mean finger position, same travel, gain and force
  ASSERT_TRUE(vi.HasGripper());
  EXPECT_NEAR(vi.Info().gripper_open_m, vr.Info().gripper_open_m, 1e-12);
  const int gi = mj_name2id(mi, mjOBJ_ACTUATOR, "gripper"), gr = mj_name2id(mr, mjOBJ_ACTUATOR, "gripper");
  ASSERT_GE(gi, 0);
  EXPECT_EQ(gi, 6);  // after the arm servos, as in the hand-written models
  EXPECT_EQ(mi->actuator_trntype[gi], mjTRN_TENDON);
  EXPECT_NEAR(mi->actuator_gainprm[mjNGAIN * gi], mr->actuator_gainprm[mjNGAIN * gr], 1e-9);
  EXPECT_NEAR(mi->actuator_forcerange[2 * gi + 1], mr->actuator_forcerange[2 * gr + 1], 1e-9);
  EXPECT_NEAR(mi->actuator_ctrlrange[2 * gi + 1], mr->actuator_ctrlrange[2 * gr + 1], 1e-12);
  // the pads: the same contact settings on geoms of the same name
  for (const char* pad : {"finger_left_pad", "finger_right_pad"}) {
    const int pi = mj_name2id(mi, mjOBJ_GEOM, pad), pr = mj_name2id(mr, mjOBJ_GEOM, pad);
    ASSERT_GE(pi, 0) << pad;
    EXPECT_EQ(mi->geom_condim[pi], mr->geom_condim[pr]) << pad;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(mi->geom_friction[3 * pi + k], mr->geom_friction[3 * pr + k], 1e-12) << pad;
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(mi->geom_solref[mjNREF * pi + k], mr->geom_solref[mjNREF * pr + k], 1e-12) << pad;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(mi->geom_solimp[mjNIMP * pi + k], mr->geom_solimp[mjNIMP * pr + k], 1e-12) << pad;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(mi->geom_size[3 * pi + k], mr->geom_size[3 * pr + k], 1e-12) << pad;
  }
  // the option the grasps depend on
  EXPECT_EQ(mi->opt.cone, mr->opt.cone);
  EXPECT_EQ(mi->opt.impratio, mr->opt.impratio);
  EXPECT_EQ(mi->opt.timestep, mr->opt.timestep);
}

INSTANTIATE_TEST_SUITE_P(Arms, ArmVsMjcf, ::testing::ValuesIn(Cases()), [](const auto& info) { return info.param.id; });

}  // namespace
}  // namespace teletwin::importer::test
