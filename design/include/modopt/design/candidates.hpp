#pragma once
// The candidate forms of a design: the fixed polyominoes of n cells that meet the designer's
// constraints, and their cells as text in results files.
#include "modopt/form.hpp"
#include "modopt/polyomino.hpp"

#include <optional>
#include <string>
#include <vector>

namespace modopt::design {

// What a designer requires of the form.
struct Constraints {
  std::optional<Extent> max_extent;  // fits in cols x rows cells
  // Cells that must be occupied (a payload or a gripper site), in the candidates' coordinates:
  // lowest column and lowest row 0.
  std::vector<Cell> required_cells;
  // Only full-rank configurations (rank S(k) = 6): collinear forms are dropped and the
  // searches are the -rank ones.
  bool full_rank = false;
  std::string describe() const;  // for the stamp
};

// The candidate forms in enumeration order: the fixed polyominoes of n cells that meet the
// constraints (meets_constraints).
std::vector<Form> candidate_forms(int n, const Constraints& constraints);
// Cells at the origin (lowest column and row 0) fit in the extent, hold every required cell and,
// under full_rank, are not collinear.
bool meets_constraints(const std::vector<Cell>& cells, const Constraints& constraints);
// "0:0 1:0 1:1": each cell col:row, in order; and its inverse (throws std::invalid_argument).
std::string cells_text(const std::vector<Cell>& cells);
std::vector<Cell> parse_cells(const std::string& text);

}  // namespace modopt::design
