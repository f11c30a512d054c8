// effort_accuracy: the effort's error measured on the best configurations themselves, by
// re-flying them with the integrator refined (docs/architecture.md, "The effort's accuracy").
#include "modopt/experiment/effort_accuracy.hpp"

#include "modopt/config.hpp"
#include "modopt/params.hpp"
#include "modopt/simulation/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace modopt::experiment {
namespace {

// err(h) ≈ |E(h) − E(h/2)| · 2^p/(2^p − 1) for a method of order p: an estimate, a bound for
// p >= 2. RK4 is of order 4 on smooth flights, but a rotor's saturation switching inside a step
// lowers it: on stiffroll at 1 kHz the error fell 3.2e-4, 4.2e-5, 1.4e-5, 2.3e-6 at steps of 0.3,
// 0.15, 0.075, 0.0375 ms, one halving at order 1.6, where 4/3 falls about 11 % short.
constexpr double kHalvingFactor = 4.0 / 3;
// CVODE refined: both tolerances divided by this, not below the ranges' least; twice the
// difference as the error, since CVODE's error does not fall by exactly the divisor (at rtol
// 1e-8 on rect:2x3 the difference to rtol 1e-10 was 0.97 of the error against rtol 1e-11).
constexpr double kToleranceDivisor = 100, kToleranceFactor = 2;
constexpr double kTightestRelTol = integrators::kTightestRelTol, kTightestAbsTol = integrators::kTightestAbsTol;
// Two CVODE runs at rtol 1e-12 and 1e-13 differ by up to 1e-11: no effort is stated closer.
constexpr double kLeastAccuracy = 1e-11;

struct Refinement {
  simulation::Options options;
  double factor;             // the difference times this bounds the error
  std::string what, scaled;  // the refined settings, and how the difference becomes the error
};

Refinement refinement_of(simulation::Options o) {
  using simulation::Scheme;
  o.time_phases = false;
  simulation::IntegratorOptions& i = o.integrator;
  if (i.scheme != Scheme::split && i.scheme != Scheme::rk4) {
    i.settings.rel_tol = std::max(i.settings.rel_tol / kToleranceDivisor, kTightestRelTol);
    i.settings.abs_tol = std::max(i.settings.abs_tol / kToleranceDivisor, kTightestAbsTol);
    return {o, kToleranceFactor,
            "rtol " + format_number(i.settings.rel_tol) + " and atol " + format_number(i.settings.abs_tol),
            "twice the difference as the error"};
  }
  const double period = 1 / o.control_rate_hz;
  const double h = period / static_cast<double>(integrators::rk4_steps(period, i.rk4_step_for(o.roll_gains)));
  i.settings.rk4_step_s = h / 2;
  std::string what = "RK4 steps of " + format_number(h / 2) + " s (half the " + format_number(h) + " s taken)";
  if (i.scheme == Scheme::split) {
    const int most = simulation::kMostSplitSubsteps;
    what = std::to_string(std::min(2 * i.split_substeps, most)) + " substeps and " + what;
    if (2 * i.split_substeps > most) what += "; the split periods' substeps not halved, their error not in it";
    i.split_substeps = std::min(2 * i.split_substeps, most);
  }
  return {o, kHalvingFactor, what, "|E(h) - E(h/2)| x 4/3 as the error (Richardson for order 2 and up, an estimate)"};
}

EffortAccuracy unmeasured(const std::string& why) {
  return {std::numeric_limits<double>::infinity(), "not measured: " + why};
}

}  // namespace

EffortAccuracy effort_accuracy(const PreparedSearch& p, const simulation::Options& options,
                               const std::vector<search::Row>& top) {
  if (!p.trajectory) return {0, "a wrench set's effort is the sum of its wrenches' exact allocations"};
  if (top.empty()) return unmeasured("no configuration completed");
  Refinement r;
  try {
    r = refinement_of(options);
    r.options.validate();
  } catch (const std::invalid_argument& e) {
    return unmeasured(std::string("the refined flight is out of range (") + e.what() + ")");
  }
  double relative = kLeastAccuracy;
  std::string flown;
  simulation::Simulator sim(*p.structure, *p.trajectory, r.options);
  for (std::size_t i = 0; i < std::min<std::size_t>(2, top.size()); ++i) {
    const search::Row& row = top[i];
    const simulation::Result fine = sim.run(parse_config(row.bits, p.structure->size()));
    if (!fine.completed())
      return unmeasured(row.bits + " re-flown with " + r.what + " ended " + to_string(fine.outcome));
    const double effort = row.run.effort_n_s;
    relative = std::max(relative, r.factor * std::abs(effort - fine.effort_n_s) / effort);
    flown += (flown.empty() ? "" : " and ") + row.bits;
  }
  return {relative, "measured: " + flown + " re-flown with " + r.what + ", " + r.scaled + ", the larger; at least " +
                        format_number(kLeastAccuracy)};
}

}  // namespace modopt::experiment
