#pragma once
// One engine batch as a bounded pipeline. Positions [first, end) are evaluated by the local
// threads (one evaluator clone each) and by RemoteWorkers, and emitted in position order on the
// calling thread. No item is taken more than `window` positions ahead of the emitter
// (kWindowPerThread, remote.hpp, per local or remote thread), so memory is O(threads × window) whatever the
// batch size.
//
// Bounded batches (exhaustive-bound): item j runs with the best complete effort known before it,
// which is never below B_j, the best complete effort before j in canonical order; at emission its
// row is rewritten against B_j from its effort curve, so rows do not depend on timing or place.
#include "modopt/search/remote.hpp"

#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace modopt::search {

struct BatchSpec {
  std::uint64_t first = 0, end = 0;
  std::function<Config(std::uint64_t)> config;     // the item at a position; called concurrently
  std::function<const Row*(std::uint64_t)> known;  // its row if known already (then not evaluated)
  bool skip_singular = false, bounded = false;
  // Local threads, and the threads of remote workers, take the evaluator's batch_size()
  // positions at a time (exhaustive search: many items, taken in order; guided: each local
  // thread its share of a small batch); otherwise one at a time.
  bool lockstep = false;
  std::size_t lockstep_at_most = 0;  // with lockstep: at most this many at a time (0: batch_size())
  // With lockstep, local threads whose evaluator streams() take one item at a time as its lanes
  // free, each with the best bound known then, instead of batches whose last runs leave lanes
  // idle (exhaustive search: many items, taken in order). Not with RemoteWorkers: then every
  // thread runs batches, as the ranks do.
  bool refill = false;
  double bound = std::numeric_limits<double>::infinity();  // B_first, from resumed rows
};

// emit(position, row, fresh): fresh rows were evaluated now, the others came from `known`.
using EmitRow = std::function<void(std::uint64_t, const Row&, bool)>;

// Throws the exception of the earliest failing item (or of emit) after every row before it was
// emitted; the threads are joined first.
void run_batch(const Structure& s, double rank_tol, std::vector<std::unique_ptr<Evaluator>>& evaluators,
               RemoteWorkers* remote, const BatchSpec& spec, const EmitRow& emit);

}  // namespace modopt::search
