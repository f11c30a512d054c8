#pragma once
// Structure design: for n modules and a task, which form and which configuration (the paper's
// future work, Sec. VI: "extend this study to the form configuration level"). The candidate forms
// are the fixed polyominoes of n cells (orientation matters: a task is not symmetric under
// rotation), filtered by the designer's constraints. Each form's configuration is found by the
// configuration searches of modopt::search, with the experiment's task and settings:
//   exact  every form, exhaustive search (exhaustive-rank under full_rank): every form x every
//          configuration, the ground truth (n <= 6 or 7 in minutes)
//   fast   every form screened (its least static surrogate, then along a trajectory flights of
//          its ceil(n/2) best by the surrogate: the form's score, screen.hpp), then guided search
//          on the forms in score order until no remaining form can win (docs/design.md)
//   local  beyond the enumerable sizes: the forms a local search over forms visits (local_search.
//          hpp) from the row-filled shapes and the best enumerated shapes grown, screened as in
//          fast mode, then searched as fast mode searches its forms
// One row per form searched, written as it is known to a stamped, resumable file
// (design_file.hpp); the ranking is those rows sorted by effort, so a resumed run ranks the same.
#include "modopt/design/candidates.hpp"
#include "modopt/experiment/experiment.hpp"
#include "modopt/form.hpp"
#include "modopt/outcome.hpp"
#include "modopt/polyomino.hpp"
#include "modopt/search/search.hpp"
#include "modopt/static_feasibility.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace modopt::design {

enum class Mode { exact, fast, local };
const char* to_string(Mode m);             // "exact", "fast", "local"
Mode parse_mode(const std::string& name);  // throws std::invalid_argument naming the known ones

// fast and local mode's defaults (docs/design.md): guided search on at most this many forms, and
// how far below the least ratio effort / score of the forms searched a remaining form's may lie
// along a trajectory (the score is a simulated effort there, so the ratio is at most 1).
constexpr long kDefaultFormBudget = 64;
constexpr double kDefaultScoreSlack = 1e-3;
// local mode: forms screened by the local search at most.
constexpr long kDefaultLocalBudget = 256;
// Beyond this, the forms (about 4^n) are not enumerable here (A001168: 36446 at n = 10).
constexpr int kMaxDesignModules = 12;
// local mode screens every configuration of each form it visits (2^n surrogates).
constexpr int kMaxLocalModules = 16;

struct Options {
  int modules = 0;
  Mode mode = Mode::exact;
  Constraints constraints;
  long form_budget = kDefaultFormBudget;    // fast, local: forms searched at most
  double score_slack = kDefaultScoreSlack;  // fast, local along a trajectory: see run_design
  long local_budget = kDefaultLocalBudget;  // local: forms the local search screens at most
  void validate() const;                    // throws std::invalid_argument naming the setting
  std::string describe() const;             // mode, its method and budget, the constraints: for the stamp
};

// One form's best configuration: `best` is the row (search/results_file.hpp) of its least-effort
// completing configuration, or, when none completed, of the run that flew longest (its outcome
// and reason say why it failed).
struct Design {
  long form_index = 0;      // position among the candidates, in enumeration order
  std::vector<Cell> cells;  // picture order (top row first), the order of the bits
  // fast, local: the form's least surrogate and its score (screen.hpp; N s, +inf: none feasible or
  // the probe did not complete); exact: NaN
  double surrogate = 0, score = 0;
  long configurations_considered = 0;  // by the form's search
  // The form's configurations flown, each once: its search's and (fast, local) its probe's, which
  // the search may fly again.
  long configurations_simulated = 0;
  double wall_time_s = 0;  // the form's whole search
  search::Row best;
  bool completed() const { return best.run.outcome == Outcome::completed; }
};

// Best first: completed before not, then least effort, then lowest form_index.
bool ranks_before(const Design& a, const Design& b);

struct Summary {
  std::vector<Design> ranked;  // every form searched (resumed and new), best first
  // The form first in the search order (fast, local: the best screened), searched or not: the
  // one a report names when no form was searched. Index -1 and no cells when there is none.
  long first_form_index = -1;
  std::vector<Cell> first_form_cells;
  long forms_candidate = 0;           // polyominoes that meet the constraints (local: the forms visited)
  long forms_screened = 0;            // fast, local: scored by the surrogate
  long forms_probed = 0;              // fast, local along a trajectory: forms probed (screen.hpp)
  long configurations_probed = 0;     // their probes' simulations (local: the seeds' too)
  long local_moves = 0;               // local: moves to a better neighbour
  long seed_forms_screened = 0;       // local: smaller forms screened for the seeds (local_search.hpp)
  long forms_searched = 0;            // rows
  long forms_resumed = 0;             // of forms_searched: taken from the results file
  long configurations_simulated = 0;  // every flight once: the rows' and the probes of forms not searched
  std::string stop_reason;            // fast, local: why the search stopped before the last form
  std::string local_stop_reason;      // local: why the descent over forms ended
  double screen_wall_time_s = 0;      // fast, local: the screening's (and descent's) share of wall_time_s
  double wall_time_s = 0;
  // When no form completed, why (docs/static_feasibility.md): the static bounds of the form
  // static_reasons_form_index, the first-ranked or, when none was searched, first_form; no
  // configuration of it meets them. Empty, and index -1, when a form completed (or there was none).
  std::vector<StaticShortfall> static_reasons;
  long static_reasons_form_index = -1;
};

struct Run {
  std::string out;  // results file (design_file.hpp); empty: none
  bool resume = false, overwrite = false;
  std::function<void(const Design&)> on_design;  // each new row once it is written
  std::function<void()> poll;                    // called between forms and while screening; may throw to stop
};

// The task, module parameters, payload and simulation settings are the experiment's (it has no
// form; its search.threads and search.rank_tol apply, its search.method is replaced by the
// mode's). A payload's masses must sit at cells (docs/design.md): those cells are required.
// Throws std::invalid_argument for bad input (before any file is touched), IoError for failed I/O,
// and what a callback throws (every row before it stays in the file).
Summary run_design(const experiment::Experiment& task, const Options& options, const Run& run = {});

}  // namespace modopt::design
