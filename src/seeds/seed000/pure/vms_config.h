#pragma once
// Parameters of the seed 000 Virtual Manipulation System (VMS). The in-class defaults are the
// seed's tables; config/seed000.yaml holds the same values with their sources. Degrees appear
// only here (the seed's units); MakeJointDynamicsParams converts to SI once.

#include <array>
#include <vector>

#include "seeds/seed000/pure/joint_dynamics.h"

namespace teletwin::vms {

// how the virtual hand is guided (seed 000 section 2.3); chosen per scenario
enum class FixtureMode {
  kOff,     // virtual hand = mapped tracker position
  kSphere,  // attractive sphere around the reference / grasp point, eq. 2.7
  kTunnel,  // tunnel along the links, eqs. 2.8 and 2.9 (sphere around the anchor during actions)
};

// all VMS parameters; units in the names, degrees only where the seed gives degrees
struct VmsConfig {
  // Table 4.1: spring coefficient k of eq. 2.2, N/m
  double spring_N_per_m = 30.0;
  // Table 4.1 "stiffness coefficient of the virtual wall 3/10": read as 1/K of eq. 2.7 (K = 10/3)
  // and as the tunnel factor d of eq. 2.9 (docs/SEED000.md, decision D4)
  double wall_stiffness = 0.3;
  // Table 4.1: selection region, max distance hand centre to robot surface, m
  double selection_region_m = 0.20;
  // Table 4.1: attractive force sphere radius rho of eq. 2.7, m
  double sphere_radius_m = 0.10;
  // Table 4.1: I_1..I_6 as printed ("kg s^2")
  std::vector<double> inertia_table = {15, 10, 5, 20, 1, 1};
  // Table 4.1: b_1..b_6 as printed ("N s/deg")
  std::vector<double> damping_table = {100, 100, 100, 300, 50, 50};
  // factor from the printed numbers to SI eq. 2.5 constants: I_i [N m s^2/rad] = scale * table,
  // b_i [N m s/rad] = scale * table (docs/SEED000.md, decision D5)
  double table_to_si_scale = 0.01;
  // Table 3.4: joint ranges, deg (J2 convention of seed 000: -45..+135)
  std::vector<double> lower_deg = {-160, -45, 50, -160, -120, -200};
  std::vector<double> upper_deg = {160, 135, 170, 160, 120, 200};
  // Table 3.4: maximum joint speeds, deg/s
  std::vector<double> max_speed_deg_s = {150, 150, 180, 240, 180, 330};
  // not in the seed: acceleration limits, deg/s^2 (full speed reached in 0.25 s; an assumption)
  std::vector<double> max_accel_deg_s2 = {600, 600, 720, 960, 720, 1320};
  // section 3.4: robot motion control cycle, s
  double cycle_s = 0.0071;
  // section 2.3 / cases 1-1..2-2: virtual fixture on or off
  FixtureMode fixture = FixtureMode::kOff;
};

// SI eq. 2.5 constants and limits from the config; throws std::invalid_argument naming the field,
// joint and value on a bad entry (sizes differ, non-positive inertia/speed/accel, lower >= upper)
JointDynamicsParams MakeJointDynamicsParams(const VmsConfig& config);

// throws std::invalid_argument naming the field and value when a scalar parameter is out of range
// (k <= 0, wall stiffness outside (0, 1], radii <= 0, cycle <= 0); also checks the joint tables
void ValidateConfig(const VmsConfig& config);

}  // namespace teletwin::vms
