#pragma once
// Configuration searches (paper Sec. IV):
//   exhaustive        Alg. 1, all 2^n configurations in lexicographic order
//   subgroup          Alg. 3: from k = 0, subgroup by subgroup outside in, all 2^|G| settings each
//   exhaustive-rank, subgroup-rank   the same, singular configurations skipped unsimulated
//   exhaustive-bound  exact branch and bound: surrogate order, each run stops once its running
//                     effort exceeds the best complete effort before it in that order
// Ties go to the lowest bit string. Rows are canonical, so the rows and the result are the same
// for every thread count, and a resumed search ends exactly like an uninterrupted one.
#include "modopt/search/evaluator.hpp"
#include "modopt/subgroups.hpp"

#include <functional>
#include <string>
#include <vector>

namespace modopt::search {

struct Row {
  std::string bits;
  int rank = 0;
  RowStatus status = RowStatus::evaluated;
  double effort = 0;
  double time_reached_s = 0;
  long steps = 0;
  double wall_time_s = 0;
};

struct Progress {
  long done = 0, total = 0;
  double best_effort = 0;
  std::string best_config;
  double elapsed_s = 0;
};

struct Options {
  std::string method = "subgroup";
  int threads = 1;
  double rank_tol = 1e-9;
  std::vector<Row> resume_rows;                 // rows already known (from a results file)
  std::function<void(const Row&)> on_row;       // each new row, in canonical order
  std::function<void(const Progress&)> on_progress;
  void validate() const;
};

struct Result {
  std::string method;
  std::string best_config;                // empty when no configuration completed
  double best_effort = 0;
  std::string configurations_total;       // 2^n, or Σ 2^|G| for SubGroup (the paper's count)
  long configurations_considered = 0;     // rows
  long configurations_simulated = 0;      // evaluator runs (rows not pruned before simulating)
  long pruned_singular = 0, pruned_bound = 0;
  long control_steps = 0;                 // canonical steps simulated (for the bound's savings)
  double wall_time_s = 0;
};

std::vector<std::string> method_names();
Result run_search(const Structure& s, const Evaluator& prototype, const Options& options);

}  // namespace modopt::search
