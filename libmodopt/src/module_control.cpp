#include "modopt/module_control.hpp"

#include <algorithm>
#include <cmath>

namespace modopt {

double desired_roll(double fy, double fz, double roll_limit_rad) {
  return std::clamp(std::atan2(-fy, fz), -roll_limit_rad, roll_limit_rad);
}

ModuleCommand ModuleCommand::for_force(double fy, double fz, double roll_limit_rad) {
  ModuleCommand c;
  c.fy_ = fy;
  c.fz_ = fz;
  c.roll_ = desired_roll(fy, fz, roll_limit_rad);
  const double norm = std::sqrt(fy * fy + fz * fz);
  if (norm > 0 && std::abs(c.roll_) < roll_limit_rad) {
    c.sin_roll_ = -fy / norm;
    c.cos_roll_ = fz / norm;
  } else {
    c.sin_roll_ = std::sin(c.roll_);
    c.cos_roll_ = std::cos(c.roll_);
  }
  return c;
}

ModuleCommand ModuleCommand::with_roll(double fy, double fz, double roll) {
  ModuleCommand c;
  c.fy_ = fy;
  c.fz_ = fz;
  c.roll_ = roll;
  c.sin_roll_ = std::sin(roll);
  c.cos_roll_ = std::cos(roll);
  return c;
}

double thrust_along_roll(double fy, double fz, double roll) {
  return thrust_along(fy, fz, std::sin(roll), std::cos(roll));
}

}  // namespace modopt
