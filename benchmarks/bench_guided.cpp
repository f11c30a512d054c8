// bench_guided: SubGroup (paper Alg. 3) and guided search against the exhaustive optimum on a
// suite of forms (the four Fig. 9 forms and seeded random polyominoes), along trajectories and
// a wrench-set task. The optimum comes from the stored exhaustive results files under the
// suite's "ground_truth" folder (checked against their stamp); a missing file is computed and
// stored when "ground_truth_mode" is compute-missing (full), and "memory" computes it without
// storing (tiny).
// A second CSV (OUT with "_surrogate" before ".csv") holds the surrogate study: per form the
// Spearman correlation of surrogate and simulated effort over the completing configurations
// and how often the surrogate's feasibility verdict matches the run, plus every configuration
// of the suite's "scatter_forms" (surrogate and effort at 17 digits, so that the summary's
// Spearman, ties included, is recomputed from the points exactly).
// A third CSV (OUT with "_cost") holds guided's cost against exhaustive-bound's surrogate order of
// all 2^n configurations, both on one thread in CPU seconds, along every trajectory of the suite
// for each form of "cost_forms", and guided's screening (guided with a budget of one flight)
// against the same order.
// A suite's optional "guided_budget_per_module" sets guided's budget (else 6n) in both CSVs.
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "ground_truth.hpp"

#include "modopt/search/results_file.hpp"
#include "modopt/search/search.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <numeric>

namespace {

using namespace modopt;
namespace fs = std::filesystem;

// Ranks with ties averaged (+inf ties at the top).
std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * (i + j);
    i = j + 1;
  }
  return r;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 3) return NAN;
  const auto ra = ranks(a), rb = ranks(b);
  const double mean = 0.5 * (a.size() - 1);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sab += (ra[i] - mean) * (rb[i] - mean), saa += (ra[i] - mean) * (ra[i] - mean),
        sbb += (rb[i] - mean) * (rb[i] - mean);
  return sab / std::sqrt(saa * sbb);
}

// The task of a run: a trajectory, or a wrench set ("wrenches": FILE).
struct Task {
  std::string name;
  std::unique_ptr<Trajectory> trajectory;
  std::vector<Vector6> wrenches;
  simulation::Options options;
  std::unique_ptr<search::Evaluator> evaluator(const Structure& s) const {
    if (trajectory) return search::make_simulate_evaluator(s, *trajectory, options);
    return search::make_wrench_set_evaluator(s, wrenches, allocation::Backend::active_set, name);
  }
};

// The exhaustive rows of `s` for the task: stored, computed and stored, or computed in memory.
std::vector<search::Row> exhaustive_rows(const study::Suite& suite, const std::string& run, const std::string& form,
                                         const Structure& s, const search::Evaluator& ev, int threads) {
  search::Options o;
  o.method = search::Method::exhaustive;
  o.threads = threads;
  const search::ResultsStamp stamp = search::make_stamp(s, ev, o);
  const std::string mode = suite.string("ground_truth_mode");
  if (mode != "read" && mode != "compute-missing" && mode != "memory")
    throw std::invalid_argument(suite.path + ": ground_truth_mode must be read, compute-missing or memory");
  std::vector<search::Row> rows;
  if (mode == "memory") {
    o.on_row = [&](const search::Row& r) { rows.push_back(r); };
    search::run_search(s, ev, o);
    return rows;
  }
  const fs::path dir = fs::path(suite.resolve(suite.string("ground_truth"))) / run;
  std::string name = fs::path(form).stem().string();
  const fs::path stored = dir / (name + ".csv.gz");
  if (fs::exists(stored)) return ground_truth::read(stored.string(), stamp);
  if (mode == "read")
    throw std::invalid_argument("no ground truth " + stored.string() +
                                " (run bench_guided in full mode to compute it)");
  fs::create_directories(dir);
  const fs::path plain = dir / (name + ".csv");
  {
    search::ResultsWriter w(plain.string(), stamp, false, true);
    o.on_row = [&](const search::Row& r) { w.write(r), rows.push_back(r); };
    search::run_search(s, ev, o);
  }
  ground_truth::gzip_file(plain.string(), stored.string());
  return rows;
}

// Guided's budget for n modules: the suite's "guided_budget_per_module" times n, to measure what a
// smaller budget costs and finds; absent, 0 (guided's default of 6n).
long guided_budget_of(const study::Suite& suite, int n) {
  return suite.params.contains("guided_budget_per_module") ? long{suite.count("guided_budget_per_module")} * n : 0;
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void cost_rows(const study::Suite& suite, const std::string& run, const Task& task, study::CsvWriter& out) {
  for (const auto& form : suite.strings("cost_forms")) {
    const Structure s = study::structure_from(suite, form);
    const auto ev = task.evaluator(s);
    const int n = s.size();
    double start = cpu_seconds();
    std::vector<std::pair<double, std::uint64_t>> keys(std::uint64_t{1} << n);  // as exhaustive-bound orders
    for (std::uint64_t i = 0; i < keys.size(); ++i) keys[i] = {ev->surrogate(config_from_index(i, n)), i};
    std::sort(keys.begin(), keys.end());
    const double order_s = cpu_seconds() - start;
    search::Options o;
    o.method = search::Method::guided;
    o.threads = 1;
    o.budget = guided_budget_of(suite, n);
    start = cpu_seconds();
    const search::Result r = search::run_search(s, *ev, o);
    const double guided_s = cpu_seconds() - start;
    // With a budget of 1, guided does its whole screening and a single flight: the screening's cost
    // (CPU time; a flight's wall time would count the other jobs on the machine).
    o.budget = 1;
    start = cpu_seconds();
    search::run_search(s, *ev, o);
    const double screening_s = cpu_seconds() - start;
    out.row({run, form, study::cell(n), task.name, study::cell(order_s), study::cell(guided_s),
             study::cell(guided_s / order_s), study::cell(r.configurations_simulated), study::cell(screening_s),
             study::cell(screening_s / order_s)});
  }
}

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  const auto methods = suite.strings("methods");
  const auto scatter = suite.strings("scatter_forms");
  const int threads = suite.count("threads");
  std::vector<study::Run> runs;
  for (const auto& r : suite.at("runs")) {  // a run names a trajectory or a wrench set
    study::Run run;
    run.where = suite.path + " (a run)";
    study::check_keys(r, {"name", "forms", "trajectory", "wrenches"}, run.where);
    run.name = study::string_in(r, "name", run.where);
    run.forms = study::strings_in(r, "forms", run.where);
    run.entry = r;
    runs.push_back(run);
  }
  long total = 0, done = 0;
  for (const auto& r : runs) total += static_cast<long>(r.forms.size());
  study::CsvWriter csv(
      ctx.out, suite,
      {"run", "instance", "n", "task", "method", "found", "best_config", "best_effort_n_s", "optimum_config",
       "optimum_effort_n_s", "gap_percent", "configurations_simulated", "control_steps", "wall_s"});
  study::CsvWriter sur(study::companion_csv(ctx.out, "_surrogate"), suite,
                       {"kind", "run", "instance", "n", "task", "bits", "surrogate", "effort_n_s", "completed",
                        "completing", "spearman", "feasibility_agreement"});
  study::CsvWriter cost(study::companion_csv(ctx.out, "_cost"), suite,
                        {"run", "instance", "n", "task", "surrogate_order_cpu_s", "guided_cpu_s", "ratio",
                         "configurations_simulated", "screening_cpu_s", "screening_ratio"});
  for (const auto& r : runs) {
    Task task;
    task.options = study::simulation_options_of(suite);
    if (r.entry.contains("wrenches")) {
      const std::string file = study::string_in(r.entry, "wrenches", r.where);
      task.name = fs::path(file).stem().string();
      task.wrenches = search::load_wrench_set(suite.resolve(file));
    } else {
      task.name = study::string_in(r.entry, "trajectory", r.where);
      task.trajectory = load_trajectory(suite.resolve(task.name));
      cost_rows(suite, r.name, task, cost);
    }
    for (const auto& form : r.forms) {
      const Structure s = study::structure_from(suite, form);
      const auto ev = task.evaluator(s);
      const auto truth = exhaustive_rows(suite, r.name, form, s, *ev, threads);
      const search::Row* opt = nullptr;
      long steps = 0;
      double wall = 0;
      for (const auto& row : truth) {
        steps += row.run.steps, wall += row.wall_time_s;
        if (row.run.completed() && (!opt || row.run.effort_n_s < opt->run.effort_n_s ||
                                    (row.run.effort_n_s == opt->run.effort_n_s && row.bits < opt->bits)))
          opt = &row;
      }
      const double optimum = opt ? opt->run.effort_n_s : NAN;
      const std::string base[] = {r.name, form, study::cell(s.size()), task.name};
      auto emit = [&](const std::string& method, bool found, const std::string& best, double effort, long simulated,
                      long control_steps, double wall_s) {
        const double gap = found && opt ? 100 * (effort - optimum) / optimum : NAN;
        csv.row({base[0], base[1], base[2], base[3], method, found ? "found" : "none", best,
                 found ? study::cell(effort) : "", opt ? opt->bits : "", study::measured(optimum), study::measured(gap),
                 study::cell(simulated), study::cell(control_steps), study::cell(wall_s)});
      };
      // Exhaustive: its wall time is the sum of its runs' (one thread).
      emit("exhaustive", opt != nullptr, opt ? opt->bits : "", optimum, static_cast<long>(truth.size()), steps, wall);
      for (const auto& method : methods) {
        search::Options o;
        o.method = search::parse_method(method);
        o.threads = threads;
        if (o.method == search::Method::guided || o.method == search::Method::guided_rank)
          o.budget = guided_budget_of(suite, s.size());
        const search::Result res = search::run_search(s, *ev, o);
        emit(method, res.best_effort.has_value(), res.best_config, res.best_effort.value_or(NAN),
             res.configurations_simulated, res.control_steps, res.wall_time_s);
      }
      // Surrogate against simulation over every configuration.
      std::vector<double> sv, ev_completed;
      long agree = 0;
      const bool points = std::find(scatter.begin(), scatter.end(), form) != scatter.end();
      for (const auto& row : truth) {
        const double g = ev->surrogate(parse_config(row.bits, s.size()));
        agree += (g < INFINITY) == row.run.completed();
        if (row.run.completed()) sv.push_back(g), ev_completed.push_back(row.run.effort_n_s);
        if (points)
          sur.row({"point", base[0], base[1], base[2], base[3], row.bits, study::cell_exact(g),
                   row.run.completed() ? study::cell_exact(row.run.effort_n_s) : "", row.run.completed() ? "1" : "0",
                   "", "", ""});
      }
      sur.row({"summary", base[0], base[1], base[2], base[3], "", "", "", "", study::cell(static_cast<long>(sv.size())),
               study::measured(spearman(sv, ev_completed)),
               study::measured(truth.empty() ? NAN : static_cast<double>(agree) / truth.size())});
      ctx.progress(++done, total, r.name + " " + form + ": optimum " + (opt ? opt->bits : "none"));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const study::StudySpec spec{"bench_guided",
                              "SubGroup and guided search against the stored exhaustive optimum, and the surrogate "
                              "against simulation; writes long-format CSV.",
                              {"cost_forms", "ground_truth", "ground_truth_mode", "guided_budget_per_module", "methods",
                               "runs", "scatter_forms", "threads"},
                              {"_surrogate", "_cost"}};
  return study::run_study(argc, argv, spec, run);
}
