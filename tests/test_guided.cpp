#define BOOST_TEST_MODULE guided
#include <boost/test/unit_test.hpp>

#include "modopt/search/results_file.hpp"
#include "modopt/search/search.hpp"
#include "study/ground_truth.hpp"
#include "test_support.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace modopt;

namespace {

const ModuleParams kParams{};
const search::Method kGuided[] = {search::Method::guided, search::Method::guided_rank};

search::Result run(const Structure& s, const search::Evaluator& ev, search::Method method, int threads,
                   std::vector<search::Row>* rows = nullptr) {
  search::Options o;
  o.method = method;
  o.threads = threads;
  if (rows) o.on_row = [rows](const search::Row& r) { rows->push_back(r); };
  return search::run_search(s, ev, o);
}

std::string cut(const search::Row& r) {  // a row without its wall time
  search::Row c = r;
  c.wall_time_s = 0;
  return search::format_row(c);
}

// A form along a trajectory, with its evaluator.
struct Case {
  Structure s;
  std::unique_ptr<Trajectory> traj;
  std::unique_ptr<search::Evaluator> ev;
  Case(const std::string& form, const std::string& trajectory)
      : s(load_form(form), kParams), traj(load_trajectory(trajectory)),
        ev(search::make_simulate_evaluator(s, *traj, simulation::Options{})) {}
};

}  // namespace

BOOST_AUTO_TEST_CASE(methods_are_named_and_not_exact) {
  for (search::Method m : kGuided) {
    BOOST_TEST(!search::is_exact(m));
    BOOST_TEST((search::parse_method(search::to_string(m)) == m));
  }
  BOOST_TEST(search::to_string(search::Method::guided_rank) == std::string("guided-rank"));
}

// The forms on which SubGroup from k = 0 finds nothing along lissajous: guided finds a
// completing configuration, never better than the exhaustive optimum.
BOOST_AUTO_TEST_CASE(guided_flies_t10_and_l10_and_never_beats_exhaustive) {
  for (const char* form : {"forms/t-10.txt", "forms/l-10.txt"}) {
    Case c(test::data_path(form), "lissajous:2");
    const auto ex = run(c.s, *c.ev, search::Method::exhaustive, 2);
    BOOST_REQUIRE(!ex.best_config.empty());
    for (search::Method m : kGuided) {
      const auto g = run(c.s, *c.ev, m, 2);
      BOOST_TEST(!g.best_config.empty(), form << " " << to_string(m));
      BOOST_TEST(g.best_effort >= ex.best_effort, form << " " << to_string(m));
      BOOST_TEST(g.configurations_simulated < ex.configurations_simulated);
    }
  }
}

BOOST_AUTO_TEST_CASE(rows_do_not_depend_on_thread_count) {
  Case c(test::data_path("forms/fig9-1.json"), "lissajous:1");
  for (search::Method m : kGuided) {
    std::vector<search::Row> one, two;
    const auto r1 = run(c.s, *c.ev, m, 1, &one), r2 = run(c.s, *c.ev, m, 2, &two);
    BOOST_TEST(r1.best_config == r2.best_config);
    BOOST_TEST(r1.best_effort == r2.best_effort);
    BOOST_TEST(r1.configurations_simulated == static_cast<long>(one.size()) - r1.pruned_singular);
    BOOST_REQUIRE(one.size() == two.size());
    for (std::size_t i = 0; i < one.size(); ++i) BOOST_TEST(cut(one[i]) == cut(two[i]));
  }
}

BOOST_AUTO_TEST_CASE(resume_after_a_cut_gives_the_same_rows_and_result) {
  Case c(test::data_path("forms/l-10.txt"), "lissajous:1");
  for (search::Method m : kGuided) {
    std::vector<search::Row> full;
    const auto whole = run(c.s, *c.ev, m, 2, &full);
    BOOST_REQUIRE(full.size() > 12u);
    search::Options o;
    o.method = m;
    o.threads = 2;
    o.resume_rows.assign(full.begin(), full.begin() + 12);
    std::vector<search::Row> appended;
    o.on_row = [&](const search::Row& r) { appended.push_back(r); };
    const auto resumed = search::run_search(c.s, *c.ev, o);
    BOOST_TEST(resumed.best_config == whole.best_config);
    BOOST_TEST(resumed.best_effort == whole.best_effort);
    BOOST_TEST(resumed.configurations_simulated == whole.configurations_simulated);
    BOOST_REQUIRE(appended.size() + 12 == full.size());
    for (std::size_t i = 0; i < appended.size(); ++i) BOOST_TEST(cut(appended[i]) == cut(full[12 + i]));
  }
}

// The stored ground truth of the benchmark (data/ground_truth/) is the exhaustive optimum that
// guided is measured against; it is read only for its own form and task.
BOOST_AUTO_TEST_CASE(stored_ground_truth_is_checked_against_its_stamp) {
  const std::string stored = test::data_path("ground_truth/lateral-and-yaw/fig9-2.csv.gz");
  const Structure s(load_form(test::data_path("forms/fig9-2.json")), kParams);
  const auto wrenches = search::load_wrench_set(test::data_path("wrenches/lateral-and-yaw.csv"));
  const auto ev = search::make_wrench_set_evaluator(s, wrenches, allocation::Backend::active_set, "lateral-and-yaw");
  search::Options o;
  o.method = search::Method::exhaustive;
  const auto rows = study::read_ground_truth(stored, search::make_stamp(s, *ev, o));
  BOOST_REQUIRE(rows.size() == 1024u);
  double best = INFINITY;
  for (const auto& r : rows)
    if (r.completed()) best = std::min(best, r.effort_n_s);
  // The stored efforts hold to 1e-12 relative (the allocation's fast path agrees with the exact
  // solver to rounding), as in the search_ground_truth tests.
  for (search::Method m : kGuided) BOOST_TEST(run(s, *ev, m, 2).best_effort >= best * (1 - 1e-12));
  BOOST_TEST(std::abs(run(s, *ev, search::Method::exhaustive, 2).best_effort - best) <= 1e-12 * best);

  const Structure other(load_form(test::data_path("forms/fig9-3.json")), kParams);
  const auto other_ev = search::make_wrench_set_evaluator(other, wrenches, allocation::Backend::active_set, "x");
  BOOST_CHECK_EXCEPTION(study::read_ground_truth(stored, search::make_stamp(other, *other_ev, o)),
                        std::invalid_argument, [](const std::invalid_argument& e) {
                          return std::string(e.what()).find("does not match: its form is") != std::string::npos;
                        });
  const auto traj = load_trajectory("lissajous:1");
  const auto sim = search::make_simulate_evaluator(s, *traj, simulation::Options{});
  BOOST_CHECK_EXCEPTION(study::read_ground_truth(stored, search::make_stamp(s, *sim, o)), std::invalid_argument,
                        [](const std::invalid_argument& e) {
                          return std::string(e.what()).find("does not match: its task is") != std::string::npos;
                        });
}
