#pragma once
// The descent of local_search.hpp over screened forms, for run_design.
#include "modopt/design/local_search.hpp"
#include "screen.hpp"

#include <functional>
#include <string>
#include <vector>

namespace modopt::design {

struct Visited {
  std::vector<Form> forms;            // in the order screened (starts first)
  std::vector<Screening> screenings;  // one per form
  long moves = 0;
  long seed_forms_screened = 0, seed_configurations_probed = 0;  // seed_forms's, below n cells
  std::string stop_reason;                                       // why the descent ended
};

// The first row-filled start shape that meets the constraints, or else the first of
// constrained_starts; throws std::invalid_argument, naming the constraint, when no form meets them.
Form first_start(const Options& o);
// The descent from every start that meets the constraints (first_start's check first): the row-filled
// shapes and the seeds (seed_forms), best score first; constrained_starts too when none of those
// meets them. Every form visited meets them (visit filters the starts and the moves).
Visited descend(const experiment::Experiment& task, const Payload& payload, const Options& o,
                const std::function<void()>& poll);

}  // namespace modopt::design
