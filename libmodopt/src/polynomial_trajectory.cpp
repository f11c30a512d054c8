#include "polynomial_trajectory.hpp"

#include <cmath>
#include <stdexcept>

namespace modopt {

PolynomialTrajectory::PolynomialTrajectory(std::vector<PiecewisePolynomial> axes,
                                           std::optional<PiecewisePolynomial> yaw, double tf, std::string name,
                                           std::string signature)
    : axes_(std::move(axes)), yaw_(std::move(yaw)) {
  duration_s_ = tf;
  name_ = std::move(name);
  signature_ = std::move(signature);
}

Eigen::Vector3d PolynomialTrajectory::position(double t) const {
  return {axes_[0].eval(t), axes_[1].eval(t), axes_[2].eval(t)};
}

TrajectoryPoint PolynomialTrajectory::sample(double t) const {
  TrajectoryPoint p;
  for (int i = 0; i < 3; ++i) {
    p.position[i] = axes_[i].eval(t);
    p.velocity[i] = axes_[i].eval(t, 1);
    p.acceleration[i] = axes_[i].eval(t, 2);
  }
  if (yaw_) {
    const double psi = yaw_->eval(t), c = std::cos(psi), s = std::sin(psi);
    p.attitude << c, -s, 0, s, c, 0, 0, 0, 1;
    p.angular_velocity = {0, 0, yaw_->eval(t, 1)};  // about z: the same in W and in the desired frame
    p.angular_acceleration = {0, 0, yaw_->eval(t, 2)};
  }
  return p;
}

void require_finite_motion(const PiecewisePolynomial& p, const std::string& origin) {
  for (std::size_t s = 0; s < p.pieces().size(); ++s)
    for (int k = 0; k <= 2; ++k)
      if (!std::isfinite(p.derivative_bound(s, k)))
        throw std::invalid_argument(origin + ": the times are too close for the distances (the motion overflows)");
}

}  // namespace modopt
