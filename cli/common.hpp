#pragma once
// Shared pieces of the modopt subcommands: the options every command takes and JSON output.
#include "modopt/experiment/experiment.hpp"
#include "modopt/experiment/report.hpp"
#include "modopt/form.hpp"
#include "modopt/parameter_file.hpp"
#include "modopt/params.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/structure.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace modopt::cli {

struct FormOptions {
  std::string form;
  bool json = false;
};

// Registers --form (required unless an experiment file may give it) and --json on a subcommand.
void add_form_options(CLI::App& app, FormOptions& options, bool required = true);

// Module parameters and gains from defaults, optionally overridden by --params FILE
// (parameter_file.hpp).
struct ParamOptions {
  std::string params_file;
  std::string payload;  // --payload FILE or LIST (payload.hpp)
};
// over_experiment: the command takes --experiment too, and --params' help says how they combine.
void add_param_options(CLI::App& app, ParamOptions& options, bool over_experiment = false);
ParameterSet load_parameters(const ParamOptions& options);

// Options shared by simulate and search, each set only when given: it then overrides the
// experiment file's setting (or the library's default, experiment.hpp). A scheme-specific one
// given to a scheme that does not use it is refused rather than silently dropped.
struct SimulationCliOptions {
  std::optional<std::string> trajectory, integrator, allocator;
  std::optional<double> rate_hz, rel_tol, abs_tol, rk4_step_s;
  std::optional<int> split_substeps;
  std::optional<double> dock_limit;
  std::optional<double> cage_height_m, magnet_pull_n, magnet_friction;  // over the module parameters' dock
  bool dock_loads = false;
  std::vector<const CLI::Option*> flight;  // those only a flight uses (all but --allocator)
};
void add_simulation_options(CLI::App& app, SimulationCliOptions& options);

// --experiment FILE (experiment.hpp) and --print-experiment, and the footer listing every setting
// of an experiment file.
struct ExperimentCliOptions {
  std::string file;
  bool print = false;
};
void add_experiment_options(CLI::App& app, ExperimentCliOptions& options);
// The experiment of the file over `defaults` (or the defaults) with --form, --params (a file
// changes what it names, a preset replaces the module parameters and gains whole), --wrenches and
// the simulation options given on the command line over it, not yet validated: the command sets
// its own options over it and validates the whole once. Refused at once: a flight option given to
// a wrench-set task, an integrator's option given to an integrator that does not use it (given
// explicitly, even at its default). needs_form false: the command chooses the forms.
experiment::Experiment merged_experiment(const ExperimentCliOptions& file, const FormOptions& form,
                                         const ParamOptions& params, const SimulationCliOptions& sim,
                                         experiment::Experiment defaults, bool needs_form,
                                         const std::optional<std::string>& wrenches);
// validate(e), its refusal prefixed with the experiment file's name when there is one: the
// settings it names may be the file's.
void validate_merged(const experiment::Experiment& e, const ExperimentCliOptions& file,
                     void (*validate)(const experiment::Experiment&));
// merged_experiment over the library's defaults, validated.
experiment::Experiment cli_experiment(const ExperimentCliOptions& file, const FormOptions& form,
                                      const ParamOptions& params, const SimulationCliOptions& sim,
                                      bool needs_form = true, const std::optional<std::string>& wrenches = {});

// The form with the parameters and the --payload of `params`.
Structure load_structure(const FormOptions& form, const ParameterSet& parameters, const ParamOptions& params);

// A run that went but did not succeed (infeasible, none found): exit code 1, not an error.
class NegativeOutcome : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes j to stdout, pretty and newline-terminated.
void print_json(const nlohmann::json& j);
// JSON for doubles that may be infinite or NaN (JSON has neither): null.
using experiment::number_or_null;

}  // namespace modopt::cli
