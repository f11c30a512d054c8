#pragma once
// The module commands of BatchSimulator's lanes, held in lane layout from one control update to
// the hold period that reads them (SplitStepper::advance_together): at each update, one call of
// the roll set points' SIMD kernel (kernels/roll_set_points.hpp) over every module of every
// lane, ModuleCommand::for_force's commands bit for bit. A run's own ModuleCommands are written
// only where the scalar code reads them (write_back).
#include "closed_loop_run.hpp"
#include "kernels/roll_set_points.hpp"
#include "lane_allocation.hpp"
#include "split_stepper.hpp"

#include <cstdint>
#include <vector>

namespace modopt::simulation {

class LaneCommands {
 public:
  // level as the lanes' split scheme (not scalar).
  LaneCommands(int modules, double roll_limit_rad, kernels::SimdLevel level);
  // Into lane l, for every l in lanes: the commands of runs[l]'s completed allocation, its
  // forces read from `allocation` where they are in its lanes (LaneAllocation::forces_in_lanes;
  // null: none are).
  void set(ClosedLoopRun* const* runs, const std::vector<int>& lanes, const LaneAllocation* allocation);
  // Into lane l: commands a run set itself (ClosedLoopRun::update's).
  void hold(int lane, const std::vector<ModuleCommand>& commands);
  // Lane l's commands into a run's.
  void write_back(int lane, std::vector<ModuleCommand>& commands) const;
  SplitStepper::LaneCommandArrays arrays() const {
    return {fy_.data(), fz_.data(), roll_.data(), sin_roll_.data(), cos_roll_.data()};
  }

 private:
  int n_;
  double roll_limit_rad_;
  kernels::SimdLevel level_;
  // Module i of lane l at [i kLanes + l] (lanes without commands hold finite leftovers).
  std::vector<double> fy_, fz_, roll_, sin_roll_, cos_roll_;
  std::vector<int> exact_;
  // Where the kernel's sine and cosine are not the roll's (exact_ 0): std::sin and std::cos of
  // the roll, as for_force takes them (with_roll); for the rolls a clamp or a zero force gives,
  // ±limit and ±0, computed once.
  void take_sin_cos(int e);
  static constexpr int kFixedRolls = 4;
  std::uint64_t fixed_roll_bits_[kFixedRolls];
  double fixed_sin_[kFixedRolls], fixed_cos_[kFixedRolls];
};

}  // namespace modopt::simulation
