#pragma once
// A configuration's row as any worker computes it, here or in another process (remote.hpp),
// before the engine canonicalises it against the bound.
#include "modopt/search/evaluator.hpp"
#include "modopt/search/search.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace modopt::search {

// The rank, then the evaluator's run (skipped when skip_singular and the rank is < 6).
Row evaluate_row(const Structure& s, Evaluator& ev, const Config& k, bool skip_singular, double bound, double rank_tol,
                 Evaluation& eval);
// evaluate_row of every configuration, in order, all with `bound`: the runs of those not skipped
// through one Evaluator::evaluate_batch. A row's wall time is its share of the whole.
std::vector<Row> evaluate_rows(const Structure& s, Evaluator& ev, const std::vector<Config>& ks, bool skip_singular,
                               double bound, double rank_tol, std::vector<Evaluation>& evals);
// evaluate_row of configurations as they come (take, as Evaluator::evaluate_stream's), each with
// its own bound, the runs through one Evaluator::evaluate_stream; done(id, row, evaluation) as
// each row is made, in any order. A row's wall time is the time since the row before it.
using RowDone = std::function<void(std::uint64_t id, Row&& row, Evaluation&& eval)>;
void evaluate_row_stream(const Structure& s, Evaluator& ev, bool skip_singular, double rank_tol,
                         const Evaluator::TakeItem& take, const RowDone& done);

}  // namespace modopt::search
