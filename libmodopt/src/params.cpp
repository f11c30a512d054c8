#include "modopt/params.hpp"

#include <cmath>
#include <stdexcept>

namespace modopt {

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

void require_positive(double value, const std::string& name) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(name + " must be a finite positive number (got " +
                                std::to_string(value) + ")");
}

double ModuleParams::fy_max_n() const { return fz_max_n() * std::sin(roll_limit_rad); }

void ModuleParams::validate() const {
  require_positive(mass_kg, "mass_kg");
  for (int i = 0; i < 3; ++i) require_positive(inertia_kg_m2[i], "inertia_kg_m2");
  require_positive(roll_inertia_kg_m2, "roll_inertia_kg_m2");
  require_positive(spacing_m, "spacing_m");
  require_positive(rotor_offset_m, "rotor_offset_m");
  require_positive(rotor_force_max_n, "rotor_force_max_n");
  require_positive(roll_limit_rad, "roll_limit_rad");
  require_positive(gravity_m_s2, "gravity_m_s2");
  if (roll_limit_rad >= M_PI / 2)
    throw std::invalid_argument("roll_limit_rad must be below pi/2 (the thrust must keep pointing up)");
}

void ControllerGains::validate() const {
  require_positive(kp, "kp");
  require_positive(kd, "kd");
  require_positive(kr, "kr");
  require_positive(komega, "komega");
}

}  // namespace modopt
