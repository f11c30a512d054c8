#define BOOST_TEST_MODULE cli_margins
#include <boost/test/unit_test.hpp>

#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

// `search --top`, `--dock-loads` and `--dock-limit` from the command line, checked with
// `modopt loads`.
using modopt::test::contains;
using modopt::test::run_cli;
using modopt::test::scratch_path;

namespace {

const std::string kTask = " --form rect:2x3 --trajectory lissajous:2 --quiet";

nlohmann::json json_of(const std::string& args, int exit_code = 0) {
  const auto r = run_cli(args);
  BOOST_REQUIRE_MESSAGE(r.exit_code == exit_code, args + " -> " + r.out);
  return nlohmann::json::parse(r.out);
}

}  // namespace

BOOST_AUTO_TEST_CASE(top_lists_the_best_completed_configurations_with_their_margins) {
  const auto j = json_of("search --method exhaustive --dock-loads --json --top 4" + kTask);
  const auto& top = j["top"]["configurations"];
  BOOST_REQUIRE(top.size() == 4u);
  BOOST_TEST(top[0]["bits"] == j["best_config"]);
  BOOST_TEST(j["best_row"]["bits"] == j["best_config"]);
  for (std::size_t i = 0; i < top.size(); ++i) {
    BOOST_TEST(top[i]["outcome"] == "completed");
    BOOST_TEST(top[i]["peak_rotor_use"].is_number());
    BOOST_TEST(top[i]["peak_roll_rad"].is_number());
    BOOST_TEST(top[i]["peak_dock_utilisation"].is_number());
    if (i) BOOST_TEST(top[i]["effort_n_s"].get<double>() >= top[i - 1]["effort_n_s"].get<double>());
  }
  // Measured on the best two (the next test holds it to tight CVODE): 8.8e-7 at the defaults.
  BOOST_TEST(j["top"]["effort_accuracy_relative"].get<double>() > 1e-11);
  BOOST_TEST(j["top"]["effort_accuracy_relative"].get<double>() < 1e-5);
  // rect:2x3 is symmetric: its best configuration has mirror images of the same effort.
  BOOST_TEST(j["top"]["within_accuracy_of_best"].get<int>() >= 2);

  const auto text = run_cli("search --method exhaustive --top 3" + kTask);
  BOOST_TEST(text.exit_code == 0);
  BOOST_TEST(contains(text.out, "configuration  effort (N s)  vs best (rel)  rotor use (f/f_max)"), text.out);
  BOOST_TEST(contains(text.out, "differ by less than the effort's accuracy ("), text.out);
  BOOST_TEST(contains(text.out, " relative; measured: 001100 and "), text.out);
  BOOST_TEST(contains(text.out, "  rotor use         peak f/f_max"), text.out);
}

// The accuracy the tie sentence states is measured on the best two it ranks: it bounds their
// efforts' errors against CVODE at rtol 1e-11 (converged to 1e-11 here), at the defaults and
// where the settings leave them (a stiff roll loop, a heavy roll inertia that saturates rotors, an
// RK4 step beyond the period, CVODE at its default tolerance). Before it was measured, 1e-5
// scaled from the defaults' steps: 1.6e-8 stated for a 2.8 % error (docs/architecture.md).
BOOST_AUTO_TEST_CASE(the_stated_effort_accuracy_bounds_the_best_two_against_tight_cvode) {
  const std::string stiff = scratch_path("stiff_roll.json"), heavy = scratch_path("heavy_roll.json");
  std::ofstream(stiff) << R"({"roll": {"kp": 1e5, "kd": 632.4555320336759}})";
  std::ofstream(heavy) << R"({"roll_inertia_kg_m2": 1e-4})";
  const std::string tasks[] = {kTask,
                               kTask + " --params " + stiff,
                               kTask + " --params " + stiff + " --integrator rk4",
                               kTask + " --params " + heavy,
                               kTask + " --integrator rk4 --rk4-step 1",
                               kTask + " --integrator cvode"};
  double tightest = 1;
  for (const std::string& task : tasks) {
    const auto j = json_of("search --method exhaustive --json --top 2" + task)["top"];
    const double accuracy = j["effort_accuracy_relative"];
    BOOST_TEST(contains(j["effort_accuracy_source"], "measured: "), task);
    std::string flight = task.substr(0, task.find(" --integrator"));
    flight.erase(flight.find(" --quiet"), 8);  // simulate has no --quiet
    double largest_error = 1e-9;               // of the two rows, relative; the floor keeps a lucky zero from deciding
    for (const auto& row : j["configurations"]) {
      const double effort = row["effort_n_s"];
      const double exact = json_of("simulate --json --integrator cvode --rtol 1e-11 --atol 1e-13 --config " +
                                   row["bits"].get<std::string>() + flight)["effort_n_s"];
      BOOST_TEST(std::abs(effort - exact) <= accuracy * exact,
                 task << " " << row["bits"] << ": " << (effort - exact) / exact << " against " << accuracy);
      largest_error = std::max(largest_error, std::abs(effort - exact) / exact);
    }
    // A bound, not a blanket: within two orders of the error it bounds, in every case.
    BOOST_TEST(accuracy <= 100 * largest_error, task << ": " << accuracy << " against " << largest_error);
    tightest = std::min(tightest, accuracy);
  }
  BOOST_TEST(tightest < 1e-5);  // not a blanket large number
}

BOOST_AUTO_TEST_CASE(a_search_under_a_dock_limit_returns_a_configuration_that_loads_confirms) {
  const auto free = json_of("search --method exhaustive --dock-loads --json --top 64" + kTask);
  const double best_peak = free["best_row"]["peak_dock_utilisation"];
  double limit = -1;  // the largest peak below the unconstrained optimum's
  for (const auto& r : free["top"]["configurations"])
    if (r["peak_dock_utilisation"].get<double>() < best_peak)
      limit = std::max(limit, r["peak_dock_utilisation"].get<double>());
  BOOST_REQUIRE(limit > 0);
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", limit);
  const std::string out = scratch_path("dock_limit.csv");
  for (const std::string method : {"exhaustive", "guided"}) {
    const auto limited =
        json_of("search --method " + method + " --dock-limit " + text + " --json --overwrite --out " + out + kTask);
    const std::string best = limited["best_config"];
    BOOST_TEST(best != free["best_config"].get<std::string>());
    const auto loads = json_of("loads --form rect:2x3 --trajectory lissajous:2 --json --config " + best);
    BOOST_TEST(loads["peak_utilisation"].get<double>() <= limit, method);
    std::ifstream in(out);
    int overloads = 0;
    for (std::string line; std::getline(in, line);)
      if (contains(line, ",dock-overload,")) {
        ++overloads;
        BOOST_TEST(contains(line, "between cells ("), line);
      }
    BOOST_TEST(overloads > 0, method);
  }
}

BOOST_AUTO_TEST_CASE(a_simulation_over_its_dock_limit_fails_with_a_reason) {
  const auto j = json_of("simulate --form rect:2x3 --config 100001 --dock-limit 0.001 --json 2>/dev/null", 1);
  BOOST_TEST(j["outcome"] == "dock-overload");
  BOOST_TEST(contains(j["reason"], "between cells ("), j["reason"]);
  BOOST_TEST(contains(j["reason"], "(limit 0.001) at t = 0.000000 s"), j["reason"]);
  BOOST_TEST(j["effort_n_s"].is_null());
  const auto plain = json_of("simulate --form rect:2x3 --config 100001 --json");
  BOOST_TEST(plain["peak_dock_utilisation"].is_null());
  BOOST_TEST(plain["peak_rotor_use"].get<double>() > 0);
}

BOOST_AUTO_TEST_CASE(bad_margin_options_are_refused_by_name) {
  const std::pair<std::string, std::string> cases[] = {
      {"simulate --form rect:2x3 --config 100001 --dock-limit -1", "dock_limit must lie in"},
      {"simulate --form rect:2x3 --config 100001 --dock-loads --magnet-pull-n 0", "magnet_pull_n must lie in"},
      {"search --form rect:2x3 --top 0", "--top"},
      {"search --form rect:2x3 --wrenches x.csv --dock-limit 1", "--dock-limit is not used by a wrench-set task"}};
  for (const auto& [args, message] : cases) {
    const auto r = run_cli(args);
    BOOST_TEST(r.exit_code == 2, args);
    BOOST_TEST(contains(r.out, message), args << " -> " << r.out);
  }
}

// The stored ground truth predates the margins: cut short, it resumes, and the rows it gains keep
// its eight columns and match the stored ones.
BOOST_AUTO_TEST_CASE(a_stored_ground_truth_file_resumes_in_its_own_columns) {
  const std::string stored = modopt::test::data_path("ground_truth/lissajous/rect-2x5.csv.gz");
  const std::string cut = scratch_path("ground_truth_cut.csv"), full = scratch_path("ground_truth_full.csv");
  BOOST_REQUIRE(modopt::test::run_shell("gzip -dc " + stored + " > " + full + " && head -n 508 " + full + " > " + cut)
                    .exit_code == 0);
  const auto r = run_cli("search --form " + modopt::test::data_path("forms/rect-2x5.txt") +
                         " --method exhaustive --threads 2 --quiet --resume --out " + cut);
  BOOST_TEST(r.exit_code == 0, r.out);
  // The rows as stored (efforts to rounding, as tests/support/ground_truth.sh holds them), the header
  // included, and the last row, appended now, with as many cells as the stored one.
  const auto same = modopt::test::run_shell("python3 " + modopt::test::data_path("../tests/support/rows_within.py") +
                                            " " + stored + " " + cut);
  BOOST_TEST(same.exit_code == 0, same.out);
  const auto cells = [](const std::string& path) {
    return modopt::test::run_shell("tail -n 1 " + path + " | tr -cd , | wc -c").out;
  };
  BOOST_TEST(cells(cut) == cells(full));
}

// exhaustive-bound stops runs at the bound and subgroup flies a part of the space: their --top
// ranks only the runs flown to the end, and its accuracy sentence cannot speak for the others
// (adversarial finding 1). Along lissajous:2 the bound stops 26 of rect:2x3's 64 runs.
BOOST_AUTO_TEST_CASE(top_says_which_runs_it_ranks) {
  const auto full = json_of("search --method exhaustive --json --top 5" + kTask);
  BOOST_TEST(full["top"]["ranks_among"] == "every configuration");
  BOOST_TEST(full["top"]["stopped_at_bound"] == 0);
  BOOST_TEST(full["top"]["configurations_flown"] == 64);
  const auto bound = json_of("search --method exhaustive-bound --json --top 5" + kTask);
  BOOST_TEST(bound["top"]["ranks_among"] == "runs flown to completion");
  BOOST_TEST(bound["pruned_bound"].get<long>() > 0);
  BOOST_TEST(bound["top"]["stopped_at_bound"] == bound["pruned_bound"]);
  BOOST_TEST(bound["top"]["configurations"][0]["bits"] == full["top"]["configurations"][0]["bits"]);
  const auto subgroup = json_of("search --method subgroup --json --top 3" + kTask);
  BOOST_TEST(subgroup["top"]["ranks_among"] == "configurations flown");
  BOOST_TEST(subgroup["top"]["configurations_flown"] == subgroup["configurations_simulated"]);

  const auto text = run_cli("search --method exhaustive-bound --top 5" + kTask);
  const std::string stopped = std::to_string(bound["pruned_bound"].get<long>());
  BOOST_TEST(contains(text.out, "top 3 of the runs flown to completion; the " + stopped +
                                    " runs stopped at the bound are not ranked"),
             text.out);
  BOOST_TEST(contains(text.out, "\nrank (completed)  configuration"), text.out);
  BOOST_TEST(contains(text.out, "the " + stopped +
                                    " runs stopped at the bound are worse than the best by an amount "
                                    "not measured, possibly less than the effort's accuracy"),
             text.out);
  const auto sub_text = run_cli("search --method subgroup --top 3" + kTask);
  BOOST_TEST(contains(sub_text.out, "\nrank (flown)  configuration"), sub_text.out);
  BOOST_TEST(contains(sub_text.out,
                      "this covers only the " + subgroup["configurations_simulated"].dump() + " configurations flown"),
             sub_text.out);
  const auto full_text = run_cli("search --method exhaustive --top 3" + kTask);
  BOOST_TEST(contains(full_text.out, "top 3 completed configurations (peak |roll|"), full_text.out);
  BOOST_TEST(!contains(full_text.out, "not ranked"), full_text.out);
}

// A wrench set's effort is a sum of exact allocations, so its captions say "exact", not "0
// relative": rect:2x3's three mirror configurations over lateral-and-yaw have the same effort, a
// run stopped at the bound is worse than the best (its partial sum passed the least complete
// effort), and the best of climb-and-turn has less effort than the next.
BOOST_AUTO_TEST_CASE(top_of_a_wrench_set_says_its_effort_is_exact) {
  const std::string task = " --form rect:2x3 --quiet --top 3 --wrenches " + modopt::test::data_path("wrenches/");
  const auto bound = run_cli("search --method exhaustive-bound" + task + "lateral-and-yaw.csv");
  BOOST_REQUIRE_MESSAGE(bound.exit_code == 0, bound.out);
  BOOST_TEST(!contains(bound.out, "0 relative"), bound.out);
  BOOST_TEST(contains(bound.out, "the best 3 have the same effort (exact: "), bound.out);
  BOOST_TEST(contains(bound.out, " runs stopped at the bound are worse than the best (their partial sums passed it"),
             bound.out);
  const auto j = json_of("search --method exhaustive --json" + task + "lateral-and-yaw.csv");
  BOOST_TEST(j["top"]["effort_accuracy_relative"] == 0.0);
  BOOST_TEST(j["top"]["within_accuracy_of_best"] == 3);
  const auto climb = run_cli("search --method exhaustive" + task + "climb-and-turn.csv");
  BOOST_TEST(contains(climb.out, "the best has less effort than the next (exact: "), climb.out);
  BOOST_TEST(!contains(climb.out, "0 relative"), climb.out);
}
