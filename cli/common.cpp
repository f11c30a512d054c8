#include "common.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace modopt::cli {

void add_form_options(CLI::App& app, FormOptions& options) {
  app.add_option("--form", options.form,
                 "form: a .json or picture file, or a spec line:N, rect:RxC, square:N, ring:N, corner:N")
      ->required();
  app.add_flag("--json", options.json, "print one JSON object on stdout");
}

void add_param_options(CLI::App& app, ParamOptions& options) {
  app.add_option("--params", options.params_file,
                 "JSON file overriding module parameters (mass_kg, roll_inertia_kg_m2, spacing_m, "
                 "rotor_offset_m, rotor_force_max_n, roll_limit_rad, gravity_m_s2, inertia_kg_m2) and "
                 "gains (\"controller\": {kp, kd, kr, komega}, \"roll\": {kp, kd})");
}

ParameterSet load_parameters(const ParamOptions& options) {
  return options.params_file.empty() ? ParameterSet{} : load_parameter_file(options.params_file);
}

namespace {
std::string shortest(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
}
}  // namespace

std::vector<CLI::Option*> add_simulation_options(CLI::App& app, SimulationCliOptions& o) {
  std::vector<CLI::Option*> flight;
  flight.push_back(
      app.add_option("--trajectory", o.trajectory,
                     "lissajous, lissajous-paper, hover, helix, yaw (NAME:SECONDS sets the duration), a JSON file (waypoints too) or a CSV of samples (docs/trajectories.md)")
          ->capture_default_str());
  flight.push_back(app.add_option("--integrator", o.integrator,
                                  join_names(simulation::scheme_names()) +
                                      " (split: exact roll loops + RK4 per control period)")
                       ->capture_default_str());
  app.add_option("--allocator", o.allocator, "allocation backend: " + join_names(allocation::backend_names()))
      ->capture_default_str();
  flight.push_back(app.add_option("--rate", o.rate_hz, "control rate in Hz (zero-order hold)")->capture_default_str());
  const simulation::IntegratorOptions defaults;
  flight.push_back(app.add_option("--rtol", o.rel_tol,
                                  "cvode*: relative tolerance (default " + shortest(defaults.settings.rel_tol) + ")"));
  flight.push_back(app.add_option("--atol", o.abs_tol,
                                  "cvode*: absolute tolerance (default " + shortest(defaults.settings.abs_tol) + ")"));
  flight.push_back(app.add_option("--rk4-step", o.rk4_step_s,
                                  "rk4: step in seconds, at least " + shortest(integrators::kMinRk4Step) +
                                      "; split: the step only in control periods where a rotor saturates (default " +
                                      shortest(defaults.settings.rk4_step_s) + ")"));
  flight.push_back(app.add_option("--split-substeps", o.split_substeps,
                                  "split: rigid-body RK4 steps per control period (default " +
                                      std::to_string(defaults.split_substeps) + ")"));
  return flight;
}

namespace {
// A scheme-specific option given to a scheme that does not use it would change nothing.
void refuse_unused(const char* option, bool given, bool used, simulation::Scheme scheme, const char* users) {
  if (given && !used)
    throw std::invalid_argument(std::string(option) + " is not used by --integrator " + to_string(scheme) +
                                "; it applies to " + users);
}
}  // namespace

simulation::Options simulation_options(const SimulationCliOptions& o, const ParameterSet& parameters) {
  simulation::Options s;
  s.gains = parameters.controller;
  s.roll_gains = parameters.roll;
  using simulation::Scheme;
  const Scheme scheme = simulation::parse_scheme(o.integrator);
  const bool cvode = scheme != Scheme::split && scheme != Scheme::rk4;
  refuse_unused("--rtol", o.rel_tol.has_value(), cvode, scheme, "the cvode integrators");
  refuse_unused("--atol", o.abs_tol.has_value(), cvode, scheme, "the cvode integrators");
  refuse_unused("--rk4-step", o.rk4_step_s.has_value(), !cvode, scheme,
                "rk4, and split in the control periods where a rotor saturates");
  refuse_unused("--split-substeps", o.split_substeps.has_value(), scheme == Scheme::split, scheme, "split");
  s.integrator.scheme = scheme;
  if (o.rel_tol) s.integrator.settings.rel_tol = *o.rel_tol;
  if (o.abs_tol) s.integrator.settings.abs_tol = *o.abs_tol;
  if (o.rk4_step_s) s.integrator.settings.rk4_step_s = *o.rk4_step_s;
  if (o.split_substeps) s.integrator.split_substeps = *o.split_substeps;
  s.allocator = allocation::parse_backend(o.allocator);
  s.control_rate_hz = o.rate_hz;
  s.validate();
  return s;
}

Structure load_structure(const FormOptions& form, const ParameterSet& parameters) {
  return Structure(load_form(form.form), parameters.module);
}

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << '\n'; }

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

}  // namespace modopt::cli
