#include "seeds/seed000/pure/vms_config.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace teletwin::vms {

namespace {

void CheckPositive(const char* field, double value) {
  if (!(value > 0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("VmsConfig.") + field + " = " +
                                std::to_string(value) + " must be finite and > 0");
}

VecX ToVec(const std::vector<double>& v, double scale) {
  VecX out(static_cast<int>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) out[static_cast<int>(i)] = v[i] * scale;
  return out;
}

}  // namespace

JointDynamicsParams MakeJointDynamicsParams(const VmsConfig& c) {
  const size_t n = c.inertia_table.size();
  const std::pair<const char*, const std::vector<double>*> tables[] = {
      {"damping_table", &c.damping_table}, {"lower_deg", &c.lower_deg},
      {"upper_deg", &c.upper_deg},         {"max_speed_deg_s", &c.max_speed_deg_s},
      {"max_accel_deg_s2", &c.max_accel_deg_s2}};
  for (const auto& [name, table] : tables) {
    if (table->size() != n)
      throw std::invalid_argument(std::string("VmsConfig.") + name + " has " +
                                  std::to_string(table->size()) + " entries, inertia_table has " +
                                  std::to_string(n));
  }
  CheckPositive("table_to_si_scale", c.table_to_si_scale);
  CheckPositive("cycle_s", c.cycle_s);
  JointDynamicsParams p;
  // decision D5 (docs/SEED000.md): one common factor keeps each joint's I_i / b_i time constant
  p.inertia = ToVec(c.inertia_table, c.table_to_si_scale);
  p.damping = ToVec(c.damping_table, c.table_to_si_scale);
  p.limits.lower_rad = ToVec(c.lower_deg, kDegToRad);
  p.limits.upper_rad = ToVec(c.upper_deg, kDegToRad);
  p.limits.max_speed_rad_s = ToVec(c.max_speed_deg_s, kDegToRad);
  p.limits.max_accel_rad_s2 = ToVec(c.max_accel_deg_s2, kDegToRad);
  p.period_s = c.cycle_s;
  return p;
}

void ValidateConfig(const VmsConfig& c) {
  CheckPositive("spring_N_per_m", c.spring_N_per_m);
  CheckPositive("selection_region_m", c.selection_region_m);
  CheckPositive("sphere_radius_m", c.sphere_radius_m);
  if (!(c.wall_stiffness > 0 && c.wall_stiffness <= 1))
    throw std::invalid_argument("VmsConfig.wall_stiffness = " + std::to_string(c.wall_stiffness) +
                                " must lie in (0, 1] (it is 1/K of eq. 2.7 and d of eq. 2.9)");
  // the joint tables are checked by constructing the dynamics from them
  VirtualJointDynamics check(MakeJointDynamicsParams(c));
  (void)check;
}

}  // namespace teletwin::vms
