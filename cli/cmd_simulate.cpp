// `modopt simulate`: fly one configuration along a trajectory; time series CSV and a summary.
#include "commands.hpp"
#include "common.hpp"
#include "margins_text.hpp"
#include "modopt/experiment/report.hpp"
#include "modopt/search/results_file.hpp"
#include "modopt/simulation/simulator.hpp"
#include "outcome_text.hpp"

#include "modopt/errors.hpp"
#include "modopt/output_file.hpp"

#include <Eigen/Geometry>
#include <iomanip>
#include <iostream>
#include <memory>

namespace modopt::cli {
namespace {

constexpr const char* kSeriesMagic = "# modopt simulate time series v1";

struct SimulateOptions {
  FormOptions form;
  ParamOptions params;
  SimulationCliOptions sim;
  ExperimentCliOptions experiment;
  std::string config, out;
  bool overwrite = false;
};

// Writes the stamp, then one CSV row per control update (columns: docs/simulate_output.md).
class CsvSeries final : public simulation::Observer {
 public:
  CsvSeries(std::ostream& out, const search::ResultsStamp& stamp, int n) : out_(out) {
    out_ << kSeriesMagic << '\n' << search::stamp_text(stamp);
    out_
        << "t_s,ref_x_m,ref_y_m,ref_z_m,x_m,y_m,z_m,qw,qx,qy,qz,attitude_error_rad,fx_n,fy_n,fz_n,mx_n_m,my_n_m,mz_n_m";
    for (int i = 0; i < n; ++i) out_ << ",thrust_" << i << "_n";
    for (int i = 0; i < n; ++i) out_ << ",roll_" << i << "_rad";
    out_ << ",effort_n_s\n" << std::setprecision(10);
  }
  void on_sample(const simulation::Sample& s) override {
    out_ << s.t;
    for (int i = 0; i < 3; ++i) out_ << ',' << s.reference.position[i];
    for (int i = 0; i < 3; ++i) out_ << ',' << s.state.position[i];
    const Eigen::Quaterniond q(s.state.attitude);  // S -> W
    out_ << ',' << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z();
    out_ << ',' << s.attitude_error_rad;
    for (int i = 0; i < 6; ++i) out_ << ',' << s.wrench[i];
    for (double v : s.thrust) out_ << ',' << v;
    for (double v : s.roll) out_ << ',' << v;
    out_ << ',' << s.effort << '\n';
  }

 private:
  std::ostream& out_;
};

// Position and attitude errors; `when` qualifies them for a run that stopped early.
void print_tracking(const simulation::Result& r, const std::string& when) {
  std::cout << "  position error    rms " << r.rms_position_error_m * 100 << " cm, max " << r.max_position_error_m * 100
            << " cm" << when << "\n  attitude error    max " << r.max_attitude_error_rad * 180 / M_PI << " deg" << when
            << '\n';
}

void run(const SimulateOptions& o) {
  experiment::Experiment e = cli_experiment(o.experiment, o.form, o.params, o.sim);
  if (!o.config.empty()) e.config = o.config;
  if (!e.wrenches.empty())
    throw std::invalid_argument(
        "simulate flies a trajectory; the --experiment file's \"wrenches\" is a wrench-set "
        "task, which modopt search takes");
  if (!o.experiment.print && e.config.empty())
    throw std::invalid_argument("--config is required (or an --experiment file's \"config\")");
  // Each check of the run, --print-experiment's too: it refuses what the run refuses.
  const Structure s = experiment::make_structure(e);
  const Config k = e.config.empty() ? Config{} : parse_config(e.config, s.size());
  const auto trajectory = load_trajectory(e.trajectory);
  e = experiment::as_run(std::move(e), s);
  const simulation::Options& options = e.simulation;
  simulation::require_task_spans_a_control_period(*trajectory, options);
  if (o.experiment.print) {
    std::cout << experiment::experiment_to_json(e);
    return;
  }
  simulation::Simulator sim(s, *trajectory, options);
  std::unique_ptr<AtomicFile> csv;  // in place only once complete
  std::unique_ptr<CsvSeries> series;
  if (!o.out.empty()) {
    csv = std::make_unique<AtomicFile>(o.out, o.overwrite);
    series = std::make_unique<CsvSeries>(csv->stream(), experiment::flight_stamp(s, e.config, *trajectory, options),
                                         s.size());
  }
  const simulation::Result r = sim.run(k, std::numeric_limits<double>::infinity(), series.get());
  if (csv) csv->commit();
  const nlohmann::json summary = experiment::to_json(r, s, k, *trajectory, options);
  if (o.form.json) {
    print_json(summary);
  } else {
    std::cout << "configuration " << e.config << " on " << s.form().name << " along " << trajectory->name() << ": "
              << to_string(r.outcome) << (r.reason.empty() ? "" : " (" + r.reason + ")") << '\n'
              << std::setprecision(6);
    if (r.completed()) {
      std::cout << "  effort            " << r.effort_n_s << " N s over " << r.time_reached_s << " s\n";
      print_tracking(r, "");
    } else {
      // Nothing here may read as a result: the effort is partial, the errors are those of the time flown.
      std::cout << "  outcome           " << to_string(r.outcome) << " at t = " << r.time_reached_s << " s of "
                << trajectory->duration_s() << " s\n"
                << "  effort            none (the run did not complete); partial effort " << r.partial_effort_n_s
                << " N s over the " << r.time_reached_s << " s flown\n";
      if (r.time_reached_s > 0) print_tracking(r, " over the time flown");
      else std::cout << "  tracking          none: nothing was flown\n";
      if (summary["static_reasons"].empty())
        print_within_static_bounds(std::cout, "configuration " + e.config + "'s", /*wrench_set=*/false,
                                   "the outcome above says what stopped the run");
      print_static_reasons(std::cout, summary["static_reasons"]);
    }
    std::cout << "  wall time         " << r.wall_time_s * 1e3 << " ms (allocation " << r.allocation_time_s * 1e3
              << " ms, integration " << r.integration_time_s * 1e3 << " ms), " << r.integrator_stats.rhs_evals
              << " rhs evaluations\n"
              << "  " << options.integrator.describe() << ", allocator " << allocation::to_string(options.allocator)
              << ", " << options.control_rate_hz << " Hz, n = " << s.size() << ", m = " << s.params().mass_kg << " kg"
              << (s.payload().empty() ? "" : " + payload " + format_number(s.payload().mass_kg()) + " kg")
              << ", g = " << s.params().gravity_m_s2 << " m/s^2\n";
    print_margins(std::cout, r, s.params());
  }
  if (!r.completed()) throw NegativeOutcome(std::string("run ") + to_string(r.outcome));
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto opt = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "fly one configuration along a trajectory (closed loop, Fig. 4)");
  add_form_options(*cmd, opt->form, /*required=*/false);
  add_param_options(*cmd, opt->params, /*over_experiment=*/true);
  add_experiment_options(*cmd, opt->experiment);
  add_simulation_options(*cmd, opt->sim);
  cmd->add_option("--config", opt->config,
                  "configuration bit string, character i = k_i (required unless in --experiment)");
  cmd->add_option("--out", opt->out, "write the time series (one row per control update) to this CSV file");
  cmd->add_flag("--overwrite", opt->overwrite, "replace an existing --out file");
  cmd->callback([opt]() { run(*opt); });
}

}  // namespace modopt::cli
