#include "modopt/search/search.hpp"

#include "modopt/rank.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <stdexcept>
#include <thread>

namespace modopt::search {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Minimum over a prefix of indices, with point updates that only lower values (Fenwick tree):
// O(log m) per bound lookup instead of a scan, which matters for 2^20-configuration batches.
class PrefixMin {
 public:
  explicit PrefixMin(std::size_t m) : tree_(m + 1, std::numeric_limits<double>::infinity()) {}
  void lower(std::size_t index, double value) {
    for (std::size_t i = index + 1; i < tree_.size(); i += i & (~i + 1)) tree_[i] = std::min(tree_[i], value);
  }
  // Minimum over indices [0, count).
  double before(std::size_t count) const {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = count; i > 0; i -= i & (~i + 1)) best = std::min(best, tree_[i]);
    return best;
  }

 private:
  std::vector<double> tree_;
};

bool better(double e, const std::string& bits, double best_e, const std::string& best_bits) {
  return e < best_e || (e == best_e && (best_bits.empty() || bits < best_bits));
}

// Evaluates a batch of configurations in order on several threads and emits canonical rows in
// order. With `bounded`, item j is pruned against B_j, the best complete effort among items
// before it; runs use any smaller-or-equal bound known at the time and are canonicalised from
// their effort curve, so the rows do not depend on timing.
class Engine {
 public:
  Engine(const Structure& s, const Evaluator& proto, const Options& o) : s_(s), o_(o), start_(Clock::now()) {
    const int threads = std::max(1, o.threads);
    for (int t = 0; t < threads; ++t) evaluators_.push_back(proto.clone());
    for (const auto& r : o.resume_rows) known_[r.bits] = r;
  }

  const Result& result() const { return result_; }
  Result& result() { return result_; }
  void set_total(long total) { total_ = total; }

  // Returns the rows of `batch` (in order); rows already known are reused.
  std::vector<Row> run(const std::vector<Config>& batch, bool skip_singular, bool bounded) {
    const std::size_t m = batch.size();
    std::vector<Row> rows(m);
    std::vector<Evaluation> evals(m);
    std::vector<char> ready(m, 0), fresh(m, 0);
    std::vector<std::string> bits(m);
    for (std::size_t j = 0; j < m; ++j) bits[j] = modopt::to_string(batch[j]);
    std::atomic<std::size_t> next{0};
    std::mutex mu;
    std::condition_variable cv;
    // Complete efforts by batch index; a run's bound is the best among the items before it that
    // have finished, which is never below B_j.
    PrefixMin finished(m);

    auto worker = [&](Evaluator& ev) {
      for (;;) {
        const std::size_t j = next.fetch_add(1);
        if (j >= m) return;
        Row row;
        bool have = false;
        {
          std::lock_guard<std::mutex> lock(mu);
          if (auto it = known_.find(bits[j]); it != known_.end()) row = it->second, have = true;
        }
        if (!have) {
          const auto t0 = Clock::now();
          row.bits = bits[j];
          row.rank = structure_rank(allocation_matrix(s_, batch[j]), o_.rank_tol);
          if (skip_singular && row.rank < 6) {
            row.status = RowStatus::pruned_singular;
            row.effort = kInf;
          } else {
            double bound = kInf;
            if (bounded) {
              std::lock_guard<std::mutex> lock(mu);
              bound = finished.before(j);
            }
            evals[j] = ev.evaluate(batch[j], bound);
            row.status = evals[j].status;
            row.effort = evals[j].effort;
            row.time_reached_s = evals[j].time_reached_s;
            row.steps = evals[j].steps;

          }
          row.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
        }
        std::lock_guard<std::mutex> lock(mu);
        if (row.status == RowStatus::evaluated) finished.lower(j, row.effort);
        rows[j] = row;
        fresh[j] = !have;
        ready[j] = 1;
        cv.notify_all();
      }
    };

    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < evaluators_.size(); ++t) pool.emplace_back(worker, std::ref(*evaluators_[t]));
    std::thread main_worker(worker, std::ref(*evaluators_[0]));

    // Emit in order, canonicalising against B_j.
    double bj = kInf;
    for (std::size_t j = 0; j < m; ++j) {
      {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait(lock, [&] { return ready[j] != 0; });
      }
      Row& row = rows[j];
      if (fresh[j] && bounded) canonicalise(row, evals[j], bj);
      if (row.status == RowStatus::evaluated) bj = std::min(bj, row.effort);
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
    main_worker.join();
    for (auto& t : pool) t.join();
    return rows;
  }

 private:
  // A run that got past B_j (possible when it ran with a weaker bound) is recorded as pruned
  // where its running effort first exceeded B_j.
  static void canonicalise(Row& row, const Evaluation& e, double bj) {
    if (!(bj < kInf) || row.status == RowStatus::pruned_singular) return;
    const auto it = std::find_if(e.curve.begin(), e.curve.end(), [&](double v) { return v > bj; });
    if (it == e.curve.end()) return;  // never exceeded B_j: the run's own outcome stands
    const long steps = static_cast<long>(it - e.curve.begin()) + 1;
    row.status = RowStatus::pruned_bound;
    row.effort = *it;
    row.steps = steps;
    row.time_reached_s = steps * e.step;
  }

  void account(const Row& row) {
    ++done_;
    if (counted_.insert(row.bits).second) count(row);
    if (o_.on_progress) {
      Progress p{done_, total_, result_.best_config.empty() ? kInf : best_effort_, result_.best_config,
                 std::chrono::duration<double>(Clock::now() - start_).count()};
      o_.on_progress(p);
    }
  }

  void count(const Row& row) {
    ++result_.configurations_considered;
    if (row.status == RowStatus::pruned_singular) ++result_.pruned_singular;
    else ++result_.configurations_simulated;
    if (row.status == RowStatus::pruned_bound) ++result_.pruned_bound;
    result_.control_steps += row.steps;
    if (row.status == RowStatus::evaluated && better(row.effort, row.bits, best_effort_, result_.best_config)) {
      best_effort_ = row.effort;
      result_.best_config = row.bits;
      result_.best_effort = row.effort;
    }
  }

  const Structure& s_;
  const Options& o_;
  Clock::time_point start_;
  std::vector<std::unique_ptr<Evaluator>> evaluators_;
  std::map<std::string, Row> known_;
  std::set<std::string> counted_;  // distinct configurations already in the result
  Result result_;
  double best_effort_ = kInf;
  long done_ = 0, total_ = 0;
};

std::vector<Config> all_configs(int n) {
  if (n > 24) throw std::invalid_argument("exhaustive search over " + std::to_string(n) +
                                          " modules (2^" + std::to_string(n) + " configurations) is refused; use subgroup");
  std::vector<Config> out;
  for (std::uint64_t i = 0; i < (std::uint64_t{1} << n); ++i) out.push_back(config_from_index(i, n));
  return out;
}

void subgroup_search(const Structure& s, const Subgroups& groups, Engine& engine, bool skip_singular) {
  engine.set_total(static_cast<long>(subgroup_count(groups).exact));
  Config k(s.size(), 0);
  for (const auto& g : groups) {
    std::vector<Config> batch;
    for (std::uint64_t setting = 0; setting < (std::uint64_t{1} << g.size()); ++setting) {
      Config c = k;
      for (std::size_t b = 0; b < g.size(); ++b) c[g[b]] = (setting >> (g.size() - 1 - b)) & 1U;
      batch.push_back(c);
    }
    const std::vector<Row> rows = engine.run(batch, skip_singular, false);
    double best = kInf;
    std::string best_bits;
    for (std::size_t j = 0; j < rows.size(); ++j)
      if (rows[j].status == RowStatus::evaluated && better(rows[j].effort, rows[j].bits, best, best_bits))
        best = rows[j].effort, best_bits = rows[j].bits, k = batch[j];
  }
}

}  // namespace

std::vector<std::string> method_names() {
  return {"exhaustive", "exhaustive-rank", "exhaustive-bound", "subgroup", "subgroup-rank"};
}

void Options::validate() const {
  const auto names = method_names();
  if (std::find(names.begin(), names.end(), method) == names.end())
    throw std::invalid_argument("unknown search method '" + method + "' (known: " + join_names(names) + ")");
  if (threads < 1 || threads > 1024) throw std::invalid_argument("--threads must be between 1 and 1024");
  if (!(rank_tol > 0 && rank_tol < 1)) throw std::invalid_argument("rank tolerance must lie in (0, 1)");
}

Result run_search(const Structure& s, const Evaluator& prototype, const Options& o) {
  o.validate();
  const auto start = Clock::now();
  Engine engine(s, prototype, o);
  const int n = s.size();
  if (o.method == "subgroup" || o.method == "subgroup-rank") {
    const Subgroups groups = create_subgroups(s.form());
    subgroup_search(s, groups, engine, o.method == "subgroup-rank");
    engine.result().configurations_total = subgroup_count(groups).to_string();
  } else {
    std::vector<Config> batch = all_configs(n);
    engine.set_total(static_cast<long>(batch.size()));
    const bool bounded = o.method == "exhaustive-bound";
    if (bounded) {
      // Order by the surrogate (ties: lowest bits), computed once per configuration.
      auto ev = prototype.clone();
      std::vector<std::pair<double, std::uint64_t>> keys;
      for (std::uint64_t i = 0; i < batch.size(); ++i) keys.emplace_back(ev->surrogate(batch[i]), i);
      std::sort(keys.begin(), keys.end());
      std::vector<Config> ordered;
      for (const auto& key : keys) ordered.push_back(batch[key.second]);
      batch.swap(ordered);
    }
    engine.run(batch, o.method == "exhaustive-rank", bounded);
    engine.result().configurations_total = exhaustive_count(n).to_string();
  }
  Result r = engine.result();
  r.method = o.method;
  r.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

}  // namespace modopt::search
