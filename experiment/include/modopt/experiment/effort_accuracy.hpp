#pragma once
// How accurate a search's simulated efforts are, measured on the best ones it ranks (`search
// --top`, Python's search(top=K); docs/architecture.md, "The effort's accuracy").
#include "modopt/experiment/run.hpp"
#include "modopt/search/search.hpp"
#include "modopt/simulation/simulator.hpp"

#include <string>
#include <vector>

namespace modopt::experiment {

// The relative accuracy of a simulated effort and where the number comes from.
struct EffortAccuracy {
  double relative = 0;
  std::string source;
  bool exact() const { return relative == 0; }  // equal efforts only tie, and the captions say "exact"
};
// Measured on `top` (least effort first) after the search: the best and the runner-up re-flown
// with the integrator refined (split and rk4: half the steps they took, Richardson-scaled;
// CVODE: both tolerances over 100), the larger relative difference (CVODE: twice it), at least 1e-11; infinite
// (every row a tie) when a re-flight does not complete. A wrench set's efforts: 0, exact (sums
// of exact allocations). Costs about four flights of the best.
EffortAccuracy effort_accuracy(const PreparedSearch& p, const simulation::Options& options,
                               const std::vector<search::Row>& top);

}  // namespace modopt::experiment
