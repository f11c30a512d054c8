// `modopt search`: find the configuration with the least effort (paper Sec. IV).
#include "commands.hpp"
#include "common.hpp"
#include "modopt/experiment/report.hpp"
#include "modopt/experiment/run.hpp"
#include "modopt/search/search.hpp"
#include "outcome_text.hpp"
#include "progress_meter.hpp"
#include "search_estimate.hpp"
#include "search_top.hpp"
#include "search_world.hpp"

#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>

namespace modopt::cli {
namespace {

constexpr double kAnnounceSeconds = 10;  // a search expected to take longer says so first

struct SearchCliOptions {
  FormOptions form;
  ParamOptions params;
  SimulationCliOptions sim;
  ExperimentCliOptions experiment;
  std::optional<std::string> wrenches, method;
  std::optional<double> rank_tol;
  std::optional<long> budget;
  std::optional<int> threads;
  std::optional<int> top;
  std::string out;
  bool resume = false, overwrite = false, quiet = false;
};

// The experiment of the file and the options given, validated once they are all over it;
// threads: --threads, else the file's, else the cores, shared among the ranks of an MPI job on
// this machine.
experiment::Experiment search_experiment(const SearchCliOptions& o, int ranks_on_node) {
  experiment::Experiment defaults;
  defaults.search.threads = std::max(1, experiment::machine_cores() / std::max(1, ranks_on_node));
  experiment::Experiment e =
      merged_experiment(o.experiment, o.form, o.params, o.sim, defaults, /*needs_form=*/true, o.wrenches);
  if (o.method) e.search.method = search::parse_method(*o.method);
  if (o.rank_tol) e.search.rank_tol = *o.rank_tol;
  if (o.budget) e.search.budget = *o.budget;
  if (o.threads) e.search.threads = *o.threads;
  validate_merged(e, o.experiment, experiment::validate_search);
  return e;
}

// Everything one process searches with, validated before any results file is touched. Every file
// is read here once: a pipe (--params <(...)) gives its text to the first reading only.
search::WorkerTask set_up(const SearchCliOptions& o, int ranks_on_node, experiment::PreparedSearch& in,
                          simulation::Options& flight) {
  const experiment::Experiment e = search_experiment(o, ranks_on_node);
  flight = e.simulation;
  in = experiment::prepare_search(e);
  std::string stamp;
  for (const auto& [key, value] : in.stamp().fields) stamp += key + ": " + value + "\n";
  // Compared among the ranks too, though not in the file: an --out given only to a rank other
  // than 0 would otherwise write nothing and say nothing.
  stamp += "results file (--out, written by rank 0 alone): " + (o.out.empty() ? std::string("none") : o.out) +
           (o.resume ? " --resume" : "") + (o.overwrite ? " --overwrite" : "") + "\n";
  return {in.structure.get(), in.evaluator.get(), in.options.rank_tol, in.options.threads, stamp};
}

void lead(const SearchCliOptions& o, const experiment::PreparedSearch& in, const simulation::Options& flight,
          search::RemoteWorkers* remote) {
  const Structure& s = *in.structure;
  const search::Options& so = in.options;
  experiment::SearchRun run;
  run.out = o.out, run.resume = o.resume, run.overwrite = o.overwrite, run.remote = remote;
  if (!o.quiet) {
    run.before_run = [&](long resumed_rows) {
      // Threads beyond this machine's cores add no speed.
      const auto estimate = estimate_search(
          s, *in.evaluator, so, resumed_rows,
          std::min(so.threads, experiment::machine_cores()) + (remote ? remote->threads() : 0), kAnnounceSeconds);
      if (estimate.seconds() > kAnnounceSeconds)
        std::fprintf(stderr, "modopt search: %s\n", estimate_text(estimate).c_str());
    };
  }
  ProgressMeter meter;
  if (!o.quiet && isatty(STDERR_FILENO)) {
    run.on_progress = [&meter](const search::Progress& p) { meter.update(p); };
    run.on_phase = [&meter](const search::PhaseProgress& p) { meter.phase(p); };
  }
  experiment::TopRows top(static_cast<std::size_t>(std::max(1, o.top.value_or(1))));  // the best row's margins at least
  run.on_resumed_row = run.on_row = [&top](const search::Row& row) { top.add(row); };
  const search::Result r = experiment::run_search(in, run);
  meter.finish();
  // Measured only for a top list, the one place that states it (four flights of the best).
  const experiment::EffortAccuracy accuracy =
      o.top ? experiment::effort_accuracy(in, flight, top.rows()) : experiment::EffortAccuracy{};
  const search::Row* best = nullptr;
  for (const search::Row& row : top.rows())
    if (row.bits == r.best_config) best = &row;
  if (o.form.json) {
    nlohmann::json summary = experiment::to_json(r, s, in.stamp(), so.threads);
    summary["workers"] = so.threads + (remote ? remote->threads() : 0);
    summary["best_row"] = best ? experiment::to_json(*best) : nlohmann::json();
    if (o.top) summary["top"] = experiment::top_json(top.rows(), accuracy, experiment::top_scope(r, s.size()));
    print_json(summary);
  } else {
    print_search_table(std::cout, r, s, /*wrench_set=*/!in.trajectory, {best, o.top ? &top.rows() : nullptr, accuracy});
  }
  if (r.best_config.empty())
    throw NegativeOutcome(r.message.empty() ? "no configuration completed the task" : r.message);
}

void run(const SearchCliOptions& o) {
  if (o.experiment.print) {  // what the run would refuse is refused, with its message
    const experiment::Experiment e = search_experiment(o, 1);
    std::cout << experiment::experiment_to_json(experiment::as_run(e, *experiment::prepare_search(e).structure));
    return;
  }
  experiment::PreparedSearch in;
  simulation::Options flight;
  run_search_world([&](int ranks_on_node) { return set_up(o, ranks_on_node, in, flight); },
                   [&](search::RemoteWorkers* remote) { lead(o, in, flight, remote); });
}

}  // namespace

void register_search(CLI::App& app) {
  auto opt = std::make_shared<SearchCliOptions>();
  auto* cmd = app.add_subcommand("search", "find the configuration with the least control effort (Sec. IV)");
  add_form_options(*cmd, opt->form, /*required=*/false);
  add_param_options(*cmd, opt->params, /*over_experiment=*/true);
  add_experiment_options(*cmd, opt->experiment);
  add_simulation_options(*cmd, opt->sim);
  cmd->add_option("--wrenches", opt->wrenches, "task as a CSV of wrenches fx,fy,fz,mx,my,mz (instead of a trajectory)");
  cmd->add_option("--method", opt->method,
                  "search method: " + join_names(search::method_names()) + " (default " +
                      search::to_string(search::Options{}.method) + ")");
  cmd->add_option("--rank-tol", opt->rank_tol,
                  "relative singular-value tolerance of rank(S(k)) (the -rank methods; default " +
                      shortest_text(kDefaultRankTol) + ")");
  cmd->add_option("--budget", opt->budget,
                  "guided, guided-rank: at most this many configurations, fallback included, in [0, " +
                      std::to_string(search::kMaxBudget) + "] (default 0: 6n)");
  cmd->add_option("--threads", opt->threads,
                  "worker threads of this process (default: the --experiment file's, else the cores, shared among the "
                  "MPI ranks on this machine)");
  auto* out = cmd->add_option("--out", opt->out, "CSV of every configuration considered, written as known");
  auto* resume = cmd->add_flag("--resume", opt->resume, "continue an interrupted search in --out")->needs(out);
  cmd->add_flag("--overwrite", opt->overwrite, "replace an existing --out file")->needs(out)->excludes(resume);
  cmd->add_flag("--quiet", opt->quiet, "no progress bar and no time estimate");
  cmd->add_option("--top", opt->top, "list the K completed configurations of least effort with their margins")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  cmd->callback([opt, out]() {
    if (out->count() && opt->out.empty()) throw std::invalid_argument("--out needs a file name");
    run(*opt);
  });
}

}  // namespace modopt::cli
