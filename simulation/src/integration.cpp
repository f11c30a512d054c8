#include "modopt/simulation/integration.hpp"

#include "split_stepper.hpp"

#include <stdexcept>

namespace modopt::simulation {

namespace {

// The schemes that use a setting, as refusals name them; a setting not listed is used by all.
struct Users {
  const char* field;
  bool (*uses)(Scheme);
  const char* text;
};

bool cvode(Scheme s) { return s != Scheme::split && s != Scheme::rk4; }

const Users kUsers[] = {
    {"rel_tol", cvode, "the cvode integrators"},
    {"abs_tol", cvode, "the cvode integrators"},
    {"initial_step_s", cvode, "the cvode integrators"},
    {"max_steps", cvode, "the cvode integrators"},
    {"klu_from_states", [](Scheme s) { return s == Scheme::cvode_bdf; }, "cvode-bdf (dense or KLU by size)"},
    {"rk4_step_s", [](Scheme s) { return !cvode(s); }, "rk4, and split in the control periods where a rotor saturates"},
    {"split_substeps", [](Scheme s) { return s == Scheme::split; }, "split"},
};

}  // namespace

bool scheme_uses(Scheme scheme, const std::string& name) {
  for (const Users& u : kUsers)
    if (name == u.field) return u.uses(scheme);
  return true;
}

void refuse_unused(Scheme scheme, const std::vector<std::string>& given) {
  for (const std::string& name : given)
    for (const Users& u : kUsers)
      if (name == u.field && !u.uses(scheme))
        throw std::invalid_argument(name + " is not used by integrator " + to_string(scheme) + "; it applies to " +
                                    u.text);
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
