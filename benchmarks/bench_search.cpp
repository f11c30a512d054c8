// bench_search: every search strategy (paper Sec. IV) on a suite's forms along its trajectory,
// on each thread count: e_min, gap to the exact optimum, configurations and control steps
// simulated, wall time. On each form the exact methods of the run run first, whatever the order
// of the list, so that every row knows the optimum its gap is measured against. Only exhaustive and
// exhaustive-bound are exact by construction; the -rank variants are exact when no singular
// configuration completes the task, so they never set the optimum.
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/search/search.hpp"

#include <algorithm>
#include <cmath>

namespace {

using namespace modopt;

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  const auto runs = study::runs_of(suite, {"methods", "threads"});
  const int repeats = suite.count("repeats");
  long total = 0, done = 0;  // also checks every run before the CSV is created
  for (const auto& r : runs)
    total += static_cast<long>(r.forms.size() * study::strings_in(r.entry, "methods", r.where).size() *
                               study::counts_in(r.entry, "threads", r.where).size()) *
             repeats;
  study::CsvWriter csv(ctx.out, suite,
                       {"run", "instance", "n", "trajectory", "method", "threads", "repeat", "best_config",
                        "best_effort_n_s", "optimum_effort_n_s", "gap_percent", "configurations_total",
                        "configurations_simulated", "pruned_singular", "pruned_bound", "control_steps", "wall_s"});
  for (const auto& r : runs) {
    auto methods = study::strings_in(r.entry, "methods", r.where);
    std::stable_partition(methods.begin(), methods.end(),
                          [](const std::string& m) { return search::is_exact(search::parse_method(m)); });
    const auto thread_counts = study::counts_in(r.entry, "threads", r.where);
    const auto trajectory = load_trajectory(suite.resolve(r.trajectory));
    for (const auto& form : r.forms) {
      const Structure s = study::structure_from(suite, form);
      const auto evaluator = search::make_simulate_evaluator(s, *trajectory, study::simulation_options_of(suite));
      double optimum = NAN;
      for (const auto& method : methods)
        for (int threads : thread_counts)
          for (int rep = 0; rep < repeats; ++rep) {
            search::Options o;
            o.method = search::parse_method(method);
            o.threads = threads;
            const search::Result res = search::run_search(s, *evaluator, o);
            const bool found = !res.best_config.empty();
            if (found && search::is_exact(o.method)) optimum = *res.best_effort;
            const double gap = found ? 100 * (*res.best_effort - optimum) / optimum : NAN;
            csv.row({r.name, form, study::cell(s.size()), r.trajectory, method, study::cell(threads), study::cell(rep),
                     res.best_config, found ? study::cell(*res.best_effort) : "", study::measured(optimum),
                     study::measured(gap), res.configurations_total.to_string(),
                     study::cell(res.configurations_simulated), study::cell(res.pruned_singular),
                     study::cell(res.pruned_bound), study::cell(res.control_steps), study::cell(res.wall_time_s)});
            ctx.progress(++done, total,
                         form + " " + method + " on " + std::to_string(o.threads) +
                             (o.threads == 1 ? " thread: " : " threads: ") + (found ? res.best_config : "none") +
                             " in " + study::cell(res.wall_time_s) + " s");
          }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const study::StudySpec spec{
      "bench_search",
      "Search strategies compared on effort, configurations, steps and wall time; writes long-format CSV.",
      {"repeats", "runs"},
      {}};
  return study::run_study(argc, argv, spec, run);
}
