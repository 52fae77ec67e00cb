// The three arms' URDFs (models/urdf) imported and checked against the makers' figures: flange
// pose by an independent product-of-exponentials or DH forward kinematics at 200 seeded random
// configurations, masses, limits, inertia tensors, servos, metadata, home, and a stable hold.
// (arm_vs_mjcf_test.cpp compares the same imports with the hand-written MJCF models.)

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <sstream>

#include <Eigen/Geometry>
#include <urdf_parser/urdf_parser.h>

#include "core/random.h"
#include "import_test_util.h"
#include "importer/teletwin_extension.h"

namespace teletwin::importer::test {
namespace {


// one revolute joint of a product-of-exponentials description, at the zero configuration
struct Screw {
  Vec3 axis;   // unit direction, base frame
  Vec3 point;  // a point on the axis, m
};

// X_BaseFlange = exp(S1 q1) ... exp(S6 q6) M  (Lynch & Park eq. 4.14)
Pose PoeFk(const std::vector<Screw>& screws, const Pose& M, const VecX& q) {
  Pose X = Pose::Identity();
  for (size_t i = 0; i < screws.size(); ++i) {
    Pose E = Pose::Identity();
    E.linear() = Eigen::AngleAxisd(q[static_cast<int>(i)], screws[i].axis.normalized()).toRotationMatrix();
    E.translation() = screws[i].point - E.linear() * screws[i].point;  // rotation about a line
    X = X * E;
  }
  return X * M;
}

// standard DH: X = prod Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
Pose DhFk(const std::array<double, 6>& d, const std::array<double, 6>& a,
          const std::array<double, 6>& alpha, const VecX& q) {
  Pose X = Pose::Identity();
  for (int i = 0; i < 6; ++i) {
    Pose T = Pose::Identity();
    T.rotate(Eigen::AngleAxisd(q[i], Vec3::UnitZ()));
    T.translate(Vec3(a[i], 0, d[i]));
    T.rotate(Eigen::AngleAxisd(alpha[i], Vec3::UnitX()));
    X = X * T;
  }
  return X;
}

// the maker's figures for one arm (mm, deg at the edge; converted here)
struct ArmFigures {
  std::string id;
  std::vector<std::string> joints;
  std::vector<std::array<double, 2>> range_deg;
  std::vector<double> speed_deg_s;
  std::function<Pose(const VecX&)> fk;
  std::map<std::string, double> masses_kg;  // maker's masses where given
};

std::vector<ArmFigures> Arms() {
  std::vector<ArmFigures> arms;
  {
    ArmFigures a;
    a.id = "rv2a";
    a.joints = {"J1", "J2", "J3", "J4", "J5", "J6"};
    a.range_deg = {{-160, 160}, {-45, 135}, {50, 170}, {-160, 160}, {-120, 120}, {-200, 200}};
    a.speed_deg_s = {150, 150, 180, 240, 180, 330};
    const std::vector<Screw> s = {{Vec3::UnitZ(), Vec3(0, 0, 0)},          {Vec3::UnitY(), Vec3(0.1, 0, 0.35)},
                                  {Vec3::UnitY(), Vec3(0.1, 0, 0.6)},      {Vec3::UnitZ(), Vec3(-0.03, 0, 0.85)},
                                  {Vec3::UnitY(), Vec3(-0.03, 0, 0.85)},   {Vec3::UnitZ(), Vec3(-0.03, 0, 0.85)}};
    Pose M = Pose::Identity();
    M.translation() = Vec3(-0.03, 0, 0.922);
    a.fk = [s, M](const VecX& q) { return PoeFk(s, M, q); };
    arms.push_back(a);
  }
  {
    ArmFigures a;
    a.id = "ur5";
    a.joints = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};
    a.range_deg.assign(6, {-360, 360});
    a.speed_deg_s.assign(6, 180);
    const double r = kDegToRad;
    a.fk = [r](const VecX& q) {
      return DhFk({0.089159, 0, 0, 0.10915, 0.09465, 0.0823}, {0, -0.425, -0.39225, 0, 0, 0},
                  {90 * r, 0, 0, 90 * r, -90 * r, 0}, q);
    };
    // UR's published masses; link6 carries UR's 0.1879 kg and the 0.7 kg gripper body (estimate)
    a.masses_kg = {{"link1", 3.7},  {"link2", 8.393}, {"link3", 2.275},
                   {"link4", 1.219}, {"link5", 1.219}, {"link6", 0.8879}};
    arms.push_back(a);
  }
  {
    ArmFigures a;
    a.id = "kr6";
    a.joints = {"A1", "A2", "A3", "A4", "A5", "A6"};
    a.range_deg = {{-170, 170}, {-190, 45}, {-120, 156}, {-185, 185}, {-120, 120}, {-350, 350}};
    a.speed_deg_s = {360, 300, 360, 381, 388, 615};
    const std::vector<Screw> s = {{-Vec3::UnitZ(), Vec3(0, 0, 0)},         {Vec3::UnitY(), Vec3(0.025, 0, 0.4)},
                                  {Vec3::UnitY(), Vec3(0.48, 0, 0.4)},     {-Vec3::UnitX(), Vec3(0.6, 0, 0.435)},
                                  {Vec3::UnitY(), Vec3(0.9, 0, 0.435)},    {-Vec3::UnitX(), Vec3(0.9, 0, 0.435)}};
    Pose M = Pose::Identity();
    M.translation() = Vec3(0.98, 0, 0.435);
    M.linear() << 0, 0, 1,  // flange x = -z_base, y = y_base, z = +x_base
        0, 1, 0,            //
        -1, 0, 0;
    a.fk = [s, M](const VecX& q) { return PoeFk(s, M, q); };
    arms.push_back(a);
  }
  return arms;
}

class ArmImport : public ::testing::TestWithParam<ArmFigures> {
 protected:
  void SetUp() override {
    const ArmFigures& arm = GetParam();
    dir_ = OutDir("arm_" + arm.id);
    result_ = Import(ArmUrdf(arm.id), dir_, arm.id);
    model_ = LoadModel(result_.model_path);
    data_ = MakeData(model_.get());
    urdf_ = urdf::parseURDFFile(ArmUrdf(arm.id));
    ASSERT_TRUE(urdf_);
    extension_ = ReadUrdfExtension(ArmUrdf(arm.id));
  }
  fs::path dir_;
  ImportResult result_;
  ModelPtr model_;
  DataPtr data_;
  urdf::ModelInterfaceSharedPtr urdf_;
  UrdfExtension extension_;
};

TEST_P(ArmImport, FlangeMatchesIndependentFkAtRandomConfigurations) {
  const ArmFigures& arm = GetParam();
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  ASSERT_EQ(result_.arm_joints, arm.joints);
  ASSERT_EQ(m->nq, 8);  // six arm joints and two fingers
  Rng rng(20261213, "importer_fk_" + arm.id);
  double worst_pos = 0, worst_ang = 0;
  for (int n = 0; n < kConfigurations; ++n) {
    VecX q(6);
    for (int i = 0; i < 6; ++i) {
      q[i] = DegToRad(rng.Uniform(arm.range_deg[i][0], arm.range_deg[i][1]));
      const int j = mj_name2id(m, mjOBJ_JOINT, arm.joints[i].c_str());
      ASSERT_GE(j, 0);
      d->qpos[m->jnt_qposadr[j]] = q[i];
    }
    mj_kinematics(m, d);
    const Pose X_mj = SitePose(m, d, "flange");
    const Pose X_ref = arm.fk(q);
    const double pos_err = (X_mj.translation() - X_ref.translation()).norm();
    const double ang_err = RadToDeg(Eigen::AngleAxisd(X_ref.linear().transpose() * X_mj.linear()).angle());
    worst_pos = std::max(worst_pos, pos_err);
    worst_ang = std::max(worst_ang, ang_err);
    ASSERT_LT(pos_err, kFlangePosTol_m) << arm.id << " configuration " << n << " q=" << q.transpose();
    ASSERT_LT(ang_err, kFlangeAxisTol_deg) << arm.id << " configuration " << n << " q=" << q.transpose();
  }
  RecordProperty("worst_flange_pos_err_m", std::to_string(worst_pos));
  RecordProperty("worst_flange_axis_err_deg", std::to_string(worst_ang));
  std::printf("%s: worst flange error over %d configurations: %.3g m, %.3g deg\n", arm.id.c_str(),
              kConfigurations, worst_pos, worst_ang);
}

TEST_P(ArmImport, MassesLimitsServosAndInertiaMatchTheUrdf) {
  const ArmFigures& arm = GetParam();
  const mjModel* m = model_.get();
  for (const auto& [name, link] : urdf_->links_) {
    // every link with mass is a moving body in these arms (their fixed links are massless)
    const std::string body_name = name == urdf_->getRoot()->name ? "base" : name;
    const int body = mj_name2id(m, mjOBJ_BODY, body_name.c_str());
    if (!link->inertial) continue;
    ASSERT_GE(body, 0) << name;
    EXPECT_NEAR(m->body_mass[body], link->inertial->mass, kTextTol) << name;
    // full tensor in the body frame: MuJoCo's R diag R^T against the URDF's R_in I R_in^T
    const auto& in = *link->inertial;
    Mat3 I_urdf;
    I_urdf << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    double roll, pitch, yaw;
    in.origin.rotation.getRPY(roll, pitch, yaw);
    const Mat3 R_in = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                       Eigen::AngleAxisd(roll, Vec3::UnitX())).toRotationMatrix();
    const Mat3 expected = R_in * I_urdf * R_in.transpose();
    const double* iq = m->body_iquat + 4 * body;
    const Mat3 R_mj = Quat(iq[0], iq[1], iq[2], iq[3]).toRotationMatrix();
    const Vec3 diag(m->body_inertia[3 * body], m->body_inertia[3 * body + 1], m->body_inertia[3 * body + 2]);
    const Mat3 got = R_mj * diag.asDiagonal() * R_mj.transpose();
    EXPECT_LT((got - expected).norm(), kTextTol * expected.norm() + 1e-12) << name << "\n" << got << "\n" << expected;
    EXPECT_NEAR((Vec3(m->body_ipos[3 * body], m->body_ipos[3 * body + 1], m->body_ipos[3 * body + 2]) -
                 Vec3(in.origin.position.x, in.origin.position.y, in.origin.position.z)).norm(), 0.0, kTextTol)
        << name;
  }
  for (const auto& [name, mass] : arm.masses_kg) {
    const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
    ASSERT_GE(b, 0) << name;
    EXPECT_NEAR(m->body_mass[b], mass, kTextTol) << name;
  }
  // joint-space inertia at home, on which the servo rule depends
  DataPtr home = MakeData(m);
  mj_resetDataKeyframe(m, home.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  mj_forward(m, home.get());
  for (int i = 0; i < 6; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, arm.joints[i].c_str());
    ASSERT_GE(j, 0);
    const auto uj = urdf_->getJoint(arm.joints[i]);
    const double M_ii = home->qM[m->dof_Madr[m->jnt_dofadr[j]]];
    // the URDF's <teletwin> kp (no servo damping added), else the effort rule (critical damping)
    const auto& ext = extension_.joints.at(arm.joints[i]);
    const double kp_rule = ext.kp ? *ext.kp : uj->limits->effort / kServoFullEffortError_rad;
    const double kp = std::min(kp_rule, M_ii * std::pow(kServoMaxOmegaDt / m->opt.timestep, 2));
    const double servo_damping = ext.kp ? 0.0 : 2.0 * kServoDampingRatio * std::sqrt(kp * M_ii);
    EXPECT_TRUE(m->jnt_limited[j]);
    EXPECT_NEAR(m->jnt_range[2 * j], DegToRad(arm.range_deg[i][0]), 1e-9) << arm.joints[i];
    EXPECT_NEAR(m->jnt_range[2 * j + 1], DegToRad(arm.range_deg[i][1]), 1e-9) << arm.joints[i];
    EXPECT_NEAR(m->dof_damping[m->jnt_dofadr[j]],
                uj->dynamics->damping + servo_damping, 1e-6);
    EXPECT_NEAR(m->dof_armature[m->jnt_dofadr[j]], ext.armature.value_or(0.0), kTextTol);
    EXPECT_NEAR(m->dof_frictionloss[m->jnt_dofadr[j]], uj->dynamics->friction, kTextTol);
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, arm.joints[i].c_str());
    ASSERT_GE(a, 0);
    EXPECT_EQ(m->actuator_trnid[2 * a], j);
    EXPECT_NEAR(m->actuator_forcerange[2 * a + 1], uj->limits->effort, kTextTol);
    EXPECT_NEAR(m->actuator_forcerange[2 * a], -uj->limits->effort, kTextTol);
    EXPECT_NEAR(m->actuator_gainprm[mjNGAIN * a], kp, 1e-6 * kp);
    EXPECT_NEAR(m->actuator_ctrlrange[2 * a], m->jnt_range[2 * j], 1e-12);
  }
  // metadata: speeds are the maker's figures; accelerations follow the stated rule
  const int speeds = mj_name2id(m, mjOBJ_NUMERIC, "teletwin_max_speed_deg_s");
  const int accels = mj_name2id(m, mjOBJ_NUMERIC, "teletwin_max_accel_deg_s2");
  ASSERT_GE(speeds, 0);
  ASSERT_GE(accels, 0);
  ASSERT_EQ(m->numeric_size[speeds], 6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(m->numeric_data[m->numeric_adr[speeds] + i], arm.speed_deg_s[i], 1e-6);
    const auto& ext = extension_.joints.at(arm.joints[i]);
    const double accel = ext.max_accel ? RadToDeg(*ext.max_accel) : kAccelPerSpeed_1_s * arm.speed_deg_s[i];
    EXPECT_NEAR(m->numeric_data[m->numeric_adr[accels] + i], accel, 1e-6);
  }
  const int joints_text = mj_name2id(m, mjOBJ_TEXT, "teletwin_arm_joints");
  ASSERT_GE(joints_text, 0);
  std::string joined;
  for (const auto& j : arm.joints) joined += (joined.empty() ? "" : " ") + j;
  EXPECT_EQ(std::string(m->text_data + m->text_adr[joints_text]), joined);
  const int robot_text = mj_name2id(m, mjOBJ_TEXT, "teletwin_robot");
  ASSERT_GE(robot_text, 0);
  EXPECT_EQ(std::string(m->text_data + m->text_adr[robot_text]), arm.id);
  EXPECT_GE(mj_name2id(m, mjOBJ_BODY, "base"), 0);
}

TEST_P(ArmImport, HomeIsTheUrdfsHomeAsQpos0AndTheSceneHoldsItUnderGravity) {
  const ArmFigures& arm = GetParam();
  ModelPtr scene = LoadModel(result_.scene_path);
  const mjModel* m = scene.get();
  DataPtr d = MakeData(m);
  const int key = mj_name2id(m, mjOBJ_KEY, "home");
  ASSERT_GE(key, 0);
  mj_resetDataKeyframe(m, d.get(), key);
  EXPECT_EQ(m->key_qpos[0], m->qpos0[0]);  // the key gives ctrl only: its qpos is qpos0
  for (int i = 0; i < 6; ++i) {
    const auto& ext = extension_.joints.at(arm.joints[i]);
    const double expected = ext.home ? *ext.home
                                     : std::clamp(0.0, DegToRad(arm.range_deg[i][0]), DegToRad(arm.range_deg[i][1]));
    const int j = mj_name2id(m, mjOBJ_JOINT, arm.joints[i].c_str());
    EXPECT_NEAR(m->qpos0[m->jnt_qposadr[j]], expected, 1e-9) << arm.joints[i];
    EXPECT_NEAR(d->qpos[m->jnt_qposadr[j]], expected, 1e-9) << arm.joints[i];
    EXPECT_NEAR(d->ctrl[i], expected, 1e-9) << arm.joints[i];
  }
  // 2 s of simulation: gravity torque below the effort limit means the servo holds within the
  // error at which it reaches full effort
  const VecX home = Eigen::Map<const VecX>(d->qpos, m->nq);
  for (int step = 0; step < 1000; ++step) mj_step(m, d.get());
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << "MuJoCo warning " << w;
  for (int i = 0; i < 6; ++i)
    EXPECT_LT(std::abs(d->qpos[i] - home[i]), kServoFullEffortError_rad) << arm.joints[i];
}

INSTANTIATE_TEST_SUITE_P(Arms, ArmImport, ::testing::ValuesIn(Arms()),
                         [](const auto& info) { return info.param.id; });

}  // namespace
}  // namespace teletwin::importer::test
