#include "modopt/module_control.hpp"

#include "modopt/reproducible_atan2.hpp"
#include "modopt/reproducible_atan2_body.hpp"

#include <algorithm>
#include <cmath>

namespace modopt {

double desired_roll(double fy, double fz, double roll_limit_rad) {
  return std::clamp(reproducible_atan2(-fy, fz), -roll_limit_rad, roll_limit_rad);
}

ModuleCommand ModuleCommand::for_force(double fy, double fz, double roll_limit_rad) {
  double roll, sin_roll, cos_roll;
  if (detail::roll_set_point_ops<detail::ScalarOps>(fy, fz, roll_limit_rad, roll, sin_roll, cos_roll))
    return from_set_point(fy, fz, roll, sin_roll, cos_roll);
  return with_roll(fy, fz, roll);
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
