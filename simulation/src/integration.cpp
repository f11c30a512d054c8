#include "modopt/simulation/integration.hpp"

#include "split_stepper.hpp"

#include <algorithm>
#include <cmath>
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

double roll_loop_rate(const RollGains& g) {
  // λ² + kd λ + kp = 0: complex roots of modulus √kp, or real ones, the larger
  // kd/2 (1 + √(1 − kp/(kd/2)²)), written so that no square overflows.
  const double half = g.kd / 2;
  if (half < std::sqrt(g.kp)) return std::sqrt(g.kp);
  return half * (1 + std::sqrt(std::max(0.0, 1 - g.kp / half / half)));
}

double IntegratorOptions::rk4_step_for(const RollGains& gains) const {
  return std::min(settings.rk4_step_s, roll_step_bound / roll_loop_rate(gains));
}

integrators::Options IntegratorOptions::full_rhs(const RollGains& gains) const {
  integrators::Options o = full_rhs();
  o.rk4_step_s = rk4_step_for(gains);
  return o;
}

void IntegratorOptions::refuse_unresolvable(const RollGains& gains) const {
  if (scheme != Scheme::split && scheme != Scheme::rk4) return;
  const double step = rk4_step_for(gains);
  if (step >= integrators::kMinRk4Step) return;
  throw std::invalid_argument("roll_gains kp = " + format_number(gains.kp) + ", kd = " + format_number(gains.kd) +
                              ": the roll loop's fastest mode, |lambda| = " + format_number(roll_loop_rate(gains)) +
                              " 1/s, needs RK4 steps of at most " + format_number(step) +
                              " s (|lambda| h <= " + format_number(roll_step_bound) + "), below the shortest, " +
                              format_number(integrators::kMinRk4Step) + " s; integrator " + to_string(scheme) +
                              " takes RK4 steps" + (scheme == Scheme::split ? " where rotors saturate" : "") +
                              ": lower roll.kp and roll.kd or use cvode-bdf");
}

std::string IntegratorOptions::describe() const {
  const std::string full = full_rhs().describe();
  if (scheme != Scheme::split) return full;
  return "split substeps=" + std::to_string(split_substeps) + " (" + full + " where rotors saturate)";
}

std::unique_ptr<integrators::Integrator> make_plant_integrator(PlantOde& ode, const IntegratorOptions& options) {
  options.validate();
  if (options.scheme == Scheme::split)
    return std::make_unique<SplitIntegrator>(ode, options.full_rhs(ode.plant().roll_gains()), options.split_substeps);
  return integrators::make_integrator(ode, options.full_rhs(ode.plant().roll_gains()));
}

}  // namespace modopt::simulation
