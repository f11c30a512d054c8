#define BOOST_TEST_MODULE margins
#include <boost/test/unit_test.hpp>

#include "modopt/module_control.hpp"
#include "modopt/search/results_file.hpp"
#include "modopt/search/search.hpp"
#include "modopt/simulation/dock_load_recorder.hpp"
#include "modopt/simulation/simulator.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

// The margins of a run (RunSummary) against independent passes over the recorded flight, the
// dock limit as a search constraint, and the results file's margin columns.
using namespace modopt;
namespace tt = boost::test_tools;

namespace {

// Every control update of a flight, as the observer sees it.
struct Recorder final : simulation::Observer {
  std::vector<simulation::Sample> samples;
  void on_sample(const simulation::Sample& s) override { samples.push_back(s); }
};

// The margins from the recorded samples alone, by eq. (7) through module_control.hpp's helpers.
struct Oracle {
  double peak_rotor_use = 0, peak_roll_rad = 0;
  long saturated = 0;
};
Oracle margins_of(const std::vector<simulation::Sample>& samples, const ModuleParams& p, const RollGains& g) {
  const RotorMixer mixer(p);
  Oracle o;
  for (const auto& s : samples)
    for (std::size_t i = 0; i < s.thrust.size(); ++i) {
      const MixResult m = mixer.mix(s.thrust[i], roll_acceleration(g, s.roll[i] - s.roll_setpoint[i], s.roll_rate[i]));
      o.peak_rotor_use = std::max(o.peak_rotor_use, m.commanded.maxCoeff() / p.rotor_force_max_n);
      o.saturated += m.saturated;
      o.peak_roll_rad = std::max(o.peak_roll_rad, std::abs(s.roll[i]));
    }
  return o;
}

simulation::Options with_scheme(const std::string& scheme) {
  simulation::Options o;
  o.integrator.scheme = simulation::parse_scheme(scheme);
  return o;
}

}  // namespace

// Weak rotors, so that some updates saturate (the split scheme then falls back to RK4).
BOOST_AUTO_TEST_CASE(margins_equal_an_independent_pass_over_the_recorded_flight) {
  ModuleParams weak;
  weak.rotor_force_max_n = 0.12;
  const Structure s(load_form("rect:2x5"), weak);
  const auto traj = load_trajectory("lissajous");
  const Config k = parse_config("1000110001", 10);
  for (const std::string scheme : {"split", "rk4"}) {
    BOOST_TEST_CONTEXT(scheme) {
      const simulation::Options o = with_scheme(scheme);
      Recorder rec;
      const simulation::Result r = simulation::Simulator(s, *traj, o).run(k, INFINITY, &rec);
      BOOST_REQUIRE_MESSAGE(r.completed(), r.reason);
      const Oracle expected = margins_of(rec.samples, weak, o.roll_gains);
      BOOST_TEST(expected.saturated > 0);
      BOOST_TEST(r.saturated_rotor_updates == expected.saturated);
      BOOST_TEST(r.peak_rotor_use == expected.peak_rotor_use, tt::tolerance(1e-12));
      BOOST_TEST(r.peak_rotor_use > 1.0);  // saturated: commanded beyond f_max
      BOOST_TEST(r.peak_roll_rad == expected.peak_roll_rad);
      BOOST_TEST(r.peak_roll_rad <= weak.roll_limit_rad + 0.25);
      BOOST_TEST(std::isnan(r.peak_dock_utilisation));  // not asked for
    }
  }
}

BOOST_AUTO_TEST_CASE(a_run_that_allocates_nothing_has_no_margins) {
  const Structure s(load_form("rect:2x5"), ModuleParams{});
  const auto traj = load_trajectory("lissajous");
  const simulation::Result r =
      simulation::Simulator(s, *traj, {}).run(Config(10, 0));  // all parallel: infeasible at t = 0
  BOOST_REQUIRE(r.outcome == Outcome::infeasible);
  BOOST_TEST(std::isnan(r.peak_rotor_use));
  BOOST_TEST(std::isnan(r.peak_roll_rad));
}

BOOST_AUTO_TEST_CASE(peak_dock_utilisation_equals_the_recorders_and_changes_nothing_else) {
  ModuleParams module;
  module.dock.magnet_pull_n = 0.7;
  const Structure s(load_form("rect:2x3"), module);
  const auto traj = load_trajectory("lissajous");
  const Config k = parse_config("100001", 6);
  simulation::Options o;
  const simulation::Result plain = simulation::Simulator(s, *traj, o).run(k);
  o.dock_loads = true;
  simulation::DockLoadRecorder rec(s, k, s.params().dock);
  const simulation::Result r = simulation::Simulator(s, *traj, o).run(k, INFINITY, &rec);
  BOOST_REQUIRE(r.completed());
  BOOST_TEST(r.peak_dock_utilisation == rec.peak_utilisation());
  BOOST_TEST(r.peak_dock_utilisation > 0);
  BOOST_TEST(r.effort_n_s == plain.effort_n_s);  // bit for bit
  BOOST_TEST(r.peak_rotor_use == plain.peak_rotor_use);
  BOOST_TEST(r.steps == plain.steps);
}

// A run's row must not depend on the runs its simulator flew before (threads, batches): with
// dock-aware allocation the dual active set's warm start once carried over from the last
// configuration, so batched and scalar rows differed in their last bits.
BOOST_AUTO_TEST_CASE(a_dock_aware_run_does_not_depend_on_the_runs_before_it) {
  const Structure s(load_form("rect:2x5"), ModuleParams{});
  const auto traj = load_trajectory("lissajous");
  simulation::Options o;
  o.dock_loads = true;
  o.allocation.dock_utilisation_max = 0.1;
  const Config k = parse_config("0000001111", 10);
  const simulation::Result alone = simulation::Simulator(s, *traj, o).run(k);
  BOOST_REQUIRE(alone.steps > 100);  // the docks bind long enough for a warm start to matter
  simulation::Simulator used(s, *traj, o);
  for (std::uint64_t before = 0; before < 15; ++before) {
    used.run(config_from_index(before, 10));
    const simulation::Result r = used.run(k);
    BOOST_TEST((r.outcome == alone.outcome), before);
    BOOST_TEST(r.reason == alone.reason, before);
    BOOST_TEST(r.steps == alone.steps, before);
    BOOST_TEST(r.peak_rotor_use == alone.peak_rotor_use, before);  // bit for bit
    BOOST_TEST(r.peak_dock_utilisation == alone.peak_dock_utilisation, before);
  }
}

BOOST_AUTO_TEST_CASE(a_dock_limit_fails_the_run_naming_the_dock_time_and_value) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const auto traj = load_trajectory("lissajous");
  const Config k = parse_config("100001", 6);
  simulation::Options o;
  o.dock_loads = true;
  const double peak = simulation::Simulator(s, *traj, o).run(k).peak_dock_utilisation;
  o.dock_limit = peak;  // not exceeded: the run completes
  BOOST_TEST(simulation::Simulator(s, *traj, o).run(k).completed());
  o.dock_limit = 0.8 * peak;
  std::vector<std::pair<double, double>> series;  // (t, worst utilisation) of the recorder
  simulation::DockLoadRecorder rec(s, k, s.params().dock, [&](double t, const std::vector<double>& u) {
    series.emplace_back(t, *std::max_element(u.begin(), u.end()));
  });
  const simulation::Result r = simulation::Simulator(s, *traj, o).run(k, INFINITY, &rec);
  BOOST_REQUIRE(r.outcome == Outcome::dock_overload);
  BOOST_TEST(!r.completed());
  BOOST_TEST(std::isnan(r.effort_n_s));
  // It stops at the first update whose worst dock exceeds the limit, and says so.
  const auto first =
      std::find_if(series.begin(), series.end(), [&](const auto& p) { return p.second > *o.dock_limit; });
  BOOST_REQUIRE(first != series.end());
  BOOST_TEST((first + 1 == series.end()));
  BOOST_TEST(r.time_reached_s == first->first);
  BOOST_TEST(r.peak_dock_utilisation == first->second);
  BOOST_TEST(test::contains(r.reason, "between cells ("), r.reason);
  BOOST_TEST(test::contains(r.reason, "(limit "), r.reason);
  BOOST_TEST(test::contains(r.reason, "at t = " + std::to_string(first->first)), r.reason);
  BOOST_TEST(test::contains(r.reason, format_number(first->second)), r.reason);
}

namespace {

std::vector<search::Row> search_rows(const Structure& s, const Trajectory& traj, const simulation::Options& sim,
                                     search::Method method, search::Result* result = nullptr) {
  const auto ev = search::make_simulate_evaluator(s, traj, sim);
  search::Options o;
  o.method = method;
  o.threads = 2;
  std::vector<search::Row> rows;
  o.on_row = [&](const search::Row& r) { rows.push_back(r); };
  const search::Result r = search::run_search(s, *ev, o);
  if (result) *result = r;
  return rows;
}

}  // namespace

// Exhaustive and guided under a limit that the unconstrained optimum breaks: the answer holds
// its docks (DockLoadRecorder), and exhaustive's is the best of the rows whose docks hold.
BOOST_AUTO_TEST_CASE(a_search_under_a_dock_limit_returns_a_configuration_whose_docks_hold) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const auto traj = load_trajectory("lissajous:2");
  simulation::Options o;
  o.dock_loads = true;
  search::Result free_result;
  const auto free_rows = search_rows(s, *traj, o, search::Method::exhaustive, &free_result);
  const auto best_free = std::find_if(free_rows.begin(), free_rows.end(),
                                      [&](const search::Row& r) { return r.bits == free_result.best_config; });
  BOOST_REQUIRE(best_free != free_rows.end());
  // The limit: the largest peak below the unconstrained optimum's.
  double limit = -1;
  for (const auto& r : free_rows)
    if (r.run.completed() && r.run.peak_dock_utilisation < best_free->run.peak_dock_utilisation)
      limit = std::max(limit, r.run.peak_dock_utilisation);
  BOOST_REQUIRE(limit > 0);
  double expected = INFINITY;
  for (const auto& r : free_rows)
    if (r.run.completed() && r.run.peak_dock_utilisation <= limit) expected = std::min(expected, r.run.effort_n_s);

  o.dock_limit = limit;
  for (const search::Method m :
       {search::Method::exhaustive, search::Method::exhaustive_bound, search::Method::guided}) {
    BOOST_TEST_CONTEXT(search::to_string(m)) {
      search::Result limited;
      const auto rows = search_rows(s, *traj, o, m, &limited);
      BOOST_REQUIRE(!limited.best_config.empty());
      const Config k = parse_config(limited.best_config, s.size());
      simulation::DockLoadRecorder rec(s, k, s.params().dock);
      simulation::Options free_options = o;
      free_options.dock_limit.reset();
      BOOST_REQUIRE(simulation::Simulator(s, *traj, free_options).run(k, INFINITY, &rec).completed());
      BOOST_TEST(rec.peak_utilisation() <= limit);
      if (m != search::Method::guided) BOOST_TEST(limited.best_effort.value() == expected, tt::tolerance(1e-12));
      long overloads = 0;
      for (const auto& r : rows)
        if (r.run.outcome == Outcome::dock_overload) {
          ++overloads;
          BOOST_TEST(test::contains(r.run.reason, "between cells ("), r.run.reason);
          BOOST_TEST(r.run.peak_dock_utilisation > limit);
        }
      BOOST_TEST(overloads > 0);
    }
  }
}

// Without dock options a row is what it was; with --dock-loads only its dock column differs.
BOOST_AUTO_TEST_CASE(dock_loads_change_no_row_but_its_dock_column) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const auto traj = load_trajectory("lissajous:1");
  simulation::Options o;
  const auto plain = search_rows(s, *traj, o, search::Method::exhaustive);
  o.dock_loads = true;
  const auto docks = search_rows(s, *traj, o, search::Method::exhaustive);
  BOOST_REQUIRE(plain.size() == docks.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    search::Row a = plain[i], b = docks[i];
    BOOST_TEST(std::isnan(a.run.peak_dock_utilisation));
    BOOST_TEST(!std::isnan(b.run.peak_dock_utilisation) == (b.run.steps > 0 || b.run.completed()));
    a.wall_time_s = b.wall_time_s = 0;
    b.run.peak_dock_utilisation = a.run.peak_dock_utilisation;
    BOOST_TEST(search::format_row(a) == search::format_row(b));
  }
}

BOOST_AUTO_TEST_CASE(results_rows_carry_the_margins_and_old_rows_still_read) {
  search::Row r;
  r.bits = "0110";
  r.rank = 6;
  r.run.finish(Outcome::completed, 2.5);
  r.run.time_reached_s = 6.25;
  r.run.steps = 1250;
  r.run.peak_rotor_use = 0.875;
  r.run.peak_roll_rad = 0.5;
  r.run.saturated_rotor_updates = 3;
  const std::string line = search::format_row(r);
  BOOST_TEST(line.substr(line.size() - 15) == ",0.875,0.5,3,,0");  // dock: not measured; the wall time last
  r.run.peak_rotor_use = 0.8739123456789012;                       // every digit back
  const search::Row back = search::parse_row(search::format_row(r));
  BOOST_TEST(back.run.peak_rotor_use == r.run.peak_rotor_use);
  BOOST_TEST(back.run.saturated_rotor_updates == 3);
  BOOST_TEST(std::isnan(back.run.peak_dock_utilisation));
  const search::Row old = search::parse_row("0110,6,completed,,2.5,6.25,1250,0.001");
  BOOST_TEST(std::isnan(old.run.peak_rotor_use));
  BOOST_TEST(search::format_row(old, false) == "0110,6,completed,,2.5,6.25,1250,0.001");
  BOOST_CHECK_THROW(search::parse_row(line, false), std::invalid_argument);
  BOOST_CHECK_THROW(search::parse_row("0110,6,completed,,2.5,6.25,1250,1,0.001", true), std::invalid_argument);
}

// A file written before the margins (the stored ground truth's header) resumes, and its new
// rows keep its eight columns.
BOOST_AUTO_TEST_CASE(a_results_file_without_margins_resumes_without_them) {
  const std::string path = test::scratch_path("margins_old.csv");
  const search::ResultsStamp stamp{{{"form", "x"}, {"modules", "4"}}};
  {
    std::ofstream f(path);
    f << "# modopt search results v2\n# form: x\n# modules: 4\n"
      << search::kResultsColumnsWithoutMargins << "\n0110,6,completed,,2.5,6.25,1250,0.001\n";
  }
  search::ResultsWriter w(path, stamp, true, false);
  BOOST_TEST(!w.writes_margins());
  BOOST_TEST(w.resumed_rows() == 1);
  search::Row r = search::parse_row("1001,6,completed,,2.5,6.25,1250,0.001");
  r.run.peak_rotor_use = 0.5;
  w.write(r);
  BOOST_TEST(w.rows().size() == 1u);  // the rows it was opened with
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) last = line;
  BOOST_TEST(last == "1001,6,completed,,2.5,6.25,1250,0.001");
  // The current header writes them.
  search::ResultsWriter fresh(test::scratch_path("margins_new.csv"), stamp, false, true);
  BOOST_TEST(fresh.writes_margins());
}
