#pragma once
// local mode's search over forms (design.hpp), for sizes whose polyominoes are not enumerable:
// steepest descent on the forms' scores (screen.hpp) from start shapes, where a move takes one
// module to another free cell and keeps the form edge-connected. Forms are compared translated to
// the origin, so each is visited once; only forms that meet the constraints are visited. The
// descent moves to the best neighbour while it beats the current form; at a local optimum the
// next start is descended, until every start is done or the budget of forms screened is spent.
#include "modopt/design/design.hpp"

#include <vector>

namespace modopt::design {

// The cells translated so that the lowest column and row are 0, in picture order (top row first,
// left to right): how candidates are written, so equal forms have equal cells.
std::vector<Cell> at_origin(std::vector<Cell> cells);
bool edge_connected(const std::vector<Cell>& cells);
// Every form one move away (a module taken to another free cell, the form edge-connected after
// the move; the others need not be connected without it), at the origin, each once, without the
// form itself; in the order of the module moved, then of the free cell (row, then column).
std::vector<std::vector<Cell>> neighbour_forms(const std::vector<Cell>& cells);
// The starts: for each number of rows r, n modules filled row by row into r rows of ceil(n / r)
// (the rectangles r x n/r where r divides n, the line both ways), at the origin, each once.
std::vector<std::vector<Cell>> start_shapes(int n);

}  // namespace modopt::design
