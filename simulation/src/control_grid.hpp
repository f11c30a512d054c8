#pragma once
// The times at which the closed loop samples its reference, written once for the Simulator,
// the split scheme and the reference table, which must reproduce them bit for bit.
#include <algorithm>

namespace modopt::simulation {

// Control steps of a run of duration_s at rate_hz (at least 1); throws std::invalid_argument
// beyond kMaxControlSteps.
long control_steps_for(double duration_s, double rate_hz);
// Control update j at t_j = j·dt; its hold period ends at min(t_{j+1}, tf).
inline double control_time(long j, double dt) { return j * dt; }
inline double period_end(long j, double dt, double tf) { return std::min((j + 1) * dt, tf); }
// Node m = 0 .. 2·substeps of a hold period from t in substeps of hs: node 0 is the start,
// 2s + 1 the middle and 2s + 2 the end of substep s.
inline double split_node_time(double t, double hs, int node) {
  if (node == 0) return t;
  const double ts = t + ((node - 1) / 2) * hs;
  return node % 2 ? ts + hs / 2 : ts + hs;
}

}  // namespace modopt::simulation
