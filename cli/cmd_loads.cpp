// `modopt loads`: fly one configuration and report the load on every dock (docs/dock_loads.md):
// peak utilisation per dock and when, peak force and moment per straight cut, the worst dock.
#include "commands.hpp"
#include "common.hpp"
#include "modopt/errors.hpp"
#include "modopt/experiment/dock_flight.hpp"
#include "modopt/experiment/report.hpp"
#include "modopt/output_file.hpp"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

namespace modopt::cli {
namespace {

constexpr const char* kSeriesMagic = "# modopt loads time series v1";

struct LoadsOptions {
  FormOptions form;
  ParamOptions params;
  SimulationCliOptions sim;
  std::string config, out;
  bool overwrite = false;
};

using experiment::cut_name;
using experiment::dock_name;

void run(const LoadsOptions& o) {
  const experiment::Experiment e = cli_experiment({}, o.form, o.params, o.sim);
  const Structure s = experiment::make_structure(e);
  const Config k = parse_config(o.config, s.size());
  const auto trajectory = load_trajectory(e.trajectory);
  const simulation::Options& options = e.simulation;
  const DockParams& dock = s.params().dock;  // --params' dock with the magnet flags over it (common.cpp)
  const experiment::DockFlight flight = experiment::fly_with_dock_loads(s, k, *trajectory, options, dock);
  const simulation::DockLoadRecorder& rec = *flight.recorder;
  const simulation::Result& r = flight.result;
  if (!o.out.empty()) {
    AtomicFile csv(o.out, o.overwrite);  // in place only once complete (output_file.hpp)
    // simulate --out's stamp, and the magnets always (the module line has them only off their defaults).
    search::ResultsStamp stamp = experiment::flight_stamp(s, o.config, *trajectory, options);
    stamp.fields.push_back({"dock", dock.describe()});
    csv.stream() << kSeriesMagic << '\n' << search::stamp_text(stamp) << std::setprecision(10) << "t_s";
    for (const Dock& d : rec.docks()) csv.stream() << ",dock_" << d.first << "_" << d.second;
    csv.stream() << '\n';
    const experiment::DockSeries& series = *flight.series;
    for (std::size_t j = 0; j < series.times_s.size(); ++j) {
      csv.stream() << series.times_s[j];
      for (std::size_t e = 0; e < rec.docks().size(); ++e)
        csv.stream() << ',' << series.utilisation[j * rec.docks().size() + e];
      csv.stream() << '\n';
    }
    csv.commit();
  }
  if (o.form.json) {
    print_json(experiment::loads_to_json(s, k, *trajectory, flight, dock));
  } else {
    std::cout << "dock loads of " << o.config << " on " << s.form().name << " along " << trajectory->name() << ": "
              << to_string(r.outcome) << (r.reason.empty() ? "" : " (" + r.reason + ")") << " over " << r.time_reached_s
              << " s\n";
    const int worst = rec.worst_dock();
    if (worst < 0) {
      std::cout << "  a single module has no docks\n";
    } else if (rec.samples() == 0) {
      std::cout << "  dock loads        none: nothing was flown\n";
    } else {
      std::cout << std::setprecision(4) << "  worst dock        " << dock_name(s, rec.docks()[worst])
                << ": utilisation " << rec.peak_utilisation() << " at t = " << rec.dock_peaks()[worst].time_s << " s"
                << (rec.peak_utilisation() >= 1 ? "  (opens)" : "")
                << "\n  dock  modules (cells)              peak   at t (s)\n";
      std::vector<int> order(rec.docks().size());
      for (std::size_t e = 0; e < order.size(); ++e) order[e] = static_cast<int>(e);
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return rec.dock_peaks()[a].utilisation > rec.dock_peaks()[b].utilisation; });
      for (const int e : order)
        std::cout << "  " << std::left << std::setw(5) << e << std::setw(28) << dock_name(s, rec.docks()[e])
                  << std::right << std::setw(7) << rec.dock_peaks()[e].utilisation << std::setw(10)
                  << rec.dock_peaks()[e].time_s << '\n';
      std::cout << "  cut                            docks  peak force (N)  peak moment (N m)\n";
      for (std::size_t c = 0; c < rec.cuts().size(); ++c)
        std::cout << "  " << std::left << std::setw(31) << cut_name(rec.cuts()[c]) << std::right << std::setw(5)
                  << rec.cuts()[c].docks.size() << std::setw(16) << rec.cut_peaks()[c].force_n << std::setw(19)
                  << rec.cut_peaks()[c].moment_n_m << '\n';
      std::cout << "  magnets: pull " << dock.magnet_pull_n << " N, friction " << dock.magnet_friction
                << ", cage height " << dock.cage_height_m << " m (docs/dock_loads.md)\n";
    }
  }
  if (!r.completed()) throw NegativeOutcome(std::string("run ") + to_string(r.outcome));
}

}  // namespace

void register_loads(CLI::App& app) {
  auto opt = std::make_shared<LoadsOptions>();
  auto* cmd =
      app.add_subcommand("loads", "fly one configuration and report the load on every dock (docs/dock_loads.md)");
  add_form_options(*cmd, opt->form);
  add_param_options(*cmd, opt->params);
  add_simulation_options(*cmd, opt->sim);
  cmd->add_option("--config", opt->config, "configuration bit string, character i = k_i")->required();
  cmd->add_option("--out", opt->out, "write every dock's utilisation at each control update to this CSV file");
  cmd->add_flag("--overwrite", opt->overwrite, "replace an existing --out file");
  cmd->callback([opt]() { run(*opt); });
}

}  // namespace modopt::cli
