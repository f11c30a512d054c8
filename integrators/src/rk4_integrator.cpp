#include "rk4_integrator.hpp"

#include <algorithm>
#include <cmath>

namespace modopt::integrators {
namespace {

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

Rk4Integrator::Rk4Integrator(OdeSystem& system, const Options& options) : sys_(system), options_(options) {
  const int n = system.size(), nq = system.quadrature_size();
  y_.resize(n);
  q_.resize(nq);
  tmp_.resize(n);
  for (int s = 0; s < 4; ++s) k_[s].resize(n), kq_[s].resize(nq);
}

void Rk4Integrator::reset(double t0, const double* y0, const double* q0) {
  t_ = t0;
  std::copy(y0, y0 + y_.size(), y_.begin());
  std::copy(q0, q0 + q_.size(), q_.begin());
}

Outcome Rk4Integrator::advance(double t_out, double* y, double* q) {
  message_.clear();
  const std::size_t n = y_.size(), nq = q_.size();
  const long steps = rk4_steps(t_out - t_, options_.rk4_step_s);
  const double h = (t_out - t_) / steps;
  static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0};
  for (long step = 0; step < steps; ++step) {
    for (int s = 0; s < 4; ++s) {
      const double* ys = y_.data();
      if (s > 0) {
        for (std::size_t i = 0; i < n; ++i) tmp_[i] = y_[i] + c[s] * h * k_[s - 1][i];
        ys = tmp_.data();
      }
      sys_.rhs_and_quadratures(t_ + c[s] * h, ys, k_[s].data(), kq_[s].data());
      ++stats_.rhs_evals;
    }
    for (std::size_t i = 0; i < n; ++i) y_[i] += h / 6 * (k_[0][i] + 2 * k_[1][i] + 2 * k_[2][i] + k_[3][i]);
    for (std::size_t i = 0; i < nq; ++i) q_[i] += h / 6 * (kq_[0][i] + 2 * kq_[1][i] + 2 * kq_[2][i] + kq_[3][i]);
    ++stats_.steps;
    // A non-finite derivative makes the state non-finite: one check per step finds both.
    if (!all_finite(y_) || !all_finite(q_)) {
      message_ = "rk4: non-finite state or derivative in the step from t = " + std::to_string(t_) + " s";
      return Outcome::integrator_failure;
    }
    t_ = step + 1 == steps ? t_out : t_ + h;
  }
  std::copy(y_.begin(), y_.end(), y);
  std::copy(q_.begin(), q_.end(), q);
  return Outcome::completed;
}

}  // namespace modopt::integrators
