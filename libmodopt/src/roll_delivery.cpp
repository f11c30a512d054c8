#include "modopt/roll_delivery.hpp"

#include "modopt/module_control.hpp"

#include <cmath>

namespace modopt {

RollDelivery deliver_with_roll_limit(const Matrix6X& a, const Eigen::VectorXd& forces, const Vector6& asked,
                                     double roll_limit_rad) {
  const Eigen::Index n = forces.size() / 2;
  RollDelivery d;
  d.roll.resize(n), d.thrust.resize(n);
  d.forces = forces;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double fy = forces[2 * i], fz = forces[2 * i + 1];
    const double roll = desired_roll(fy, fz, roll_limit_rad), thrust = thrust_along_roll(fy, fz, roll);
    d.roll[i] = roll, d.thrust[i] = thrust;
    if (std::abs(roll) < roll_limit_rad || std::abs(std::atan2(-fy, fz)) <= roll_limit_rad) continue;
    d.clamped.push_back(static_cast<int>(i));
    d.forces[2 * i] = -thrust * std::sin(roll), d.forces[2 * i + 1] = thrust * std::cos(roll);
  }
  d.wrench = a * d.forces;
  d.shortfall = asked - d.wrench;
  return d;
}

}  // namespace modopt
