#pragma once
// Static feasibility: what a task asks of the structure against what the modules can give (the
// allocation box of eq. (6), the roll limit and the rotors' thrust), without simulating
// (docs/static_feasibility.md). The demand is the wrench W* of eq. (1)-(2) at zero tracking error
// (the reference's own derivatives) at the control updates, or a wrench set's wrenches. Each
// bound is a necessary condition for the wrench to be delivered along the reference (the moment
// coupling is left out, so meeting them all does not mean that a configuration flies); a run may
// still complete past a bound by lagging the reference within the divergence thresholds. Used to
// say why nothing flew, in numbers.
#include "modopt/config.hpp"
#include "modopt/controller.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"

#include <limits>
#include <string>
#include <vector>

namespace modopt {

// The wrench a task asks at one instant, in S: (Fx, Fy, Fz, Mx, My, Mz).
struct DemandedWrench {
  double t_s = 0;  // time along the trajectory; a wrench set: the row number, from 1
  Vector6 wrench = Vector6::Zero();
};

// The demand of a trajectory, for the bounds' wording: accelerations (m/s², rad/s²) for a
// trajectory, forces and moments (N, N m) and row numbers for a wrench set.
enum class DemandKind { trajectory, wrench_set };

// W* at zero tracking error at t = 0, dt, 2 dt, ... and at the end (the instants the controller
// asks), dt = 1 / control rate; a task longer than kMaxDemandSamples steps is sampled at
// duration / kMaxDemandSamples instead, so memory stays bounded. Throws std::invalid_argument
// unless dt > 0.
constexpr long kMaxDemandSamples = 1000000;
std::vector<DemandedWrench> feed_forward_wrenches(const Structure& s, const ControllerGains& gains,
                                                  const Trajectory& trajectory, double dt_s);
// A wrench set's rows, numbered from 1.
std::vector<DemandedWrench> wrench_set_demand(const std::vector<Vector6>& wrenches);

// One bound the demand exceeds.
struct StaticShortfall {
  // "hover", "upward", "downward", "lateral x", "lateral y", "lateral x+y", "Mx", "My", "Mz"
  std::string quantity;
  std::string unit;  // of asked and available
  double asked = 0, available = 0;
  // A trajectory: the first instant beyond the bound (its runs stop there); a wrench set: the peak
  // row; NaN: all the time (hover), or a wrench set's module-count "lateral x+y" (two rows, both
  // in the message). The one-instant "lateral x+y" has its instant or row; its asked and available
  // are |Fx| + |Fy| (m/s^2 or N), or Fz when configuration k's thrust circles bind.
  double at_s = std::numeric_limits<double>::quiet_NaN();
  // "hover needs 0.172 N per rotor; rotor_force_max_n is 0.149 N"
  std::string message;
};

// What the lateral bounds take a module to give: plant, what it delivers, (Fl_i, Fz_i) =
// t (sin th, cos th) with 0 <= t <= 4 f_max and |th| <= phi_max (the plant clamps the roll; the
// ipopt-cone allocator's limits); allocation_box, the box of eq. (6), which is all that the
// box allocators check of a wrench set's rows (a row beyond the roll limit is allocated).
enum class Bounds { plant, allocation_box };

// Every bound that `demand` exceeds, in the order of the doc (hover first). k null: the bounds of
// the best configuration for each quantity (so no configuration meets a bound reported); else
// those of configuration k (its size must be s.size()). Empty when no bound is exceeded.
std::vector<StaticShortfall> static_shortfalls(const Structure& s, const std::vector<DemandedWrench>& demand,
                                               DemandKind kind, const Config* k = nullptr,
                                               Bounds bounds = Bounds::plant);

}  // namespace modopt
