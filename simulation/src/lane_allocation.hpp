#pragma once
// The allocations of BatchSimulator's lanes at one control update as lanes of one SIMD kernel
// call per part (kernels/box_interior.hpp): each lane's fast path of the active-set backend
// (allocation/interior_path.hpp) with its box and residual test; a lane whose test fails, or
// whose configuration has no fast path, takes its allocator's own solve_forces (the exact
// solver, with its certificates of infeasibility). Every result is solve_forces's bit for bit;
// where the fast path took both parts, the forces stay here (forces_in_lanes) and the run's
// allocation() holds only the status (Allocator::take_found). Of a lane's updates in a row that the
// fast path takes, only the first calls take_found: the later ones keep their λ here, and the
// allocator takes the last of them before its next exact solve, the only call that reads it (the
// run's next start resets it).
#include "closed_loop_run.hpp"
#include "kernels/box_interior.hpp"

#include <vector>

namespace modopt::simulation {

class LaneAllocation {
 public:
  // For allocators with an interior_path(); level as the lanes' split scheme (not scalar).
  LaneAllocation(int modules, kernels::SimdLevel level);
  // Lane `lane` has started a configuration: its fast path (null: none) into the lanes.
  void load(int lane, const allocation::InteriorPath* path);
  // The allocation of runs[l] for every l in lanes (each after its update_to_allocation).
  void allocate(ClosedLoopRun* const* runs, const std::vector<int>& lanes);
  // Whether lane l's last allocation is in the lanes rather than in its run's allocation().forces:
  // module i's Fy at lateral_forces()[i kLanes + l] and its Fz at vertical_forces()[i kLanes + l].
  bool forces_in_lanes(int lane) const { return in_lanes_[lane]; }
  const double* lateral_forces() const { return x_[1].data(); }
  const double* vertical_forces() const { return x_[0].data(); }

 private:
  int n_;
  kernels::SimdLevel level_;
  double lo_[2] = {}, hi_[2] = {}, residual_tol_[2] = {};
  bool has_path_[kernels::kLanes] = {};
  bool in_lanes_[kernels::kLanes] = {};
  // Lane l's run holds take_found's status since its last exact solve; and its allocator's warm
  // start lags behind the λ kept in kept_lambda_[p][r kLanes + l].
  bool taken_[kernels::kLanes] = {}, behind_[kernels::kLanes] = {};
  // Per part, in lane layout (box_interior.hpp): B, (BBᵀ)⁻¹, w, and the outputs x and λ.
  std::vector<double> b_[2], gram_inverse_[2], w_[2], x_[2], lambda_[2], kept_lambda_[2];
  double scale_[kernels::kLanes] = {};
  int accepted_[2][kernels::kLanes] = {};
  // The allocation of `run` in lane l that the fast path took for both parts (found).
  void take(int l, ClosedLoopRun& run, const allocation::InteriorFound found[2]);
  // Before lane l's exact solve: its allocator takes the last λ the fast path left it.
  void catch_up(int l, ClosedLoopRun& run);
};

}  // namespace modopt::simulation
