#pragma once
// One vocabulary for "it ran, and this is what happened", from the allocation QP (eq. 6) through a
// closed-loop run to a row of a results file. Bad input is never an outcome: it throws
// std::invalid_argument before anything runs ("could not run" apart from "ran", as in OSQP).
// Every result starts as `not_run`, so nothing reads as a success before it ran.
#include <limits>
#include <string>
#include <vector>

namespace modopt {

enum class Outcome {
  not_run,             // nothing ran (the default of every result)
  completed,           // the allocation solved; the run flew the whole task
  infeasible,          // the allocation proved (a certificate) that the wrench cannot be produced
  iteration_limit,     // the allocation solver stopped at its iteration limit
  solver_failure,      // the allocation solver failed without an answer either way
  diverged,            // tracking error beyond the divergence thresholds
  integrator_failure,  // the integrator could not advance (step failure, non-finite state)
  stopped_at_bound,    // the running effort passed the search's bound (branch and bound)
  pruned_singular,     // a search skipped a singular configuration (rank S(k) < 6) unsimulated
  dock_overload,       // a dock's utilisation passed the simulation's dock_limit
};

// "not-run", "completed", "infeasible", ...: the names used in every file and message.
const char* to_string(Outcome o);
// Inverse of to_string; throws std::invalid_argument listing the known names.
Outcome parse_outcome(const std::string& name);
std::vector<Outcome> all_outcomes();

// What one run (a simulation, or a wrench set's allocations) reached.
struct RunSummary {
  Outcome outcome = Outcome::not_run;
  std::string reason;         // why, when not completed ("allocation infeasible at t = 1.23 s: ...")
  double time_reached_s = 0;  // simulated time reached (a wrench set: wrenches allocated)
  // One rule everywhere (results, --json, Python, files): a run has an effort only when it
  // completed, so the least effort can never be a run that stopped early. What a stopped run
  // had spent is its partial effort.
  double effort_n_s = std::numeric_limits<double>::quiet_NaN();          // ∫‖u‖₂dt; NaN unless completed
  double partial_effort_n_s = std::numeric_limits<double>::quiet_NaN();  // ∫‖u‖₂dt up to time_reached_s
  long steps = 0;  // control steps taken (a wrench set: wrenches allocated)
  // Margins of a simulated run up to time_reached_s, at its control updates, or of a wrench
  // set's static allocations (NaN: not measured, as for a run that stopped before its first
  // update; docs/results.md).
  double peak_rotor_use =
      std::numeric_limits<double>::quiet_NaN();  // max over rotors of f/f_max as commanded (> 1: saturated)
  double peak_roll_rad = std::numeric_limits<double>::quiet_NaN();  // max over modules of |φ_i|
  long saturated_rotor_updates = 0;  // rotors commanded outside [0, f_max] at control updates
  // Peak over docks of dock_utilisation (1: a dock opens); NaN unless the run computed dock loads.
  double peak_dock_utilisation = std::numeric_limits<double>::quiet_NaN();
  bool completed() const { return outcome == Outcome::completed; }
  void clear_margins() {
    peak_rotor_use = peak_roll_rad = peak_dock_utilisation = std::numeric_limits<double>::quiet_NaN();
    saturated_rotor_updates = 0;
  }
  // Sets the outcome and the efforts by that rule from the effort reached.
  void finish(Outcome o, double effort_reached) {
    outcome = o;
    partial_effort_n_s = effort_reached;
    effort_n_s = completed() ? effort_reached : std::numeric_limits<double>::quiet_NaN();
  }
};

}  // namespace modopt
