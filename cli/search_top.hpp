#pragma once
// `modopt search --top K`: the table of the K completed configurations of least effort with their
// margins (experiment/top_rows.hpp chooses them), saying which runs they rank and which tie.
#include "modopt/experiment/top_rows.hpp"
#include "modopt/search/search.hpp"

#include <ostream>
#include <vector>

namespace modopt::cli {

// The table with a header and units, and a line saying which of the best tie, both saying which
// runs they cover. wrench_set: the effort in N and no margin columns (the rows have static margins).
void print_top(std::ostream& out, const std::vector<search::Row>& top, const experiment::EffortAccuracy& accuracy,
               const experiment::TopScope& scope, bool wrench_set, double roll_limit_rad);

}  // namespace modopt::cli
