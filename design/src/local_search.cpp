// local mode's descent over forms (local_search.hpp).
#include "local_search.hpp"

#include "modopt/design/constrained_starts.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace modopt::design {
namespace {

using Key = std::vector<std::pair<int, int>>;  // a form at the origin, as a set key
Key key_of(const std::vector<Cell>& cells) {
  Key k;
  for (const Cell& c : cells) k.emplace_back(c.row, c.col);
  return k;
}

bool occupied(const std::vector<Cell>& cells, const Cell& c) {
  return std::find(cells.begin(), cells.end(), c) != cells.end();
}

const Cell kSteps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

}  // namespace

std::vector<Cell> at_origin(std::vector<Cell> cells) {
  if (cells.empty()) return cells;
  int col = cells.front().col, row = cells.front().row;
  for (const Cell& c : cells) col = std::min(col, c.col), row = std::min(row, c.row);
  for (Cell& c : cells) c.col -= col, c.row -= row;
  std::sort(cells.begin(), cells.end(),
            [](const Cell& a, const Cell& b) { return a.row != b.row ? a.row > b.row : a.col < b.col; });
  return cells;
}

bool edge_connected(const std::vector<Cell>& cells) {
  if (cells.empty()) return false;
  std::vector<Cell> reached{cells.front()};
  for (std::size_t at = 0; at < reached.size(); ++at)
    for (const Cell& step : kSteps) {
      const Cell next{reached[at].col + step.col, reached[at].row + step.row};
      if (occupied(cells, next) && !occupied(reached, next)) reached.push_back(next);
    }
  return reached.size() == cells.size();
}

std::vector<std::vector<Cell>> neighbour_forms(const std::vector<Cell>& cells) {
  std::vector<std::vector<Cell>> out;
  std::set<Key> seen{key_of(at_origin(cells))};
  for (std::size_t moved = 0; moved < cells.size(); ++moved) {
    std::vector<Cell> rest = cells;
    rest.erase(rest.begin() + static_cast<long>(moved));
    std::vector<Cell> free;  // beside the rest: a connected form's new cell touches it
    for (const Cell& c : rest)
      for (const Cell& step : kSteps) {
        const Cell next{c.col + step.col, c.row + step.row};
        if (!occupied(rest, next) && !(next == cells[moved]) && !occupied(free, next)) free.push_back(next);
      }
    std::sort(free.begin(), free.end(),
              [](const Cell& a, const Cell& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; });
    for (const Cell& c : free) {
      std::vector<Cell> form = rest;
      form.push_back(c);
      if (!edge_connected(form)) continue;  // the rest may be in two parts that c does not join
      form = at_origin(std::move(form));
      if (seen.insert(key_of(form)).second) out.push_back(std::move(form));
    }
  }
  return out;
}

std::vector<std::vector<Cell>> grown_forms(const std::vector<Cell>& cells) {
  std::vector<std::vector<Cell>> out;
  std::set<Key> seen;
  for (const Cell& c : cells)
    for (const Cell& step : kSteps) {
      const Cell next{c.col + step.col, c.row + step.row};
      if (occupied(cells, next)) continue;
      std::vector<Cell> form = cells;
      form.push_back(next);
      form = at_origin(std::move(form));
      if (seen.insert(key_of(form)).second) out.push_back(std::move(form));
    }
  return out;
}

namespace {

// The kSeedBeam best of the forms by score, ties to their order.
std::vector<std::vector<Cell>> best_by_score(const experiment::Experiment& task, const Options& o,
                                             const std::vector<std::vector<Cell>>& cells, Seeds& seeds,
                                             const std::function<void()>& poll) {
  std::vector<Form> forms;
  for (const std::vector<Cell>& c : cells) {
    Form f;
    f.cells = c;
    f.name = "seed-" + std::to_string(forms.size());
    forms.push_back(std::move(f));
  }
  const std::vector<Screening> s =
      screen_forms(task, Payload{}, forms, o.constraints.full_rank, task.search.threads, poll);
  seeds.forms_screened += static_cast<long>(forms.size());
  for (const Screening& one : s) seeds.configurations_probed += one.probes;
  std::vector<std::size_t> order(forms.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return s[a].score() < s[b].score(); });
  std::vector<std::vector<Cell>> best;
  for (std::size_t i = 0; i < order.size() && static_cast<int>(i) < kSeedBeam; ++i) best.push_back(cells[order[i]]);
  return best;
}

// Every form one cell larger than the kept ones, within the extent, each once, in the kept forms' order.
std::vector<std::vector<Cell>> grown_once(const std::vector<std::vector<Cell>>& kept, const Constraints& extent) {
  std::vector<std::vector<Cell>> out;
  std::set<Key> seen;
  for (const std::vector<Cell>& form : kept)
    for (std::vector<Cell>& g : grown_forms(form))
      if (meets_constraints(g, extent) && seen.insert(key_of(g)).second) out.push_back(std::move(g));
  return out;
}

}  // namespace

Seeds seed_forms(const experiment::Experiment& task, const Options& o, const std::function<void()>& poll) {
  Seeds seeds;
  const int m = std::min(o.modules - 1, kSeedModules);
  if (m < 1) return seeds;
  Constraints extent;  // a smaller form of a form in the box is in the box; required cells move with the growth
  extent.max_extent = o.constraints.max_extent;
  std::vector<std::vector<Cell>> level;
  for (const Form& f : candidate_forms(m, extent)) level.push_back(f.cells);
  std::vector<std::vector<Cell>> kept = best_by_score(task, o, level, seeds, poll);
  for (int size = m + 1; size < o.modules; ++size) kept = best_by_score(task, o, grown_once(kept, extent), seeds, poll);
  seeds.forms = grown_once(kept, extent);
  return seeds;
}

std::vector<std::vector<Cell>> start_shapes(int n) {
  std::vector<std::vector<Cell>> starts;
  for (int rows = 1; rows <= n; ++rows) {
    const int cols = (n + rows - 1) / rows;
    if ((rows - 1) * cols >= n) continue;  // fewer rows hold them
    std::vector<Cell> cells;
    for (int i = 0; i < n; ++i) cells.push_back({i % cols, i / cols});
    starts.push_back(at_origin(std::move(cells)));
  }
  return starts;
}

Form first_start(const Options& o) {
  Form f;
  f.name = "candidate-0";
  for (const std::vector<Cell>& cells : start_shapes(o.modules))
    if (meets_constraints(cells, o.constraints)) {
      f.cells = cells;
      return f;
    }
  f.cells = constrained_starts(o.modules, o.constraints).front();
  return f;
}

Visited descend(const experiment::Experiment& task, const Payload& payload, const Options& o,
                const std::function<void()>& poll) {
  Visited v;
  std::set<Key> seen;
  // Screens the forms not seen that meet the constraints, within the budget: their positions in v.
  auto visit = [&](const std::vector<std::vector<Cell>>& forms) {
    std::vector<Form> fresh;
    for (const std::vector<Cell>& cells : forms) {
      if (static_cast<long>(v.forms.size() + fresh.size()) >= o.local_budget) break;
      if (!meets_constraints(cells, o.constraints) || !seen.insert(key_of(cells)).second) continue;
      Form f;
      f.cells = cells;
      f.name = "candidate-" + std::to_string(v.forms.size() + fresh.size());
      fresh.push_back(std::move(f));
    }
    const std::vector<Screening> s =
        screen_forms(task, payload, fresh, o.constraints.full_rank, task.search.threads, poll);
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      at.push_back(v.forms.size());
      v.forms.push_back(std::move(fresh[i]));
      v.screenings.push_back(s[i]);
    }
    return at;
  };
  auto better = [&](std::size_t a, std::size_t b) {  // by score, ties to the earlier visited
    return v.screenings[a].score() < v.screenings[b].score() ||
           (v.screenings[a].score() == v.screenings[b].score() && a < b);
  };
  first_start(o);  // refuses constraints no form meets before any seed is screened
  std::vector<std::vector<Cell>> start_forms = start_shapes(o.modules);
  const Seeds seeds = seed_forms(task, o, poll);
  v.seed_forms_screened = seeds.forms_screened;
  v.seed_configurations_probed = seeds.configurations_probed;
  start_forms.insert(start_forms.end(), seeds.forms.begin(), seeds.forms.end());
  if (std::none_of(start_forms.begin(), start_forms.end(),
                   [&](const std::vector<Cell>& cells) { return meets_constraints(cells, o.constraints); })) {
    const std::vector<std::vector<Cell>> built = constrained_starts(o.modules, o.constraints);
    start_forms.insert(start_forms.end(), built.begin(), built.end());
  }
  std::vector<std::size_t> starts = visit(start_forms);
  std::sort(starts.begin(), starts.end(), better);
  for (std::size_t current : starts) {
    for (;;) {
      if (static_cast<long>(v.forms.size()) >= o.local_budget) {
        v.stop_reason = "local budget of " + std::to_string(o.local_budget) + " forms screened spent";
        return v;
      }
      const std::vector<std::size_t> around = visit(neighbour_forms(v.forms[current].cells));
      if (around.empty()) break;
      const std::size_t best = *std::min_element(around.begin(), around.end(), better);
      if (!(v.screenings[best].score() < v.screenings[current].score())) break;  // a local optimum
      current = best;
      ++v.moves;
    }
  }
  v.stop_reason = "every start descended to a local optimum";
  return v;
}

}  // namespace modopt::design
