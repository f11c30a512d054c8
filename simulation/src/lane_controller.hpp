#pragma once
// The control updates of BatchSimulator's lanes up to their allocations as one call of the
// controller's SIMD kernel (kernels/controller.hpp): the tracking check's arithmetic and the
// desired wrench of every lane, then each run's own check (its acos) and bookkeeping
// (ClosedLoopRun::update_to_allocation's), bit for bit.
#include "closed_loop_run.hpp"
#include "kernels/controller.hpp"

#include <vector>

namespace modopt::simulation {

class LaneController {
 public:
  // The runs' structure and gains; level as the lanes' split scheme (not scalar).
  LaneController(const Structure& s, const ControllerGains& gains, kernels::SimdLevel level);
  // update_to_allocation of runs[l] for every l in lanes, each after its begin_update:
  // going_on[l] is what it returns (false: the run has finished).
  void update(ClosedLoopRun* const* runs, const std::vector<int>& lanes, bool* going_on);
  // The lanes' rigid states, rolls and roll rates stay here, in lane layout, from the hold period
  // to the control update and the next period (SplitStepper::advance_together reads and writes
  // them): a lane is loaded after a period that advance_together took, and unloaded after its
  // run started or its state was advanced elsewhere (a lone lane's period, a declined one); the
  // update then gathers its rigid state, and advance_together its state, from its run's state().
  SplitStepper::LaneStates lane_states() { return {rigid_.data(), roll_.data(), roll_rate_.data(), loaded_}; }
  void set_loaded(int lane, bool loaded) { loaded_[lane] = loaded; }

 private:
  kernels::SimdLevel level_;
  kernels::ControllerInput in_;
  std::vector<double> rigid_;  // in lane layout (controller.hpp)
  // Each lane's reference is read where its run keeps it (its table's row or its own sample); a
  // lane that has not run yet reads this one.
  TrajectoryPoint idle_;
  std::vector<double> roll_, roll_rate_;  // module i of lane l at [i kLanes + l]
  bool loaded_[kernels::kLanes] = {};     // lane l of rigid_, roll_ and roll_rate_ holds its run's state()
  kernels::ControllerOutput out_;
};

}  // namespace modopt::simulation
