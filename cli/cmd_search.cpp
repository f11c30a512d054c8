// `modopt search`: find the configuration with the least effort (paper Sec. IV).
#include "commands.hpp"
#include "common.hpp"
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

struct SearchCliOptions {
  FormOptions form;
  ParamOptions params;
  SimulationCliOptions sim;
  std::string wrenches, method = search::to_string(search::Options{}.method), out;
  double rank_tol = kDefaultRankTol;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool resume = false, overwrite = false, quiet = false;
};

void print_progress(const search::Progress& p) {
  const double rate = p.elapsed_s > 0 ? p.done / p.elapsed_s : 0;
  const double left = rate > 0 ? (p.total - p.done) / rate : 0;
  std::fprintf(stderr, "\r%ld/%ld  %.1f cfg/s  %.0f s left  best %s %.6g   ", p.done, p.total, rate, left,
               p.best_config.empty() ? "-" : p.best_config.c_str(), p.best_effort);
  if (p.done == p.total) std::fprintf(stderr, "\n");
}

void run(const SearchCliOptions& o) {
  // Everything is validated before the results file is touched.
  const ParameterSet parameters = load_parameters(o.params);
  const Structure s = load_structure(o.form, parameters);
  std::unique_ptr<search::Evaluator> evaluator;
  std::unique_ptr<Trajectory> trajectory;
  search::Options so;
  so.method = search::parse_method(o.method);
  so.threads = o.threads;
  so.rank_tol = o.rank_tol;
  so.validate();
  if (!o.wrenches.empty()) {
    const simulation::Options sim = simulation_options(o.sim, parameters);
    evaluator = search::make_wrench_set_evaluator(s, search::load_wrench_set(o.wrenches), sim.allocator, o.wrenches,
                                                  sim.allocation);
  } else {
    trajectory = load_trajectory(o.sim.trajectory);
    evaluator = search::make_simulate_evaluator(s, *trajectory, simulation_options(o.sim, parameters));
  }
  std::unique_ptr<search::ResultsWriter> writer;
  if (!o.out.empty()) {
    writer = std::make_unique<search::ResultsWriter>(o.out, search::make_stamp(s, *evaluator, so), o.resume,
                                                     o.overwrite);
    so.resume_rows = writer->rows();
    so.on_row = [&writer](const search::Row& r) { writer->write(r); };
  } else if (o.resume) {
    throw std::invalid_argument("--resume needs --out FILE");
  }
  if (!o.quiet && isatty(STDERR_FILENO)) so.on_progress = print_progress;
  const search::Result r = search::run_search(s, *evaluator, so);
  if (o.form.json) {
    print_json({{"best_config", r.best_config.empty() ? nlohmann::json() : nlohmann::json(r.best_config)},
                {"best_effort", r.best_config.empty() ? nlohmann::json() : nlohmann::json(r.best_effort)},
                {"method", search::to_string(r.method)}, {"configurations_total", r.configurations_total},
                {"configurations_considered", r.configurations_considered},
                {"configurations_simulated", r.configurations_simulated}, {"pruned_singular", r.pruned_singular},
                {"pruned_bound", r.pruned_bound}, {"control_steps", r.control_steps},
                {"wall_time_s", r.wall_time_s}, {"threads", o.threads}, {"form", s.form().name},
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

}  // namespace

void register_search(CLI::App& app) {
  auto opt = std::make_shared<SearchCliOptions>();
  auto* cmd = app.add_subcommand("search", "find the configuration with the least control effort (Sec. IV)");
  add_form_options(*cmd, opt->form);
  add_param_options(*cmd, opt->params);
  add_simulation_options(*cmd, opt->sim);
  cmd->add_option("--wrenches", opt->wrenches, "task as a CSV of wrenches fx,fy,fz,mx,my,mz (instead of a trajectory)");
  cmd->add_option("--method", opt->method, "search method: " + join_names(search::method_names()))
      ->capture_default_str();
  cmd->add_option("--rank-tol", opt->rank_tol, "relative singular-value tolerance of rank(S(k)) (the -rank methods)")
      ->capture_default_str();
  cmd->add_option("--threads", opt->threads, "worker threads (default: all cores)")->capture_default_str();
  cmd->add_option("--out", opt->out, "CSV of every configuration considered, written as known");
  cmd->add_flag("--resume", opt->resume, "continue an interrupted search in --out");
  cmd->add_flag("--overwrite", opt->overwrite, "replace an existing --out file");
  cmd->add_flag("--quiet", opt->quiet, "no progress bar");
  cmd->callback([opt]() { run(*opt); });
}

}  // namespace modopt::cli
