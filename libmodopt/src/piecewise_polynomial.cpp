#include "modopt/piecewise_polynomial.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace modopt {
namespace {

constexpr int kDegree = 7;
constexpr int kCoefficients = kDegree + 1;

// d^k/dτ^k of τ^j is j!/(j−k)! τ^(j−k).
double falling_factorial(int j, int k) {
  double f = 1;
  for (int i = 0; i < k; ++i) f *= j - i;
  return f;
}

void check_samples(const std::vector<double>& knots, const std::vector<std::vector<double>>& columns) {
  if (knots.size() < 2)
    throw std::invalid_argument("a path needs at least 2 knots, got " + std::to_string(knots.size()));
  for (const auto& column : columns)
    if (column.size() != knots.size())
      throw std::invalid_argument("a path has " + std::to_string(knots.size()) + " knots but " +
                                  std::to_string(column.size()) + " values");
  for (std::size_t i = 0; i < knots.size(); ++i) {
    bool finite = std::isfinite(knots[i]);
    for (const auto& column : columns) finite = finite && std::isfinite(column[i]);
    if (!finite) throw std::invalid_argument("a path's knot " + std::to_string(i) + " is not finite");
    if (i > 0 && !(knots[i] > knots[i - 1]))
      throw std::invalid_argument("a path's knot times must increase (knot " + std::to_string(i) + ")");
  }
}

// The linear conditions on the coefficients of every piece (degree 7 at most), in τ units:
// a condition on d^k/dt^k of piece s is one on d^k/dτ^k scaled by h_s^k.
class PieceSystem {
 public:
  PieceSystem(const std::vector<double>& knots, int degree)
      : knots_(knots), degree_(degree), pieces_(static_cast<int>(knots.size()) - 1), size_((degree + 1) * pieces_),
        rhs_(Eigen::VectorXd::Zero(size_)) {}

  double h(int s) const { return knots_[s + 1] - knots_[s]; }
  // d^k x/dt^k of piece s at its start (at_end false) or end equals value.
  void fix(int s, int k, bool at_end, double value) {
    put(s, k, at_end, 1.0);
    rhs_[row_++] = value * std::pow(h(s), k);
  }
  // d^k x/dt^k continuous at interior knot s (between pieces s − 1 and s).
  void join(int s, int k) {
    put(s - 1, k, true, std::pow(h(s) / h(s - 1), k));
    put(s, k, false, -1.0);
    ++row_;
  }
  // The coefficient of τ^j in piece s is zero.
  void zero(int s, int j) { entries_.emplace_back(row_++, (degree_ + 1) * s + j, 1.0); }
  PiecewisePolynomial solve() {
    if (row_ != size_)
      throw std::logic_error("piece system with " + std::to_string(row_) + " conditions for " + std::to_string(size_) +
                             " unknowns");
    Eigen::SparseMatrix<double> system(size_, size_);
    system.setFromTriplets(entries_.begin(), entries_.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(system);
    if (lu.info() != Eigen::Success) throw std::invalid_argument("the knot times of a path are degenerate");
    const Eigen::VectorXd c = lu.solve(rhs_);
    std::vector<PiecewisePolynomial::Coefficients> pieces(pieces_);
    for (int s = 0; s < pieces_; ++s)
      for (int j = 0; j <= degree_; ++j) pieces[s][j] = c[(degree_ + 1) * s + j];
    return PiecewisePolynomial(knots_, std::move(pieces));
  }

 private:
  void put(int s, int k, bool at_end, double scale) {
    for (int j = k; j <= degree_; ++j)
      if (at_end || j == k) entries_.emplace_back(row_, (degree_ + 1) * s + j, falling_factorial(j, k) * scale);
  }

  const std::vector<double>& knots_;
  int degree_, pieces_, size_;
  int row_ = 0;
  std::vector<Eigen::Triplet<double>> entries_;
  Eigen::VectorXd rhs_;
};

}  // namespace

PiecewisePolynomial::PiecewisePolynomial(std::vector<double> knots, std::vector<Coefficients> pieces)
    : knots_(std::move(knots)), pieces_(std::move(pieces)) {
  if (knots_.size() != pieces_.size() + 1 || pieces_.empty())
    throw std::invalid_argument("a piecewise polynomial of " + std::to_string(pieces_.size()) + " pieces has " +
                                std::to_string(knots_.size()) +
                                " knots (it needs one more knot than pieces, and a piece)");
}

double PiecewisePolynomial::eval(double t, int order) const {
  if (order < 0 || order > kDegree)
    throw std::invalid_argument("derivative order " + std::to_string(order) + " of 0..7");
  t = std::clamp(t, knots_.front(), knots_.back());
  const auto it = std::upper_bound(knots_.begin() + 1, knots_.end() - 1, t);
  const std::size_t s = static_cast<std::size_t>(it - knots_.begin()) - 1;
  const double h = knots_[s + 1] - knots_[s];
  const double tau = (t - knots_[s]) / h;
  const Coefficients& c = pieces_[s];
  double value = 0;  // Horner on the order-th derivative
  for (int j = kDegree; j >= order; --j) value = value * tau + c[j] * falling_factorial(j, order);
  return value / std::pow(h, order);
}

double PiecewisePolynomial::derivative_bound(std::size_t s, int order) const {
  double bound = 0;
  for (int j = order; j < kCoefficients; ++j) bound += std::abs(pieces_[s][j]) * falling_factorial(j, order);
  return bound / std::pow(knots_[s + 1] - knots_[s], order);
}

double PiecewisePolynomial::snap_cost() const {
  double cost = 0;
  for (std::size_t s = 0; s < pieces_.size(); ++s) {
    const double h = knots_[s + 1] - knots_[s];
    double integral = 0;  // ∫_0^1 (d⁴/dτ⁴)² dτ
    for (int a = 4; a < kCoefficients; ++a)
      for (int b = 4; b < kCoefficients; ++b)
        integral += pieces_[s][a] * pieces_[s][b] * falling_factorial(a, 4) * falling_factorial(b, 4) / (a + b - 7);
    cost += integral / std::pow(h, 7);  // dt = h dτ and each d/dt is d/dτ / h
  }
  return cost;
}

PiecewisePolynomial min_snap(const std::vector<double>& knots, const std::vector<double>& values,
                             const EndDerivatives& start, const EndDerivatives& end) {
  check_samples(knots, {values});
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(start[k]) || !std::isfinite(end[k]))
      throw std::invalid_argument("a path's end derivative is not finite");
  const int m = static_cast<int>(knots.size()) - 1;
  PieceSystem system(knots, kDegree);
  for (int s = 0; s < m; ++s) system.fix(s, 0, false, values[s]), system.fix(s, 0, true, values[s + 1]);
  for (int k = 1; k <= 3; ++k) system.fix(0, k, false, start[k - 1]), system.fix(m - 1, k, true, end[k - 1]);
  for (int s = 1; s < m; ++s)
    for (int k = 1; k <= 6; ++k) system.join(s, k);
  return system.solve();
}

PiecewisePolynomial cubic_spline(const std::vector<double>& knots, const std::vector<double>& values) {
  check_samples(knots, {values});
  const int m = static_cast<int>(knots.size()) - 1;
  PieceSystem system(knots, 3);
  for (int s = 0; s < m; ++s) system.fix(s, 0, false, values[s]), system.fix(s, 0, true, values[s + 1]);
  for (int s = 1; s < m; ++s) system.join(s, 1), system.join(s, 2);
  if (m == 1) {
    system.zero(0, 2), system.zero(0, 3);  // a line
  } else if (m == 2) {
    system.join(1, 3), system.zero(0, 3);  // one parabola
  } else {
    system.join(1, 3), system.join(m - 1, 3);  // not-a-knot: the first two and last two pieces are one cubic
  }
  return system.solve();
}

PiecewisePolynomial hermite(const std::vector<double>& knots, const std::vector<double>& values,
                            const std::vector<double>& velocities, const std::vector<double>& accelerations) {
  if (accelerations.empty()) check_samples(knots, {values, velocities});
  else check_samples(knots, {values, velocities, accelerations});
  std::vector<PiecewisePolynomial::Coefficients> pieces;
  for (std::size_t s = 0; s + 1 < knots.size(); ++s) {
    const double h = knots[s + 1] - knots[s], d = values[s + 1] - values[s];
    const double v0 = h * velocities[s], v1 = h * velocities[s + 1];  // in τ units
    PiecewisePolynomial::Coefficients c{};
    c[0] = values[s], c[1] = v0;
    if (accelerations.empty()) {
      c[2] = 3 * d - 2 * v0 - v1;
      c[3] = -2 * d + v0 + v1;
    } else {
      const double a0 = h * h * accelerations[s], a1 = h * h * accelerations[s + 1];
      c[2] = a0 / 2;
      c[3] = 10 * d - 6 * v0 - 4 * v1 - 1.5 * a0 + 0.5 * a1;
      c[4] = -15 * d + 8 * v0 + 7 * v1 + 1.5 * a0 - a1;
      c[5] = 6 * d - 3 * v0 - 3 * v1 - 0.5 * a0 + 0.5 * a1;
    }
    pieces.push_back(c);
  }
  return PiecewisePolynomial(knots, std::move(pieces));
}

}  // namespace modopt
