#include "modopt/outcome.hpp"

#include "modopt/params.hpp"

#include <stdexcept>

namespace modopt {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::not_run: return "not-run";
    case Outcome::completed: return "completed";
    case Outcome::infeasible: return "infeasible";
    case Outcome::iteration_limit: return "iteration-limit";
    case Outcome::solver_failure: return "solver-failure";
    case Outcome::diverged: return "diverged";
    case Outcome::integrator_failure: return "integrator-failure";
    case Outcome::stopped_at_bound: return "stopped-at-bound";
    case Outcome::pruned_singular: return "pruned-singular";
    case Outcome::dock_overload: return "dock-overload";
  }
  return "?";
}

std::vector<Outcome> all_outcomes() {
  return {Outcome::not_run,         Outcome::completed,    Outcome::infeasible,         Outcome::iteration_limit,
          Outcome::solver_failure,  Outcome::diverged,     Outcome::integrator_failure, Outcome::stopped_at_bound,
          Outcome::pruned_singular, Outcome::dock_overload};
}

Outcome parse_outcome(const std::string& name) {
  std::vector<std::string> names;
  for (Outcome o : all_outcomes()) {
    if (name == to_string(o)) return o;
    names.push_back(to_string(o));
  }
  throw std::invalid_argument("unknown outcome '" + name + "' (known: " + join_names(names) + ")");
}

}  // namespace modopt
