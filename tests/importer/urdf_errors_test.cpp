// Broken URDFs give an error naming the file and the element; what cannot be carried over is
// listed in one warning; mimic joints, inertia repairs and fixed-joint merging are checked
// against independent computations.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/random.h"
#include "import_test_util.h"

namespace teletwin::importer::test {
namespace {

// the message of the ImportError raised by importing data/urdf/NAME.urdf
std::string ImportErrorOf(const std::string& name) {
  const fs::path dir = OutDir("error_" + name);
  try {
    Import(DataFile("urdf/" + name + ".urdf"), dir, name);
  } catch (const ImportError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << ".urdf imported without an error";
  return "";
}

void ExpectMentions(const std::string& message, const std::vector<std::string>& parts) {
  for (const auto& p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' missing in: " << message;
}

TEST(UrdfErrors, MissingMeshNamesLinkUriAndPlacesLooked) {
  ExpectMentions(ImportErrorOf("missing_mesh"),
                 {"missing_mesh.urdf", "link 'l1'", "package://no_such_pkg/meshes/l1.stl", "not found"});
}

TEST(UrdfErrors, KinematicLoopNamesBothJoints) {
  ExpectMentions(ImportErrorOf("loop"), {"loop.urdf:", "link 'l2'", "joint 'j2'", "joint 'j3'", "kinematic loop"});
}

TEST(UrdfErrors, JointWithMissingParentLink) {
  ExpectMentions(ImportErrorOf("no_parent"), {"no_parent.urdf:4", "joint 'j1'", "'base_lnk'", "does not exist"});
}

TEST(UrdfErrors, NanAndInfAreRefusedWithTheirElement) {
  ExpectMentions(ImportErrorOf("nan"), {"nan.urdf:4", "joint 'j1'", "<origin>", "xyz='0 nan 0.1'", "not a finite number"});
  ExpectMentions(ImportErrorOf("inf"), {"inf.urdf:3", "link 'l1'", "<mass>", "'inf'", "not a finite number"});
}

TEST(UrdfErrors, DuplicateNames) {
  ExpectMentions(ImportErrorOf("duplicate_link"), {"duplicate_link.urdf:4", "duplicate link name 'l1'", "line 3"});
  ExpectMentions(ImportErrorOf("duplicate_joint"), {"duplicate_joint.urdf:6", "duplicate joint name 'j1'", "line 5"});
}

TEST(UrdfErrors, UrdfdomRefusalIsReportedAndNotPrinted) {
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  const std::string message = ImportErrorOf("no_limit");
  const std::string err = testing::internal::GetCapturedStderr();
  const std::string out = testing::internal::GetCapturedStdout();
  ExpectMentions(message, {"no_limit.urdf", "urdfdom", "j1", "does not specify limits"});
  EXPECT_EQ(err, "") << "console_bridge output leaked";
  EXPECT_EQ(out, "") << "console_bridge output leaked";
}

TEST(UrdfErrors, ModelMuJoCoRefusesIsReportedWithTheFile) {
  ExpectMentions(ImportErrorOf("zero_box"), {"MuJoCo 2.2", "zero_box.xml", "base_link_collision0", "sizes must be positive"});
}

TEST(UrdfErrors, MissingFileAndBadXml) {
  const fs::path dir = OutDir("error_files");
  EXPECT_THROW(Import((dir / "nope.urdf").string(), dir, "nope"), ImportError);
  WriteText(dir / "bad.urdf", "<robot name=\"bad\"><link name=\"a\"></robot>");
  try {
    Import((dir / "bad.urdf").string(), dir, "bad");
    ADD_FAILURE() << "bad XML imported";
  } catch (const ImportError& e) {
    ExpectMentions(e.what(), {"bad.urdf:1", "not well-formed XML"});
  }
}

TEST(UrdfErrors, UnreadableMeshNamesLinkAndFile) {
  const fs::path dir = OutDir("error_unreadable_mesh");
  WriteText(dir / "garbage.stl", "this is not a mesh\n");
  WriteText(dir / "r.urdf", R"(<robot name="r"><link name="base_link">
    <collision><geometry><mesh filename="garbage.stl"/></geometry></collision></link></robot>)");
  try {
    Import((dir / "r.urdf").string(), dir, "r");
    ADD_FAILURE() << "a garbage mesh imported";
  } catch (const ImportError& e) {
    ExpectMentions(e.what(), {"r.urdf", "link 'base_link' <collision> 0", "garbage.stl"});
  }
}

TEST(UrdfWarnings, UnsupportedElementsInOneWarning) {
  const fs::path dir = OutDir("warning_unsupported");
  const ImportResult r = Import(DataFile("urdf/unsupported.urdf"), dir, "unsupported");
  int lists = 0;
  for (const auto& w : r.warnings)
    if (w.find("not carried over") != std::string::npos) {
      ++lists;
      ExpectMentions(w, {"unsupported.urdf", "transmission 'j1_trans' (line 10)", "gazebo (line 12)",
                         "sensor 'cam' (line 13)", "safety_controller of joint 'j1' (line 7)",
                         "calibration of joint 'j1' (line 8)"});
    }
  EXPECT_EQ(lists, 1);
  // the import itself succeeds and the joint is there
  ModelPtr m = LoadModel(r.model_path);
  EXPECT_EQ(m->njnt, 1);
}

TEST(UrdfImport, TriangleInequalityRepairedAndMimicJointFollows) {
  const fs::path dir = OutDir("inertia_mimic");
  const ImportResult r = Import(DataFile("urdf/bad_inertia_mimic.urdf"), dir, "gripper");
  bool warned = false;
  for (const auto& w : r.warnings) warned = warned || (w.find("'l1'") != std::string::npos && w.find("triangle") != std::string::npos);
  EXPECT_TRUE(warned);
  EXPECT_EQ(r.arm_joints, (std::vector<std::string>{"j1", "finger_l_joint"}));
  ModelPtr m = LoadModel(r.scene_path);
  const int l1 = mj_name2id(m.get(), mjOBJ_BODY, "l1");
  const double* I = m->body_inertia + 3 * l1;
  std::array<double, 3> moments = {I[0], I[1], I[2]};
  std::sort(moments.begin(), moments.end());
  EXPECT_LE(moments[2], moments[0] + moments[1]);
  EXPECT_NEAR(moments[2], 0.002, 1e-8);  // izz lowered to ixx + iyy
  // the mimic as a joint equality: finger_r = 0 + (-1) finger_l
  ASSERT_EQ(m->neq, 1);
  EXPECT_EQ(m->eq_type[0], mjEQ_JOINT);
  EXPECT_EQ(m->eq_obj1id[0], mj_name2id(m.get(), mjOBJ_JOINT, "finger_r_joint"));
  EXPECT_EQ(m->eq_obj2id[0], mj_name2id(m.get(), mjOBJ_JOINT, "finger_l_joint"));
  EXPECT_DOUBLE_EQ(m->eq_data[mjNEQDATA * 0 + 0], 0.0);
  EXPECT_DOUBLE_EQ(m->eq_data[mjNEQDATA * 0 + 1], -1.0);
  EXPECT_EQ(m->nu, 2);
  EXPECT_FALSE(m->jnt_limited[mj_name2id(m.get(), mjOBJ_JOINT, "j1")]);  // continuous
  // simulate: close the left finger to 30 mm; the right one follows mirrored
  DataPtr d = MakeData(m.get());
  mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, "home"));
  d->ctrl[1] = 0.03;
  for (int i = 0; i < 1500; ++i) mj_step(m.get(), d.get());
  const double ql = d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "finger_l_joint")]];
  const double qr = d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "finger_r_joint")]];
  EXPECT_NEAR(ql, 0.03, 2e-3);
  EXPECT_NEAR(qr, -ql, 1e-3);  // soft equality constraint: sub-millimetre
  // prismatic speed in mm/s in the metadata
  const int speeds = mj_name2id(m.get(), mjOBJ_NUMERIC, "teletwin_max_speed_deg_s");
  EXPECT_NEAR(m->numeric_data[m->numeric_adr[speeds] + 1], 100.0, 1e-9);
}

TEST(UrdfImport, FixedJointsMergeFramesInertiaAndGeoms) {
  const fs::path dir = OutDir("fixed_merge");
  const ImportResult r = Import(DataFile("urdf/fixed_merge.urdf"), dir, "merge");
  EXPECT_EQ(r.tool_link, "tool_tip");  // the end of the chain
  ModelPtr m = LoadModel(r.model_path);
  ASSERT_EQ(m->nbody, 3);  // world, base (base_link + adapter), l1 (l1 + tool_tip)
  auto rpy = [](double r, double p, double y) {
    return (Eigen::AngleAxisd(y, Vec3::UnitZ()) * Eigen::AngleAxisd(p, Vec3::UnitY()) *
            Eigen::AngleAxisd(r, Vec3::UnitX())).toRotationMatrix();
  };
  Pose X_mount = Pose::Identity();
  X_mount.translation() = Vec3(0.1, 0.2, 0.3);
  X_mount.linear() = rpy(0.4, 0.5, 0.6);
  Pose X_tip = Pose::Identity();
  X_tip.translation() = Vec3(0, 0, 0.2);
  X_tip.linear() = rpy(0, 0.3, 0);
  const int base = mj_name2id(m.get(), mjOBJ_BODY, "base");
  const int l1 = mj_name2id(m.get(), mjOBJ_BODY, "l1");
  EXPECT_NEAR(m->body_mass[base], 2.0, 1e-12);
  EXPECT_NEAR((Eigen::Map<const Vec3>(m->body_ipos + 3 * base) - X_mount * Vec3(0.01, 0.02, 0.03)).norm(), 0, 1e-9);
  // merged inertia of l1 + tool_tip about their common centre, by the parallel-axis theorem
  EXPECT_NEAR(m->body_mass[l1], 1.5, 1e-12);
  const Vec3 c1(0, 0, 0.05), c2 = X_tip * Vec3(0.01, 0, 0);
  const Vec3 com = (1.0 * c1 + 0.5 * c2) / 1.5;
  EXPECT_NEAR((Eigen::Map<const Vec3>(m->body_ipos + 3 * l1) - com).norm(), 0, 1e-9);
  Mat3 I_expected = Vec3(0.01, 0.01, 0.005).asDiagonal();
  I_expected += X_tip.linear() * Mat3(Vec3::Constant(0.001).asDiagonal()) * X_tip.linear().transpose();
  for (const auto& [mass, c] : {std::pair{1.0, c1}, std::pair{0.5, c2}}) {
    const Vec3 dc = c - com;
    I_expected += mass * (dc.squaredNorm() * Mat3::Identity() - dc * dc.transpose());
  }
  const double* q = m->body_iquat + 4 * l1;
  const Mat3 R = Quat(q[0], q[1], q[2], q[3]).toRotationMatrix();
  const Mat3 I_mj = R * Eigen::Map<const Vec3>(m->body_inertia + 3 * l1).asDiagonal() * R.transpose();
  EXPECT_LT((I_mj - I_expected).norm(), 1e-9);
  // poses at random joint angles: geoms, link sites and the flange against a direct composition
  DataPtr d = MakeData(m.get());
  Rng rng(7, "fixed_merge");
  for (int n = 0; n < 50; ++n) {
    const double qj = rng.Uniform(-2, 2);
    d->qpos[0] = qj;
    mj_kinematics(m.get(), d.get());
    Pose X_l1 = X_mount;
    X_l1.translate(Vec3(0, 0, 0.1));
    X_l1.rotate(Eigen::AngleAxisd(qj, Vec3::UnitX()));
    const Pose X_flange = X_l1 * X_tip;
    const Pose got = SitePose(m.get(), d.get(), "flange");
    EXPECT_LT((got.translation() - X_flange.translation()).norm(), 1e-9);
    EXPECT_LT((got.linear() - X_flange.linear()).norm(), 1e-9);
    EXPECT_LT((SitePose(m.get(), d.get(), "adapter").translation() - X_mount.translation()).norm(), 1e-9);
    const int box = mj_name2id(m.get(), mjOBJ_GEOM, "adapter_visual0");
    EXPECT_LT((Eigen::Map<const Vec3>(d->geom_xpos + 3 * box) - X_mount * Vec3(0.05, 0, 0)).norm(), 1e-9);
    const int cyl = mj_name2id(m.get(), mjOBJ_GEOM, "l1_collision0");
    EXPECT_LT((Eigen::Map<const Vec3>(d->geom_xpos + 3 * cyl) - X_l1 * Vec3(0, 0, 0.1)).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace teletwin::importer::test
