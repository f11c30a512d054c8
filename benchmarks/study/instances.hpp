#pragma once
// What the studies share beyond the suite: structures from suite entries, a deterministic
// full-rank configuration to fly, and order statistics of timings.
#include "suite.hpp"

#include "modopt/config.hpp"
#include "modopt/rank.hpp"
#include "modopt/structure.hpp"

#include <string>
#include <vector>

namespace modopt::study {

// The form named in a suite (spec or file) with the default module parameters.
Structure structure_from(const Suite& suite, const std::string& form);

// A full-rank configuration chosen without searching: the checkerboard k_i = (col + row) mod 2,
// else alternating by module index, else the lowest full-rank bit string (n ≤ 20). Throws when
// the form has none.
Config reference_config(const Structure& s, double rank_tol = kDefaultRankTol);

// q-quantile (0 ≤ q ≤ 1) by linear interpolation between order statistics; NaN when empty.
double quantile(std::vector<double> values, double q);

}  // namespace modopt::study
