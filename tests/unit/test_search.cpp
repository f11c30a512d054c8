#define BOOST_TEST_MODULE search
#include <boost/test/unit_test.hpp>

#include "modopt/search/evaluate_row.hpp"
#include "modopt/search/remote.hpp"
#include "modopt/search/results_file.hpp"
#include "modopt/search/search.hpp"
#include "test_support.hpp"

#include "modopt/allocation/allocator.hpp"
#include "modopt/controller.hpp"
#include "modopt/errors.hpp"
#include "modopt/polyomino.hpp"
#include "modopt/trajectory.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>
#include <type_traits>

using namespace modopt;

namespace {

const ModuleParams kParams{};

struct Fixture {
  Structure rect{load_form("rect:2x3"), kParams};
  std::unique_ptr<Trajectory> traj = load_trajectory("lissajous:1");
  std::unique_ptr<search::Evaluator> sim = search::make_simulate_evaluator(rect, *traj, simulation::Options{});
  std::unique_ptr<search::Evaluator> wrenches =
      search::make_wrench_set_evaluator(rect, search::load_wrench_set(test::data_path("wrenches/lateral-and-yaw.csv")),
                                        allocation::Backend::active_set, "lateral-and-yaw");
};

search::Result run(const Structure& s, const search::Evaluator& ev, search::Method method, int threads,
                   std::vector<search::Row>* rows = nullptr, search::RemoteWorkers* remote = nullptr) {
  search::Options o;
  o.method = method;
  o.threads = threads;
  o.remote = remote;
  if (rows) o.on_row = [rows](const search::Row& r) { rows->push_back(r); };
  return search::run_search(s, ev, o);
}

std::unique_ptr<search::Evaluator> wrench_set(const Structure& s) {
  return search::make_wrench_set_evaluator(s, search::load_wrench_set(test::data_path("wrenches/lateral-and-yaw.csv")),
                                           allocation::Backend::active_set, "lateral-and-yaw");
}

// A row as written, wall time aside.
std::string canonical(search::Row r) {
  r.wall_time_s = 0;
  return search::format_row(r);
}

// The oracle of the exhaustive methods: one configuration after the other in the method's order
// (lexicographic, or surrogate then bits), each run bounded by B_j itself, the best complete
// effort before it, so that nothing needs rewriting afterwards.
std::vector<search::Row> sequential_rows(const Structure& s, const search::Evaluator& proto, search::Method m) {
  const auto ev = proto.clone();
  const int n = s.size();
  std::vector<std::pair<double, std::uint64_t>> order;
  for (std::uint64_t i = 0; i < (std::uint64_t{1} << n); ++i)
    order.emplace_back(m == search::Method::exhaustive_bound ? ev->surrogate(config_from_index(i, n)) : 0.0, i);
  std::sort(order.begin(), order.end());
  double bj = INFINITY;
  std::vector<search::Row> rows;
  for (const auto& [key, i] : order) {
    search::Evaluation e;
    rows.push_back(search::evaluate_row(s, *ev, config_from_index(i, n), m == search::Method::exhaustive_rank,
                                        m == search::Method::exhaustive_bound ? bj : INFINITY, kDefaultRankTol, e));
    if (rows.back().run.completed()) bj = std::min(bj, rows.back().run.effort_n_s);
  }
  return rows;
}

void check_against_sequential(const Structure& s, const search::Evaluator& ev, int threads, const std::string& what,
                              search::RemoteWorkers* remote = nullptr) {
  for (search::Method m :
       {search::Method::exhaustive, search::Method::exhaustive_rank, search::Method::exhaustive_bound}) {
    const std::vector<search::Row> expected = sequential_rows(s, ev, m);
    std::vector<search::Row> rows;
    const auto r = run(s, ev, m, threads, &rows, remote);
    BOOST_REQUIRE_MESSAGE(rows.size() == expected.size(), what << " " << to_string(m));
    std::size_t differ = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) differ += canonical(rows[i]) != canonical(expected[i]);
    BOOST_TEST(differ == 0u, what << " " << to_string(m) << " on " << threads << " threads");
    double best = INFINITY;
    for (const auto& row : expected)
      if (row.run.completed()) best = std::min(best, row.run.effort_n_s);
    if (best < INFINITY) BOOST_TEST(r.best_effort.value() == best, what << " " << to_string(m));
    else BOOST_TEST(r.best_config.empty(), what << " " << to_string(m));
  }
}

}  // namespace

// Every form of data/forms with at most 12 modules, along the wrench set (fast), and two small
// ones along lissajous: the streaming engine gives exactly the rows of one-by-one evaluation.
// A row holds its run's summary as a member (never a base a row could be sliced to), and takes
// every field of it from the evaluator's run, the margins and the partial effort included.
BOOST_AUTO_TEST_CASE(a_row_holds_the_whole_summary_of_its_run) {
  static_assert(!std::is_base_of_v<RunSummary, search::Row>, "a Row is not a RunSummary");
  Fixture f;
  simulation::Options dock_loads;
  dock_loads.dock_loads = true;
  const auto ev = search::make_simulate_evaluator(f.rect, *f.traj, dock_loads);
  for (const char* bits : {"110011", "000000"}) {
    BOOST_TEST_CONTEXT(bits) {
      const Config k = parse_config(bits, f.rect.size());
      search::Evaluation eval;
      const search::Row row = search::evaluate_row(f.rect, *ev, k, false, INFINITY, kDefaultRankTol, eval);
      const simulation::Result direct = simulation::Simulator(f.rect, *f.traj, dock_loads).run(k, INFINITY);
      const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
      BOOST_TEST((row.run.outcome == direct.outcome));
      BOOST_TEST(row.run.reason == direct.reason);
      BOOST_TEST(same(row.run.effort_n_s, direct.effort_n_s));
      BOOST_TEST(same(row.run.partial_effort_n_s, direct.partial_effort_n_s));
      BOOST_TEST(row.run.time_reached_s == direct.time_reached_s);
      BOOST_TEST(row.run.steps == direct.steps);
      BOOST_TEST(same(row.run.peak_rotor_use, direct.peak_rotor_use));
      BOOST_TEST(same(row.run.peak_roll_rad, direct.peak_roll_rad));
      BOOST_TEST(row.run.saturated_rotor_updates == direct.saturated_rotor_updates);
      BOOST_TEST(same(row.run.peak_dock_utilisation, direct.peak_dock_utilisation));
    }
  }
}

// "No value" is one spelling: the best effort is empty (not 0 or +inf) while no configuration
// has completed, in the result and in every progress report, and then the best so far.
BOOST_AUTO_TEST_CASE(the_best_effort_is_empty_until_a_configuration_completes) {
  const Structure line(load_form("rect:1x3"), kParams);  // collinear: every configuration singular
  const auto traj = load_trajectory("lissajous:1");
  const auto singular = search::make_simulate_evaluator(line, *traj, simulation::Options{});
  search::Options o;
  o.method = search::Method::exhaustive_rank;
  long reports = 0, with_a_best = 0;
  o.on_progress = [&](const search::Progress& p) {
    ++reports;
    with_a_best += p.best_effort.has_value() || !p.best_config.empty();
  };
  const search::Result none = search::run_search(line, *singular, o);
  BOOST_TEST(none.best_config.empty());
  BOOST_TEST(!none.best_effort.has_value());
  BOOST_TEST(reports == 8);
  BOOST_TEST(with_a_best == 0);

  Fixture f;
  o.method = search::Method::exhaustive;
  std::vector<search::Row> rows;
  std::vector<std::optional<double>> reported;
  o.on_row = [&](const search::Row& r) { rows.push_back(r); };
  o.on_progress = [&](const search::Progress& p) { reported.push_back(p.best_effort); };
  const search::Result r = search::run_search(f.rect, *f.sim, o);
  BOOST_REQUIRE(reported.size() == rows.size());
  std::optional<double> best;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].run.completed() && (!best || rows[i].run.effort_n_s < *best)) best = rows[i].run.effort_n_s;
    BOOST_TEST((reported[i] == best), "after row " << i);
  }
  BOOST_TEST(!rows.front().run.completed());  // 000000 cannot fly lissajous: an empty start
  BOOST_TEST((r.best_effort == best));
}

// Progress counts the configurations considered, as the result does: subgroup's repeated
// starting configurations and guided-rank's singular ones are not counted, and the last report
// says done == total == configurations_considered.
BOOST_AUTO_TEST_CASE(progress_ends_at_the_configurations_considered) {
  Fixture f;
  const Structure square(load_form("rect:2x2"), kParams);
  const auto traj = load_trajectory("lissajous:1");
  const auto small = search::make_simulate_evaluator(square, *traj, simulation::Options{});
  const std::pair<const Structure*, const search::Evaluator*> runs[] = {{&f.rect, f.sim.get()}, {&square, small.get()}};
  for (const auto& [s, ev] : runs)
    for (search::Method m : {search::Method::subgroup, search::Method::subgroup_rank, search::Method::guided,
                             search::Method::guided_rank, search::Method::exhaustive_rank}) {
      search::Options o;
      o.method = m;
      o.threads = 2;
      std::vector<search::Progress> reports;
      o.on_progress = [&](const search::Progress& p) { reports.push_back(p); };
      const search::Result r = search::run_search(*s, *ev, o);
      BOOST_TEST_CONTEXT(to_string(m) << " on " << s->size() << " modules") {
        BOOST_REQUIRE(!reports.empty());
        BOOST_TEST(reports.back().done == r.configurations_considered);
        BOOST_TEST(reports.back().total == r.configurations_considered);
        for (std::size_t i = 0; i + 1 < reports.size(); ++i) {
          BOOST_TEST(reports[i].done == static_cast<long>(i) + 1);
          BOOST_TEST(reports[i].done <= reports[i].total);
        }
      }
    }
}

// A resumed search's first report counts every row read back and shows their best, before any
// new row; the reports after it count on from there.
BOOST_AUTO_TEST_CASE(a_resumed_searchs_first_report_counts_the_rows_read_back) {
  Fixture f;
  search::Options o;
  o.method = search::Method::exhaustive;
  std::vector<search::Row> full;
  o.on_row = [&](const search::Row& r) { full.push_back(r); };
  search::run_search(f.rect, *f.sim, o);
  const long kept = 40;
  std::optional<double> best;
  std::string best_bits;
  for (long i = 0; i < kept; ++i)
    if (full[i].run.completed() && (!best || full[i].run.effort_n_s < *best))
      best = full[i].run.effort_n_s, best_bits = full[i].bits;
  BOOST_REQUIRE(best.has_value());  // the rows read back hold a completed one
  search::Options again;
  again.method = search::Method::exhaustive;
  again.resume_rows.assign(full.begin(), full.begin() + kept);
  std::vector<search::Progress> reports;
  again.on_progress = [&](const search::Progress& p) { reports.push_back(p); };
  search::run_search(f.rect, *f.sim, again);
  BOOST_REQUIRE(reports.size() == full.size() - kept + 1);
  BOOST_TEST(reports.front().done == kept);
  BOOST_TEST(reports.front().resumed == kept);
  BOOST_TEST(reports.front().best_config == best_bits);
  BOOST_TEST((reports.front().best_effort == best));
  BOOST_TEST(reports[1].done == kept + 1);
  BOOST_TEST(reports.back().done == 64);
}

// guided's phases before its first flight report how far they are, in order, each from 0 to its
// total, all before the first row.
BOOST_AUTO_TEST_CASE(guided_reports_its_phases_before_the_first_flight) {
  Fixture f;
  search::Options o;
  o.method = search::Method::guided;
  o.threads = 2;
  std::vector<std::string> order;
  std::vector<search::PhaseProgress> phases;
  bool rows_started = false, phase_after_rows = false;
  o.on_phase = [&](const search::PhaseProgress& p) {
    phase_after_rows = phase_after_rows || rows_started;
    if (order.empty() || order.back() != p.phase) order.push_back(p.phase);
    phases.push_back(p);
  };
  o.on_progress = [&](const search::Progress&) { rows_started = true; };
  search::run_search(f.rect, *f.sim, o);
  BOOST_TEST(!phase_after_rows);
  BOOST_TEST(order == (std::vector<std::string>{"screening", "coarse previews", "previews"}),
             boost::test_tools::per_element());
  for (const auto& p : phases) BOOST_TEST((p.done >= 0 && p.done <= p.total), p.phase);
  BOOST_TEST(phases.front().done == 0);
  BOOST_TEST(phases[1].done == phases[1].total);  // the screening's end
}

BOOST_AUTO_TEST_CASE(exhaustive_rows_equal_one_by_one_evaluation_on_every_small_form) {
  int forms = 0;
  for (const auto& dir : {test::data_path("forms"), test::data_path("forms/random")})
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      const Structure s(load_form(entry.path().string()), kParams);
      if (s.size() > 12) continue;
      check_against_sequential(s, *wrench_set(s), 3, entry.path().filename().string());
      ++forms;
    }
  BOOST_TEST(forms >= 20);
  const auto traj = load_trajectory("lissajous:1");
  for (const std::string form : {"rect:2x3", "corner:3"}) {
    const Structure s(load_form(form), kParams);
    check_against_sequential(s, *search::make_simulate_evaluator(s, *traj, simulation::Options{}), 2, form);
  }
}

namespace {
// Records how far ahead of the emitted rows each configuration is evaluated.
class LeadRecorder final : public search::Evaluator {
 public:
  LeadRecorder(std::unique_ptr<search::Evaluator> inner, const std::atomic<long>& emitted, std::atomic<long>& lead)
      : inner_(std::move(inner)), emitted_(emitted), lead_(lead) {}
  std::unique_ptr<search::Evaluator> clone() const override {
    return std::make_unique<LeadRecorder>(inner_->clone(), emitted_, lead_);
  }
  std::string signature() const override { return inner_->signature(); }
  search::Evaluation evaluate(const Config& k, double bound) override {
    const long ahead = static_cast<long>(config_index(k)) - emitted_;
    for (long seen = lead_; ahead > seen && !lead_.compare_exchange_weak(seen, ahead);) {
    }
    return inner_->evaluate(k, bound);
  }
  double surrogate(const Config& k) override { return inner_->surrogate(k); }

 private:
  std::unique_ptr<search::Evaluator> inner_;
  const std::atomic<long>& emitted_;
  std::atomic<long>& lead_;
};

// An evaluator that asks for batches of 5 and records the largest batch it was handed, and,
// when it streams, how many configurations were streamed through it.
class BatchRecorder final : public search::Evaluator {
 public:
  BatchRecorder(std::unique_ptr<search::Evaluator> inner, std::atomic<std::size_t>& largest, bool streams = false,
                std::atomic<std::size_t>* streamed = nullptr)
      : inner_(std::move(inner)), largest_(largest), streams_(streams), streamed_(streamed) {}
  std::unique_ptr<search::Evaluator> clone() const override {
    return std::make_unique<BatchRecorder>(inner_->clone(), largest_, streams_, streamed_);
  }
  std::string signature() const override { return inner_->signature(); }
  search::Evaluation evaluate(const Config& k, double bound) override { return inner_->evaluate(k, bound); }
  int batch_size() const override { return 5; }
  std::vector<search::Evaluation> evaluate_batch(const std::vector<Config>& ks, double bound) override {
    for (std::size_t seen = largest_; ks.size() > seen && !largest_.compare_exchange_weak(seen, ks.size());) {
    }
    return Evaluator::evaluate_batch(ks, bound);
  }
  bool streams() const override { return streams_; }
  void evaluate_stream(const TakeItem& take, const ItemDone& done) override {
    Evaluator::evaluate_stream(
        [&](Config& k, double& bound, std::uint64_t& id) { return take(k, bound, id) && ++*streamed_; }, done);
  }
  double surrogate(const Config& k) override { return inner_->surrogate(k); }

 private:
  std::unique_ptr<search::Evaluator> inner_;
  std::atomic<std::size_t>& largest_;
  bool streams_;
  std::atomic<std::size_t>* streamed_;
};
}  // namespace

// The engine hands an evaluator's batches to exhaustive search (lockstep batches, the batched
// simulator's) and to guided (each thread its share of a batch, at most the evaluator's), and
// one configuration at a time to SubGroup. An evaluator that streams gets exhaustive search's
// configurations as a stream instead (every one of them, no batch), and the same batches elsewhere.
BOOST_AUTO_TEST_CASE(exhaustive_and_guided_search_hand_out_lockstep_batches) {
  Fixture f;
  for (const bool streams : {false, true})
    for (const search::Method m : {search::Method::exhaustive, search::Method::exhaustive_bound,
                                   search::Method::subgroup, search::Method::guided}) {
      std::atomic<std::size_t> largest{0}, streamed{0};
      const BatchRecorder recorder(wrench_set(f.rect), largest, streams, &streamed);
      run(f.rect, recorder, m, 2);
      const bool exhaustive = m == search::Method::exhaustive || m == search::Method::exhaustive_bound;
      BOOST_TEST(streamed == (streams && exhaustive ? 64u : 0u), to_string(m) << ": streamed " << streamed);
      if (m == search::Method::guided) BOOST_TEST((largest > 1u && largest <= 5u), "guided: largest batch " << largest);
      else if (streams && exhaustive) BOOST_TEST(largest == 0u, to_string(m) << ": largest batch " << largest);
      else BOOST_TEST(largest == (exhaustive ? 5u : 1u), to_string(m) << ": largest batch " << largest);
    }
}

// Memory does not grow with 2^n: no worker runs more than 64 items per thread ahead of the rows
// emitted, and a 30-module exhaustive search emits its first rows at once.
BOOST_AUTO_TEST_CASE(exhaustive_search_streams_through_a_bounded_window) {
  const Structure s(load_form("rect:3x4"), kParams);
  std::atomic<long> emitted{0}, lead{0};
  const LeadRecorder recorder(wrench_set(s), emitted, lead);
  search::Options o;
  o.method = search::Method::exhaustive;
  o.threads = 3;
  o.on_row = [&](const search::Row&) { ++emitted; };
  search::run_search(s, recorder, o);
  BOOST_TEST(emitted == 4096);
  BOOST_TEST(lead > 0);
  BOOST_TEST(lead <= 64 * 3);  // the rows counted here trail the engine's by at most one

  const Structure big(load_form("rect:5x6"), kParams);
  const auto ev = wrench_set(big);
  std::vector<search::Row> rows;
  o.on_row = [&](const search::Row& r) {
    rows.push_back(r);
    if (rows.size() == 5) throw std::runtime_error("enough");
  };
  o.threads = 2;
  BOOST_CHECK_THROW(search::run_search(big, *ev, o), std::runtime_error);
  BOOST_REQUIRE(rows.size() == 5u);
  for (std::size_t i = 0; i < rows.size(); ++i) BOOST_TEST(rows[i].bits == to_string(config_from_index(i, 30)));
}

namespace {
// Throws on every configuration from index fail_at on, as a failing worker would; with
// `streams`, exhaustive search streams the configurations through it (Evaluator::evaluate_stream).
class FailingFrom final : public search::Evaluator {
 public:
  FailingFrom(std::unique_ptr<search::Evaluator> inner, std::uint64_t fail_at, bool streams = false)
      : inner_(std::move(inner)), fail_at_(fail_at), streams_(streams) {}
  std::unique_ptr<search::Evaluator> clone() const override {
    return std::make_unique<FailingFrom>(inner_->clone(), fail_at_, streams_);
  }
  std::string signature() const override { return inner_->signature(); }
  bool streams() const override { return streams_; }
  search::Evaluation evaluate(const Config& k, double bound) override {
    if (config_index(k) >= fail_at_) throw std::runtime_error("item failed on " + to_string(k));
    return inner_->evaluate(k, bound);
  }
  double surrogate(const Config& k) override { return inner_->surrogate(k); }

 private:
  std::unique_ptr<search::Evaluator> inner_;
  std::uint64_t fail_at_;
  bool streams_;
};

// RemoteWorkers in this process: takes chunks of up to 7 items, evaluates them with the chunk's
// bound on its own thread, and delivers each chunk in reverse order (as rows from several ranks
// arrive). Items from `fail_at` on fail instead, as a rank reports an evaluator's exception.
class ReversingRemote final : public search::RemoteWorkers {
 public:
  ReversingRemote(const Structure& s, const search::Evaluator& proto, std::uint64_t fail_at)
      : s_(s), ev_(proto.clone()), fail_at_(fail_at) {}
  int threads() const override { return 1; }
  void serve(search::WorkQueue& queue) override {
    while (!queue.stopping() && queue.remaining() > 0) {
      search::WorkQueue::Chunk chunk = queue.take(7);
      if (chunk.items.empty()) {
        std::this_thread::sleep_for(std::chrono::microseconds(50));  // the window is full
        continue;
      }
      const double bound = std::min(chunk.bound, queue.incumbent());
      for (auto it = chunk.items.rbegin(); it != chunk.items.rend(); ++it) {
        if (it->position >= fail_at_) {
          queue.fail(it->position, std::make_exception_ptr(std::runtime_error("remote item failed")));
          continue;
        }
        search::Evaluation e;
        search::Row row = search::evaluate_row(s_, *ev_, it->config, queue.skip_singular(),
                                               queue.bounded() ? bound : INFINITY, kDefaultRankTol, e);
        queue.deliver(it->position, std::move(row), std::move(e));
      }
    }
  }

 private:
  const Structure& s_;
  std::unique_ptr<search::Evaluator> ev_;
  std::uint64_t fail_at_;
};
}  // namespace

// Remote workers that deliver out of order give the rows of one-by-one evaluation, the bounded
// method included; a remote failure ends the search after exactly the rows before it.
BOOST_AUTO_TEST_CASE(remote_workers_out_of_order_and_failing) {
  const Structure s(load_form("rect:2x4"), kParams);
  const auto traj = load_trajectory("lissajous:1");
  const auto ev = search::make_simulate_evaluator(s, *traj, simulation::Options{});
  ReversingRemote remote(s, *ev, UINT64_MAX);
  check_against_sequential(s, *ev, 1, "rect:2x4 with remote workers out of order", &remote);
  // Items from 100 on fail wherever they run (the remote workers take most, 7 at a time).
  const std::uint64_t fail_at = 100;
  ReversingRemote failing(s, *ev, fail_at);
  const FailingFrom local(ev->clone(), fail_at);
  search::Options o;
  o.method = search::Method::exhaustive;
  o.threads = 1;
  o.remote = &failing;
  std::vector<search::Row> rows;
  o.on_row = [&](const search::Row& r) { rows.push_back(r); };
  try {
    search::run_search(s, local, o);
    BOOST_ERROR("a failure was not reported");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(test::contains(e.what(), "item failed"), e.what());
  }
  BOOST_TEST(rows.size() == fail_at);
  for (std::size_t i = 0; i < rows.size(); ++i) BOOST_TEST(rows[i].bits == to_string(config_from_index(i, 8)));
}

// A resumed exhaustive-bound search starts from the resumed rows' best effort as its bound, so
// it appends exactly the rows of the uninterrupted search (stopped-at-bound where those were).
BOOST_AUTO_TEST_CASE(exhaustive_bound_resume_continues_with_the_resumed_bound) {
  const Structure s(load_form("rect:2x4"), kParams);
  const auto traj = load_trajectory("lissajous:1");
  const auto ev = search::make_simulate_evaluator(s, *traj, simulation::Options{});
  search::Options o;
  o.method = search::Method::exhaustive_bound;
  o.threads = 2;
  std::vector<search::Row> full;
  o.on_row = [&](const search::Row& r) { full.push_back(r); };
  const search::Result whole = search::run_search(s, *ev, o);
  const std::size_t kept = 100;
  BOOST_REQUIRE(full.size() == 256u);
  const long stopped = std::count_if(full.begin() + kept, full.end(),
                                     [](const search::Row& r) { return r.run.outcome == Outcome::stopped_at_bound; });
  BOOST_TEST(stopped > 0);  // the bound matters after the resumed rows
  search::Options again = o;
  again.resume_rows.assign(full.begin(), full.begin() + kept);
  std::vector<search::Row> appended;
  again.on_row = [&](const search::Row& r) { appended.push_back(r); };
  const search::Result resumed = search::run_search(s, *ev, again);
  BOOST_REQUIRE(appended.size() + kept == full.size());
  for (std::size_t i = 0; i < appended.size(); ++i) BOOST_TEST(canonical(appended[i]) == canonical(full[kept + i]));
  BOOST_TEST(resumed.best_config == whole.best_config);
  BOOST_TEST((resumed.best_effort == whole.best_effort));
}

namespace {
// Flies every configuration to its end whatever the bound, so that the engine rewrites every row
// against B_j from its effort curve.
class IgnoresTheBound final : public search::Evaluator {
 public:
  explicit IgnoresTheBound(std::unique_ptr<search::Evaluator> inner) : inner_(std::move(inner)) {}
  std::unique_ptr<search::Evaluator> clone() const override {
    return std::make_unique<IgnoresTheBound>(inner_->clone());
  }
  std::string signature() const override { return inner_->signature(); }
  search::Evaluation evaluate(const Config& k, double) override { return inner_->evaluate(k, INFINITY); }
  double surrogate(const Config& k) override { return inner_->surrogate(k); }

 private:
  std::unique_ptr<search::Evaluator> inner_;
};
}  // namespace

// A row rewritten as stopped at the bound says the simulated time where the effort passed B_j:
// along a task whose end is not on the control grid (1.0013 s at 200 Hz: 201 steps, the last
// 1.3 ms), one that passes it in the last period reached the task's end, not 201 x 5 ms.
BOOST_AUTO_TEST_CASE(a_row_rewritten_as_stopped_at_the_bound_says_the_time_it_reached) {
  const Structure s(load_form("rect:2x4"), kParams);
  const auto traj = load_trajectory("lissajous:1.0013");
  const auto ev = search::make_simulate_evaluator(s, *traj, simulation::Options{});
  const std::vector<search::Row> expected = sequential_rows(s, *ev, search::Method::exhaustive_bound);
  std::vector<search::Row> rows;
  run(s, IgnoresTheBound(ev->clone()), search::Method::exhaustive_bound, 2, &rows);
  BOOST_REQUIRE(rows.size() == expected.size());
  long at_the_end = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    BOOST_TEST(canonical(rows[i]) == canonical(expected[i]));
    BOOST_TEST(rows[i].run.time_reached_s <= traj->duration_s());
    at_the_end += rows[i].run.outcome == Outcome::stopped_at_bound && rows[i].run.time_reached_s == traj->duration_s();
  }
  BOOST_TEST(at_the_end > 0);  // the case this test is about occurs
}

// The engine keys resumed rows by configuration: a row whose bits are not a configuration of
// the form is refused, naming the row and the sizes.
BOOST_AUTO_TEST_CASE(a_resumed_row_whose_bits_do_not_fit_the_form_is_refused_naming_it) {
  const Structure s(load_form("rect:2x2"), kParams);
  search::Options o;
  o.method = search::Method::exhaustive;
  search::Row good, bad;
  good.bits = "0000";
  bad.bits = "00000";
  o.resume_rows = {good, bad};
  try {
    search::run_search(s, *wrench_set(s), o);
    BOOST_ERROR("a 5-bit row resumed on a 4-module form");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(test::contains(e.what(), "cannot resume: resumed row 2"), e.what());
  }
}

BOOST_AUTO_TEST_CASE(too_large_exhaustive_searches_are_refused_naming_the_limit) {
  const Structure line41(load_form("line:41"), kParams), line29(load_form("line:29"), kParams);
  auto refused = [](const Structure& s, search::Method m, const std::string& limit) {
    try {
      run(s, *wrench_set(s), m, 1);
    } catch (const std::invalid_argument& e) {
      BOOST_TEST(test::contains(e.what(), limit), e.what());
      return;
    }
    BOOST_ERROR("accepted " << s.size() << " modules");
  };
  refused(line41, search::Method::exhaustive, "limit 40 modules");
  refused(line29, search::Method::exhaustive_bound, "limit 28 modules");
}

// The command line refuses before it writes a results file or estimates the time: a refused
// search left a file holding only its stamp, after "about 1.9e12 days".
BOOST_AUTO_TEST_CASE(a_refused_search_writes_no_file_and_no_estimate) {
  const std::string file = test::scratch_path("refused.csv");
  std::remove(file.c_str());
  const auto r = test::run_cli("search --form rect:8x8 --method exhaustive --out " + file);
  BOOST_TEST(r.exit_code == 2, r.out);
  BOOST_TEST(test::contains(r.out, "limit 40 modules"), r.out);
  BOOST_TEST(!test::contains(r.out, "days"), r.out);
  BOOST_TEST(!std::ifstream(file).good());
}

// Resume streams the file: its rows are counted and skipped, never all held.
BOOST_AUTO_TEST_CASE(exhaustive_resume_streams_the_file_and_refuses_rows_out_of_order) {
  const Structure s(load_form("rect:3x4"), kParams);
  const auto ev = wrench_set(s);
  const std::string path = test::scratch_path("stream_resume.csv");
  search::Options o;
  o.method = search::Method::exhaustive;
  o.threads = 2;
  const auto stamp = search::make_stamp(s, *ev, o);
  std::vector<search::Row> full;
  {
    search::ResultsWriter w(path, stamp, false, true);
    search::Options first = o;
    first.on_row = [&](const search::Row& r) {
      w.write(r);
      full.push_back(r);
    };
    search::run_search(s, *ev, first);
  }
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  in.close();
  const std::size_t header = stamp.fields.size() + 2, kept = 1000;
  auto rewrite = [&](std::vector<std::string> keep) {
    std::ofstream out(path, std::ios::trunc);
    for (const auto& line : keep) out << line << '\n';
    out << lines[header + kept].substr(0, 7);  // half a row, as a kill leaves it
  };
  rewrite({lines.begin(), lines.begin() + header + kept});
  std::vector<search::Row> appended;
  search::Progress last;
  search::Result resumed;
  {
    search::ResultsWriter w(path, stamp, true, false);
    BOOST_TEST(w.resumed_rows() == static_cast<long>(kept));
    search::Options again = o;
    again.resume_from = [&w](const search::RowVisitor& visit) { w.for_each_row(visit); };
    again.on_row = [&](const search::Row& r) {
      w.write(r);
      appended.push_back(r);
    };
    again.on_progress = [&](const search::Progress& p) { last = p; };
    resumed = search::run_search(s, *ev, again);
  }
  BOOST_TEST(last.done == 4096);
  BOOST_TEST(last.resumed == static_cast<long>(kept));
  BOOST_TEST(resumed.configurations_simulated == 4096);
  BOOST_REQUIRE(appended.size() + kept == full.size());
  for (std::size_t i = 0; i < appended.size(); ++i) BOOST_TEST(canonical(appended[i]) == canonical(full[kept + i]));

  // Two rows swapped: not this search's order, refused before anything is evaluated.
  std::vector<std::string> swapped(lines.begin(), lines.begin() + header + kept);
  std::swap(swapped[header + 3], swapped[header + 4]);
  rewrite(swapped);
  search::ResultsWriter w(path, stamp, true, false);
  search::Options again = o;
  again.resume_from = [&w](const search::RowVisitor& visit) { w.for_each_row(visit); };
  long written = 0;
  again.on_row = [&](const search::Row&) { ++written; };
  try {
    search::run_search(s, *ev, again);
    BOOST_ERROR("rows out of order were resumed");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(test::contains(e.what(), "resumed row 4 is 000000000100"), e.what());
  }
  BOOST_TEST(written == 0);
  std::remove(path.c_str());
}

BOOST_FIXTURE_TEST_CASE(exact_variants_return_the_exhaustive_optimum, Fixture) {
  for (const search::Evaluator* ev : {sim.get(), wrenches.get()}) {
    const auto ex = run(rect, *ev, search::Method::exhaustive, 2);
    BOOST_REQUIRE(!ex.best_config.empty());
    BOOST_TEST(ex.configurations_simulated == 64);
    for (search::Method m : {search::Method::exhaustive_rank, search::Method::exhaustive_bound}) {
      const auto r = run(rect, *ev, m, 2);
      BOOST_TEST(r.best_config == ex.best_config, to_string(m));
      BOOST_TEST((r.best_effort == ex.best_effort), to_string(m));
      BOOST_TEST(r.control_steps <= ex.control_steps, to_string(m));
    }
    const auto ranked = run(rect, *ev, search::Method::exhaustive_rank, 1);
    BOOST_TEST(ranked.pruned_singular > 0);
    BOOST_TEST(ranked.pruned_singular + ranked.configurations_simulated == 64);
  }
}

BOOST_FIXTURE_TEST_CASE(subgroup_visits_its_count_and_never_beats_exhaustive, Fixture) {
  const Structure s(load_form(test::data_path("forms/rect-2x5.txt")), kParams);
  const auto traj2 = load_trajectory("lissajous:1");
  const auto ev = search::make_simulate_evaluator(s, *traj2, simulation::Options{});
  std::vector<search::Row> rows;
  const auto sg = run(s, *ev, search::Method::subgroup, 2, &rows);
  BOOST_TEST(sg.configurations_total.to_string() == "36");
  BOOST_TEST(sg.configurations_considered == static_cast<long>(rows.size()));
  BOOST_TEST(rows.size() <= 36u);
  BOOST_TEST(rows.size() >= 33u);  // 36 settings, a few repeat the current configuration
  // Documented order: the first subgroup (modules 0, 4, 5, 9) enumerated from k = 0, MSB first.
  BOOST_TEST(rows[0].bits == "0000000000");
  BOOST_TEST(rows[1].bits == "0000000001");
  BOOST_TEST(rows[2].bits == "0000010000");
  const auto ex = run(rect, *sim, search::Method::exhaustive, 2),
             sg_small = run(rect, *sim, search::Method::subgroup, 2);
  BOOST_TEST((sg_small.best_effort >= ex.best_effort));
}

BOOST_FIXTURE_TEST_CASE(rows_and_results_do_not_depend_on_thread_count, Fixture) {
  for (search::Method m : {search::Method::exhaustive_bound, search::Method::subgroup, search::Method::exhaustive}) {
    std::vector<search::Row> one, two;
    const auto r1 = run(rect, *sim, m, 1, &one), r2 = run(rect, *sim, m, 2, &two);
    BOOST_TEST(r1.best_config == r2.best_config);
    BOOST_TEST((r1.best_effort == r2.best_effort));
    BOOST_REQUIRE(one.size() == two.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      BOOST_TEST(one[i].bits == two[i].bits);
      BOOST_TEST((one[i].run.outcome == two[i].run.outcome));
      BOOST_TEST(one[i].run.reason == two[i].run.reason);
      BOOST_TEST((one[i].run.effort_n_s == two[i].run.effort_n_s ||
                  (std::isnan(one[i].run.effort_n_s) && std::isnan(two[i].run.effort_n_s))));
      BOOST_TEST(one[i].run.steps == two[i].run.steps);
    }
  }
}

BOOST_FIXTURE_TEST_CASE(resume_after_a_cut_gives_the_same_rows_and_result, Fixture) {
  const std::string path = test::scratch_path("resume_test.csv");
  search::Options o;
  o.method = search::Method::exhaustive_bound;
  o.threads = 2;
  const search::ResultsStamp stamp = search::make_stamp(rect, *sim, o);
  std::vector<search::Row> full;
  search::Result whole;
  {
    search::ResultsWriter w(path, stamp, false, true);
    search::Options first = o;
    first.on_row = [&](const search::Row& r) {
      w.write(r);
      full.push_back(r);
    };
    whole = search::run_search(rect, *sim, first);
  }
  // Simulate a kill: keep the stamp, the column line and 20 rows, plus half a row.
  const int header_lines = static_cast<int>(stamp.fields.size()) + 2;
  std::ifstream in(path);
  std::string text, line;
  for (int i = 0; i < header_lines + 20 && std::getline(in, line); ++i) text += line + "\n";
  std::getline(in, line);
  text += line.substr(0, line.size() / 2);
  in.close();
  std::ofstream(path, std::ios::trunc) << text;

  std::vector<search::Row> appended;
  search::Result resumed;
  {
    search::ResultsWriter w(path, stamp, true, false);
    BOOST_TEST(w.rows().size() == 20u);
    search::Options again = o;
    again.resume_rows = w.rows();
    again.on_row = [&](const search::Row& r) {
      w.write(r);
      appended.push_back(r);
    };
    resumed = search::run_search(rect, *sim, again);
  }
  BOOST_TEST(resumed.best_config == whole.best_config);
  BOOST_TEST((resumed.best_effort == whole.best_effort));
  BOOST_REQUIRE(appended.size() + 20 == full.size());
  for (std::size_t i = 0; i < appended.size(); ++i)
    BOOST_TEST(search::format_row(appended[i]).substr(0, 60) == search::format_row(full[20 + i]).substr(0, 60));
  // The file now reads back as exactly the rows of the uninterrupted search (wall time aside).
  search::ResultsWriter reread(path, stamp, true, false);
  const std::vector<search::Row> back = reread.rows();
  BOOST_TEST(reread.resumed_rows() == static_cast<long>(full.size()));
  BOOST_REQUIRE(back.size() == full.size());
  for (std::size_t i = 0; i < full.size(); ++i) {
    search::Row a = back[i], b = full[i];
    a.wall_time_s = b.wall_time_s = 0;
    BOOST_TEST(search::format_row(a) == search::format_row(b));
  }
  std::remove(path.c_str());
}

// The stamp identifies the experiment exactly: each change below changes a row, so resuming
// across it is refused, naming the field.
BOOST_FIXTURE_TEST_CASE(resume_refuses_another_experiment_naming_the_field, Fixture) {
  const std::string path = test::scratch_path("stamp_test.csv");
  search::Options o;
  o.method = search::Method::exhaustive;
  const auto stamp = search::make_stamp(rect, *sim, o);
  { search::ResultsWriter w(path, stamp, false, true); }
  const auto size = std::filesystem::file_size(path);
  auto refused_for = [&](const search::ResultsStamp& other, const std::string& field) {
    try {
      search::ResultsWriter w(path, other, true, false);
    } catch (const std::invalid_argument& e) {
      BOOST_TEST(test::contains(e.what(), "different " + field), e.what());
      return;
    }
    BOOST_ERROR("resume accepted a different " + field);
  };
  ModuleParams heavier;
  heavier.mass_kg *= 1.5;
  const Structure heavy(rect.form(), heavier);
  refused_for(search::make_stamp(heavy, *search::make_simulate_evaluator(heavy, *traj, simulation::Options{}), o),
              "module");
  simulation::Options gains;
  gains.gains.kp = 10.000000001;
  refused_for(search::make_stamp(rect, *search::make_simulate_evaluator(rect, *traj, gains), o), "task");
  simulation::Options divergence;
  divergence.max_position_error_m = 0.5;
  refused_for(search::make_stamp(rect, *search::make_simulate_evaluator(rect, *traj, divergence), o), "task");
  const auto hover_a = load_trajectory("hover:1"), hover_b = load_trajectory("hover:1.0000001");
  BOOST_TEST(search::make_simulate_evaluator(rect, *hover_a, {})->signature() !=
             search::make_simulate_evaluator(rect, *hover_b, {})->signature());
  search::Options ranked = o;
  ranked.rank_tol = 1e-8;
  refused_for(search::make_stamp(rect, *sim, ranked), "method");
  Form wide = rect.form();
  wide.spacing_m = 0.2;
  const Structure spaced(wide, kParams);
  refused_for(search::make_stamp(spaced, *search::make_simulate_evaluator(spaced, *traj, simulation::Options{}), o),
              "spacing_m");
  // A wrench set is identified by its content: moving a value within a row changes the stamp.
  std::vector<Vector6> ws = search::load_wrench_set(test::data_path("wrenches/lateral-and-yaw.csv"));
  std::vector<Vector6> moved = ws;
  std::swap(moved[1][0], moved[1][1]);  // (0.15, 0) -> (0, 0.15): same sum
  BOOST_TEST(search::make_wrench_set_evaluator(rect, ws, allocation::Backend::active_set, "a")->signature() !=
             search::make_wrench_set_evaluator(rect, moved, allocation::Backend::active_set, "a")->signature());
  BOOST_TEST(std::filesystem::file_size(path) == size);  // refused files are left untouched
  BOOST_CHECK_THROW(search::ResultsWriter(path, stamp, false, false), std::invalid_argument);
  std::remove(path.c_str());
}

BOOST_FIXTURE_TEST_CASE(a_second_writer_of_the_same_file_is_refused, Fixture) {
  const std::string path = test::scratch_path("lock_test.csv");
  search::Options o;
  const auto stamp = search::make_stamp(rect, *sim, o);
  search::ResultsWriter first(path, stamp, false, true);
  try {
    search::ResultsWriter second(path, stamp, true, false);
    BOOST_ERROR("a second writer was accepted");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(test::contains(e.what(), "is being written by another writer in this process"), e.what());
  }
  std::remove(path.c_str());
}

// An allocation failure is filed as such, with its reason, and a failed row has no effort.
BOOST_FIXTURE_TEST_CASE(failed_rows_carry_outcome_and_reason, Fixture) {
  std::vector<search::Row> rows;
  search::Options o;
  o.method = search::Method::exhaustive;
  o.on_row = [&](const search::Row& r) { rows.push_back(r); };
  search::run_search(rect, *sim, o);
  const search::Row& parallel = rows.front();  // 000000: no Fx, and lissajous needs it at t = 0
  BOOST_TEST(parallel.bits == "000000");
  BOOST_TEST(to_string(parallel.run.outcome) == "infeasible");
  BOOST_TEST(test::contains(parallel.run.reason, "allocation infeasible at t = 0"), parallel.run.reason);
  BOOST_TEST(std::isnan(parallel.run.effort_n_s));
  const std::string line = search::format_row(parallel);
  BOOST_TEST(test::contains(line, ",infeasible,"), line);
  BOOST_TEST(search::parse_row(line).run.reason == parallel.run.reason);
  BOOST_CHECK_THROW(search::parse_row("000000,5,completed,,,0,0,0"), std::invalid_argument);  // no effort
  BOOST_CHECK_THROW(search::parse_row("000000,5,infeasible,x,0x1,0,0,0"), std::invalid_argument);
  BOOST_CHECK_THROW(search::parse_row("000000,5,completed,,inf,0,0,0"), std::invalid_argument);
}

BOOST_FIXTURE_TEST_CASE(a_failing_worker_ends_the_search_with_its_error_after_the_rows_before_it, Fixture) {
  for (const bool streams : {false, true})
    for (int threads : {1, 2}) {
      const FailingFrom failing(sim->clone(), config_index(parse_config("001010", 6)), streams);
      std::vector<search::Row> rows;
      search::Options o;
      o.method = search::Method::exhaustive;
      o.threads = threads;
      o.on_row = [&](const search::Row& r) { rows.push_back(r); };
      BOOST_CHECK_EXCEPTION(search::run_search(rect, failing, o), std::runtime_error,
                            [](const std::runtime_error& e) { return test::contains(e.what(), "001010"); });
      BOOST_TEST(rows.size() == 10u);  // 000000 ... 001001, in order
      for (std::size_t i = 0; i < rows.size(); ++i) BOOST_TEST(rows[i].bits == to_string(config_from_index(i, 6)));
    }
  // A failing consumer (a write error on --out) ends the search the same way.
  search::Options o;
  o.method = search::Method::exhaustive;
  o.threads = 2;
  int written = 0;
  o.on_row = [&](const search::Row&) {
    if (++written == 5) throw IoError("disk full");
  };
  BOOST_CHECK_THROW(search::run_search(rect, *sim, o), IoError);
}

BOOST_AUTO_TEST_CASE(bad_input_fails_clearly) {
  const std::string empty = test::scratch_path("empty_wrenches.csv");
  std::ofstream(empty) << "fx,fy,fz,mx,my,mz\n";
  BOOST_CHECK_THROW(search::load_wrench_set(empty), std::invalid_argument);
  std::ofstream(empty) << "1,2,3\n";
  BOOST_CHECK_THROW(search::load_wrench_set(empty), std::invalid_argument);
  std::ofstream(empty) << "1,2,3,4,5,nan\n";
  BOOST_CHECK_THROW(search::load_wrench_set(empty), std::invalid_argument);
  BOOST_CHECK_THROW(search::parse_method("random"), std::invalid_argument);
  const auto r = test::run_cli("search --form rect:2x3 --method random");
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(test::contains(r.out, "unknown search method"));
  const auto e = test::run_cli("search --form rect:2x3 --wrenches " + empty);
  BOOST_TEST(e.exit_code == 2);
  std::remove(empty.c_str());
}

namespace {
// The surrogate the slow way, the oracle of the batched static_cost: each wrench solved by the
// allocator on its own, in order (its warm start from the wrench before), Σ dt · ½ ‖F‖.
double surrogate_wrench_by_wrench(const Structure& s, const Config& k, const std::vector<Vector6>& ws, double dt) {
  const auto alloc =
      allocation::make_allocator(allocation::Backend::active_set, allocation::ForceLimits::from(s.params()),
                                 allocation::Options{}, {&s, s.params().dock});
  alloc->set_matrix(allocation_matrix(s, k));
  double cost = 0;
  allocation::Result r;
  for (const Vector6& w : ws) {
    alloc->solve(w, r);
    if (r.status != Outcome::completed) return INFINITY;
    double sum = 0;
    for (Eigen::Index i = 0; i < r.forces.size(); ++i) sum += r.forces[i] * r.forces[i];
    cost += dt * 0.5 * std::sqrt(sum);
  }
  return cost;
}

// The feed-forward wrenches the simulate evaluator's surrogate sums: 64 points of the task.
std::vector<Vector6> feed_forward_64(const Structure& s, const Trajectory& t) {
  const simulation::Options o;
  std::vector<Vector6> ws;
  for (int j = 0; j < 64; ++j) {
    const TrajectoryPoint ref = t.sample(t.duration_s() * j / 64);
    ws.push_back(desired_wrench(s, o.gains, {ref.position, ref.velocity, ref.attitude, ref.angular_velocity}, ref));
  }
  return ws;
}
}  // namespace

// The batched surrogate (static_cost: every wrench through the fast path at once, the exact
// solver for the parts that leave the box) equals the wrench-by-wrench solve on every
// configuration of every 5-cell form and of some 7-cell ones, along trajectories that do and
// do not saturate rotors and over wrench sets that some configurations cannot lift: relative
// 1e-12, and +inf exactly where the oracle is.
BOOST_AUTO_TEST_CASE(batched_surrogate_matches_wrench_by_wrench_solves) {
  std::vector<Form> forms;
  for_each_fixed_polyomino(5, std::nullopt, [&](const std::vector<Cell>& cells) { forms.push_back({"", cells, {}}); });
  int seven = 0;
  for_each_fixed_polyomino(7, std::nullopt, [&](const std::vector<Cell>& cells) {
    if (seven++ % 97 == 0) forms.push_back({"", cells, {}});
  });
  const std::vector<Vector6> lateral = search::load_wrench_set(test::data_path("wrenches/lateral-and-yaw.csv"));
  const std::vector<Vector6> climb = search::load_wrench_set(test::data_path("wrenches/climb-and-turn.csv"));
  const auto paper = load_trajectory("lissajous-paper");
  const auto dash = load_trajectory(test::data_path("trajectories/waypoints-zigzag-fast.json"));
  long finite = 0, infinite = 0;
  double worst = 0;
  for (const Form& form : forms) {
    const Structure s(form, kParams);
    const auto wrench_sets = {std::pair{&lateral, "lateral-and-yaw"}, std::pair{&climb, "climb-and-turn"}};
    struct Case {
      std::unique_ptr<search::Evaluator> evaluator;
      std::vector<Vector6> wrenches;  // in the evaluator's order
      double dt;
    };
    std::vector<Case> cases;
    for (const Trajectory* t : {paper.get(), dash.get()})
      cases.push_back({search::make_simulate_evaluator(s, *t, simulation::Options{}), feed_forward_64(s, *t),
                       t->duration_s() / 64});
    for (const auto& [ws, name] : wrench_sets) {
      std::vector<Vector6> sorted = *ws;  // the evaluator's canonical order
      std::stable_sort(sorted.begin(), sorted.end(), [](const Vector6& a, const Vector6& b) {
        return std::lexicographical_compare(a.data(), a.data() + 6, b.data(), b.data() + 6);
      });
      cases.push_back({search::make_wrench_set_evaluator(s, *ws, allocation::Backend::active_set, name), sorted, 1.0});
    }
    for (Case& c : cases)
      for (std::uint64_t i = 0; i < (std::uint64_t{1} << s.size()); ++i) {
        const Config k = config_from_index(i, s.size());
        const double expected = surrogate_wrench_by_wrench(s, k, c.wrenches, c.dt);
        const double got = c.evaluator->surrogate(k);
        if (std::isinf(expected)) {
          ++infinite;
          BOOST_TEST(std::isinf(got), form_signature(form) << " " << to_string(k));
          continue;
        }
        ++finite;
        BOOST_REQUIRE_MESSAGE(std::isfinite(got), form_signature(form) << " " << to_string(k));
        worst = std::max(worst, std::abs(got - expected) / expected);
      }
  }
  BOOST_TEST(worst <= 1e-12);
  BOOST_TEST(finite > 1000);  // both kinds occur, so both are compared
  BOOST_TEST(infinite > 1000);
  BOOST_TEST_MESSAGE("largest relative difference " << worst << " over " << finite << " finite surrogates");
}
