#include "engine.hpp"

#include "modopt/rank.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

namespace modopt::search {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Minimum over a prefix of indices, with point updates that only lower values (Fenwick tree):
// O(log m) per bound lookup instead of a scan, which matters for 2^20-configuration batches.
class PrefixMin {
 public:
  explicit PrefixMin(std::size_t m) : tree_(m + 1, kInf) {}
  void lower(std::size_t index, double value) {
    for (std::size_t i = index + 1; i < tree_.size(); i += i & (~i + 1)) tree_[i] = std::min(tree_[i], value);
  }
  // Minimum over indices [0, count).
  double before(std::size_t count) const {
    double best = kInf;
    for (std::size_t i = count; i > 0; i -= i & (~i + 1)) best = std::min(best, tree_[i]);
    return best;
  }

 private:
  std::vector<double> tree_;
};

// A run that got past B_j (possible when it ran with a weaker bound) is recorded as stopped
// where its running effort first exceeded B_j.
void canonicalise(Row& row, const Evaluation& e, double bj) {
  if (!(bj < kInf) || row.outcome == Outcome::pruned_singular) return;
  const auto it = std::find_if(e.curve.begin(), e.curve.end(), [&](double v) { return v > bj; });
  if (it == e.curve.end()) return;  // never exceeded B_j: the run's own outcome stands
  const long steps = static_cast<long>(it - e.curve.begin()) + 1;
  row.outcome = Outcome::stopped_at_bound;
  row.reason = "effort exceeded the bound";
  row.effort_n_s = std::numeric_limits<double>::quiet_NaN();
  row.steps = steps;
  row.time_reached_s = steps * e.step;
}

// Joins the workers on every exit path, telling them to stop first.
struct PoolGuard {
  std::atomic<bool>& stop;
  std::vector<std::thread>& pool;
  ~PoolGuard() {
    stop = true;
    for (auto& t : pool)
      if (t.joinable()) t.join();
  }
};

}  // namespace

bool better(double e, const std::string& bits, double best_e, const std::string& best_bits) {
  return e < best_e || (e == best_e && (best_bits.empty() || bits < best_bits));
}

Engine::Engine(const Structure& s, const Evaluator& proto, const Options& o)
    : s_(s), o_(o), start_(Clock::now()), best_effort_(kInf) {
  for (int t = 0; t < std::max(1, o.threads); ++t) evaluators_.push_back(proto.clone());
  for (const auto& r : o.resume_rows) known_[r.bits] = r;
}

Row Engine::evaluate(Evaluator& ev, const Config& k, const std::string& bits, bool skip_singular, double bound,
                     Evaluation& eval) const {
  const auto t0 = Clock::now();
  Row row;
  row.bits = bits;
  row.rank = structure_rank(allocation_matrix(s_, k), o_.rank_tol);
  if (skip_singular && row.rank < 6) {
    row.outcome = Outcome::pruned_singular;
    row.reason = "rank " + std::to_string(row.rank) + " < 6";
  } else {
    eval = ev.evaluate(k, bound);
    static_cast<RunSummary&>(row) = eval;
    if (!row.completed()) row.effort_n_s = std::numeric_limits<double>::quiet_NaN();
  }
  row.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return row;
}

std::vector<Row> Engine::run(const std::vector<Config>& batch, bool skip_singular, bool bounded) {
  const std::size_t m = batch.size();
  std::vector<Row> rows(m);
  std::vector<Evaluation> evals(m);
  std::vector<char> ready(m, 0), fresh(m, 0);
  std::vector<std::string> bits(m);
  for (std::size_t j = 0; j < m; ++j) bits[j] = modopt::to_string(batch[j]);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  // The first failing item: items before it are still finished and emitted, none after it start.
  std::atomic<std::size_t> failed_at{m};
  std::exception_ptr failure;
  std::mutex mu;
  std::condition_variable cv;
  // Complete efforts by batch index; a run's bound is the best among the items before it that
  // have finished, which is never below B_j.
  PrefixMin finished(m);

  auto worker = [&](Evaluator& ev) {
    std::size_t j = 0;
    try {
      for (;;) {
        j = next.fetch_add(1);
        if (j >= failed_at || stop) return;
        Row row;
        bool have = false;
        double bound = kInf;
        {
          std::lock_guard<std::mutex> lock(mu);
          if (auto it = known_.find(bits[j]); it != known_.end()) row = it->second, have = true;
          if (bounded) bound = finished.before(j);
        }
        if (!have) row = evaluate(ev, batch[j], bits[j], skip_singular, bound, evals[j]);
        std::lock_guard<std::mutex> lock(mu);
        if (row.completed()) finished.lower(j, row.effort_n_s);
        rows[j] = std::move(row);
        fresh[j] = !have;
        ready[j] = 1;
        cv.notify_all();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (j < failed_at) failed_at = j, failure = std::current_exception();
      cv.notify_all();
    }
  };

  std::vector<std::thread> pool;
  PoolGuard guard{stop, pool};
  for (std::size_t t = 0; t < evaluators_.size(); ++t) pool.emplace_back(worker, std::ref(*evaluators_[t]));

  // Emit in order, canonicalising against B_j.
  double bj = kInf;
  for (std::size_t j = 0; j < m; ++j) {
    {
      std::unique_lock<std::mutex> lock(mu);
      cv.wait(lock, [&] { return ready[j] != 0 || j >= failed_at; });
      if (!ready[j]) std::rethrow_exception(failure);
    }
    Row& row = rows[j];
    if (fresh[j] && bounded) canonicalise(row, evals[j], bj);
    if (row.completed()) bj = std::min(bj, row.effort_n_s);
    account(row);
    if (fresh[j]) {
      {
        std::lock_guard<std::mutex> lock(mu);
        known_[row.bits] = row;
      }
      if (o_.on_row) o_.on_row(row);
    }
    evals[j] = Evaluation{};  // free the curve
  }
  return rows;
}

void Engine::account(const Row& row) {
  ++done_;
  if (counted_.insert(row.bits).second) {
    ++result_.configurations_considered;
    if (row.outcome == Outcome::pruned_singular) ++result_.pruned_singular;
    else ++result_.configurations_simulated;
    if (row.outcome == Outcome::stopped_at_bound) ++result_.pruned_bound;
    result_.control_steps += row.steps;
    if (row.completed() && better(row.effort_n_s, row.bits, best_effort_, result_.best_config)) {
      best_effort_ = row.effort_n_s;
      result_.best_config = row.bits;
      result_.best_effort = row.effort_n_s;
    }
  }
  if (o_.on_progress) {
    o_.on_progress({done_, total_, result_.best_config.empty() ? kInf : best_effort_, result_.best_config,
                    std::chrono::duration<double>(Clock::now() - start_).count()});
  }
}

}  // namespace modopt::search
