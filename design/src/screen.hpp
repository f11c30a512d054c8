#pragma once
// fast mode's screening: each form's score is the least static surrogate (search::Evaluator::
// surrogate, the static effort of the task's wrenches that guided search ranks by) over all of
// its configurations (the full-rank ones under full_rank); +inf when none is feasible. For a
// wrench set the surrogate is the effort itself, so the score is the form's optimum.
#include "modopt/experiment/experiment.hpp"
#include "modopt/form.hpp"

#include <functional>
#include <vector>

namespace modopt::design {

// One score per form, computed on `threads` threads (the caller's among them, which calls poll
// between forms); the scores do not depend on the thread count.
std::vector<double> screen_forms(const experiment::Experiment& task, const std::vector<Form>& forms, bool full_rank,
                                 int threads, const std::function<void()>& poll);

}  // namespace modopt::design
