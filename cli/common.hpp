#pragma once
// Shared pieces of the modopt subcommands: the options every command takes and JSON output.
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

// Registers --form (required) and --json on a subcommand.
void add_form_options(CLI::App& app, FormOptions& options);

// Module parameters and gains from defaults, optionally overridden by --params FILE
// (parameter_file.hpp).
struct ParamOptions {
  std::string params_file;
};
void add_param_options(CLI::App& app, ParamOptions& options);
ParameterSet load_parameters(const ParamOptions& options);

// Options shared by simulate and search.
// Defaults are the library's, so that the command line and code cannot drift apart.
struct SimulationCliOptions {
  std::string trajectory = "lissajous";
  std::string integrator = to_string(simulation::IntegratorOptions{}.scheme);
  std::string allocator = allocation::to_string(allocation::kDefaultBackend);
  double rate_hz = simulation::Options{}.control_rate_hz;
  // Set only when given: each is used by some schemes, and one given to a scheme that does not
  // use it is refused rather than silently dropped.
  std::optional<double> rel_tol, abs_tol, rk4_step_s;
  std::optional<int> split_substeps;
};
// Returns the options that only a flight uses (all but --allocator), which a wrench-set task refuses.
std::vector<CLI::Option*> add_simulation_options(CLI::App& app, SimulationCliOptions& options);
// Validated simulation options; throws std::invalid_argument naming the bad value.
simulation::Options simulation_options(const SimulationCliOptions& options, const ParameterSet& parameters);

Structure load_structure(const FormOptions& form, const ParameterSet& parameters);

// A run that went but did not succeed (infeasible, none found): exit code 1, not an error.
class NegativeOutcome : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes j to stdout, pretty and newline-terminated.
void print_json(const nlohmann::json& j);
// JSON for doubles that may be infinite or NaN (JSON has neither): null.
nlohmann::json number_or_null(double x);

}  // namespace modopt::cli
