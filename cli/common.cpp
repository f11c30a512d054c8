#include "common.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace modopt::cli {

void add_form_options(CLI::App& app, FormOptions& options) {
  app.add_option("--form", options.form,
                 "form: a .json or picture file, or a spec line:N, rect:RxC, square:N, ring:N, corner:N")
      ->required();
  app.add_flag("--json", options.json, "print one JSON object on stdout");
}

void add_param_options(CLI::App& app, ParamOptions& options) {
  std::string keys;
  for (const FieldDoc& d : field_docs(ParameterSet{})) keys += (keys.empty() ? "" : ", ") + d.name;
  app.add_option("--params", options.params_file,
                 "JSON file overriding module parameters and gains, by name (\"controller.kp\" is "
                 "{\"controller\": {\"kp\": ...}}): " + keys);
}

ParameterSet load_parameters(const ParamOptions& options) {
  return options.params_file.empty() ? ParameterSet{} : load_parameter_file(options.params_file);
}

namespace {

// The help of an option from its field (fields.hpp): "description [unit] (default D, in R)".
std::string help_of(const std::string& name) {
  static const std::vector<FieldDoc> docs = field_docs(simulation::Options{});
  for (const FieldDoc& d : docs)
    if (d.name == name)
      return d.description + (d.unit.empty() ? "" : " [" + d.unit + "]") + " (" + d.name + ", default " +
             d.default_value + (d.range.empty() ? "" : d.kind == "name" ? ": " + d.range : ", in " + d.range) + ")";
  throw std::logic_error("no simulation field " + name);
}

}  // namespace

std::vector<CLI::Option*> add_simulation_options(CLI::App& app, SimulationCliOptions& o) {
  std::vector<CLI::Option*> flight;
  flight.push_back(
      app.add_option("--trajectory", o.trajectory,
                     "lissajous, lissajous-paper, hover, helix, yaw (NAME:SECONDS sets the duration) or a JSON file")
          ->capture_default_str());
  flight.push_back(app.add_option("--integrator", o.integrator, help_of("integrator")));
  app.add_option("--allocator", o.allocator, help_of("allocator"));
  flight.push_back(app.add_option("--rate", o.rate_hz, help_of("control_rate_hz")));
  flight.push_back(app.add_option("--rtol", o.rel_tol, help_of("rel_tol")));
  flight.push_back(app.add_option("--atol", o.abs_tol, help_of("abs_tol")));
  flight.push_back(app.add_option("--rk4-step", o.rk4_step_s, help_of("rk4_step_s")));
  flight.push_back(app.add_option("--split-substeps", o.split_substeps, help_of("split_substeps")));
  return flight;
}

simulation::Options simulation_options(const SimulationCliOptions& o, const ParameterSet& parameters) {
  simulation::Options s;
  s.gains = parameters.controller;
  s.roll_gains = parameters.roll;
  const simulation::Scheme scheme = simulation::parse_scheme(o.integrator);
  std::vector<std::string> given;  // the field names of the scheme-specific options given
  if (o.rel_tol) given.push_back("rel_tol");
  if (o.abs_tol) given.push_back("abs_tol");
  if (o.rk4_step_s) given.push_back("rk4_step_s");
  if (o.split_substeps) given.push_back("split_substeps");
  simulation::refuse_unused(scheme, given);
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
