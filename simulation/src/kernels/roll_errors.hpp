#pragma once
// The split scheme's roll errors of a hold period (SplitStepper::advance_together) for kLanes
// lanes at once, one SIMD lane each, the lanes being configurations (BatchSimulator): the roll
// errors and rates at every substep's start, each substep moving them by the lane's exp(A hs),
// and the roll states at the period's end they give. Each lane is bit-identical to the scalar
// stepper's (begin's and write_end's operations in their order). Same conventions as
// node_sweep.hpp: plain arrays, no library call, one translation unit per level.
#include "node_sweep.hpp"

namespace modopt::simulation::kernels {

// Per module i and lane l at [i kLanes + l]: the roll φ_i, its rate and the set point φ_i* at
// the period's start. Per lane: exp(A hs). Idle lanes may hold anything.
struct RollErrorsInput {
  int modules = 0, substeps = 0;
  const double *roll = nullptr, *roll_rate = nullptr, *set_point = nullptr;
  double f00[kLanes], f01[kLanes], f10[kLanes], f11[kLanes];
};

// Per substep start s = 0 .. substeps: φ_i − φ_i* at errors[(2 n s + i) kLanes + l] and φ̇_i at
// errors[(2 n s + n + i) kLanes + l]. The period's end (s = substeps): φ_i* + its error at
// roll_end[i kLanes + l], and per lane zeros[l] = Σ_i (φ_i · 0 + φ̇_i · 0) of the end's rolls
// and rates in module order (0 exactly when all are finite). level must be supported() and not
// scalar.
void roll_errors(SimdLevel level, const RollErrorsInput& in, double* errors, double* roll_end, double* zeros);

}  // namespace modopt::simulation::kernels
