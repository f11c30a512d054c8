#pragma once
// The control update's arithmetic (ClosedLoopRun::update_to_allocation) for kLanes lanes at
// once, one SIMD lane each, the lanes being configurations of one structure (BatchSimulator):
// the attitude of the rigid state (rigid_state), the tracking check's position error and the
// cosine of its attitude error (tracking_error before its clamp and acos), and the desired
// wrench (desired_wrench). Each lane is bit-identical to those functions (Eigen's operations
// in Eigen's order). Same conventions as node_sweep.hpp: plain arrays, no library call, one
// translation unit per level.
#include "node_sweep.hpp"

namespace modopt::simulation::kernels {

// A TrajectoryPoint as consecutive fields (the attitude column-major), as it lies in memory.
constexpr int kReferencePosition = 0, kReferenceVelocity = 3, kReferenceAcceleration = 6, kReferenceAttitude = 9,
              kReferenceAngularVelocity = 18, kReferenceAngularAcceleration = 21, kReferenceFields = 24;

// The lanes' rigid states and references, and what they share: the structure and the gains.
// Idle lanes may hold any values, but each lane's reference must point to 24 readable doubles.
struct ControllerInput {
  const double* rigid = nullptr;         // rigid state j (plant.hpp's layout) of lane l at [j kLanes + l]
  const double* reference[kLanes] = {};  // reference field f of lane l at reference[l][f]
  double mass = 0, gravity = 0;          // n m and g
  double inertia[9] = {};                // I_S, column-major
  double kp = 0, kd = 0, kr = 0, komega = 0;
};

constexpr int kControllerStates = 13;  // position, velocity, attitude (w, x, y, z), angular velocity

// Per lane: ‖p* − p‖, ½ (tr(Rᵀ R*) − 1) and W* (force in S, then moment).
struct ControllerOutput {
  double position_error[kLanes];
  double attitude_cosine[kLanes];
  double wrench[6][kLanes];
};

// level must be supported() and not scalar.
void controller(SimdLevel level, const ControllerInput& in, ControllerOutput& out);

}  // namespace modopt::simulation::kernels
