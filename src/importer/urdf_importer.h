#pragma once
// URDF + meshes -> a MuJoCo 2.2 MJCF robot (models/robots/NAME.xml), its meshes (binary STL) and
// a scene wrapper, with teletwin's metadata so that an imported arm runs like a built-in one.
// See docs/IMPORT.md for what is carried over and how.

#include <stdexcept>
#include <string>
#include <vector>

namespace teletwin::importer {

// How collision meshes are represented in the MJCF.
enum class CollisionMode {
  kHull,        // the mesh itself; MuJoCo collides a mesh geom as its convex hull
  kPrimitives,  // a box, capsule or sphere fitted to the mesh vertices by PCA (FitPrimitive)
};

// Input of one import.
struct ImportOptions {
  std::string urdf_path;                   // the URDF file
  std::string out_path;                    // the MJCF robot file to write, e.g. models/robots/ur5.xml
  std::vector<std::string> package_paths;  // searched for package://NAME/... before ROS_PACKAGE_PATH
  CollisionMode collision = CollisionMode::kHull;
  std::string scene_path;                  // scene wrapper; empty = models/scenes/NAME_scene.xml
                                           // when out_path sits in a robots/ folder, else beside it
  std::string gripper_joint;  // finger joint whose servo becomes actuator `gripper` (overrides the
                              // URDF's <teletwin><gripper>); "" = none unless the URDF names one
  std::string tcp_link;       // link that carries site `tcp` (overrides <teletwin><tcp>); "" = a link
                              // named `tcp` if there is one
};

// Output of one import.
struct ImportResult {
  std::string robot_name;               // the MJCF model name (file stem of out_path)
  std::string model_path;               // the MJCF robot file written
  std::string scene_path;               // the scene wrapper written
  std::vector<std::string> mesh_files;  // mesh files written
  std::vector<std::string> arm_joints;  // actuated joints in chain order
  std::string tool_link;                // the URDF link carrying the `flange` site
  std::string gripper_joint;            // the joint driven by actuator `gripper`, "" = none
  std::vector<std::string> gripper_followers;  // its mimic joints (the other fingers)
  double gripper_open_m = 0;            // its upper limit, teletwin_gripper_open_m
  std::string tcp_link;                 // the URDF link carrying the `tcp` site, "" = none
  std::vector<std::string> warnings;    // everything the user should know (one line each)
};

// A broken URDF, an unreadable mesh or an output MuJoCo refuses; the message names the file and
// the element.
struct ImportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Imports a URDF; writes the robot, its meshes and the scene, then loads both with MuJoCo to
// verify them. Throws ImportError.
ImportResult ImportUrdf(const ImportOptions& options);

// Position-servo rule, N m/rad (or N/m). kp = effort / kServoFullEffortError_rad (full effort at
// 0.1 rad of error; kDefaultServoKp without an effort limit), capped at M_ii (kServoMaxOmegaDt /
// timestep)^2 with M_ii the joint-space inertia at home, and a critically damped servo: joint
// damping += 2 kServoDampingRatio sqrt(kp M_ii). MuJoCo 2.2's <position> has no kv, and its
// Euler integrator treats joint damping implicitly, which keeps the critically damped servo
// stable up to omega*dt ~ 4 (checked by the eigenvalues of the discrete update); 2 is half that.
constexpr double kServoFullEffortError_rad = 0.1;
constexpr double kDefaultServoKp = 100.0;
constexpr double kServoMaxOmegaDt = 2.0;
constexpr double kServoDampingRatio = 1.0;
// Gripper servo without an explicit <teletwin><gripper kp>: full effort at full travel,
// kp = effort / travel (N/m).
// Mimic joints follow their source through a stiff joint equality (MuJoCo solref, solimp), the
// values of the hand-written teletwin grippers.
inline constexpr const char* kMimicSolref = "0.002 1";
inline constexpr const char* kMimicSolimp = "0.99 0.999 0.0005";
// The teletwin acceleration limit for imported arms, which URDF cannot state: top speed reached in
// 0.25 s, i.e. max_accel = 4 /s * max_speed.
constexpr double kAccelPerSpeed_1_s = 4.0;

}  // namespace teletwin::importer
