#pragma once
// Minimum-snap interpolation (Mellinger and Kumar, ICRA 2011), one axis at a time: the piecewise
// polynomial of degree 7 through values x_0..x_m at knots t_0 < ... < t_m that minimises
// ∫ (d⁴x/dt⁴)² dt, with velocity, acceleration and jerk given at both ends (zero: rest to rest).
// The minimiser is continuous up to the 6th derivative at the interior knots; those conditions,
// the interpolation and the end conditions are 8 per segment, a square system solved exactly.
#include <array>
#include <vector>

namespace modopt {

// Velocity, acceleration and jerk at one end, in units per s, s², s³.
using EndDerivatives = std::array<double, 3>;

class PiecewisePolynomial {
 public:
  // Coefficients c_j of segment s in τ = (t − t_s)/(t_{s+1} − t_s): x = Σ_j c_j τ^j, j = 0..7.
  using Coefficients = std::array<double, 8>;
  PiecewisePolynomial(std::vector<double> knots, std::vector<Coefficients> segments);

  // d^order x / dt^order at t (order 0..7); t is clamped to [t_0, t_m], so the curve holds its end
  // value and its end derivatives beyond the knots.
  double eval(double t, int order = 0) const;
  // ∫ (d⁴x/dt⁴)² dt over [t_0, t_m], exact.
  double snap_cost() const;
  const std::vector<double>& knots() const { return knots_; }
  const std::vector<Coefficients>& segments() const { return segments_; }

 private:
  std::vector<double> knots_;
  std::vector<Coefficients> segments_;
};

// Throws std::invalid_argument unless there are at least 2 knots, as many values, every number
// is finite and the knots strictly increase.
PiecewisePolynomial min_snap(const std::vector<double>& knots, const std::vector<double>& values,
                             const EndDerivatives& start = {}, const EndDerivatives& end = {});

}  // namespace modopt
