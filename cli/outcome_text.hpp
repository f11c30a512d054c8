#pragma once
// The text forms of `search` and `simulate` results that need more than a line: the search's
// table (a header with units, and what its configurations column counts), and why runs failed.
#include "modopt/search/search.hpp"
#include "modopt/structure.hpp"
#include "search_top.hpp"

#include <nlohmann/json.hpp>
#include <ostream>

namespace modopt::cli {

// What follows a search's row when a configuration completed: the best row's margins
// (margins_text.hpp) and, for --top K, the K best rows (search_top.hpp).
struct SearchMargins {
  const search::Row* best = nullptr;              // none: no margins line
  const std::vector<search::Row>* top = nullptr;  // none: no --top table
  experiment::EffortAccuracy accuracy;
};

// Header, one row, the configurations column's meaning, then the margins or, when nothing
// completed, the failures and the static reasons. wrench_set: the task is a wrench set (runs
// reach wrenches, not seconds).
void print_search_table(std::ostream& out, const search::Result& r, const Structure& s, bool wrench_set,
                        const SearchMargins& margins = {});
// "  static reason     hover needs ..." for each element of a to_json(std::vector<StaticShortfall>) array.
void print_static_reasons(std::ostream& out, const nlohmann::json& reasons);
// The line for no static reason: the task is within `whose` static bounds, which leave out what
// they leave out (wrench_set: no closed loop), and `pointer` says where the failures are.
void print_within_static_bounds(std::ostream& out, const std::string& whose, bool wrench_set,
                                const std::string& pointer);

}  // namespace modopt::cli
