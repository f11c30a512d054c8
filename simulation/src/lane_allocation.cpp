#include "lane_allocation.hpp"

#include <limits>

namespace modopt::simulation {

constexpr int L = kernels::kLanes;

LaneAllocation::LaneAllocation(int modules, kernels::SimdLevel level) : n_(modules), level_(level) {
  for (int p = 0; p < 2; ++p) {  // zeros in idle lanes: finite
    b_[p].assign(3 * n_ * L, 0.0), gram_inverse_[p].assign(9 * L, 0.0), w_[p].assign(3 * L, 0.0);
    x_[p].assign(n_ * L, 0.0), lambda_[p].assign(3 * L, 0.0), kept_lambda_[p].assign(3 * L, 0.0);
  }
}

void LaneAllocation::load(int lane, const allocation::InteriorPath* path) {
  has_path_[lane] = path && path->part[0].gram_inverse && path->part[1].gram_inverse;
  taken_[lane] = behind_[lane] = false;
  if (!has_path_[lane]) return;
  for (int p = 0; p < 2; ++p) {
    const allocation::InteriorPart& part = path->part[p];
    lo_[p] = part.lo, hi_[p] = part.hi, residual_tol_[p] = part.residual_tol;  // the same for every configuration
    for (int e = 0; e < 3 * n_; ++e) b_[p][e * L + lane] = part.b[e];
    for (int e = 0; e < 9; ++e) gram_inverse_[p][e * L + lane] = part.gram_inverse[e];
  }
}

// A wrench with a NaN gives NaN forces, which the kernel refuses; one with an infinity but no NaN
// has an infinite scale. So a lane with a finite scale has a finite wrench, and any other goes
// to take_found, which refuses what is not finite.
inline void LaneAllocation::take(int l, ClosedLoopRun& run, const allocation::InteriorFound found[2]) {
  if (!taken_[l] || !(scale_[l] <= std::numeric_limits<double>::max())) {
    run.allocator().take_found(run.wrench(), found, run.allocation());
    taken_[l] = true, behind_[l] = false;
    return;
  }
  for (int p = 0; p < 2; ++p)
    for (int r = 0; r < 3; ++r) kept_lambda_[p][r * L + l] = lambda_[p][r * L + l];
  behind_[l] = true;
}

void LaneAllocation::allocate(ClosedLoopRun* const* runs, const std::vector<int>& lanes) {
  using allocation::InteriorPath;
  for (int l : lanes) {
    const Vector6& w = runs[l]->wrench();
    scale_[l] = w.cwiseAbs().maxCoeff();  // as ActiveSetAllocator's
    for (int r = 0; r < 3; ++r) {
      w_[0][r * L + l] = w[InteriorPath::kVerticalRows[r]];
      w_[1][r * L + l] = w[InteriorPath::kLateralRows[r]];
    }
  }
  for (int p = 0; p < 2; ++p) {
    kernels::BoxInteriorInput in;
    in.columns = n_;
    in.b = b_[p].data(), in.gram_inverse = gram_inverse_[p].data(), in.w = w_[p].data(), in.scale = scale_;
    in.lo = lo_[p], in.hi = hi_[p], in.residual_tol = residual_tol_[p];
    kernels::box_interior(level_, in, x_[p].data(), lambda_[p].data(), accepted_[p]);
  }
  for (int l : lanes) {
    ClosedLoopRun& run = *runs[l];
    in_lanes_[l] = false;
    if (!has_path_[l]) {
      run.allocate();  // the exact solver
      continue;
    }
    allocation::InteriorFound found[2];
    for (int p = 0; p < 2; ++p) {
      found[p].accepted = accepted_[p][l] != 0;
      found[p].x = x_[p].data() + l, found[p].lambda = lambda_[p].data() + l, found[p].stride = L;
    }
    in_lanes_[l] = found[0].accepted && found[1].accepted;
    if (in_lanes_[l]) {
      take(l, run, found);
      continue;
    }
    catch_up(l, run);
    run.allocator().solve_forces_found(run.wrench(), found, run.allocation());
  }
}

void LaneAllocation::catch_up(int l, ClosedLoopRun& run) {
  if (behind_[l]) {
    allocation::InteriorFound kept[2];
    for (int p = 0; p < 2; ++p)
      kept[p].accepted = true, kept[p].lambda = kept_lambda_[p].data() + l, kept[p].stride = L;
    run.allocator().take_found(run.wrench(), kept, run.allocation());
  }
  taken_[l] = behind_[l] = false;
}

}  // namespace modopt::simulation
