#pragma once
// A design's results as JSON, for `modopt design --json` and Python's modopt.design() (the same
// keys and values, as experiment/report.hpp does for searches). Non-finite numbers are null.
#include "modopt/design/design.hpp"

#include <nlohmann/json.hpp>

namespace modopt::design {

// form_index, cells [[col, row], ...], picture (top row first), surrogate, score, the best row's
// keys (bits, rank, outcome, reason, effort_n_s, the margins, ...) and the form's search counts
// and wall time.
nlohmann::json to_json(const Design& d);
// mode, modules, the counts, stop_reason (null when every form was searched), local_stop_reason
// (null but in local mode), wall_time_s,
// best (null when no form completed), designs (every row, best first), and when no form
// completed static_reasons (as a search's, of the form static_reasons_form_index; else [] and null).
nlohmann::json to_json(const Summary& s, const Options& o);

}  // namespace modopt::design
