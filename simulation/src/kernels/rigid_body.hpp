#pragma once
// The rigid body's right-hand side (Plant::rigid_rhs) for kLanes lanes at once, one SIMD lane
// each: lanes are configurations of one structure (BatchSimulator), so mass and inertia are
// shared. Same conventions as node_sweep.hpp: plain arrays, no library call, one translation
// unit per level, each lane bit-identical to Plant::rigid_rhs (the operations of Eigen's
// quaternion normalisation, rotation matrix, products and cross product, in their order).
#include "node_sweep.hpp"

namespace modopt::simulation::kernels {

constexpr int kRigidLaneStates = 13;  // position, velocity, attitude (w, x, y, z), angular velocity

struct RigidBodyConstants {
  double mass = 0, gravity = 0;
  double inertia[9] = {}, inertia_inverse[9] = {};  // I_S and its inverse, column-major
};

// Per lane l: state j at y[j * kLanes + l], force and moment component c (in S) at
// [c * kLanes + l]; the derivative is written like y. level must be supported() and not scalar.
void rigid_rhs(SimdLevel level, const RigidBodyConstants& body, const double* y, const double* force,
               const double* moment, double* out);

}  // namespace modopt::simulation::kernels
