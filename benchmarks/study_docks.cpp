// study_docks: docks that hold (docs/dock_loads.md, "Studies"). For each form and trajectory of
// the suite: the effort optimum and its peak dock utilisation u* (exhaustive up to
// "exhaustive_max_n" modules, else the best of the "large_methods"); the best configuration
// under dock limits U = f u* (the "limit_fractions" f; on large forms by the best of the
// "large_limit_methods", since dock-aware flights cost ~25x at n = 64) with the box allocator and the search
// constraint (simulation dock_limit) and with dock-aware allocation
// (allocation.dock_utilisation_max); and, for the "curve_forms", e_min against the magnets'
// pull force scaled by each of "magnet_scales" with the limit at 1 (the dock opens), with the
// smallest pull at which anything completes.
// One row per (kind, trajectory, form, allocation, limit or pull):
//   optimum    the effort optimum; holding = its rows whose docks hold (u ≤ 1)
//   limit      the best under U; completed = the configurations that complete under U
//   curve      the best at a pull with U = 1
//   threshold  the smallest pull found at which a configuration completes; for the box
//              allocation it is exact (u scales as 1/pull, so it is u_min of the rows times the
//              pull), for dock-aware allocation the feasible end of a bisection
//   infeasible the largest pull found at which nothing completes (dock-aware; the bisection's
//              other end)
// Under the box allocation the flight does not depend on the magnets, so a dock's utilisation
// is u/s at pull s P: the box curve is read from the optimum's exhaustive rows (u ≤ s), and the
// test (tests/studies/check_docks_study.py) checks rows against real searches at that pull.
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/search/search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace {

using namespace modopt;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The best completing configuration of a search (or of several, over their union).
struct Found {
  std::string method, config;
  double effort = kNaN, peak = kNaN;  // peak dock utilisation as flown
  long simulated = 0, completed = 0;
  double wall_s = 0;
  std::vector<search::Row> rows;  // every row, when one exhaustive search gave them
};

Found search_best(const Structure& s, const Trajectory& trajectory, const simulation::Options& options,
                  const std::vector<std::string>& methods, int threads) {
  Found best;
  const auto evaluator = search::make_simulate_evaluator(s, trajectory, options);
  for (const std::string& method : methods) {
    std::vector<search::Row> rows;
    search::Options o;
    o.method = search::parse_method(method);
    o.threads = threads;
    o.on_row = [&](const search::Row& r) { rows.push_back(r); };
    const auto t0 = std::chrono::steady_clock::now();
    const search::Result r = search::run_search(s, *evaluator, o);
    best.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best.simulated += r.configurations_simulated;
    for (const search::Row& row : rows) best.completed += row.run.completed();
    if (r.best_effort && !(*r.best_effort >= best.effort)) {
      best.method = method, best.config = r.best_config, best.effort = *r.best_effort;
      for (const search::Row& row : rows)
        if (row.bits == r.best_config) best.peak = row.run.peak_dock_utilisation;
    }
    if (methods.size() == 1) best.rows = std::move(rows);
  }
  if (best.method.empty()) best.method = methods.size() == 1 ? methods.front() : "none";
  return best;
}

// The least effort among completed rows whose docks hold at pull s times the rows' pull (u ≤ s).
Found holding_at(const std::vector<search::Row>& rows, double scale) {
  Found f;
  f.method = "exhaustive";
  for (const search::Row& r : rows)
    if (r.run.completed() && r.run.peak_dock_utilisation <= scale) {
      ++f.completed;
      if (!(r.run.effort_n_s >= f.effort))
        f.config = r.bits, f.effort = r.run.effort_n_s, f.peak = r.run.peak_dock_utilisation / scale;
    }
  f.simulated = static_cast<long>(rows.size());
  return f;
}

// A pull of the box threshold, rounded up at 9 digits: given back to modopt, the printed pull
// flies (u_min times the pull itself would be 1 within a rounding, either side of the limit).
std::string rounded_up(double x) {
  const std::string c = study::cell(x);
  const double back = std::stod(c);
  if (back >= x) return c;
  return study::cell(back + std::pow(10.0, std::floor(std::log10(std::abs(x))) - 8));
}

Structure with_pull(const Structure& s, double pull_n) {
  ModuleParams p = s.params();
  p.dock.magnet_pull_n = pull_n;
  return Structure(s.form(), p, s.payload());
}

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  const auto forms = suite.strings("forms"), trajectories = suite.strings("trajectories");
  const auto large_methods = suite.strings("large_methods"), curve_forms = suite.strings("curve_forms");
  const auto large_limit_methods = suite.strings("large_limit_methods");
  const int exhaustive_max_n = suite.count("exhaustive_max_n"), threads = suite.count("threads");
  const int bisections = suite.params.value("threshold_bisections", 0);
  std::vector<double> fractions, scales;
  for (const auto& f : suite.at("limit_fractions")) fractions.push_back(f.get<double>());
  for (const auto& f : suite.at("magnet_scales")) scales.push_back(f.get<double>());
  for (const double f : fractions)
    if (!(f > 0)) throw std::invalid_argument(suite.path + ": limit_fractions must be positive");
  for (const double f : scales)
    if (!(f > 0)) throw std::invalid_argument(suite.path + ": magnet_scales must be positive");
  if (bisections < 0) throw std::invalid_argument(suite.path + ": threshold_bisections must be ≥ 0");
  std::sort(scales.rbegin(), scales.rend());  // strongest magnets first

  simulation::Options base = study::simulation_options_of(suite);
  base.dock_loads = true;
  study::CsvWriter csv(ctx.out, suite,
                       {"kind", "trajectory", "instance", "n", "method", "allocation", "magnet_pull_n", "dock_limit",
                        "limit_fraction", "best_config", "effort_n_s", "excess_percent", "peak_dock_utilisation",
                        "configurations_simulated", "configurations_completed", "holding_share", "wall_s"});
  long done = 0;
  const long total = static_cast<long>(trajectories.size() * forms.size());
  for (const std::string& traj_name : trajectories) {
    const auto trajectory = load_trajectory(suite.resolve(traj_name));
    for (const std::string& form : forms) {
      const Structure s = study::structure_from(suite, form);
      const int n = s.size();
      const bool exhaustive = n <= exhaustive_max_n;
      const std::vector<std::string> methods = exhaustive ? std::vector<std::string>{"exhaustive"} : large_methods;
      const std::vector<std::string> limit_methods = exhaustive ? methods : large_limit_methods;
      const double pull = s.params().dock.magnet_pull_n, all = std::ldexp(1.0, n);
      const Found optimum = search_best(s, *trajectory, base, methods, threads);
      // Pulls the study found rather than chose are printed so that modopt, given the cell, does as the
      // row says: the box threshold rounded up, the bisection's ends at 17 digits (what flew).
      const auto pull_cell = [](const std::string& kind, const std::string& allocation, double pull_n) {
        if (kind == "threshold" && allocation == "box") return rounded_up(pull_n);
        return kind == "threshold" || kind == "infeasible" ? study::cell_exact(pull_n) : study::cell(pull_n);
      };
      const auto row = [&](const std::string& kind, const std::string& allocation, double pull_n, double limit,
                           double fraction, const Found& f, double share) {
        csv.row({kind, traj_name, form, study::cell(n), f.method, allocation, pull_cell(kind, allocation, pull_n),
                 study::measured(limit), study::measured(fraction), f.config, study::measured(f.effort),
                 study::measured(100 * (f.effort - optimum.effort) / optimum.effort), study::measured(f.peak),
                 study::cell(f.simulated), study::cell(f.completed), study::measured(share), study::cell(f.wall_s)});
      };
      const double holding = exhaustive ? holding_at(optimum.rows, 1.0).completed / all : kNaN;
      row("optimum", "box", pull, kNaN, kNaN, optimum, holding);
      ctx.progress(done, total,
                   form + " along " + traj_name + ": optimum " + optimum.config + " u* " + study::cell(optimum.peak));
      if (optimum.config.empty()) {
        ++done;
        continue;  // kept in the data: nothing completes, so no limit can say more
      }
      for (const double f : fractions) {
        const double limit = f * optimum.peak;
        simulation::Options box = base, aware = base;
        box.dock_limit = limit;
        aware.allocation.dock_utilisation_max = limit;
        const Found b = search_best(s, *trajectory, box, limit_methods, threads);
        row("limit", "box", pull, limit, f, b, exhaustive ? b.completed / all : kNaN);
        const Found a = search_best(s, *trajectory, aware, limit_methods, threads);
        row("limit", "dock-aware", pull, limit, f, a, exhaustive ? a.completed / all : kNaN);
        ctx.progress(done, total,
                     form + " U = " + study::cell(limit) + ": box " + b.config + ", dock-aware " + a.config);
      }
      if (exhaustive && std::find(curve_forms.begin(), curve_forms.end(), form) != curve_forms.end()) {
        simulation::Options aware = base;
        aware.allocation.dock_utilisation_max = 1.0;
        const auto aware_at = [&](double scale) {
          return search_best(with_pull(s, scale * pull), *trajectory, aware, methods, threads);
        };
        double feasible = kNaN, infeasible = kNaN;
        Found at_feasible;
        for (const double scale : scales) {
          const Found b = holding_at(optimum.rows, scale);
          row("curve", "box", scale * pull, 1.0, kNaN, b, b.completed / all);
          const Found a = aware_at(scale);
          row("curve", "dock-aware", scale * pull, 1.0, kNaN, a, a.completed / all);
          if (a.config.empty()) infeasible = std::isnan(infeasible) ? scale : infeasible;
          else if (std::isnan(infeasible)) feasible = scale, at_feasible = a;
        }
        double u_min = INFINITY;
        for (const search::Row& r : optimum.rows)
          if (r.run.completed()) u_min = std::min(u_min, r.run.peak_dock_utilisation);
        const Found b = holding_at(optimum.rows, u_min);
        row("threshold", "box", u_min * pull, 1.0, kNaN, b, b.completed / all);
        // Between the weakest pull that completed and the strongest that did not, geometrically.
        for (int i = 0; i < bisections && !std::isnan(feasible) && !std::isnan(infeasible); ++i) {
          const double mid = std::sqrt(feasible * infeasible);
          Found a = aware_at(mid);
          if (a.config.empty()) infeasible = mid;
          else feasible = mid, at_feasible = std::move(a);
        }
        if (!std::isnan(feasible))
          row("threshold", "dock-aware", feasible * pull, 1.0, kNaN, at_feasible, at_feasible.completed / all);
        if (!std::isnan(infeasible)) {
          Found none;
          none.method = "exhaustive";
          row("infeasible", "dock-aware", infeasible * pull, 1.0, kNaN, none, 0.0);
        }
      }
      ctx.progress(++done, total, form + " along " + traj_name + " done");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const study::StudySpec spec{
      "study_docks",
      "Docks that hold: the peak dock utilisation of the effort optimum, the best configuration "
      "under dock limits (box allocation with the search constraint, and dock-aware allocation), "
      "and e_min against the magnets' pull; writes long-format CSV.",
      {"curve_forms", "exhaustive_max_n", "forms", "large_limit_methods", "large_methods", "limit_fractions",
       "magnet_scales", "threads", "threshold_bisections", "trajectories"},
      {}};
  return study::run_study(argc, argv, spec, run);
}
