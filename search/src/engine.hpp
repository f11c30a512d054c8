#pragma once
// The evaluation engine every strategy shares. It runs batches of configurations through the
// windowed pipeline (pipeline.hpp: local threads, one evaluator clone each, plus any
// RemoteWorkers) and emits canonical rows in batch order, so rows do not depend on the thread or
// rank count. Two kinds of batch:
//   run     small batches that may revisit configurations (subgroup, guided): rows already known
//           (resumed, or from an earlier batch) are reused, and each distinct configuration
//           counts once in the result; the engine remembers every row it has seen.
//   stream  every configuration once (exhaustive): positions are generated on demand and rows are
//           emitted and forgotten, so memory does not depend on the batch size; resumed rows must
//           be its first positions, which are counted and skipped. An evaluator that streams()
//           (the batched simulator) takes them one at a time, whenever one of its lanes is free.
// An exception in a worker or in on_row stops the batch: the workers are joined and the exception
// of the earliest failing item is rethrown, after every row before that item was emitted.
#include "modopt/search/search.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace modopt::search {

// e < best_e, ties to the lowest bit string.
bool better(double e, const std::string& bits, double best_e, const std::string& best_bits);

class Engine {
 public:
  Engine(const Structure& s, const Evaluator& prototype, const Options& options);
  Engine(Structure&&, const Evaluator&, const Options&) = delete;

  // Rows of `batch`, in order. skip_singular: rank-deficient configurations are not simulated.
  // lockstep: each local thread runs its share of the batch (at most the evaluator's batch_size())
  // in lockstep: the same rows, less CPU per run.
  std::vector<Row> run(const std::vector<Config>& batch, bool skip_singular, bool lockstep = false);
  // Positions 0..count-1, item(j) the configuration at j (called concurrently). bounded: item j
  // stops once its running effort exceeds the best complete effort before it.
  void stream(std::uint64_t count, const std::function<Config(std::uint64_t)>& item, bool skip_singular, bool bounded);
  // body(evaluator, j) for j in [0, count) on the local threads, each with its own evaluator,
  // `block` consecutive j at a time (1 for items as dear as a flight); the calling thread
  // meanwhile calls Options::poll (an exception from it stops the loop).
  void parallel_for(std::uint64_t count, const std::function<void(Evaluator&, std::uint64_t)>& body,
                    std::uint64_t block = 1024);
  // Options::poll, for strategies working on the calling thread.
  void poll() const {
    if (o_.poll) o_.poll();
  }
  const Options& options() const { return o_; }
  // Progress counts the distinct configurations considered (Result::configurations_considered),
  // of at most `total`; finish() makes the last report say the count reached.
  void set_total(long total) { total_ = total; }
  void finish();
  // Options::on_phase: how far a phase before the first row is (guided's screening and previews).
  void report_phase(const char* phase, double done, double total) const;
  Evaluator& evaluator() { return *evaluators_.front(); }
  std::size_t local_threads() const { return evaluators_.size(); }
  Result& result() { return result_; }

 private:
  void for_each_resumed(const RowVisitor& visit) const;
  // distinct: the row's configuration is counted in the result (not seen before).
  void account(const Row& row, bool distinct, bool resumed);
  void report();
  void report_resumed();  // the rows read back since the last report, in one report
  double elapsed_s() const;

  const Structure& s_;
  const Options& o_;
  std::chrono::steady_clock::time_point start_;
  std::vector<std::unique_ptr<Evaluator>> evaluators_;
  bool known_loaded_ = false;
  std::map<Config, Row> known_;  // run batches only
  std::set<Config> counted_;     // run batches only: configurations already in the result
  Result result_;
  long done_ = 0, resumed_ = 0, total_ = 0;
  bool unreported_ = false;  // rows read back not yet in a report
};

}  // namespace modopt::search
