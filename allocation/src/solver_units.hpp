#pragma once
// The units in which eq. (6) goes to a solver whose tolerances are absolute (Ipopt; the dual
// active set of the cone's certificate). The QP is homogeneous in forces, wrench and limits, so
// dividing them by one force unit leaves its answer; the unit follows the wrench's size, between
// the rounding of the structure's largest thrust and one module's thrust (4 f_max), so that a
// 1000 kg module's wrench reaches the solver in the numbers of a 40 g one's: with the unit capped
// at 1 N, Ipopt failed on the x25000 robot (search direction too small at t = 0.04 s along
// lissajous) and on 28 of 120 random wrenches at f_max 1e5 N.
#include "modopt/allocation/allocator.hpp"

#include <algorithm>

namespace modopt::allocation {

// The longest moment arm of A in metres (its largest moment-row entry), 1 for a structure with none.
inline double moment_arm(const Matrix6X& a) {
  const double arm = a.bottomRows(3).cwiseAbs().maxCoeff();
  return arm > 0 ? arm : 1.0;
}

// Newtons per unit: the wrench's size (its forces, and its moments over the longest arm), within
// [residual_floor, one module's thrust].
inline double solver_force_unit(const ForceLimits& limits, const Matrix6X& a, const Vector6& w) {
  const double size = std::max(w.head<3>().cwiseAbs().maxCoeff(), w.tail<3>().cwiseAbs().maxCoeff() / moment_arm(a));
  return std::clamp(size, residual_floor(limits, a), std::max(limits.fz_max, limits.thrust_max));
}

}  // namespace modopt::allocation
