#pragma once
// The split scheme's rigid body over a hold period (SplitStepper::end) for kLanes lanes at once,
// one SIMD lane each: lanes are configurations of one structure (BatchSimulator), so mass and
// inertia are shared. Same conventions as node_sweep.hpp: plain arrays, no library call, one
// translation unit per level, each lane bit-identical to the scalar stepper (Plant::rigid_rhs
// with the operations of Eigen's quaternion normalisation, rotation matrix, products and cross
// product, in their order).
#include "node_sweep.hpp"

namespace modopt::simulation::kernels {

constexpr int kRigidLaneStates = 13;  // position, velocity, attitude (w, x, y, z), angular velocity

struct RigidBodyConstants {
  double mass = 0, gravity = 0;
  double inertia[9] = {}, inertia_inverse[9] = {};  // I_S and its inverse, column-major
};

// One hold period of the split scheme's rigid body and quadratures (SplitStepper::end) in every
// lane: `substeps` RK4 steps of hs[l] driven by the node sweeps' force and moment sums (node m =
// 0 .. 2·substeps: a substep's start, middle and end), the effort by Simpson's rule on the
// nodes' ‖u‖₂ and the error ∫‖p − p*‖² by the same RK4 weights, from the reference position
// at each node (none: the plant has no reference and the error rate is 0).
struct RigidPeriodInput {
  int substeps = 0;
  const NodeSweepOutput* nodes = nullptr;  // 2·substeps + 1
  const double* reference = nullptr;       // node m, component c, lane l at [(3 m + c) kLanes + l], or null
  double hs[kLanes];
};
// Per lane l: rigid state j at rigid[j * kLanes + l]; it, effort[l] and error[l] are advanced in
// place. level must be supported() and not scalar.
void rigid_period(SimdLevel level, const RigidBodyConstants& body, const RigidPeriodInput& in, double* rigid,
                  double* effort, double* error);

}  // namespace modopt::simulation::kernels
