#define BOOST_TEST_MODULE guided
#include <boost/test/unit_test.hpp>

#include "ground_truth.hpp"
#include "modopt/search/results_file.hpp"
#include "modopt/search/search.hpp"
#include "sanitizers.hpp"
#include "test_support.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>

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

// The optimum of a stored exhaustive ground truth (checked against its stamp), by effort.
search::Row stored_optimum(const Case& c, const std::string& task, const std::string& form) {
  search::Options o;
  o.method = search::Method::exhaustive;
  std::optional<search::Row> optimum;
  for (const auto& r : ground_truth::read(test::data_path("ground_truth/" + task + "/" + form + ".csv.gz"),
                                          search::make_stamp(c.s, *c.ev, o)))
    if (r.run.completed() && (!optimum || r.run.effort_n_s < optimum->run.effort_n_s)) optimum = r;
  BOOST_REQUIRE(optimum);
  return *optimum;
}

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
      BOOST_TEST((g.best_effort >= ex.best_effort), form << " " << to_string(m));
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
    BOOST_TEST((r1.best_effort == r2.best_effort));
    BOOST_TEST(r1.configurations_simulated == static_cast<long>(one.size()) - r1.pruned_singular);
    BOOST_REQUIRE(one.size() == two.size());
    for (std::size_t i = 0; i < one.size(); ++i) BOOST_TEST(cut(one[i]) == cut(two[i]));
  }
}

// Guided's flights and previews run in lockstep, each thread its share: one at a time
// (MODOPT_BATCH=off) gives the same rows and result.
BOOST_AUTO_TEST_CASE(rows_do_not_depend_on_lockstep) {
  Case batched(test::data_path("forms/fig9-1.json"), "lissajous:1");
  setenv("MODOPT_BATCH", "off", 1);
  Case alone(test::data_path("forms/fig9-1.json"), "lissajous:1");
  unsetenv("MODOPT_BATCH");
  std::vector<search::Row> together, single;
  const auto r1 = run(batched.s, *batched.ev, search::Method::guided, 2, &together);
  const auto r2 = run(alone.s, *alone.ev, search::Method::guided, 2, &single);
  BOOST_TEST(r1.best_config == r2.best_config);
  BOOST_TEST((r1.best_effort == r2.best_effort));
  BOOST_REQUIRE(together.size() == single.size());
  for (std::size_t i = 0; i < together.size(); ++i) BOOST_TEST(cut(together[i]) == cut(single[i]));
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
    BOOST_TEST((resumed.best_effort == whole.best_effort));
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
  const auto rows = ground_truth::read(stored, search::make_stamp(s, *ev, o));
  BOOST_REQUIRE(rows.size() == 1024u);
  double best = INFINITY;
  for (const auto& r : rows)
    if (r.run.completed()) best = std::min(best, r.run.effort_n_s);
  // The stored efforts hold to 1e-12 relative (the allocation's fast path agrees with the exact
  // solver to rounding), as in the search_ground_truth tests.
  for (search::Method m : kGuided) BOOST_TEST(run(s, *ev, m, 2).best_effort.value() >= best * (1 - 1e-12));
  BOOST_TEST(std::abs(run(s, *ev, search::Method::exhaustive, 2).best_effort.value() - best) <= 1e-12 * best);

  const Structure other(load_form(test::data_path("forms/fig9-3.json")), kParams);
  const auto other_ev = search::make_wrench_set_evaluator(other, wrenches, allocation::Backend::active_set, "x");
  BOOST_CHECK_EXCEPTION(ground_truth::read(stored, search::make_stamp(other, *other_ev, o)), std::invalid_argument,
                        [](const std::invalid_argument& e) {
                          return std::string(e.what()).find("does not match: its form is") != std::string::npos;
                        });
  const auto traj = load_trajectory("lissajous:1");
  const auto sim = search::make_simulate_evaluator(s, *traj, simulation::Options{});
  BOOST_CHECK_EXCEPTION(ground_truth::read(stored, search::make_stamp(s, *sim, o)), std::invalid_argument,
                        [](const std::invalid_argument& e) {
                          return std::string(e.what()).find("does not match: its task is") != std::string::npos;
                        });
}

namespace {

// A wrench-set task with its evaluator.
struct WrenchCase {
  Structure s;
  std::unique_ptr<search::Evaluator> ev;
  WrenchCase(const std::string& form, std::vector<Vector6> ws)
      : s(load_form(form), kParams),
        ev(search::make_wrench_set_evaluator(s, std::move(ws), allocation::Backend::active_set, "test")) {}
};

std::string without_reason(search::Row r) {  // a row without its wall time and message
  r.run.reason.clear();
  return cut(r);
}

search::Result run_with_budget(const Structure& s, const search::Evaluator& ev, search::Method m, long budget,
                               std::vector<search::Row>& rows, long& most_done, long& total) {
  search::Options o;
  o.method = m;
  o.threads = 2;
  o.budget = budget;
  o.on_row = [&rows](const search::Row& r) { rows.push_back(r); };
  o.on_progress = [&](const search::Progress& p) {
    most_done = std::max(most_done, p.done);
    total = p.total;
  };
  return search::run_search(s, ev, o);
}

}  // namespace

// Reordering the rows of a wrench set changes neither the task nor guided's rows and result:
// every wrench is scored (feasibility the conjunction, effort the sum) in one canonical order.
BOOST_AUTO_TEST_CASE(wrench_set_row_order_changes_no_row_and_no_result) {
  const auto ws = search::load_wrench_set(test::data_path("wrenches/lateral-and-yaw.csv"));
  std::vector<Vector6> hover_last(ws.begin() + 1, ws.end()), reversed(ws.rbegin(), ws.rend());
  hover_last.push_back(ws.front());
  for (const char* form : {"forms/fig9-2.json", "forms/random/poly-11-s9.txt", "forms/t-10.txt"}) {
    WrenchCase base(test::data_path(form), ws);
    for (const auto& order : {hover_last, reversed}) {
      WrenchCase other(test::data_path(form), order);
      const Config k = parse_config(std::string(base.s.size(), '0'), base.s.size());
      BOOST_TEST(base.ev->surrogate(k) == other.ev->surrogate(k));
      for (search::Method m : {search::Method::guided, search::Method::guided_rank, search::Method::exhaustive}) {
        std::vector<search::Row> a, b;
        const auto ra = run(base.s, *base.ev, m, 2, &a), rb = run(other.s, *other.ev, m, 2, &b);
        BOOST_TEST(ra.best_config == rb.best_config, form << " " << to_string(m));
        BOOST_TEST((ra.best_effort == rb.best_effort));
        BOOST_REQUIRE(a.size() == b.size());
        for (std::size_t i = 0; i < a.size(); ++i) BOOST_TEST(without_reason(a[i]) == without_reason(b[i]));
      }
    }
  }
}

// The wrench-set surrogate is the effort itself (the sum of every wrench's static ‖u‖), +inf
// exactly when a wrench cannot be allocated.
BOOST_AUTO_TEST_CASE(wrench_set_surrogate_scores_every_wrench) {
  WrenchCase c(test::data_path("forms/fig9-1.json"),
               search::load_wrench_set(test::data_path("wrenches/lateral-and-yaw-hover-last.csv")));
  int infeasible = 0;
  for (std::uint64_t i = 0; i < 1024; i += 7) {
    const Config k = config_from_index(i, 10);
    const auto e = c.ev->evaluate(k, INFINITY);
    const double g = c.ev->surrogate(k);
    BOOST_TEST((g < INFINITY) == e.completed());
    if (e.completed()) BOOST_TEST(g == e.effort_n_s);
    infeasible += !e.completed();
  }
  BOOST_TEST(infeasible > 0);  // the first row alone (lateral) would not tell these apart
}

// A preview is the same flight with the controller at 100 Hz and RK4 steps of 5 ms, a coarse
// preview the same with one rigid-body step per period instead of two: independent
// Simulators with those settings give their efforts, +inf where the flight does not complete; a
// wrench set's preview is its surrogate, the effort itself, and it has no coarse preview.
BOOST_AUTO_TEST_CASE(preview_is_the_flight_at_the_coarse_rate) {
  Case c(test::data_path("forms/rect-2x5.txt"), "lissajous:2");
  simulation::Options coarse;
  coarse.control_rate_hz = 100;
  coarse.integrator.settings.rk4_step_s = 5e-3;
  coarse.integrator.roll_step_bound = 0.6;  // the previews' own, which keeps their 5 ms steps
  simulation::Simulator sim(c.s, *c.traj, coarse);
  int completed = 0, failed = 0;
  std::vector<Config> ks;
  for (std::uint64_t i = 0; i < 1024; i += 37) ks.push_back(config_from_index(i, 10));
  const std::vector<double> together = c.ev->preview_batch(ks);  // in lockstep
  BOOST_REQUIRE(together.size() == ks.size());
  for (std::size_t j = 0; j < ks.size(); ++j) {
    const simulation::Result r = sim.run(ks[j]);
    const double p = c.ev->preview(ks[j]);
    BOOST_TEST((together[j] == p || (std::isinf(p) && std::isinf(together[j]))));  // bit for bit
    if (r.completed()) {
      ++completed;
      BOOST_TEST(p == r.effort_n_s, boost::test_tools::tolerance(1e-12));
    } else {
      ++failed;
      BOOST_TEST(std::isinf(p));
    }
  }
  BOOST_TEST(completed > 0);
  BOOST_TEST(failed > 0);
  // The coarse preview: the preview with one rigid-body step per period; its cost is the
  // fraction of the task flown.
  simulation::Options coarser = coarse;
  coarser.integrator.split_substeps = 1;
  simulation::Simulator glance(c.s, *c.traj, coarser);
  BOOST_REQUIRE(c.ev->has_coarse_preview());
  const auto coarse_together = c.ev->coarse_preview_batch(ks);
  BOOST_REQUIRE(coarse_together.size() == ks.size());
  int coarse_failed = 0;
  for (std::size_t j = 0; j < ks.size(); ++j) {
    const simulation::Result r = glance.run(ks[j]);
    BOOST_TEST(coarse_together[j].flown == std::min(1.0, r.time_reached_s / c.traj->duration_s()),
               boost::test_tools::tolerance(1e-12));
    if (r.completed()) BOOST_TEST(coarse_together[j].effort == r.effort_n_s, boost::test_tools::tolerance(1e-12));
    else ++coarse_failed;
    if (!r.completed()) BOOST_TEST(std::isinf(coarse_together[j].effort));
  }
  BOOST_TEST(coarse_failed > 0);
  WrenchCase w(test::data_path("forms/fig9-1.json"),
               search::load_wrench_set(test::data_path("wrenches/lateral-and-yaw.csv")));
  for (std::uint64_t i = 0; i < 1024; i += 97) {
    const Config k = config_from_index(i, 10);
    BOOST_TEST(w.ev->preview(k) == w.ev->surrogate(k));
  }
  BOOST_TEST(!w.ev->has_coarse_preview());  // a wrench set's preview is already its effort
  BOOST_TEST(w.ev->coarse_preview_batch(ks).empty());
}

// Along lissajous-demanding the optimum of rect-2x5 leans 0.33 rad into the acceleration and
// costs 0.23 % less than guided's old answer, which holds its attitude; the static surrogate orders
// the two the other way round, the preview as the stored exhaustive flights do (docs/guided.md).
BOOST_AUTO_TEST_CASE(preview_orders_a_leaning_optimum_as_the_flights_do) {
  Case c(test::data_path("forms/rect-2x5.txt"), test::data_path("trajectories/lissajous-demanding.json"));
  search::Options o;
  o.method = search::Method::exhaustive;
  std::map<std::string, double> effort;
  for (const auto& r : ground_truth::read(test::data_path("ground_truth/lissajous-demanding/rect-2x5.csv.gz"),
                                          search::make_stamp(c.s, *c.ev, o)))
    if (r.run.completed()) effort[r.bits] = r.run.effort_n_s;
  const Config leaning = parse_config("0010011001", 10), upright = parse_config("0100000110", 10);
  BOOST_REQUIRE(effort.at("0010011001") < effort.at("0100000110"));
  BOOST_TEST(c.ev->surrogate(leaning) > c.ev->surrogate(upright));
  BOOST_TEST(c.ev->preview(leaning) < c.ev->preview(upright));
}

// The budget is hard: rows, the progress count and the result never pass it, the fallback
// included, and configurations_total is the budget; where nothing completes the result says so.
BOOST_AUTO_TEST_CASE(budget_is_never_exceeded) {
  struct Task {
    std::string form;
    std::unique_ptr<Trajectory> traj;
    std::vector<Vector6> ws;
    bool nothing_completes = false;
  };
  std::vector<Task> tasks;
  tasks.push_back({"forms/l-10.txt", load_trajectory("lissajous:1"), {}});
  tasks.push_back({"forms/random/poly-9-s6.txt", load_trajectory("lissajous:1"), {}});
  tasks.push_back({"forms/t-10.txt", nullptr, search::load_wrench_set(test::data_path("wrenches/climb-and-turn.csv"))});
  // Nothing completes: a lift of 100 N is beyond every configuration; alone, and after a hover
  // that every configuration allocates (its surrogate must not stop at the first wrench).
  tasks.push_back({"forms/random/poly-8-s2.txt", nullptr, {Vector6(0, 0, 100, 0, 0, 0)}, true});
  tasks.push_back(
      {"forms/random/poly-10-s28.txt", nullptr, {Vector6(0, 0, 3.924, 0, 0, 0), Vector6(0, 0, 100, 0, 0, 0)}, true});
  tasks.push_back({"forms/fig9-3.json", load_trajectory("lissajous:0.5"), {}});
  // Tasks and forms guided was not designed on.
  tasks.push_back(
      {"forms/random/poly-11-s29.txt", load_trajectory(test::data_path("trajectories/waypoints-box-fast.json")), {}});
  tasks.push_back(
      {"forms/random/poly-12-s31.txt", load_trajectory(test::data_path("trajectories/helix-fast.json")), {}});
  for (const auto& t : tasks) {
    const Structure s(load_form(test::data_path(t.form)), kParams);
    const auto ev = t.traj ? search::make_simulate_evaluator(s, *t.traj, simulation::Options{})
                           : search::make_wrench_set_evaluator(s, t.ws, allocation::Backend::active_set, "t");
    const std::vector<search::Method> methods =
        test::kUnderSanitizers ? std::vector<search::Method>{search::Method::guided}
                               : std::vector<search::Method>(std::begin(kGuided), std::end(kGuided));
    const std::vector<long> budgets =
        test::kUnderSanitizers ? std::vector<long>{0L, 7L} : std::vector<long>{0L, 1L, 7L, 3L * s.size()};
    for (search::Method m : methods)
      for (long budget : budgets) {
        std::vector<search::Row> rows;
        long most_done = 0, total = 0;
        const auto r = run_with_budget(s, *ev, m, budget, rows, most_done, total);
        const long cap = budget ? budget : 6L * s.size();
        BOOST_TEST(r.configurations_total.to_string() == std::to_string(cap), t.form << " budget " << budget);
        BOOST_TEST(static_cast<long>(rows.size()) <= cap);
        BOOST_TEST(r.configurations_considered == static_cast<long>(rows.size()));
        BOOST_TEST(most_done <= total);
        BOOST_TEST(total == cap);
        if (t.nothing_completes) {
          BOOST_TEST(r.best_config.empty());
          BOOST_TEST(static_cast<long>(rows.size()) == cap);  // the fallback spends it all
          BOOST_TEST(test::contains(r.message, "budget of " + std::to_string(cap)), r.message);
        } else if (budget == 0) {
          BOOST_TEST(!r.best_config.empty(), t.form);
        }
        if (!r.best_config.empty()) BOOST_TEST(r.message.empty());
      }
  }
}

// A space smaller than the budget: guided considers all of it, counts the space as its total,
// and says that rather than blaming the budget.
BOOST_AUTO_TEST_CASE(nothing_completes_in_a_space_smaller_than_the_budget) {
  WrenchCase c("corner:3", {Vector6(0, 0, 100, 0, 0, 0)});
  std::vector<search::Row> rows;
  long done = 0, total = 0;
  const auto r = run_with_budget(c.s, *c.ev, search::Method::guided, 0, rows, done, total);
  BOOST_TEST(rows.size() == 8u);
  BOOST_TEST(r.configurations_total.to_string() == "8");
  BOOST_TEST(total == 8);
  BOOST_TEST(test::contains(r.message, "guided considered all 8 configurations it ranks"), r.message);
}

// On small forms guided never reports less than the exhaustive optimum, and with the default
// budget it finds a completing configuration wherever exhaustive search does.
BOOST_AUTO_TEST_CASE(guided_never_beats_exhaustive_on_small_forms) {
  for (const char* form : {"rect:2x3", "corner:3", "forms/random/poly-8-s1.txt", "forms/random/poly-9-s7.txt"}) {
    const std::string spec = std::string(form).rfind("forms/", 0) == 0 ? test::data_path(form) : form;
    Case c(spec, "lissajous:1");
    const auto ex = run(c.s, *c.ev, search::Method::exhaustive, 2);
    for (search::Method m : kGuided) {
      const auto g = run(c.s, *c.ev, m, 2);
      BOOST_TEST(g.best_config.empty() == ex.best_config.empty(), form);
      if (!g.best_config.empty()) BOOST_TEST((g.best_effort >= ex.best_effort), form);
    }
  }
}

// Along the validation tasks (data/ground_truth/, checked against its stamp): guided finds a
// completing configuration, never one better than the exhaustive optimum, within 6n, and every
// configuration it flies has the outcome, steps and effort of its stored exhaustive row.
BOOST_AUTO_TEST_CASE(guided_rows_agree_with_the_stored_ground_truth_of_new_tasks) {
  for (const char* task : {"helix-fast", "waypoints-box-fast"}) {
    Case c(test::data_path("forms/random/poly-10-s28.txt"),
           test::data_path(std::string("trajectories/") + task + ".json"));
    search::Options o;
    o.method = search::Method::exhaustive;
    const auto truth = ground_truth::read(test::data_path(std::string("ground_truth/") + task + "/poly-10-s28.csv.gz"),
                                          search::make_stamp(c.s, *c.ev, o));
    BOOST_REQUIRE(truth.size() == 1024u);
    std::map<std::string, search::Row> stored;
    double best = INFINITY;
    for (const auto& r : truth) {
      stored.emplace(r.bits, r);
      if (r.run.completed()) best = std::min(best, r.run.effort_n_s);
    }
    BOOST_REQUIRE(best < INFINITY);
    for (search::Method m : kGuided) {
      std::vector<search::Row> rows;
      const auto g = run(c.s, *c.ev, m, 2, &rows);
      BOOST_TEST(!g.best_config.empty(), task);
      BOOST_TEST(g.best_effort.value() >= best * (1 - 1e-12), task);
      BOOST_TEST(rows.size() <= 60u);
      for (const auto& r : rows) {  // to rounding: the allocator's warm start depends on what ran before
        const search::Row& s = stored.at(r.bits);
        BOOST_TEST((r.run.outcome == s.run.outcome), task << " " << r.bits);
        BOOST_TEST(r.run.steps == s.run.steps, task << " " << r.bits);
        if (r.run.completed())
          BOOST_TEST(std::abs(r.run.effort_n_s - s.run.effort_n_s) <= 1e-9 * s.run.effort_n_s, task << " " << r.bits);
      }
    }
  }
}

// Along waypoints-box-fast the optimum of poly-11-s30 leans into the acceleration (0.38 rad of
// attitude error), so its effort is 0.55 % below what the static surrogate says and it ranks low.
// Expanding only the best configurations stopped 0.61 % above it; once the descent is stuck,
// every second expansion of the configuration the surrogate underrates most comes within 0.15 %
// (docs/guided.md).
BOOST_AUTO_TEST_CASE(expanding_the_underrated_reaches_a_leaning_optimum) {
  Case c(test::data_path("forms/random/poly-11-s30.txt"), test::data_path("trajectories/waypoints-box-fast.json"));
  const double best = stored_optimum(c, "waypoints-box-fast", "poly-11-s30").run.effort_n_s;
  const auto g = run(c.s, *c.ev, search::Method::guided, 2);
  BOOST_TEST(g.best_effort.value() >= best * (1 - 1e-12));
  BOOST_TEST(g.best_effort.value() <= best * 1.002,
             g.best_config << " " << g.best_effort.value() << " against " << best);
}

// Three optima that lean (stored exhaustive ground truth, checked against its stamp): rect-2x5's
// along lissajous-demanding lies at rank 157 of the surrogate's 1024 and along
// waypoints-box-fast at rank 332. A preview search seeded only from the surrogate's best stopped
// 0.163 % and 0.177 % above them; with seeds spread over the surrogate's ranking and moves
// previewed 4 at a time, guided finds both. t-10's along waypoints-zigzag-fast is statically
// infeasible, so neither a seed nor a move of the preview search; guided stopped 0.244 % above
// it until the coarse stage, whose sample takes statically infeasible configurations too
// (docs/guided.md).
BOOST_AUTO_TEST_CASE(spread_seeds_reach_optima_that_lean) {
  for (const auto& [form, task] : {std::pair<std::string, std::string>{"rect-2x5", "lissajous-demanding"},
                                   {"rect-2x5", "waypoints-box-fast"},
                                   {"t-10", "waypoints-zigzag-fast"}}) {
    Case c(test::data_path("forms/" + form + ".txt"), test::data_path("trajectories/" + task + ".json"));
    const search::Row optimum = stored_optimum(c, task, form);
    if (form == "t-10") BOOST_TEST(std::isinf(c.ev->surrogate(parse_config(optimum.bits, 10))));
    const auto g = run(c.s, *c.ev, search::Method::guided, 2);
    BOOST_TEST(g.best_config == optimum.bits, task);
    BOOST_TEST(std::abs(g.best_effort.value() - optimum.run.effort_n_s) <= 1e-9 * optimum.run.effort_n_s, task);
    BOOST_TEST(g.configurations_simulated <= 60);
  }
}

// Two optima that lean far below their surrogate, in regions the surrogate ranks low (rank 713
// of poly-12-s24's 2305 feasible configurations along lissajous-demanding, 212 of poly-10-s28's
// 411 along waypoints-box-fast) and that are the only configurations within 0.05 % of the
// optimum. A preview search that always continues from the least preview stopped 0.196 % and
// 0.055 % above them; with every second step from the preview the surrogate underrates most,
// guided finds both (docs/guided.md, sixth part).
BOOST_AUTO_TEST_CASE(underrated_previews_reach_optima_the_surrogate_ranks_low) {
  for (const auto& [form, task] : {std::pair<std::string, std::string>{"poly-12-s24", "lissajous-demanding"},
                                   {"poly-10-s28", "waypoints-box-fast"}}) {
    Case c(test::data_path("forms/random/" + form + ".txt"), test::data_path("trajectories/" + task + ".json"));
    const search::Row optimum = stored_optimum(c, task, form);
    const auto g = run(c.s, *c.ev, search::Method::guided, 2);
    BOOST_TEST(g.best_config == optimum.bits, task);
    BOOST_TEST(std::abs(g.best_effort.value() - optimum.run.effort_n_s) <= 1e-9 * optimum.run.effort_n_s, task);
    BOOST_TEST(g.configurations_simulated <= 6L * c.s.size());
  }
}

// guided-rank is guided without the singular configurations, not another search: t-10's and
// poly-12-s24's are all-parallel and all-turned, which make no Fx or no Fy and cannot fly these
// tasks, so guided-rank flies what guided flies. When its coarse spread was shuffled after they
// were dropped, it was another sample and stopped 0.244 % and 0.196 % above guided's optimum.
BOOST_AUTO_TEST_CASE(guided_rank_flies_what_guided_flies_when_the_singular_cannot_fly) {
  for (const auto& [form, task] : {std::pair<std::string, std::string>{"t-10", "waypoints-zigzag-fast"},
                                   {"random/poly-12-s24", "lissajous-demanding"}}) {
    Case c(test::data_path("forms/" + form + ".txt"), test::data_path("trajectories/" + task + ".json"));
    std::vector<search::Row> guided, ranked, flown;
    const auto g = run(c.s, *c.ev, search::Method::guided, 2, &guided);
    const auto r = run(c.s, *c.ev, search::Method::guided_rank, 2, &ranked);
    for (const auto& row : ranked)
      if (row.run.outcome != Outcome::pruned_singular) flown.push_back(row);
    BOOST_TEST(r.best_config == g.best_config, task);
    BOOST_TEST((r.best_effort == g.best_effort), task);
    BOOST_REQUIRE(flown.size() == guided.size());
    for (std::size_t i = 0; i < guided.size(); ++i) BOOST_TEST(cut(flown[i]) == cut(guided[i]));
  }
}

// guided's results name the revision of its rules, so a file written under other rules is refused
// on --resume instead of being continued into a mix of both; the other methods' stamps are as
// before (their stored files still match).
BOOST_AUTO_TEST_CASE(guided_rules_are_stamped_and_other_rules_do_not_resume) {
  search::Options o;
  for (search::Method m : kGuided) {
    o.method = m;
    BOOST_TEST(test::contains(o.describe(), " rules=7"), o.describe());
  }
  o.method = search::Method::exhaustive;
  BOOST_TEST(!test::contains(o.describe(), "rules="));
  const std::string file = test::scratch_path("guided_rules.csv");
  const std::string search = "search --form rect:2x3 --trajectory lissajous:1 --method guided --quiet --out " + file;
  BOOST_REQUIRE(test::run_cli(search + " --overwrite").exit_code == 0);
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find(" rules=7");
  BOOST_REQUIRE(at != std::string::npos);
  text.erase(at, std::string(" rules=7").size());  // as written before the rules were stamped
  std::ofstream(file) << text;
  const auto resumed = test::run_cli(search + " --resume");
  BOOST_TEST(resumed.exit_code == 2, resumed.out);
  BOOST_TEST(test::contains(resumed.out, "rules=7"), resumed.out);
}

// A bound that no configuration meets (here hover: 0.001 N rotors) is said, not "raise the budget".
BOOST_AUTO_TEST_CASE(guided_says_when_no_configuration_can_fly) {
  ModuleParams weak;
  weak.rotor_force_max_n = 0.001;
  const Structure s(load_form("rect:2x3"), weak);
  const auto traj = load_trajectory("lissajous:1");
  const auto ev = search::make_simulate_evaluator(s, *traj, simulation::Options{});
  for (search::Method m : kGuided) {
    const auto r = run(s, *ev, m, 2);
    BOOST_TEST(r.best_config.empty());
    BOOST_TEST(!r.static_reasons.empty());
    BOOST_TEST(test::contains(r.message, "none can"), r.message);
    BOOST_TEST(!test::contains(r.message, "raise its budget"), r.message);
  }
}

// A resume cut inside the escape phase, with a budget given, replays exactly.
BOOST_AUTO_TEST_CASE(resume_inside_the_escape_gives_the_same_rows) {
  Case c(test::data_path("forms/random/poly-9-s5.txt"), "lissajous:1");
  std::vector<search::Row> full, again;
  long done = 0, total = 0;
  const auto whole = run_with_budget(c.s, *c.ev, search::Method::guided, 40, full, done, total);
  BOOST_REQUIRE(full.size() == 40u);
  for (std::size_t cut_at : {5u, 23u, 39u}) {
    search::Options o;
    o.method = search::Method::guided;
    o.threads = 1;
    o.budget = 40;
    o.resume_rows.assign(full.begin(), full.begin() + cut_at);
    std::vector<search::Row> appended;
    o.on_row = [&](const search::Row& r) { appended.push_back(r); };
    const auto resumed = search::run_search(c.s, *c.ev, o);
    BOOST_TEST(resumed.best_config == whole.best_config);
    BOOST_TEST((resumed.best_effort == whole.best_effort));
    BOOST_REQUIRE(appended.size() + cut_at == full.size());
    for (std::size_t i = 0; i < appended.size(); ++i) BOOST_TEST(cut(appended[i]) == cut(full[cut_at + i]));
  }
}

// A line has no moment about its axis: guided-rank says so at once and considers nothing; the
// command line exits 1 with that message and counts that agree.
BOOST_AUTO_TEST_CASE(guided_rank_on_an_all_singular_form_says_so) {
  Case c("line:7", "lissajous:1");
  std::vector<search::Row> rows;
  const auto r = run(c.s, *c.ev, search::Method::guided_rank, 2, &rows);
  BOOST_TEST(r.best_config.empty());
  BOOST_TEST(rows.empty());
  BOOST_TEST(r.configurations_considered == 0);
  BOOST_TEST(r.configurations_total.to_string() == "42");
  BOOST_TEST(test::contains(r.message, "every configuration of this form is singular"), r.message);
  BOOST_TEST(test::contains(r.message, "use guided"), r.message);
  const auto cli = test::run_cli("search --form line:12 --method guided-rank --trajectory lissajous:1 --quiet --json");
  BOOST_TEST(cli.exit_code == 1, cli.out);
  BOOST_TEST(test::contains(cli.out, "every configuration of this form is singular: its modules lie on one line"),
             cli.out);
  BOOST_TEST(test::contains(cli.out, "\"configurations_considered\": 0"), cli.out);
  BOOST_TEST(test::contains(cli.out, "\"configurations_total\": 72"), cli.out);
  // guided itself is not refused: it flies singular configurations too.
  BOOST_TEST(run(c.s, *c.ev, search::Method::guided, 2).message.find("singular") == std::string::npos);
}

// --budget is guided's; the CLI and the options refuse it elsewhere and below 0 (0 is 6n, the
// default, as experiment files write it), and a given budget other than 6n is stamped (so a file is
// resumed only with the same budget).
BOOST_AUTO_TEST_CASE(budget_option_is_checked_and_stamped) {
  search::Options o;
  o.method = search::Method::subgroup;
  o.budget = 10;
  BOOST_TEST(test::contains(test::error_of([&] { o.validate(); }), "budget applies to guided"));
  o.method = search::Method::guided;
  BOOST_TEST(test::error_of([&] { o.validate(); }) == "(no error)");
  BOOST_TEST(test::contains(o.describe(), "budget=10"));
  o.budget = 0;
  BOOST_TEST(!test::contains(o.describe(), "budget"));
  const std::string guided = "search --form rect:2x3 --method guided --trajectory lissajous:1 --quiet --json";
  const auto zero = test::run_cli(guided + " --budget 0"), six_n = test::run_cli(guided + " --budget 36");
  BOOST_TEST(zero.exit_code == 0, zero.out);
  BOOST_TEST(test::contains(zero.out, "\"configurations_considered\": 36"), zero.out);
  BOOST_TEST(zero.out.substr(0, zero.out.find("wall_time")) == six_n.out.substr(0, six_n.out.find("wall_time")));
  // So 6n given by its number is the default's search, and resumes its file (tester D3).
  const std::string file = test::scratch_path("guided-default-budget.csv");
  std::remove(file.c_str());
  BOOST_TEST(test::run_cli(guided + " --out " + file).exit_code == 0);
  const auto resumed = test::run_cli(guided + " --budget 36 --resume --out " + file);
  BOOST_TEST(resumed.exit_code == 0, resumed.out);
  std::remove(file.c_str());
  for (const std::string& command :
       {std::string("search --form rect:2x3 --method guided"), std::string("design --modules 3")}) {
    const auto negative = test::run_cli(command + " --budget -1");
    BOOST_TEST(negative.exit_code == 2, negative.out);
    BOOST_TEST(test::contains(negative.out, "search.budget must lie in [0, 1000000000], got -1"), negative.out);
  }
  const auto sg = test::run_cli("search --form rect:2x3 --method subgroup --budget 5 --quiet");
  BOOST_TEST(sg.exit_code == 2);
  const auto ok =
      test::run_cli("search --form rect:2x3 --method guided --budget 5 --trajectory lissajous:1 --quiet --json");
  BOOST_TEST(test::contains(ok.out, "\"configurations_total\": 5"), ok.out);
  BOOST_TEST(test::contains(ok.out, "\"configurations_considered\": 5"), ok.out);
  // A budget beyond the form's 2^n: the total is the space (it said 1000000000 for 64).
  const auto all = test::run_cli(
      "search --form rect:2x3 --method guided --budget 1000000000 --trajectory lissajous:1 --quiet --json");
  BOOST_TEST(test::contains(all.out, "\"configurations_total\": 64"), all.out);
}

// Ctrl-C is the engine's poll throwing: it is seen during the surrogate screening, before any
// row exists (Python checks its signals there), for the full screen and the sampled one.
BOOST_AUTO_TEST_CASE(poll_is_called_during_the_screening) {
  for (const char* form : {"rect:3x4", "rect:4x4"}) {
    Case c(form, "lissajous:1");
    search::Options o;
    o.method = search::Method::guided;
    o.threads = 2;
    int polls = 0, rows = 0;
    o.poll = [&] {
      if (++polls == 1) throw std::runtime_error("interrupted");
    };
    o.on_row = [&](const search::Row&) { ++rows; };
    BOOST_CHECK_EXCEPTION(search::run_search(c.s, *c.ev, o), std::runtime_error,
                          [](const std::runtime_error& e) { return std::string(e.what()) == "interrupted"; });
    BOOST_TEST(polls == 1, form);
    BOOST_TEST(rows == 0, form);
  }
  // Beyond 2^12 the sampled screen also polls at every step of its surrogate descent.
  Case c("rect:4x4", "lissajous:1");
  search::Options o;
  o.method = search::Method::guided;
  int polls_before_rows = 0, rows = 0;
  o.poll = [&] { polls_before_rows += rows == 0; };
  o.on_row = [&](const search::Row&) { ++rows; };
  search::run_search(c.s, *c.ev, o);
  BOOST_TEST(polls_before_rows >= 2);
}

// The same past 2^12 (a sampled screen), with a budget and on a wrench set, for 1, 2 and 3 threads.
BOOST_AUTO_TEST_CASE(sampled_screen_and_budget_rows_do_not_depend_on_thread_count) {
  Case c("rect:3x5", "lissajous:1");
  WrenchCase w(test::data_path("forms/random/poly-13-s17.txt"),
               search::load_wrench_set(test::data_path("wrenches/climb-and-turn.csv")));
  auto check = [](const Structure& s, const search::Evaluator& ev) {
    std::vector<std::vector<search::Row>> rows(3);
    for (int threads = 1; threads <= 3; ++threads) {
      search::Options o;
      o.method = search::Method::guided;
      o.threads = threads;
      o.budget = 40;
      o.on_row = [&rows, threads](const search::Row& r) { rows[threads - 1].push_back(r); };
      search::run_search(s, ev, o);
    }
    BOOST_REQUIRE(rows[0].size() == 40u);
    for (int t = 1; t < 3; ++t) {
      BOOST_REQUIRE(rows[t].size() == rows[0].size());
      for (std::size_t i = 0; i < rows[0].size(); ++i) BOOST_TEST(cut(rows[t][i]) == cut(rows[0][i]));
    }
  };
  check(c.s, *c.ev);
  check(w.s, *w.ev);
}
