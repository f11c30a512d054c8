#pragma once
// local mode's starts under constraints that no row-filled shape or seed meets: the least form
// that holds the required cells and reaches column 0 and row 0 inside the extent (a node-weighted
// Steiner tree on the grid, Dreyfus-Wagner), grown to n cells inside the extent by three fixed
// rules. It refuses, naming the constraint, only what no form of n cells can meet.
#include "modopt/design/candidates.hpp"

#include <vector>

namespace modopt::design {

// Terminals the exact connection takes at most: the required cells and the two anchors (column 0,
// row 0) that a form at the origin touches; 3^k subset pairs per cell: at k = 12 in the 16 x 16 box
// of n = 16, 0.3 s of CPU for the whole refused design (10 required cells).
constexpr int kMostTerminals = 12;

// The least number of cells of a connected form that holds the required cells and touches column 0
// and row 0 inside the box of cols x rows, and one such form (its cells in box order). The
// required cells lie in the box (constrained_starts checks). Throws std::invalid_argument past
// kMostTerminals.
struct Connection {
  int cells = 0;
  std::vector<Cell> form;
};
Connection least_connection(const std::vector<Cell>& required, int cols, int rows);

// Forms of n cells at the origin that meet the constraints, each once (at least one); throws
// std::invalid_argument naming the constraint that no form of n cells meets.
std::vector<std::vector<Cell>> constrained_starts(int n, const Constraints& constraints);

}  // namespace modopt::design
