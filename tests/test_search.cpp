#define BOOST_TEST_MODULE search
#include <boost/test/unit_test.hpp>

#include "modopt/search/results_file.hpp"
#include "modopt/search/search.hpp"
#include "test_support.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace modopt;

namespace {

const ModuleParams kParams{};

struct Fixture {
  Structure rect{load_form("rect:2x3"), kParams};
  std::unique_ptr<Trajectory> traj = load_trajectory("lissajous:1");
  std::unique_ptr<search::Evaluator> sim = search::make_simulate_evaluator(rect, *traj, simulation::Options{});
  std::unique_ptr<search::Evaluator> wrenches = search::make_wrench_set_evaluator(
      rect, search::load_wrench_set(test::data_path("wrenches/lateral-and-yaw.csv")), "active-set", "lateral-and-yaw");
};

search::Result run(const Structure& s, const search::Evaluator& ev, const std::string& method, int threads,
                   std::vector<search::Row>* rows = nullptr) {
  search::Options o;
  o.method = method;
  o.threads = threads;
  if (rows) o.on_row = [rows](const search::Row& r) { rows->push_back(r); };
  return search::run_search(s, ev, o);
}

}  // namespace

BOOST_FIXTURE_TEST_CASE(exact_variants_return_the_exhaustive_optimum, Fixture) {
  for (const search::Evaluator* ev : {sim.get(), wrenches.get()}) {
    const auto ex = run(rect, *ev, "exhaustive", 2);
    BOOST_REQUIRE(!ex.best_config.empty());
    BOOST_TEST(ex.configurations_simulated == 64);
    for (const char* m : {"exhaustive-rank", "exhaustive-bound"}) {
      const auto r = run(rect, *ev, m, 2);
      BOOST_TEST(r.best_config == ex.best_config, m);
      BOOST_TEST(r.best_effort == ex.best_effort, m);
      BOOST_TEST(r.control_steps <= ex.control_steps, m);
    }
    const auto ranked = run(rect, *ev, "exhaustive-rank", 1);
    BOOST_TEST(ranked.pruned_singular > 0);
    BOOST_TEST(ranked.pruned_singular + ranked.configurations_simulated == 64);
  }
}

BOOST_FIXTURE_TEST_CASE(subgroup_visits_its_count_and_never_beats_exhaustive, Fixture) {
  const Structure s(load_form(test::data_path("forms/rect-2x5.txt")), kParams);
  const auto traj2 = load_trajectory("lissajous:1");
  const auto ev = search::make_simulate_evaluator(s, *traj2, simulation::Options{});
  std::vector<search::Row> rows;
  const auto sg = run(s, *ev, "subgroup", 2, &rows);
  BOOST_TEST(sg.configurations_total == "36");
  BOOST_TEST(sg.configurations_considered == static_cast<long>(rows.size()));
  BOOST_TEST(rows.size() <= 36u);
  BOOST_TEST(rows.size() >= 33u);  // 36 settings, a few repeat the current configuration
  // Documented order: the first subgroup (modules 0, 4, 5, 9) enumerated from k = 0, MSB first.
  BOOST_TEST(rows[0].bits == "0000000000");
  BOOST_TEST(rows[1].bits == "0000000001");
  BOOST_TEST(rows[2].bits == "0000010000");
  const auto ex = run(rect, *sim, "exhaustive", 2), sg_small = run(rect, *sim, "subgroup", 2);
  BOOST_TEST(sg_small.best_effort >= ex.best_effort);
}

BOOST_FIXTURE_TEST_CASE(rows_and_results_do_not_depend_on_thread_count, Fixture) {
  for (const char* m : {"exhaustive-bound", "subgroup", "exhaustive"}) {
    std::vector<search::Row> one, two;
    const auto r1 = run(rect, *sim, m, 1, &one), r2 = run(rect, *sim, m, 2, &two);
    BOOST_TEST(r1.best_config == r2.best_config);
    BOOST_TEST(r1.best_effort == r2.best_effort);
    BOOST_REQUIRE(one.size() == two.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      BOOST_TEST(one[i].bits == two[i].bits);
      BOOST_TEST((one[i].status == two[i].status));
      BOOST_TEST(one[i].effort == two[i].effort);
      BOOST_TEST(one[i].steps == two[i].steps);
    }
  }
}

BOOST_FIXTURE_TEST_CASE(resume_after_a_cut_gives_the_same_rows_and_result, Fixture) {
  const std::string path = (std::filesystem::temp_directory_path() / "modopt_resume_test.csv").string();
  const search::ResultsStamp stamp{form_signature(rect.form()), sim->signature(), "exhaustive-bound"};
  std::vector<search::Row> full;
  search::Result whole;
  {
    search::ResultsWriter w(path, stamp, false, true);
    search::Options o;
    o.method = "exhaustive-bound";
    o.threads = 2;
    o.on_row = [&](const search::Row& r) { w.write(r); full.push_back(r); };
    whole = search::run_search(rect, *sim, o);
  }
  // Simulate a kill: keep 5 header lines and 20 rows, plus half a row.
  std::ifstream in(path);
  std::string text, line;
  for (int i = 0; i < 25 && std::getline(in, line); ++i) text += line + "\n";
  std::getline(in, line);
  text += line.substr(0, line.size() / 2);
  in.close();
  std::ofstream(path, std::ios::trunc) << text;

  std::vector<search::Row> appended;
  search::ResultsWriter w(path, stamp, true, false);
  BOOST_TEST(w.rows().size() == 20u);
  search::Options o;
  o.method = "exhaustive-bound";
  o.threads = 2;
  o.resume_rows = w.rows();
  o.on_row = [&](const search::Row& r) { w.write(r); appended.push_back(r); };
  const auto resumed = search::run_search(rect, *sim, o);
  BOOST_TEST(resumed.best_config == whole.best_config);
  BOOST_TEST(resumed.best_effort == whole.best_effort);
  BOOST_REQUIRE(appended.size() + 20 == full.size());
  for (std::size_t i = 0; i < appended.size(); ++i) {
    BOOST_TEST(appended[i].bits == full[20 + i].bits);
    BOOST_TEST(appended[i].effort == full[20 + i].effort);
  }
  // A file from another method is refused and left untouched.
  const auto size = std::filesystem::file_size(path);
  BOOST_CHECK_THROW(search::ResultsWriter(path, {stamp.form, stamp.task, "subgroup"}, true, false),
                    std::invalid_argument);
  BOOST_CHECK_THROW(search::ResultsWriter(path, stamp, false, false), std::invalid_argument);
  BOOST_TEST(std::filesystem::file_size(path) == size);
  std::remove(path.c_str());
}

BOOST_AUTO_TEST_CASE(bad_input_fails_clearly) {
  const std::string empty = (std::filesystem::temp_directory_path() / "modopt_empty_wrenches.csv").string();
  std::ofstream(empty) << "fx,fy,fz,mx,my,mz\n";
  BOOST_CHECK_THROW(search::load_wrench_set(empty), std::invalid_argument);
  std::ofstream(empty) << "1,2,3\n";
  BOOST_CHECK_THROW(search::load_wrench_set(empty), std::invalid_argument);
  std::ofstream(empty) << "1,2,3,4,5,nan\n";
  BOOST_CHECK_THROW(search::load_wrench_set(empty), std::invalid_argument);
  search::Options o;
  o.method = "random";
  BOOST_CHECK_THROW(o.validate(), std::invalid_argument);
  const auto r = test::run_cli("search --form rect:2x3 --method random");
  BOOST_TEST(r.exit_code != 0);
  BOOST_TEST(test::contains(r.out, "unknown search method"));
  const auto e = test::run_cli("search --form rect:2x3 --wrenches " + empty);
  BOOST_TEST(e.exit_code != 0);
  std::remove(empty.c_str());
}
