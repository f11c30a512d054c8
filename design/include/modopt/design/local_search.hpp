#pragma once
// local mode's search over forms (design.hpp), for sizes whose polyominoes are not enumerable:
// steepest descent on the forms' scores (screen.hpp) from start shapes, where a move takes one
// module to another free cell and keeps the form edge-connected. Forms are compared translated to
// the origin, so each is visited once; only forms that meet the constraints are visited. The
// descent moves to the best neighbour while it beats the current form; at a local optimum the
// next start is descended, until every start is done or the budget of forms screened is spent.
#include "modopt/design/design.hpp"

#include <functional>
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
// Every form one cell larger: a cell added at each free cell beside the form, at the origin, each
// once; in the order of the form's cells, then of the side (+col, -col, +row, -row).
std::vector<std::vector<Cell>> grown_forms(const std::vector<Cell>& cells);

// The seeds, local mode's starts besides start_shapes: the best enumerated shapes grown. Every
// form of m = min(n - 1, kSeedModules) cells within the extent is screened as fast mode screens
// (screen.hpp, without the payload, whose cells a smaller form need not hold); the kSeedBeam best
// by score (ties to enumeration order) are grown by one cell, the growths screened and the
// kSeedBeam best kept, up to n - 1 cells; the seeds are the kept forms grown to n cells
// (grown_forms, in the kept forms' order, each once). Seeding enumerates at most kSeedModules
// cells because every form of 10 costs 36 446 x ceil(10/2) flights, 10x a whole local run.
constexpr int kSeedModules = 7;
constexpr int kSeedBeam = 4;
struct Seeds {
  std::vector<std::vector<Cell>> forms;  // n cells, not yet filtered by the other constraints
  long forms_screened = 0;               // below n cells
  long configurations_probed = 0;        // their probes' flights
};
Seeds seed_forms(const experiment::Experiment& task, const Options& o, const std::function<void()>& poll = {});

}  // namespace modopt::design
