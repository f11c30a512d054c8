#pragma once
// A task sampled by any planner, as CSV: a header naming the columns, then one row per sample.
//   t, x, y, z          required (s, m); the task starts at the first t
//   vx, vy, vz          optional, all three (m/s)
//   ax, ay, az          optional, all three, with the velocities (m/s²)
//   yaw                 optional (rad, not wrapped)
// Between samples: with accelerations a quintic Hermite, with velocities a cubic Hermite (the
// planner's own derivatives at every sample), else a C² cubic spline with not-a-knot ends
// (MATLAB's `spline`); yaw by the cubic spline. Lines starting with '#' and blank lines are skipped.
#include "modopt/trajectory.hpp"

#include <memory>
#include <string>

namespace modopt {

// Throws std::invalid_argument naming origin, the line and the column: a missing or unknown
// column, a field that is empty or not a finite decimal number, times that do not increase, or
// fewer than 2 samples.
std::unique_ptr<Trajectory> sampled_trajectory_from_csv(const std::string& text, const std::string& origin);

}  // namespace modopt
