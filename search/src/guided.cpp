// Guided search (docs/architecture.md, Decisions): a start screened by the static surrogate,
// then best-improvement local search over single and mirror-pair flips, each round one Engine
// batch. Every batch is a function of the rows before it and of the surrogate (deterministic),
// so the rows do not depend on the thread count and a resumed search replays exactly.
#include "strategies.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>

namespace modopt::search {
namespace {

constexpr int kScreenAllModules = 16;    // up to here the surrogate screens all 2^n
constexpr int kSampleCount = 4096;       // beyond: a seeded sample, then surrogate descent
constexpr int kBudgetPerModule = 6;      // simulations per module for start and local search
constexpr double kMirrorTol = 1e-9;      // relative, on module positions
constexpr double kInf = std::numeric_limits<double>::infinity();

// splitmix64: a fixed, portable stream for the sample (std:: distributions are not portable).
std::uint64_t splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Pairs (i, j) whose positions are mirror images about S's x or y axis, or about S itself:
// symmetric forms favour configurations that flip both together.
std::vector<std::pair<int, int>> mirror_pairs(const Structure& s) {
  const auto& r = s.positions();
  double scale = 0;
  for (const auto& p : r) scale = std::max(scale, p.head<2>().norm());
  const double tol = kMirrorTol * std::max(scale, 1.0);
  std::set<std::pair<int, int>> pairs;
  for (int i = 0; i < s.size(); ++i)
    for (int j = i + 1; j < s.size(); ++j) {
      const double x = r[i].x(), y = r[i].y(), u = r[j].x(), v = r[j].y();
      const bool about_x = std::abs(u - x) < tol && std::abs(v + y) < tol;
      const bool about_y = std::abs(u + x) < tol && std::abs(v - y) < tol;
      const bool about_s = std::abs(u + x) < tol && std::abs(v + y) < tol;
      if (about_x || about_y || about_s) pairs.insert({i, j});
    }
  return {pairs.begin(), pairs.end()};
}

class Guided {
 public:
  Guided(const Structure& s, Engine& engine, bool skip_singular)
      : s_(s), engine_(engine), skip_singular_(skip_singular), n_(s.size()), pairs_(mirror_pairs(s)),
        budget_(static_cast<long>(kBudgetPerModule) * n_) {}

  void run() {
    engine_.set_total(budget_);
    const std::vector<Config> ranked = screen();
    // The start: the best-ranked half-n configurations the surrogate finds feasible.
    std::vector<Config> start;
    for (const Config& k : ranked)
      if (static_cast<int>(start.size()) < (n_ + 1) / 2 && surrogate(k) < kInf) start.push_back(k);
    simulate(start);
    local_search();
    // Nothing completed: go down the surrogate ranking (the whole space for n ≤ 16) until a
    // configuration completes, so guided never answers "none" where exhaustive finds one.
    // The configuration found that way then gets a local search of its own.
    if (best_.empty()) {
      for (std::size_t next = 0; best_.empty() && next < ranked.size();) {
        std::vector<Config> batch;
        for (; next < ranked.size() && static_cast<int>(batch.size()) < 2 * n_; ++next)
          if (!rows_.count(modopt::to_string(ranked[next]))) batch.push_back(ranked[next]);
        simulate(batch, false);
      }
      budget_ = simulated_ + static_cast<long>(kBudgetPerModule) * n_;
      local_search();
    }
    engine_.result().configurations_total = std::to_string(budget_);
  }

 private:
  double surrogate(const Config& k) {
    const std::string bits = modopt::to_string(k);
    auto it = surrogate_.find(bits);
    if (it == surrogate_.end()) it = surrogate_.emplace(bits, engine_.evaluator().surrogate(k)).first;
    return it->second;
  }

  // Lower surrogate first, ties to the lowest bit string.
  void order(std::vector<Config>& ks) {
    std::vector<std::pair<std::pair<double, std::string>, Config>> keyed;
    for (auto& k : ks) keyed.push_back({{surrogate(k), modopt::to_string(k)}, std::move(k)});
    std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    ks.clear();
    for (auto& e : keyed) ks.push_back(std::move(e.second));
  }

  // Candidates ranked by the surrogate: all 2^n, or a seeded sample with its surrogate descent.
  std::vector<Config> screen() {
    std::vector<Config> out;
    if (n_ <= kScreenAllModules) {
      for (std::uint64_t i = 0; i < (std::uint64_t{1} << n_); ++i) out.push_back(config_from_index(i, n_));
    } else {
      std::set<Config> sample{Config(n_, 0), Config(n_, 1)};
      std::uint64_t state = 0x6D6F646F7074ULL;  // fixed seed: "modopt"
      while (static_cast<int>(sample.size()) < kSampleCount) {
        Config k(n_);
        for (int i = 0; i < n_; i += 64) {
          const std::uint64_t word = splitmix(state);
          for (int b = 0; b < 64 && i + b < n_; ++b) k[i + b] = (word >> b) & 1U;
        }
        sample.insert(k);
      }
      out.assign(sample.begin(), sample.end());
      order(out);
      for (Config k = out.front();;) {  // single-flip descent on the surrogate
        Config best = k;
        for (int i = 0; i < n_; ++i) {
          Config c = k;
          c[i] ^= 1U;
          if (std::make_pair(surrogate(c), modopt::to_string(c)) < std::make_pair(surrogate(best), modopt::to_string(best)))
            best = c;
        }
        if (best == k) break;
        out.push_back(k = best);
      }
    }
    order(out);
    return out;
  }

  // Simulates the configurations not yet seen (in the given order), within the budget unless
  // capped is false; returns how many were new.
  int simulate(const std::vector<Config>& ks, bool capped = true) {
    std::vector<Config> batch;
    std::set<std::string> queued;
    for (const Config& k : ks) {
      const std::string bits = modopt::to_string(k);
      if (rows_.count(bits) || !queued.insert(bits).second) continue;
      if (capped && simulated_ + static_cast<long>(batch.size()) >= budget_) break;
      batch.push_back(k);
    }
    if (batch.empty()) return 0;
    const std::vector<Row> rows = engine_.run(batch, skip_singular_);
    for (std::size_t j = 0; j < rows.size(); ++j) {
      const Row& row = rows[j];
      if (row.outcome != Outcome::pruned_singular) ++simulated_;
      rows_[row.bits] = row;
      if (row.completed() && better(row.effort_n_s, row.bits, best_effort_, best_)) {
        best_effort_ = row.effort_n_s, best_ = row.bits, best_config_ = batch[j];
      }
      // Without a completing run, the one that flew longest leads (ties: surrogate, bits).
      if (best_.empty() && furthest(row, batch[j])) furthest_ = batch[j];
    }
    return static_cast<int>(batch.size());
  }

  bool furthest(const Row& row, const Config& k) {
    if (furthest_.empty()) return true;
    const Row& lead = rows_.at(modopt::to_string(furthest_));
    if (row.time_reached_s != lead.time_reached_s) return row.time_reached_s > lead.time_reached_s;
    return std::make_pair(surrogate(k), row.bits) < std::make_pair(surrogate(furthest_), lead.bits);
  }

  // Best improvement over the flips of the incumbent (the best completing configuration, else
  // the one that flew longest) until a round moves nothing or the budget is spent.
  void local_search() {
    for (;;) {
      const Config centre = best_.empty() ? furthest_ : best_config_;
      if (centre.empty() || simulated_ >= budget_) return;
      std::vector<Config> moves;
      for (int i = 0; i < n_; ++i) {
        Config c = centre;
        c[i] ^= 1U;
        moves.push_back(c);
      }
      for (const auto& [i, j] : pairs_) {
        Config c = centre;
        c[i] ^= 1U, c[j] ^= 1U;
        moves.push_back(c);
      }
      order(moves);
      if (simulate(moves) == 0) return;
      if ((best_.empty() ? furthest_ : best_config_) == centre) return;
    }
  }

  const Structure& s_;
  Engine& engine_;
  const bool skip_singular_;
  const int n_;
  const std::vector<std::pair<int, int>> pairs_;
  long budget_, simulated_ = 0;
  std::map<std::string, double> surrogate_;
  std::map<std::string, Row> rows_;
  std::string best_;
  double best_effort_ = kInf;
  Config best_config_, furthest_;
};

}  // namespace

void guided_search(const Structure& s, Engine& engine, bool skip_singular) { Guided(s, engine, skip_singular).run(); }

}  // namespace modopt::search
