#pragma once
// The search strategies of paper Sec. IV, each a sequence of Engine batches.
#include "engine.hpp"

namespace modopt::search {

// Alg. 1 over all 2^n configurations (n ≤ 40), streamed in lexicographic order. bounded: exact
// branch and bound in the order of the evaluator's surrogate (ties: lowest bits), which is held:
// 16 bytes per configuration (n ≤ 28; 16 MiB at n = 20, 256 MiB at 24).
void exhaustive_search(const Structure& s, Engine& engine, bool skip_singular, bool bounded);
// Alg. 3 with the subgroups of Alg. 2: from k = 0, each subgroup's 2^|G| settings with the other
// bits fixed, keeping the least-effort completing setting (none: the bits stay).
void subgroup_search(const Structure& s, Engine& engine, bool skip_singular);
// Not in the paper: a start screened by the surrogate and picked by a local search on the
// evaluator's previews, then best-first local search over single and mirror-pair flips, within
// a hard budget of guided_budget(options, n) configurations, fallback included
// (docs/guided.md). When nothing completes, Result::message says why.
void guided_search(const Structure& s, Engine& engine, bool skip_singular);

}  // namespace modopt::search
