// local mode's starts that meet the constraints (constrained_starts.hpp).
#include "modopt/design/constrained_starts.hpp"

#include "modopt/design/local_search.hpp"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

namespace modopt::design {
namespace {

constexpr int kUnreached = std::numeric_limits<int>::max() / 4;
const Cell kSteps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

// A terminal: a required cell, or an anchor, any cell of column 0 (col0) or of row 0 (row0).
struct Terminal {
  Cell cell;
  bool col0 = false, row0 = false;
  int distance(const Cell& c) const {  // moves from c to the terminal inside a box (convex)
    if (col0) return c.col;
    if (row0) return c.row;
    return std::abs(c.col - cell.col) + std::abs(c.row - cell.row);
  }
  Cell nearest(const Cell& c) const { return col0 ? Cell{0, c.row} : row0 ? Cell{c.col, 0} : cell; }
};

std::string extent_text(const Extent& e) { return std::to_string(e.cols) + "x" + std::to_string(e.rows); }

}  // namespace

Connection least_connection(const std::vector<Cell>& required, int cols, int rows) {
  std::vector<Terminal> terminals;
  for (const Cell& c : required)
    if (std::none_of(terminals.begin(), terminals.end(), [&](const Terminal& t) { return t.cell == c; }))
      terminals.push_back({c});
  const auto touches = [&](auto on) { return std::any_of(required.begin(), required.end(), on); };
  if (!touches([](const Cell& c) { return c.col == 0; })) terminals.push_back({{}, true, false});
  if (!touches([](const Cell& c) { return c.row == 0; })) terminals.push_back({{}, false, true});
  const int k = static_cast<int>(terminals.size());
  if (k > kMostTerminals)
    throw std::invalid_argument("local mode connects at most " + std::to_string(kMostTerminals) +
                                " terminals (the required cells, and column 0 and row 0 where no required cell "
                                "lies), got " +
                                std::to_string(k));
  const int cells = cols * rows, full = (1 << k) - 1;
  const auto at = [cols](int v) { return Cell{v % cols, v / cols}; };
  // least[s][v]: the fewest cells of a connected set that holds v and the terminals in s; how it was
  // reached: from a neighbour (via), or as the union of two subsets' sets at v (split).
  std::vector<std::vector<int>> least(full + 1, std::vector<int>(cells, kUnreached));
  std::vector<std::vector<int>> via(full + 1, std::vector<int>(cells, -1)), split(full + 1, std::vector<int>(cells, 0));
  for (int s = 1; s <= full; ++s) {
    std::vector<int>& d = least[s];
    if ((s & (s - 1)) == 0) {
      int t = 0;
      while (!(s >> t & 1)) ++t;
      for (int v = 0; v < cells; ++v) d[v] = terminals[t].distance(at(v)) + 1;
      continue;  // exact already: a straight path
    }
    for (int v = 0; v < cells; ++v)
      for (int a = (s - 1) & s; a > 0; a = (a - 1) & s)
        if (a < (s ^ a) && least[a][v] + least[s ^ a][v] - 1 < d[v])
          d[v] = least[a][v] + least[s ^ a][v] - 1, split[s][v] = a;
    using Entry = std::pair<int, int>;  // cells, v
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (int v = 0; v < cells; ++v) queue.push({d[v], v});
    while (!queue.empty()) {
      const auto [size, v] = queue.top();
      queue.pop();
      if (size != d[v]) continue;
      for (const Cell& step : kSteps) {
        const Cell c{at(v).col + step.col, at(v).row + step.row};
        if (c.col < 0 || c.row < 0 || c.col >= cols || c.row >= rows) continue;
        const int u = c.row * cols + c.col;
        if (size + 1 < d[u]) d[u] = size + 1, via[s][u] = v, queue.push({d[u], u});
      }
    }
  }
  const int root = static_cast<int>(std::min_element(least[full].begin(), least[full].end()) - least[full].begin());
  std::vector<bool> in(cells, false);
  const std::function<void(int, int)> collect = [&](int s, int v) {
    in[v] = true;
    if (via[s][v] >= 0) return collect(s, via[s][v]);
    if ((s & (s - 1)) == 0) {
      int t = 0;
      while (!(s >> t & 1)) ++t;
      Cell c = at(v);
      const Cell end = terminals[t].nearest(c);
      while (!(c == end)) {  // columns first, then rows
        if (c.col != end.col) c.col += c.col < end.col ? 1 : -1;
        else c.row += c.row < end.row ? 1 : -1;
        in[c.row * cols + c.col] = true;
      }
      return;
    }
    collect(split[s][v], v);
    collect(s ^ split[s][v], v);
  };
  collect(full, root);
  Connection out;
  out.cells = least[full][root];
  for (int v = 0; v < cells; ++v)
    if (in[v]) out.form.push_back(at(v));
  return out;
}

std::vector<std::vector<Cell>> constrained_starts(int n, const Constraints& constraints) {
  const std::string none =
      "no form of " + std::to_string(n) + " modules meets the constraints (" + constraints.describe() + "): ";
  // A form of n cells at the origin lies in columns and rows 0 .. n - 1.
  const Extent box{std::min(n, constraints.max_extent ? constraints.max_extent->cols : n),
                   std::min(n, constraints.max_extent ? constraints.max_extent->rows : n)};
  for (const Cell& c : constraints.required_cells)
    if (c.col >= box.cols || c.row >= box.rows)
      throw std::invalid_argument(none + "required cell " + std::to_string(c.col) + "," + std::to_string(c.row) +
                                  " lies outside the extent " + extent_text(box));
  if (box.cols * box.rows < n)
    throw std::invalid_argument(none + "the extent " + extent_text(box) + " holds " +
                                std::to_string(box.cols * box.rows) + " cells, fewer than " + std::to_string(n));
  if (constraints.full_rank && (n < 3 || box.cols == 1 || box.rows == 1))
    throw std::invalid_argument(none + "every form of " + std::to_string(n) + " cells in the extent " +
                                extent_text(box) + " is collinear, and full rank refuses collinear forms");
  const Connection core = least_connection(constraints.required_cells, box.cols, box.rows);
  if (core.cells > n)
    throw std::invalid_argument(none +
                                "the least form that holds the required cells and reaches column 0 and row 0 "
                                "(their shortest connecting paths) has " +
                                std::to_string(core.cells) + " cells, more than " + std::to_string(n));
  // Each rule adds, while the form is short of n cells, the free cell beside it inside the box that
  // it ranks first: rows first, columns first, or the most neighbours in the form (rows first on ties).
  const auto neighbours_in = [](const std::vector<Cell>& form, const Cell& c) {
    int k = 0;
    for (const Cell& step : kSteps) k += std::count(form.begin(), form.end(), Cell{c.col + step.col, c.row + step.row});
    return k;
  };
  using Rank = std::function<bool(const std::vector<Cell>&, const Cell&, const Cell&)>;
  const Rank rules[3] = {
      [](const auto&, const Cell& a, const Cell& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; },
      [](const auto&, const Cell& a, const Cell& b) { return a.col != b.col ? a.col < b.col : a.row < b.row; },
      [&](const std::vector<Cell>& form, const Cell& a, const Cell& b) {
        const int ka = neighbours_in(form, a), kb = neighbours_in(form, b);
        return ka != kb ? ka > kb : a.row != b.row ? a.row < b.row : a.col < b.col;
      }};
  std::vector<std::vector<Cell>> starts;
  for (const Rank& first : rules) {
    std::vector<Cell> form = core.form;
    while (static_cast<int>(form.size()) < n) {
      std::vector<Cell> free;
      for (const Cell& c : form)
        for (const Cell& step : kSteps) {
          const Cell next{c.col + step.col, c.row + step.row};
          if (next.col >= 0 && next.row >= 0 && next.col < box.cols && next.row < box.rows &&
              std::find(form.begin(), form.end(), next) == form.end())
            free.push_back(next);
        }
      form.push_back(
          *std::min_element(free.begin(), free.end(), [&](const Cell& a, const Cell& b) { return first(form, a, b); }));
    }
    form = at_origin(std::move(form));
    if (meets_constraints(form, constraints) && std::find(starts.begin(), starts.end(), form) == starts.end())
      starts.push_back(std::move(form));
  }
  if (starts.empty())  // only full rank can refuse them: every cell is in the box and the required are held
    throw std::invalid_argument(none + "the forms grown from the least connecting form of the required cells (" +
                                cells_text(at_origin(core.form)) + ") are collinear, and full rank refuses those");
  return starts;
}

}  // namespace modopt::design
