#pragma once
// A reference whose position (per axis) and yaw are piecewise polynomials: the waypoint and the
// sampled tasks. R* = Rz(ψ), Ω* = (0, 0, ψ̇), Ω̇* = (0, 0, ψ̈); no yaw given: R* = I.
#include "modopt/piecewise_polynomial.hpp"
#include "modopt/trajectory.hpp"

#include <optional>
#include <string>
#include <vector>

namespace modopt {

class PolynomialTrajectory final : public Trajectory {
 public:
  PolynomialTrajectory(std::vector<PiecewisePolynomial> axes, std::optional<PiecewisePolynomial> yaw, double tf,
                       std::string name, std::string signature);
  Eigen::Vector3d position(double t) const override;
  TrajectoryPoint sample(double t) const override;

 private:
  std::vector<PiecewisePolynomial> axes_;
  std::optional<PiecewisePolynomial> yaw_;
};

// Throws std::invalid_argument (starting with origin) unless the position, velocity and
// acceleration of p, which the controller reads, are finite everywhere.
void require_finite_motion(const PiecewisePolynomial& p, const std::string& origin);

}  // namespace modopt
