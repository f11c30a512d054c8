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
  // The lanes' rigid states stay here, in lane layout, from the control update to the hold
  // period and back (SplitStepper::advance_together reads and writes them): a lane gathers its
  // run's state() only when it is not loaded, that is after its run started or its state was
  // advanced elsewhere (a lone lane's period, a declined one).
  SplitStepper::RigidLanes rigid_lanes() { return {rigid_.data(), loaded_}; }
  void set_loaded(int lane, bool loaded) { loaded_[lane] = loaded; }

 private:
  kernels::SimdLevel level_;
  kernels::ControllerInput in_;
  std::vector<double> rigid_, reference_;  // in lane layout (controller.hpp)
  bool loaded_[kernels::kLanes] = {};      // lane l of rigid_ holds its run's state()
  kernels::ControllerOutput out_;
};

}  // namespace modopt::simulation
