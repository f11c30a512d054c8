// `modopt search`: find the configuration with the least effort (paper Sec. IV).
#include "commands.hpp"
#include "common.hpp"
#include "progress_meter.hpp"
#include "search_estimate.hpp"
#include "search_world.hpp"
#include "modopt/search/results_file.hpp"
#include "modopt/search/search.hpp"

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <thread>
#include <unistd.h>

namespace modopt::cli {
namespace {

constexpr double kAnnounceSeconds = 10;  // a search expected to take longer says so first

int machine_cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

struct SearchCliOptions {
  FormOptions form;
  ParamOptions params;
  SimulationCliOptions sim;
  std::string wrenches, method = search::to_string(search::Options{}.method), out;
  double rank_tol = kDefaultRankTol;
  int threads = 0;
  bool threads_given = false;  // if not: the cores, shared among the ranks of an MPI job on this machine
  bool resume = false, overwrite = false, quiet = false;
};

// Everything one process searches with, validated before any results file is touched.
struct SearchInputs {
  std::unique_ptr<Structure> structure;
  std::unique_ptr<Trajectory> trajectory;
  std::unique_ptr<search::Evaluator> evaluator;
  search::Options options;
};

search::WorkerTask set_up(const SearchCliOptions& o, int ranks_on_node, SearchInputs& in) {
  const ParameterSet parameters = load_parameters(o.params);
  in.structure = std::make_unique<Structure>(load_structure(o.form, parameters));
  const Structure& s = *in.structure;
  search::Options& so = in.options;
  so.method = search::parse_method(o.method);
  so.threads = o.threads_given ? o.threads : std::max(1, machine_cores() / std::max(1, ranks_on_node));
  so.rank_tol = o.rank_tol;
  so.validate();
  if (!o.wrenches.empty()) {
    const simulation::Options sim = simulation_options(o.sim, parameters);
    in.evaluator = search::make_wrench_set_evaluator(s, search::load_wrench_set(o.wrenches), sim.allocator,
                                                     o.wrenches, sim.allocation);
  } else {
    in.trajectory = load_trajectory(o.sim.trajectory);
    in.evaluator = search::make_simulate_evaluator(s, *in.trajectory, simulation_options(o.sim, parameters));
  }
  std::string stamp;
  for (const auto& [key, value] : search::make_stamp(s, *in.evaluator, so).fields) stamp += key + ": " + value + "\n";
  // Compared among the ranks too, though not in the file: an --out given only to a rank other
  // than 0 would otherwise write nothing and say nothing.
  stamp += "results file (--out, written by rank 0 alone): " + (o.out.empty() ? std::string("none") : o.out) +
           (o.resume ? " --resume" : "") + (o.overwrite ? " --overwrite" : "") + "\n";
  return {&s, in.evaluator.get(), so.rank_tol, so.threads, stamp};
}

std::string duration_text(double seconds) {
  char buf[48];
  if (seconds < 120) std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  else if (seconds < 7200) std::snprintf(buf, sizeof buf, "%.1f min", seconds / 60);
  else if (seconds < 172800) std::snprintf(buf, sizeof buf, "%.1f h", seconds / 3600);
  else std::snprintf(buf, sizeof buf, "%.1f days", seconds / 86400);
  return buf;
}

void lead(const SearchCliOptions& o, SearchInputs& in, search::RemoteWorkers* remote) {
  const Structure& s = *in.structure;
  search::Options so = in.options;
  so.remote = remote;
  std::unique_ptr<search::ResultsWriter> writer;
  if (!o.out.empty()) {
    writer = std::make_unique<search::ResultsWriter>(o.out, search::make_stamp(s, *in.evaluator, so), o.resume,
                                                     o.overwrite);
    so.resume_from = [&writer](const search::RowVisitor& visit) { writer->for_each_row(visit); };
    so.on_row = [&writer](const search::Row& r) { writer->write(r); };
  }
  if (!o.quiet) {
    // Threads beyond this machine's cores add no speed.
    const auto estimate = estimate_search(s, *in.evaluator, so, writer ? writer->resumed_rows() : 0,
                                          std::min(so.threads, machine_cores()) + (remote ? remote->threads() : 0),
                                          kAnnounceSeconds);
    if (estimate.seconds() > kAnnounceSeconds)
      std::fprintf(stderr, "modopt search: about %s: %.0f configurations at %.3g ms each on %d workers\n",
                   duration_text(estimate.seconds()).c_str(), estimate.configurations, 1e3 * estimate.seconds_each,
                   estimate.workers);
  }
  ProgressMeter meter;
  if (!o.quiet && isatty(STDERR_FILENO)) so.on_progress = [&meter](const search::Progress& p) { meter.update(p); };
  const search::Result r = search::run_search(s, *in.evaluator, so);
  meter.finish();
  const auto& evaluator = in.evaluator;
  if (o.form.json) {
    print_json({{"best_config", r.best_config.empty() ? nlohmann::json() : nlohmann::json(r.best_config)},
                {"best_effort", r.best_config.empty() ? nlohmann::json() : nlohmann::json(r.best_effort)},
                {"method", search::to_string(r.method)}, {"configurations_total", r.configurations_total},
                {"configurations_considered", r.configurations_considered},
                {"configurations_simulated", r.configurations_simulated}, {"pruned_singular", r.pruned_singular},
                {"pruned_bound", r.pruned_bound}, {"control_steps", r.control_steps},
                {"wall_time_s", r.wall_time_s}, {"threads", so.threads},
                {"workers", so.threads + (remote ? remote->threads() : 0)}, {"form", s.form().name},
                {"task", evaluator->signature()}});
  } else {
    std::cout << std::left << std::setw(18) << search::to_string(r.method) << std::setw(14) << s.form().name.substr(0, s.form().name.find(' ')).substr(0, 13)
              << std::setw(std::max<std::size_t>(12, r.best_config.size() + 2))
              << (r.best_config.empty() ? "none" : r.best_config) << std::right << std::setw(12) << std::setprecision(6)
              << (r.best_config.empty() ? 0.0 : r.best_effort) << std::setw(10) << r.configurations_total
              << std::setw(10) << r.configurations_simulated << std::setw(9) << r.pruned_singular << std::setw(9)
              << r.pruned_bound << std::setw(11) << r.control_steps << std::setw(10) << std::setprecision(3)
              << r.wall_time_s << '\n';
  }
  if (r.best_config.empty()) throw NegativeOutcome("no configuration completed the task");
}

void run(const SearchCliOptions& o) {
  SearchInputs in;
  run_search_world([&](int ranks_on_node) { return set_up(o, ranks_on_node, in); },
                   [&](search::RemoteWorkers* remote) { lead(o, in, remote); });
}

}  // namespace

void register_search(CLI::App& app) {
  auto opt = std::make_shared<SearchCliOptions>();
  auto* cmd = app.add_subcommand("search", "find the configuration with the least control effort (Sec. IV)");
  add_form_options(*cmd, opt->form);
  add_param_options(*cmd, opt->params);
  const std::vector<CLI::Option*> flight_options = add_simulation_options(*cmd, opt->sim);
  cmd->add_option("--wrenches", opt->wrenches, "task as a CSV of wrenches fx,fy,fz,mx,my,mz (instead of a trajectory)");
  cmd->add_option("--method", opt->method, "search method: " + join_names(search::method_names()))
      ->capture_default_str();
  cmd->add_option("--rank-tol", opt->rank_tol, "relative singular-value tolerance of rank(S(k)) (the -rank methods)")
      ->capture_default_str();
  auto* threads = cmd->add_option(
      "--threads", opt->threads, "worker threads of this process (default: the cores, shared among the MPI ranks on this machine)");
  auto* out = cmd->add_option("--out", opt->out, "CSV of every configuration considered, written as known");
  auto* resume = cmd->add_flag("--resume", opt->resume, "continue an interrupted search in --out")->needs(out);
  cmd->add_flag("--overwrite", opt->overwrite, "replace an existing --out file")->needs(out)->excludes(resume);
  cmd->add_flag("--quiet", opt->quiet, "no progress bar and no time estimate");
  cmd->callback([opt, threads, out, flight_options]() {
    opt->threads_given = threads->count() > 0;
    if (out->count() && opt->out.empty()) throw std::invalid_argument("--out needs a file name");
    if (!opt->wrenches.empty())  // a wrench set is allocated, not flown
      for (const CLI::Option* flight : flight_options)
        if (flight->count())
          throw std::invalid_argument(flight->get_name() + " is not used by a wrench-set task (--wrenches)");
    run(*opt);
  });
}

}  // namespace modopt::cli
