#pragma once
// Piecewise polynomials in time, and the three ways a task's path is fitted with them:
//   min_snap      through waypoints (Mellinger and Kumar, ICRA 2011): degree 7 pieces minimising
//                 ∫ (d⁴x/dt⁴)² dt, with velocity, acceleration and jerk given at both ends (zero:
//                 rest to rest). The minimiser is continuous up to the 6th derivative at the
//                 interior knots; with the interpolation and the end conditions those are 8
//                 conditions per piece, a square system solved exactly.
//   cubic_spline  through samples: C² cubics with not-a-knot ends (MATLAB's `spline`).
//   hermite       through samples with their velocities (cubic, C¹) and accelerations too
//                 (quintic, C²): the planner's own derivatives at every sample.
#include <array>
#include <vector>

namespace modopt {

class PiecewisePolynomial {
 public:
  // Coefficients c_j of piece s in τ = (t − t_s)/(t_{s+1} − t_s): x = Σ_j c_j τ^j, j = 0..7.
  using Coefficients = std::array<double, 8>;
  PiecewisePolynomial(std::vector<double> knots, std::vector<Coefficients> pieces);

  // d^order x / dt^order at t (order 0..7); t is clamped to [t_0, t_m], so the curve holds its end
  // value and its end derivatives beyond the knots.
  double eval(double t, int order = 0) const;
  // A bound on |d^order x / dt^order| over piece s: Σ_j |c_j| j!/(j−order)! / h^order.
  double derivative_bound(std::size_t s, int order) const;
  // ∫ (d⁴x/dt⁴)² dt over [t_0, t_m], exact.
  double snap_cost() const;
  const std::vector<double>& knots() const { return knots_; }
  const std::vector<Coefficients>& pieces() const { return pieces_; }

 private:
  std::vector<double> knots_;
  std::vector<Coefficients> pieces_;
};

// Velocity, acceleration and jerk at one end, in units per s, s², s³.
using EndDerivatives = std::array<double, 3>;

// Each builder throws std::invalid_argument unless there are at least 2 knots, as many values
// (and derivatives), every number is finite and the knots strictly increase.
PiecewisePolynomial min_snap(const std::vector<double>& knots, const std::vector<double>& values,
                             const EndDerivatives& start = {}, const EndDerivatives& end = {});
// With 2 samples a line, with 3 a parabola.
PiecewisePolynomial cubic_spline(const std::vector<double>& knots, const std::vector<double>& values);
// accelerations empty: cubic Hermite.
PiecewisePolynomial hermite(const std::vector<double>& knots, const std::vector<double>& values,
                            const std::vector<double>& velocities, const std::vector<double>& accelerations = {});

}  // namespace modopt
