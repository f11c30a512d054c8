#pragma once
// The evaluation engine every strategy shares: it evaluates a batch of configurations in order on
// several threads (one evaluator clone each) and emits canonical rows in batch order, so rows do
// not depend on the thread count. Rows already known (resume) are reused, and each distinct
// configuration counts once in the result. An exception in a worker or in on_row stops the batch:
// the workers are joined and the exception of the earliest failing item is rethrown, after every
// row before that item was emitted.
#include "modopt/search/search.hpp"

#include <chrono>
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
  // bounded: item j stops once its running effort exceeds the best complete effort before it.
  std::vector<Row> run(const std::vector<Config>& batch, bool skip_singular, bool bounded);
  void set_total(long total) { total_ = total; }
  Evaluator& evaluator() { return *evaluators_.front(); }
  Result& result() { return result_; }

 private:
  Row evaluate(Evaluator& ev, const Config& k, const std::string& bits, bool skip_singular, double bound,
               Evaluation& eval) const;
  void account(const Row& row);

  const Structure& s_;
  const Options& o_;
  std::chrono::steady_clock::time_point start_;
  std::vector<std::unique_ptr<Evaluator>> evaluators_;
  std::map<std::string, Row> known_;
  std::set<std::string> counted_;  // distinct configurations already in the result
  Result result_;
  double best_effort_;
  long done_ = 0, total_ = 0;
};

}  // namespace modopt::search
