#pragma once
// Configuration searches (paper Sec. IV):
//   exhaustive        Alg. 1, all 2^n configurations in lexicographic order
//   subgroup          Alg. 3: from k = 0, subgroup by subgroup outside in, all 2^|G| settings each
//   exhaustive-rank, subgroup-rank   the same, singular configurations skipped unsimulated
//   exhaustive-bound  exact branch and bound: surrogate order, each run stops once its running
//                     effort exceeds the best complete effort before it in that order
//   guided, guided-rank  a start screened by the surrogate, sampled by coarse previews and
//                     picked by a local search on previews (the flight at 100 Hz), then best-first local search over
//                     single and mirror-pair flips, which goes on past local minima, within a hard budget of 6n
//                     configurations (Options::budget) (docs/guided.md); not exact
// Ties go to the lowest bit string. Rows are canonical, so the rows and the result are the same
// for every thread count (and every number of MPI ranks), and a resumed search ends exactly like
// an uninterrupted one. Exhaustive search streams: memory does not grow with 2^n (n ≤ 40), except
// exhaustive-bound's surrogate order, 16 bytes per configuration (n ≤ 28).
// A failure inside a worker (an exception) stops the search and is rethrown to the caller after
// every row before it has been delivered to on_row.
#include "modopt/rank.hpp"
#include "modopt/search/evaluator.hpp"
#include "modopt/search/failure_summary.hpp"
#include "modopt/static_feasibility.hpp"
#include "modopt/subgroups.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace modopt::search {

enum class Method { exhaustive, exhaustive_rank, exhaustive_bound, subgroup, subgroup_rank, guided, guided_rank };
const char* to_string(Method m);  // "exhaustive", "exhaustive-rank", ...
// Throws std::invalid_argument for an unknown name, listing the known ones.
Method parse_method(const std::string& name);
std::vector<Method> all_methods();
std::vector<std::string> method_names();
// What Result::configurations_total counts for m: "2^n: every configuration", ...
const char* configurations_total_meaning(Method m);
// True for the methods that are exact by construction (exhaustive, exhaustive-bound).
bool is_exact(Method m);
// True for the -rank methods, which skip configurations with rank(S(k)) < 6 without simulating.
bool prunes_singular(Method m);
// The three families: exhaustive, exhaustive-rank and exhaustive-bound visit all 2^n (Alg. 1);
// guided and guided-rank work within a budget.
bool is_exhaustive(Method m);
bool is_guided(Method m);

// One configuration considered: the summary of its run (run.effort_n_s is NaN unless completed),
// rank and wall time. The summary is a member, not a base, so that no Row is ever sliced to one.
struct Row {
  RunSummary run;
  std::string bits;
  int rank = 0;
  double wall_time_s = 0;
};

// done: the distinct configurations considered so far (as Result::configurations_considered
// counts them), of at most total; the last report of a search has done == total. Rows read back
// from a results file are reported together: exhaustive search's in one report before the first
// new row, subgroup's and guided's once per batch they are read in.
struct Progress {
  long done = 0, total = 0;
  long resumed = 0;                   // of done: rows taken from resume_rows / resume_from, not evaluated now
  std::optional<double> best_effort;  // none until a configuration completed
  std::string best_config;            // empty until then
  double elapsed_s = 0;
};

// A phase before the first row (guided: "screening", "coarse previews", "previews"), done of
// total in its own units (configurations screened or previewed, coarse previews' cost in flights).
struct PhaseProgress {
  const char* phase = "";
  double done = 0, total = 0;
  double elapsed_s = 0;  // since the search started
};

using RowVisitor = std::function<void(const Row&)>;
class RemoteWorkers;  // modopt/search/remote.hpp

// A guided budget past 2^30 configurations is a typo.
constexpr long kMaxBudget = 1000000000;

struct Options {
  Method method = Method::subgroup;
  int threads = 1;
  double rank_tol = kDefaultRankTol;  // rank(S(k)) from σ_i > rank_tol σ_max
  std::vector<Row> resume_rows;       // rows already known (from a results file)
  // The same, streamed (ResultsWriter::for_each_row), for files too large to hold: called once
  // with a visitor for every row in file order. Exhaustive methods need the rows to be a prefix
  // of their order (as they write it) and refuse a file that is not.
  std::function<void(const RowVisitor&)> resume_from;
  RemoteWorkers* remote = nullptr;         // evaluation in other processes (MPI ranks)
  std::function<void(const Row&)> on_row;  // each new row, in canonical order
  std::function<void(const Progress&)> on_progress;
  std::function<void(const PhaseProgress&)> on_phase;  // called on the calling thread
  // Called on the calling thread at least every 0.1 s of work that emits no rows (the surrogate
  // screening of guided and exhaustive-bound); an exception from it stops the search and is
  // rethrown (Ctrl-C in Python). Like on_row, it never changes a row.
  std::function<void()> poll;
  // guided and guided-rank: at most this many configurations are considered, fallback included
  // (0: 6n). Other methods refuse a budget.
  long budget = 0;
  // The settings (the rows, callbacks and remote workers are the run's, not the experiment's).
  template <class V>
  void visit(V& v) {
    v(choice(method, "method", "search method (Sec. IV)", &method_names, &parse_method));
    v(field(threads, "threads", "", "worker threads of this process; rows do not depend on it", Range::closed(1, 1024),
            /*stamped=*/false));
    v(field(rank_tol, "rank_tol", "", "rank(S(k)) counts singular values above rank_tol times the largest",
            Range::open(0.0, 1.0)));
    v(field(budget, "budget", "", "guided: configurations considered at most, fallback included (0: 6n)",
            Range::closed(0, double(kMaxBudget))));
  }
  // Every field's range, and a budget only for guided.
  void validate() const;
  // The settings that change rows (method, rank tolerance, a given budget) at full precision, for the stamp.
  std::string describe() const;
};

struct Result {
  Method method = Method::subgroup;
  std::string best_config;             // empty when no configuration completed
  std::optional<double> best_effort;   // none when no configuration completed
  ConfigCount configurations_total;    // the method's space: configurations_total_meaning(method)
  long configurations_considered = 0;  // rows
  long configurations_simulated = 0;   // evaluator runs (rows not pruned before simulating)
  long pruned_singular = 0, pruned_bound = 0;
  long control_steps = 0;  // canonical steps simulated (for the bound's savings)
  double wall_time_s = 0;
  std::string message;      // why best_config is empty, when the method can say
  FailureSummary failures;  // the rows that did not complete
  // When nothing completed: the task's demand beyond what any configuration can give
  // (Evaluator::static_shortfalls), the static reason in numbers; empty when none is exceeded.
  std::vector<StaticShortfall> static_reasons;
};

// guided's budget for n modules: Options::budget, or 6n when it is 0.
long guided_budget(const Options& options, int n);
// guided's work per configuration of its budget, in flights: the flight, its share of the coarse
// stage (1/3 of a flight) and of the previews (8/3 previews at about half a flight each).
double guided_flights_per_configuration();

// Throws std::invalid_argument when the method refuses a form of n modules (exhaustive search
// beyond 40, exhaustive-bound beyond 28), so a caller can refuse before it writes or estimates.
void check_search_size(Method method, int n);

Result run_search(const Structure& s, const Evaluator& prototype, const Options& options);

}  // namespace modopt::search
