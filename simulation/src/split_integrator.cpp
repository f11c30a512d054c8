#include "split_integrator.hpp"

#include <algorithm>
#include <cmath>

namespace modopt::simulation {

SplitIntegrator::SplitIntegrator(Plant& plant, integrators::OdeSystem& ode, const integrators::Options& options)
    : plant_(plant), substeps_(options.split_substeps), y0_(plant.state_size()), q0_(Plant::quadrature_size()) {
  integrators::Options rk4 = options;
  rk4.kind = integrators::Kind::rk4;
  fallback_ = integrators::make_integrator(ode, rk4);
}

void SplitIntegrator::reset(double t0, const double* y0, const double* q0) {
  t0_ = t0;
  std::copy(y0, y0 + y0_.size(), y0_.begin());
  std::copy(q0, q0 + q0_.size(), q0_.begin());
}

bool SplitIntegrator::advance(double t_out, double* y, double* q) {
  std::copy(y0_.begin(), y0_.end(), y);
  std::copy(q0_.begin(), q0_.end(), q);
  if (plant_.advance_split(t0_, t_out - t0_, substeps_, y, q)) {
    split_steps_ += substeps_;
    split_nodes_ += 2L * substeps_ + 1;
    return std::all_of(y, y + y0_.size(), [](double v) { return std::isfinite(v); });
  }
  fallback_->reset(t0_, y0_.data(), q0_.data());
  return fallback_->advance(t_out, y, q);
}

integrators::Stats SplitIntegrator::stats() const {
  integrators::Stats s = fallback_->stats();
  s.steps += split_steps_;
  s.rhs_evals += split_nodes_;  // one module sweep per node, the cost of one RHS evaluation
  return s;
}

}  // namespace modopt::simulation
