#define BOOST_TEST_MODULE design
#include <boost/test/unit_test.hpp>

#include "modopt/design/design.hpp"
#include "modopt/design/design_file.hpp"
#include "modopt/design/report.hpp"
#include "modopt/errors.hpp"
#include "modopt/experiment/run.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

using namespace modopt;
using modopt::test::contains;
using modopt::test::error_of;

namespace {

// lateral-and-yaw scaled to n modules (it is written for 10): the same loads per module.
std::string scaled_wrenches(int n) {
  const std::string path = test::scratch_path("design-wrenches-" + std::to_string(n) + ".csv");
  std::ifstream in(test::data_path("wrenches/lateral-and-yaw.csv"));
  std::ofstream out(path);
  std::string line;
  std::getline(in, line);
  out << line << '\n';
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream cells(line);
    for (int i = 0; i < 6; ++i) {
      double w;
      cells >> w;
      out << (i ? "," : "") << w * n / 10.0;
    }
    out << '\n';
  }
  return path;
}

experiment::Experiment wrench_task(int n) {
  experiment::Experiment e;
  e.wrenches = scaled_wrenches(n);
  e.search.threads = 2;
  return e;
}

experiment::Experiment trajectory_task() {
  experiment::Experiment e;
  e.trajectory = "lissajous:2";
  e.search.threads = 2;
  return e;
}

design::Options options(int n, design::Mode mode) {
  design::Options o;
  o.modules = n;
  o.mode = mode;
  return o;
}

// Each form's exact answer from modopt::search alone: form index -> (bits, effort).
std::map<long, std::pair<std::string, double>> exhaustive_form_by_form(const experiment::Experiment& task, int n) {
  std::map<long, std::pair<std::string, double>> best;
  long index = 0;
  for_each_fixed_polyomino(n, std::nullopt, [&](const std::vector<Cell>& cells) {
    experiment::Experiment e = task;
    e.search.method = search::Method::exhaustive;
    Form f;
    f.cells = cells;
    const experiment::PreparedSearch p = experiment::prepare_search(e, Structure(f, e.module));
    const search::Result r = search::run_search(*p.structure, *p.evaluator, p.options);
    best[index++] = {r.best_config, r.best_effort.value_or(NAN)};
  });
  return best;
}

void check_agrees_with_exhaustive(const experiment::Experiment& task, int n) {
  const design::Summary s = design::run_design(task, options(n, design::Mode::exact));
  const auto oracle = exhaustive_form_by_form(task, n);
  BOOST_TEST(s.forms_searched == static_cast<long>(oracle.size()));
  BOOST_TEST(s.forms_candidate == count_fixed_polyominoes(n));
  for (const design::Design& d : s.ranked) {
    const auto& [bits, effort] = oracle.at(d.form_index);
    BOOST_TEST_CONTEXT("form " << d.form_index << " " << design::cells_text(d.cells)) {
      BOOST_TEST(d.completed() == !bits.empty());
      if (d.completed()) {
        BOOST_TEST(d.best.bits == bits);
        BOOST_TEST(d.best.run.effort_n_s == effort);
      }
    }
  }
  BOOST_TEST(std::is_sorted(s.ranked.begin(), s.ranked.end(), design::ranks_before));
  BOOST_TEST(s.ranked.front().completed());
}

// The ranking's content without wall times.
std::vector<std::string> ranking(const design::Summary& s) {
  std::vector<std::string> r;
  for (const design::Design& d : s.ranked)
    r.push_back(std::to_string(d.form_index) + " " + d.best.bits + " " + to_string(d.best.run.outcome) + " " +
                std::to_string(d.best.run.effort_n_s));
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(candidates_are_the_fixed_polyominoes_once_each_at_the_origin) {
  const std::vector<Form> forms = design::candidate_forms(5, {});
  BOOST_TEST(forms.size() == 63u);  // A001168
  std::set<std::string> seen;
  for (const Form& f : forms) {
    BOOST_TEST(seen.insert(design::cells_text(f.cells)).second);
    validate_form(f);
    int min_col = 99, min_row = 99;
    for (const Cell& c : f.cells) min_col = std::min(min_col, c.col), min_row = std::min(min_row, c.row);
    BOOST_TEST(min_col == 0);
    BOOST_TEST(min_row == 0);
    BOOST_TEST(design::parse_cells(design::cells_text(f.cells)) == f.cells);
  }
}

BOOST_AUTO_TEST_CASE(constraints_select_the_forms_that_meet_them) {
  design::Constraints c;
  c.max_extent = Extent{2, 2};
  BOOST_TEST(design::candidate_forms(4, c).size() == 1u);  // the square
  c.max_extent = Extent{4, 1};
  BOOST_TEST(design::candidate_forms(4, c).size() == 1u);  // the line
  design::Constraints required;
  required.required_cells = {{1, 1}};
  BOOST_TEST(design::candidate_forms(3, required).size() == 3u);  // the Ls holding the top right of their box
  design::Constraints rank;
  rank.full_rank = true;
  BOOST_TEST(design::candidate_forms(3, rank).size() == 4u);  // the two lines have no rank-6 configuration

  // Every design of a run meets them: within 3x2 and holding (0, 0).
  design::Options o = options(4, design::Mode::exact);
  o.constraints.max_extent = Extent{3, 2};
  o.constraints.required_cells = {{0, 0}};
  const design::Summary s = design::run_design(wrench_task(4), o);
  long expected = 0;
  for_each_fixed_polyomino(4, Extent{3, 2}, [&](const std::vector<Cell>& cells) {
    expected += std::count(cells.begin(), cells.end(), Cell{0, 0});
  });
  BOOST_TEST(s.forms_candidate == expected);
  BOOST_TEST(s.forms_searched == expected);
  for (const design::Design& d : s.ranked) {
    BOOST_TEST(std::count(d.cells.begin(), d.cells.end(), Cell{0, 0}) == 1);
    for (const Cell& c : d.cells) BOOST_TEST((c.col < 3 && c.row < 2));
  }
}

BOOST_AUTO_TEST_CASE(exact_mode_agrees_with_exhaustive_search_form_by_form) {
  check_agrees_with_exhaustive(wrench_task(4), 4);
  check_agrees_with_exhaustive(trajectory_task(), 3);
}

BOOST_AUTO_TEST_CASE(fast_mode_never_reports_a_better_design_than_exact_mode) {
  for (const auto& [task, n] : {std::pair{wrench_task(5), 5}, std::pair{trajectory_task(), 4}}) {
    const design::Summary exact = design::run_design(task, options(n, design::Mode::exact));
    const design::Summary fast = design::run_design(task, options(n, design::Mode::fast));
    std::map<long, double> exact_effort;
    for (const design::Design& d : exact.ranked) exact_effort[d.form_index] = d.best.run.effort_n_s;
    BOOST_TEST(fast.forms_screened == exact.forms_candidate);
    BOOST_TEST(fast.ranked.front().completed());
    BOOST_TEST(fast.ranked.front().best.run.effort_n_s >= exact.ranked.front().best.run.effort_n_s);
    for (const design::Design& d : fast.ranked)
      if (d.completed()) BOOST_TEST(d.best.run.effort_n_s >= exact_effort.at(d.form_index));
    if (!task.wrenches.empty()) {  // the score is the form's optimum: the stop is exact
      BOOST_TEST(fast.ranked.front().best.run.effort_n_s == exact.ranked.front().best.run.effort_n_s);
      BOOST_TEST(fast.forms_searched < exact.forms_searched);
    }
  }
}

// The issue's target on the sizes a test affords: fast mode finds exact mode's optimum.
BOOST_AUTO_TEST_CASE(fast_mode_finds_exact_modes_optimum_on_small_forms) {
  for (const auto& [task, n] :
       {std::pair{wrench_task(4), 4}, std::pair{trajectory_task(), 4}, std::pair{trajectory_task(), 5}}) {
    const design::Summary exact = design::run_design(task, options(n, design::Mode::exact));
    const design::Summary fast = design::run_design(task, options(n, design::Mode::fast));
    BOOST_TEST_CONTEXT("n = " << n << (task.wrenches.empty() ? " along lissajous:2" : " over the wrench set")) {
      BOOST_TEST(fast.ranked.front().best.run.effort_n_s == exact.ranked.front().best.run.effort_n_s);
      BOOST_TEST(fast.ranked.front().best.bits == exact.ranked.front().best.bits);
      BOOST_TEST(fast.configurations_simulated < exact.configurations_simulated);
    }
  }
}

// The configurations a form's guided search flies (not pruned), from modopt::search alone.
std::set<std::string> guided_flights(const experiment::Experiment& task, const Form& f) {
  experiment::Experiment e = task;
  e.search.method = search::Method::guided;
  const experiment::PreparedSearch p = experiment::prepare_search(e, Structure(f, e.module));
  search::Options so = p.options;
  std::set<std::string> flown;
  so.on_row = [&](const search::Row& r) {
    if (r.run.outcome != Outcome::pruned_singular) flown.insert(r.bits);
  };
  search::run_search(*p.structure, *p.evaluator, so);
  return flown;
}

// Along a trajectory a form's score is the least closed-loop effort of the ceil(n/2) configurations
// of least preview among its 2n of least surrogate, which plain runs of those configurations
// reproduce; its design is never worse. A form's row counts the configurations flown for it once
// each, the probe's and its guided search's, and the design every flight once.
BOOST_AUTO_TEST_CASE(a_forms_score_is_the_least_effort_of_its_best_previews_among_its_best_surrogates) {
  const experiment::Experiment task = trajectory_task();
  const int n = 5, probes = 3, previews = 10;
  const design::Summary fast = design::run_design(task, options(n, design::Mode::fast));
  BOOST_TEST(fast.forms_probed == fast.forms_screened);
  BOOST_TEST(fast.configurations_probed == probes * fast.forms_screened);
  long simulated = probes * (fast.forms_screened - fast.forms_searched), reordered = 0, reflown = 0;
  for (const design::Design& d : fast.ranked) {
    Form f;
    f.cells = d.cells;
    const experiment::PreparedSearch p = experiment::prepare_search(task, Structure(f, task.module));
    std::vector<std::pair<double, std::uint64_t>> by_surrogate;
    for (std::uint64_t i = 0; i < (1u << n); ++i)
      by_surrogate.emplace_back(p.evaluator->surrogate(config_from_index(i, n)), i);
    std::sort(by_surrogate.begin(), by_surrogate.end());
    BOOST_TEST(d.surrogate == by_surrogate.front().first);
    std::vector<std::pair<double, int>> by_preview;  // (preview, surrogate rank)
    for (int i = 0; i < previews; ++i)
      by_preview.emplace_back(p.evaluator->preview(config_from_index(by_surrogate[i].second, n)), i);
    std::sort(by_preview.begin(), by_preview.end());
    double least = INFINITY;
    std::set<std::string> flown = guided_flights(task, f);
    const std::size_t searched = flown.size();
    for (int i = 0; i < probes; ++i) {
      reordered += by_preview[i].second >= probes;
      const Config k = config_from_index(by_surrogate[by_preview[i].second].second, n);
      flown.insert(to_string(k));
      const search::Evaluation e = p.evaluator->evaluate(k, INFINITY);
      if (e.outcome == Outcome::completed) least = std::min(least, e.effort_n_s);
    }
    reflown += static_cast<long>(searched + probes - flown.size());
    simulated += static_cast<long>(flown.size());
    BOOST_TEST_CONTEXT("form " << design::cells_text(d.cells)) {
      BOOST_TEST(d.score == least);
      if (d.completed()) BOOST_TEST(d.best.run.effort_n_s <= d.score);
      BOOST_TEST(d.configurations_simulated == static_cast<long>(flown.size()));
    }
  }
  BOOST_TEST(reordered > 0);  // the previews fly configurations the surrogate alone would not
  BOOST_TEST(reflown > 0);    // guided search flies again what the probe flew: counted once
  BOOST_TEST(fast.configurations_simulated == simulated);
}

// Design rows carry the peak dock utilisation of their configuration, the value a search of that
// form alone reports for it, and a dock limit fails the configurations that exceed it.
BOOST_AUTO_TEST_CASE(design_rows_carry_the_peak_dock_utilisation_and_honour_the_dock_limit) {
  experiment::Experiment task = trajectory_task();
  task.simulation.dock_loads = true;
  const design::Summary s = design::run_design(task, options(3, design::Mode::exact));
  double highest = 0;
  for (const design::Design& d : s.ranked) {
    BOOST_REQUIRE(d.completed());
    experiment::Experiment one = task;
    one.search.method = search::Method::exhaustive;
    Form f;
    f.cells = d.cells;
    const experiment::PreparedSearch p = experiment::prepare_search(one, Structure(f, task.module));
    search::Options so = p.options;
    double peak = NAN;
    so.on_row = [&](const search::Row& r) {
      if (r.bits == d.best.bits) peak = r.run.peak_dock_utilisation;
    };
    search::run_search(*p.structure, *p.evaluator, so);
    BOOST_TEST(d.best.run.peak_dock_utilisation == peak);
    BOOST_TEST(peak > 0);
    highest = std::max(highest, peak);
  }
  experiment::Experiment limited = trajectory_task();
  const double limit = 0.999 * highest;
  limited.simulation.dock_limit = limit;
  const design::Summary l = design::run_design(limited, options(3, design::Mode::exact));
  long overloaded = 0;
  for (const design::Design& d : l.ranked) {
    if (d.completed()) BOOST_TEST(d.best.run.peak_dock_utilisation <= limit);
    else overloaded += d.best.run.outcome == Outcome::dock_overload;
  }
  BOOST_TEST(l.ranked.front().completed());
  const bool changed = overloaded > 0 || ranking(l) != ranking(s);
  BOOST_TEST(changed);
}

// A payload at a cell: only the forms holding that cell are candidates, and each is searched
// carrying it, as modopt search searches that form with that payload.
BOOST_AUTO_TEST_CASE(a_payload_at_a_cell_restricts_the_forms_to_those_holding_it) {
  experiment::Experiment task = wrench_task(4);
  task.payload = R"([{"mass_kg": 0.02, "cell": [1, 1]}])";
  const design::Summary s = design::run_design(task, options(4, design::Mode::exact));
  long holding = 0;
  for_each_fixed_polyomino(4, std::nullopt, [&](const std::vector<Cell>& cells) {
    holding += std::count(cells.begin(), cells.end(), Cell{1, 1});
  });
  BOOST_TEST(s.forms_candidate == holding);
  for (const design::Design& d : s.ranked) {
    BOOST_TEST(std::count(d.cells.begin(), d.cells.end(), Cell{1, 1}) == 1);
    experiment::Experiment one = task;
    one.search.method = search::Method::exhaustive;
    Form f;
    f.cells = d.cells;
    const experiment::PreparedSearch p =
        experiment::prepare_search(one, Structure(f, task.module, load_payload(task.payload)));
    const search::Result r = search::run_search(*p.structure, *p.evaluator, p.options);
    BOOST_TEST(d.completed() == !r.best_config.empty());
    if (d.completed()) BOOST_TEST((d.best.bits == r.best_config && d.best.run.effort_n_s == r.best_effort));
  }
  // The payload changes the answer: heavier structures need more effort for the same wrenches.
  const design::Summary unloaded = design::run_design(wrench_task(4), options(4, design::Mode::exact));
  BOOST_TEST(s.ranked.front().best.run.effort_n_s != unloaded.ranked.front().best.run.effort_n_s);
}

BOOST_AUTO_TEST_CASE(a_killed_design_resumed_ranks_as_an_uninterrupted_one) {
  for (const design::Mode mode : {design::Mode::exact, design::Mode::fast}) {
    const experiment::Experiment task = mode == design::Mode::exact ? wrench_task(4) : trajectory_task();
    design::Options o = options(4, mode);
    o.score_slack = 0.5;  // fast: more forms than its stop would search, so that the kill falls inside
    const design::Summary whole = design::run_design(task, o);
    BOOST_REQUIRE(whole.forms_searched > 3);
    const std::string path = test::scratch_path(std::string("design-resume-") + to_string(mode) + ".csv");
    std::remove(path.c_str());
    design::Run killed;
    killed.out = path;
    int written = 0;
    killed.on_design = [&](const design::Design&) {
      if (++written == 3) throw std::runtime_error("killed");
    };
    BOOST_CHECK_THROW(design::run_design(task, o, killed), std::runtime_error);
    std::ofstream(path, std::ios::app) << "7,0:0 1:0";  // a row cut short by the kill
    design::Run resumed;
    resumed.out = path;
    resumed.resume = true;
    const design::Summary again = design::run_design(task, o, resumed);
    BOOST_TEST(again.forms_resumed == 3);
    BOOST_TEST(again.forms_searched == whole.forms_searched);
    BOOST_TEST(ranking(again) == ranking(whole), boost::test_tools::per_element());
    // The file now holds every row: resuming once more searches nothing.
    const design::Summary complete = design::run_design(task, o, resumed);
    BOOST_TEST(complete.forms_resumed == whole.forms_searched);
    BOOST_TEST(ranking(complete) == ranking(whole), boost::test_tools::per_element());
  }
}

BOOST_AUTO_TEST_CASE(a_design_file_of_another_design_is_refused) {
  const std::string path = test::scratch_path("design-refused.csv");
  std::remove(path.c_str());
  design::Run run;
  run.out = path;
  design::run_design(wrench_task(3), options(3, design::Mode::exact), run);
  // The library says what exists; each front end names its own remedy (--resume, resume=True).
  BOOST_CHECK_EXCEPTION(
      design::run_design(wrench_task(3), options(3, design::Mode::exact), run), FileExistsError,
      [&](const FileExistsError& e) { return e.what() == "design file '" + path + "' exists" && e.resumable; });
  run.resume = true;
  design::Options other = options(3, design::Mode::exact);
  other.constraints.required_cells = {{0, 0}};
  BOOST_TEST(contains(error_of([&] { design::run_design(wrench_task(3), other, run); }),
                      "was written for a different design"));
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_naming_the_problem) {
  BOOST_TEST(contains(error_of([] { design::run_design(wrench_task(3), options(0, design::Mode::exact)); }),
                      "modules must lie in [1, 12], got 0"));
  design::Options far = options(3, design::Mode::exact);
  far.constraints.required_cells = {{5, 0}};
  BOOST_TEST(contains(error_of([&] { design::run_design(wrench_task(3), far); }), "lies outside every form"));
  design::Options tight = options(3, design::Mode::exact);
  tight.constraints.max_extent = Extent{1, 2};
  BOOST_TEST(contains(error_of([&] { design::run_design(wrench_task(3), tight); }), "no form of 3 modules meets"));
  experiment::Experiment with_form = wrench_task(3);
  with_form.form = "rect:1x3";
  BOOST_TEST(
      contains(error_of([&] { design::run_design(with_form, options(3, design::Mode::exact)); }), "give no form"));
  experiment::Experiment at_position = wrench_task(3);
  at_position.payload = R"([{"mass_kg": 0.01, "position_m": [0.01, 0, 0]}])";
  BOOST_TEST(contains(error_of([&] { design::run_design(at_position, options(3, design::Mode::exact)); }),
                      "payload masses must sit at cells"));
  experiment::Experiment off_every_form = wrench_task(3);
  off_every_form.payload = R"([{"mass_kg": 0.01, "cell": [3, 0]}])";
  BOOST_TEST(contains(error_of([&] { design::run_design(off_every_form, options(3, design::Mode::exact)); }),
                      "payload cell 3,0 lies outside every form of 3 modules"));
  BOOST_TEST(contains(error_of([] { design::parse_mode("best"); }), "known: exact, fast, local"));
  BOOST_TEST(contains(error_of([] { design::run_design(wrench_task(3), options(13, design::Mode::fast)); }),
                      "--method local searches over forms"));
  BOOST_TEST(contains(error_of([] { design::parse_cells("0:0 1"); }), "expected col:row"));
}

BOOST_AUTO_TEST_CASE(design_rows_round_trip_through_text) {
  design::Design d;
  d.form_index = 12;
  d.cells = {{0, 1}, {0, 0}, {1, 0}};
  d.surrogate = 1.5;
  d.score = std::numeric_limits<double>::infinity();
  d.configurations_considered = 8, d.configurations_simulated = 7, d.wall_time_s = 0.25;
  d.best.run.peak_dock_utilisation = 0.625;
  d.best.bits = "010";
  d.best.rank = 5;
  d.best.run.outcome = Outcome::diverged;
  d.best.run.reason = "diverged at t = 1.5 s, \"far\"";
  d.best.run.time_reached_s = 1.5;
  const design::Design back = design::parse_design(design::format_design(d));
  BOOST_TEST(design::format_design(back) == design::format_design(d));
  BOOST_TEST(back.best.run.reason == d.best.run.reason);
  BOOST_TEST(std::isinf(back.score));
  BOOST_TEST(back.surrogate == 1.5);
  BOOST_TEST(back.best.run.peak_dock_utilisation == 0.625);
  BOOST_TEST(contains(error_of([] { design::parse_design("1,0:0,,,1,1"); }), "too few columns"));
  // The header names every column a row has (v1 left the search row's margins unnamed).
  const std::string header = design::kDesignColumns, row = design::format_design(d);
  BOOST_TEST(std::count(header.begin(), header.end(), ',') ==
             std::count(row.begin(), row.end(), ',') - 1);  // less the comma quoted in the reason
}

// When no form flies, design says why, as search does: the static bound no configuration meets.
BOOST_AUTO_TEST_CASE(the_command_line_says_why_nothing_flies) {
  const std::string weak = test::scratch_path("design-weak.json");
  std::ofstream(weak) << R"({"rotor_force_max_n": 0.001})";
  const auto r = test::run_cli("design --modules 3 --trajectory lissajous:1 --threads 1 --params " + weak);
  BOOST_TEST(r.exit_code == 1, r.out);
  BOOST_TEST(contains(r.out, "static reason     hover needs"), r.out);
  BOOST_TEST(contains(r.out, "rotor_force_max_n is 0.001 N"), r.out);
}

// A wrench set that no form's surrogate finds feasible searches no form: design then says why
// from the form first in the search order (it printed only its stop reason).
BOOST_AUTO_TEST_CASE(the_command_line_says_why_when_no_form_is_searched) {
  const std::string wrenches = test::data_path("wrenches/lateral-and-yaw.csv");  // written for 10 modules
  for (const char* method : {"fast", "local"}) {
    const auto r =
        test::run_cli("design --modules 3 --threads 1 --method " + std::string(method) + " --wrenches " + wrenches);
    BOOST_TEST(r.exit_code == 1, r.out);
    BOOST_TEST(contains(r.out, "no remaining form has a configuration the surrogate finds feasible"), r.out);
    BOOST_TEST(contains(r.out, "the static reasons of the first form in the search order, "), r.out);
    BOOST_TEST(contains(r.out,
                        "static reason     the wrench set asks for Fz = 2.4 N in wrench 4; the rotors can give "
                        "at most 1.79 N"),
               r.out);
  }
}

// design --json carries the static reasons that the text prints when nothing completes
// (static_reasons, as a search's, of the form static_reasons_form_index), and none ([] and null)
// when a form completes; Python's dict is the same.
BOOST_AUTO_TEST_CASE(the_json_says_why_nothing_flies_as_the_text_does) {
  const std::string weak = test::scratch_path("design-weak-json.json");
  std::ofstream(weak) << R"({"rotor_force_max_n": 0.001})";
  const std::string searched = "design --modules 3 --trajectory lissajous:1 --threads 1 --params " + weak;
  const std::string unsearched =
      "design --modules 3 --threads 1 --wrenches " + test::data_path("wrenches/lateral-and-yaw.csv");
  for (const std::string& command : {searched, unsearched}) {
    const auto text = test::run_cli(command);
    const auto json = test::run_cli(command + " --json 2>/dev/null");
    BOOST_TEST(json.exit_code == 1, json.out);
    const auto j = nlohmann::json::parse(json.out);
    BOOST_TEST_REQUIRE(j["static_reasons"].size() >= 1u, json.out);
    for (const auto& reason : j["static_reasons"])
      BOOST_TEST(contains(text.out, "static reason     " + reason["message"].get<std::string>()), text.out);
    const long form = j["static_reasons_form_index"].get<long>();
    if (command == searched) BOOST_TEST(form == j["designs"][0]["form_index"].get<long>());
    else BOOST_TEST(j["designs"].empty());
  }
  const design::Options o = options(4, design::Mode::fast);
  const design::Summary found = design::run_design(wrench_task(4), o);
  BOOST_TEST_REQUIRE(found.ranked.front().completed());
  const auto j = design::to_json(found, o);
  BOOST_TEST(j["static_reasons"].empty());
  BOOST_TEST(j["static_reasons_form_index"].is_null());
}

// The ranges --help states for --modules are the ones each method accepts.
BOOST_AUTO_TEST_CASE(the_help_states_the_module_ranges_validation_takes) {
  const auto help = test::run_cli("design --help");
  BOOST_TEST(contains(help.out, "number of modules N (1-12; --method local: 1-16)"), help.out);
  design::Options o;
  for (const auto& [mode, most] :
       {std::pair{design::Mode::exact, 12}, {design::Mode::fast, 12}, {design::Mode::local, 16}}) {
    o.mode = mode;
    for (int n : {1, most}) {
      o.modules = n;
      BOOST_CHECK_NO_THROW(o.validate());
    }
    o.modules = most + 1;
    BOOST_TEST(contains(error_of([&] { o.validate(); }), "modules must lie in [1, " + std::to_string(most) + "]"));
  }
  const auto refused =
      test::run_cli("design --modules 17 --method local --wrenches " + test::data_path("wrenches/lateral-and-yaw.csv"));
  BOOST_TEST(refused.exit_code == 2);
  BOOST_TEST(contains(refused.out, "modules must lie in [1, 16] in local mode, got 17"), refused.out);
}

// --draw-best refuses to replace a drawing, before the design runs, as --out refuses a file;
// --overwrite replaces them (it overwrote them without it).
BOOST_AUTO_TEST_CASE(drawings_are_replaced_only_with_overwrite) {
  const std::string wrenches = scaled_wrenches(4), dir = test::scratch_path("design-svg-kept");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/design-1.svg") << "mine";
  std::ofstream(dir + "/design-3.svg") << "beyond --top 2";
  const std::string run = "design --modules 4 --wrenches " + wrenches + " --threads 1 --top 2 --draw-best " + dir;
  const auto refused = test::run_cli(run);
  BOOST_TEST(refused.exit_code == 2, refused.out);
  BOOST_TEST(contains(refused.out, "'" + dir + "/design-1.svg' exists: pass --overwrite to replace it"), refused.out);
  BOOST_TEST(!contains(refused.out, "effort[N]"), refused.out);  // refused before anything ran
  auto text = [](const std::string& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  BOOST_TEST(text(dir + "/design-1.svg") == "mine");
  const auto replaced = test::run_cli(run + " --overwrite");
  BOOST_TEST(replaced.exit_code == 0, replaced.out);
  BOOST_TEST(contains(text(dir + "/design-1.svg"), "<svg"));
  BOOST_TEST(text(dir + "/design-3.svg") == "beyond --top 2");
  const auto alone = test::run_cli("design --modules 4 --wrenches " + wrenches + " --overwrite");
  BOOST_TEST(alone.exit_code == 2);
  BOOST_TEST(contains(alone.out, "--overwrite applies to --out and --draw-best"), alone.out);
}

// The adversarial reproducer: a design of 1 module simulated 3 configurations where 2 exist, and
// of 2 modules 10 where at most 8 exist (the probe's flight flown again by the search, counted
// twice). Each form's search there flies every configuration, so the count is all of them, once.
BOOST_AUTO_TEST_CASE(a_design_counts_no_configuration_twice) {
  experiment::Experiment task;
  task.trajectory = "hover:1";
  task.search.threads = 1;
  for (const auto& [n, configurations] : {std::pair{1, 2L}, std::pair{2, 8L}, std::pair{3, 48L}}) {
    const design::Summary fast = design::run_design(task, options(n, design::Mode::fast));
    const design::Summary exact = design::run_design(task, options(n, design::Mode::exact));
    BOOST_TEST_CONTEXT("n = " << n) {
      BOOST_TEST(exact.configurations_simulated == configurations);
      BOOST_TEST(fast.configurations_simulated <= configurations);
      BOOST_TEST(fast.configurations_probed > 0);
      if (n < 3) BOOST_TEST(fast.configurations_simulated == configurations);  // 6n >= 2^n: every form flown whole
      BOOST_TEST(fast.ranked.front().best.bits == exact.ranked.front().best.bits);
      BOOST_TEST(fast.ranked.front().best.run.effort_n_s == exact.ranked.front().best.run.effort_n_s);
    }
  }
  const auto line = test::run_cli("design --modules 1 --trajectory hover:1 --threads 1");
  BOOST_TEST(contains(line.out, "1 of 1 forms searched (0 resumed), 2 configurations simulated"), line.out);
}

// --resume replaces the drawings of --draw-best: they are drawn from the design file it continues
// (it was refused once the run being resumed had drawn design-1.svg).
BOOST_AUTO_TEST_CASE(a_resumed_design_redraws_its_drawings) {
  const std::string dir = test::scratch_path("design-svg-resumed"), out = test::scratch_path("design-resumed.csv");
  std::filesystem::remove_all(dir);
  const std::string run =
      "design --modules 4 --trajectory lissajous:2 --threads 1 --top 2 --draw-best " + dir + " --out " + out;
  const auto first = test::run_cli(run + " --overwrite");
  BOOST_TEST(first.exit_code == 0, first.out);
  auto text = [](const std::string& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string drawn = text(dir + "/design-1.svg");
  BOOST_TEST(contains(drawn, "<svg"));
  std::ofstream(dir + "/design-1.svg") << "stale";
  const auto resumed = test::run_cli(run + " --resume");
  BOOST_TEST(resumed.exit_code == 0, resumed.out);
  BOOST_TEST(contains(resumed.out, "resumed)"), resumed.out);
  BOOST_TEST(text(dir + "/design-1.svg") == drawn);
  const auto again = test::run_cli(run);  // neither: refused as before
  BOOST_TEST(again.exit_code == 2, again.out);
}

BOOST_AUTO_TEST_CASE(the_command_line_prints_draws_and_refuses) {
  const std::string wrenches = scaled_wrenches(4), dir = test::scratch_path("design-svg");
  auto r = test::run_cli("design --modules 4 --wrenches " + wrenches + " --method exact --json --threads 1");
  BOOST_TEST(r.exit_code == 0);
  BOOST_TEST(contains(r.out, "\"forms_searched\": 19"));
  r = test::run_cli("design --modules 4 --wrenches " + wrenches + " --budget 5 --json --threads 1");
  BOOST_TEST(r.exit_code == 0, r.out);  // guided's budget, not the task's default method's
  std::filesystem::remove_all(dir);
  r = test::run_cli("design --modules 4 --wrenches " + wrenches + " --top 2 --draw-best " + dir);
  BOOST_TEST(r.exit_code == 0);
  BOOST_TEST(contains(r.out, "effort[N] "), r.out);  // a wrench set's effort is N, not N s
  BOOST_TEST(!contains(r.out, "[N s]"), r.out);
  std::ifstream svg(dir + "/design-1.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  BOOST_TEST(contains(text, "<svg"));
  r = test::run_cli("design --modules 4 --wrenches " + wrenches + " --max-extent 3");
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(contains(r.out, "--max-extent expects two whole numbers AxB, got '3'"));
  // Each refusal says what is wrong with the text (tester E5: "expects whole numbers" for -1).
  for (const auto& [flag, message] : std::vector<std::pair<std::string, std::string>>{
           {"--require-cell 1,x", "--require-cell expects two whole numbers A,B, got '1,x'"},
           {"--require-cell 1,0,2", "--require-cell expects two whole numbers A,B, got '1,0,2'"},
           {"--require-cell -1,0",
            "--require-cell counts from 0 (columns and rows from the form's lowest), got '-1,0'"},
           {"--max-extent 1000000000000x2", "--max-extent takes numbers up to 999999, got '1000000000000x2'"},
           {"--max-extent 2x2x2", "--max-extent expects two whole numbers AxB, got '2x2x2'"},
           {"--score-slack 0.5", "--score-slack is not used by a wrench-set task"}}) {
    r = test::run_cli("design --modules 4 --wrenches " + wrenches + " " + flag);
    BOOST_TEST(r.exit_code == 2, flag);
    BOOST_TEST(contains(r.out, message), r.out);
  }
  // The same required cells in another order, or one twice, are the same design: its file resumes.
  const std::string cells = test::scratch_path("design-cells.csv");
  std::filesystem::remove(cells);
  const std::string by_cells = "design --modules 4 --method exact --wrenches " + wrenches + " --out " + cells;
  BOOST_TEST(test::run_cli(by_cells + " --require-cell 1,1 --require-cell 0,0").exit_code == 0);
  r = test::run_cli(by_cells + " --require-cell 0,0 --require-cell 1,1 --require-cell 0,0 --resume");
  BOOST_TEST(r.exit_code == 0, r.out);
  std::filesystem::remove(cells);
  // A file cut after two rows and inside the third (a kill), resumed on the command line.
  const std::string out = test::scratch_path("design-cli.csv");
  const std::string run =
      "design --modules 4 --trajectory lissajous:2 --threads 1 --score-slack 0.5 --json --out " + out;
  const auto whole = test::run_cli(run + " --overwrite");
  BOOST_TEST(whole.exit_code == 0);
  const auto killed =
      test::run_shell("head -c $(( $(grep -v '^[0-9]' " + out + " | wc -c) + " + "$(grep '^[0-9]' " + out +
                      " | head -2 | wc -c) + 9 )) " + out + " > " + out + ".cut && mv " + out + ".cut " + out);
  BOOST_TEST(killed.exit_code == 0);
  const auto resumed = test::run_cli(run + " --resume");
  BOOST_TEST(resumed.exit_code == 0);
  const auto again = test::run_cli(run);
  BOOST_TEST(again.exit_code == 2);
  BOOST_TEST(contains(again.out,
                      "design file '" + out + "' exists: pass --overwrite to replace it or --resume to continue it"),
             again.out);
  BOOST_TEST(contains(resumed.out, "\"forms_resumed\": 2"));
  auto without_times = [](std::string text) {  // wall times differ between runs, and what was resumed
    std::string kept;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      if (!contains(line, "wall_time_s") && !contains(line, "forms_resumed")) kept += line + "\n";
    return kept;
  };
  BOOST_TEST(without_times(resumed.out) == without_times(whole.out));
  r = test::run_cli("design --modules 2 --wrenches " + wrenches);  // 2 modules cannot lift 4 modules' loads
  BOOST_TEST(r.exit_code == 1);
}
