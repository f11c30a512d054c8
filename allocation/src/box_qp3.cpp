#include "box_qp3.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace modopt::allocation {
namespace {
// Largest number of step doublings when bracketing the line-search root.
constexpr int kMaxExpansions = 60;
constexpr int kMaxLineSearch = 60;
}  // namespace

void BoxQp3::set(const Eigen::Matrix<double, 3, Eigen::Dynamic>& b, double lo, double hi) {
  b_ = b;
  lo_ = lo;
  hi_ = hi;
  const auto n = b.cols();
  s_.resize(n);
  x_.resize(n);
  g_.resize(n);
  col_scale_ = std::max(1.0, b.cwiseAbs().maxCoeff());
  // residual_limit's floor for this part: one rounding unit of n forces at the larger bound. A
  // subnormal wrench, relative to itself alone, is never met.
  resolution_floor_ =
      std::numeric_limits<double>::epsilon() * static_cast<double>(n) * std::max(std::abs(lo), std::abs(hi));
  lambda_.setZero();
  set_interior();
  set_unreachable();
}

double BoxQp3::slope(double t, double dtw) const {
  double sum = 0;
  for (Eigen::Index i = 0; i < g_.size(); ++i) sum += g_[i] * clip(s_[i] + t * g_[i]);
  return sum - dtw;
}

bool BoxQp3::is_farkas_direction(const Eigen::Vector3d& d, const Eigen::Vector3d& w, double farkas_tol) {
  double at_infinity = -d.dot(w);  // σ(d) − wᵀd
  for (Eigen::Index i = 0; i < b_.cols(); ++i) {
    const double g = b_.col(i).dot(d);
    g_[i] = g;
    at_infinity += g > 0 ? g * hi_ : (g < 0 ? g * lo_ : 0.0);
  }
  return at_infinity < -farkas_tol * d.lpNorm<1>();
}

Outcome BoxQp3::solve(const Eigen::Vector3d& w, double wrench_scale, double rel_tol, int max_iterations,
                      int& iterations, const InteriorFound* found) {
  iterations = 0;
  if (found && take_interior(*found)) return Outcome::completed;
  const Eigen::Index n = b_.cols();
  const double sqrt_terms = std::sqrt(static_cast<double>(n) + 1.0);
  // The residual is measured against the wrench asked for and the terms that make it up (what
  // rounding can resolve), never against the bounds: with a huge force limit, a bound-relative
  // test accepted x = 0 for any wrench. Only the Farkas test, whose support function sums terms
  // of the size of the bounds, keeps the bounds in its scale.
  wrench_scale = std::max(wrench_scale, w.cwiseAbs().maxCoeff());
  const double farkas_tol = rel_tol * std::max({wrench_scale, std::abs(lo_), std::abs(hi_)}) * col_scale_ * sqrt_terms;
  if (!found && solve_interior(w, wrench_scale, rel_tol * sqrt_terms)) return Outcome::completed;
  for (iterations = 0; iterations < max_iterations; ++iterations) {
    Eigen::Vector3d r = w, terms = Eigen::Vector3d::Zero();
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto bi = b_.col(i);
      const double s = bi.dot(lambda_);
      s_[i] = s;
      x_[i] = clip(s);
      r.noalias() -= x_[i] * bi;
      terms.noalias() += std::abs(x_[i]) * bi.cwiseAbs();
      if (s >= lo_ && s <= hi_) h.noalias() += bi * bi.transpose();  // free (kinks count as free)
    }
    const double residual_tol =
        std::max(rel_tol * std::max(wrench_scale, terms.maxCoeff()), resolution_floor_) * sqrt_terms;
    if (r.cwiseAbs().maxCoeff() <= residual_tol) return Outcome::completed;
    // What no x changes is out of the step; once the rest is met, it is the certificate.
    const Eigen::Vector3d unreachable_r = unreachable(r);
    r -= unreachable_r;
    if (unreachable_r != Eigen::Vector3d::Zero() && r.cwiseAbs().maxCoeff() <= residual_tol) return Outcome::infeasible;

    // Newton direction; a singular free set (rank-deficient S(k), or all at bounds) is regularised.
    Eigen::LLT<Eigen::Matrix3d> llt(h);
    const double min_pivot = 1e-12 * (h.trace() + col_scale_ * col_scale_);
    if (llt.info() != Eigen::Success || llt.matrixLLT().diagonal().minCoeff() < std::sqrt(min_pivot)) {
      if (free_null_certifies(h, r, w, farkas_tol)) return Outcome::infeasible;
      llt.compute(h + min_pivot * Eigen::Matrix3d::Identity());
    }
    Eigen::Vector3d d = llt.solve(r);
    // A wrench near the largest double overflows the step; only its direction matters here.
    if (!d.allFinite()) d = llt.solve(r / r.cwiseAbs().maxCoeff());
    d -= unreachable(d);  // the rounding of r's projection off the axes, which 1/μ would amplify
    const double dtw = d.dot(w);
    if (is_farkas_direction(d, w, farkas_tol)) return Outcome::infeasible;

    // Exact line search: φ' is monotone and piecewise linear, φ'(0) = −dᵀr < 0.
    const double d0 = -d.dot(r);
    double lo_t = 0, lo_v = d0, hi_t = 1, hi_v = slope(1.0, dtw);
    int expansions = 0;
    while (hi_v < 0 && expansions++ < kMaxExpansions) {
      lo_t = hi_t, lo_v = hi_v;
      hi_t *= 2;
      hi_v = slope(hi_t, dtw);
    }
    if (hi_v < 0) return Outcome::infeasible;  // only on the boundary of the reachable set
    double t = hi_t;
    if (hi_v > 0) {
      const double stop = 1e-3 * std::abs(d0);
      int side = 0;  // Illinois: halve a stale end's value so the bracket shrinks from both sides
      for (int k = 0; k < kMaxLineSearch; ++k) {
        t = (lo_t * hi_v - hi_t * lo_v) / (hi_v - lo_v);  // secant: exact on one linear piece
        const double v = slope(t, dtw);
        if (std::abs(v) <= stop) break;
        if (v < 0) {
          lo_t = t, lo_v = v;
          if (side == -1) hi_v *= 0.5;
          side = -1;
        } else {
          hi_t = t, hi_v = v;
          if (side == 1) lo_v *= 0.5;
          side = 1;
        }
      }
    }
    lambda_ += t * d;
  }
  return Outcome::iteration_limit;
}

}  // namespace modopt::allocation
