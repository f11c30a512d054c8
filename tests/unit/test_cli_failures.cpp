#define BOOST_TEST_MODULE cli_failures
#include <boost/test/unit_test.hpp>

#include "test_support.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

// The text and --json answers of `search` and `simulate`: a header with units, counts as numbers,
// and why nothing flew (docs/static_feasibility.md), checked against the results file's rows.
using modopt::test::contains;
using modopt::test::run_cli;
using modopt::test::run_shell;
using modopt::test::scratch_path;

namespace {

// 70 g modules: 0.07 · 9.81 / 4 = 0.172 N per rotor, above 0.149 N.
std::string heavy_params() {
  const std::string path = scratch_path("heavy_module.json");
  std::ofstream(path) << R"({"mass_kg": 0.07})";
  return path;
}

// A sway along x, 1 m/s^2 at t = 0: configuration 0000 (every module pushing along y) cannot give it.
std::string sway_x() {
  const std::string path = scratch_path("sway_x.json");
  std::ofstream(path) << R"({"type": "lissajous", "amplitude_m": [1, 0, 0], "frequency_rad_s": [1, 1, 1],)"
                         R"( "phase_rad": [1.5707963267948966, 0, 0], "duration_s": 1})";
  return path;
}

// The --json answer of a negative outcome (exit 1, its message on stderr).
nlohmann::json json_of_failure(const std::string& args) {
  return nlohmann::json::parse(run_shell("\"$MODOPT\" " + args + " --json 2>/dev/null").out);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> words_of(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace

BOOST_AUTO_TEST_CASE(search_that_finds_nothing_says_why_in_text_and_json) {
  const std::string csv = scratch_path("heavy_rows.csv");
  const std::string search =
      "search --form rect:2x2 --params " + heavy_params() + " --trajectory hover:0.2 --method exhaustive --quiet";
  const auto text = run_cli(search + " --out " + csv + " --overwrite");
  BOOST_TEST(text.exit_code == 1, text.out);
  BOOST_TEST(contains(text.out, "effort [N s]"), text.out);
  BOOST_TEST(contains(text.out, "[a] configurations in the method's space: 2^n"), text.out);
  BOOST_TEST(contains(text.out, "no configuration completed the task: 16 of 16 considered failed"), text.out);
  BOOST_TEST(contains(text.out,
                      "static reason     hover needs 0.172 N per rotor (4 modules, 0.28 kg); "
                      "rotor_force_max_n is 0.149 N"),
             text.out);

  // The counts by outcome are those of the results file's rows (outcome: the third column).
  std::map<std::string, long> outcomes;
  std::ifstream rows(csv);
  long data_rows = 0;
  for (std::string line; std::getline(rows, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("bits,", 0) == 0) continue;
    std::string cell;
    std::istringstream cells(line);
    for (int c = 0; c < 3; ++c) std::getline(cells, cell, ',');
    ++outcomes[cell], ++data_rows;
  }
  BOOST_TEST(data_rows == 16);
  const auto json = run_shell("\"$MODOPT\" " + search + " --json 2>/dev/null");
  BOOST_TEST(json.exit_code == 1);
  const auto j = nlohmann::json::parse(json.out);
  BOOST_TEST(j["configurations_total"].is_number_integer());
  BOOST_TEST(j["configurations_total"].get<long>() == 16);
  BOOST_TEST(j["failures"]["failed"].get<long>() == 16);
  for (const auto& [outcome, count] : outcomes) {
    BOOST_TEST(j["failures"]["by_outcome"][outcome].get<long>() == count, outcome);
    BOOST_TEST(contains(text.out, outcome + " " + std::to_string(count)), outcome);
  }
  BOOST_TEST(j["static_reasons"].size() == 1u);
  BOOST_TEST(j["static_reasons"][0]["quantity"] == "hover");
}

BOOST_AUTO_TEST_CASE(search_table_has_a_header_with_units_over_its_row) {
  const std::string search = "search --form rect:2x5 --trajectory hover:0.1 --method subgroup --quiet";
  const auto text = run_cli(search);
  BOOST_TEST_REQUIRE(text.exit_code == 0, text.out);
  const auto lines = lines_of(text.out);
  BOOST_TEST_REQUIRE(lines.size() == 6u, text.out);  // then the best run's margins (test_cli_margins.cpp)
  BOOST_TEST(lines[3].rfind("  rotor use", 0) == 0u, lines[3]);
  BOOST_TEST(lines[0].rfind("method", 0) == 0u, lines[0]);
  BOOST_TEST(contains(lines[0], "wall [s]"), lines[0]);
  BOOST_TEST(lines[2] == "[a] configurations in the method's space: sum of 2^|G| over the subgroups (Alg. 3)");
  const auto j = nlohmann::json::parse(run_cli(search + " --json").out);
  const auto row = words_of(lines[1]);
  BOOST_TEST_REQUIRE(row.size() == 11u, lines[1]);
  BOOST_TEST(row[0] == "subgroup");
  BOOST_TEST(row[2] == j["best_config"].get<std::string>());
  BOOST_TEST(std::stod(row[3]) == j["best_effort"].get<double>(), boost::test_tools::tolerance(1e-5));
  BOOST_TEST(row[4] == "36");  // Σ 2^|G| of the 2x5 rectangle (Fig. 8)
  BOOST_TEST(j["configurations_total"].get<long>() == 36);
  BOOST_TEST(std::stol(row[6]) == j["configurations_simulated"].get<long>());
  BOOST_TEST(j["failures"]["failed"].get<long>() == 0);
  BOOST_TEST(j["static_reasons"].empty());
}

BOOST_AUTO_TEST_CASE(failed_simulate_prints_no_zeros_that_look_like_results) {
  const std::string sim = "simulate --form rect:2x2 --config 0000 --trajectory " + sway_x();
  const auto text = run_cli(sim);
  BOOST_TEST(text.exit_code == 1, text.out);
  BOOST_TEST(contains(text.out, "effort            none (the run did not complete); partial effort"), text.out);
  BOOST_TEST(!contains(text.out, "rms 0 cm"), text.out);
  BOOST_TEST(contains(text.out,
                      "static reason     the trajectory asks for 1 m/s^2 along x at t = 0 s; "
                      "configuration 0000 can give 0 m/s^2 (0 of 4 modules push along x"),
             text.out);
  const auto j = json_of_failure(sim);
  BOOST_TEST(j["effort_n_s"].is_null());
  for (const char* error : {"rms_position_error_m", "max_position_error_m", "max_attitude_error_rad"})
    BOOST_TEST(j[error].is_null(), error << " of a run stopped at t = 0: " << j[error]);
  BOOST_TEST(j["static_reasons"][0]["quantity"] == "lateral x");
  BOOST_TEST(contains(text.out, "  outcome           " + j["outcome"].get<std::string>() + " at t = "), text.out);
}

// A flight stopped at t = 0 measured no dock load: `loads` says so and its peaks are null, not 0;
// `draw --loads` leaves the docks uncoloured, and a flight that stopped later colours them by the
// time flown; both are a negative outcome naming why.
BOOST_AUTO_TEST_CASE(dock_loads_of_a_failed_flight_are_not_zeros) {
  const std::string loads = "loads --form rect:2x2 --config 0000 --trajectory " + sway_x();
  const auto text = run_cli(loads);
  BOOST_TEST(text.exit_code == 1, text.out);
  BOOST_TEST(contains(text.out, "dock loads        none: nothing was flown"), text.out);
  BOOST_TEST(!contains(text.out, "worst dock"), text.out);
  const auto j = json_of_failure(loads);
  BOOST_TEST(j["peak_utilisation"].is_null());
  BOOST_TEST(j["worst_dock"].is_null());
  BOOST_TEST(j["docks"].size() == 4u);
  for (const auto& dock : j["docks"]) BOOST_TEST(dock["peak_utilisation"].is_null());
  for (const auto& cut : j["cuts"]) BOOST_TEST(cut["peak_force_n"].is_null());

  const auto none = run_shell("\"$MODOPT\" draw --form rect:2x2 --config 0000 --loads " + sway_x() + " 2>&1");
  BOOST_TEST(none.exit_code == 1, none.out);
  BOOST_TEST(!contains(none.out, "data-utilisation"), none.out);
  BOOST_TEST(contains(none.out, "stopped at t = 0 s, infeasible: allocation infeasible"), none.out);
  BOOST_TEST(contains(none.out, "the docks are not coloured"), none.out);
  // Yawing 100 rad in 1 s: the structure follows for 0.04 s, then Mz runs out.
  const std::string spin = scratch_path("spin.json");
  std::ofstream(spin) << R"({"type": "waypoints", "points": [[0, 0, 0], [1, 0, 0]], "times_s": [0, 1],)"
                         R"( "yaw_rad": [0, 100]})";
  const auto part = run_shell("\"$MODOPT\" draw --form rect:2x3 --config 001110 --loads " + spin + " 2>&1");
  BOOST_TEST(part.exit_code == 1, part.out);
  BOOST_TEST(contains(part.out, "data-utilisation"), part.out);
  BOOST_TEST(contains(part.out, "the docks show the loads of the time flown only"), part.out);
  BOOST_TEST(run_cli("draw --form rect:2x3 --config 001110 --loads hover:0.2").exit_code == 0);
}

// The flight that failed in its first period (a point at 1e300 m; split kept the effort of the
// period it failed in, adversarial finding 6) is now refused before it flies, whatever the
// integrator: beyond 1e9 m a double resolves less than a micrometre (docs/trajectories.md).
BOOST_AUTO_TEST_CASE(a_waypoint_beyond_reach_is_refused_before_any_flight) {
  const std::string path = scratch_path("huge_waypoints.json");
  std::ofstream(path) << R"({"type": "waypoints", "points": [[0, 0, 0], [1e300, 0, 0]], "times_s": [0, 1]})";
  for (const std::string integrator : {"split", "rk4", "cvode"}) {
    const auto r =
        run_cli("simulate --form rect:2x3 --config 001110 --trajectory " + path + " --integrator " + integrator);
    BOOST_TEST(r.exit_code == 2, integrator);
    BOOST_TEST(contains(r.out, "point 2 = 1e+300 is beyond 1e+09"), r.out);
  }
}

// A form with no full-rank configuration (two modules lie on a line): the -rank methods prune
// every configuration, and say that, not that the configurations tried failed (finding 7).
BOOST_AUTO_TEST_CASE(rank_methods_say_when_no_configuration_has_full_rank) {
  const std::string form = scratch_path("two_modules.json");
  std::ofstream(form) << R"({"name": "two", "cells": [[0, 0], [1, 0]]})";
  for (const std::string method : {"exhaustive-rank", "subgroup-rank", "guided-rank"}) {
    const auto r = run_cli("search --form " + form + " --trajectory hover:0.2 --quiet --method " + method);
    BOOST_TEST(r.exit_code == 1, method);
    const std::string unpruned = method.substr(0, method.size() - 5);
    BOOST_TEST(contains(r.out,
                        "every configuration of this form is singular: its modules lie on one line, which has "
                        "no moment about that line; use " +
                            unpruned + "\n"),
               r.out);
    BOOST_TEST(!contains(r.out, "static reason     none"), r.out);
    if (method == "guided-rank") {
      BOOST_TEST(!contains(r.out, "0 of 0 considered failed"), r.out);
      BOOST_TEST(!contains(r.out, "by outcome"), r.out);
    }
  }
}

// A square is no line, however loose the rank tolerance: at --rank-tol 0.5 every configuration
// of rect:2x2 is pruned, and that is what is said (the (Fz, Mx, My) block's rank, tested with the
// tolerance, called it "a line"). Stairs are no line either; a row is.
BOOST_AUTO_TEST_CASE(one_line_is_the_cells_geometry_not_a_tolerance) {
  const auto square =
      run_cli("search --form rect:2x2 --trajectory hover:0.05 --quiet --method guided-rank --rank-tol 0.5");
  BOOST_TEST(square.exit_code == 1, square.out);
  BOOST_TEST(!contains(square.out, "lie on one line"), square.out);
  BOOST_TEST(contains(square.out, "is singular (rank(S(k)) < 6) and was pruned unflown; use guided"), square.out);
  const std::string diagonal = scratch_path("diagonal.json");
  std::ofstream(diagonal) << R"({"name": "stairs", "cells": [[0, 0], [1, 0], [1, 1], [2, 1]]})";
  const auto stairs = run_cli("search --form " + diagonal + " --trajectory hover:0.05 --quiet --method guided-rank");
  BOOST_TEST(!contains(stairs.out, "lie on one line"), stairs.out);  // connected stairs are not a line
  BOOST_TEST(contains(run_cli("search --form line:5 --trajectory hover:0.05 --quiet --method exhaustive-rank").out,
                      "its modules lie on one line"));
}

// With --svg, stdout is the drawing or nothing (finding 9); the table goes to stderr.
BOOST_AUTO_TEST_CASE(design_svg_prints_nothing_when_nothing_flies) {
  const std::string wrenches = scratch_path("too_heavy_wrench.csv");
  std::ofstream(wrenches) << "0,0,2.4,0,0,0\n";  // 2.4 N: more than three modules' 1.79 N
  const std::string design = "\"$MODOPT\" design --modules 3 --wrenches " + wrenches + " --svg";
  const auto out = run_shell(design + " 2>/dev/null");
  BOOST_TEST(out.exit_code == 1);
  BOOST_TEST(out.out.empty(), out.out);
  BOOST_TEST(contains(run_shell(design + " 2>&1 >/dev/null").out, "forms searched"));
}

// A wrench set's --top: efforts in N, and no margin columns (finding 11); the best's static
// margins are printed above it.
BOOST_AUTO_TEST_CASE(wrench_set_top_has_its_unit_and_no_margin_columns) {
  const std::string wrenches = scratch_path("two_wrenches.csv");
  std::ofstream(wrenches) << "0,0,2.4,0,0,0\r\n0.1,0,2.4,0,0,0\r\n";
  const auto r = run_cli("search --form rect:2x3 --method exhaustive --wrenches " + wrenches + " --quiet --top 2");
  BOOST_TEST(r.exit_code == 0, r.out);
  BOOST_TEST(contains(r.out, "configuration  effort (N)  vs best (rel)\n"), r.out);
  BOOST_TEST(!contains(r.out, "N s"), r.out);
  BOOST_TEST(contains(r.out, "roll              peak |phi| asked 2.386 deg"), r.out);  // atan2(0.1 / 6, 0.4)
  BOOST_TEST(!contains(r.out, "beyond the limit"), r.out);
}

// A wrench set's margins are those of its static allocations. 2.5 N of Fx at hover on rect:2x3
// takes all six modules turned, each with Fy 0.417 N on Fz 0.392 N: 46.7° past the 45° roll
// limit, which the box of eq. (6) allows (|Fy| <= 0.421 N) and the row and the text say; within
// the limit every Fz would need 0.417 N, more than hover's, so ipopt-cone finds no configuration.
BOOST_AUTO_TEST_CASE(a_wrench_set_row_says_when_its_allocation_passes_the_roll_limit) {
  const std::string wrenches = scratch_path("roll_past_limit.csv");
  std::ofstream(wrenches) << "-2.5,0,2.3544,0,0,0\n";
  const std::string search = "search --form rect:2x3 --method exhaustive --quiet --wrenches " + wrenches;
  const auto box = nlohmann::json::parse(run_cli(search + " --json").out);
  BOOST_TEST(box["best_config"] == "111111");
  BOOST_TEST(box["best_row"]["peak_roll_rad"].get<double>() == std::atan2(2.5 / 6, 2.3544 / 6),
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(box["best_row"]["peak_rotor_use"].get<double>() == std::hypot(2.5 / 6, 2.3544 / 6) / 4 / 0.149,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(
      contains(run_cli(search).out, "46.72 deg, limit 45 deg (roll_limit_rad)\n                    beyond the limit"));
  BOOST_TEST(run_shell("\"$MODOPT\" " + search + " --allocator ipopt-cone >/dev/null 2>&1").exit_code == 1);
  BOOST_TEST(json_of_failure(search + " --allocator ipopt-cone")["best_row"].is_null());
}

// No static bound is exceeded: the text says what the bounds leave out and points at the failures,
// not at "the configurations tried" (every run here overloads a dock, which the bounds omit).
BOOST_AUTO_TEST_CASE(within_the_static_bounds_the_text_points_at_the_failures) {
  const auto r =
      run_cli("search --form rect:2x3 --trajectory lissajous:1 --dock-limit 0.001 --quiet --method exhaustive");
  BOOST_TEST(r.exit_code == 1, r.out);
  BOOST_TEST(contains(r.out, "static reason     none: the task is within the best configuration's static bounds"),
             r.out);
  BOOST_TEST(contains(r.out,
                      "the closed loop's tracking and the dock limits; the failures listed above say what "
                      "stopped each configuration\n"),
             r.out);
  BOOST_TEST(!contains(r.out, "configurations tried"), r.out);
}
