#include "modopt/module_control.hpp"

#include <algorithm>
#include <cmath>

namespace modopt {

void RollGains::validate() const {
  require_positive(kp, "roll kp");
  require_positive(kd, "roll kd");
}

double desired_roll(double fy, double fz, double roll_limit_rad) {
  return std::clamp(std::atan2(-fy, fz), -roll_limit_rad, roll_limit_rad);
}

double thrust_along_roll(double fy, double fz, double roll) { return -fy * std::sin(roll) + fz * std::cos(roll); }

double roll_moment(const ModuleParams& p, const RollGains& g, double roll_desired, double roll, double roll_rate) {
  return p.roll_inertia_kg_m2 * (g.kp * (roll_desired - roll) - g.kd * roll_rate);
}

MixResult mix_rotors(double thrust, double moment, const ModuleParams& p) {
  MixResult m;
  const double d = p.rotor_offset_m;
  const double y[4] = {d, d, -d, -d};
  for (int j = 0; j < 4; ++j) {
    m.commanded[j] = thrust / 4.0 + moment / (4.0 * y[j]);
    m.applied[j] = std::clamp(m.commanded[j], 0.0, p.rotor_force_max_n);
    m.saturated += m.applied[j] != m.commanded[j];
  }
  return m;
}

}  // namespace modopt
