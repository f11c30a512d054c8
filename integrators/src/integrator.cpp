#include "modopt/integrators/integrator.hpp"

#include "cvode_integrator.hpp"
#include "rk4_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace modopt::integrators {

long rk4_steps(double interval, double h) { return std::max(1L, static_cast<long>(std::ceil(interval / h - 1e-9))); }

std::string Options::describe() const {
  if (kind == Kind::rk4) return "rk4 h=" + full_precision(rk4_step_s);
  const char* solver = adams_fixed_point && method == Method::adams ? "fixedpoint"
                       : linear_solver == LinearSolver::dense       ? "dense"
                       : linear_solver == LinearSolver::klu         ? "klu"
                                                                    : "auto";
  std::string text = std::string("cvode-") + (method == Method::adams ? "adams" : "bdf") + '-' + solver +
                     " rtol=" + full_precision(rel_tol) + " atol=" + full_precision(abs_tol) +
                     " initial_step_s=" + (initial_step_s ? full_precision(*initial_step_s) : "unset") +
                     " max_steps=" + std::to_string(max_steps);
  if (linear_solver == LinearSolver::automatic && !(adams_fixed_point && method == Method::adams))
    text += " klu_from_states=" + std::to_string(klu_from_states);
  return text;
}

std::unique_ptr<Integrator> make_integrator(OdeSystem& system, const Options& options) {
  options.validate();
  if (options.kind == Kind::rk4) return std::make_unique<Rk4Integrator>(system, options);
  return make_cvode_integrator(system, options);
}

}  // namespace modopt::integrators
