// `modopt loads`: fly one configuration and report the load on every dock (docs/dock_loads.md):
// peak utilisation per dock and when, peak force and moment per straight cut, the worst dock.
#include "commands.hpp"
#include "common.hpp"
#include "modopt/errors.hpp"
#include "modopt/output_file.hpp"
#include "modopt/simulation/dock_load_recorder.hpp"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>

namespace modopt::cli {
namespace {

struct LoadsOptions {
  FormOptions form;
  ParamOptions params;
  SimulationCliOptions sim;
  std::string config, out;
  bool overwrite = false;
};

std::string dock_name(const Structure& s, const Dock& d) {
  const Cell a = s.form().cells[d.first], b = s.form().cells[d.second];
  return std::to_string(d.first) + "-" + std::to_string(d.second) + " (" + std::to_string(a.col) + "," +
         std::to_string(a.row) + ")-(" + std::to_string(b.col) + "," + std::to_string(b.row) + ")";
}

std::string cut_name(const Cut& c) {
  return std::string(c.between_columns ? "between columns " : "between rows ") + std::to_string(c.index) + " and " +
         std::to_string(c.index + 1);
}

nlohmann::json to_json(const Structure& s, const simulation::DockLoadRecorder& rec) {
  nlohmann::json docks = nlohmann::json::array(), cuts = nlohmann::json::array();
  for (std::size_t e = 0; e < rec.docks().size(); ++e) {
    const Dock& d = rec.docks()[e];
    const auto& p = rec.dock_peaks()[e];
    docks.push_back({{"modules", {d.first, d.second}},
                     {"cells", {{s.form().cells[d.first].col, s.form().cells[d.first].row},
                                {s.form().cells[d.second].col, s.form().cells[d.second].row}}},
                     {"peak_utilisation", p.utilisation},
                     {"time_s", p.time_s},
                     {"wrench_at_peak", {p.wrench[0], p.wrench[1], p.wrench[2], p.wrench[3], p.wrench[4], p.wrench[5]}}});
  }
  for (std::size_t c = 0; c < rec.cuts().size(); ++c) {
    const auto& p = rec.cut_peaks()[c];
    cuts.push_back({{"line", cut_name(rec.cuts()[c])},
                    {"docks", rec.cuts()[c].docks.size()},
                    {"peak_force_n", p.force_n},
                    {"force_time_s", p.force_time_s},
                    {"peak_moment_n_m", p.moment_n_m},
                    {"moment_time_s", p.moment_time_s}});
  }
  const int worst = rec.worst_dock();
  return {{"docks", docks}, {"cuts", cuts}, {"worst_dock", worst < 0 ? nlohmann::json() : nlohmann::json(worst)},
          {"peak_utilisation", rec.peak_utilisation()}};
}

void run(const LoadsOptions& o) {
  const experiment::Experiment e = cli_experiment({}, o.form, o.params, o.sim);
  const Structure s(load_form(e.form), e.module);
  const Config k = parse_config(o.config, s.size());
  const auto trajectory = load_trajectory(e.trajectory);
  const simulation::Options& options = e.simulation;
  const DockParams& dock = options.docks;
  std::unique_ptr<AtomicFile> csv;  // in place only once complete (output_file.hpp)
  if (!o.out.empty()) {
    csv = std::make_unique<AtomicFile>(o.out, o.overwrite);
    csv->stream() << std::setprecision(10) << "t_s";
    for (const Dock& d : docks_of(s)) csv->stream() << ",dock_" << d.first << "_" << d.second;
    csv->stream() << '\n';
  }
  simulation::DockLoadRecorder rec(s, k, dock, [&](double t, const std::vector<double>& u) {
    if (!csv) return;
    csv->stream() << t;
    for (const double v : u) csv->stream() << ',' << v;
    csv->stream() << '\n';
  });
  simulation::Simulator sim(s, *trajectory, options);
  const simulation::Result r = sim.run(k, std::numeric_limits<double>::infinity(), &rec);
  if (csv) csv->commit();
  nlohmann::json j = to_json(s, rec);
  j["outcome"] = to_string(r.outcome);
  j["reason"] = r.reason;
  j["simulated_time_s"] = r.time_reached_s;
  j["config"] = o.config;
  j["trajectory"] = trajectory->name();
  j["dock_parameters"] = {{"cage_height_m", dock.cage_height_m}, {"magnet_pull_n", dock.magnet_pull_n},
                          {"magnet_friction", dock.magnet_friction}};
  if (o.form.json) {
    print_json(j);
  } else {
    std::cout << "dock loads of " << o.config << " on " << s.form().name << " along " << trajectory->name() << ": "
              << to_string(r.outcome) << (r.reason.empty() ? "" : " (" + r.reason + ")") << " over " << r.time_reached_s
              << " s\n";
    const int worst = rec.worst_dock();
    if (worst < 0) {
      std::cout << "  a single module has no docks\n";
    } else {
      std::cout << std::setprecision(4) << "  worst dock        " << dock_name(s, rec.docks()[worst]) << ": utilisation "
                << rec.peak_utilisation() << " at t = " << rec.dock_peaks()[worst].time_s << " s"
                << (rec.peak_utilisation() >= 1 ? "  (opens)" : "") << "\n  dock  modules (cells)              peak   at t (s)\n";
      std::vector<int> order(rec.docks().size());
      for (std::size_t e = 0; e < order.size(); ++e) order[e] = static_cast<int>(e);
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return rec.dock_peaks()[a].utilisation > rec.dock_peaks()[b].utilisation;
      });
      for (const int e : order)
        std::cout << "  " << std::left << std::setw(5) << e << std::setw(28) << dock_name(s, rec.docks()[e]) << std::right
                  << std::setw(7) << rec.dock_peaks()[e].utilisation << std::setw(10) << rec.dock_peaks()[e].time_s << '\n';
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
  auto* cmd = app.add_subcommand("loads", "fly one configuration and report the load on every dock (docs/dock_loads.md)");
  add_form_options(*cmd, opt->form);
  add_param_options(*cmd, opt->params);
  add_simulation_options(*cmd, opt->sim);
  cmd->add_option("--config", opt->config, "configuration bit string, character i = k_i")->required();
  cmd->add_option("--out", opt->out, "write every dock's utilisation at each control update to this CSV file");
  cmd->add_flag("--overwrite", opt->overwrite, "replace an existing --out file");
  cmd->callback([opt]() { run(*opt); });
}

}  // namespace modopt::cli
