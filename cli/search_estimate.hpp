#pragma once
// How long a search will take, told before it starts: the configurations it will evaluate times
// the mean cost of a few evaluated now the way the method evaluates them (exhaustive search
// streamed through the evaluator's lanes, subgroup one at a time, guided in lockstep batches;
// spread over the configuration space, so that cheap failures and full flights both count), over
// the workers.
#include "modopt/search/search.hpp"

#include <string>

namespace modopt::cli {

struct SearchEstimate {
  double configurations = 0;  // still to evaluate
  double seconds_each = 0;    // measured on one worker (guided: its previews' share included)
  int workers = 1;            // guided: 1 (search_estimate.cpp)
  bool bounded = false;       // exhaustive-bound: timed with every run flown to its end
  double seconds() const { return configurations * seconds_each / workers; }
};

// `resumed`: rows already in the results file. Sampling stops early once the search is sure to
// take less than announce_s.
SearchEstimate estimate_search(const Structure& s, const search::Evaluator& evaluator, const search::Options& o,
                               long resumed, int workers, double announce_s);

// "about 30 s: 16384 configurations at 1.83 ms each on 1 worker".
std::string estimate_text(const SearchEstimate& e);
// "42 s", "3.5 min", "2.1 h", "3.0 days".
std::string duration_text(double seconds);

}  // namespace modopt::cli
