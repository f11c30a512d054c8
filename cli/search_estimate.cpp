#include "search_estimate.hpp"

#include "modopt/search/evaluate_row.hpp"
#include "modopt/subgroups.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace modopt::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kSamples = 64;  // two fills of 32 lanes, so the stream's drain at the end weighs little
constexpr double kMaxCalibrationSeconds = 0.5;
constexpr double kCostSpread = 100;  // a full flight against a failure at the first step

// The configurations a method evaluates at most (guided: its budget, as it reports).
double configurations_of(const Structure& s, const search::Options& o) {
  switch (o.method) {
    case search::Method::subgroup:
    case search::Method::subgroup_rank: {
      // Less the starting configuration of each subgroup after the first, considered before.
      const Subgroups groups = create_subgroups(s);
      const ConfigCount c = subgroup_count(groups);
      const double repeated = std::max(0.0, static_cast<double>(groups.size()) - 1);
      return c.fits ? static_cast<double>(c.exact) - repeated : std::ldexp(1.0, c.log2);
    }
    case search::Method::guided:
    case search::Method::guided_rank: return static_cast<double>(search::guided_budget(o, s.size()));
    default: return std::ldexp(1.0, s.size());
  }
}

// Sample i: a fixed pseudo-random bit pattern (splitmix64 of i), so every module varies.
Config sample_config(int i, int n) {
  Config k(n);
  std::uint64_t state = 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(i + 1), z = 0;
  for (int b = 0; b < n; ++b) {
    if (b % 64 == 0) {
      z = (state += 0x9E3779B97F4A7C15ULL);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      z ^= z >> 31;
    }
    k[b] = (z >> (b % 64)) & 1U;
  }
  return k;
}

// Evaluates the samples as the method's batches do until `enough` (given the samples done and
// the seconds spent so far) and returns the seconds spent, the samples done and their control
// steps: exhaustive search streams them through an evaluator that streams; guided runs lockstep
// batches of a thread's share of n flips; subgroup, batches of one.
struct Sampled {
  double seconds = 0;
  int done = 0;
  long steps = 0, most_steps = 0;
};
template <class Enough>
Sampled sample(const Structure& s, search::Evaluator& ev, const search::Options& o, int workers, Enough enough) {
  const bool skip = search::prunes_singular(o.method);
  const int n = s.size();
  const auto start = Clock::now();
  Sampled r;
  const auto count = [&](const search::Row& row) {
    ++r.done;
    r.steps += row.run.steps;
    r.most_steps = std::max(r.most_steps, row.run.steps);
    r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  };
  if (search::is_exhaustive(o.method) && ev.streams()) {
    int taken = 0;
    search::evaluate_row_stream(
        s, ev, skip, o.rank_tol,
        [&](Config& k, double& bound, std::uint64_t& id) {
          if (taken == kSamples || enough(r)) return false;
          k = sample_config(taken, n), bound = INFINITY, id = static_cast<std::uint64_t>(taken++);
          return true;
        },
        [&](std::uint64_t, search::Row&& row, search::Evaluation&&) { count(row); });
    return r;
  }
  const int per =
      search::is_guided(o.method) ? std::clamp((n + workers - 1) / workers, 1, std::max(1, ev.batch_size())) : 1;
  std::vector<search::Evaluation> evals;
  while (r.done < kSamples && !enough(r)) {
    std::vector<Config> batch;
    for (int i = 0; i < per && r.done + i < kSamples; ++i) batch.push_back(sample_config(r.done + i, n));
    for (const search::Row& row : search::evaluate_rows(s, ev, batch, skip, INFINITY, o.rank_tol, evals)) count(row);
  }
  return r;
}

}  // namespace

SearchEstimate estimate_search(const Structure& s, const search::Evaluator& evaluator, const search::Options& o,
                               long resumed, int workers, double announce_s) {
  SearchEstimate e;
  // guided works in small batches (4 previews, n flips) between choices made on one thread, so
  // more threads hardly shorten it (f24, budget 2000: 8.7 s of CPU on 2 threads, 6.7 s on 1, and
  // no shorter): its work is counted on one worker.
  const bool guided = search::is_guided(o.method);
  e.workers = guided ? 1 : std::max(1, workers);
  e.configurations = std::max(0.0, configurations_of(s, o) - resumed);
  e.bounded = o.method == search::Method::exhaustive_bound;
  const auto ev = evaluator.clone();
  // guided flies mostly configurations that complete, and previews them first: a full flight's
  // worth of the samples' cost per control step, times its work per configuration in flights.
  const auto each = [&](const Sampled& r) {
    if (r.done == 0) return 0.0;
    if (!guided || r.steps == 0) return r.seconds / r.done;
    return r.seconds / static_cast<double>(r.steps) * static_cast<double>(r.most_steps) *
           search::guided_flights_per_configuration();
  };
  const Sampled r = sample(s, *ev, o, std::max(1, workers), [&](const Sampled& so_far) {
    if (so_far.done == 0) return false;
    if (so_far.seconds >= kMaxCalibrationSeconds) return true;
    return kCostSpread * e.configurations * each(so_far) / e.workers <
           announce_s;  // short even if the rest cost far more
  });
  e.seconds_each = each(r);
  return e;
}

std::string duration_text(double seconds) {
  char buf[48];
  if (seconds < 120) std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  else if (seconds < 7200) std::snprintf(buf, sizeof buf, "%.1f min", seconds / 60);
  else if (seconds < 172800) std::snprintf(buf, sizeof buf, "%.1f h", seconds / 3600);
  else std::snprintf(buf, sizeof buf, "%.1f days", seconds / 86400);
  return buf;
}

std::string estimate_text(const SearchEstimate& e) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "about %s%s: %.0f configuration%s at %.3g ms each on %d worker%s",
                duration_text(e.seconds()).c_str(), e.bounded ? ", less where the bound stops runs early" : "",
                e.configurations, e.configurations == 1 ? "" : "s", 1e3 * e.seconds_each, e.workers,
                e.workers == 1 ? "" : "s");
  return buf;
}

}  // namespace modopt::cli
