#pragma once
// Guided search, not in the paper: a start screened by the surrogate, sampled by coarse
// previews and picked by a local search on the evaluator's previews, then best-first local search over single and
// mirror-pair flips, within a hard budget of guided_budget(options, n) configurations, fallback included
// (docs/guided.md).
#include "engine.hpp"

namespace modopt::search {

// The revision of guided's rules, in its results' stamp: a rule that changes which configurations
// guided flies raises it, so a file written under other rules does not resume into a mix of both
// (6: docs/guided.md's sixth part; 7: guided-rank's coarse spread is guided's without the singular).
constexpr int kGuidedRules = 7;

// The budget's shares (guided_flights_per_configuration): the preview search's 8 previews per 3
// of the budget, the coarse stage's 1 flight per 3, and a preview's cost in flights
// (docs/guided.md: 0.54 of a flight on the benchmark's tasks).
constexpr long kPreviewsPerThreeBudget = 8;
constexpr double kCoarseFlightsPerThreeBudget = 1;
constexpr double kPreviewCost = 0.54;

// A sequence of Engine batches, like the strategies of strategies.hpp. When nothing completes,
// Result::message says why.
void guided_search(const Structure& s, Engine& engine, bool skip_singular);

}  // namespace modopt::search
