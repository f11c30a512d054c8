#pragma once
// What the studies share beyond the suite: structures from suite entries, a deterministic
// full-rank configuration to fly, and order statistics of timings.
#include "suite.hpp"

#include "modopt/config.hpp"
#include "modopt/parameter_file.hpp"
#include "modopt/rank.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/structure.hpp"

#include <string>
#include <vector>

namespace modopt::study {

// The suite's parameter set: its optional "parameters" file (parameter_file.hpp, relative to the
// suite), else the defaults.
ParameterSet parameters_of(const Suite& suite);
// The form named in a suite (spec or file) with the suite's module parameters.
Structure structure_from(const Suite& suite, const std::string& form);
// Default simulation options with the suite's controller and roll gains.
simulation::Options simulation_options_of(const Suite& suite);

// A full-rank configuration chosen without searching: the checkerboard k_i = (col + row) mod 2,
// else alternating by module index, else the lowest full-rank bit string (n ≤ 20). Throws when
// the form has none.
Config reference_config(const Structure& s, double rank_tol = kDefaultRankTol);

// q-quantile (0 ≤ q ≤ 1) by linear interpolation between order statistics; NaN when empty.
double quantile(std::vector<double> values, double q);

}  // namespace modopt::study
