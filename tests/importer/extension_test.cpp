// The URDF's <teletwin> block and the --gripper / --tcp options: what they produce in the model,
// and the errors for a bad block (file, line, element and value).

#include <gtest/gtest.h>

#include "import_test_util.h"
#include "twin/robot_view.h"

namespace teletwin::importer::test {
namespace {

// a one-joint arm with two fingers (the second a mimic of the first); `block` goes inside <robot>
std::string TwoFingerUrdf(const std::string& block) {
  const std::string inertial =
      R"(<inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>)";
  return R"(<robot name="arm">
  <link name="base_link"/>
  <link name="link1">)" + inertial + R"(</link>
  <link name="finger_left">)" + inertial + R"(<collision name="pad_l"><geometry><box size="0.01 0.01 0.02"/></geometry></collision></link>
  <link name="finger_right">)" + inertial + R"(<collision name="pad_r"><geometry><box size="0.01 0.01 0.02"/></geometry></collision></link>
  <link name="grip"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="link1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
  <joint name="fl" type="prismatic"><parent link="link1"/><child link="finger_left"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.03" effort="20" velocity="0.1"/></joint>
  <joint name="fr" type="prismatic"><parent link="link1"/><child link="finger_right"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.03" effort="20" velocity="0.1"/><mimic joint="fl"/></joint>
  <joint name="grip_fixed" type="fixed"><parent link="link1"/><child link="grip"/><origin xyz="0 0 0.15"/></joint>
)" + block + "\n</robot>\n";
}

ImportResult ImportText(const std::string& text, const std::string& gripper = "", const std::string& tcp = "") {
  const fs::path dir = OutDir("ext");
  WriteText(dir / "arm.urdf", text);
  ImportOptions o;
  o.urdf_path = (dir / "arm.urdf").string();
  o.out_path = (dir / "robots" / "arm.xml").string();
  o.gripper_joint = gripper;
  o.tcp_link = tcp;
  return ImportUrdf(o);
}

std::string ErrorOf(const std::string& text, const std::string& gripper = "") {
  try {
    ImportText(text, gripper);
  } catch (const ImportError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(UrdfExtension, OptionsMakeTheGripperTcpAndHome) {
  const ImportResult r = ImportText(TwoFingerUrdf(R"(<teletwin><joint name="j1" home="0.5" kp="500" armature="0.02"/>
    <collision name="pad_l" condim="4" friction="1.5 0.02 0.001"/></teletwin>)"), "fl", "grip");
  EXPECT_EQ(r.arm_joints, std::vector<std::string>{"j1"});
  EXPECT_EQ(r.gripper_joint, "fl");
  EXPECT_EQ(r.tcp_link, "grip");
  ModelPtr m = LoadModel(r.model_path);
  const RobotView view(m.get());
  ASSERT_TRUE(view.HasGripper());
  EXPECT_DOUBLE_EQ(view.Info().gripper_open_m, 0.03);
  EXPECT_GE(view.TcpSite(), 0);
  EXPECT_EQ(m->nu, 2);
  const int g = mj_name2id(m.get(), mjOBJ_ACTUATOR, "gripper");
  EXPECT_EQ(m->actuator_trntype[g], mjTRN_TENDON);
  EXPECT_NEAR(m->actuator_gainprm[mjNGAIN * g], 20 / 0.03, 1e-6);  // effort / travel
  const int j1 = mj_name2id(m.get(), mjOBJ_JOINT, "j1");
  EXPECT_NEAR(m->qpos0[m->jnt_qposadr[j1]], 0.5, 1e-12);
  EXPECT_NEAR(m->dof_armature[m->jnt_dofadr[j1]], 0.02, 1e-12);
  EXPECT_NEAR(m->actuator_gainprm[mjNGAIN * mj_name2id(m.get(), mjOBJ_ACTUATOR, "j1")], 500, 1e-9);
  const int pad = mj_name2id(m.get(), mjOBJ_GEOM, "pad_l");
  ASSERT_GE(pad, 0);
  EXPECT_EQ(m->geom_condim[pad], 4);
  EXPECT_NEAR(m->geom_friction[3 * pad], 1.5, 1e-12);

  // home through ref: the same qpos gives the same pose as an import without a home
  const ImportResult plain = ImportText(TwoFingerUrdf(""), "fl", "grip");
  ModelPtr m0 = LoadModel(plain.model_path);
  DataPtr d = MakeData(m.get()), d0 = MakeData(m0.get());
  for (double q : {-1.2, 0.0, 0.5, 1.9}) {
    d->qpos[m->jnt_qposadr[j1]] = q;
    d0->qpos[m0->jnt_qposadr[mj_name2id(m0.get(), mjOBJ_JOINT, "j1")]] = q;
    mj_kinematics(m.get(), d.get());
    mj_kinematics(m0.get(), d0.get());
    EXPECT_LT((SitePose(m.get(), d.get(), "tcp").matrix() - SitePose(m0.get(), d0.get(), "tcp").matrix()).norm(), 1e-9) << q;
  }
  // the fingers follow each other and the tendon is their mean
  DataPtr h = MakeData(m.get());
  mj_resetDataKeyframe(m.get(), h.get(), mj_name2id(m.get(), mjOBJ_KEY, "home"));
  view.WriteGripperTarget(h.get(), 0.02);
  for (int i = 0; i < 2000; ++i) mj_step(m.get(), h.get());
  const double ql = h->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "fl")]];
  const double qr = h->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "fr")]];
  EXPECT_NEAR(ql, qr, 1e-4);
  // effort / travel = 667 N/m, critically damped on 0.5 kg fingers: settled within 0.1 mm in 2 s
  EXPECT_NEAR(view.GripperPosition(h.get()), 0.02, 1e-4);
}

TEST(UrdfExtension, BadBlocksNameFileLineElementAndValue) {
  const auto has = [](const std::string& msg, std::initializer_list<const char*> parts) {
    for (const char* p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  };
  has(ErrorOf(TwoFingerUrdf("<teletwin><joint name=\"j1\" stiffness=\"3\"/></teletwin>")),
      {"arm.urdf:", "<teletwin> <joint>", "unknown attribute 'stiffness'"});
  has(ErrorOf(TwoFingerUrdf("<teletwin><joint name=\"j1\" kp=\"nan\"/></teletwin>")), {"kp='nan'", "not a finite number"});
  has(ErrorOf(TwoFingerUrdf("<teletwin><joint name=\"j9\"/></teletwin>")), {"'j9'", "no such joint"});
  has(ErrorOf(TwoFingerUrdf("<teletwin><joint name=\"j1\" home=\"3\"/></teletwin>")), {"home='3'", "outside the joint's range"});
  has(ErrorOf(TwoFingerUrdf("<teletwin><servo/></teletwin>")), {"<servo>", "unknown element"});
  has(ErrorOf(TwoFingerUrdf("<teletwin><collision name=\"pad_x\" condim=\"4\"/></teletwin>")), {"pad_x", "no <collision"});
  has(ErrorOf(TwoFingerUrdf(""), "fr"), {"--gripper 'fr'", "mimic"});
  has(ErrorOf(TwoFingerUrdf(""), "nope"), {"--gripper 'nope'", "no such joint"});
  has(ErrorOf(TwoFingerUrdf("<teletwin><tcp link=\"nowhere\"/></teletwin>")), {"arm.urdf:", "nowhere", "no such link"});
}

}  // namespace
}  // namespace teletwin::importer::test
