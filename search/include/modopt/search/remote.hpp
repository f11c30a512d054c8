#pragma once
// Evaluation outside the searching process (modopt's MPI driver implements it). The engine
// offers the items of each batch to RemoteWorkers through a WorkQueue; they are evaluated
// elsewhere with evaluate_row (evaluate_row.hpp) and handed back raw. The engine canonicalises and emits them like
// its own rows, so rows and result do not depend on where an item was evaluated. Nothing here
// knows MPI.
#include "modopt/search/search.hpp"

#include <cstdint>
#include <exception>
#include <limits>
#include <string>
#include <vector>

namespace modopt::search {

// The engine takes no item more than this many positions per worker thread (its own and the
// remote ones) ahead of the last row it emitted.
constexpr std::size_t kWindowPerThread = 64;

// What a process evaluating for another one works with: its own structure and evaluator, set up
// from the same inputs, the rank tolerance, its threads, and the stamp (make_stamp) both share.
struct WorkerTask {
  const Structure* structure = nullptr;
  const Evaluator* evaluator = nullptr;
  double rank_tol = 0;
  int threads = 1;
  std::string stamp;
};

// One batch, as the engine hands it out.
class WorkQueue {
 public:
  struct Item {
    std::uint64_t position = 0;  // in the batch's canonical order
    Config config;
  };
  struct Chunk {
    std::vector<Item> items;                                 // increasing positions
    double bound = std::numeric_limits<double>::infinity();  // a complete effort before the first item: valid for all
  };
  virtual ~WorkQueue() = default;
  virtual bool skip_singular() const = 0;
  virtual bool bounded() const = 0;
  // Exhaustive search's batches: a worker may take the evaluator's batch_size() items of a chunk
  // at a time and evaluate them together (evaluate_rows) with the bound known before the first,
  // as the engine's own threads do; otherwise one item at a time.
  virtual bool lockstep() const = 0;
  virtual int local_threads() const = 0;
  // Up to `max` items not taken yet; none while the engine's window is full. Never blocks.
  virtual Chunk take(std::size_t max) = 0;
  // Items not taken yet (0 once the batch is stopping).
  virtual std::uint64_t remaining() const = 0;
  // The batch ends early (a failure): return without waiting for deliveries.
  virtual bool stopping() const = 0;
  // Mean wall time of the rows evaluated so far in this batch (0 before the first).
  virtual double mean_item_seconds() const = 0;
  // The best complete effort emitted so far: a valid bound for every item not yet delivered.
  virtual double incumbent() const = 0;
  virtual void deliver(std::uint64_t position, Row row, Evaluation eval) = 0;
  // The item at `position` failed: the batch stops after every row before it is emitted.
  virtual void fail(std::uint64_t position, std::exception_ptr error) = 0;
};

class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  // Worker threads elsewhere (they widen the engine's window).
  virtual int threads() const = 0;
  // Serves one batch, on a thread of its own: returns once nothing remains to take and every
  // item it took is delivered or failed, or at once when the queue is stopping.
  virtual void serve(WorkQueue& queue) = 0;
};

}  // namespace modopt::search
