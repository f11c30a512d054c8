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

// A sequence of Engine batches, like the strategies of strategies.hpp. When nothing completes,
// Result::message says why.
void guided_search(const Structure& s, Engine& engine, bool skip_singular);

}  // namespace modopt::search
