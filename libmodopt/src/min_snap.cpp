#include "modopt/min_snap.hpp"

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

// Row of d^k/dτ^k (Σ c_j τ^j) at τ ∈ {0, 1}.
std::array<double, kCoefficients> derivative_row(int k, bool at_end) {
  std::array<double, kCoefficients> row{};
  for (int j = k; j < kCoefficients; ++j) row[j] = at_end ? falling_factorial(j, k) : (j == k ? falling_factorial(j, k) : 0);
  return row;
}

void check_input(const std::vector<double>& knots, const std::vector<double>& values, const EndDerivatives& start,
                 const EndDerivatives& end) {
  if (knots.size() < 2) throw std::invalid_argument("minimum snap needs at least 2 knots, got " + std::to_string(knots.size()));
  if (values.size() != knots.size())
    throw std::invalid_argument("minimum snap has " + std::to_string(knots.size()) + " knots but " +
                                std::to_string(values.size()) + " values");
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i]) || !std::isfinite(values[i]))
      throw std::invalid_argument("minimum snap: knot " + std::to_string(i) + " is not finite");
    if (i > 0 && !(knots[i] > knots[i - 1]))
      throw std::invalid_argument("minimum snap: knot times must increase (knot " + std::to_string(i) + ")");
  }
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(start[k]) || !std::isfinite(end[k]))
      throw std::invalid_argument("minimum snap: an end derivative is not finite");
}

}  // namespace

PiecewisePolynomial::PiecewisePolynomial(std::vector<double> knots, std::vector<Coefficients> segments)
    : knots_(std::move(knots)), segments_(std::move(segments)) {
  if (knots_.size() != segments_.size() + 1 || segments_.empty())
    throw std::invalid_argument("a piecewise polynomial has one segment fewer than knots");
}

double PiecewisePolynomial::eval(double t, int order) const {
  if (order < 0 || order > kDegree) throw std::invalid_argument("derivative order " + std::to_string(order) + " of 0..7");
  t = std::clamp(t, knots_.front(), knots_.back());
  const auto it = std::upper_bound(knots_.begin() + 1, knots_.end() - 1, t);
  const std::size_t s = static_cast<std::size_t>(it - knots_.begin()) - 1;
  const double h = knots_[s + 1] - knots_[s];
  const double tau = (t - knots_[s]) / h;
  const Coefficients& c = segments_[s];
  double value = 0;  // Horner on the order-th derivative
  for (int j = kDegree; j >= order; --j) value = value * tau + c[j] * falling_factorial(j, order);
  return value / std::pow(h, order);
}

double PiecewisePolynomial::snap_cost() const {
  double cost = 0;
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    const double h = knots_[s + 1] - knots_[s];
    double integral = 0;  // ∫_0^1 (d⁴/dτ⁴)² dτ
    for (int a = 4; a < kCoefficients; ++a)
      for (int b = 4; b < kCoefficients; ++b)
        integral += segments_[s][a] * segments_[s][b] * falling_factorial(a, 4) * falling_factorial(b, 4) / (a + b - 7);
    cost += integral / std::pow(h, 7);  // dt = h dτ and each d/dt is d/dτ / h
  }
  return cost;
}

PiecewisePolynomial min_snap(const std::vector<double>& knots, const std::vector<double>& values,
                             const EndDerivatives& start, const EndDerivatives& end) {
  check_input(knots, values, start, end);
  const int m = static_cast<int>(knots.size()) - 1;
  const int size = kCoefficients * m;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
  int row = 0;
  const auto put = [&](int segment, const std::array<double, kCoefficients>& r, double scale) {
    for (int j = 0; j < kCoefficients; ++j)
      if (r[j] != 0) entries.emplace_back(row, kCoefficients * segment + j, r[j] * scale);
  };
  const auto h = [&](int s) { return knots[s + 1] - knots[s]; };
  for (int s = 0; s < m; ++s) {  // interpolation at both ends of every segment
    put(s, derivative_row(0, false), 1), rhs[row++] = values[s];
    put(s, derivative_row(0, true), 1), rhs[row++] = values[s + 1];
  }
  for (int k = 1; k <= 3; ++k) {  // end derivatives, in τ units (× h^k)
    put(0, derivative_row(k, false), 1), rhs[row++] = start[k - 1] * std::pow(h(0), k);
    put(m - 1, derivative_row(k, true), 1), rhs[row++] = end[k - 1] * std::pow(h(m - 1), k);
  }
  for (int s = 1; s < m; ++s)  // C^6 at interior knots: d^k/dt^k equal, scaled by h_s^k
    for (int k = 1; k <= 6; ++k) {
      const double ratio = h(s) / h(s - 1);
      put(s - 1, derivative_row(k, true), std::pow(ratio, k));
      put(s, derivative_row(k, false), -1);
      ++row;
    }
  Eigen::SparseMatrix<double> system(size, size);
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(system);
  if (lu.info() != Eigen::Success) throw std::invalid_argument("minimum snap: the knot times are degenerate");
  const Eigen::VectorXd c = lu.solve(rhs);
  std::vector<PiecewisePolynomial::Coefficients> segments(m);
  for (int s = 0; s < m; ++s)
    for (int j = 0; j < kCoefficients; ++j) segments[s][j] = c[kCoefficients * s + j];
  return PiecewisePolynomial(knots, std::move(segments));
}

}  // namespace modopt
