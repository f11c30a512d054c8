#pragma once
// Classical fixed-step RK4. Steps of at most rk4_step_s land exactly on every t_out;
// quadratures use the same stages, so both are fourth order. A non-finite state or quadrature
// after a step ends the advance as a failure.
#include "modopt/integrators/integrator.hpp"

#include <vector>

namespace modopt::integrators {

class Rk4Integrator final : public Integrator {
 public:
  Rk4Integrator(OdeSystem& system, const Options& options);
  void reset(double t0, const double* y0, const double* q0) override;
  Outcome advance(double t_out, double* y, double* q) override;
  const std::string& message() const override { return message_; }
  Stats stats() const override { return stats_; }

 private:
  OdeSystem& sys_;
  Options options_;
  double t_ = 0;
  std::vector<double> y_, q_, k_[4], kq_[4], tmp_;
  std::string message_;
  Stats stats_;
};

}  // namespace modopt::integrators
