#pragma once
// How long a search will take, told before it starts: the configurations it will evaluate times
// the mean cost of a few evaluated now (spread over the configuration space, so that cheap
// failures and full flights both count), over the workers.
#include "modopt/search/search.hpp"

namespace modopt::cli {

struct SearchEstimate {
  double configurations = 0;  // still to evaluate
  double seconds_each = 0;    // measured on one worker
  int workers = 1;
  double seconds() const { return configurations * seconds_each / workers; }
};

// `resumed`: rows already in the results file. Sampling stops early once the search is sure to
// take less than announce_s.
SearchEstimate estimate_search(const Structure& s, const search::Evaluator& evaluator, const search::Options& o,
                               long resumed, int workers, double announce_s);

}  // namespace modopt::cli
