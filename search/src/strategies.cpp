#include "strategies.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace modopt::search {
namespace {

constexpr int kMaxExhaustiveModules = 24;

std::vector<Config> all_configs(int n) {
  if (n > kMaxExhaustiveModules)
    throw std::invalid_argument("exhaustive search over " + std::to_string(n) + " modules (2^" + std::to_string(n) +
                                " configurations) is refused (limit " + std::to_string(kMaxExhaustiveModules) +
                                " modules); use subgroup");
  std::vector<Config> out;
  for (std::uint64_t i = 0; i < (std::uint64_t{1} << n); ++i) out.push_back(config_from_index(i, n));
  return out;
}

}  // namespace

void exhaustive_search(const Structure& s, Engine& engine, bool skip_singular, bool bounded) {
  std::vector<Config> batch = all_configs(s.size());
  engine.set_total(static_cast<long>(batch.size()));
  if (bounded) {
    std::vector<std::pair<double, std::uint64_t>> keys;
    for (std::uint64_t i = 0; i < batch.size(); ++i) keys.emplace_back(engine.evaluator().surrogate(batch[i]), i);
    std::sort(keys.begin(), keys.end());
    std::vector<Config> ordered;
    for (const auto& key : keys) ordered.push_back(batch[key.second]);
    batch.swap(ordered);
  }
  engine.run(batch, skip_singular, bounded);
  engine.result().configurations_total = exhaustive_count(s.size()).to_string();
}

void subgroup_search(const Structure& s, Engine& engine, bool skip_singular) {
  const Subgroups groups = create_subgroups(s.form());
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
    double best = std::numeric_limits<double>::infinity();
    std::string best_bits;
    for (std::size_t j = 0; j < rows.size(); ++j)
      if (rows[j].completed() && better(rows[j].effort_n_s, rows[j].bits, best, best_bits))
        best = rows[j].effort_n_s, best_bits = rows[j].bits, k = batch[j];
  }
  engine.result().configurations_total = subgroup_count(groups).to_string();
}

}  // namespace modopt::search
