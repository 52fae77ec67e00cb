#pragma once
// The optional <teletwin> block of a URDF: what URDF cannot state but a twin needs to run like a
// built-in robot (home pose, rotor inertia, servo gains, acceleration limits, the gripper, the TCP,
// contact settings of collision geometry). See docs/IMPORT.md, "The <teletwin> block".

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace teletwin::importer {

// settings of one URDF joint; units are the URDF's (rad or m)
struct JointExtension {
  std::optional<double> home;           // home position (rad or m), becomes the MJCF joint `ref`
  std::optional<double> armature;       // reflected rotor inertia, kg m^2 (kg for prismatic)
  std::optional<double> kp;             // servo stiffness, N m/rad (N/m); no servo damping is added
  std::optional<double> max_accel;      // acceleration limit, rad/s^2 (m/s^2)
  int line = 0;                         // line of the element, for messages
};

// contact settings of one named <collision> element, copied onto its MJCF geom
struct CollisionExtension {
  std::optional<int> condim;           // 1, 3, 4 or 6
  std::string friction, solref, solimp;  // MJCF attribute texts (checked numbers), "" = default
  int line = 0;
};

// the whole block
struct UrdfExtension {
  std::map<std::string, JointExtension> joints;          // by URDF joint name
  std::map<std::string, CollisionExtension> collisions;  // by URDF <collision name>
  std::string gripper_joint;   // <gripper joint="...">, "" = none
  std::optional<double> gripper_kp;  // <gripper kp="..."> N/m
  int gripper_line = 0;
  std::string tcp_link;        // <tcp link="...">, "" = none
  int tcp_line = 0;
};

// reads the <teletwin> element of the URDF file (an empty extension without one); throws
// ImportError "FILE:LINE: ..." for an unknown element or attribute, a bad number or a duplicate
UrdfExtension ReadUrdfExtension(const std::string& urdf_path);

}  // namespace teletwin::importer
