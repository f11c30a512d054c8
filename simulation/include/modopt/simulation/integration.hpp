#pragma once
// How the closed loop of paper Fig. 4 integrates the plant (Sec. II, with the roll PD and the
// mixer of eq. 7) between control updates: the scheme, the integrators' tolerances and steps,
// the split scheme's substeps, and the integrator built from them.
//
// The default is the split scheme with 2 RK4 steps per 200 Hz control period (exact roll loops;
// relative effort error against CVODE at rtol 1e-12 at most 3.5e-6 over 30 trajectories; about twice RK4's at h = 1.25
// ms, at a third of its cost; docs/architecture.md). The input jumps at every control update, so CVODE restarts at
// order 1 each period and costs 10-40x more for the same effort (see tests/unit/test_simulation.cpp and
// bench_simulation).
#include "modopt/integrators/integrator.hpp"
#include "modopt/module_control.hpp"
#include "modopt/simulation/plant_ode.hpp"
#include "modopt/simulation/scheme.hpp"

#include <memory>
#include <string>
#include <vector>

namespace modopt::simulation {

// RK4 steps the roll loop A = [[0, 1], [−kp, −kd]] with |λ|max h at most this (docs/architecture.md,
// "Stiff roll loops"): the defaults (a double root at −120 1/s, h = 1.25 ms) take 0.15 and keep
// their steps; RK4's stability ends near 2.8. At 0.3, roll.kp 1e5 flies within 2.7e-5 of CVODE
// at rtol 1e-11 (2.2e-4 at the 0.4 it took before).
constexpr double kRollStepBound = 0.3;
constexpr int kMostSplitSubsteps = 1000;  // split_substeps' range

// |λ|max of the roll loop's A (1/s), without overflow for any positive gains.
double roll_loop_rate(const RollGains& g);

struct IntegratorOptions {
  Scheme scheme = Scheme::split;
  // Tolerances and steps. The scheme sets the kind, method, linear solver and iteration; the
  // split scheme takes a period in which a rotor saturates by RK4 with these settings.
  integrators::Options settings;
  int split_substeps = 2;  // split: RK4 steps of the rigid body per hold period
  // |λ|max h of the roll loop that RK4's steps keep to. Not a user setting: guided's previews,
  // reduced flights that only rank, take 0.6 (their 5 ms steps at the default gains).
  double roll_step_bound = kRollStepBound;
  template <class V>
  void visit(V& v) {
    v(choice(scheme, "integrator", "how the plant is integrated between control updates", &scheme_names,
             &parse_scheme));
    settings.visit(v);
    v(field(split_substeps, "split_substeps", "", "split: rigid-body RK4 steps per control period",
            Range::closed(1, kMostSplitSubsteps)));
  }
  void validate() const { check_ranges(*this); }
  // The effective integrator, every number at full precision (it stamps results files), e.g.
  // "split substeps=2 (rk4 h=0.00125 where rotors saturate)".
  std::string describe() const;
  // The integrator of the full right-hand side: the scheme's own, or the split scheme's RK4.
  integrators::Options full_rhs() const;
  // full_rhs with the RK4 step the roll loop of `gains` allows: rk4_step_s, or the longest step
  // with |λ|max h <= roll_step_bound when that is shorter.
  integrators::Options full_rhs(const RollGains& gains) const;
  // That step (s).
  double rk4_step_for(const RollGains& gains) const;
  // Throws std::invalid_argument naming the gains when the scheme takes RK4 steps (split, rk4)
  // and the step the gains allow is below kMinRk4Step: such a roll loop is not integrated.
  void refuse_unresolvable(const RollGains& gains) const;
};

// Whether `scheme` uses the field of IntegratorOptions::visit named `name`; one it does not use
// would change nothing.
bool scheme_uses(Scheme scheme, const std::string& name);
// Throws std::invalid_argument for the first of `given` (field names) that `scheme` does not use,
// e.g. "rel_tol is not used by integrator split; it applies to the cvode integrators". The command
// line and Python refuse such a setting instead of silently dropping it.
void refuse_unused(Scheme scheme, const std::vector<std::string>& given);

// The chosen scheme's integrator for ode's plant; it keeps a reference to ode.
std::unique_ptr<integrators::Integrator> make_plant_integrator(PlantOde& ode, const IntegratorOptions& options);

}  // namespace modopt::simulation
