#pragma once
// The text forms of `search` and `simulate` results that need more than a line: the search's
// table (a header with units, and what its configurations column counts), and why runs failed.
#include "modopt/search/search.hpp"
#include "modopt/structure.hpp"

#include <nlohmann/json.hpp>
#include <ostream>

namespace modopt::cli {

// Header, one row, the configurations column's meaning, and when nothing completed the failures
// and the static reasons. wrench_set: the task is a wrench set (runs reach wrenches, not seconds).
void print_search_table(std::ostream& out, const search::Result& r, const Structure& s, bool wrench_set);
// "  static reason     hover needs ..." for each element of a to_json(std::vector<StaticShortfall>) array.
void print_static_reasons(std::ostream& out, const nlohmann::json& reasons);

}  // namespace modopt::cli
