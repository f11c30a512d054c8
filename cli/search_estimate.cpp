#include "search_estimate.hpp"

#include "modopt/search/evaluate_row.hpp"
#include "modopt/subgroups.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

namespace modopt::cli {
namespace {

constexpr int kSamples = 32;
constexpr double kMaxCalibrationSeconds = 0.5;
constexpr double kCostSpread = 100;  // a full flight against a failure at the first step

// The configurations a method evaluates at most (guided: its budget, as it reports).
double configurations_of(const Structure& s, const search::Options& o) {
  switch (o.method) {
    case search::Method::subgroup:
    case search::Method::subgroup_rank: {
      const ConfigCount c = subgroup_count(create_subgroups(s));
      return c.fits ? static_cast<double>(c.exact) : std::ldexp(1.0, c.log2);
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

}  // namespace

SearchEstimate estimate_search(const Structure& s, const search::Evaluator& evaluator, const search::Options& o,
                               long resumed, int workers, double announce_s) {
  SearchEstimate e;
  e.workers = std::max(1, workers);
  e.configurations = std::max(0.0, configurations_of(s, o) - resumed);
  const auto ev = evaluator.clone();
  const bool skip = search::prunes_singular(o.method);
  const auto start = std::chrono::steady_clock::now();
  double spent = 0;
  int done = 0;
  while (done < kSamples && spent < kMaxCalibrationSeconds) {
    search::Evaluation eval;
    search::evaluate_row(s, *ev, sample_config(done++, s.size()), skip, INFINITY, o.rank_tol, eval);
    spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    e.seconds_each = spent / done;
    if (kCostSpread * e.seconds() < announce_s) break;  // short even if the rest cost far more
  }
  return e;
}

}  // namespace modopt::cli
