#define BOOST_TEST_MODULE search_text
#include <boost/test/unit_test.hpp>

// The CLI's search texts, compiled from cli/: the estimate printed before a search (what it
// times and its arithmetic, never how long anything takes) and the --top table's effort column.
#include "search_estimate.hpp"
#include "search_top.hpp"
#include "test_support.hpp"

#include "modopt/polyomino.hpp"
#include "modopt/trajectory.hpp"

#include <atomic>
#include <cmath>
#include <sstream>

using namespace modopt;

namespace {

// Counts how the estimate hands it configurations: one at a time, in batches (the largest), or
// streamed.
struct Calls {
  std::atomic<long> one{0}, batches{0}, largest_batch{0}, streamed{0};
};
class CallRecorder final : public search::Evaluator {
 public:
  CallRecorder(std::unique_ptr<search::Evaluator> inner, Calls& calls) : inner_(std::move(inner)), calls_(calls) {}
  std::unique_ptr<search::Evaluator> clone() const override {
    return std::make_unique<CallRecorder>(inner_->clone(), calls_);
  }
  std::string signature() const override { return inner_->signature(); }
  search::Evaluation evaluate(const Config& k, double bound) override {
    ++calls_.one;
    return inner_->evaluate(k, bound);
  }
  int batch_size() const override { return 8; }
  std::vector<search::Evaluation> evaluate_batch(const std::vector<Config>& ks, double bound) override {
    ++calls_.batches;
    calls_.largest_batch = std::max<long>(calls_.largest_batch, static_cast<long>(ks.size()));
    std::vector<search::Evaluation> done;
    for (const Config& k : ks) done.push_back(inner_->evaluate(k, bound));
    return done;
  }
  bool streams() const override { return true; }
  void evaluate_stream(const TakeItem& take, const ItemDone& done) override {
    Config k;
    double bound;
    std::uint64_t id;
    while (take(k, bound, id)) ++calls_.streamed, done(id, inner_->evaluate(k, bound));
  }
  double surrogate(const Config& k) override { return inner_->surrogate(k); }

 private:
  std::unique_ptr<search::Evaluator> inner_;
  Calls& calls_;
};

struct Case {
  Structure s{load_form("rect:2x3"), ModuleParams{}};
  std::unique_ptr<Trajectory> traj = load_trajectory("lissajous:1");
  std::unique_ptr<search::Evaluator> sim = search::make_simulate_evaluator(s, *traj, simulation::Options{});
};

cli::SearchEstimate estimate(const Case& c, search::Method m, Calls& calls, int workers, long resumed = 0) {
  search::Options o;
  o.method = m;
  const CallRecorder recorder(c.sim->clone(), calls);
  return cli::estimate_search(c.s, recorder, o, resumed, workers, /*announce_s=*/0);
}

}  // namespace

// The search's own way of evaluating is what the estimate times: exhaustive search streams
// through an evaluator that streams (the batched simulator: several times cheaper per flight
// than one at a time, which the estimate once timed), guided runs lockstep batches of a thread's
// share of n flips, subgroup batches of one.
BOOST_AUTO_TEST_CASE(the_estimate_times_configurations_as_the_method_evaluates_them) {
  const Case c;
  for (search::Method m : {search::Method::exhaustive, search::Method::exhaustive_bound}) {
    Calls calls;
    const cli::SearchEstimate e = estimate(c, m, calls, 2);
    BOOST_TEST(calls.streamed > 0, to_string(m));
    BOOST_TEST(calls.one + calls.batches == 0, to_string(m));
    BOOST_TEST(e.bounded == (m == search::Method::exhaustive_bound));
  }
  Calls subgroup;
  estimate(c, search::Method::subgroup, subgroup, 2);
  BOOST_TEST(subgroup.batches > 0);
  BOOST_TEST(subgroup.largest_batch == 1);
  BOOST_TEST(subgroup.one + subgroup.streamed == 0);
  Calls guided;
  estimate(c, search::Method::guided, guided, 2);
  BOOST_TEST(guided.batches > 0);
  BOOST_TEST(guided.largest_batch == 3);  // 6 flips over 2 workers
  BOOST_TEST(guided.one + guided.streamed == 0);
}

// configurations x seconds each / workers, the configurations being what the method evaluates
// (2^n less the resumed rows; guided's budget), and guided's cost per configuration its work in
// flights (the coarse stage and the previews included) of a full flight.
BOOST_AUTO_TEST_CASE(the_estimate_is_the_configurations_left_times_their_cost_over_the_workers) {
  const Case c;
  Calls calls;
  const cli::SearchEstimate e = estimate(c, search::Method::exhaustive, calls, 3, 10);
  BOOST_TEST(e.configurations == 54);
  BOOST_TEST(e.workers == 3);
  BOOST_TEST(e.seconds_each > 0);
  BOOST_TEST(e.seconds() == 54 * e.seconds_each / 3);
  search::Options subgroup;
  subgroup.method = search::Method::subgroup;
  BOOST_TEST(estimate(c, search::Method::subgroup, calls, 1).configurations ==
             search::run_search(c.s, *c.sim, subgroup).configurations_considered);
  const cli::SearchEstimate g = estimate(c, search::Method::guided, calls, 2);
  BOOST_TEST(g.configurations == 36);  // 6n
  BOOST_TEST(g.workers == 1);          // its small batches hardly spread over threads
  // docs/cli.md's figure: a flight, 1/3 of a flight of coarse previews, 8/3 previews at 0.54.
  BOOST_TEST(search::guided_flights_per_configuration() == 2.7733, boost::test_tools::tolerance(1e-4));
}

BOOST_AUTO_TEST_CASE(the_estimate_says_one_worker_and_one_configuration) {
  cli::SearchEstimate e;
  e.configurations = 1, e.seconds_each = 20, e.workers = 1;
  BOOST_TEST(cli::estimate_text(e) == "about 20 s: 1 configuration at 2e+04 ms each on 1 worker");
  e.configurations = 16384, e.seconds_each = 1.83e-3, e.workers = 2, e.bounded = true;
  BOOST_TEST(cli::estimate_text(e) ==
             "about 15 s, less where the bound stops runs early: 16384 configurations at 1.83 ms each on 2 workers");
  BOOST_TEST(cli::duration_text(150) == "2.5 min");
}

// Efforts keep their trailing zeros (10 significant digits), so that the column lines up.
BOOST_AUTO_TEST_CASE(the_top_tables_efforts_line_up) {
  std::vector<search::Row> top(2);
  top[0].bits = "110011", top[0].run.effort_n_s = 4.45853108;
  top[1].bits = "110101", top[1].run.effort_n_s = 4.458564334;
  for (auto& r : top) r.run.outcome = Outcome::completed;
  std::ostringstream out;
  cli::print_top(out, top, {1e-5, "split"}, {}, /*wrench_set=*/false, 0.5);
  BOOST_TEST(test::contains(out.str(), "110011          4.458531080"), out.str());
  BOOST_TEST(test::contains(out.str(), "110101          4.458564334"), out.str());
}
