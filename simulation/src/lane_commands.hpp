#pragma once
// The module commands of BatchSimulator's lanes at one control update, from their completed
// allocations, as one call of the roll set points' SIMD kernel (kernels/roll_set_points.hpp)
// over every module of every lane: ModuleCommand::for_force's commands, bit for bit.
#include "closed_loop_run.hpp"
#include "kernels/roll_set_points.hpp"

#include <vector>

namespace modopt::simulation {

class LaneCommands {
 public:
  // level as the lanes' split scheme (not scalar).
  LaneCommands(int modules, double roll_limit_rad, kernels::SimdLevel level);
  // The commands of runs[l] for every l in lanes, each after a completed allocation.
  void set(ClosedLoopRun* const* runs, const std::vector<int>& lanes);

 private:
  int n_;
  double roll_limit_rad_;
  kernels::SimdLevel level_;
  // Module i of the k-th lane of `lanes` at [k n + i], padded to whole registers.
  std::vector<double> fy_, fz_, roll_, sin_roll_, cos_roll_;
  std::vector<int> exact_;
};

}  // namespace modopt::simulation
