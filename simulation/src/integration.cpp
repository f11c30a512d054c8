#include "modopt/simulation/integration.hpp"

#include "split_stepper.hpp"

#include <stdexcept>

namespace modopt::simulation {

void IntegratorOptions::validate() const {
  settings.validate();
  if (split_substeps < 1 || split_substeps > 1000) throw std::invalid_argument("split substeps must lie in [1, 1000]");
}

integrators::Options IntegratorOptions::full_rhs() const {
  using integrators::Kind, integrators::LinearSolver, integrators::Method;
  integrators::Options o = settings;
  o.kind = scheme == Scheme::split || scheme == Scheme::rk4 ? Kind::rk4 : Kind::cvode;
  o.method = scheme == Scheme::cvode_bdf ? Method::bdf : Method::adams;
  o.adams_fixed_point = scheme == Scheme::cvode;
  o.linear_solver = scheme == Scheme::cvode_dense ? LinearSolver::dense
                    : scheme == Scheme::cvode_klu ? LinearSolver::klu
                                                  : LinearSolver::automatic;
  return o;
}

std::string IntegratorOptions::describe() const {
  const std::string full = full_rhs().describe();
  if (scheme != Scheme::split) return full;
  return "split substeps=" + std::to_string(split_substeps) + " (" + full + " where rotors saturate)";
}

std::unique_ptr<integrators::Integrator> make_plant_integrator(PlantOde& ode, const IntegratorOptions& options) {
  options.validate();
  if (options.scheme == Scheme::split)
    return std::make_unique<SplitIntegrator>(ode, options.full_rhs(), options.split_substeps);
  return integrators::make_integrator(ode, options.full_rhs());
}

}  // namespace modopt::simulation
