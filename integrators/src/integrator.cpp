#include "modopt/integrators/integrator.hpp"

#include "cvode_integrator.hpp"
#include "rk4_integrator.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace modopt::integrators {
namespace {

// Every digit a double needs to read back the same: describe() stamps result files.
std::string full_precision(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

}  // namespace

void Options::validate() const {
  if (!(std::isfinite(rel_tol) && rel_tol > 0)) throw std::invalid_argument("integrator rel_tol must be positive");
  if (!(std::isfinite(abs_tol) && abs_tol > 0)) throw std::invalid_argument("integrator abs_tol must be positive");
  if (!(std::isfinite(rk4_step_s) && rk4_step_s > 0)) throw std::invalid_argument("rk4 step must be positive");
  if (rk4_step_s < kMinRk4Step)  // far below the roll loop's time scale (ms); a typo would run for days
    throw std::invalid_argument("rk4 step " + full_precision(rk4_step_s) + " s is below the limit of " +
                                full_precision(kMinRk4Step) + " s");
  if (initial_step_s && !(std::isfinite(*initial_step_s) && *initial_step_s > 0))
    throw std::invalid_argument("integrator initial step must be positive (unset: CVODE estimates it)");
  if (max_steps < 1) throw std::invalid_argument("integrator max_steps must be at least 1");
}

std::string Options::describe() const {
  if (kind == Kind::rk4) return "rk4 h=" + full_precision(rk4_step_s);
  const char* solver = adams_fixed_point && method == Method::adams ? "fixedpoint"
                       : linear_solver == LinearSolver::dense       ? "dense"
                       : linear_solver == LinearSolver::klu         ? "klu"
                                                                    : "auto";
  return std::string("cvode-") + (method == Method::adams ? "adams" : "bdf") + '-' + solver +
         " rtol=" + full_precision(rel_tol) + " atol=" + full_precision(abs_tol);
}

std::unique_ptr<Integrator> make_integrator(OdeSystem& system, const Options& options) {
  options.validate();
  if (options.kind == Kind::rk4) return std::make_unique<Rk4Integrator>(system, options);
  return make_cvode_integrator(system, options);
}

}  // namespace modopt::integrators
