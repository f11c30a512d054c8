#pragma once
// A run's margins (RunSummary: peak rotor use, peak roll, saturated rotor updates, peak dock
// utilisation) as the lines of a text summary, for `simulate` and `search`.
#include "modopt/outcome.hpp"
#include "modopt/params.hpp"

#include <ostream>

namespace modopt::cli {

void print_margins(std::ostream& out, const RunSummary& r, const ModuleParams& module, bool wrench_set = false);

}  // namespace modopt::cli
