#pragma once
// The split scheme's node sweeps (split_stepper.hpp) for up to kLanes nodes of one hold period
// at once, one SIMD lane each: every node's roll errors (those at its substep's start through
// its own propagator), sin and cos of the rolls by the series of roll_trig.hpp, the roll PD,
// the mixer of eq. (7) and the module force and moment sums. The nodes of a period depend only
// on the roll errors at the substeps' starts, so they need not be swept one after the other.
// Each lane is bit-identical to the scalar sweep (SplitStepper::node): the same
// operations in the same order, and no contraction into FMA (-ffp-contract=off everywhere).
//
// Plain arrays at the interface and no Eigen or library call inside: the wide versions are
// compiled with their own target flags (simulation/CMakeLists.txt), and objects built with
// different -m flags must share no inline code or fixed-size Eigen layout (docs/performance.md).
// The level is chosen at run time, so one binary runs on any x86-64.
#include <string>

namespace modopt::simulation::kernels {

constexpr int kLanes = 8;  // 8 doubles: one AVX-512 register, two AVX2 registers

// scalar: no kernel, the nodes one at a time (the reference); the others: this kernel, built
// for plain x86-64 (or the host's baseline elsewhere), AVX2 or AVX-512.
enum class SimdLevel { scalar, portable, avx2, avx512 };
const char* to_string(SimdLevel level);
// Inverse of to_string; throws std::invalid_argument listing the names.
SimdLevel parse_simd_level(const std::string& name);
bool supported(SimdLevel level);  // whether this CPU runs it
SimdLevel best_simd_level();      // avx512 or avx2 when supported, else scalar
// The level the split scheme uses: MODOPT_SIMD (scalar, portable, avx2 or avx512) when set, to
// compare levels or to rule one out; else best_simd_level(). Throws std::invalid_argument
// naming a bad or unsupported MODOPT_SIMD.
SimdLevel default_simd_level();

// The held command and geometry: per module i, shared by the lanes (nodes of one run), or, with
// per_lane_modules, per module i and lane l at [i * kLanes + l] (lanes that are different
// configurations, BatchSimulator). Per module i and lane l, element [i * kLanes + l]: the roll
// error and rate the lane's propagator starts from. Per lane: the propagator exp(A τ) of the
// roll-error dynamics. Unused lanes may hold anything finite.
struct NodeSweepInput {
  int modules = 0;
  bool per_lane_modules = false;
  const double *sin_ref = nullptr, *cos_ref = nullptr;  // of the roll set point φ_i*
  const double *fy = nullptr, *fz = nullptr;            // allocated force in M_i
  const double *axis_x = nullptr, *axis_y = nullptr;    // ThrustAxis of k_i
  const double *x = nullptr, *y = nullptr;              // r_i in S
  const double *roll_error = nullptr, *roll_rate = nullptr;
  double p00[kLanes], p01[kLanes], p10[kLanes], p11[kLanes];
  double kp = 0, kd = 0;                      // RollGains
  double inertia_per_arm = 0, force_max = 0;  // RotorMixer: I_x/(4d), f_max
};

// Per lane, the module sums of a node.
struct NodeSweepOutput {
  double force[3][kLanes], moment[3][kLanes];  // in S
  double u_norm[kLanes];                       // ‖u‖₂ over all rotors
  int rolls_near[kLanes];                      // 1 when every roll error is within 0.25 rad
  int saturated[kLanes];                       // rotors commanded outside [0, f_max]
  double peak_rotor[kLanes];                   // the largest commanded rotor force, before saturation
};

// level must be supported(): SplitStepper checks it once, so the sweeps of every period do not.
void node_sweep(SimdLevel level, const NodeSweepInput& in, NodeSweepOutput& out);

}  // namespace modopt::simulation::kernels
