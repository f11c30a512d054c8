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

std::string format_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

void require_positive(double value, const std::string& name) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(name + " must be a finite positive number (got " +
                                format_number(value) + ")");
}

double ModuleParams::fy_max_n() const { return fz_max_n() * std::sin(roll_limit_rad); }

namespace {

// The physical range of each module parameter, inclusive, in the field's SI unit: wide enough
// for any flying module from a 1 g micro-robot to a 1 t drone (the defaults are a 40 g module).
// Outside them the numbers stop describing a structure that flies (a rotor limit of 1e12 N, zero
// gravity, a roll limit at 90 degrees where the thrust no longer points up).
struct Range {
  const char* name;
  double min, max;
  const char* unit;
};
struct ScalarField {
  double ModuleParams::*field;
  Range range;
};
constexpr ScalarField kScalars[] = {
    {&ModuleParams::mass_kg, {"mass_kg", 1e-3, 1e3, "kg"}},
    {&ModuleParams::roll_inertia_kg_m2, {"roll_inertia_kg_m2", 1e-10, 1e2, "kg m^2"}},
    {&ModuleParams::spacing_m, {"spacing_m", 1e-2, 10, "m"}},
    {&ModuleParams::rotor_offset_m, {"rotor_offset_m", 1e-3, 5, "m"}},
    {&ModuleParams::rotor_force_max_n, {"rotor_force_max_n", 1e-3, 1e5, "N"}},
    {&ModuleParams::roll_limit_rad, {"roll_limit_rad", 1e-3, 1.5533430342749532, "rad (89 degrees)"}},
    {&ModuleParams::gravity_m_s2, {"gravity_m_s2", 0.1, 100, "m/s^2"}},
};
constexpr Range kInertia{"inertia_kg_m2", 1e-10, 1e3, "kg m^2"};  // each diagonal element

void require_in(const Range& range, double value) {
  if (!(value >= range.min && value <= range.max))
    throw std::invalid_argument(std::string(range.name) + " must lie in [" + format_number(range.min) + ", " +
                                format_number(range.max) + "] " + range.unit + " (got " + format_number(value) + ")");
}

}  // namespace

void ModuleParams::validate() const {
  for (const ScalarField& f : kScalars) require_in(f.range, this->*f.field);
  for (int i = 0; i < 3; ++i) require_in(kInertia, inertia_kg_m2[i]);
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
