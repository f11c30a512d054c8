// bench_search: every search strategy (paper Sec. IV) on a suite's forms along its trajectory,
// on each thread count: e_min, gap to the exact optimum, configurations and control steps
// simulated, wall time. A run lists the exact methods first so that every later row of the
// same instance knows the optimum its gap is measured against. Only exhaustive and
// exhaustive-bound are exact by construction; the -rank variants are exact when no singular
// configuration completes the task, so they never set the optimum.
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/search/search.hpp"

#include <cmath>

namespace {

using namespace modopt;

bool exact(const std::string& method) { return method == "exhaustive" || method == "exhaustive-bound"; }

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  const auto& runs = suite.at("runs");
  if (!runs.is_array() || runs.empty()) throw std::invalid_argument(suite.path + ": \"runs\" must be a non-empty list");
  const int repeats = suite.integer("repeats");
  if (repeats < 1) throw std::invalid_argument(suite.path + ": repeats must be positive");
  study::CsvWriter csv(ctx.out, suite,
                       {"run", "instance", "n", "trajectory", "method", "threads", "repeat", "best_config",
                        "best_effort_ns", "optimum_effort_ns", "gap_percent", "configurations_total",
                        "configurations_simulated", "pruned_singular", "pruned_bound", "control_steps", "wall_s"});
  long total = 0, done = 0;
  for (const auto& r : runs) {
    const std::string where = suite.path + " (a run)";
    total += static_cast<long>(study::strings_in(r, "forms", where).size() * study::strings_in(r, "methods", where).size() *
                               r.value("threads", nlohmann::json::array()).size()) * repeats;
  }
  for (const auto& r : runs) {
    const std::string where = suite.path + " (a run)";
    const std::string name = study::string_in(r, "name", where), traj_name = study::string_in(r, "trajectory", where);
    const auto methods = study::strings_in(r, "methods", where);
    if (!r.contains("threads") || !r["threads"].is_array() || r["threads"].empty())
      throw std::invalid_argument(where + ": \"threads\" must be a non-empty list of counts");
    const auto trajectory = load_trajectory(suite.resolve(traj_name));
    for (const auto& form : study::strings_in(r, "forms", where)) {
      const Structure s = study::structure_from(suite, form);
      const auto evaluator = search::make_simulate_evaluator(s, *trajectory, simulation::Options{});
      double optimum = NAN;
      for (const auto& method : methods)
        for (const auto& threads : r["threads"])
          for (int rep = 0; rep < repeats; ++rep) {
            search::Options o;
            o.method = method;
            o.threads = threads.get<int>();
            const search::Result res = search::run_search(s, *evaluator, o);
            const bool found = !res.best_config.empty();
            if (found && exact(method)) optimum = res.best_effort;
            const double gap = found ? 100 * (res.best_effort - optimum) / optimum : NAN;
            csv.row({name, form, study::cell(s.size()), traj_name, method, study::cell(o.threads), study::cell(rep),
                     res.best_config, found ? study::cell(res.best_effort) : "", study::cell(optimum),
                     std::isnan(gap) ? "" : study::cell(gap), res.configurations_total,
                     study::cell(res.configurations_simulated), study::cell(res.pruned_singular),
                     study::cell(res.pruned_bound), study::cell(res.control_steps), study::cell(res.wall_time_s)});
            ctx.progress(++done, total, form + " " + method + " on " + std::to_string(o.threads) + " threads: " +
                                            (found ? res.best_config : "none") + " in " +
                                            study::cell(res.wall_time_s) + " s");
          }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  return study::run_study(argc, argv, "bench_search",
                          "Search strategies compared on effort, configurations, steps and wall time; writes long-format CSV.",
                          run);
}
