#pragma once
// One results row as text (a line of a results file, results_file.hpp) and back.
// Columns: bits, rank, outcome, reason, effort_n_s (empty unless completed), time_reached_s,
// control_steps, the run's margins peak_rotor_use, peak_roll_rad, saturated_rotor_updates,
// peak_dock_utilisation (empty when not measured; docs/results.md), and wall_time_s last.
// Files written before the margins lack those four: they resume, and go on without them. Cells
// holding a comma or a quote are quoted (RFC 4180).
#include "modopt/search/search.hpp"

#include <cstddef>
#include <string>

namespace modopt::search {

constexpr std::size_t kRowCells = 12, kRowCellsWithoutMargins = 8;

// One results row as written (no newline), with or without the margins, and its inverse, which
// reads either, or with `margins` given only that one (throws std::invalid_argument).
std::string format_row(const Row& row, bool margins = true);
Row parse_row(const std::string& line);
Row parse_row(const std::string& line, bool margins);

}  // namespace modopt::search
