#pragma once
// fast and local mode's screening of a form, in two stages:
//   surrogate  the least static surrogate (search::Evaluator::surrogate, the static effort of the
//              task's wrenches that guided search ranks by) over all configurations (the
//              full-rank ones under full_rank); +inf when none is feasible. For a wrench set the
//              surrogate is the effort itself, so it is the form's optimum and the screening ends.
//   probe      along a trajectory, the 2n configurations with the least surrogates (ties to the
//              lower index) are previewed (search::Evaluator::preview, the flight at a coarse
//              control rate, about half a flight), and the ceil(n/2) of least preview (ties:
//              surrogate order) are flown in closed loop: the least effort among them is a real
//              effort of the form, an upper bound on its optimum that carries the closed loop's
//              differences between forms, which the surrogate does not, and survives the
//              surrogate misordering a form's best configurations, as on a short aggressive
//              flight where the static effort misses what holding the path costs (docs/design.md).
// A form's score is its probe's effort (+inf when no probe completed) along a trajectory and its
// surrogate for a wrench set: the order in which forms are searched.
#include "modopt/experiment/experiment.hpp"
#include "modopt/form.hpp"
#include "modopt/payload.hpp"
#include "modopt/search/search.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace modopt::design {

struct Screening {
  double surrogate = 0;              // N s; +inf: no configuration is statically feasible
  std::optional<search::Row> probe;  // along a trajectory, when the surrogate is finite: the best probe
  long probes = 0;                   // configurations flown
  std::vector<std::string> probed;   // their bits: the form's search may fly them again
  double score() const;
};

// Configurations a form of n modules is probed with: ceil(n/2), the best by preview of
// preview_count(n) = 2n by surrogate.
int probe_count(int n);
int preview_count(int n);

// The structure of a candidate: the form with the task's module parameters and payload.
Structure candidate_structure(const experiment::Experiment& task, const Payload& payload, const Form& form);

Screening screen_form(const experiment::Experiment& task, const Payload& payload, const Form& form, bool full_rank);

// screen_form of every form on `threads` threads (the caller's among them, which calls poll
// between forms); the results do not depend on the thread count.
std::vector<Screening> screen_forms(const experiment::Experiment& task, const Payload& payload,
                                    const std::vector<Form>& forms, bool full_rank, int threads,
                                    const std::function<void()>& poll);

}  // namespace modopt::design
