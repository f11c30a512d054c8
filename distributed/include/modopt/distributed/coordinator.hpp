#pragma once
// Rank 0's side of a distributed search: the other ranks as search::RemoteWorkers.
//
// Load balancing is dynamic: a rank asks for work whenever it holds fewer than two chunks
// (one running, one queued), and rank 0 answers from the engine's queue with a chunk sized to
// about kChunkSeconds of that rank's threads at the mean cost measured so far, never more than
// 1/(2 × all threads) of what remains (guided self-scheduling, so the last chunks are small) nor
// a quarter of that rank's share of the engine's window (it holds two, and the emitter waits for
// the oldest position). In exhaustive search's lockstep batches a chunk holds at least one
// evaluator batch per thread (Evaluator::batch_size(), which a rank thread runs together) unless
// the tail is shorter, and whole batches. Configurations differ in cost by 100× (failed runs stop
// early), which a static split cannot absorb.
#include "modopt/distributed/session.hpp"
#include "modopt/search/remote.hpp"

#include <memory>
#include <string>
#include <vector>

namespace modopt::distributed {

class Outbox;

class Coordinator final : public search::RemoteWorkers {
 public:
  // Waits for every other rank's hello. task is null when this rank could not set up the
  // search: the coordinator then only releases the others (shutdown).
  Coordinator(const Session& session, const search::WorkerTask* task);
  ~Coordinator() override;  // shutdown()
  Coordinator(const Coordinator&) = delete;
  Coordinator& operator=(const Coordinator&) = delete;

  // Throws std::invalid_argument when a rank could not set up the search (with its message) or
  // set up a different one (naming the stamp field).
  void check() const;
  int threads() const override;
  void serve(search::WorkQueue& queue) override;
  // Ends every other rank, draining what they still send; idempotent, never throws.
  void shutdown() noexcept;

 private:
  struct Rank {
    int threads = 0, batch = 1;  // its threads; the items each evaluates at once in lockstep batches
    std::string stamp, error;
    bool wants_work = false;
    std::size_t outstanding = 0;  // items handed out in this batch, not yet back
  };
  std::size_t chunk_size(const search::WorkQueue& queue, const Rank& rank) const;
  const Session& session_;
  std::string stamp_;
  std::vector<Rank> ranks_;         // index = rank; ranks_[0] unused
  std::unique_ptr<Outbox> outbox_;  // grants keep their bytes until sent, across batches
  std::uint64_t batch_ = 0;
  bool shut_down_ = false;
};

}  // namespace modopt::distributed
