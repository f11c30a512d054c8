#include "modopt/params.hpp"

#include <cmath>
#include <cstdio>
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

std::string ModuleParams::describe() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "mass_kg=%.17g inertia_kg_m2=(%.17g,%.17g,%.17g) roll_inertia_kg_m2=%.17g spacing_m=%.17g "
                "rotor_offset_m=%.17g rotor_force_max_n=%.17g roll_limit_rad=%.17g gravity_m_s2=%.17g",
                mass_kg, inertia_kg_m2[0], inertia_kg_m2[1], inertia_kg_m2[2], roll_inertia_kg_m2, spacing_m,
                rotor_offset_m, rotor_force_max_n, roll_limit_rad, gravity_m_s2);
  return buf;
}

void ControllerGains::validate() const {
  require_positive(kp, "kp");
  require_positive(kd, "kd");
  require_positive(kr, "kr");
  require_positive(komega, "komega");
}

}  // namespace modopt
