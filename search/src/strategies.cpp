#include "strategies.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace modopt::search {

void exhaustive_search(const Structure& s, Engine& engine, bool skip_singular, bool bounded) {
  const int n = s.size();
  const std::uint64_t count = std::uint64_t{1} << n;
  engine.set_total(static_cast<long>(count));
  if (bounded) {
    // The surrogate order (ties: lowest bits), the only thing exhaustive search keeps per configuration.
    std::vector<std::pair<double, std::uint64_t>> keys(count);
    engine.parallel_for(count, [&](Evaluator& ev, std::uint64_t i) {
      keys[i] = {ev.surrogate(config_from_index(i, n)), i};
    });
    std::sort(keys.begin(), keys.end());
    engine.stream(
        count, [&](std::uint64_t j) { return config_from_index(keys[j].second, n); }, skip_singular, true);
  } else {
    engine.stream(
        count, [n](std::uint64_t j) { return config_from_index(j, n); }, skip_singular, false);
  }
  engine.result().configurations_total = exhaustive_count(n);
}

void subgroup_search(const Structure& s, Engine& engine, bool skip_singular) {
  const Subgroups groups = create_subgroups(s);
  // Each subgroup after the first has the configuration it starts from among its settings, a
  // configuration already considered (the subgroups are disjoint, so it is the only one).
  engine.set_total(static_cast<long>(subgroup_count(groups).exact) -
                   std::max(0L, static_cast<long>(groups.size()) - 1));
  Config k(s.size(), 0);
  for (const auto& g : groups) {
    std::vector<Config> batch;
    for (std::uint64_t setting = 0; setting < (std::uint64_t{1} << g.size()); ++setting) {
      Config c = k;
      for (std::size_t b = 0; b < g.size(); ++b) c[g[b]] = (setting >> (g.size() - 1 - b)) & 1U;
      batch.push_back(c);
    }
    const std::vector<Row> rows = engine.run(batch, skip_singular);
    double best = std::numeric_limits<double>::infinity();
    std::string best_bits;
    for (std::size_t j = 0; j < rows.size(); ++j)
      if (rows[j].run.completed() && better(rows[j].run.effort_n_s, rows[j].bits, best, best_bits))
        best = rows[j].run.effort_n_s, best_bits = rows[j].bits, k = batch[j];
  }
  engine.result().configurations_total = subgroup_count(groups);
}

bool modules_on_one_line(const Structure& s) {
  const std::vector<Cell>& cells = s.form().cells;
  if (cells.size() < 3) return true;
  const long dx = cells[1].col - cells[0].col, dy = cells[1].row - cells[0].row;  // cells are distinct
  return std::all_of(cells.begin(), cells.end(),
                     [&](const Cell& c) { return dx * (c.row - cells[0].row) == dy * (c.col - cells[0].col); });
}

std::string singular_message(const Structure& s, Method method) {
  const std::string unpruned = method == Method::exhaustive_rank ? "exhaustive"
                               : method == Method::subgroup_rank ? "subgroup"
                                                                 : "guided";
  if (modules_on_one_line(s))
    return "every configuration of this form is singular: its modules lie on one line, which has no moment about "
           "that line; use " +
           unpruned;
  return std::string("every configuration ") + to_string(method) +
         " considered is singular (rank(S(k)) < 6) and was pruned unflown; use " + unpruned;
}

}  // namespace modopt::search
