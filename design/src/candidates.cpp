// The candidate forms of a design and their text in results files.
#include "modopt/design/candidates.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace modopt::design {

std::string Constraints::describe() const {
  std::string d =
      "max_extent " +
      (max_extent ? std::to_string(max_extent->cols) + "x" + std::to_string(max_extent->rows) : std::string("none"));
  d += " required_cells " + (required_cells.empty() ? std::string("none") : cells_text(required_cells));
  return d + " full_rank " + (full_rank ? "yes" : "no");
}

bool meets_constraints(const std::vector<Cell>& cells, const Constraints& constraints) {
  if (constraints.max_extent)
    for (const Cell& c : cells)
      if (c.col >= constraints.max_extent->cols || c.row >= constraints.max_extent->rows) return false;
  for (const Cell& required : constraints.required_cells)
    if (std::find(cells.begin(), cells.end(), required) == cells.end()) return false;
  Form f;
  f.cells = cells;
  return !(constraints.full_rank && never_fully_actuated(f));
}

std::vector<Form> candidate_forms(int n, const Constraints& constraints) {
  std::vector<Form> forms;
  for_each_fixed_polyomino(n, constraints.max_extent, [&](const std::vector<Cell>& cells) {
    if (!meets_constraints(cells, constraints)) return;
    Form f;
    f.cells = cells;
    forms.push_back(std::move(f));
  });
  for (std::size_t i = 0; i < forms.size(); ++i) forms[i].name = "candidate-" + std::to_string(i);
  return forms;
}

std::string cells_text(const std::vector<Cell>& cells) {
  std::string t;
  for (const Cell& c : cells) t += (t.empty() ? "" : " ") + std::to_string(c.col) + ":" + std::to_string(c.row);
  return t;
}

std::vector<Cell> parse_cells(const std::string& text) {
  std::vector<Cell> cells;
  std::size_t at = 0;
  auto number = [&](char stop) {
    const std::size_t end = std::min(text.find(stop, at), text.size());
    const std::string s = text.substr(at, end - at);
    if (s.empty() || s.find_first_not_of("-0123456789") != std::string::npos || s.size() > 8)
      throw std::invalid_argument("cells '" + text + "': '" + s + "' is not an integer coordinate");
    at = end + 1;
    return std::atoi(s.c_str());
  };
  while (at < text.size()) {
    if (text.find(':', at) == std::string::npos) throw std::invalid_argument("cells '" + text + "': expected col:row");
    const int col = number(':');
    cells.push_back({col, number(' ')});
  }
  if (cells.empty()) throw std::invalid_argument("cells '" + text + "' are empty");
  return cells;
}

}  // namespace modopt::design
