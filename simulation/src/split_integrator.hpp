#pragma once
// The split scheme behind the integrator interface: Plant::advance_split for each hold period,
// and the full-RHS RK4 for a period in which a rotor saturates (the roll loop is then nonlinear).
#include "modopt/integrators/integrator.hpp"
#include "modopt/plant.hpp"

#include <memory>
#include <vector>

namespace modopt::simulation {

class SplitIntegrator final : public integrators::Integrator {
 public:
  SplitIntegrator(Plant& plant, integrators::OdeSystem& ode, const integrators::Options& options);
  void reset(double t0, const double* y0, const double* q0) override;
  bool advance(double t_out, double* y, double* q) override;
  integrators::Stats stats() const override;
  const std::string& message() const override { return fallback_->message(); }

 private:
  Plant& plant_;
  int substeps_;
  std::unique_ptr<integrators::Integrator> fallback_;
  double t0_ = 0;
  std::vector<double> y0_, q0_;
  long split_steps_ = 0, split_nodes_ = 0;
};

}  // namespace modopt::simulation
