#pragma once
// The stamp of a flight's time series (`simulate --out`, `loads --out`): the structure's lines of
// a results stamp, then the configuration, the trajectory and the simulation settings, each at
// full precision (docs/simulate_output.md).
#include "modopt/search/results_file.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"

#include <string>

namespace modopt::cli {

search::ResultsStamp flight_stamp(const Structure& s, const std::string& config, const Trajectory& trajectory,
                                  const simulation::Options& options);

}  // namespace modopt::cli
