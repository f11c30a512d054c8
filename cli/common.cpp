#include "common.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <utility>

namespace modopt::cli {

void add_form_options(CLI::App& app, FormOptions& options, bool required) {
  app.add_option("--form", options.form,
                 "form: a .json or picture file, or a spec line:N, rect:RxC, square:N, ring:N, corner:N")
      ->required(required);
  app.add_flag("--json", options.json, "print one JSON object on stdout");
}

void add_param_options(CLI::App& app, ParamOptions& options, bool over_experiment) {
  std::string keys;
  for (const FieldDoc& d : field_docs(ParameterSet{})) keys += (keys.empty() ? "" : ", ") + d.name;
  std::string presets;
  for (const ParameterPreset& p : parameter_presets()) presets += (presets.empty() ? "" : ", ") + std::string(p.name);
  app.add_option(
      "--params", options.params_file,
      "a preset (" + presets +
          "; docs/conventions.md) or a JSON file overriding module parameters and gains, by name (\"controller.kp\" is "
          "{\"controller\": {\"kp\": ...}}" +
          (over_experiment ? "; over an --experiment a file changes only what it names, a preset replaces them all"
                           : "") +
          "): " + keys);
  app.add_option("--payload", options.payload,
                 "point masses carried: a JSON file (or the list itself) [{\"mass_kg\": 0.02, \"cell\": [col, row] or "
                 "\"position_m\": [x, y, 0], \"inertia_kg_m2\": [Ixx, Iyy, Izz]}, ...] (docs/payload.md)");
}

ParameterSet load_parameters(const ParamOptions& options) {
  return options.params_file.empty() ? ParameterSet{} : load_parameter_file(options.params_file);
}

namespace {

// The help of an option from its field (fields.hpp): "description [unit] (default D, in R)".
std::string help_in(const std::vector<FieldDoc>& docs, const std::string& name) {
  for (const FieldDoc& d : docs)
    if (d.name == name)
      return d.description + (d.unit.empty() ? "" : " [" + d.unit + "]") + " (" + d.name + ", default " +
             d.default_value +
             (d.range.empty()    ? ""
              : d.kind == "name" ? ": " + d.range
                                 : ", in " + d.range) +
             ")";
  throw std::logic_error("no field " + name);
}
std::string help_of(const std::string& name) {
  static const std::vector<FieldDoc> docs = field_docs(simulation::Options{});
  return help_in(docs, name);
}
// A module parameter's option: it overrides --params (or the experiment file's module).
std::string module_help_of(const std::string& name) {
  static const std::vector<FieldDoc> docs = field_docs(ModuleParams{});
  return help_in(docs, name) + ", over --params";
}

}  // namespace

void add_simulation_options(CLI::App& app, SimulationCliOptions& o) {
  std::vector<const CLI::Option*>& flight = o.flight;
  flight.push_back(
      app.add_option("--trajectory", o.trajectory,
                     "lissajous, lissajous-paper, hover, helix, yaw (NAME:SECONDS sets the duration), a JSON file "
                     "(waypoints too) or a CSV of samples (docs/trajectories.md) (default lissajous)"));
  flight.push_back(app.add_option("--integrator", o.integrator, help_of("integrator")));
  app.add_option("--allocator", o.allocator, help_of("allocator"));
  flight.push_back(app.add_option("--rate", o.rate_hz, help_of("control_rate_hz")));
  flight.push_back(app.add_option("--rtol", o.rel_tol, help_of("rel_tol")));
  flight.push_back(app.add_option("--atol", o.abs_tol, help_of("abs_tol")));
  flight.push_back(app.add_option("--rk4-step", o.rk4_step_s, help_of("rk4_step_s")));
  flight.push_back(app.add_option("--split-substeps", o.split_substeps, help_of("split_substeps")));
  flight.push_back(app.add_flag("--dock-loads", o.dock_loads, help_of("dock_loads")));
  flight.push_back(app.add_option("--dock-limit", o.dock_limit, help_of("dock_limit")));
  // The magnets are module parameters: the dock-aware allocation uses them in a wrench-set task too.
  app.add_option("--cage-height-m", o.cage_height_m, module_help_of("dock.cage_height_m"));
  app.add_option("--magnet-pull-n", o.magnet_pull_n, module_help_of("dock.magnet_pull_n"));
  app.add_option("--magnet-friction", o.magnet_friction, module_help_of("dock.magnet_friction"));
}

void add_experiment_options(CLI::App& app, ExperimentCliOptions& o) {
  app.add_option("--experiment", o.file,
                 "JSON file of a whole experiment (the settings below; a relative path in it is the file's "
                 "directory's); options given here override it");
  app.add_flag("--print-experiment", o.print,
               "print the effective experiment as JSON, its paths absolute, and exit (for --experiment)");
  app.footer("Settings of an --experiment file (a dotted name is a nested object; docs/parameters.md):\n" +
             field_help(field_docs(experiment::Experiment{})));
}

experiment::Experiment merged_experiment(const ExperimentCliOptions& file, const FormOptions& form,
                                         const ParamOptions& params, const SimulationCliOptions& o,
                                         experiment::Experiment defaults, bool needs_form,
                                         const std::optional<std::string>& wrenches) {
  experiment::Experiment e =
      file.file.empty() ? std::move(defaults) : experiment::read_experiment_file(file.file, std::move(defaults));
  if (!form.form.empty()) e.form = form.form;
  if (!params.params_file.empty()) {
    const ParameterSet p =
        load_parameter_file(params.params_file, {e.module, e.simulation.gains, e.simulation.roll_gains});
    e.module = p.module, e.simulation.gains = p.controller, e.simulation.roll_gains = p.roll;
  }
  if (!params.payload.empty()) e.payload = params.payload;
  if (wrenches) e.wrenches = *wrenches;
  if (!e.wrenches.empty())  // a wrench set is allocated, not flown
    for (const CLI::Option* flight : o.flight)
      if (flight->count())
        throw std::invalid_argument(flight->get_name() + " is not used by a wrench-set task (" +
                                    (wrenches ? "--wrenches" : "the --experiment file's \"wrenches\"") + ")");
  if (needs_form && e.form.empty())
    throw std::invalid_argument("--form is required (or an --experiment file's \"form\")");
  simulation::IntegratorOptions& integrator = e.simulation.integrator;
  if (o.trajectory) e.trajectory = *o.trajectory;
  if (o.integrator) integrator.scheme = simulation::parse_scheme(*o.integrator);
  if (o.allocator) e.simulation.allocator = allocation::parse_backend(*o.allocator);
  if (o.rate_hz) e.simulation.control_rate_hz = *o.rate_hz;
  std::vector<std::string> given;  // the field names of the scheme-specific options given
  if (o.rel_tol) given.push_back("rel_tol"), integrator.settings.rel_tol = *o.rel_tol;
  if (o.abs_tol) given.push_back("abs_tol"), integrator.settings.abs_tol = *o.abs_tol;
  if (o.rk4_step_s) given.push_back("rk4_step_s"), integrator.settings.rk4_step_s = *o.rk4_step_s;
  if (o.split_substeps) given.push_back("split_substeps"), integrator.split_substeps = *o.split_substeps;
  simulation::refuse_unused(integrator.scheme, given);
  if (o.dock_loads) e.simulation.dock_loads = true;
  if (o.dock_limit) e.simulation.dock_limit = o.dock_limit;
  if (o.cage_height_m) e.module.dock.cage_height_m = *o.cage_height_m;
  if (o.magnet_pull_n) e.module.dock.magnet_pull_n = *o.magnet_pull_n;
  if (o.magnet_friction) e.module.dock.magnet_friction = *o.magnet_friction;
  return e;
}

experiment::Experiment cli_experiment(const ExperimentCliOptions& file, const FormOptions& form,
                                      const ParamOptions& params, const SimulationCliOptions& sim, bool needs_form,
                                      const std::optional<std::string>& wrenches) {
  experiment::Experiment e = merged_experiment(file, form, params, sim, {}, needs_form, wrenches);
  validate_merged(e, file, [](const experiment::Experiment& merged) { merged.validate(); });
  return e;
}

void validate_merged(const experiment::Experiment& e, const ExperimentCliOptions& file,
                     void (*validate)(const experiment::Experiment&)) {
  try {
    validate(e);
  } catch (const std::invalid_argument& error) {
    if (file.file.empty()) throw;
    throw std::invalid_argument(file.file + " (with the options given over it): " + error.what());
  }
}

Structure load_structure(const FormOptions& form, const ParameterSet& parameters, const ParamOptions& params) {
  return Structure(load_form(form.form), parameters.module,
                   params.payload.empty() ? Payload{} : load_payload(params.payload));
}

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << '\n'; }

}  // namespace modopt::cli
